#include "core/transfer/transfer_stage.h"

#include "core/base/errors.h"
#include "core/sample/sample_head.h"
#include "core/transfer/copy_expressions.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {

namespace {

// The sample template fitted to the sample target once for every test here.
struct Fitted {
  SampleHead tmpl = test::unriggedSample(SampleTessellation::Template);
  SampleHead target = test::unriggedSample(SampleTessellation::Target);
  FitResult fit = fitTemplate(tmpl.scene.meshes[0].positions, tmpl.scene.meshes[0].faces, tmpl.landmarks,
                              target.scene.meshes[0].positions, target.scene.meshes[0].faces, target.landmarks);
};

const Fitted& fitted() {
  static const Fitted f;
  return f;
}

int findMorphTarget(const MeshPart& m, const std::string& name) {
  for (size_t k = 0; k < m.morphTargets.size(); ++k)
    if (m.morphTargets[k].name == name) return static_cast<int>(k);
  return -1;
}

std::vector<MorphTarget> firstShapes(const MeshPart& m, size_t count) {
  return {m.morphTargets.begin(), m.morphTargets.begin() + static_cast<std::ptrdiff_t>(std::min(count, m.morphTargets.size()))};
}

}  // namespace

TEST(CopyStage, OnTheTargetEachShapeIsTheReadOutCopyWithItsSelfCheckAndClip) {
  const Fitted& f = fitted();
  const MeshPart& tmpl = f.tmpl.scene.meshes[0];
  const std::vector<MorphTarget> shapes = firstShapes(tmpl, 3);
  ASSERT_EQ(shapes.size(), 3u);
  const CopyStageResult r = runCopyStage(f.fit, tmpl, shapes, f.target.scene, {}, nullptr);
  ASSERT_TRUE(r.readout);
  const MeshPart& out = r.scene.meshes.front();
  EXPECT_EQ(out.vertexCount(), f.target.scene.meshes[0].vertexCount());
  EXPECT_TRUE(out.positions.isApprox(f.target.scene.meshes[0].positions));
  ASSERT_EQ(r.expressions.size(), shapes.size());
  for (size_t e = 0; e < shapes.size(); ++e) {
    EXPECT_EQ(r.expressions[e].name, shapes[e].name);
    EXPECT_TRUE(r.expressions[e].check.has_value());
    const int k = findMorphTarget(out, shapes[e].name);
    ASSERT_GE(k, 0) << shapes[e].name;
    // The stage's shape is the copy read out onto the target, as composed by hand.
    const MatrixX3d expected = r.readout->apply(copyExpressionDelta(f.fit, tmpl.faces, shapes[e].deltas));
    EXPECT_LT((out.morphTargets[static_cast<size_t>(k)].deltas - expected).cwiseAbs().maxCoeff(), 1e-12);
  }
  ASSERT_EQ(r.scene.animations.size(), 1u);
  EXPECT_EQ(r.scene.animations[0].name, "expressions");
  EXPECT_NEAR(r.clipSeconds, r.scene.animations[0].duration(), 1e-12);
  EXPECT_GT(r.clipSeconds, 0.0);
}

TEST(CopyStage, OnTheTemplateTheFittedMeshCarriesTheShapesWithoutClipWhenAsked) {
  const Fitted& f = fitted();
  const MeshPart& tmpl = f.tmpl.scene.meshes[0];
  CopyStageOptions o;
  o.topology = TransferTopology::Template;
  o.clip = false;
  const CopyStageResult r = runCopyStage(f.fit, tmpl, firstShapes(tmpl, 2), f.target.scene, o, nullptr);
  EXPECT_FALSE(r.readout);
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const MeshPart& out = r.scene.meshes.front();
  EXPECT_TRUE(out.positions.isApprox(f.fit.fitted));
  EXPECT_EQ(out.morphTargets.size(), 2u);
  EXPECT_TRUE(r.scene.animations.empty());
  EXPECT_EQ(r.clipSeconds, 0.0);
  for (const CopiedExpression& e : r.expressions) EXPECT_FALSE(e.check.has_value());
}

TEST(CopyStage, ACleanedTargetsShapesSpreadBackAndTheRemovedVerticesStayStill) {
  const Fitted& f = fitted();
  const MeshPart& tmpl = f.tmpl.scene.meshes[0];
  // The fit saw the target as it is; the scene carries two more vertices that were "taken off".
  Scene scene = f.target.scene;
  MeshPart& skin = scene.meshes[0];
  const int n = skin.vertexCount();
  MatrixX3d grown(n + 2, 3);
  grown << MatrixX3d::Constant(2, 3, 9.0), skin.positions;
  skin.positions = grown;
  skin.morphTargets.clear();
  skin.cornerNormals.resize(0, 3);
  for (int& v : skin.faces.indices) v += 2;
  FittedTarget cleaned{f.target.scene.meshes[0], {}};
  for (int v = 0; v < n; ++v) cleaned.sceneVertex.push_back(v + 2);
  const std::vector<MorphTarget> shapes = firstShapes(tmpl, 1);
  const CopyStageResult spread = runCopyStage(f.fit, tmpl, shapes, scene, {}, nullptr, &cleaned);
  const CopyStageResult plain = runCopyStage(f.fit, tmpl, shapes, f.target.scene, {}, nullptr);
  const MatrixX3d& d = spread.scene.meshes[0].morphTargets.front().deltas;
  ASSERT_EQ(d.rows(), n + 2);
  EXPECT_EQ(d.topRows(2).cwiseAbs().maxCoeff(), 0.0);
  const int k = findMorphTarget(plain.scene.meshes[0], shapes[0].name);
  ASSERT_GE(k, 0);
  EXPECT_LT((d.bottomRows(n) - plain.scene.meshes[0].morphTargets[static_cast<size_t>(k)].deltas).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CopyStage, RefusesATargetWithoutMeshAndShapesOfAnotherTopology) {
  const Fitted& f = fitted();
  const MeshPart& tmpl = f.tmpl.scene.meshes[0];
  EXPECT_THROW((void)runCopyStage(f.fit, tmpl, firstShapes(tmpl, 1), Scene{}, {}, nullptr), InvalidInput);
  const std::vector<MorphTarget> wrong = {{"wrong", MatrixX3d::Zero(5, 3)}};
  EXPECT_THROW((void)runCopyStage(f.fit, tmpl, wrong, f.target.scene, {}, nullptr), InvalidInput);
  // A cleaned target whose map names a vertex the scene does not have, or misses one.
  FittedTarget cleaned{f.target.scene.meshes[0], {}};
  for (int v = 0; v < cleaned.mesh.vertexCount(); ++v) cleaned.sceneVertex.push_back(v + 1);
  EXPECT_THROW((void)runCopyStage(f.fit, tmpl, firstShapes(tmpl, 1), f.target.scene, {}, nullptr, &cleaned), InvalidInput);
  cleaned.sceneVertex.pop_back();
  EXPECT_THROW((void)runCopyStage(f.fit, tmpl, firstShapes(tmpl, 1), f.target.scene, {}, nullptr, &cleaned), InvalidInput);
}

}  // namespace mien
