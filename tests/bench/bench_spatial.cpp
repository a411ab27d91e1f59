// Nearest-vertex mapping: 100k query points onto 400k target points, both sample heads in mesh order
// (the target variant queried against the template), as the correspondence stage does it. Mien's FLANN
// index on all cores (and beside a busy core, against one thread beside it) against nanoflann (Debian's libnanoflann-dev)
// single-threaded on the same points, in the same binary. The closing lines print both throughputs and the ratio.
#include "core/sample/sample_head.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include "tests/bench/busy_core.h"

#include <benchmark/benchmark.h>
#include <nanoflann.hpp>

#include <cstdio>
#include <map>
#include <string>

namespace {

using namespace mien;

const MatrixX3d& targetPoints() {
  static const MatrixX3d p = [] {
    SampleHeadOptions o;
    o.vertices = 400000;
    o.eyeballs = o.expressions = o.rig = false;
    return makeSampleHead(o).scene.meshes[0].positions;
  }();
  return p;
}

const MatrixX3d& queryPoints() {
  static const MatrixX3d p = [] {
    SampleHeadOptions o;
    o.vertices = 100000;
    o.tessellation = SampleTessellation::Target;
    o.identity.headWidth = 1.04;
    o.eyeballs = o.expressions = o.rig = false;
    return makeSampleHead(o).scene.meshes[0].positions;
  }();
  return p;
}

struct Cloud {
  const MatrixX3d& p;
  [[nodiscard]] size_t kdtree_get_point_count() const { return static_cast<size_t>(p.rows()); }
  [[nodiscard]] double kdtree_get_pt(size_t i, size_t d) const {
    return p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using NanoTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3>;

void BM_MienPointIndex(benchmark::State& state) {
  const PointIndex index(targetPoints());
  const MatrixX3d& q = queryPoints();
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(q));
  state.SetItemsProcessed(state.iterations() * q.rows());
  state.counters["targets"] = static_cast<double>(targetPoints().rows());
}
BENCHMARK(BM_MienPointIndex)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MienPointIndexOneThread(benchmark::State& state) {
  PointIndexOptions o;
  o.threads = 1;
  const PointIndex index(targetPoints(), o);
  const MatrixX3d& q = queryPoints();
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(q));
  state.SetItemsProcessed(state.iterations() * q.rows());
}
BENCHMARK(BM_MienPointIndexOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

// Both beside a busy core: the batch on every thread must not be slower than on one.
void BM_MienPointIndexBesideABusyCore(benchmark::State& state) {
  const mien::bench::BusyCore busy;
  BM_MienPointIndex(state);
}
BENCHMARK(BM_MienPointIndexBesideABusyCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MienPointIndexOneThreadBesideABusyCore(benchmark::State& state) {
  const mien::bench::BusyCore busy;
  BM_MienPointIndexOneThread(state);
}
BENCHMARK(BM_MienPointIndexOneThreadBesideABusyCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NanoflannOneThread(benchmark::State& state) {
  const Cloud cloud{targetPoints()};
  NanoTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12));
  tree.buildIndex();
  const MatrixX3d& q = queryPoints();
  std::vector<int> out(static_cast<size_t>(q.rows()));
  for (auto _ : state) {
    for (Eigen::Index i = 0; i < q.rows(); ++i) {
      unsigned idx = 0;
      double d2 = 0;
      const double pt[3] = {q(i, 0), q(i, 1), q(i, 2)};
      tree.knnSearch(pt, 1, &idx, &d2);
      out[static_cast<size_t>(i)] = static_cast<int>(idx);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * q.rows());
}
BENCHMARK(BM_NanoflannOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildPointIndex(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(PointIndex(targetPoints()));
  state.SetItemsProcessed(state.iterations() * targetPoints().rows());
}
BENCHMARK(BM_BuildPointIndex)->Unit(benchmark::kMillisecond);

void BM_ClosestPointOnSurface(benchmark::State& state) {
  SampleHeadOptions o;
  o.vertices = 100000;
  o.eyeballs = o.expressions = o.rig = false;
  const MeshPart m = makeSampleHead(o).scene.meshes[0];
  const TriangleIndex index(m.positions, m.faces.triangulate());
  const MatrixX3d& q = queryPoints();
  for (auto _ : state)
    for (Eigen::Index i = 0; i < q.rows(); i += 10) benchmark::DoNotOptimize(index.closestPoint(q.row(i)));
  state.SetItemsProcessed(state.iterations() * (q.rows() / 10));
}
BENCHMARK(BM_ClosestPointOnSurface)->Unit(benchmark::kMillisecond);

// Keeps the throughput of each benchmark so the ratio can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const auto it = r.counters.find("items_per_second");
      if (it != r.counters.end()) m_rate[r.benchmark_name()] = it->second;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto find = [&](const std::string& prefix) {
      for (const auto& [name, rate] : m_rate)
        if (name.rfind(prefix, 0) == 0) return rate;
      return 0.0;
    };
    const double mien = find("BM_MienPointIndex/"), mien1 = find("BM_MienPointIndexOneThread"),
                 nano = find("BM_NanoflannOneThread");
    if (mien > 0 && nano > 0) {
      std::printf("\nnearest-vertex mapping, 100k queries onto 400k points (mesh order):\n");
      std::printf("  Mien (FLANN, all cores):   %.2f M queries/s\n", mien / 1e6);
      std::printf("  Mien (FLANN, one thread):  %.2f M queries/s\n", mien1 / 1e6);
      std::printf("  nanoflann (one thread):    %.2f M queries/s\n", nano / 1e6);
      std::printf("  ratio Mien / nanoflann:    %.2f\n", mien / nano);
    }
  }

 private:
  std::map<std::string, double> m_rate;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
