// A one-million-vertex head through every long stage the workstation runs as a background job (label
// `slow`): import (OBJ, GLB), fit, the target read-out, the expression copy, the rig, export (GLB, FBX),
// project save and load. For each stage: its time, and the longest stretch between two progress
// checkpoints (Cancel is honoured at a checkpoint, so that stretch is the longest a Cancel can wait);
// then the stage again, cancelled a third of the way in: it must stop with Cancelled and leave no file behind.
// Figures are printed (docs/testing.md quotes them), not asserted: tests never time anything. Built with the
// sanitizers (scripts/test), the head has 150,000 vertices: every stage runs the same code, several
// times slower, and the plain build (scripts/test --plain) takes the million.
#include "core/base/errors.h"
#include "core/base/progress.h"
#include "core/io/scene_io.h"
#include "core/project/project_file.h"
#include "core/rig/auto_rig.h"
#include "core/sample/sample_head.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/fit.h"
#include "core/transfer/target_readout.h"
#include "tests/support/sanitizers.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>

namespace mien {

namespace {

using Clock = std::chrono::steady_clock;

// Records the longest gap between progress reports (and from the start and to the end).
class GapProbe : public Progress {
 public:
  GapProbe() : m_last(Clock::now()) {}
  void report(double fraction, const std::string& stage) override {
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(m_mutex);
    const double gap = std::chrono::duration<double>(now - m_last).count();
    if (gap > m_maxGap) {
      m_maxGap = gap;
      m_where = stage;
    }
    m_last = now;
    ++m_reports;
    (void)fraction;
  }
  void finish() { report(1.0, "(end)"); }
  double maxGap() const { return m_maxGap; }
  const std::string& where() const { return m_where; }
  int reports() const { return m_reports; }

 private:
  std::mutex m_mutex;
  Clock::time_point m_last;
  double m_maxGap = 0.0;
  std::string m_where;
  int m_reports = 0;
};

struct Stage {
  std::string name;
  std::function<void(Progress*)> run;
  std::string output;  // the file it writes, if any
};

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool anyFileLike(const std::string& path) {
  const std::filesystem::path p(path);
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name == p.filename().string() || name.rfind("." + p.filename().string() + ".tmp-", 0) == 0) return true;
  }
  return false;
}

}  // namespace

TEST(LargeHead, EveryStageOfAMillionVertexHeadHonoursCancel) {
  test::TempDir dir;
  SampleHeadOptions big;
  big.vertices = test::kSanitized ? 150'000 : 1'000'000;
  big.tessellation = SampleTessellation::Target;
  big.identity = sampleTargetIdentity();
  big.expressions = false;
  big.rig = false;
  const SampleHead target = makeSampleHead(big);
  const SampleHead tmpl = makeSampleHead();
  ASSERT_GT(target.scene.meshes[0].vertexCount(), big.vertices * 9 / 10);
  std::printf("a head of %d vertices%s\n", target.scene.meshes[0].vertexCount(),
              test::kSanitized ? " (built with the sanitizers: 150,000 vertices)" : "");
  exportScene(target.scene, dir.file("head.obj"));
  exportScene(target.scene, dir.file("head.glb"));

  // What each stage hands the next (filled by the uncancelled runs, in order).
  FitResult fit;
  std::unique_ptr<TargetReadout> readout;
  Scene transferred = target.scene;
  AutoRigResult rig;
  const MeshPart& t = tmpl.scene.meshes[0];
  const MeshPart& g = target.scene.meshes[0];
  Project project;

  std::vector<Stage> stages{
      {"import OBJ", [&](Progress* p) { (void)importScene(dir.file("head.obj"), {}, p); }, ""},
      {"import GLB", [&](Progress* p) { (void)importScene(dir.file("head.glb"), {}, p); }, ""},
      {"fit",
       [&](Progress* p) {
         fit = fitTemplate(t.positions, t.faces, tmpl.landmarks, g.positions, g.faces, target.landmarks, {}, p);
       },
       ""},
      {"read-out",
       [&](Progress* p) { readout = std::make_unique<TargetReadout>(fit, t.faces, g.positions, g.faces, ReadoutOptions{}, p); },
       ""},
      {"copy expressions",
       [&](Progress* p) {
         std::vector<MorphTarget> copied;
         for (size_t e = 0; e < t.morphTargets.size(); ++e) {
           checkpoint(p, static_cast<double>(e) / static_cast<double>(t.morphTargets.size()), "copying expressions");
           copied.push_back(
               {t.morphTargets[e].name, readout->apply(copyExpressionDelta(fit, t.faces, t.morphTargets[e].deltas))});
         }
         checkpoint(p, 1.0, "copied");
         transferred = target.scene;
         setMorphTargets(transferred, 0, std::move(copied));
       },
       ""},
      {"rig", [&](Progress* p) { rig = autoRig(transferred, target.landmarks, {}, p); }, ""},
      {"export GLB", [&](Progress* p) { (void)exportScene(rig.scene, dir.file("rigged.glb"), {}, p); }, dir.file("rigged.glb")},
      {"export FBX", [&](Progress* p) { (void)exportScene(rig.scene, dir.file("rigged.fbx"), {}, p); }, dir.file("rigged.fbx")},
      {"save project",
       [&](Progress* p) {
         project = Project{};
         project.setMesh({"target", "", true, std::make_shared<const Scene>(rig.scene)});
         saveProject(dir.file("large.mien"), project, p);
       },
       dir.file("large.mien")},
      {"load project", [&](Progress* p) { (void)loadProject(dir.file("large.mien"), p); }, ""},
  };

  std::printf(
      "| stage | seconds | longest wait for Cancel | at | cancelled on its way: stopped after |\n|---|---|---|---|---|\n");
  for (const Stage& s : stages) {
    GapProbe probe;
    const auto t0 = Clock::now();
    ASSERT_NO_THROW(s.run(&probe)) << s.name;
    probe.finish();
    const double seconds = since(t0);
    EXPECT_GT(probe.reports(), 1) << s.name << ": no progress reported";

    // Again, cancelled a third of the way in (a file it writes is removed first, so "nothing written" shows).
    if (!s.output.empty()) std::filesystem::remove(s.output);
    Progress cancel;
    bool stopped = false;
    std::string other;
    std::thread worker([&] {
      try {
        s.run(&cancel);
      } catch (const Cancelled&) {
        stopped = true;
      } catch (const std::exception& e) {
        other = e.what();
      }
    });
    std::this_thread::sleep_for(std::chrono::duration<double>(0.3 * seconds));
    const auto c0 = Clock::now();
    cancel.cancel();
    worker.join();
    const double latency = since(c0);
    EXPECT_TRUE(stopped) << s.name << ": ran to its end although cancelled on its way" << other;
    EXPECT_TRUE(other.empty()) << s.name << ": " << other;
    if (!s.output.empty()) {
      EXPECT_FALSE(anyFileLike(s.output)) << s.name << ": a cancelled write left a file";
    }
    std::printf("| %s | %.2f | %.3f s | %s | %.3f s |\n", s.name.c_str(), seconds, probe.maxGap(), probe.where().c_str(),
                latency);
    std::fflush(stdout);
    // A cancelled stage changed nothing (results are assigned at the end); a file it would have
    // written is written now, for the stages after it.
    if (!s.output.empty()) {
      ASSERT_NO_THROW(s.run(nullptr)) << s.name;
    }
  }
}

}  // namespace mien
