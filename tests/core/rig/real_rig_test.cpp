// The automatic rig on real heads (label real-data): the ICT-FaceKit neutral (26,719 vertices, with
// eyeballs, teeth, gums, tongue, lashes as separate pieces; its 68 Multi-PIE landmarks named as
// mien-face-25) and the LeePerrySmith bust (neck and shoulders, no landmarks).
#include "core/io/scene_io.h"
#include "core/rig/auto_rig.h"
#include "core/rig/rig_clips.h"
#include "core/rig/skinning.h"
#include "tests/core/rig/rig_test_support.h"
#include "tests/support/fixtures.h"
#include "tests/support/ict_landmarks.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

namespace mien {

namespace {
std::vector<Landmark> ictLandmarks(const Scene& ict) {
  return test::ictLandmarks(test::sharedData("ict-facekit/vertex_indices.json"), ict.meshes.front().positions);
}
}  // namespace

TEST(RealRig, IctHeadGetsEyeJawAndFacialBonesWithEveryPieceBound) {
  const Scene ict = importScene(test::sharedData("ict-facekit/generic_neutral_mesh.obj")).scene;
  const std::vector<Landmark> marks = ictLandmarks(ict);
  const auto start = std::chrono::steady_clock::now();
  const AutoRigResult r = autoRig(ict, marks);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "ICT: " << ict.totalVertices() << " vertices rigged in " << seconds << " s, " << r.scene.skeleton.joints.size()
            << " joints, " << r.parts.size() << " separate pieces:";
  std::map<std::string, int> bindings;
  for (const BoundPart& p : r.parts) ++bindings[p.binding];
  for (const auto& [b, n] : bindings) std::cout << " " << n << " to " << b;
  std::cout << "\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  EXPECT_TRUE(r.frameFromLandmarks);
  EXPECT_GT(r.up.dot(Vec3::UnitY()), 0.9);
  EXPECT_GT(r.front.dot(Vec3::UnitZ()), 0.9);
  ASSERT_GE(r.jawJoint, 0);
  ASSERT_GE(r.eyeJoints[0], 0);
  ASSERT_GE(r.eyeJoints[1], 0);
  EXPECT_GE(bindings["eye_L"], 1);
  EXPECT_GE(bindings["eye_R"], 1);
  EXPECT_GE(bindings["jaw"] + bindings["head"] + bindings["skin"], 3);  // teeth, gums, tongue, lashes ...
  // The eye bones sit at the left and right of the face, near the eye landmarks' height.
  const auto bind = r.scene.skeleton.globalBind();
  const Vec3 eyeL = bind[static_cast<size_t>(r.eyeJoints[0])].translation(),
             eyeR = bind[static_cast<size_t>(r.eyeJoints[1])].translation();
  EXPECT_GT(eyeL.x(), 1.0);
  EXPECT_LT(eyeR.x(), -1.0);
  test::expectValidWeights(r.scene);
  // The head bone turns everything above the neck; the jaw opens the chin.
  const Skeleton& sk = r.scene.skeleton;
  std::vector<Affine3> local = bindLocals(sk);
  local[static_cast<size_t>(r.jawJoint)] =
      local[static_cast<size_t>(r.jawJoint)] * Affine3(Quat(Eigen::AngleAxisd(0.3, r.up.cross(r.front))));
  const MatrixX3d opened = skinPositions(r.scene.meshes[0], sk, globalPose(sk, local));
  int chin = -1;
  for (const auto& l : marks)
    if (l.name == "chin") chin = l.vertex;
  EXPECT_LT(opened(chin, 1), ict.meshes[0].positions(chin, 1) - 1.0);
}

TEST(RealRig, LeePerrySmithBustWithoutLandmarks) {
  const Scene bust = importScene(test::sharedData("leeperrysmith/LeePerrySmith.obj")).scene;
  const AutoRigResult r = autoRig(bust, {});
  std::cout << "LeePerrySmith: " << bust.totalVertices() << " vertices rigged in " << r.seconds << " s, "
            << r.scene.skeleton.joints.size() << " joints\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  const auto bind = r.scene.skeleton.globalBind();
  const Vec3 neck = bind[static_cast<size_t>(r.neckJoint)].translation(),
             head = bind[static_cast<size_t>(r.headJoint)].translation();
  EXPECT_GT(head.y(), neck.y());
  EXPECT_GT(r.neckDirection.dot(Vec3::UnitY()), 0.7);
  // The facial bones are in front of the head joint (the face looks along +Z).
  for (int f : r.facialJoints) EXPECT_GT(bind[static_cast<size_t>(f)].translation().z(), head.z());
  test::expectValidWeights(r.scene);
}

}  // namespace mien
