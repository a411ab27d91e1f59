// Fit + expression transfer: the template fitted to a target and every expression copied onto the
// target's own vertices, as `mien-cli transfer` does. Sample heads always; the ICT-FaceKit template
// (26,719 vertices, 12 expressions) onto an ICT identity (26,719 vertices) when ../shared/data exists.
// Automatic landmarks on that identity, turned Z-up and scaled to millimetres: the template's
// preparation (once per template) and the placement (per target), beside Suggest, the panel's
// alignment of three clicked landmarks, which is what a user does without them.
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/transfer/auto_landmarks.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/fit.h"
#include "core/transfer/suggest_landmarks.h"
#include "core/transfer/target_readout.h"

#include "core/transfer/refine.h"

#include "tests/bench/busy_core.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <filesystem>
#include <numbers>

namespace {

struct Case {
  mien::MeshPart tmpl, target;
  std::vector<mien::Landmark> tmplLandmarks, targetLandmarks;
  std::vector<mien::MatrixX3d> deltas;
};

// range(0): refine solver (0 Eigen, 1 Ceres); range(1): copy method (0 delta, 1 deformation transfer).
void run(benchmark::State& state, const Case& c) {
  mien::FitOptions options;
  options.refine.solver = state.range(0) == 1 ? mien::RefineSolver::Ceres : mien::RefineSolver::Eigen;
  double refineSeconds = 0.0;
  for (auto _ : state) {
    const mien::FitResult r = mien::fitTemplate(c.tmpl.positions, c.tmpl.faces, c.tmplLandmarks, c.target.positions,
                                                c.target.faces, c.targetLandmarks, options);
    refineSeconds += r.times.refine;
    const mien::TargetReadout readout(r, c.tmpl.faces, c.target.positions, c.target.faces);
    if (state.range(1) == 1) {
      const mien::DeformationTransfer gradients(r, c.tmpl.faces);
      for (const auto& d : c.deltas) benchmark::DoNotOptimize(readout.apply(gradients.apply(d)));
    } else {
      for (const auto& d : c.deltas) benchmark::DoNotOptimize(readout.apply(mien::copyExpressionDelta(r, c.tmpl.faces, d)));
    }
  }
  // The refine stage alone (the solver this benchmark compares), in ms per fit.
  state.counters["refine_ms"] = 1000.0 * refineSeconds / static_cast<double>(state.iterations());
  state.counters["template_vertices"] = static_cast<double>(c.tmpl.vertexCount());
  state.counters["target_vertices"] = static_cast<double>(c.target.vertexCount());
  state.counters["expressions"] = static_cast<double>(c.deltas.size());
}

void BM_SampleTransfer(benchmark::State& state) {
  static const Case c = [] {
    Case k;
    mien::SampleHeadOptions a;
    a.rig = false;
    a.eyeballs = false;
    a.vertices = 27000;
    const mien::SampleHead t = mien::makeSampleHead(a);
    mien::SampleHeadOptions b = a;
    b.tessellation = mien::SampleTessellation::Target;
    b.identity = mien::sampleTargetIdentity();
    b.expressions = false;
    const mien::SampleHead g = mien::makeSampleHead(b);
    k.tmpl = t.scene.meshes[0];
    k.target = g.scene.meshes[0];
    k.tmplLandmarks = t.landmarks;
    k.targetLandmarks = g.landmarks;
    // Twelve expressions: the six of the sample and their halves.
    for (const auto& m : k.tmpl.morphTargets) {
      k.deltas.push_back(m.deltas);
      k.deltas.push_back(0.5 * m.deltas);
    }
    return k;
  }();
  run(state, c);
}
BENCHMARK(BM_SampleTransfer)
    ->ArgNames({"ceres", "deformation"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_IctTransfer(benchmark::State& state) {
  const std::string dir = std::string(MIEN_SHARED_DATA) + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) {
    state.SkipWithError("../shared/data/ict-facekit is not here");
    return;
  }
  static const Case c = [&] {
    Case k;
    k.tmpl = mien::importScene(dir + "/generic_neutral_mesh.obj").scene.meshes[0];
    k.target = mien::importScene(dir + "/identity000.obj").scene.meshes[0];
    const auto j = nlohmann::json::parse(mien::readFile(dir + "/vertex_indices.json"));
    int n = 0;
    for (int v : j["idx_to_landmark_verts"]) {
      const std::string name = "ict_" + std::to_string(n++);
      k.tmplLandmarks.push_back({name, v, mien::Vec3::Zero()});
      k.targetLandmarks.push_back({name, v, mien::Vec3::Zero()});
    }
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string stem = e.path().stem().string();
      if (e.path().extension() == ".obj" && stem != "generic_neutral_mesh" && stem.rfind("identity", 0) != 0)
        k.deltas.push_back(mien::importScene(e.path().string()).scene.meshes[0].positions - k.tmpl.positions);
    }
    return k;
  }();
  run(state, c);
}
BENCHMARK(BM_IctTransfer)
    ->ArgNames({"ceres", "deformation"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same (Eigen refine, delta copy) beside a busy core: its parallel loops (closest points, the
// read-out, the copies) must not take longer than on one thread (MIEN_THREADS=1) beside it.
void BM_IctTransferBesideABusyCore(benchmark::State& state) {
  const mien::bench::BusyCore busy;
  BM_IctTransfer(state);
}
BENCHMARK(BM_IctTransferBesideABusyCore)
    ->ArgNames({"ceres", "deformation"})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

struct AutoCase {
  mien::MeshPart tmpl, target;
  std::vector<mien::Landmark> tmplLandmarks, targetLandmarks;
};

const AutoCase* autoCase() {
  const std::string dir = std::string(MIEN_SHARED_DATA) + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) return nullptr;
  static const AutoCase c = [&] {
    AutoCase k;
    k.tmpl = mien::importScene(dir + "/generic_neutral_mesh.obj").scene.meshes[0];
    k.target = mien::importScene(dir + "/identity000.obj").scene.meshes[0];
    mien::Similarity pose;  // Z-up, millimetres
    pose.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, mien::Vec3::UnitX()).toRotationMatrix();
    pose.scale = 10.0;
    k.target.positions = pose.apply(k.target.positions);
    const auto j = nlohmann::json::parse(mien::readFile(dir + "/vertex_indices.json"));
    int n = 0;
    for (int v : j["idx_to_landmark_verts"]) {
      const std::string name = "ict_" + std::to_string(n++);
      k.tmplLandmarks.push_back({name, v, mien::Vec3::Zero()});
      k.targetLandmarks.push_back({name, v, mien::Vec3::Zero()});
    }
    return k;
  }();
  return &c;
}

void BM_AutoLandmarksPrepare(benchmark::State& state) {
  const AutoCase* c = autoCase();
  if (!c) {
    state.SkipWithError("../shared/data/ict-facekit is not here");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(mien::prepareAutoLandmarks(c->tmpl.positions, c->tmpl.faces, c->tmplLandmarks));
}
BENCHMARK(BM_AutoLandmarksPrepare)->Unit(benchmark::kMillisecond)->UseRealTime();

// The placement on the 26,719-vertex identity; counters: the stages' seconds and the flagged landmarks.
void BM_AutoLandmarks(benchmark::State& state) {
  const AutoCase* c = autoCase();
  if (!c) {
    state.SkipWithError("../shared/data/ict-facekit is not here");
    return;
  }
  static const auto prepared = mien::prepareAutoLandmarks(c->tmpl.positions, c->tmpl.faces, c->tmplLandmarks);
  mien::AutoLandmarkResult r;
  for (auto _ : state) r = mien::autoLandmarks(*prepared, c->target.positions, c->target.faces);
  state.counters["mirror_plane_s"] = r.times.symmetry;
  state.counters["pose_s"] = r.times.pose;
  state.counters["registration_s"] = r.times.nonrigid;
  state.counters["confidence_s"] = r.times.confidence;
  state.counters["flagged"] = r.flaggedCount();
  state.counters["target_vertices"] = static_cast<double>(c->target.positions.rows());
}
BENCHMARK(BM_AutoLandmarks)->Unit(benchmark::kMillisecond)->UseRealTime();

// Suggest: the 65 other landmarks placed from three clicked ones (eye corners and the nose tip).
void BM_SuggestFromThreeClicks(benchmark::State& state) {
  const AutoCase* c = autoCase();
  if (!c) {
    state.SkipWithError("../shared/data/ict-facekit is not here");
    return;
  }
  const std::vector<mien::Landmark> clicked{c->targetLandmarks[36], c->targetLandmarks[45], c->targetLandmarks[30]};
  const mien::MatrixX3i T = c->target.faces.triangulate(), S = c->tmpl.faces.triangulate();
  for (auto _ : state)
    benchmark::DoNotOptimize(mien::suggestFromAlignment(clicked, c->target.positions, T, c->tmplLandmarks, c->tmpl.positions, S));
}
BENCHMARK(BM_SuggestFromThreeClicks)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
