#include "core/sample/sample_head.h"

#include "core/base/errors.h"
#include "core/mesh/cleanup.h"
#include "core/mesh/face_mesh.h"

#include <gtest/gtest.h>

#include <set>

namespace mien {

namespace {
const MeshPart& skin(const SampleHead& h) { return h.scene.meshes.at(0); }
const Landmark& landmark(const SampleHead& h, const std::string& name) {
  for (const auto& l : h.landmarks)
    if (l.name == name) return l;
  throw std::runtime_error("no landmark " + name);
}
}  // namespace

TEST(SampleHead, TemplateIsAQuadHeadWithOpeningsAndEyeballs) {
  const SampleHead h = makeSampleHead();
  ASSERT_EQ(h.scene.meshes.size(), 3u);
  const MeshPart& s = skin(h);
  EXPECT_EQ(s.name, "head");
  EXPECT_NEAR(s.vertexCount(), 6000, 600);
  const FaceMesh m(s.positions, s.faces);
  EXPECT_TRUE(m.rejectedFaces().empty());
  int comps = 0;
  (void)m.connectedComponents(&comps);
  EXPECT_EQ(comps, 1);
  // Openings: the neck bottom, two eyes and the mouth.
  EXPECT_EQ(m.boundaryLoops().size(), 4u);
  const CleanupReport r = inspectMesh(s.positions, s.faces);
  EXPECT_TRUE(r.degenerateFaces.empty());
  EXPECT_EQ(r.nonManifoldEdges, 0);
  int quads = 0;
  for (int f = 0; f < s.faces.size(); ++f) quads += s.faces.faceSize(f) == 4;
  EXPECT_GT(quads, s.faces.size() * 9 / 10);
  EXPECT_EQ(s.cornerUVs.rows(), s.faces.corners());
  // Proportions of an adult head in cm: about 21 cm crown to chin, 15-19 cm wide with the ears.
  const Box3 b = h.scene.bounds();
  EXPECT_GT(b.size().y(), 25.0);
  EXPECT_GT(b.size().x(), 14.0);
  EXPECT_LT(b.size().x(), 22.0);
  EXPECT_EQ(h.scene.meshes[1].name, "eye_L");
  EXPECT_GT(h.scene.meshes[1].positions.col(0).mean(), 0.0);  // subject's left is +X
}

TEST(SampleHead, LandmarksAreWhereAFaceHasThem) {
  const SampleHead h = makeSampleHead();
  EXPECT_EQ(h.landmarks.size(), sampleLandmarkNames().size());
  std::set<int> ids;
  for (const auto& l : h.landmarks) {
    EXPECT_GE(l.vertex, 0);
    EXPECT_TRUE(skin(h).positions.row(l.vertex).transpose().isApprox(l.position));
    ids.insert(l.vertex);
  }
  EXPECT_EQ(ids.size(), h.landmarks.size());  // distinct vertices
  const Vec3 nose = landmark(h, "nose_tip").position;
  EXPECT_GT(nose.z(), landmark(h, "chin").position.z());
  EXPECT_GT(nose.z(), landmark(h, "eye_inner_L").position.z());
  EXPECT_GT(landmark(h, "eye_outer_L").position.x(), landmark(h, "eye_inner_L").position.x());
  EXPECT_LT(landmark(h, "eye_outer_R").position.x(), 0.0);
  EXPECT_GT(landmark(h, "eyelid_upper_L").position.y(), landmark(h, "eyelid_lower_L").position.y());
  EXPECT_GT(landmark(h, "lip_upper").position.y(), landmark(h, "lip_lower").position.y());
  EXPECT_GT(landmark(h, "brow_inner_L").position.y(), landmark(h, "eyelid_upper_L").position.y());
  EXPECT_GT(landmark(h, "earlobe_L").position.x(), 6.0);
  EXPECT_NEAR(landmark(h, "nose_tip").position.x(), 0.0, 0.3);
}

TEST(SampleHead, ExpressionsMoveTheRightParts) {
  const SampleHead h = makeSampleHead();
  const MeshPart& s = skin(h);
  std::vector<std::string> names;
  for (const auto& t : s.morphTargets) names.push_back(t.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp"}));
  auto delta = [&](const std::string& shape, const std::string& lm) -> Vec3 {
    for (const auto& t : s.morphTargets)
      if (t.name == shape) return t.deltas.row(landmark(h, lm).vertex);
    return Vec3::Zero();
  };
  EXPECT_LT(delta("jawOpen", "chin").y(), -0.5);
  EXPECT_NEAR(delta("jawOpen", "nose_tip").norm(), 0.0, 1e-6);
  EXPECT_GT(delta("mouthSmile_L", "mouth_corner_L").y(), 0.3);
  EXPECT_NEAR(delta("mouthSmile_L", "mouth_corner_R").norm(), 0.0, 0.01);
  EXPECT_LT(delta("eyeBlink_L", "eyelid_upper_L").y(), -0.3);
  EXPECT_NEAR(delta("eyeBlink_L", "eyelid_upper_R").norm(), 0.0, 1e-9);
  EXPECT_GT(delta("browInnerUp", "brow_inner_R").y(), 0.3);
  // Mirror symmetry of the pair shapes.
  EXPECT_NEAR(delta("mouthSmile_L", "mouth_corner_L").y(), delta("mouthSmile_R", "mouth_corner_R").y(), 0.05);
}

TEST(SampleHead, TargetHasAnotherTopologyAndIdentityChangesShape) {
  SampleHeadOptions o;
  o.tessellation = SampleTessellation::Target;
  o.identity.headWidth = 1.1;
  const SampleHead t = makeSampleHead(o);
  const SampleHead a = makeSampleHead();
  EXPECT_NE(skin(t).vertexCount(), skin(a).vertexCount());
  EXPECT_TRUE(skin(t).faces.triangular());
  const FaceMesh m(skin(t).positions, skin(t).faces);
  EXPECT_TRUE(m.rejectedFaces().empty());
  EXPECT_EQ(m.boundaryLoops().size(), 4u);
  EXPECT_GT(t.scene.bounds().size().x(), a.scene.bounds().size().x());
}

TEST(SampleHead, ResolutionScalesAndDeterministic) {
  for (int n : {2000, 20000}) {
    SampleHeadOptions o;
    o.vertices = n;
    const SampleHead h = makeSampleHead(o);
    EXPECT_NEAR(skin(h).vertexCount(), n, n * 0.12);
    EXPECT_EQ(FaceMesh(skin(h).positions, skin(h).faces).boundaryLoops().size(), 4u);
  }
  EXPECT_TRUE(skin(makeSampleHead()).positions == skin(makeSampleHead()).positions);
}

TEST(SampleHead, RejectsBadOptions) {
  SampleHeadOptions o;
  o.vertices = 10;
  EXPECT_THROW(makeSampleHead(o), InvalidInput);
  o.vertices = 6000;
  o.identity.noseLength = 5;
  EXPECT_THROW(makeSampleHead(o), InvalidInput);
}

TEST(SampleHead, IdentityFromTextSetsTheNamedFactorsAndRefusesTheRest) {
  const SampleIdentity base = sampleTargetIdentity();
  const SampleIdentity id = parseSampleIdentity(" headWidth=1.25, chin = 0.7 ,", base);
  EXPECT_EQ(id.headWidth, 1.25);
  EXPECT_EQ(id.chin, 0.7);
  EXPECT_EQ(id.mouthWidth, base.mouthWidth);  // not named: kept
  EXPECT_EQ(id.noseLength, base.noseLength);
  EXPECT_EQ(parseSampleIdentity("").headWidth, 1.0);
  EXPECT_EQ(sampleIdentityNames().size(), 8u);
  for (const auto& name : sampleIdentityNames()) EXPECT_NO_THROW(parseSampleIdentity(name + "=2"));
  const auto message = [](const std::string& text) {
    try {
      parseSampleIdentity(text);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("headwidth=1.1").find("unknown factor 'headwidth'"), std::string::npos);
  EXPECT_NE(message("chin").find("not NAME=FACTOR"), std::string::npos);
  EXPECT_NE(message("chin=1,1").find("not NAME=FACTOR"), std::string::npos);
  EXPECT_NE(message("chin=1.1x").find("not a number"), std::string::npos);
  EXPECT_NE(message("chin=").find("not a number"), std::string::npos);
  EXPECT_NE(message("chin=nan").find("between 0.5 and 2"), std::string::npos);
  EXPECT_NE(message("chin=2.5").find("between 0.5 and 2"), std::string::npos);
  // A parsed identity changes the head it builds.
  SampleHeadOptions o;
  o.identity = parseSampleIdentity("headWidth=1.3");
  EXPECT_GT(makeSampleHead(o).scene.bounds().size().x(), makeSampleHead().scene.bounds().size().x() * 1.2);
}

}  // namespace mien

namespace mien {

TEST(SampleHead, RigWeightsAreNormalisedAndTheJawFollowsTheJawField) {
  const SampleHead h = makeSampleHead();
  const Skeleton& sk = h.scene.skeleton;
  ASSERT_EQ(sk.joints.size(), 6u);
  EXPECT_EQ(sk.joints[static_cast<size_t>(sk.find("jaw"))].parent, sk.find("head"));
  const MeshPart& s = skin(h);
  ASSERT_EQ(s.skin.offsets.size(), static_cast<size_t>(s.vertexCount()) + 1);
  const int jaw = sk.find("jaw");
  const auto& jawOpen = s.morphTargets[0];
  const Vec3 hinge = sk.globalBind()[static_cast<size_t>(jaw)].translation();
  for (int v = 0; v < s.vertexCount(); ++v) {
    double sum = 0, wJaw = 0;
    for (int k = s.skin.offsets[static_cast<size_t>(v)]; k < s.skin.offsets[static_cast<size_t>(v) + 1]; ++k) {
      sum += s.skin.weights[static_cast<size_t>(k)];
      if (s.skin.joints[static_cast<size_t>(k)] == jaw) wJaw += s.skin.weights[static_cast<size_t>(k)];
    }
    EXPECT_NEAR(sum, 1.0, 1e-3) << v;
    // Above the neck, rotating the jaw joint by the jawOpen angle reproduces the jawOpen shape.
    if (s.positions(v, 1) > -7.0) {
      const Vec3 p = s.positions.row(v);
      const Eigen::AngleAxisd rot(12.0 * 3.14159265358979323846 / 180.0, Vec3::UnitX());
      const Vec3 skinned = p + wJaw * (rot * (p - hinge) + hinge - p);
      EXPECT_LT((skinned - (p + Vec3(jawOpen.deltas.row(v)))).norm(), 1e-3) << v;
    }
  }
  ASSERT_EQ(h.scene.animations.size(), 1u);
  EXPECT_NEAR(h.scene.animations[0].duration(), 2.0, 1e-9);
  EXPECT_EQ(h.scene.animations[0].morphChannels.size(), 1u);
  EXPECT_NO_THROW(validateScene(h.scene));
}

}  // namespace mien
