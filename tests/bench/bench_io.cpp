// Import and export speed: the ICT-FaceKit neutral head (26,719 vertices, quads) from OBJ, and the
// sample head at 100k vertices through GLB.
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace mien;

void BM_ImportIctObj(benchmark::State& state) {
  const std::string p = std::string(MIEN_SHARED_DATA) + "/ict-facekit/generic_neutral_mesh.obj";
  if (!std::filesystem::exists(p)) {
    state.SkipWithError("../shared/data is not present");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(importScene(p));
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(std::filesystem::file_size(p)));
}
BENCHMARK(BM_ImportIctObj)->Unit(benchmark::kMillisecond);

const Scene& bigSample() {
  static const Scene s = [] {
    SampleHeadOptions o;
    o.vertices = 100000;
    return makeSampleHead(o).scene;
  }();
  return s;
}

void BM_ExportGlb100k(benchmark::State& state) {
  const std::string p = (std::filesystem::temp_directory_path() / "mien_bench.glb").string();
  for (auto _ : state) exportScene(bigSample(), p);
  std::filesystem::remove(p);
}
BENCHMARK(BM_ExportGlb100k)->Unit(benchmark::kMillisecond);

void BM_ImportGlb100k(benchmark::State& state) {
  const std::string p = (std::filesystem::temp_directory_path() / "mien_bench_in.glb").string();
  exportScene(bigSample(), p);
  for (auto _ : state) benchmark::DoNotOptimize(importScene(p));
  std::filesystem::remove(p);
}
BENCHMARK(BM_ImportGlb100k)->Unit(benchmark::kMillisecond);

void BM_SampleHead100k(benchmark::State& state) {
  SampleHeadOptions o;
  o.vertices = 100000;
  for (auto _ : state) benchmark::DoNotOptimize(makeSampleHead(o));
}
BENCHMARK(BM_SampleHead100k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
