// The rig's hot paths: k-means iterations (Hamerly's bounds), average linkage over points (NN-chain)
// and on one axis (the whole-head depth grouping), the bone-heat weights of heads up to a million
// vertices by both factorisations, the automatic rig of a 27k-vertex head, and the
// re-placement of facial bones when the density slider moves. Points are vertices of the built-in
// sample head, chosen with a fixed seed; with MIEN_BENCH_DUMP=DIR the points, initial centres,
// iteration counts and merge heights are written there for tests/bench/compare_clustering.py, which
// runs scikit-learn and fastcluster on the very same data.
#include "core/base/rng.h"
#include "core/io/scene_io.h"
#include "core/rig/auto_rig.h"
#include "core/rig/clustering.h"
#include "core/sample/sample_head.h"
#include "tests/support/ict_landmarks.h"

#include "tests/bench/busy_core.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace {

const mien::SampleHead& bigHead() {
  static const mien::SampleHead head = [] {
    mien::SampleHeadOptions o;
    o.vertices = 30000;
    o.rig = false;
    return mien::makeSampleHead(o);
  }();
  return head;
}

// The sample head at 120,000 vertices, for the point sets past the 30,000-vertex head's.
const mien::SampleHead& hugeHead() {
  static const mien::SampleHead head = [] {
    mien::SampleHeadOptions o;
    o.vertices = 120000;
    o.rig = false;
    o.expressions = false;
    return mien::makeSampleHead(o);
  }();
  return head;
}

// n vertices of the sample head's skin, a fixed random choice (of the 120,000-vertex head past 25,000).
Eigen::MatrixXd points(int n) {
  const mien::MatrixX3d& V = (n <= 25000 ? bigHead() : hugeHead()).scene.meshes[0].positions;
  std::vector<int> order(static_cast<size_t>(V.rows()));
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  mien::Rng rng(42);
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.index(i + 1)]);
  Eigen::MatrixXd P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) = V.row(order[static_cast<size_t>(i)]);
  return P;
}

void dump(const std::string& name, const Eigen::MatrixXd& M) {
  const char* dir = std::getenv("MIEN_BENCH_DUMP");
  if (!dir) return;
  std::filesystem::create_directories(dir);
  std::ofstream out(std::filesystem::path(dir) / name);
  out << std::setprecision(17);
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) out << (j ? "," : "") << M(i, j);
    out << "\n";
  }
}

constexpr int kCentres = 32;
constexpr int kIterations = 30;

void BM_KMeansIterations(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd P = points(n);
  const Eigen::MatrixXd C = mien::kmeansInitialCentres(P, kCentres);
  mien::KMeansResult r;
  for (auto _ : state) {
    r = mien::kmeansFrom(P, C, kIterations);
    benchmark::DoNotOptimize(r.error);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["error"] = r.error;
  state.counters["distance_fraction"] =
      static_cast<double>(r.distanceEvaluations) / (static_cast<double>(n) * kCentres * (r.iterations + 1));
  dump("kmeans_points_" + std::to_string(n) + ".csv", P);
  dump("kmeans_centres_" + std::to_string(n) + ".csv", C);
  dump("kmeans_result_" + std::to_string(n) + ".csv", Eigen::RowVector2d(r.iterations, r.error));
}
BENCHMARK(BM_KMeansIterations)->Arg(2000)->Arg(10000)->Arg(20000)->Arg(50000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_AverageLinkagePoints(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd P = points(n);
  mien::Dendrogram d;
  for (auto _ : state) {
    d = mien::averageLinkagePoints(P);
    benchmark::DoNotOptimize(d.merges.data());
  }
  state.counters["matrix_MB"] = static_cast<double>(n) * (n - 1) / 2 * 8 / 1e6;
  state.counters["top_height"] = d.merges.back().height;
  dump("linkage_points_" + std::to_string(n) + ".csv", P);
  Eigen::MatrixXd h(static_cast<Eigen::Index>(d.merges.size()), 1);
  for (size_t i = 0; i < d.merges.size(); ++i) h(static_cast<Eigen::Index>(i), 0) = d.merges[i].height;
  dump("linkage_heights_" + std::to_string(n) + ".csv", h);
}
BENCHMARK(BM_AverageLinkagePoints)->Arg(2000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AverageLinkage1D(benchmark::State& state) {
  const auto n = static_cast<size_t>(state.range(0));
  mien::Rng rng(7);
  std::vector<double> depth(n);
  for (double& v : depth) v = rng.uniform(-10.0, 10.0);
  for (auto _ : state) benchmark::DoNotOptimize(mien::averageLinkage1D(depth).merges.data());
  state.counters["points"] = static_cast<double>(n);
}
BENCHMARK(BM_AverageLinkage1D)->Arg(1000000)->Unit(benchmark::kMillisecond);

// One click: the whole automatic rig of a 27k-vertex sample head (smooth weights).
void BM_AutoRig(benchmark::State& state) {
  const mien::SampleHead& head = bigHead();
  mien::AutoRigOptions o;
  o.weights = state.range(0) == 1 ? mien::WeightMode::Rigid : mien::WeightMode::Smooth;
  for (auto _ : state) benchmark::DoNotOptimize(mien::autoRig(head.scene, head.landmarks, o).scene.skeleton.joints.size());
  state.counters["vertices"] = head.scene.totalVertices();
}
BENCHMARK(BM_AutoRig)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The bone-heat weights of a large head (the sample target tessellated to N skin vertices, 40 bones
// like the automatic rig's 32 facial bones and the head, neck, jaw and eye bones), by factorisation:
// solver 0 is CHOLMOD's supernodal Cholesky (the default), 1 Eigen's SimplicialLDLT (the former one).
// The counter us_per_vertex shows how each grows with the head.
void BM_HeatWeights(benchmark::State& state) {
  mien::SampleHeadOptions o;
  o.vertices = static_cast<int>(state.range(0));
  o.tessellation = mien::SampleTessellation::Target;
  o.identity = mien::sampleTargetIdentity();
  o.expressions = false;
  o.rig = false;
  const mien::SampleHead head = mien::makeSampleHead(o);
  const mien::MeshPart& skin = head.scene.meshes.front();
  const mien::MatrixX3i F = skin.faces.triangulate();
  const mien::Vec3 centre = skin.positions.colwise().mean().transpose();
  std::vector<mien::BoneSegment> bones;
  mien::Rng rng(3);
  for (int b = 0; b < 40; ++b) {
    const mien::Vec3 p =
        skin.positions.row(static_cast<Eigen::Index>(rng.index(static_cast<std::uint64_t>(skin.vertexCount())))).transpose();
    bones.push_back({b, p + 0.15 * (centre - p), p + 0.3 * (centre - p)});
  }
  mien::HeatOptions h;
  h.solver = state.range(1) == 0 ? mien::HeatSolver::Supernodal : mien::HeatSolver::Simplicial;
  for (auto _ : state) benchmark::DoNotOptimize(mien::heatWeights(skin.positions, F, bones, h).weights.data());
  state.counters["vertices"] = skin.vertexCount();
  // Seconds over (vertices x iterations / 1e6): microseconds per vertex.
  state.counters["us_per_vertex"] = benchmark::Counter(1e-6 * skin.vertexCount() * static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_HeatWeights)
    ->ArgNames({"vertices", "solver"})
    ->ArgsProduct({{100000, 250000, 500000, 1000000}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// The density slider: new facial bones on the facial mask (placeFacialBones: k-means with the region
// densities and `restarts` restarts; the panel previews from the first start, 1, and the re-rig on
// release keeps the best of 8), no weights. On the sample head, and on the ICT-FaceKit neutral (26,719 vertices) when ../shared
// is here.
void placeBones(benchmark::State& state, const mien::AutoRigResult& r) {
  mien::KMeansOptions km;
  km.restarts = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(mien::placeFacialBones(r, static_cast<int>(state.range(0)), km).joints.size());
  state.counters["mask_vertices"] = static_cast<double>(r.facialPoints.rows());
  km.weights = r.facialDensity;  // as placeFacialBones runs it: the kept restart's iterations
  const mien::KMeansResult kept = mien::kmeans(r.facialPoints, static_cast<int>(state.range(0)), km);
  state.counters["iterations"] = kept.iterations;
  state.counters["distances_per_point_iteration"] =
      static_cast<double>(kept.distanceEvaluations) / static_cast<double>(r.facialPoints.rows() * kept.iterations);
}
void BM_FacialBonesReplace(benchmark::State& state) {
  static const mien::AutoRigResult r = mien::autoRig(bigHead().scene, bigHead().landmarks);
  placeBones(state, r);
}
BENCHMARK(BM_FacialBonesReplace)
    ->ArgNames({"bones", "restarts"})
    ->ArgsProduct({{16, 32, 64}, {1, 8}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_IctFacialBonesReplace(benchmark::State& state) {
  const std::string dir = std::string(MIEN_SHARED_DATA) + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) {
    state.SkipWithError("../shared/data/ict-facekit is not here");
    return;
  }
  static const mien::Scene ict = mien::importScene(dir + "/generic_neutral_mesh.obj").scene;
  static const mien::AutoRigResult r =
      mien::autoRig(ict, mien::test::ictLandmarks(dir + "/vertex_indices.json", ict.meshes.front().positions));
  placeBones(state, r);
}
BENCHMARK(BM_IctFacialBonesReplace)
    ->ArgNames({"bones", "restarts"})
    ->ArgsProduct({{16, 32, 64}, {1, 8}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The restarts run side by side (parallelFor): beside a busy core they must not take longer than
// one after the other (MIEN_THREADS=1) beside it.
void BM_IctFacialBonesReplaceBesideABusyCore(benchmark::State& state) {
  const mien::bench::BusyCore busy;
  BM_IctFacialBonesReplace(state);
}
BENCHMARK(BM_IctFacialBonesReplaceBesideABusyCore)
    ->ArgNames({"bones", "restarts"})
    ->ArgsProduct({{32, 64}, {8}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
