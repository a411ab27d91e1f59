// Baking tears for export: the drop's fall carried by a joint gives the same world positions as the
// fall baked into its shapes; tears that follow the head's clip stay on the moving skin (and would not
// without following) and join that clip; bad input is refused.
#include "core/tears/tear_bake.h"

#include "core/base/errors.h"
#include "core/rig/skinning.h"
#include "core/sample/sample_head.h"
#include "core/spatial/triangle_index.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
const SampleHead& head() { return test::sampleHead(); }
int landmark(const char* name) { return test::sampleLandmark(name); }
int meshIndex(const Scene& s, const std::string& name) {
  for (size_t i = 0; i < s.meshes.size(); ++i)
    if (s.meshes[i].name == name) return static_cast<int>(i);
  return -1;
}
const Animation& clipNamed(const Scene& s, const std::string& name) {
  for (const Animation& a : s.animations)
    if (a.name == name) return a;
  throw std::runtime_error("no clip " + name);
}
}  // namespace

TEST(TearBake, TheDropsFallAsJointMotionPlacesItWhereTheBakedFallDoes) {
  TearBakeOptions o;
  o.shed = false;
  o.settings.frames = 24;
  o.settings.dropMotion = DropMotion::Joint;
  const TearBakeResult jointed = bakeTears(head().scene, landmark("eyelid_lower_L"), o);
  o.settings.dropMotion = DropMotion::Baked;
  const TearBakeResult baked = bakeTears(head().scene, landmark("eyelid_lower_L"), o);
  const int a = meshIndex(jointed.scene, "tear_drop_L"), b = meshIndex(baked.scene, "tear_drop_L");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const int joint = jointed.scene.skeleton.find("tear_drop_L_fall");
  ASSERT_GE(joint, 0);
  EXPECT_EQ(jointed.scene.skeleton.joints[static_cast<size_t>(joint)].parent, head().scene.skeleton.find("root"));
  EXPECT_FALSE(jointed.scene.meshes[static_cast<size_t>(a)].skin.empty());
  EXPECT_TRUE(baked.scene.meshes[static_cast<size_t>(b)].skin.empty());
  EXPECT_EQ(baked.scene.skeleton.find("tear_drop_L_fall"), -1);
  const Animation& ca = clipNamed(jointed.scene, "tears");
  const Animation& cb = clipNamed(baked.scene, "tears");
  double lowest = 0.0, firstLow = 0.0;
  for (int f = 0; f < 24; ++f) {
    const double t = f / 24.0;
    const MatrixX3d pa = animatedPositions(jointed.scene, a, ca, t);
    const MatrixX3d pb = animatedPositions(baked.scene, b, cb, t);
    ASSERT_EQ(pa.rows(), pb.rows());
    EXPECT_LT((pa - pb).cwiseAbs().maxCoeff(), 1e-6 * head().scene.bounds().diagonal()) << "frame " << f;
    if (f == 0) firstLow = pa.col(1).minCoeff();
    lowest = pa.col(1).minCoeff();
  }
  EXPECT_LT(lowest, firstLow - 0.01 * head().scene.bounds().diagonal());  // it fell
  // In the jointed bake the shapes hold no fall: the drop's morph deltas stay small next to the fall.
  const auto& shapes = jointed.scene.meshes[static_cast<size_t>(a)].morphTargets;
  const auto& fallen = baked.scene.meshes[static_cast<size_t>(b)].morphTargets;
  EXPECT_LT(shapes.back().deltas.col(1).cwiseAbs().maxCoeff(), 0.5 * fallen.back().deltas.col(1).cwiseAbs().maxCoeff());
}

TEST(TearBake, TheDropFallsStraightDownInFrontOfTheSkinNeverIntoIt) {
  const MeshPart& skin = head().scene.meshes[0];
  const MatrixX3i triangles = skin.faces.triangulate();
  const TriangleIndex surface(skin.positions, triangles);
  for (const char* eye : {"eyelid_lower_L", "eye_outer_R"}) {
    TearSpec spec;
    spec.kind = TearKind::Drip;
    spec.start = landmark(eye);
    const TearAnimator drop(skin, spec);
    const double speed = drop.travel(1.0);
    ASSERT_GT(speed, 0.0);
    EXPECT_NEAR(drop.travel(0.5), 0.5 * speed, 1e-9 * speed);  // the printed λ·t
    const Vec3 first = drop.origin(skin.positions);
    const double lift = surface.closestPoint(first).distance;
    EXPECT_GT(lift, 0.0) << eye;
    // Down the whole height of the head: always lower, never sideways, never back in, never inside.
    const double height = skin.positions.col(1).maxCoeff() - skin.positions.col(1).minCoeff();
    Vec3 previous = first;
    double out = 0.0;
    for (int k = 1; k <= 60; ++k) {
      const Vec3 at = drop.dropPlace(k * height / speed / 60.0, skin.positions);
      EXPECT_LT(at.y(), previous.y());
      const Vec3 step = at - first;
      const Vec3 level(step.x(), 0.0, step.z());
      EXPECT_GE(level.norm(), out - 1e-9);  // it moves out, never back
      out = level.norm();
      const SurfaceHit hit = surface.closestPoint(at);
      const Vec3 a = skin.positions.row(triangles(hit.point.face, 0)).transpose();
      const Vec3 b = skin.positions.row(triangles(hit.point.face, 1)).transpose();
      const Vec3 c = skin.positions.row(triangles(hit.point.face, 2)).transpose();
      EXPECT_GT((at - hit.position).dot((b - a).cross(c - a)), 0.0) << eye << " step " << k;  // in front of the skin
      EXPECT_GT(hit.distance, 0.5 * lift) << eye << " step " << k;
      previous = at;
    }
  }
  // The mesh goes with it.
  TearSpec spec;
  spec.kind = TearKind::Drip;
  spec.start = landmark("eyelid_lower_L");
  const TearAnimator drop(skin, spec);
  const MeshPart m = drop.at(1.0, skin.positions);
  EXPECT_LT(m.positions.col(1).mean(), drop.at(0.0, skin.positions).positions.col(1).mean() - 0.5 * drop.travel(1.0));
}

TEST(TearBake, TearsThatFollowTheHeadsClipStayOnTheMovingSkinAndJoinTheClip) {
  const Scene& scene = head().scene;
  ASSERT_TRUE(clipMovesMesh(scene, 0, clipNamed(scene, "demo")));
  TearBakeOptions o;
  o.settings.frames = 0;  // the clip's length
  o.settings.fps = 15.0;
  o.settings.follow = "demo";
  const TearBakeResult r = bakeTears(scene, landmark("eyelid_lower_L"), o);
  EXPECT_EQ(r.scene.animations.size(), scene.animations.size());  // no clip of their own
  const Animation& clip = clipNamed(r.scene, "demo");
  EXPECT_EQ(r.frames, static_cast<int>(std::ceil(clipNamed(scene, "demo").duration() * 15.0 - 1e-9)) + 1);
  const int shed = meshIndex(r.scene, "tear_shed_L");
  ASSERT_GE(shed, 0);
  TearBakeOptions still = o;
  still.settings.follow.clear();
  still.settings.frames = r.frames;
  const TearBakeResult rest = bakeTears(scene, landmark("eyelid_lower_L"), still);
  const MatrixX3i triangles = scene.meshes[0].faces.triangulate();
  const double diagonal = scene.bounds().diagonal();
  double worstFollowing = 0.0, worstStill = 0.0;
  for (int f = 0; f < r.frames; f += 3) {
    const double t = f / 15.0;
    const TriangleIndex skin(animatedPositions(scene, 0, clipNamed(scene, "demo"), t), triangles);
    const MatrixX3d following = animatedPositions(r.scene, shed, clip, t);
    const MatrixX3d standing = animatedPositions(rest.scene, shed, clipNamed(rest.scene, "tears"), t);
    const Eigen::Index n = following.rows() / 2;  // the base vertices lie on the skin
    for (Eigen::Index v = 0; v < n; ++v) {
      worstFollowing = std::max(worstFollowing, skin.closestPoint(following.row(v).transpose()).distance);
      worstStill = std::max(worstStill, skin.closestPoint(standing.row(v).transpose()).distance);
    }
  }
  EXPECT_LT(worstFollowing, 3.0 * r.baseLift + 1e-4 * diagonal);
  EXPECT_GT(worstStill, 10.0 * worstFollowing);  // the head turns away from a tear left behind
}

TEST(TearBake, SeveralTearsEachGetAMeshAndBadInputIsRefused) {
  const Scene& scene = head().scene;
  TearSpec left, right, drop;
  left.start = landmark("eyelid_lower_L");
  right.start = landmark("eyelid_lower_R");
  right.side = "R";
  drop.kind = TearKind::Drip;
  drop.start = landmark("eye_outer_R");
  drop.side = "R";
  TearBakeSettings s;
  s.frames = 6;
  const TearBakeResult r = bakeTears(scene, {left, right, drop}, s);
  for (const char* name : {"tear_shed_L", "tear_shed_R", "tear_drop_R"}) {
    const int m = meshIndex(r.scene, name);
    ASSERT_GE(m, 0) << name;
    EXPECT_EQ(r.scene.meshes[static_cast<size_t>(m)].morphTargets.size(), 6u);
    EXPECT_EQ(r.scene.meshes[static_cast<size_t>(m)].material.name, "tear_water");
  }
  EXPECT_EQ(clipNamed(r.scene, "tears").morphChannels.size(), 3u);
  EXPECT_THROW((void)bakeTears(scene, {}, s), InvalidInput);
  EXPECT_THROW((void)bakeTears(scene, {left, left}, s), InvalidInput);  // one name twice
  TearSpec clash = left;
  clash.name = "head";
  EXPECT_THROW((void)bakeTears(scene, {clash}, s), InvalidInput);
  TearSpec outside = left;
  outside.start = scene.meshes[0].vertexCount();
  EXPECT_THROW((void)bakeTears(scene, {outside}, s), InvalidInput);
  TearSpec badDrop = drop;
  badDrop.dropScale = -1.0;
  EXPECT_THROW((void)bakeTears(scene, {badDrop}, s), InvalidInput);
  badDrop = drop;
  badDrop.dropT0 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)bakeTears(scene, {badDrop}, s), InvalidInput);
  TearBakeSettings bad = s;
  bad.follow = "no such clip";
  EXPECT_THROW((void)bakeTears(scene, {left}, bad), InvalidInput);
  bad = s;
  bad.frames = 0;  // without a clip to follow, no length to take
  EXPECT_THROW((void)bakeTears(scene, {left}, bad), InvalidInput);
  bad = s;
  bad.fps = 0.0;
  EXPECT_THROW((void)bakeTears(scene, {left}, bad), InvalidInput);
  Scene still = scene;
  still.animations.front().morphChannels.clear();
  still.animations.front().jointChannels.clear();
  bad = s;
  bad.follow = still.animations.front().name;
  EXPECT_THROW((void)bakeTears(still, {left}, bad), InvalidInput);  // a clip that does not move the skin
}

}  // namespace mien

namespace mien {

// The bake's size is counted before its work: more tears than the limit, or more weight keys (tears
// times frames squared, one shape per frame each) are refused naming the limit; at each limit the
// work begins (here it is cancelled at its first step).
TEST(TearBake, TearsAndFramesPastTheLimitsAreRefusedBeforeTheWork) {
  const Scene& scene = head().scene;
  TearSpec one;
  one.start = landmark("eyelid_lower_L");
  const auto tearsOf = [&](int n) {
    std::vector<TearSpec> out(static_cast<size_t>(n), one);
    for (int k = 0; k < n; ++k) out[static_cast<size_t>(k)].name = "tear" + std::to_string(k);
    return out;
  };
  const auto expect = [&](const std::vector<TearSpec>& tears, int frames, const char* says) {
    TearBakeSettings s;
    s.frames = frames;
    Progress stop;
    stop.cancel();
    try {
      (void)bakeTears(scene, tears, s, &stop);
      ADD_FAILURE() << "baked " << tears.size() << " tears of " << frames << " frames";
    } catch (const Cancelled&) {
      EXPECT_EQ(says, nullptr) << tears.size() << " tears of " << frames << " frames were not refused";
    } catch (const InvalidInput& e) {
      ASSERT_NE(says, nullptr) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  expect(tearsOf(1000), 1, nullptr);
  expect(tearsOf(1001), 1, "limit of 1000");
  expect(tearsOf(1), 5000, nullptr);  // 25 million weight keys
  expect(tearsOf(1), 5001, "limit of 25000000");
  expect(tearsOf(4), 2501, "limit of 25000000");
}

}  // namespace mien
