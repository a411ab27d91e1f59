#include "core/mesh/landmark_names.h"

#include <gtest/gtest.h>

#include <map>

namespace mien {

namespace {
// 68 vertex landmarks `ict_n` on a mesh whose vertex n sits at x = n (y, z = 0), except the right eye,
// whose corners 36 and 39 are at x = 0 and x = 4 with the upper-lid pair 37 (x = 1) and 38 (x = 2.5).
std::pair<std::vector<Landmark>, MatrixX3d> marks68(const std::string& prefix) {
  MatrixX3d V = MatrixX3d::Zero(68, 3);
  std::vector<Landmark> marks;
  for (int n = 0; n < 68; ++n) {
    V(n, 0) = n;
    marks.push_back({prefix.empty() ? std::to_string(n) : prefix + "_" + std::to_string(n), n, Vec3::Zero()});
  }
  V(36, 0) = 0;
  V(39, 0) = 4;
  V(37, 0) = 1;
  V(38, 0) = 2.5;
  return {marks, V};
}
std::map<std::string, int> byName(const std::vector<Landmark>& marks) {
  std::map<std::string, int> m;
  for (const auto& l : marks) m[l.name] = l.vertex;
  return m;
}
}  // namespace

TEST(LandmarkNames, ParsesThe68PointNames) {
  EXPECT_EQ(parsePoint68("ict_36")->index, 36);
  EXPECT_EQ(parsePoint68("ict_36")->prefix, "ict");
  EXPECT_EQ(parsePoint68("my_set_0")->prefix, "my_set");
  EXPECT_EQ(parsePoint68("67")->prefix, "");
  EXPECT_FALSE(parsePoint68("ict_68"));
  EXPECT_FALSE(parsePoint68("ict_-1"));
  EXPECT_FALSE(parsePoint68("ict_"));
  EXPECT_FALSE(parsePoint68("ict_3a"));
  EXPECT_FALSE(parsePoint68("chin"));
  EXPECT_FALSE(parsePoint68("ict_007"));
}

TEST(LandmarkNames, DerivesTheRigNamesFromA68PointSet) {
  for (const std::string prefix : {"ict", ""}) {
    const auto [marks, V] = marks68(prefix);
    const auto out = withFaceLandmarks(marks, V);
    ASSERT_EQ(out.size(), 68u + 25u) << prefix;
    const auto m = byName(out);
    EXPECT_EQ(m.at("eye_outer_R"), 36);  // the subject's right is the jaw line's start
    EXPECT_EQ(m.at("eye_inner_L"), 42);
    EXPECT_EQ(m.at("mouth_corner_L"), 54);
    EXPECT_EQ(m.at("nose_tip"), 30);
    EXPECT_EQ(m.at("chin"), 8);
    EXPECT_EQ(m.at("eyelid_upper_R"), 38);  // |2.5 - 2| < |1 - 2|: the one nearer the eye's centre
    EXPECT_EQ(m.at("earlobe_L"), 16);       // the jaw line's end at the ear
  }
}

TEST(LandmarkNames, KeepsNamedMarksAndLeavesOtherSetsAlone) {
  auto [marks, V] = marks68("ict");
  marks.push_back({"chin", 5, Vec3::Zero()});  // the file's own chin wins
  EXPECT_EQ(byName(withFaceLandmarks(marks, V)).at("chin"), 5);
  // Fewer than half the 68 under one prefix: not taken for a 68-point set.
  std::vector<Landmark> few(marks.begin(), marks.begin() + 33);
  EXPECT_EQ(withFaceLandmarks(few, V).size(), few.size());
  // Missing sources: those names are left out, the rest derived.
  std::vector<Landmark> noMouth;
  for (const auto& l : marks)
    if (parsePoint68(l.name) && parsePoint68(l.name)->index < 48) noMouth.push_back(l);
  const auto m = byName(withFaceLandmarks(noMouth, V));
  EXPECT_EQ(m.count("mouth_corner_L"), 0u);
  EXPECT_EQ(m.count("eye_inner_L"), 1u);
  // Position landmarks stay position landmarks.
  std::vector<Landmark> positions;
  for (int n = 0; n < 68; ++n) positions.push_back({"p_" + std::to_string(n), -1, Vec3(n, 1, 2)});
  for (const auto& l : withFaceLandmarks(positions, MatrixX3d()))
    if (l.name == "nose_tip") {
      EXPECT_EQ(l.vertex, -1);
      EXPECT_EQ(l.position, Vec3(30, 1, 2));
    }
}

}  // namespace mien

namespace mien {

TEST(FaceRegion, BothConventionsNameTheSameParts) {
  EXPECT_EQ(faceRegionOf("brow_inner_L").region, "brow");
  EXPECT_EQ(faceRegionOf("brow_inner_L").side, 1);
  EXPECT_EQ(faceRegionOf("eyelid_upper_R").region, "lid");
  EXPECT_EQ(faceRegionOf("eyelid_upper_R").side, -1);
  EXPECT_EQ(faceRegionOf("lip_lower").region, "lip_lower");
  EXPECT_EQ(faceRegionOf("jaw_angle_L").region, "jawline");
  EXPECT_EQ(faceRegionOf("custom").region, "");
  // 68 points: the subject's right first.
  EXPECT_EQ(faceRegionOf("ict_8").region, "chin");
  EXPECT_EQ(faceRegionOf("ict_2").side, -1);
  EXPECT_EQ(faceRegionOf("ict_19").region, "brow");
  EXPECT_EQ(faceRegionOf("ict_19").side, -1);
  EXPECT_EQ(faceRegionOf("ict_44").region, "lid");
  EXPECT_EQ(faceRegionOf("ict_44").side, 1);
  EXPECT_EQ(faceRegionOf("ict_54").region, "mouth");
  EXPECT_EQ(faceRegionOf("ict_62").region, "lip_upper");
  EXPECT_EQ(faceRegionOf("ict_57").region, "lip_lower");
}

}  // namespace mien
