#include "core/anim/performance.h"

#include "core/anim/shape_edit.h"
#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace mien {
namespace {

Performance take(std::vector<std::string> channels, int frames, double fps = 30.0, double start = 0.0) {
  Performance p;
  p.channels = std::move(channels);
  for (int f = 0; f < frames; ++f) p.times.push_back(start + f / fps);
  p.weights.resize(frames, static_cast<Eigen::Index>(p.channels.size()));
  for (int f = 0; f < frames; ++f)
    for (Eigen::Index c = 0; c < p.weights.cols(); ++c) p.weights(f, c) = 0.5 + 0.5 * std::sin(0.2 * f + static_cast<double>(c));
  return p;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

TEST(Performance, NamesMatchAcrossTheTwoARKitSpellings) {
  EXPECT_EQ(normalisedShapeName("EyeBlinkLeft"), normalisedShapeName("eyeBlink_L"));
  EXPECT_EQ(normalisedShapeName("MouthSmileRight"), normalisedShapeName("mouthSmile_R"));
  EXPECT_EQ(normalisedShapeName("blendShape1.jawOpen"), "jawopen");
  EXPECT_EQ(normalisedShapeName("head:JAWOPEN"), "jawopen");
  EXPECT_NE(normalisedShapeName("mouthRollUpper"), normalisedShapeName("mouthRollUppe_R"));
  EXPECT_NE(normalisedShapeName("eyeBlink_L"), normalisedShapeName("eyeBlink_R"));
}

TEST(Performance, TheARKitNamesAreTheFiftyTwoOfTheFacecapTake) {
  const auto& names = arkitShapeNames();
  EXPECT_EQ(names.size(), 52u);
  std::set<std::string> unique;
  for (const auto& n : names) unique.insert(normalisedShapeName(n));
  EXPECT_EQ(unique.size(), 52u);
  // The Live Link spelling of each maps onto it.
  EXPECT_TRUE(unique.count(normalisedShapeName("MouthLowerDownLeft")));
  EXPECT_TRUE(unique.count(normalisedShapeName("TongueOut")));
}

TEST(Performance, DrivesTheShapesItNamesAndReportsTheRest) {
  const Scene& scene = test::sampleHead().scene;  // jawOpen, mouthSmile_L/R, eyeBlink_L/R, browInnerUp
  const Performance p =
      take({"JawOpen", "MouthSmileLeft", "mouthSmlie_R", "browInnerUp", "HeadYaw", "eyeBlink_L", "cheekPuff"}, 40, 30.0, 12.5);
  const DriveResult r = drivePerformance(scene, p);
  ASSERT_EQ(r.clip.morphChannels.size(), 1u);
  const MorphChannel& c = r.clip.morphChannels[0];
  const MeshPart& m = scene.meshes[0];
  EXPECT_EQ(c.mesh, 0);
  EXPECT_EQ(c.weights.rows(), 40);
  EXPECT_DOUBLE_EQ(c.times.front(), 0.0);  // the take's first frame becomes t = 0
  EXPECT_NEAR(c.times.back(), 39.0 / 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.report.startTime, 12.5);
  EXPECT_EQ(c.weights.col(findMorphTarget(m, "jawOpen")), p.weights.col(0));
  EXPECT_EQ(c.weights.col(findMorphTarget(m, "mouthSmile_L")), p.weights.col(1));
  EXPECT_EQ(c.weights.col(findMorphTarget(m, "mouthSmile_R")).norm(), 0.0);
  EXPECT_EQ(r.report.matched.size(), 4u);
  EXPECT_TRUE(contains(r.report.unmatchedChannels, "mouthSmlie_R"));
  EXPECT_TRUE(contains(r.report.unmatchedChannels, "HeadYaw"));
  EXPECT_TRUE(contains(r.report.unmatchedChannels, "cheekPuff"));
  ASSERT_TRUE(r.report.nearMisses.count("mouthSmlie_R"));
  EXPECT_EQ(r.report.nearMisses.at("mouthSmlie_R"), "mouthSmile_R");
  EXPECT_FALSE(r.report.nearMisses.count("HeadYaw"));
  EXPECT_TRUE(contains(r.report.undrivenShapes, "mouthSmile_R"));
  EXPECT_TRUE(contains(r.report.undrivenShapes, "eyeBlink_R"));
  EXPECT_FALSE(contains(r.report.undrivenShapes, "jawOpen"));
  // The suggestion keeps to the channel's side (eyeBlink_L is as near in letters, but another shape).
  const DriveResult r2 = drivePerformance(scene, take({"jawOpen", "eyeBlnk_R"}, 3));
  EXPECT_EQ(r2.report.nearMisses.at("eyeBlnk_R"), "eyeBlink_R");
  const DriveResult r3 = drivePerformance(scene, take({"jawOpen", "eyeBlink_Right"}, 3));  // 'Right' after '_'
  EXPECT_EQ(r3.report.matched.size(), 2u);
}

TEST(Performance, AChannelDrivesBothHalvesOfASplitShape) {
  Scene scene = test::sampleHead().scene;
  MeshPart& m = scene.meshes[0];
  const int brow = findMorphTarget(m, "browInnerUp");
  const SplitResult halves = splitShape(m.positions, m.morphTargets[static_cast<size_t>(brow)]);
  m.morphTargets.erase(m.morphTargets.begin() + brow);
  scene.animations.clear();
  setMorphTargets(scene, 0, {halves.left, halves.right});
  const Performance p = take({"browInnerUp", "jawOpen"}, 10);
  const DriveResult r = drivePerformance(scene, p);
  const MorphChannel& c = r.clip.morphChannels[0];
  EXPECT_EQ(c.weights.col(findMorphTarget(scene.meshes[0], "browInnerUp_L")), p.weights.col(0));
  EXPECT_EQ(c.weights.col(findMorphTarget(scene.meshes[0], "browInnerUp_R")), p.weights.col(0));
  ASSERT_EQ(r.report.matched.size(), 2u);
  EXPECT_EQ(r.report.matched[0].shapes.size(), 2u);
}

TEST(Performance, GainSmoothingAndResampling) {
  const Scene& scene = test::sampleHead().scene;
  Performance p = take({"jawOpen", "eyeBlink_L"}, 61);
  for (int f = 0; f < 61; ++f) p.weights(f, 1) = f < 30 ? 0.0 : 1.0;  // a step
  DriveOptions o;
  o.gains = {{"JawOpen", 2.0}, {"tongueOut", 3.0}};
  o.smooth = 2.0 / 30.0;
  const DriveResult r = drivePerformance(scene, p, o);
  const MeshPart& m = scene.meshes[0];
  const Eigen::VectorXd blink = r.clip.morphChannels[0].weights.col(findMorphTarget(m, "eyeBlink_L"));
  for (Eigen::Index k = 1; k < blink.size(); ++k) EXPECT_GE(blink(k), blink(k - 1) - 1e-12);
  EXPECT_GT(blink(29), 0.05);  // the step is softened
  EXPECT_LT(blink(30), 0.95);
  EXPECT_NEAR(blink(0), 0.0, 1e-9);
  EXPECT_NEAR(blink(60), 1.0, 1e-9);
  const Eigen::VectorXd jaw = r.clip.morphChannels[0].weights.col(findMorphTarget(m, "jawOpen"));
  EXPECT_GT(jaw.maxCoeff(), 1.5);  // gain 2 on a 0..1 channel
  EXPECT_EQ(r.report.unusedGains, std::vector<std::string>{"tongueOut"});
  // Constant channels stay constant under smoothing.
  Performance flat = take({"jawOpen"}, 20);
  flat.weights.setConstant(0.3);
  DriveOptions s;
  s.smooth = 0.2;
  EXPECT_LT((drivePerformance(scene, flat, s).clip.morphChannels[0].weights.col(findMorphTarget(m, "jawOpen")).array() - 0.3)
                .abs()
                .maxCoeff(),
            1e-12);
  // Resampled at 60 fps: twice the keys, the same curve.
  DriveOptions f;
  f.fps = 60.0;
  const DriveResult dense = drivePerformance(scene, p, f);
  EXPECT_EQ(dense.report.frames, 121);
  const Eigen::VectorXd dj = dense.clip.morphChannels[0].weights.col(findMorphTarget(m, "jawOpen"));
  for (int k = 0; k < 61; ++k) EXPECT_NEAR(dj(2 * k), p.weights(k, 0), 1e-12);
  EXPECT_NEAR(dj(1), 0.5 * (p.weights(0, 0) + p.weights(1, 0)), 1e-12);
}

TEST(Performance, CorrectivesFollowTheirDrivers) {
  Scene scene = test::sampleHead().scene;
  MeshPart& m = scene.meshes[0];
  addCorrectiveShape(scene, 0, "fix", {"jawOpen", "mouthSmile_L"}, m.positions);
  const DriveResult r = drivePerformance(scene, take({"jawOpen", "mouthSmile_L", "fix"}, 12));
  const MorphChannel& c = r.clip.morphChannels[0];
  const int fix = findMorphTarget(scene.meshes[0], "fix"), a = findMorphTarget(scene.meshes[0], "jawOpen"),
            b = findMorphTarget(scene.meshes[0], "mouthSmile_L");
  for (Eigen::Index k = 0; k < c.weights.rows(); ++k) EXPECT_DOUBLE_EQ(c.weights(k, fix), c.weights(k, a) * c.weights(k, b));
  EXPECT_EQ(r.report.combinationShapes, std::vector<std::string>{"fix"});
}

TEST(Performance, RefusesBadTakesAndOptions) {
  const Scene& scene = test::sampleHead().scene;
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 0)), InvalidInput);
  EXPECT_THROW((void)drivePerformance(scene, take({}, 5)), InvalidInput);
  EXPECT_THROW((void)drivePerformance(scene, take({"HeadYaw", "HeadRoll"}, 5)), InvalidInput);  // drives nothing
  Performance nan = take({"jawOpen"}, 5);
  nan.weights(2, 0) = std::nan("");
  EXPECT_THROW((void)drivePerformance(scene, nan), InvalidInput);
  Performance back = take({"jawOpen"}, 5);
  back.times[3] = back.times[1];
  EXPECT_THROW((void)drivePerformance(scene, back), InvalidInput);
  DriveOptions o;
  o.smooth = -1.0;
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 5), o), InvalidInput);
  o = {};
  o.fps = -30.0;
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 5), o), InvalidInput);
  o = {};
  o.mesh = 1;  // an eyeball: no shapes
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 5), o), InvalidInput);
  o.mesh = 7;
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 5), o), InvalidInput);
  o = {};
  o.gains = {{"jawOpen", std::numeric_limits<double>::infinity()}};
  EXPECT_THROW((void)drivePerformance(scene, take({"jawOpen"}, 5), o), InvalidInput);
  // A take spanning 1e19 s, resampled at 1 fps: past the key limit, said so (the count does not fit
  // an integer; it once was cast to one).
  Performance endless = take({"jawOpen"}, 2);
  endless.times[1] = 1e19;
  o = {};
  o.fps = 1.0;
  try {
    (void)drivePerformance(scene, endless, o);
    ADD_FAILURE() << "a 1e19 s take was resampled";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("limit of 10,000,000 keys"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mien
