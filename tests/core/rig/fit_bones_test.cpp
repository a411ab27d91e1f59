#include "core/rig/fit_bones.h"

#include "core/base/errors.h"
#include "core/rig/auto_rig.h"
#include "core/rig/skinning.h"
#include "core/sample/sample_head.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>

namespace mien {

namespace {
SampleHead sampleWithShapes() {
  SampleHeadOptions o;
  o.rig = false;
  return makeSampleHead(o);
}
const MatrixX3d& shape(const MeshPart& m, const std::string& name) {
  for (const auto& t : m.morphTargets)
    if (t.name == name) return t.deltas;
  throw std::runtime_error("no shape " + name);
}
}  // namespace

TEST(FitBones, RecoversAPoseTheRigMadeAndLeavesAStillFaceStill) {
  const SampleHead head = sampleWithShapes();
  const AutoRigResult r = autoRig(head.scene, head.landmarks);
  const MeshPart& skin = r.scene.meshes[0];
  // A pose of the rig itself: the jaw open 15 degrees and a cheek bone moved.
  std::vector<Affine3> local = bindLocals(r.scene.skeleton);
  local[static_cast<size_t>(r.jawJoint)] =
      local[static_cast<size_t>(r.jawJoint)] * Affine3(Eigen::AngleAxisd(0.26, Vec3::UnitX()));
  local[static_cast<size_t>(r.facialJoints[3])].pretranslate(Vec3(0.2, -0.1, 0.1));
  const MatrixX3d posed = skinPositions(skin, r.scene.skeleton, globalPose(r.scene.skeleton, local));
  const BoneFitResult fit = fitBonesToShape(skin, r.scene.skeleton, posed - skin.positions);
  std::cout << "rig-made pose: RMS " << fit.rms << " of a motion RMS " << fit.motionRms << "\n";
  EXPECT_LT(fit.rms, 0.02 * fit.motionRms);
  const BoneFitResult still = fitBonesToShape(skin, r.scene.skeleton, MatrixX3d::Zero(skin.vertexCount(), 3));
  EXPECT_LT(still.rms, 1e-6);
  EXPECT_THROW((void)fitBonesToShape(skin, r.scene.skeleton, MatrixX3d::Zero(3, 3)), InvalidInput);
  MeshPart bare = skin;
  bare.skin = {};
  EXPECT_THROW((void)fitBonesToShape(bare, r.scene.skeleton, MatrixX3d::Zero(skin.vertexCount(), 3)), InvalidInput);
}

TEST(FitBones, ReproducesTheSampleExpressionsBetterWithMoreBones) {
  const SampleHead head = sampleWithShapes();
  std::cout << "bones | RMS / motion RMS per expression (jawOpen, mouthSmile_L, eyeBlink_L, browInnerUp)\n";
  std::vector<double> smile;
  for (int bones : {8, 32, 96}) {
    AutoRigOptions o;
    o.bones = bones;
    const AutoRigResult r = autoRig(head.scene, head.landmarks, o);
    const MeshPart& skin = r.scene.meshes[0];
    std::cout << bones;
    for (const char* name : {"jawOpen", "mouthSmile_L", "eyeBlink_L", "browInnerUp"}) {
      const BoneFitResult f = fitBonesToShape(skin, r.scene.skeleton, shape(skin, name));
      const double relative = f.rms / f.motionRms;
      std::cout << " | " << relative;
      EXPECT_LE(relative, 1.0) << name << " with " << bones << " bones";  // never worse than not moving
      if (std::string(name) == "jawOpen" && bones >= 32) {
        EXPECT_LT(relative, 0.5) << bones;  // the jaw and the bones under it carry most of it
      }
      if (std::string(name) == "mouthSmile_L") smile.push_back(relative);
    }
    std::cout << "\n";
  }
  EXPECT_LT(smile.back(), smile.front());
}

}  // namespace mien
