// Tears (core/tears): building a shedding tear (path, subdivided base on the skin, roughness by moving
// least squares) and one animation frame of it and of a drop (what the Tears panel redraws while the
// timeline plays), on the sample head and on the ICT-FaceKit neutral (26,719 vertices) when ../shared
// is here; and a whole 48-frame bake of both tears.
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/tears/tear_bake.h"
#include "tests/support/ict_landmarks.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

namespace {

struct Head {
  mien::Scene scene;
  int start = -1;
};

// 0: the sample head; 1: the ICT neutral (nothing when ../shared is not here).
const std::optional<Head>& head(int which) {
  static const std::optional<Head> sample = [] {
    const mien::SampleHead s = mien::makeSampleHead();
    Head h{s.scene, -1};
    for (const mien::Landmark& l : s.landmarks)
      if (l.name == "eyelid_lower_L") h.start = l.vertex;
    return std::optional<Head>(h);
  }();
  static const std::optional<Head> ict = []() -> std::optional<Head> {
    const std::string dir = std::string(MIEN_SHARED_DATA) + "/ict-facekit";
    if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) return std::nullopt;
    Head h{mien::importScene(dir + "/generic_neutral_mesh.obj").scene, -1};
    for (const mien::Landmark& l : mien::test::ictLandmarks(dir + "/vertex_indices.json"))
      if (l.name == "eyelid_lower_L") h.start = l.vertex;
    return h;
  }();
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
  t.start = h.start;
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
    const mien::TearBakeResult r = mien::bakeTears(h->scene, h->start);
    benchmark::DoNotOptimize(r.scene.meshes.size());
  }
}
BENCHMARK(BM_TearsBake48)->ArgName("ict")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
