// The automatic rig on real heads (label real-data): the ICT-FaceKit neutral (26,719 vertices, with
// eyeballs, teeth, gums, tongue, lashes as separate pieces; its 68 Multi-PIE landmarks named as
// mien-face-25) and the LeePerrySmith bust (neck and shoulders, no landmarks).
#include "core/io/scene_io.h"
#include "core/rig/auto_rig.h"
#include "core/rig/rig_clips.h"
#include "core/rig/skinning.h"
#include "tests/core/rig/rig_test_support.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

namespace mien {

namespace {
// Multi-PIE 68 (0-based; 36-41 the subject's right eye, 42-47 the left) -> mien-face-25.
const std::map<std::string, int>& multiPieNames() {
  static const std::map<std::string, int> names{{"eye_outer_R", 36},
                                                {"eye_inner_R", 39},
                                                {"eyelid_upper_R", 37},
                                                {"eyelid_lower_R", 41},
                                                {"eye_inner_L", 42},
                                                {"eye_outer_L", 45},
                                                {"eyelid_upper_L", 44},
                                                {"eyelid_lower_L", 46},
                                                {"mouth_corner_R", 48},
                                                {"mouth_corner_L", 54},
                                                {"lip_upper", 51},
                                                {"lip_lower", 57},
                                                {"nose_tip", 30},
                                                {"nose_wing_R", 31},
                                                {"nose_wing_L", 35},
                                                {"nose_bridge", 27},
                                                {"chin", 8},
                                                {"brow_outer_R", 17},
                                                {"brow_inner_R", 21},
                                                {"brow_inner_L", 22},
                                                {"brow_outer_L", 26},
                                                {"jaw_angle_R", 3},
                                                {"jaw_angle_L", 13},
                                                {"earlobe_R", 0},
                                                {"earlobe_L", 16}};
  return names;
}

std::vector<Landmark> ictLandmarks() {
  std::ifstream in(test::sharedData("ict-facekit/vertex_indices.json"));
  const auto j = nlohmann::json::parse(in);
  const std::vector<int> ids = j["idx_to_landmark_verts"].get<std::vector<int>>();
  std::vector<Landmark> out;
  for (const auto& [name, k] : multiPieNames()) out.push_back({name, ids.at(static_cast<size_t>(k)), Vec3::Zero()});
  return out;
}

}  // namespace

TEST(RealRig, IctHeadGetsEyeJawAndFacialBonesWithEveryPieceBound) {
  const Scene ict = importScene(test::sharedData("ict-facekit/generic_neutral_mesh.obj")).scene;
  const std::vector<Landmark> marks = ictLandmarks();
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
