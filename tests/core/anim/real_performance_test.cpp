// The facecap take (../shared/data/facecap): 335 frames of all 52 ARKit weights, driving facecap's own
// eleven shapes (read from its morph OBJs): each shape gets its channel, the other 41 channels are
// reported as unmatched and none is mistaken for a misspelling of another shape.
#include "core/anim/performance.h"
#include "core/anim/shape_edit.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace mien {

TEST(RealPerformance, TheFacecapTakeDrivesFacecapsOwnShapes) {
  const std::string dir = test::sharedData("facecap");
  const PerformanceFile file = loadPerformance(dir + "/facecap_take001_weights.csv");
  EXPECT_EQ(file.layout, "weights");
  ASSERT_EQ(file.take.frames(), 335);
  ASSERT_EQ(file.take.channels.size(), 52u);
  std::set<std::string> arkit, channels;
  for (const auto& n : arkitShapeNames()) arkit.insert(normalisedShapeName(n));
  for (const auto& c : file.take.channels) channels.insert(normalisedShapeName(c));
  EXPECT_EQ(channels, arkit);  // the capture's 52 are ARKit's 52
  Scene scene = importScene(dir + "/facecap_head_neutral.obj").scene;
  MeshPart& head = scene.meshes[0];
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string stem = e.path().stem().string();
    if (stem.rfind("facecap_head_", 0) != 0 || stem == "facecap_head_neutral") continue;
    head.morphTargets.push_back({stem.substr(13), importScene(e.path().string()).scene.meshes[0].positions - head.positions});
  }
  ASSERT_EQ(head.morphTargets.size(), 11u);
  const DriveResult r = drivePerformance(scene, file.take);
  EXPECT_EQ(r.report.matched.size(), 11u);
  EXPECT_EQ(r.report.unmatchedChannels.size(), 41u);
  EXPECT_TRUE(r.report.nearMisses.empty());
  EXPECT_TRUE(r.report.undrivenShapes.empty());
  EXPECT_EQ(r.report.frames, 335);
  EXPECT_NEAR(r.report.duration, file.take.times.back() - file.take.times.front(), 1e-12);
  const MorphChannel& c = r.clip.morphChannels[0];
  const int jaw = findMorphTarget(head, "jawOpen");
  for (size_t k = 0; k < file.take.channels.size(); ++k)
    if (file.take.channels[k] == "jawOpen") {
      EXPECT_EQ(c.weights.col(jaw), file.take.weights.col(static_cast<Eigen::Index>(k)));
    }
}

}  // namespace mien
