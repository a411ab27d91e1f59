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

}  // namespace mien
