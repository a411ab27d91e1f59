#include "core/mesh/scene.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {

TEST(Scene, GlobalBindComposesParents) {
  const Scene s = test::riggedColumn();
  const auto g = s.skeleton.globalBind();
  EXPECT_TRUE(g[2].translation().isApprox(Vec3(0, 4, 0)));
  EXPECT_EQ(s.skeleton.find("mid"), 1);
  EXPECT_EQ(s.skeleton.find("nope"), -1);
  EXPECT_DOUBLE_EQ(s.animations[0].duration(), 1.0);
  EXPECT_EQ(s.animations[0].channelCount(), 2);
}

TEST(Scene, ValidateCatchesInconsistencies) {
  EXPECT_NO_THROW(validateScene(test::riggedColumn()));
  {
    Scene s = test::riggedColumn();
    s.meshes[0].morphTargets[0].deltas.resize(3, 3);
    EXPECT_THROW(validateScene(s), InvalidInput);
  }
  {
    Scene s = test::riggedColumn();
    s.meshes[0].skin.joints[0] = 9;
    EXPECT_THROW(validateScene(s), InvalidInput);
  }
  {
    Scene s = test::riggedColumn();
    s.animations[0].jointChannels[0].times[3] = 0.0;
    EXPECT_THROW(validateScene(s), InvalidInput);
  }
  {
    Scene s = test::riggedColumn();
    s.skeleton.joints[0].parent = 2;
    EXPECT_THROW(validateScene(s), InvalidInput);
  }
  {
    Scene s = test::riggedColumn();
    s.meshes[0].faces.indices[0] = 1000;
    EXPECT_THROW(validateScene(s), InvalidInput);
  }
}

TEST(Scene, SetMorphTargetsReplacesByNameAndKeepsTheWeightChannelsMeaningful) {
  Scene s = test::riggedColumn();
  MeshPart& m = s.meshes[0];
  ASSERT_FALSE(m.morphTargets.empty());
  const std::string first = m.morphTargets[0].name;
  const auto before = static_cast<Eigen::Index>(m.morphTargets.size());
  // A channel on the mesh: weight 0.5 on the first target at every key.
  MorphChannel c;
  c.mesh = 0;
  c.times = {0.0, 1.0};
  c.weights = Eigen::MatrixXd::Zero(2, before);
  c.weights.col(0).setConstant(0.5);
  s.animations[0].morphChannels.push_back(c);
  const MatrixX3d ones = MatrixX3d::Ones(m.vertexCount(), 3);
  setMorphTargets(s, 0, {{first, ones}, {"added", 2.0 * ones}});
  ASSERT_EQ(static_cast<Eigen::Index>(s.meshes[0].morphTargets.size()), before + 1);
  EXPECT_EQ(s.meshes[0].morphTargets[0].name, first);
  EXPECT_EQ(s.meshes[0].morphTargets[0].deltas, ones);  // replaced in place
  EXPECT_EQ(s.meshes[0].morphTargets.back().name, "added");
  const MorphChannel& after = s.animations[0].morphChannels.back();
  ASSERT_EQ(after.weights.cols(), before + 1);
  EXPECT_DOUBLE_EQ(after.weights(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(after.weights(1, before), 0.0);
  EXPECT_NO_THROW(validateScene(s));
  // Wrong sizes and meshes are refused, and nothing changes.
  const Scene kept = s;
  EXPECT_THROW(setMorphTargets(s, 0, {{"bad", MatrixX3d::Ones(2, 3)}}), InvalidInput);
  EXPECT_THROW(setMorphTargets(s, 3, {{"x", ones}}), InvalidInput);
  EXPECT_EQ(s.meshes[0].morphTargets.size(), kept.meshes[0].morphTargets.size());
}

}  // namespace mien
