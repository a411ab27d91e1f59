// Expression authoring and performance driving (core/anim): the one-time factorisation of a handle
// edit and each drag update after it (what the viewport solves while the rigger drags), on the sample
// head (about 30k vertices at --vertices 30000) and the ICT-FaceKit neutral (26,719 vertices) when
// ../shared is here, for a region around the mouth corner (a third of the face's width) and for the
// whole head; the mirror map; and driving the ICT head with the 335-frame facecap take.
#include "core/anim/handle_deform.h"
#include "core/anim/mirror_map.h"
#include "core/anim/performance.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/bench/bench_heads.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

namespace {

struct Head {
  mien::MeshPart mesh;
  int handle = -1;  // the left mouth corner
};

Head skinOf(const std::optional<mien::bench::BenchHead>& h) { return {h->scene.meshes[0], h->landmark}; }

// 0: the sample head at 30,000 vertices; 1: the ICT neutral (nothing when ../shared is not here).
const std::optional<Head>& head(int which) {
  static const std::optional<Head> sample = skinOf(mien::bench::loadBenchHead(0, "mouth_corner_L", 30000));
  static const std::optional<Head> ict = [] {
    const auto h = mien::bench::loadBenchHead(1, "mouth_corner_L");
    return h ? std::optional<Head>(skinOf(h)) : std::nullopt;
  }();
  return which == 0 ? sample : ict;
}

const Head* ready(benchmark::State& state) {
  const auto& h = head(static_cast<int>(state.range(0)));
  if (!h) state.SkipWithError("../shared/data/ict-facekit is not here");
  return h ? &*h : nullptr;
}

// range(1): 0 a region a third of the head's width around the handle (the rest fixed), 1 the whole head.
mien::HandleDeformOptions options(const Head& h, bool whole) {
  mien::HandleDeformOptions o;
  if (whole) return o;
  const mien::Vec3 c = h.mesh.positions.row(h.handle);
  const double r = (h.mesh.positions.col(0).maxCoeff() - h.mesh.positions.col(0).minCoeff()) / 3.0;
  for (Eigen::Index v = 0; v < h.mesh.positions.rows(); ++v)
    if ((h.mesh.positions.row(v).transpose() - c).norm() < r) o.region.push_back(static_cast<int>(v));
  return o;
}

void BM_HandleFactorise(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  const mien::HandleDeformOptions o = options(*h, state.range(1) == 1);
  size_t free = 0;
  for (auto _ : state) {
    const mien::HandleDeformer d(h->mesh.positions, h->mesh.faces, {h->handle}, {}, o);
    free = d.freeVertices().size();
  }
  state.counters["free_vertices"] = static_cast<double>(free);
}
BENCHMARK(BM_HandleFactorise)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_HandleDragUpdate(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  const mien::HandleDeformer d(h->mesh.positions, h->mesh.faces, {h->handle}, {}, options(*h, state.range(1) == 1));
  mien::MatrixX3d target = h->mesh.positions.row(h->handle);
  int step = 0;
  for (auto _ : state) {
    target(0, 1) += 0.01 * ((++step % 20) - 10);  // a drag: the handle moves a little every update
    benchmark::DoNotOptimize(d.displacements(target));
  }
  state.counters["free_vertices"] = static_cast<double>(d.freeVertices().size());
}
BENCHMARK(BM_HandleDragUpdate)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_MirrorMap(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  for (auto _ : state) benchmark::DoNotOptimize(mien::mirrorMap(h->mesh.positions, h->mesh.faces));
}
BENCHMARK(BM_MirrorMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The facecap take (335 frames x 52 channels) on the ICT head with its shapes, smoothed.
void BM_DriveFacecapTake(benchmark::State& state) {
  const std::string take = std::string(MIEN_SHARED_DATA) + "/facecap/facecap_take001_weights.csv";
  const auto& h = head(1);
  if (!h || !std::filesystem::exists(take)) {
    state.SkipWithError("../shared/data is not here");
    return;
  }
  mien::Scene scene;
  scene.meshes.push_back(h->mesh);
  for (const char* name :
       {"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp_L", "browInnerUp_R"})
    scene.meshes[0].morphTargets.push_back({name, mien::MatrixX3d::Zero(h->mesh.vertexCount(), 3)});
  const mien::Performance p = mien::loadPerformance(take).take;
  mien::DriveOptions o;
  o.smooth = 0.03;
  for (auto _ : state) benchmark::DoNotOptimize(mien::drivePerformance(scene, p, o));
}
BENCHMARK(BM_DriveFacecapTake)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
