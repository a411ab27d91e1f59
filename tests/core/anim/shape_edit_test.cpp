#include "core/anim/shape_edit.h"

#include "core/base/errors.h"
#include "core/rig/skinning.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {
namespace {

const MeshPart& skin() { return test::sampleHead().scene.meshes[0]; }

const MorphTarget& shape(const MeshPart& m, const std::string& name) {
  const int i = findMorphTarget(m, name);
  EXPECT_GE(i, 0) << name;
  return m.morphTargets[static_cast<size_t>(i)];
}

TEST(SplitShape, HalvesSumToTheShapeAndFadeAcrossTheMiddle) {
  const MeshPart& m = skin();
  const MorphTarget& jaw = shape(m, "jawOpen");
  SplitOptions o;
  o.planeX = 0.0;
  o.falloff = 0.1;
  const SplitResult r = splitShape(m.positions, jaw, o);
  EXPECT_EQ(r.left.name, "jawOpen_L");
  EXPECT_EQ(r.right.name, "jawOpen_R");
  EXPECT_LT((r.left.deltas + r.right.deltas - jaw.deltas).cwiseAbs().maxCoeff(), 1e-15);
  const double width = m.positions.col(0).maxCoeff() - m.positions.col(0).minCoeff();
  const Eigen::VectorXd w = leftWeights(m.positions, o);
  for (Eigen::Index v = 0; v < m.positions.rows(); ++v) {
    const double x = m.positions(v, 0);
    if (x > 0.05 * width) {
      EXPECT_EQ(r.right.deltas.row(v).norm(), 0.0);
    }
    if (x < -0.05 * width) {
      EXPECT_EQ(r.left.deltas.row(v).norm(), 0.0);
    }
    EXPECT_GE(w(v), 0.0);
    EXPECT_LE(w(v), 1.0);
  }
  // Smooth: the weight changes by little between neighbouring vertices.
  double jump = 0.0;
  for (int f = 0; f < m.faces.size(); ++f) {
    const auto face = m.faces.face(f);
    for (size_t k = 0; k < face.size(); ++k) jump = std::max(jump, std::abs(w(face[k]) - w(face[(k + 1) % face.size()])));
  }
  EXPECT_LT(jump, 0.5);
  // A hard cut still sums exactly.
  o.falloff = 0.0;
  const SplitResult hard = splitShape(m.positions, jaw, o);
  EXPECT_LT((hard.left.deltas + hard.right.deltas - jaw.deltas).cwiseAbs().maxCoeff(), 1e-15);
  o.falloff = -1.0;
  EXPECT_THROW((void)splitShape(m.positions, jaw, o), InvalidInput);
  EXPECT_THROW((void)splitShape(m.positions.topRows(10), jaw, {}), InvalidInput);
}

TEST(MirrorShape, MirrorOfAMirrorIsTheIdentityOnASymmetricMesh) {
  const MeshPart sphere = test::uvSphere(16, 24, 5.0);  // even slices: symmetric about x = 0
  MorphTarget bump{"bulge_L", MatrixX3d::Zero(sphere.vertexCount(), 3)};
  for (int v = 0; v < sphere.vertexCount(); ++v) {
    const Vec3 p = sphere.positions.row(v);
    const double w = std::exp(-(p - Vec3(4.0, 2.0, 2.0)).squaredNorm() / 4.0);
    bump.deltas.row(v) = (w * Vec3(0.5, 0.2, -0.1)).transpose();
  }
  const MirrorMap map = mirrorMap(sphere.positions, sphere.faces);
  EXPECT_NEAR(map.planeX, 0.0, 1e-9);
  const MorphTarget once = mirrorShape(map, bump);
  EXPECT_EQ(once.name, "bulge_R");
  const MorphTarget twice = mirrorShape(map, once);
  EXPECT_EQ(twice.name, "bulge_L");
  EXPECT_LT((twice.deltas - bump.deltas).cwiseAbs().maxCoeff(), 1e-9);
  // The bump moved to the other side, pushing the other way in x.
  Vec3 centre = Vec3::Zero();
  double total = 0.0;
  for (int v = 0; v < sphere.vertexCount(); ++v) {
    centre += once.deltas.row(v).norm() * Vec3(sphere.positions.row(v).transpose());
    total += once.deltas.row(v).norm();
  }
  EXPECT_LT(centre.x() / total, -3.0);
  EXPECT_LT(once.deltas.col(0).minCoeff(), -0.4);
}

// The sample target's triangles do not pair up across the middle, so mirroring reads offsets between
// vertices; its mirrored left smile must still match its own right smile.
TEST(MirrorShape, MirrorsAShapeOnAMeshWithoutVertexPairs) {
  SampleHeadOptions o;
  o.tessellation = SampleTessellation::Target;
  o.vertices = 4000;
  o.rig = false;
  const MeshPart m = makeSampleHead(o).scene.meshes[0];
  const MirrorMap map = mirrorMap(m.positions, m.faces);
  double paired = 0.0;
  for (double d : map.distance) paired = std::max(paired, d);
  const MorphTarget mirrored = mirrorShape(map, shape(m, "mouthSmile_L"));
  EXPECT_EQ(mirrored.name, "mouthSmile_R");
  const MatrixX3d& right = shape(m, "mouthSmile_R").deltas;
  double rightMax = 0.0;
  for (Eigen::Index v = 0; v < right.rows(); ++v) rightMax = std::max(rightMax, right.row(v).norm());
  double err = 0.0;
  for (Eigen::Index v = 0; v < right.rows(); ++v) err = std::max(err, (mirrored.deltas.row(v) - right.row(v)).norm());
  EXPECT_LT(err, 0.1 * rightMax) << "worst error " << err << " of " << rightMax;
  EXPECT_THROW((void)mirrorShape(map, MorphTarget{"x", MatrixX3d::Zero(3, 3)}), InvalidInput);
}

TEST(MirrorShape, NamesSwapSides) {
  EXPECT_EQ(mirroredName("mouthSmile_L"), "mouthSmile_R");
  EXPECT_EQ(mirroredName("eyeBlink_R"), "eyeBlink_L");
  EXPECT_EQ(mirroredName("EyeBlinkLeft"), "EyeBlinkRight");
  EXPECT_EQ(mirroredName("jawOpen"), "jawOpen_mirror");
}

TEST(ShapeFromPose, APoseSavedAsAShapeReproducesThePose) {
  const Scene scene = test::riggedColumn();
  std::vector<Affine3> pose = bindLocals(scene.skeleton);
  pose[1].rotate(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
  const MorphTarget t = shapeFromPose(scene, 0, pose, "bend");
  EXPECT_EQ(t.name, "bend");
  const MatrixX3d posed = skinPositions(scene.meshes[0], scene.skeleton, globalPose(scene.skeleton, pose));
  EXPECT_LT((scene.meshes[0].positions + t.deltas - posed).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(t.deltas.cwiseAbs().maxCoeff(), 0.01);
  EXPECT_THROW((void)shapeFromPose(scene, 0, {Affine3::Identity()}, "x"), InvalidInput);
  EXPECT_THROW((void)shapeFromPose(scene, 5, pose, "x"), InvalidInput);
  Scene bare = scene;
  bare.meshes[0].skin = {};
  EXPECT_THROW((void)shapeFromPose(bare, 0, pose, "x"), InvalidInput);
}

TEST(CorrectiveShape, TurnsOnOnlyWhenBothDriversAre) {
  Scene scene = test::sampleHead().scene;
  MeshPart& m0 = scene.meshes[0];
  const int jaw = findMorphTarget(m0, "jawOpen"), smile = findMorphTarget(m0, "mouthSmile_L");
  // The sculpt: both shapes on, plus a fix around the mouth corner.
  MatrixX3d sculpted =
      m0.positions + m0.morphTargets[static_cast<size_t>(jaw)].deltas + m0.morphTargets[static_cast<size_t>(smile)].deltas;
  const int corner = test::sampleLandmark("mouth_corner_L");
  sculpted.row(corner) += Eigen::RowVector3d(0.0, 0.2, 0.1);
  const size_t before = m0.morphTargets.size();
  addCorrectiveShape(scene, 0, "jawOpen_mouthSmile_L", {"jawOpen", "mouthSmile_L"}, sculpted);
  const MeshPart& m = scene.meshes[0];
  ASSERT_EQ(m.morphTargets.size(), before + 1);
  ASSERT_EQ(m.combinations.size(), 1u);
  EXPECT_NO_THROW(validateScene(scene));
  const int fix = findMorphTarget(m, "jawOpen_mouthSmile_L");
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.morphTargets.size()));
  w(jaw) = 1.0;
  w(smile) = 1.0;
  EXPECT_LT((shapePositions(m, w) - sculpted).cwiseAbs().maxCoeff(), 1e-12);
  w(smile) = 0.0;
  EXPECT_LT((shapePositions(m, w) - (m.positions + m.morphTargets[static_cast<size_t>(jaw)].deltas)).cwiseAbs().maxCoeff(),
            1e-12);
  w(jaw) = 0.5;
  w(smile) = 0.5;
  Eigen::VectorXd applied = w;
  applyCombinations(m, applied);
  EXPECT_DOUBLE_EQ(applied(fix), 0.25);
  // The scene's clips keyed the drivers; the corrective's column follows them.
  for (const Animation& a : scene.animations)
    for (const MorphChannel& c : a.morphChannels)
      if (c.mesh == 0) {
        for (Eigen::Index k = 0; k < c.weights.rows(); ++k)
          EXPECT_DOUBLE_EQ(c.weights(k, fix), c.weights(k, jaw) * c.weights(k, smile));
      }
  // Re-sculpting replaces the rule, it does not add another.
  addCorrectiveShape(scene, 0, "jawOpen_mouthSmile_L", {"jawOpen", "mouthSmile_L"}, sculpted);
  EXPECT_EQ(scene.meshes[0].combinations.size(), 1u);
  EXPECT_EQ(scene.meshes[0].morphTargets.size(), before + 1);
}

TEST(CorrectiveShape, RefusesBadDrivers) {
  Scene scene = test::sampleHead().scene;
  const MatrixX3d P = scene.meshes[0].positions;
  EXPECT_THROW(addCorrectiveShape(scene, 0, "c", {"jawOpen"}, P), InvalidInput);
  EXPECT_THROW(addCorrectiveShape(scene, 0, "c", {"jawOpen", "nope"}, P), InvalidInput);
  EXPECT_THROW(addCorrectiveShape(scene, 0, "c", {"jawOpen", "jawOpen"}, P), InvalidInput);
  EXPECT_THROW(addCorrectiveShape(scene, 0, "jawOpen", {"jawOpen", "mouthSmile_L"}, P), InvalidInput);
  EXPECT_THROW(addCorrectiveShape(scene, 0, "c", {"jawOpen", "mouthSmile_L"}, P.topRows(5)), InvalidInput);
  EXPECT_THROW(addCorrectiveShape(scene, 9, "c", {"jawOpen", "mouthSmile_L"}, P), InvalidInput);
  EXPECT_TRUE(scene.meshes[0].combinations.empty());
  // A scene whose rule names a missing shape is refused by validation.
  scene.meshes[0].combinations.push_back({"ghost", {"jawOpen", "mouthSmile_L"}});
  EXPECT_THROW(validateScene(scene), InvalidInput);
}

TEST(ShapeList, RemoveMoveAndRenameKeepClipsAndRulesConsistent) {
  Scene scene = test::sampleHead().scene;
  ASSERT_FALSE(scene.animations.empty());
  addCorrectiveShape(scene, 0, "fix", {"jawOpen", "mouthSmile_L"}, scene.meshes[0].positions);
  auto column = [&](const std::string& name) {
    for (const Animation& a : scene.animations)
      for (const MorphChannel& c : a.morphChannels)
        if (c.mesh == 0) return Eigen::VectorXd(c.weights.col(findMorphTarget(scene.meshes[0], name)));
    return Eigen::VectorXd();
  };
  const Eigen::VectorXd blink = column("eyeBlink_L");
  ASSERT_GT(blink.size(), 0);  // the sample's clip keys the shapes
  moveMorphTarget(scene, 0, findMorphTarget(scene.meshes[0], "eyeBlink_L"), 0);
  EXPECT_EQ(scene.meshes[0].morphTargets[0].name, "eyeBlink_L");
  EXPECT_EQ(column("eyeBlink_L"), blink);
  EXPECT_NO_THROW(validateScene(scene));
  renameMorphTarget(scene, 0, findMorphTarget(scene.meshes[0], "jawOpen"), "jawDrop");
  EXPECT_EQ(scene.meshes[0].combinations[0].drivers[0], "jawDrop");
  EXPECT_THROW(renameMorphTarget(scene, 0, 0, "mouthSmile_R"), InvalidInput);
  EXPECT_THROW(renameMorphTarget(scene, 0, 0, ""), InvalidInput);
  const size_t n = scene.meshes[0].morphTargets.size();
  removeMorphTarget(scene, 0, findMorphTarget(scene.meshes[0], "mouthSmile_L"));  // a driver: its rule goes too
  EXPECT_EQ(scene.meshes[0].morphTargets.size(), n - 1);
  EXPECT_TRUE(scene.meshes[0].combinations.empty());
  EXPECT_EQ(column("eyeBlink_L"), blink);
  EXPECT_NO_THROW(validateScene(scene));
  EXPECT_THROW(removeMorphTarget(scene, 0, 99), InvalidInput);
  EXPECT_THROW(moveMorphTarget(scene, 0, 0, 99), InvalidInput);
  EXPECT_THROW(moveMorphTarget(scene, 3, 0, 0), InvalidInput);
}

}  // namespace
}  // namespace mien

namespace mien {

TEST(ShapesFromFile, APoseBecomesAShapeAndAFilesOwnShapesComeAsTheyAre) {
  SampleHeadOptions o;
  o.rig = false;
  const MeshPart head = makeSampleHead(o).scene.meshes[0];
  // ICT's way: the head in another pose, one file per expression.
  Scene pose;
  pose.meshes.push_back(head);
  pose.meshes[0].morphTargets.clear();
  pose.meshes[0].positions += head.morphTargets[0].deltas;
  const std::vector<MorphTarget> one = shapesFromFile(head, pose, "jawOpen_scan");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "jawOpen_scan");
  EXPECT_LT((one[0].deltas - head.morphTargets[0].deltas).cwiseAbs().maxCoeff(), 1e-12);
  // Another scene of the head with blend shapes: its shapes, as they are.
  Scene rest;
  rest.meshes.push_back(head);
  const std::vector<MorphTarget> all = shapesFromFile(head, rest, "other");
  ASSERT_EQ(all.size(), head.morphTargets.size());
  EXPECT_EQ(all[1].name, head.morphTargets[1].name);
}

TEST(ShapesFromFile, WhatCannotBeAShapeIsRefusedWithTheReason) {
  SampleHeadOptions o;
  o.rig = false;
  o.expressions = false;
  const MeshPart head = makeSampleHead(o).scene.meshes[0];
  auto refused = [&](const Scene& s, const char* why) {
    try {
      (void)shapesFromFile(head, s, "f");
      ADD_FAILURE() << "accepted: " << why;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused(Scene{}, "no mesh");
  Scene other;
  o.tessellation = SampleTessellation::Target;
  other.meshes.push_back(makeSampleHead(o).scene.meshes[0]);
  refused(other, "vertices where the head has");
  Scene same;
  same.meshes.push_back(head);
  refused(same, "nothing to add");
  Scene metres = same;
  metres.meshes[0].positions *= 100.0;  // the head in other units
  refused(metres, "other units");
  Scene nan = same;
  nan.meshes[0].positions(3, 1) = std::nan("");
  refused(nan, "not finite");
}

}  // namespace mien
