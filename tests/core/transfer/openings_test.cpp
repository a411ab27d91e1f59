#include "core/transfer/openings.h"

#include "core/transfer/self_check.h"

#include "core/base/errors.h"
#include "core/mesh/subdivide.h"
#include "core/sample/sample_head.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/fit.h"
#include "core/transfer/target_readout.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <limits>

namespace mien {

namespace {
SampleHead sample(SampleTessellation t) {
  SampleHeadOptions o;
  o.eyeballs = false;
  return test::unriggedSample(t, o);
}
std::vector<std::pair<std::string, int>> named(const std::vector<Landmark>& marks) {
  std::vector<std::pair<std::string, int>> out;
  for (const Landmark& l : marks) out.emplace_back(l.name, l.vertex);
  return out;
}
int landmark(const SampleHead& h, const std::string& name) {
  for (const Landmark& l : h.landmarks)
    if (l.name == name) return l.vertex;
  return -1;
}
const MorphTarget& morph(const MeshPart& m, const std::string& name) {
  for (const auto& t : m.morphTargets)
    if (t.name == name) return t;
  throw std::runtime_error("no morph target " + name);
}
}  // namespace

TEST(Openings, BothEyesAndTheMouthWithTheirSidesOnBothTessellations) {
  for (SampleTessellation t : {SampleTessellation::Template, SampleTessellation::Target}) {
    const SampleHead h = sample(t);
    const MeshPart& skin = h.scene.meshes[0];
    const OpeningMap map = findOpenings(skin.positions, skin.faces, named(h.landmarks));
    EXPECT_TRUE(map.missing.empty());
    ASSERT_EQ(map.openings.size(), 3u);
    for (const char* name : {"eye_L", "eye_R", "mouth"}) EXPECT_GE(map.find(name), 0) << name;
    // The lids' and lips' own landmarks are on their sides.
    const std::vector<std::pair<std::string, OpeningSide>> expected = {
        {"eyelid_upper_L", OpeningSide::Upper}, {"eyelid_lower_L", OpeningSide::Lower}, {"eyelid_upper_R", OpeningSide::Upper},
        {"eyelid_lower_R", OpeningSide::Lower}, {"lip_upper", OpeningSide::Upper},      {"lip_lower", OpeningSide::Lower}};
    for (const auto& [name, side] : expected) {
      const int v = landmark(h, name);
      ASSERT_GE(v, 0) << name;
      EXPECT_EQ(map.side[static_cast<size_t>(v)], side) << name;
    }
    // Sides reach only near their opening: the nose tip and the back of the head have none.
    EXPECT_EQ(map.side[static_cast<size_t>(landmark(h, "nose_tip"))], OpeningSide::None);
    // A blink closes the eye's gap; the other eye's stays.
    const MatrixX3d blink = skin.positions + morph(skin, "eyeBlink_L").deltas;
    const Opening& left = map.openings[static_cast<size_t>(map.find("eye_L"))];
    const Opening& right = map.openings[static_cast<size_t>(map.find("eye_R"))];
    // (the sample's blink is a partial one: its lid closes to 43-59 % of the gap by this measure)
    EXPECT_FALSE(left.upperArc.empty());  // the sample's eyes are holes in the skin
    EXPECT_LT(openingGap(left, blink), 0.7 * openingGap(left, skin.positions));
    EXPECT_NEAR(openingGap(right, blink), openingGap(right, skin.positions), 1e-9);
  }
}

TEST(Openings, AMissingLandmarkIsReportedAndABadVertexRefused) {
  const SampleHead h = sample(SampleTessellation::Template);
  const MeshPart& skin = h.scene.meshes[0];
  std::vector<std::pair<std::string, int>> marks;
  for (const auto& m : named(h.landmarks))
    if (m.first != "lip_lower") marks.push_back(m);
  const OpeningMap map = findOpenings(skin.positions, skin.faces, marks);
  EXPECT_EQ(map.find("mouth"), -1);
  ASSERT_EQ(map.missing.size(), 1u);
  EXPECT_NE(map.missing[0].find("lip_lower"), std::string::npos);
  EXPECT_THROW((void)findOpenings(skin.positions, skin.faces, {{"eye_inner_L", skin.vertexCount()}}), InvalidInput);
}

TEST(Openings, MarginsRunFromCornerToCornerThroughTheLidLandmarks) {
  const SampleHead h = sample(SampleTessellation::Target);
  const MeshPart& skin = h.scene.meshes[0];
  const std::vector<MarginCurve> margins = openingMargins(skin.positions, skin.faces, named(h.landmarks));
  int eyes = 0;
  for (const MarginCurve& c : margins) {
    if (c.opening == "mouth") continue;  // the lip line needs inner-lip landmarks, which mien-face-25 lacks
    ++eyes;
    const std::string suffix = c.opening.substr(4);
    ASSERT_EQ(c.marks.size(), 3u);
    EXPECT_EQ(c.path.front(), landmark(h, "eye_inner_" + suffix));
    EXPECT_EQ(c.path[c.marks[1]],
              landmark(h, std::string(c.side == OpeningSide::Upper ? "eyelid_upper_" : "eyelid_lower_") + suffix));
    EXPECT_EQ(c.path.back(), landmark(h, "eye_outer_" + suffix));
    const Vec3 mid = marginPoint(c, skin.positions, 0, 1.0);
    EXPECT_LT((mid - skin.positions.row(c.path[c.marks[1]]).transpose()).norm(), 1e-12);
  }
  EXPECT_EQ(eyes, 4);
}

TEST(Subdivide, EveryTriangleIntoFourOnTheSameSurface) {
  const MeshPart cube = test::cubeQuads();
  const MatrixX3i T = cube.faces.triangulate();
  const SubdividedMesh once = subdivideMidpoints(cube.positions, T);
  EXPECT_EQ(once.levels, 1);
  EXPECT_EQ(once.triangles.rows(), 4 * T.rows());
  EXPECT_EQ(once.positions.rows(), 8 + 18);  // a midpoint per edge of the 12-triangle cube
  EXPECT_EQ(once.positions.topRows(8), cube.positions);
  auto area = [](const MatrixX3d& V, const MatrixX3i& F) {
    double a = 0;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      a += 0.5 * (V.row(F(f, 1)) - V.row(F(f, 0))).cross(V.row(F(f, 2)) - V.row(F(f, 0))).norm();
    return a;
  };
  EXPECT_NEAR(area(once.positions, once.triangles), area(cube.positions, T), 1e-12);
  const SubdividedMesh until = subdivideUntil(cube.positions, T, 100);
  EXPECT_GT(until.positions.rows(), 100);
  EXPECT_EQ(until.levels, 3);                                 // 8 -> 26 -> 98 -> 386 vertices
  EXPECT_EQ(subdivideUntil(cube.positions, T, 4).levels, 0);  // already more than 4
  MatrixX3i bad = T;
  bad(0, 0) = 8;
  EXPECT_THROW((void)subdivideMidpoints(cube.positions, bad), InvalidInput);
}

TEST(Fit, TheSeedsSubdividedTargetKeepsTheSurfaceAndTheLandmarks) {
  const SampleHead a = sample(SampleTessellation::Template), b = sample(SampleTessellation::Target);
  FitOptions o;
  o.subdivideTarget = true;
  o.map.method = MapMethod::NearestVertex;
  o.field.kernel = FieldKernel::Shepard;
  o.refine.solver = RefineSolver::None;
  const MeshPart &t = a.scene.meshes[0], &g = b.scene.meshes[0];
  const FitResult r = fitTemplate(t.positions, t.faces, a.landmarks, g.positions, g.faces, b.landmarks, o);
  EXPECT_GE(r.subdivisionLevels, 1);
  EXPECT_GT(r.targetVertices, t.vertexCount());  // m > n
  EXPECT_LT(r.residualMean, 0.01);
  // The target's own topology still reads the result.
  const TargetReadout readout(r, t.faces, g.positions, g.faces);
  EXPECT_EQ(readout.apply(MatrixX3d::Zero(t.vertexCount(), 3)).rows(), g.vertexCount());
}

// With keepSides, across the sample's open eye the lower lid of the target reads the lower lid: a
// blink moves the target's lower-lid landmark no more than the template's own lower lid moves.
TEST(TargetReadout, TheLowerLidReadsTheLowerLid) {
  const SampleHead a = sample(SampleTessellation::Template), b = sample(SampleTessellation::Target);
  const MeshPart &t = a.scene.meshes[0], &g = b.scene.meshes[0];
  const FitResult r = fitTemplate(t.positions, t.faces, a.landmarks, g.positions, g.faces, b.landmarks);
  ReadoutOptions sides;
  sides.keepSides = true;
  const TargetReadout readout(r, t.faces, g.positions, g.faces, sides);
  int paired = 0;
  for (const ReadoutOpening& o : readout.openings()) paired += o.onTemplate && o.onTarget && o.targetVertices > 0;
  EXPECT_EQ(paired, 3);
  const MatrixX3d& blink = morph(t, "eyeBlink_L").deltas;
  const MatrixX3d out = readout.apply(copyExpressionDelta(r, t.faces, blink));
  const double upperT = blink.row(landmark(a, "eyelid_upper_L")).norm(), lowerT = blink.row(landmark(a, "eyelid_lower_L")).norm();
  const double upperG = out.row(landmark(b, "eyelid_upper_L")).norm(), lowerG = out.row(landmark(b, "eyelid_lower_L")).norm();
  EXPECT_GT(upperG, 0.5 * upperT * r.alignment.transform.scale);
  EXPECT_LE(lowerG, lowerT * r.alignment.transform.scale + 0.1 * upperG);
  // The options are checked.
  ReadoutOptions bad;
  bad.openingReach = 0.0;
  EXPECT_THROW(TargetReadout(r, t.faces, g.positions, g.faces, bad), InvalidInput);
  ReadoutOptions badFacing;
  badFacing.facingCos = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TargetReadout(r, t.faces, g.positions, g.faces, badFacing), InvalidInput);
}

}  // namespace mien

namespace mien {

// The seal: the template's upper lip brought down onto its lower lip (its lips meet, no further); on a
// target whose lips are nearer each other the same motion would push the upper lip through the lower
// one. With the seal the target's lips meet instead; without it they cross.
TEST(TargetReadout, LipsThatMeetOnTheTemplateMeetOnTheTarget) {
  const SampleHead a = sample(SampleTessellation::Template), b = sample(SampleTessellation::Target);
  const MeshPart& t = a.scene.meshes[0];
  // The target's lips brought to a third of their gap: its upper side moves down.
  MeshPart g = b.scene.meshes[0];
  {
    const OpeningMap own = findOpenings(g.positions, g.faces, named(b.landmarks));
    const int m = own.find("mouth");
    ASSERT_GE(m, 0);
    const double gap = openingGap(own.openings[static_cast<size_t>(m)], g.positions);
    const Vec3 up = faceUp(own);
    for (int v = 0; v < g.vertexCount(); ++v)
      if (own.opening[static_cast<size_t>(v)] == m && own.side[static_cast<size_t>(v)] == OpeningSide::Upper)
        g.positions.row(v) -= (2.0 / 3.0) * gap * up.transpose();
  }
  const FitResult r = fitTemplate(t.positions, t.faces, a.landmarks, g.positions, g.faces, b.landmarks);
  // Each side read from its own side (keepSides), so the target's lips take the template's motion
  // each from its own lip: the upper lip comes down by the template's gap onto a nearer lower lip.
  ReadoutOptions sides;
  sides.keepSides = true;
  const TargetReadout readout(r, t.faces, g.positions, g.faces, sides);
  const OpeningMap& onTemplate = readout.templateOpenings();
  const int m = onTemplate.find("mouth");
  ASSERT_GE(m, 0);
  const Opening& mouth = onTemplate.openings[static_cast<size_t>(m)];
  ASSERT_FALSE(mouth.upperArc.empty());
  // Close the fitted template's mouth: the upper side moves down by its margins' gap, fading upward.
  const Vec3 up = faceUp(onTemplate);
  const double gap = openingGap(mouth, r.fitted);
  MatrixX3d close = MatrixX3d::Zero(t.vertexCount(), 3);
  for (int v = 0; v < t.vertexCount(); ++v)
    if (onTemplate.opening[static_cast<size_t>(v)] == m && onTemplate.side[static_cast<size_t>(v)] == OpeningSide::Upper)
      close.row(v) = -gap * up.transpose();
  const double templateCrossing = openingCrossings(mouth, r.fitted, r.fitted + close, up);
  ReadoutOptions open = sides;
  open.seal = false;
  const TargetReadout unsealed(r, t.faces, g.positions, g.faces, open);
  const OpeningMap& onTarget = readout.targetOpenings();
  const Opening& targetMouth = onTarget.openings[static_cast<size_t>(onTarget.find("mouth"))];
  const Vec3 targetUp = faceUp(onTarget);
  const MatrixX3d sealed = readout.apply(close), crossed = unsealed.apply(close);
  EXPECT_EQ(templateCrossing, 0);
  EXPECT_GT(openingCrossings(targetMouth, g.positions, g.positions + crossed, targetUp), 0);
  EXPECT_EQ(openingCrossings(targetMouth, g.positions, g.positions + sealed, targetUp), 0);
  // Where nothing crosses, the seal changes nothing.
  const MatrixX3d& smile = morph(t, "mouthSmile_L").deltas;
  const MatrixX3d fittedSmile = copyExpressionDelta(r, t.faces, smile);
  EXPECT_LT((readout.apply(fittedSmile) - unsealed.apply(fittedSmile)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace mien

namespace mien {

// Facing: a closed mouth drawn as a U (lower lip, corner, upper lip; the lips' inner sides face each
// other). On a target whose lips are nearer each other, a vertex of the upper lip lies nearer the
// template's lower lip than its upper one; it reads the upper lip, which faces its way, and takes the
// upper lip's motion, not the lower lip's.
TEST(TargetReadout, ALipFacingAwayIsNotRead) {
  auto lips = [](double gap) {
    const int nu = 23, nv = 11;
    MatrixX3d V(nu * nv, 3);
    for (int iu = 0; iu < nu; ++iu)
      for (int iv = 0; iv < nv; ++iv) {
        Vec3 p;
        if (iu <= 10)
          p = Vec3(0.1 * iu, 0.1 * iv, 0.0);  // lower lip
        else if (iu == 11)
          p = Vec3(1.0, 0.1 * iv, 0.5 * gap);  // the corner
        else
          p = Vec3(1.0 - 0.1 * (iu - 12), 0.1 * iv, gap);  // upper lip
        V.row(iu * nv + iv) = p.transpose();
      }
    MatrixX3i T((nu - 1) * (nv - 1) * 2, 3);
    int t = 0;
    for (int iu = 0; iu + 1 < nu; ++iu)
      for (int iv = 0; iv + 1 < nv; ++iv) {
        const int a = iu * nv + iv, b = a + nv, c = b + 1, d = a + 1;
        T.row(t++) = Eigen::RowVector3i(a, b, c);
        T.row(t++) = Eigen::RowVector3i(a, c, d);
      }
    return std::pair<MatrixX3d, PolygonList>(V, PolygonList::fromTriangles(T));
  };
  const auto [tV, tF] = lips(0.1);
  const auto [gV, gF] = lips(0.04);
  const std::vector<Landmark> marks{
      {"a", 0, Vec3::Zero()}, {"b", 10 * 11, Vec3::Zero()}, {"c", 22 * 11 + 10, Vec3::Zero()}, {"d", 12 * 11, Vec3::Zero()}};
  FitOptions o;
  o.mask.assign(static_cast<size_t>(tV.rows()), 1);
  const FitResult r = fitTemplate(tV, tF, marks, tV, tF, marks, o);
  ASSERT_LT((r.fitted - tV).cwiseAbs().maxCoeff(), 1e-9);
  // The lips slide apart: the lower one along +x, the upper one along -x.
  MatrixX3d slide = MatrixX3d::Zero(tV.rows(), 3);
  for (Eigen::Index i = 0; i < tV.rows(); ++i)
    if (tV(i, 2) < 0.03)
      slide(i, 0) = 0.2;
    else if (tV(i, 2) > 0.07)
      slide(i, 0) = -0.2;
  ReadoutOptions wide;  // the target's lips lie 0.06 from the template's upper lip: within reach
  wide.coverNear = 0.1;
  wide.coverFar = 0.2;
  ReadoutOptions blind = wide;
  blind.facing = false;
  const MatrixX3d out = TargetReadout(r, tF, gV, gF, wide).apply(slide);
  const MatrixX3d nearest = TargetReadout(r, tF, gV, gF, blind).apply(slide);
  int upper = 0;
  for (Eigen::Index i = 0; i < gV.rows(); ++i) {
    if (gV(i, 2) < 0.03 || gV(i, 0) > 0.6) continue;  // the upper lip, away from the corner
    ++upper;
    EXPECT_NEAR(out(i, 0), -0.2, 1e-6) << "vertex " << i;
    EXPECT_NEAR(nearest(i, 0), 0.2, 1e-6) << "vertex " << i;  // the nearest surface alone: the lower lip
  }
  EXPECT_GT(upper, 40);
}

}  // namespace mien
