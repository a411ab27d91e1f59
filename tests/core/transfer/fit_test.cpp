#include "core/transfer/fit.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"
#include "core/sample/sample_head.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/neighbour_order.h"
#include "core/transfer/target_readout.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <iostream>

namespace mien {

namespace {
SampleHead sample(SampleTessellation t, bool expressions = true) {
  SampleHeadOptions o;
  o.expressions = expressions;
  return test::unriggedSample(t, o);
}
const MorphTarget* morph(const MeshPart& m, const std::string& name) {
  for (const auto& t : m.morphTargets)
    if (t.name == name) return &t;
  return nullptr;
}
}  // namespace

// The same tests for both refine solvers (Ceres when Mien is built with it).
class FitSolver : public ::testing::TestWithParam<RefineSolver> {};

std::vector<RefineSolver> solvers() {
  std::vector<RefineSolver> s{RefineSolver::Eigen};
  if (MIEN_HAVE_CERES) s.push_back(RefineSolver::Ceres);
  return s;
}

INSTANTIATE_TEST_SUITE_P(Solvers, FitSolver, ::testing::ValuesIn(solvers()), [](const auto& info) {
  return info.param == RefineSolver::Ceres ? std::string("ceres") : std::string("eigen");
});

TEST(NeighbourOrder, AGridMappedOntoItselfKeepsItsOrderAndAFoldIsFound) {
  const MeshPart grid = test::gridQuads(8);
  const MatrixX3d N = MatrixX3d::Zero(grid.vertexCount(), 3).rowwise() + Vec3(0, 0, 1).transpose();
  EXPECT_EQ(checkNeighbourOrder(grid.positions, grid.faces, grid.positions, N).count(), 0);
  // Push an interior vertex past its right-hand neighbour: the order around both breaks.
  MatrixX3d folded = grid.positions;
  const int v = 4 * 9 + 4;
  folded.row(v) = grid.positions.row(v + 1) + (grid.positions.row(v + 1) - grid.positions.row(v)) * 0.5;
  const OrderCheckResult r = checkNeighbourOrder(grid.positions, grid.faces, folded, N);
  EXPECT_GT(r.count(), 0);
  EXPECT_NE(std::find(r.violations.begin(), r.violations.end(), v), r.violations.end());
  EXPECT_FALSE(r.flippedTriangles.empty());
  // Two neighbours landing on one point (the seed's "w7 and w8 overlap") is no violation.
  MatrixX3d merged = grid.positions;
  merged.row(v + 1) = merged.row(v + 2);
  const OrderCheckResult m = checkNeighbourOrder(grid.positions, grid.faces, merged, N);
  EXPECT_EQ(std::count(m.orderChanged.begin(), m.orderChanged.end(), v), 0);
  // A mirrored surface (wrong side up) flips every triangle.
  EXPECT_EQ(checkNeighbourOrder(grid.positions, grid.faces, grid.positions, -N).flippedTriangles.size(),
            static_cast<size_t>(grid.faces.triangulate().rows()));
}

TEST_P(FitSolver, TemplateOntoItselfIsTheIdentity) {
  const SampleHead head = sample(SampleTessellation::Template, false);
  const MeshPart& skin = head.scene.meshes[0];
  FitOptions options;
  options.refine.solver = GetParam();
  const FitResult r =
      fitTemplate(skin.positions, skin.faces, head.landmarks, skin.positions, skin.faces, head.landmarks, options);
  const double diag = r.targetDiagonal;
  EXPECT_LT(r.alignment.rms, 1e-9 * diag);
  EXPECT_LT((r.fitted - skin.positions).rowwise().norm().maxCoeff(), 1e-6 * diag);
  EXPECT_EQ(r.refine.after.count(), 0);
  EXPECT_EQ(r.maskedVertices, skin.vertexCount());
}

TEST(Fit, RecoversASimilarityMovedCopyExactly) {
  const SampleHead head = sample(SampleTessellation::Template, false);
  const MeshPart& skin = head.scene.meshes[0];
  Similarity s;
  s.scale = 0.01;  // centimetres to metres, turned and moved
  s.rotation = Eigen::AngleAxisd(0.6, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
  s.translation = Vec3(0.4, 1.6, -0.2);
  const MatrixX3d moved = s.apply(skin.positions);
  const FitResult r = fitTemplate(skin.positions, skin.faces, head.landmarks, moved, skin.faces, head.landmarks);
  EXPECT_NEAR(r.alignment.transform.scale, 0.01, 1e-12);
  EXPECT_LT((r.fitted - moved).rowwise().norm().maxCoeff(), 1e-6 * r.targetDiagonal);
}

TEST_P(FitSolver, SampleTemplateOntoADifferentTopologyTargetWithoutFoldOvers) {
  const SampleHead tmpl = sample(SampleTessellation::Template);
  const SampleHead target = sample(SampleTessellation::Target);
  const MeshPart& a = tmpl.scene.meshes[0];
  const MeshPart& b = target.scene.meshes[0];
  ASSERT_NE(a.vertexCount(), b.vertexCount());
  FitOptions options;
  options.refine.solver = GetParam();
  const FitResult r = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, options);
  EXPECT_EQ(r.landmarks.pairs.size(), 25u);
  EXPECT_EQ(r.refine.after.count(), 0) << "violations before refine: " << r.refine.before.count();
  EXPECT_EQ(r.refine.solver, GetParam() == RefineSolver::Ceres ? "ceres" : "eigen");
  std::cout << "violations " << r.refine.before.count() << " -> " << r.refine.after.count() << ", masked " << r.maskedVertices
            << "/" << a.vertexCount() << ", residual mean " << 100 * r.residualMean << " % max " << 100 * r.residualMax
            << " % of the diagonal, landmark RMS " << r.alignment.rms << ", untangle rounds " << r.refine.untangleRounds << "\n";
  // Every fitted vertex lies on the target surface.
  const TriangleIndex surface(b.positions, b.faces.triangulate());
  double offSurface = 0.0;
  for (Eigen::Index i = 0; i < r.fitted.rows(); ++i) {
    if (r.mask[static_cast<size_t>(i)])
      offSurface = std::max(offSurface, surface.closestPoint(r.fitted.row(i).transpose()).distance);
  }
  EXPECT_LT(offSurface, 1e-9 * r.targetDiagonal);
  EXPECT_GT(r.maskedVertices, 0.9 * a.vertexCount());
  EXPECT_LT(r.residualMean, 0.002);  // the template's topology represents the target's shape
  // The landmarks land on the target's.
  for (const auto& p : r.landmarks.pairs)
    EXPECT_LT((Vec3(r.fitted.row(p.templateVertex).transpose()) - p.targetPosition).norm(), 0.01 * r.targetDiagonal) << p.name;

  // Expressions: the sample target's own procedural expressions are the reference.
  const TargetReadout readout(r, a.faces, b.positions, b.faces);
  const DeformationTransfer gradients(r, a.faces);
  for (const char* name : {"jawOpen", "mouthSmile_L", "browInnerUp"}) {
    const MatrixX3d& truth = morph(b, name)->deltas;
    const double motion = truth.rowwise().norm().sum();
    const double delta = (readout.apply(copyExpressionDelta(r, a.faces, morph(a, name)->deltas)) - truth).rowwise().norm().sum();
    const double deformation = (readout.apply(gradients.apply(morph(a, name)->deltas)) - truth).rowwise().norm().sum();
    std::cout << name << ": relative error on the target's topology, delta " << 100.0 * delta / motion
              << " %, deformation transfer " << 100.0 * deformation / motion << " %\n";
    EXPECT_LT(delta / motion, 0.35) << name;  // far better than leaving the face neutral (100 %)
    EXPECT_LT(deformation / motion, 0.35) << name;
  }
  // Zero offsets stay zero, and a bad size is refused.
  EXPECT_LT(gradients.apply(MatrixX3d::Zero(a.vertexCount(), 3)).cwiseAbs().maxCoeff(), 1e-9 * r.targetDiagonal);
  EXPECT_THROW((void)gradients.apply(MatrixX3d::Zero(3, 3)), InvalidInput);
}

TEST(Fit, MaskEditsTakeVerticesOutOrPutThemIn) {
  const SampleHead tmpl = sample(SampleTessellation::Template, false);
  const SampleHead target = sample(SampleTessellation::Target, false);
  const MeshPart& a = tmpl.scene.meshes[0];
  const MeshPart& b = target.scene.meshes[0];
  const FitResult plain = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks);
  FitOptions o;
  for (int v = 0; v < 300; ++v) o.maskExclude.push_back(v);
  o.maskExclude.push_back(a.vertexCount() + 10);  // out of range: ignored
  const FitResult edited = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o);
  EXPECT_EQ(edited.maskedVertices, plain.maskedVertices - 300);
  for (int v = 0; v < 300; ++v) EXPECT_EQ(edited.mask[static_cast<size_t>(v)], 0);
  EXPECT_EQ(edited.refine.after.count(), 0);
  o.maskInclude = {5, 7};
  const FitResult back = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o);
  EXPECT_EQ(back.maskedVertices, plain.maskedVertices - 298);
}

TEST(Fit, ReFitRerunsOnlyTheStagesAfterTheFirstChange) {
  const SampleHead tmpl = sample(SampleTessellation::Template, false);
  const SampleHead target = sample(SampleTessellation::Target, false);
  const MeshPart& a = tmpl.scene.meshes[0];
  const MeshPart& b = target.scene.meshes[0];
  auto fit = [&](const FitOptions& o, const FitResult* previous, const std::vector<Landmark>* landmarks = nullptr) {
    return fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, landmarks ? *landmarks : target.landmarks, o,
                       nullptr, previous);
  };
  const FitResult first = fit({}, nullptr);
  EXPECT_EQ(first.firstRun, FitStage::Align);
  EXPECT_EQ(fit({}, &first).firstRun, FitStage::None);
  EXPECT_EQ(fit({}, &first).fitted, first.fitted);
  // Each change reruns from its own stage on, and the result is the one a full fit gives.
  struct Change {
    const char* what;
    std::function<void(FitOptions&)> edit;
    FitStage from;
  };
  const std::vector<Change> changes{
      {"refine", [](FitOptions& o) { o.refine.iterations = 5; }, FitStage::Refine},
      {"map", [](FitOptions& o) { o.map.method = MapMethod::NearestVertex; }, FitStage::Map},
      {"mask",
       [](FitOptions& o) {
         o.maskExclude = {1, 2, 3};
       },
       FitStage::Mask},
      {"field", [](FitOptions& o) { o.field.kernel = FieldKernel::Shepard; }, FitStage::Field},
      {"align", [](FitOptions& o) { o.align.allowScale = false; }, FitStage::Align},
  };
  for (const Change& c : changes) {
    FitOptions o;
    c.edit(o);
    const FitResult again = fit(o, &first);
    EXPECT_EQ(again.firstRun, c.from) << c.what;
    const FitResult full = fit(o, nullptr);
    EXPECT_LT((again.fitted - full.fitted).cwiseAbs().maxCoeff(), 1e-12 * first.targetDiagonal) << c.what;
    EXPECT_EQ(again.mask, full.mask) << c.what;
    EXPECT_EQ(again.refine.after.count(), full.refine.after.count()) << c.what;
  }
  // A moved landmark reruns everything.
  std::vector<Landmark> moved = target.landmarks;
  moved[3].vertex = (moved[3].vertex + 1) % b.vertexCount();
  EXPECT_EQ(fit({}, &first, &moved).firstRun, FitStage::Align);
  // A previous fit of other meshes is not reused.
  const FitResult self = fitTemplate(a.positions, a.faces, tmpl.landmarks, a.positions, a.faces, tmpl.landmarks);
  EXPECT_EQ(fit({}, &self).firstRun, FitStage::Align);
}

TEST_P(FitSolver, APinHoldsAVertexWhereItWasDroppedAndTheFitStaysFoldFree) {
  const SampleHead tmpl = sample(SampleTessellation::Template, false);
  const SampleHead target = sample(SampleTessellation::Target, false);
  const MeshPart& a = tmpl.scene.meshes[0];
  const MeshPart& b = target.scene.meshes[0];
  FitOptions o;
  o.refine.solver = GetParam();
  const FitResult first = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o);
  // Drag the fitted vertex of a landmark-free spot (a cheek) a little sideways over the target.
  const TriangleIndex surface(b.positions, b.faces.triangulate());
  int v = -1;
  for (int i = 0; i < a.vertexCount() && v < 0; ++i)
    if (first.mask[static_cast<size_t>(i)] && a.positions(i, 0) > 0.3 * first.targetDiagonal / 3 && a.positions(i, 2) > 0) v = i;
  ASSERT_GE(v, 0);
  const Vec3 from = first.fitted.row(v).transpose();
  const Vec3 drop = surface.closestPoint(from + Vec3(0, 0.01 * first.targetDiagonal, 0)).position;
  o.refine.pins = {{v, drop}};
  const FitResult pinned =
      fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o, nullptr, &first);
  EXPECT_EQ(pinned.firstRun, FitStage::Refine);
  EXPECT_LT((Vec3(pinned.fitted.row(v).transpose()) - drop).norm(), 1e-9 * first.targetDiagonal);
  EXPECT_EQ(pinned.refine.after.count(), 0);
  // The neighbours follow the same way (the shape term), less than the pin itself.
  const FaceMesh mesh(a.positions, a.faces);
  double along = 0.0;
  for (int u : mesh.oneRing(v)) along += (pinned.fitted.row(u) - first.fitted.row(u)).dot((drop - from).transpose());
  along /= static_cast<double>(mesh.oneRing(v).size()) * (drop - from).squaredNorm();
  EXPECT_GT(along, 0.2);
  EXPECT_LT(along, 1.0);
  // A pin outside the automatic mask puts its vertex into the fit.
  int outside = -1;
  for (int i = 0; i < a.vertexCount() && outside < 0; ++i)
    if (!first.mask[static_cast<size_t>(i)]) outside = i;
  if (outside >= 0) {
    o.refine.pins = {{outside, first.fitted.row(outside).transpose()}};
    const FitResult in =
        fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o, nullptr, &first);
    EXPECT_EQ(in.mask[static_cast<size_t>(outside)], 1);
    EXPECT_EQ(in.firstRun, FitStage::Map);
  }
  // Bad pins are refused.
  o.refine.pins = {{a.vertexCount(), drop}};
  EXPECT_THROW(fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o), InvalidInput);
  o.refine.pins = {{v, Vec3(std::nan(""), 0, 0)}};
  EXPECT_THROW(fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks, o), InvalidInput);
}

namespace {
// All meshes of a scene as one (as an OBJ holds the head and its eyeballs); morph targets of the first
// mesh kept, zero on the others.
MeshPart mergedParts(const Scene& s, std::vector<int>& partOf) {
  MeshPart out;
  Eigen::Index total = 0;
  for (const auto& m : s.meshes) total += m.vertexCount();
  out.positions.resize(total, 3);
  partOf.clear();
  Eigen::Index at = 0;
  for (size_t p = 0; p < s.meshes.size(); ++p) {
    const MeshPart& m = s.meshes[p];
    out.positions.middleRows(at, m.vertexCount()) = m.positions;
    for (int f = 0; f < m.faces.size(); ++f) {
      std::vector<int> face(m.faces.face(f).begin(), m.faces.face(f).end());
      for (int& v : face) v += static_cast<int>(at);
      out.faces.add(face);
    }
    for (int v = 0; v < m.vertexCount(); ++v) partOf.push_back(static_cast<int>(p));
    at += m.vertexCount();
  }
  for (const auto& t : s.meshes[0].morphTargets) {
    MatrixX3d d = MatrixX3d::Zero(total, 3);
    d.topRows(t.deltas.rows()) = t.deltas;
    out.morphTargets.push_back({t.name, d});
  }
  return out;
}
}  // namespace

TEST(TargetReadout, SeparatePartsOfTheTargetMeshMoveRigidlyWithTheTemplatesParts) {
  const SampleHead tmpl = sample(SampleTessellation::Template);
  const SampleHead target = sample(SampleTessellation::Target);
  std::vector<int> tmplPart, targetPart;
  const MeshPart a = mergedParts(tmpl.scene, tmplPart);
  const MeshPart b = mergedParts(target.scene, targetPart);
  ASSERT_EQ(tmpl.scene.meshes.size(), 3u);  // the skin and two eyeballs
  const FitResult r = fitTemplate(a.positions, a.faces, tmpl.landmarks, b.positions, b.faces, target.landmarks);
  EXPECT_EQ(r.rigidComponents, 2);
  const TargetReadout readout(r, a.faces, b.positions, b.faces);
  EXPECT_EQ(readout.followingParts(), 2);
  EXPECT_EQ(readout.unmatchedParts(), 0);
  // A look to the side: both template eyeballs turn 20 degrees about their centres.
  MatrixX3d look = MatrixX3d::Zero(a.vertexCount(), 3);
  const Eigen::AngleAxisd turn(20.0 * 3.14159265358979 / 180.0, Vec3::UnitY());
  for (int part : {1, 2}) {
    Vec3 c = Vec3::Zero();
    int count = 0;
    for (int v = 0; v < a.vertexCount(); ++v)
      if (tmplPart[static_cast<size_t>(v)] == part) {
        c += a.positions.row(v).transpose();
        ++count;
      }
    c /= count;
    for (int v = 0; v < a.vertexCount(); ++v)
      if (tmplPart[static_cast<size_t>(v)] == part) {
        const Vec3 x = a.positions.row(v).transpose();
        look.row(v) = (turn * (x - c) + c - x).transpose();
      }
  }
  const MatrixX3d fittedLook = copyExpressionDelta(r, a.faces, look);
  const MatrixX3d onTarget = readout.apply(fittedLook);
  // Each target eyeball turns by the same angle, as rigidly as the fitted template's eyeball does (the
  // delta copy's local size ratio leaves a trace of shear there); the skin stays.
  double templateShear = 0.0;
  for (int part : {1, 2}) {
    std::vector<Eigen::Index> rows;
    for (int v = 0; v < a.vertexCount(); ++v)
      if (tmplPart[static_cast<size_t>(v)] == part) rows.push_back(v);
    MatrixX3d from(static_cast<Eigen::Index>(rows.size()), 3), to(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t k = 0; k < rows.size(); ++k) {
      from.row(static_cast<Eigen::Index>(k)) = r.fitted.row(rows[k]);
      to.row(static_cast<Eigen::Index>(k)) = r.fitted.row(rows[k]) + fittedLook.row(rows[k]);
    }
    AlignOptions rigid;
    rigid.allowScale = false;
    templateShear = std::max(templateShear, alignSimilarity(from, to, rigid).rms);
  }
  EXPECT_LT(templateShear, 2e-3 * r.targetDiagonal);
  for (int part : {1, 2}) {
    std::vector<Eigen::Index> rows;
    for (int v = 0; v < b.vertexCount(); ++v)
      if (targetPart[static_cast<size_t>(v)] == part) rows.push_back(v);
    MatrixX3d from(static_cast<Eigen::Index>(rows.size()), 3), to(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t k = 0; k < rows.size(); ++k) {
      from.row(static_cast<Eigen::Index>(k)) = b.positions.row(rows[k]);
      to.row(static_cast<Eigen::Index>(k)) = b.positions.row(rows[k]) + onTarget.row(rows[k]);
    }
    AlignOptions rigid;
    rigid.allowScale = false;
    const AlignResult fitToMotion = alignSimilarity(from, to, rigid);
    EXPECT_LT(fitToMotion.rms, 1.5 * templateShear + 1e-9 * r.targetDiagonal) << "part " << part;
    const double angle = Eigen::AngleAxisd(fitToMotion.transform.rotation).angle() * 180.0 / 3.14159265358979;
    EXPECT_NEAR(angle, 20.0, 1.0) << "part " << part;
  }
  for (int v = 0; v < b.vertexCount(); ++v)
    if (targetPart[static_cast<size_t>(v)] == 0) {
      ASSERT_LT(onTarget.row(v).norm(), 1e-9) << v;
    }
  // A blink moves the lids over the eyeballs; the target's eyeballs, although close under the lids,
  // do not take the lids' motion.
  const MorphTarget* blink = morph(a, "eyeBlink_L");
  ASSERT_NE(blink, nullptr);
  const MatrixX3d blinked = readout.apply(copyExpressionDelta(r, a.faces, blink->deltas));
  double eyeMotion = 0.0, lidMotion = 0.0;
  for (int v = 0; v < b.vertexCount(); ++v) {
    const double m = blinked.row(v).norm();
    if (targetPart[static_cast<size_t>(v)] == 0)
      lidMotion = std::max(lidMotion, m);
    else
      eyeMotion = std::max(eyeMotion, m);
  }
  EXPECT_GT(lidMotion, 0.01 * r.targetDiagonal);
  EXPECT_LT(eyeMotion, 1e-9 * r.targetDiagonal);
}

TEST(Fit, RefusesTooFewPairedLandmarksAndABadMask) {
  const SampleHead head = sample(SampleTessellation::Template, false);
  const MeshPart& skin = head.scene.meshes[0];
  std::vector<Landmark> two(head.landmarks.begin(), head.landmarks.begin() + 2);
  EXPECT_THROW(fitTemplate(skin.positions, skin.faces, two, skin.positions, skin.faces, two), InvalidInput);
  std::vector<Landmark> renamed = head.landmarks;
  for (auto& l : renamed) l.name += "_other";
  EXPECT_THROW(fitTemplate(skin.positions, skin.faces, head.landmarks, skin.positions, skin.faces, renamed), InvalidInput);
  FitOptions o;
  o.mask.assign(3, 1);
  EXPECT_THROW(fitTemplate(skin.positions, skin.faces, head.landmarks, skin.positions, skin.faces, head.landmarks, o),
               InvalidInput);
  std::vector<Landmark> outOfRange = head.landmarks;
  outOfRange[0].vertex = skin.vertexCount() + 5;
  EXPECT_THROW(fitTemplate(skin.positions, skin.faces, outOfRange, skin.positions, skin.faces, head.landmarks), InvalidInput);
  o = {};
  o.refine.solver = RefineSolver::Ceres;
#if !MIEN_HAVE_CERES
  EXPECT_THROW(fitTemplate(skin.positions, skin.faces, head.landmarks, skin.positions, skin.faces, head.landmarks, o),
               SolverFailure);
#endif
}

}  // namespace mien
