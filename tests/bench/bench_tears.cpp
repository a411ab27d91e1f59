// Tears (core/tears): building a shedding tear (path, subdivided base on the skin, roughness by moving
// least squares) and one animation frame of it and of a drop (what the Tears panel redraws while the
// timeline plays), on the sample head and on the ICT-FaceKit neutral (26,719 vertices) when ../shared
// is here; and a whole 48-frame bake of both tears.
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/tears/tear_bake.h"
#include "tests/bench/bench_heads.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

namespace {

using Head = mien::bench::BenchHead;

// 0: the sample head; 1: the ICT neutral (nothing when ../shared is not here); from the lower left lid.
const std::optional<Head>& head(int which) {
  static const std::optional<Head> sample = mien::bench::loadBenchHead(0, "eyelid_lower_L");
  static const std::optional<Head> ict = mien::bench::loadBenchHead(1, "eyelid_lower_L");
  return which == 0 ? sample : ict;
}

const Head* ready(benchmark::State& state) {
  const auto& h = head(static_cast<int>(state.range(0)));
  if (!h) state.SkipWithError("../shared/data/ict-facekit is not here");
  return h ? &*h : nullptr;
}

mien::TearSpec spec(const Head& h, mien::TearKind kind) {
  mien::TearSpec t;
  t.kind = kind;
  t.start = h.landmark;
  return t;
}

void BM_ShedTearBuild(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  for (auto _ : state) {
    const mien::TearAnimator tear(h->scene.meshes[0], spec(*h, mien::TearKind::Shed));
    benchmark::DoNotOptimize(tear.shed());
  }
  state.counters["base_vertices"] =
      mien::TearAnimator(h->scene.meshes[0], spec(*h, mien::TearKind::Shed)).shed()->base.vertexCount();
}
BENCHMARK(BM_ShedTearBuild)->ArgName("ict")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One frame of the shedding tear and one of the drop, on the rest skin.
void BM_TearsFrame(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  const mien::MeshPart& skin = h->scene.meshes[0];
  const mien::TearAnimator shed(skin, spec(*h, mien::TearKind::Shed)), drop(skin, spec(*h, mien::TearKind::Drip));
  double t = 0.0;
  for (auto _ : state) {
    t = t > 1.9 ? 0.0 : t + 1.0 / 24.0;
    const mien::MeshPart a = shed.at(t, skin.positions), b = drop.at(t, skin.positions);
    benchmark::DoNotOptimize(a.positions.data());
    benchmark::DoNotOptimize(b.positions.data());
  }
}
BENCHMARK(BM_TearsFrame)->ArgName("ict")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Both tears baked over 48 frames into morph targets (what Bake and mien-cli tears do, before writing).
void BM_TearsBake48(benchmark::State& state) {
  const Head* h = ready(state);
  if (!h) return;
  for (auto _ : state) {
    const mien::TearBakeResult r = mien::bakeTears(h->scene, h->landmark);
    benchmark::DoNotOptimize(r.scene.meshes.size());
  }
}
BENCHMARK(BM_TearsBake48)->ArgName("ict")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
