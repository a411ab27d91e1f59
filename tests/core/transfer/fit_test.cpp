#include "core/transfer/fit.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/sample/sample_head.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/neighbour_order.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>

namespace mien {

namespace {
SampleHead sample(SampleTessellation t, bool expressions = true) {
  SampleHeadOptions o;
  o.tessellation = t;
  o.rig = false;
  o.expressions = expressions;
  if (t == SampleTessellation::Target) o.identity = sampleTargetIdentity();
  return makeSampleHead(o);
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
