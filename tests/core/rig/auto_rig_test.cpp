#include "core/rig/auto_rig.h"

#include "core/base/errors.h"
#include "core/rig/rig_clips.h"
#include "core/rig/skinning.h"
#include "core/sample/sample_head.h"
#include "tests/core/rig/rig_test_support.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <map>
#include <numeric>
#include <regex>
#include <set>

namespace mien {

namespace {
SampleHead plainSample() {
  SampleHeadOptions o;
  o.rig = false;
  return makeSampleHead(o);
}

int joint(const Scene& s, const std::string& name) { return s.skeleton.find(name); }

// Local transforms with one joint turned about its own position.
std::vector<Affine3> turned(const Skeleton& skeleton, int j, const Quat& q) {
  std::vector<Affine3> local = bindLocals(skeleton);
  local[static_cast<size_t>(j)] = local[static_cast<size_t>(j)] * Affine3(q);
  return local;
}
}  // namespace

TEST(AutoRig, PlacesHeadNeckJawEyesAndFacialBonesOnTheSampleHead) {
  const SampleHead head = plainSample();
  const AutoRigResult r = autoRig(head.scene, head.landmarks);
  const Scene& s = r.scene;
  std::cout << "rigged in " << r.seconds << " s: " << s.skeleton.joints.size() << " joints; up " << r.up.transpose() << ", front "
            << r.front.transpose() << "\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  EXPECT_TRUE(r.frameFromLandmarks);
  EXPECT_GT(r.up.dot(Vec3::UnitY()), 0.95);
  EXPECT_GT(r.front.dot(Vec3::UnitZ()), 0.95);
  // The hierarchy: facial bones -> head (or jaw) -> neck -> root; 32 facial bones by default.
  const int rootJ = joint(s, "root"), neck = joint(s, "neck"), headJ = joint(s, "head"), jaw = joint(s, "jaw");
  ASSERT_GE(rootJ, 0);
  ASSERT_GE(jaw, 0);
  EXPECT_EQ(s.skeleton.joints[static_cast<size_t>(neck)].parent, rootJ);
  EXPECT_EQ(s.skeleton.joints[static_cast<size_t>(headJ)].parent, neck);
  EXPECT_EQ(s.skeleton.joints[static_cast<size_t>(jaw)].parent, headJ);
  ASSERT_EQ(r.facialJoints.size(), 32u);
  int underJaw = 0;
  for (int f : r.facialJoints) {
    const int p = s.skeleton.joints[static_cast<size_t>(f)].parent;
    EXPECT_TRUE(p == headJ || p == jaw);
    underJaw += p == jaw;
  }
  EXPECT_GT(underJaw, 0);
  EXPECT_LT(underJaw, 32);
  const auto bind = s.skeleton.globalBind();
  // The head joint sits above the neck joint; the neck bone leans no more than 30 degrees.
  const Vec3 neckAt = bind[static_cast<size_t>(neck)].translation(), headAt = bind[static_cast<size_t>(headJ)].translation();
  EXPECT_GT((headAt - neckAt).normalized().dot(Vec3::UnitY()), std::cos(30.0 * 3.14159265 / 180.0));
  // Eye bones at the eyeball centres.
  for (int e = 0; e < 2; ++e) {
    const int j = joint(s, e == 0 ? "eye_L" : "eye_R");
    ASSERT_GE(j, 0);
    const Vec3 truth = s.meshes[static_cast<size_t>(1 + e)].positions.colwise().mean().transpose();
    EXPECT_LT((bind[static_cast<size_t>(j)].translation() - truth).norm(), 0.01 * s.bounds().diagonal());
  }
  // The depth groups: face, middle, back, all non-empty.
  int counts[3] = {0, 0, 0};
  for (int g : r.depthGroup)
    if (g >= 0) ++counts[g];
  std::cout << "  depth groups " << counts[0] << " / " << counts[1] << " / " << counts[2] << "; k-means " << r.facial.iterations
            << " iterations, error " << r.facial.error << "\n";
  for (int g : counts) EXPECT_GT(g, 0);
  // Weights: every vertex of every mesh, non-negative, at most 4, summing to 1.
  test::expectValidWeights(s);
  // Every vertex has one leading joint; the eye bones lead exactly their eyeballs.
  const std::vector<int> leading = leadingJointCounts(s);
  EXPECT_EQ(std::accumulate(leading.begin(), leading.end(), 0), s.totalVertices());
  EXPECT_EQ(leading[static_cast<size_t>(r.eyeJoints[0])], s.meshes[1].vertexCount());
  EXPECT_EQ(leading[static_cast<size_t>(r.eyeJoints[1])], s.meshes[2].vertexCount());
  // The eyeballs are bound to their eye bones, and said so.
  ASSERT_EQ(r.parts.size(), 2u);
  EXPECT_EQ(r.parts[0].binding, "eye_L");
  EXPECT_EQ(r.parts[1].binding, "eye_R");
}

TEST(AutoRig, TheHeadTurnsEverythingTheJawOpensTheChinAndEachFacialBoneMovesItsGroup) {
  const SampleHead head = plainSample();
  AutoRigOptions o;
  o.weights = WeightMode::Rigid;
  const AutoRigResult r = autoRig(head.scene, head.landmarks, o);
  const Scene& s = r.scene;
  const MeshPart& skin = s.meshes[0];
  const auto bind = s.skeleton.globalBind();
  // Head turn: the top of the head and the eyeballs turn rigidly about the head joint.
  const Quat turn(Eigen::AngleAxisd(0.5, Vec3::UnitY()));
  const auto pose = globalPose(s.skeleton, turned(s.skeleton, r.headJoint, turn));
  const Vec3 pivot = bind[static_cast<size_t>(r.headJoint)].translation();
  Eigen::Index top = 0;
  skin.positions.col(1).maxCoeff(&top);
  const Vec3 p = skin.positions.row(top).transpose();
  EXPECT_LT((skinPositions(skin, s.skeleton, pose).row(top).transpose() - (turn * (p - pivot) + pivot)).norm(), 1e-9);
  const MatrixX3d eye = skinPositions(s.meshes[1], s.skeleton, pose);
  for (int v = 0; v < s.meshes[1].vertexCount(); v += 37) {
    const Vec3 q = s.meshes[1].positions.row(v).transpose();
    EXPECT_LT((eye.row(v).transpose() - (turn * (q - pivot) + pivot)).norm(), 1e-9);
  }
  // Jaw open: the chin moves down and back, the forehead does not move.
  const auto open = globalPose(s.skeleton, turned(s.skeleton, r.jawJoint, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()))));
  const MatrixX3d opened = skinPositions(skin, s.skeleton, open);
  const int chin = head.landmarks[16].vertex;  // "chin" in the sample's order
  ASSERT_EQ(head.landmarks[16].name, "chin");
  const int brow = head.landmarks[17].vertex;
  EXPECT_LT(opened(chin, 1), skin.positions(chin, 1) - 0.5);
  EXPECT_LT((opened.row(brow) - skin.positions.row(brow)).norm(), 1e-12);
  // A facial bone moved: its group's vertices move the same, the others not at all (rigid weights).
  const int g = 5;
  std::vector<Affine3> local = bindLocals(s.skeleton);
  local[static_cast<size_t>(r.facialJoints[g])].pretranslate(Vec3(0.1, 0.2, 0.3));
  const MatrixX3d moved = skinPositions(skin, s.skeleton, globalPose(s.skeleton, local));
  int inGroup = 0;
  for (int v = 0; v < skin.vertexCount(); ++v) {
    const double d = (moved.row(v) - skin.positions.row(v)).norm();
    if (r.facialGroup[static_cast<size_t>(v)] == g) {
      ++inGroup;
      EXPECT_NEAR(d, Vec3(0.1, 0.2, 0.3).norm(), 1e-9);
    } else {
      EXPECT_LT(d, 1e-12);
    }
  }
  EXPECT_GT(inGroup, 0);
}

TEST(AutoRig, IsReproducibleAndTheDensityOptionsPlaceMoreBonesWhereAsked) {
  const SampleHead head = plainSample();
  AutoRigOptions o;
  o.bones = 24;
  o.eyeDensity = 1.0;
  o.mouthDensity = 1.0;
  const AutoRigResult even = autoRig(head.scene, head.landmarks, o);
  const AutoRigResult again = autoRig(head.scene, head.landmarks, o);
  EXPECT_EQ(even.facial.labels, again.facial.labels);
  EXPECT_EQ(even.scene.meshes[0].skin.weights, again.scene.meshes[0].skin.weights);
  o.eyeDensity = 6.0;
  const AutoRigResult eyes = autoRig(head.scene, head.landmarks, o);
  // Bones near the eyes (within 0.35 of the eye distance of an eye centre).
  auto nearEyes = [&](const AutoRigResult& r) {
    const auto bind = r.scene.skeleton.globalBind();
    const Vec3 l = bind[static_cast<size_t>(r.eyeJoints[0])].translation(),
               rr = bind[static_cast<size_t>(r.eyeJoints[1])].translation();
    const double d = (l - rr).norm();
    int n = 0;
    for (int f : r.facialJoints) {
      const Vec3 at = bind[static_cast<size_t>(f)].translation();
      n += std::min((at - l).norm(), (at - rr).norm()) < 0.6 * d;
    }
    return n;
  };
  std::cout << "bones near the eyes: " << nearEyes(even) << " at density 1, " << nearEyes(eyes) << " at density 6\n";
  EXPECT_GT(nearEyes(eyes), nearEyes(even));
  o.bones = 48;
  EXPECT_EQ(autoRig(head.scene, head.landmarks, o).facialJoints.size(), 48u);
  // More depth groups from the dendrogram: a thinner facial mask at the front.
  auto maskSize = [](const AutoRigResult& r) { return std::count(r.depthGroup.begin(), r.depthGroup.end(), 0); };
  o.bones = 24;
  o.headGroups = 5;
  const AutoRigResult five = autoRig(head.scene, head.landmarks, o);
  EXPECT_LT(maskSize(five), maskSize(even));
  EXPECT_GT(maskSize(five), 24);
  o.headGroups = 2;
  EXPECT_THROW((void)autoRig(head.scene, head.landmarks, o), InvalidInput);
}

// The density slider's live step places the bones autoRig would place, and only re-places the face.
TEST(AutoRig, PlaceFacialBonesGivesAutoRigsBonesForAnyCount) {
  const SampleHead head = plainSample();
  AutoRigOptions o;
  o.bones = 20;
  const AutoRigResult r = autoRig(head.scene, head.landmarks, o);
  const Skeleton same = placeFacialBones(r, 20, o.kmeans);
  ASSERT_EQ(same.joints.size(), r.scene.skeleton.joints.size());
  for (size_t j = 0; j < same.joints.size(); ++j) {
    EXPECT_EQ(same.joints[j].name, r.scene.skeleton.joints[j].name);
    EXPECT_EQ(same.joints[j].parent, r.scene.skeleton.joints[j].parent);
    EXPECT_LT((same.joints[j].translation - r.scene.skeleton.joints[j].translation).norm(), 1e-9) << same.joints[j].name;
  }
  o.bones = 40;
  const AutoRigResult forty = autoRig(head.scene, head.landmarks, o);
  const Skeleton placed = placeFacialBones(r, 40, o.kmeans);
  ASSERT_EQ(placed.joints.size(), forty.scene.skeleton.joints.size());
  const auto a = placed.globalBind(), b = forty.scene.skeleton.globalBind();
  for (size_t j = 0; j < placed.joints.size(); ++j) {
    EXPECT_EQ(placed.joints[j].name, forty.scene.skeleton.joints[j].name);
    EXPECT_EQ(placed.joints[j].parent, forty.scene.skeleton.joints[j].parent);
    EXPECT_LT((a[j].translation() - b[j].translation()).norm(), 1e-9) << placed.joints[j].name;
  }
  // Fewer restarts (the live preview's choice) still give 40 bones on the mask, under the head or jaw.
  KMeansOptions quick = o.kmeans;
  quick.restarts = 2;
  const Skeleton fast = placeFacialBones(r, 40, quick);
  ASSERT_EQ(fast.joints.size(), placed.joints.size());
  for (size_t j = static_cast<size_t>(r.facialJoints.front()); j < fast.joints.size(); ++j)
    EXPECT_TRUE(fast.joints[j].parent == r.headJoint || fast.joints[j].parent == r.jawJoint);
  EXPECT_THROW((void)placeFacialBones(r, 0), InvalidInput);
  EXPECT_THROW((void)placeFacialBones(r, static_cast<int>(r.facialPoints.rows()) + 1), InvalidInput);
  EXPECT_THROW((void)placeFacialBones(AutoRigResult{}, 8), InvalidInput);
}

TEST(AutoRig, WorksOnAZUpHeadWithAndWithoutLandmarks) {
  SampleHead head = plainSample();
  Scene z = head.scene;
  transformScene(z, 1.0, upAxisRotation(UpAxis::Y, UpAxis::Z));
  AutoRigOptions o;
  o.up = UpAxis::Z;
  const AutoRigResult fromAxis = autoRig(z, {}, o);
  EXPECT_FALSE(fromAxis.frameFromLandmarks);
  EXPECT_GT(fromAxis.up.dot(Vec3::UnitZ()), 0.99);
  const auto bind = fromAxis.scene.skeleton.globalBind();
  const Vec3 neckToHead =
      bind[static_cast<size_t>(fromAxis.headJoint)].translation() - bind[static_cast<size_t>(fromAxis.neckJoint)].translation();
  EXPECT_GT(neckToHead.normalized().dot(Vec3::UnitZ()), 0.85);
  EXPECT_EQ(fromAxis.jawJoint, -1);  // no landmarks: no jaw, and the notes say so
  EXPECT_FALSE(fromAxis.notes.empty());
  // With landmarks the frame is found whatever the up axis given.
  std::vector<Landmark> marks = head.landmarks;  // by vertex: they follow the mesh
  const AutoRigResult fromMarks = autoRig(z, marks, {});
  EXPECT_TRUE(fromMarks.frameFromLandmarks);
  EXPECT_GT(fromMarks.up.dot(Vec3::UnitZ()), 0.95);
  EXPECT_GT(fromMarks.front.dot(-Vec3::UnitY()), 0.95);
  for (const MeshPart& m : fromMarks.scene.meshes) EXPECT_EQ(weightStats(m.skin, m.vertexCount()).unweighted, 0);
}

TEST(RigClips, ChewOpensTheJawBlinkClosesTheLidsAndTheHeadTurns) {
  const SampleHead head = plainSample();
  const AutoRigResult r = autoRig(head.scene, head.landmarks);
  const Scene& s = r.scene;
  const MeshPart& skin = s.meshes[0];
  auto vertexOf = [&](const std::string& name) {
    for (const auto& l : head.landmarks)
      if (l.name == name) return l.vertex;
    return -1;
  };
  auto at = [&](const Animation& clip, double t) {
    return skinPositions(skin, s.skeleton, globalPose(s.skeleton, sampleClip(s.skeleton, clip, t)));
  };
  // Chew: the chin drops at the middle of a cycle and is back at its end.
  const Animation chew = rigClip(r, head.landmarks, RigClip::Chew);
  const int chin = vertexOf("chin");
  EXPECT_LT(at(chew, 0.5)(chin, 1), skin.positions(chin, 1) - 0.5);
  EXPECT_LT((at(chew, 1.0).row(chin) - skin.positions.row(chin)).norm(), 1e-6);
  // Blink: the upper lid comes down toward the lower one, then opens again.
  const Animation blink = rigClip(r, head.landmarks, RigClip::Blink);
  const int upper = vertexOf("eyelid_upper_L"), lower = vertexOf("eyelid_lower_L");
  const double open = skin.positions(upper, 1) - skin.positions(lower, 1);
  const MatrixX3d closed = at(blink, 0.5);
  EXPECT_LT(closed(upper, 1) - skin.positions(lower, 1), 0.6 * open);
  EXPECT_LT((at(blink, 1.0).row(upper) - skin.positions.row(upper)).norm(), 1e-6);
  // Head turn: the nose tip swings sideways.
  const Animation turn = rigClip(r, head.landmarks, RigClip::HeadTurn);
  const int nose = vertexOf("nose_tip");
  EXPECT_GT(std::abs(at(turn, 0.75)(nose, 0) - skin.positions(nose, 0)), 1.0);
  // A clip the rig cannot play is refused.
  AutoRigResult noJaw = r;
  noJaw.jawJoint = -1;
  EXPECT_THROW((void)rigClip(noJaw, head.landmarks, RigClip::Chew), InvalidInput);
  EXPECT_THROW((void)rigClip(r, {}, RigClip::Blink), InvalidInput);
}

TEST(AutoRig, RefusesBadInput) {
  const SampleHead head = plainSample();
  AutoRigOptions o;
  o.bones = 0;
  EXPECT_THROW((void)autoRig(head.scene, head.landmarks, o), InvalidInput);
  o.bones = 1000000;
  EXPECT_THROW((void)autoRig(head.scene, head.landmarks, o), InvalidInput);
  o = {};
  o.mouthDensity = 0.0;
  EXPECT_THROW((void)autoRig(head.scene, head.landmarks, o), InvalidInput);
  EXPECT_THROW((void)autoRig(Scene{}, {}), InvalidInput);
}

TEST(Skinning, DualQuaternionsAgreeWithLinearBlendingForRigidPartsAndKeepTwistedVolume) {
  const SampleHead head = plainSample();
  AutoRigOptions o;
  o.weights = WeightMode::Rigid;
  const AutoRigResult r = autoRig(head.scene, head.landmarks, o);
  const auto pose =
      globalPose(r.scene.skeleton, turned(r.scene.skeleton, r.headJoint, Quat(Eigen::AngleAxisd(0.7, Vec3::UnitY()))));
  const MeshPart& skin = r.scene.meshes[0];
  EXPECT_LT((skinPositions(skin, r.scene.skeleton, pose, SkinningMethod::DualQuaternion) -
             skinPositions(skin, r.scene.skeleton, pose, SkinningMethod::Linear))
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  // Half-way between no turn and a 170-degree twist, linear blending pulls a point toward the axis;
  // dual quaternions keep its distance.
  Skeleton two;
  two.joints = {{"a", -1, Vec3::Zero()}, {"b", -1, Vec3::Zero()}};
  MeshPart m;
  m.name = "point";
  m.positions = MatrixX3d(1, 3);
  m.positions << 1.0, 0.0, 0.0;
  m.skin.offsets = {0, 2};
  m.skin.joints = {0, 1};
  m.skin.weights = {0.5f, 0.5f};
  std::vector<Affine3> p = {Affine3::Identity(), Affine3(Eigen::AngleAxisd(170.0 * 3.14159265 / 180.0, Vec3::UnitY()))};
  const double lbs = skinPositions(m, two, p, SkinningMethod::Linear).row(0).norm();
  const double dq = skinPositions(m, two, p, SkinningMethod::DualQuaternion).row(0).norm();
  EXPECT_LT(lbs, 0.2);
  EXPECT_NEAR(dq, 1.0, 1e-9);
}

}  // namespace mien

namespace mien {

TEST(AutoRig, FacialBonesAreNamedByRegionSideAndOrder) {
  const SampleHead head = plainSample();
  const AutoRigResult r = autoRig(head.scene, head.landmarks);
  const Skeleton& sk = r.scene.skeleton;
  EXPECT_EQ(facialJointCount(sk), static_cast<int>(r.facialJoints.size()));
  std::set<std::string> names;
  std::map<std::string, int> perRegion;
  const std::regex form("(forehead|brow|lid|cheek|nose|mouth|lip_upper|lip_lower|chin|jawline|ear)(_L|_R)?_([0-9]+)");
  for (int j : r.facialJoints) {
    const Joint& joint = sk.joints[static_cast<size_t>(j)];
    std::smatch m;
    ASSERT_TRUE(std::regex_match(joint.name, m, form)) << joint.name;
    EXPECT_TRUE(names.insert(joint.name).second) << joint.name << " twice";
    ++perRegion[m[1].str() + m[2].str()];
    // On the subject's left (+X here) for _L, the right for _R.
    const Vec3 at = sk.globalBind()[static_cast<size_t>(j)].translation();
    if (m[2] == "_L") {
      EXPECT_GT(at.x(), 0.0) << joint.name;
    }
    if (m[2] == "_R") {
      EXPECT_LT(at.x(), 0.0) << joint.name;
    }
  }
  // The sample is symmetric: brows on both sides, lips in the middle, numbered from 1 without gaps.
  EXPECT_GT(perRegion["brow_L"], 0);
  EXPECT_GT(perRegion["brow_R"], 0);
  EXPECT_EQ(perRegion["cheek_L"], perRegion["cheek_R"]);
  EXPECT_GT(perRegion["forehead"] + perRegion["forehead_L"] + perRegion["forehead_R"], 0);
  for (const auto& [region, count] : perRegion)
    for (int i = 1; i <= count; ++i) EXPECT_TRUE(names.count(region + "_" + std::to_string(i))) << region << " " << i;
  // Numbered from the top down within a region.
  const auto bind = sk.globalBind();
  for (const auto& [region, count] : perRegion)
    for (int i = 1; i < count; ++i) {
      const double a = bind[static_cast<size_t>(sk.find(region + "_" + std::to_string(i)))].translation().y();
      const double b = bind[static_cast<size_t>(sk.find(region + "_" + std::to_string(i + 1)))].translation().y();
      EXPECT_GE(a, b - 1e-12) << region << " " << i;
    }
  // Without landmarks the bones are numbered.
  const AutoRigResult plain = autoRig(head.scene, {});
  EXPECT_GE(plain.scene.skeleton.find("face_00"), 0);
}

}  // namespace mien
