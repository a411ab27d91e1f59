#include "core/transfer/align.h"

#include "core/base/errors.h"
#include "core/transfer/displacement_field.h"
#include "core/transfer/landmark_schema.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace mien {

namespace {
MatrixX3d randomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) P(i, k) = u(rng);
  return P;
}
}  // namespace

TEST(Align, RecoversAKnownSimilarityExactly) {
  const MatrixX3d from = randomPoints(12, 1);
  Similarity s;
  s.scale = 1.7;
  s.rotation = Eigen::AngleAxisd(0.8, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  s.translation = Vec3(3, -4, 12);
  const AlignResult r = alignSimilarity(from, s.apply(from));
  EXPECT_NEAR(r.transform.scale, 1.7, 1e-12);
  EXPECT_TRUE(r.transform.rotation.isApprox(s.rotation, 1e-12));
  EXPECT_TRUE(r.transform.translation.isApprox(s.translation, 1e-12));
  EXPECT_LT(r.rms, 1e-10);
  ASSERT_EQ(r.residuals.size(), 12u);
  AlignOptions rigid;
  rigid.allowScale = false;
  EXPECT_NEAR(alignSimilarity(from, s.apply(from), rigid).transform.scale, 1.0, 1e-12);
  EXPECT_GT(alignSimilarity(from, s.apply(from), rigid).rms, 1.0);
}

// A target that is the template's mirror image (left and right swapped), as the same landmark ids
// on a mirrored head give, is told apart: no rotation fits it, its mirror does. The sample's own
// landmarks, and a fit off by a little, are not taken for it.
TEST(Align, AMirroredTargetIsToldApart) {
  const MatrixX3d from = randomPoints(25, 11);
  Similarity s;
  s.scale = 1.3;
  s.rotation = Eigen::AngleAxisd(0.4, Vec3(0, 1, 0)).toRotationMatrix();
  s.translation = Vec3(1, 2, 3);
  MatrixX3d mirrored = s.apply(from);
  mirrored.col(0) *= -1.0;
  const AlignResult m = alignSimilarity(from, mirrored);
  EXPECT_TRUE(m.mirrored);
  EXPECT_LT(m.mirroredRms, 1e-9);
  const std::string why = alignmentProblem(m, 10.0);
  EXPECT_NE(why.find("only mirrored"), std::string::npos) << why;
  // The same points, a little off: aligned, no problem.
  MatrixX3d near = s.apply(from);
  near += 1e-3 * randomPoints(25, 12);
  const AlignResult ok = alignSimilarity(from, near);
  EXPECT_FALSE(ok.mirrored);
  EXPECT_EQ(alignmentProblem(ok, 10.0), "");
  // Far off (other points named alike): a warning past 5 % of the diagonal.
  const AlignResult off = alignSimilarity(from, randomPoints(25, 13));
  EXPECT_NE(alignmentProblem(off, 1.0), "");
  // Points on the midplane only look the same mirrored: not taken for a reflection.
  MatrixX3d mid = randomPoints(6, 14);
  mid.col(0).setZero();
  EXPECT_FALSE(alignSimilarity(mid, s.apply(mid)).mirrored);
}

TEST(Align, RefusesTooFewOrDegenerateLandmarks) {
  const MatrixX3d p = randomPoints(2, 2);
  EXPECT_THROW(alignSimilarity(p, p), InvalidInput);
  MatrixX3d line(4, 3);
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3;
  EXPECT_THROW(alignSimilarity(line, line), InvalidInput);
  MatrixX3d bad = randomPoints(5, 3);
  EXPECT_THROW(alignSimilarity(bad, randomPoints(4, 3)), InvalidInput);
  bad(2, 1) = std::nan("");
  EXPECT_THROW(alignSimilarity(bad, bad), InvalidInput);
}

TEST(DisplacementField, EveryKernelIsExactAtTheLandmarks) {
  const MatrixX3d c = randomPoints(10, 4), d = randomPoints(10, 5) * 0.1;
  for (FieldKernel k : {FieldKernel::Shepard, FieldKernel::ThinPlate, FieldKernel::AffineShepard}) {
    FieldOptions o;
    o.kernel = k;
    const MatrixX3d at = interpolateDisplacements(c, d, c, o);
    EXPECT_LT((at - d).cwiseAbs().maxCoeff(), 1e-9) << static_cast<int>(k);
  }
}

TEST(DisplacementField, ThinPlateReproducesAffineMotionAndShepardStaysInRange) {
  const MatrixX3d c = randomPoints(9, 6), q = randomPoints(50, 7);
  Mat3 A;
  A << 0.1, 0.02, 0, -0.03, 0.05, 0.01, 0, 0.02, -0.04;
  const Vec3 t(0.5, -0.2, 0.3);
  auto affine = [&](const MatrixX3d& P) {
    MatrixX3d D = P * A.transpose();
    D.rowwise() += t.transpose();
    return D;
  };
  for (FieldKernel k : {FieldKernel::ThinPlate, FieldKernel::AffineShepard}) {  // the default reproduces it too
    FieldOptions o;
    o.kernel = k;
    EXPECT_LT((interpolateDisplacements(c, affine(c), q, o) - affine(q)).cwiseAbs().maxCoeff(), 1e-9) << static_cast<int>(k);
  }
  // Away from the affine part, the affine Shepard field blends what is left by inverse distance: a
  // point near one landmark moves nearly as that landmark does.
  {
    MatrixX3d d = affine(c);
    d.row(0) += Vec3(0.2, 0, 0).transpose();
    const Vec3 near = c.row(0).transpose() + Vec3(1e-4, 0, 0);
    const Vec3 moved = DisplacementField(c, d)(near);
    EXPECT_NEAR(moved.x(), d(0, 0), 0.02);
  }
  FieldOptions shepard;
  shepard.kernel = FieldKernel::Shepard;
  const MatrixX3d d = affine(c);
  const MatrixX3d s = interpolateDisplacements(c, d, q, shepard);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(s.col(k).minCoeff(), d.col(k).minCoeff() - 1e-12);  // a convex blend
    EXPECT_LE(s.col(k).maxCoeff(), d.col(k).maxCoeff() + 1e-12);
  }
  // Weights fall with distance (the seed's formula, taken literally, would make far landmarks pull hardest).
  MatrixX3d two(2, 3), moves(2, 3);
  two << 0, 0, 0, 10, 0, 0;
  moves << 1, 0, 0, 0, 0, 0;
  // At distances 1 and 9 the weights are 1 and 1/9 with the default power 1 (the seed's distance),
  // 1 and 1/81 with power 2.
  const Vec3 nearFirst = DisplacementField(two, moves, shepard)(Vec3(1, 0, 0));
  EXPECT_NEAR(nearFirst.x(), 0.9, 1e-12);
  shepard.shepardPower = 2.0;
  EXPECT_NEAR(DisplacementField(two, moves, shepard)(Vec3(1, 0, 0)).x(), 81.0 / 82.0, 1e-12);
}

TEST(DisplacementField, RefusesBadInput) {
  const MatrixX3d c = randomPoints(3, 8);
  EXPECT_THROW(DisplacementField(c, c), InvalidInput);  // thin-plate needs 4
  EXPECT_THROW(DisplacementField(MatrixX3d(0, 3), MatrixX3d(0, 3)), InvalidInput);
  FieldOptions bad;
  bad.kernel = FieldKernel::Shepard;
  bad.shepardPower = 0.0;
  EXPECT_THROW(DisplacementField(c, c, bad), InvalidInput);
  MatrixX3d flat = randomPoints(6, 9);
  flat.col(2).setZero();
  EXPECT_THROW(DisplacementField(flat, flat), InvalidInput);
}

TEST(LandmarkSchema, BuiltInHasTheSeedsFeaturePointsWithMirrors) {
  const LandmarkSchema& s = builtinLandmarkSchema();
  EXPECT_EQ(s.name, "mien-face-25");
  EXPECT_EQ(s.entries.size(), 25u);
  for (const char* name :
       {"eye_inner_L", "eye_outer_R", "eyelid_upper_L", "eyelid_lower_R", "mouth_corner_L", "lip_upper", "lip_lower", "nose_tip",
        "nose_wing_L", "nose_bridge", "chin", "brow_inner_L", "brow_outer_R", "jaw_angle_L", "earlobe_R"})
    EXPECT_GE(s.find(name), 0) << name;
  EXPECT_EQ(s.mirrorOf("eye_inner_L"), "eye_inner_R");
  EXPECT_EQ(s.mirrorOf("nose_tip"), "");
  EXPECT_EQ(s.mirrorOf("not_there"), "");
  EXPECT_THROW(parseLandmarkSchema("{"), InvalidInput);
  EXPECT_THROW(parseLandmarkSchema(R"({"schema":"x","landmarks":[{"name":"a"},{"name":"a"}]})"), InvalidInput);
  EXPECT_THROW(parseLandmarkSchema(R"({"schema":"x","landmarks":[{"name":"a","mirror":"b"},{"name":"b"}]})"), InvalidInput);
  EXPECT_THROW(parseLandmarkSchema(R"({"landmarks":[]})"), InvalidInput);
  EXPECT_EQ(
      parseLandmarkSchema(R"({"schema":"x","landmarks":[{"name":"a","mirror":"b"},{"name":"b","mirror":"a"}]})").mirrorOf("b"),
      "a");
}

}  // namespace mien

#include "core/sample/sample_head.h"
#include "core/transfer/suggest_landmarks.h"

namespace mien {

namespace {
const Landmark* named(const std::vector<Landmark>& ls, const std::string& n) {
  for (const auto& l : ls)
    if (l.name == n) return &l;
  return nullptr;
}
}  // namespace

TEST(SuggestLandmarks, FromTheAlignmentOfAFewPairs) {
  SampleHeadOptions o;
  o.rig = false;
  const SampleHead a = makeSampleHead(o);
  o.tessellation = SampleTessellation::Target;
  o.identity = sampleTargetIdentity();
  const SampleHead b = makeSampleHead(o);
  const MeshPart& ma = a.scene.meshes[0];
  const MeshPart& mb = b.scene.meshes[0];
  const MatrixX3i Fa = ma.faces.triangulate(), Fb = mb.faces.triangulate();
  // Two placed: not enough to go by.
  std::vector<Landmark> placed{*named(b.landmarks, "nose_tip"), *named(b.landmarks, "chin")};
  EXPECT_TRUE(suggestFromAlignment(placed, mb.positions, Fb, a.landmarks, ma.positions, Fa).empty());
  placed.push_back(*named(b.landmarks, "eye_outer_L"));
  placed.push_back(*named(b.landmarks, "eye_outer_R"));
  const std::vector<Landmark> s = suggestFromAlignment(placed, mb.positions, Fb, a.landmarks, ma.positions, Fa);
  EXPECT_EQ(s.size(), a.landmarks.size() - 4);
  // Each suggestion lands near the true landmark of the target (a different face: a few centimetres).
  const double diag = b.scene.bounds().diagonal();
  for (const Landmark& l : s) {
    ASSERT_GE(l.vertex, 0);
    EXPECT_LT((l.position - named(b.landmarks, l.name)->position).norm(), 0.08 * diag) << l.name;
  }
}

TEST(SuggestLandmarks, FromTheMirror) {
  SampleHeadOptions o;
  o.rig = false;
  const SampleHead a = makeSampleHead(o);
  const MeshPart& m = a.scene.meshes[0];
  std::vector<Landmark> left;
  for (const auto& l : a.landmarks)
    if (l.name.back() != 'R') left.push_back(l);  // the left side and the midline
  const std::vector<Landmark> s = suggestFromMirror(left, builtinLandmarkSchema(), m.positions, m.faces.triangulate());
  int right = 0;
  for (const auto& l : a.landmarks) right += l.name.back() == 'R';
  EXPECT_EQ(static_cast<int>(s.size()), right);
  const double diag = a.scene.bounds().diagonal();
  for (const Landmark& l : s) EXPECT_LT((l.position - named(a.landmarks, l.name)->position).norm(), 0.02 * diag) << l.name;
  EXPECT_TRUE(suggestFromMirror(a.landmarks, builtinLandmarkSchema(), m.positions, m.faces.triangulate()).empty());
}

}  // namespace mien
