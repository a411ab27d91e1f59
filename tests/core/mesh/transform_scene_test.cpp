#include "core/mesh/transform_scene.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mien {

TEST(TransformScene, ZUpTurnsToYUpAndBack) {
  const Mat3 r = upAxisRotation(UpAxis::Z, UpAxis::Y);
  EXPECT_TRUE((r * Vec3(0, 0, 1)).isApprox(Vec3(0, 1, 0)));   // up stays up
  EXPECT_TRUE((r * Vec3(0, -1, 0)).isApprox(Vec3(0, 0, 1)));  // a Z-up file's front (-Y) becomes +Z
  EXPECT_TRUE((r * Vec3(1, 0, 0)).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE((upAxisRotation(UpAxis::Y, UpAxis::Z) * r).isIdentity());
  EXPECT_TRUE(upAxisRotation(UpAxis::Y, UpAxis::Y).isIdentity());
}

TEST(TransformScene, MeshesMorphsAndSkeletonMoveTogether) {
  const Scene before = test::riggedColumn();
  Scene after = before;
  const double s = 2.5;
  const Mat3 r = upAxisRotation(UpAxis::Z, UpAxis::Y);
  transformScene(after, s, r);
  const MeshPart& a = before.meshes[0];
  const MeshPart& b = after.meshes[0];
  for (Eigen::Index v = 0; v < a.positions.rows(); ++v)
    EXPECT_TRUE(b.positions.row(v).transpose().isApprox(s * r * a.positions.row(v).transpose()));
  EXPECT_TRUE(b.morphTargets[0].deltas.isApprox(a.morphTargets[0].deltas * (s * r).transpose()));
  // The skeleton is conjugated: every bind transform becomes S G S^-1, with no scale in the joints.
  const auto ga = before.skeleton.globalBind(), gb = after.skeleton.globalBind();
  Affine3 S = Affine3::Identity();
  S.linear() = s * r;
  for (size_t j = 0; j < ga.size(); ++j) {
    EXPECT_TRUE(gb[j].matrix().isApprox((S * ga[j] * S.inverse()).matrix(), 1e-12)) << "joint " << j;
    EXPECT_TRUE(after.skeleton.joints[j].scale.isApprox(before.skeleton.joints[j].scale));
  }
  // Animation keys too: a translation key lands where the transformed scene expects it.
  const auto& ka = before.animations[0].jointChannels[0];
  const auto& kb = after.animations[0].jointChannels[0];
  for (size_t k = 0; k < ka.translations.size(); ++k) EXPECT_TRUE(kb.translations[k].isApprox(s * r * ka.translations[k]));
  EXPECT_NO_THROW(validateScene(after));
}

TEST(TransformScene, RejectsBadScaleAndNonRotations) {
  Scene scene = test::riggedColumn();
  const Scene copy = scene;
  EXPECT_THROW(transformScene(scene, 0.0, Mat3::Identity()), InvalidInput);
  EXPECT_THROW(transformScene(scene, -1.0, Mat3::Identity()), InvalidInput);
  EXPECT_THROW(transformScene(scene, std::nan(""), Mat3::Identity()), InvalidInput);
  EXPECT_THROW(transformScene(scene, 1.0, Mat3(Eigen::Vector3d(1, 1, -1).asDiagonal())), InvalidInput);
  EXPECT_THROW(transformScene(scene, 1.0, Mat3(2.0 * Mat3::Identity())), InvalidInput);
  EXPECT_TRUE(scene.meshes[0].positions == copy.meshes[0].positions);  // nothing changed
}

}  // namespace mien
