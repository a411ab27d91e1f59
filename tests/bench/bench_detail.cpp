// Detail patterns (core/detail): the forehead pattern evaluated at 100k layer points (the same
// points numpy evaluates in tests/bench/compare_patterns.py), and one animation frame on a
// 100k-vertex region: every pattern offset, the displaced positions and the mesh's normals again
// (what the viewport redraws). With MIEN_BENCH_DUMP=DIR the points are written there.
#include "core/base/rng.h"
#include "core/detail/detail_layer.h"
#include "core/detail/detail_map.h"
#include "core/mesh/normals.h"
#include "core/sample/sample_head.h"

#include "tests/bench/busy_core.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace {

constexpr int kPoints = 100000;

struct LayerPoints {
  std::vector<double> x, y;
};

const LayerPoints& layerPoints() {
  static const LayerPoints p = [] {
    LayerPoints out;
    mien::Rng rng(7);
    for (int i = 0; i < kPoints; ++i) {
      out.x.push_back(rng.uniform(-1.0, 1.0));
      out.y.push_back(rng.uniform(-1.0, 1.0));
    }
    if (const char* dir = std::getenv("MIEN_BENCH_DUMP")) {
      std::filesystem::create_directories(dir);
      std::ofstream f(std::filesystem::path(dir) / "pattern_points.csv");
      f << std::setprecision(17);
      for (int i = 0; i < kPoints; ++i) f << out.x[static_cast<size_t>(i)] << "," << out.y[static_cast<size_t>(i)] << "\n";
    }
    return out;
  }();
  return p;
}

// The forehead pattern (seed §2.3.1) at its default parameters, t = 0.5.
void BM_ForeheadPattern(benchmark::State& state) {
  const LayerPoints& p = layerPoints();
  const mien::PatternFunction f(mien::PatternKind::ForeheadWrinkles, mien::defaultParams(mien::PatternKind::ForeheadWrinkles));
  std::vector<double> out(static_cast<size_t>(kPoints));
  for (auto _ : state) {
    f.evaluate(p.x.data(), p.y.data(), kPoints, 0.5, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_ForeheadPattern)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with a busy loop on another thread for the whole run: a machine where another program
// holds a core. The loop must not be slower than the one-thread run (MIEN_THREADS=1) beside the
// same busy loop (tests/bench/compare_patterns.py runs both).
void BM_ForeheadPatternBesideABusyCore(benchmark::State& state) {
  const mien::bench::BusyCore busy;
  BM_ForeheadPattern(state);
}
BENCHMARK(BM_ForeheadPatternBesideABusyCore)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same as a formula typed by the user (muparser, one point at a time).
void BM_ForeheadFormula(benchmark::State& state) {
  const LayerPoints& p = layerPoints();
  const mien::PatternFunction f(mien::PatternKind::Formula, mien::defaultParams(mien::PatternKind::ForeheadWrinkles),
                                "exp(alpha * abs(sin((x^2 + y^2) - (t * sin(atan(y/x)) - sin(beta * atan(y/x)))^2)))");
  std::vector<double> out(static_cast<size_t>(kPoints));
  for (auto _ : state) {
    f.evaluate(p.x.data(), p.y.data(), kPoints, 0.5, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_ForeheadFormula)->Unit(benchmark::kMillisecond)->UseRealTime();

// One frame on a region of about 100k vertices (of a 200k-vertex head): offsets of a forehead and a cheek pattern, the
// displaced positions, and vertex normals of the whole mesh.
void BM_DetailFrame(benchmark::State& state) {
  static const mien::SampleHead head = [] {
    mien::SampleHeadOptions o;
    o.vertices = 200000;
    o.rig = false;
    return mien::makeSampleHead(o);
  }();
  const mien::MeshPart& skin = head.scene.meshes[0];
  static const mien::DetailRegion spec = [&] {
    mien::DetailRegion d;
    const mien::Vec3 front = skin.positions.colwise().mean().transpose() + mien::Vec3(0, 0, 10);
    d.region = mien::regionAround(skin, front, 15.5, "front");
    mien::DetailPattern a, b;
    b.kind = mien::PatternKind::CheekWrinkles;
    b.params = mien::defaultParams(b.kind);
    d.patterns = {a, b};
    return d;
  }();
  const mien::DetailEvaluator e(skin, spec);
  for (auto _ : state) {
    const mien::MatrixX3d moved = e.displaced(skin.positions, 0.5, 1.0, 1.0);
    benchmark::DoNotOptimize(mien::vertexNormals(moved, skin.faces).data());
  }
  state.counters["region_vertices"] = static_cast<double>(e.region().vertices.size());
  state.counters["mesh_vertices"] = static_cast<double>(skin.vertexCount());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetailFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// A normal and displacement map of the sample head's forehead (a 25k-vertex head, its forehead region
// subdivided twice), at 1024 and 2048 texels square: preparation, rasterisation, the patterns per texel,
// normals and padding.
void BM_DetailMaps(benchmark::State& state) {
  static const mien::SampleHead head = [] {
    mien::SampleHeadOptions o;
    o.vertices = 25000;
    o.rig = false;
    return mien::makeSampleHead(o);
  }();
  const mien::MeshPart& skin = head.scene.meshes[0];
  mien::DetailRegion d;
  const mien::Vec3 top = skin.positions.colwise().maxCoeff().transpose();
  const mien::Vec3 mean = skin.positions.colwise().mean().transpose();
  const double diagonal = head.scene.bounds().diagonal();
  d.region = mien::regionAround(skin, mien::Vec3(mean.x(), mean.y() + 0.55 * (top.y() - mean.y()), top.z()), 0.12 * diagonal,
                                "forehead");
  d.patterns.emplace_back();
  mien::DetailMapOptions o;
  o.size = static_cast<int>(state.range(0));
  mien::DetailMaps maps;
  for (auto _ : state) {
    maps = mien::bakeDetailMaps(skin, {d}, o);
    benchmark::DoNotOptimize(maps.normal.data());
  }
  state.counters["pattern_texels"] = maps.patternTexels;
  state.counters["region_vertices"] = static_cast<double>(d.region.vertices.size());
}
BENCHMARK(BM_DetailMaps)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
