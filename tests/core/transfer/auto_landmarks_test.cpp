// Automatic landmarks on the sample heads: another tessellation in any pose and unit, the same
// answer for the same seed, Cancel, and clear refusals of what is not a head.
#include "core/transfer/auto_landmarks.h"
#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/mesh/landmark_names.h"
#include "core/sample/sample_head.h"
#include "tests/support/fixtures.h"
#include "tests/support/sanitizers.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <numbers>

namespace mien {
namespace {

struct Head {
  MatrixX3d V;
  PolygonList F;
  std::vector<Landmark> landmarks;  // by position
};

Head skinOf(const SampleHead& s) {
  Head h{s.scene.meshes[0].positions, s.scene.meshes[0].faces, s.landmarks};
  for (Landmark& l : h.landmarks) {
    l.position = h.V.row(l.vertex).transpose();
    l.vertex = -1;
  }
  return h;
}

const Head& sampleTemplate() {
  static const Head h = skinOf(test::unriggedSample(SampleTessellation::Template));
  return h;
}

const std::shared_ptr<const AutoLandmarkTemplate>& prepared() {
  static const auto t = prepareAutoLandmarks(sampleTemplate().V, sampleTemplate().F, sampleTemplate().landmarks);
  return t;
}

// A lighter search (half the turns, three scales, seven stiffnesses), for the tests of properties that
// hold for any options: the same seed, the same result; Cancel in every stage.
const std::shared_ptr<const AutoLandmarkTemplate>& quick() {
  static const auto t = [] {
    AutoLandmarkOptions o;
    o.pose.angles = 12;
    o.pose.scales = {0.7, 1.0, 1.5};
    o.nonrigid.stiffness = {8, 4, 2, 1, 0.5, 0.25, 0.12};
    return prepareAutoLandmarks(sampleTemplate().V, sampleTemplate().F, sampleTemplate().landmarks, o);
  }();
  return t;
}

Head posed(const Head& h, const Similarity& s) {
  Head out = h;
  out.V = s.apply(h.V);
  for (Landmark& l : out.landmarks) l.position = s.apply(l.position);
  return out;
}

// Mean and largest distance of the placed landmarks to the true ones, in face sizes of the truth.
std::pair<double, double> errors(const AutoLandmarkResult& r, const std::vector<Landmark>& truth, double faceSize) {
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (const Landmark& t : truth)
    for (const Landmark& l : r.landmarks)
      if (l.name == t.name) {
        const double d = (l.position - t.position).norm() / faceSize;
        sum += d;
        worst = std::max(worst, d);
        ++n;
      }
  EXPECT_EQ(n, static_cast<int>(truth.size()));
  return {sum / std::max(1, n), worst};
}

double faceSizeOf(const std::vector<Landmark>& marks) {
  Vec3 c = Vec3::Zero();
  for (const Landmark& l : marks) c += l.position;
  c /= static_cast<double>(marks.size());
  double s = 0.0;
  for (const Landmark& l : marks) s += (l.position - c).squaredNorm();
  return std::sqrt(s / static_cast<double>(marks.size()));
}

// A UV sphere of the sample head's size: smooth and closed, it covers a head's outline but has none of
// its features.
Head sphere(double radius) {
  Head h;
  constexpr int kRings = 30, kSegments = 60;
  h.V.resize((kRings + 1) * kSegments, 3);
  for (int i = 0; i <= kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      const double th = std::numbers::pi * i / kRings, ph = 2.0 * std::numbers::pi * j / kSegments;
      h.V.row(i * kSegments + j) =
          radius * Vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)).transpose();
    }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      const int a = i * kSegments + j, b = i * kSegments + (j + 1) % kSegments;
      h.F.add({a, a + kSegments, b + kSegments, b});
    }
  return h;
}

Head plate(int n, double size) {
  Head h;
  h.V.resize(n * n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) h.V.row(i * n + j) = Vec3(size * i / (n - 1), size * j / (n - 1), 0.0).transpose();
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) h.F.add({i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1, i * n + j + 1});
  return h;
}

}  // namespace

TEST(MirrorLandmarkName, PairsThe68PointAndSidedNames) {
  EXPECT_EQ(mirrorLandmarkName("ict_36"), "ict_45");
  EXPECT_EQ(mirrorLandmarkName("ict_45"), "ict_36");
  EXPECT_EQ(mirrorLandmarkName("0"), "16");
  EXPECT_EQ(mirrorLandmarkName("ibug_66"), "");  // the inner lower lip's middle
  EXPECT_EQ(mirrorLandmarkName("ict_30"), "");
  EXPECT_EQ(mirrorLandmarkName("eye_outer_L"), "eye_outer_R");
  EXPECT_EQ(mirrorLandmarkName("brow_inner_R"), "brow_inner_L");
  EXPECT_EQ(mirrorLandmarkName("nose_tip"), "");
}

TEST(HeadPose, WeightedSimilarityRecoversAKnownTransformAndIgnoresZeroWeights) {
  Rng rng(3);
  MatrixX3d A(40, 3);
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    A.row(i) = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).transpose();
  Similarity truth;
  truth.rotation = test::randomRotation(rng);
  truth.scale = 2.5;
  truth.translation = Vec3(1, -2, 3);
  MatrixX3d B = truth.apply(A);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(A.rows());
  B.row(7) += Vec3(50, 0, 0).transpose();  // an outlier, weighted out
  w(7) = 0.0;
  const Similarity s = weightedSimilarity(A, B, w);
  EXPECT_NEAR(s.scale, 2.5, 1e-9);
  EXPECT_LT((s.rotation - truth.rotation).norm(), 1e-9);
  EXPECT_LT((s.translation - truth.translation).norm(), 1e-9);
  EXPECT_THROW((void)weightedSimilarity(A, B, Eigen::VectorXd::Zero(A.rows())), InvalidInput);
  EXPECT_THROW((void)weightedSimilarity(A, B.topRows(5), w), InvalidInput);
}

TEST(HeadPose, FindsTheSampleHeadsMirrorPlaneInAnyPose) {
  Rng rng(5);
  const Head& h = sampleTemplate();
  for (int trial = 0; trial < (test::kSanitized ? 1 : 3); ++trial) {
    Similarity s;
    s.rotation = test::randomRotation(rng);
    s.scale = std::pow(10.0, rng.uniform(-1, 2));
    const Head p = posed(h, s);
    Rng samples(1);
    const SymmetryPlane plane = findSymmetryPlane(sampleSurface(p.V, p.F.triangulate(), 4000, samples));
    // The sample head is built mirror-symmetric about x = 0.
    const Vec3 truth = s.rotation * Vec3::UnitX();
    EXPECT_GT(std::abs(plane.plane.normal.dot(truth)), std::cos(2.0 * std::numbers::pi / 180.0)) << "trial " << trial;
  }
}

TEST(AutoLandmarks, PlacesTheSampleLandmarksOnAnotherTessellationInAnyPoseAndUnit) {
  SampleHeadOptions o;
  o.tessellation = SampleTessellation::Target;
  o.vertices = 9000;
  const Head target = skinOf(test::unriggedSample(SampleTessellation::Target, o));
  Rng rng(11);
  const std::vector<std::pair<const char*, double>> poses{
      {"as is", 1.0}, {"Z up, metres", 0.01}, {"random, millimetres", 10.0}, {"random, x100", 100.0}};
  for (const auto& [name, scale] : poses) {
    if (test::kSanitized && scale < 100.0) continue;  // slow there: one random pose
    Similarity s;
    s.scale = scale;
    if (std::string(name) == "Z up, metres")
      s.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
    if (std::string(name).starts_with("random")) s.rotation = test::randomRotation(rng);
    s.translation = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 30.0 * scale;
    const Head p = posed(target, s);
    const AutoLandmarkResult r = autoLandmarks(*prepared(), p.V, p.F);
    const auto [mean, worst] = errors(r, p.landmarks, faceSizeOf(p.landmarks));
    std::cout << name << ": mean " << mean << ", largest " << worst << " face sizes; pose score " << r.poseScore << ", "
              << r.flaggedCount() << " flagged, " << r.times.total << " s (mirror plane " << r.times.symmetry << ", pose "
              << r.times.pose << ", registration " << r.times.nonrigid << ", confidence " << r.times.confidence << ")\n";
    // The truth is each tessellation's nearest vertex to the feature (about 0.02 face sizes apart here).
    EXPECT_LT(mean, 0.06) << name;
    EXPECT_LT(worst, 0.12) << name;
    EXPECT_NEAR(r.pose.scale, scale, 0.1 * scale) << name;
    EXPECT_FALSE(r.mouth.open) << name << ": a closed mouth";
  }
}

TEST(AutoLandmarks, TheSameSeedGivesTheSameLandmarks) {
  const Head& h = sampleTemplate();
  const AutoLandmarkResult a = autoLandmarks(*quick(), h.V, h.F);
  const AutoLandmarkResult b = autoLandmarks(*quick(), h.V, h.F);
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t k = 0; k < a.landmarks.size(); ++k) EXPECT_EQ(a.landmarks[k], b.landmarks[k]);
  // The template onto itself: every landmark where it is.
  const auto [mean, worst] = errors(a, h.landmarks, faceSizeOf(h.landmarks));
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(worst, 0.05);
}

TEST(AutoLandmarks, APlateASphereAnEmptyMeshAndNonFinitePositionsAreRefused) {
  const Head p = plate(30, 0.3);
  try {
    (void)autoLandmarks(*prepared(), p.V, p.F);
    ADD_FAILURE() << "a plate got landmarks";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("does not look like a head"), std::string::npos) << e.what();
  }
  // A sphere is laid on well enough, but the fit must flatten the nose and fill the sockets.
  const double radius = 0.5 * sampleTemplate().V.colwise().maxCoeff().maxCoeff();
  try {
    (void)autoLandmarks(*prepared(), sphere(radius).V, sphere(radius).F);
    ADD_FAILURE() << "a sphere got landmarks";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("does not have the template's features"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)autoLandmarks(*prepared(), MatrixX3d(), PolygonList()), InvalidInput);
  Head bad = sampleTemplate();
  bad.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)autoLandmarks(*prepared(), bad.V, bad.F), InvalidInput);
  EXPECT_THROW((void)prepareAutoLandmarks(bad.V, bad.F, sampleTemplate().landmarks), InvalidInput);
  const std::vector<Landmark> three(sampleTemplate().landmarks.begin(), sampleTemplate().landmarks.begin() + 3);
  EXPECT_THROW((void)prepareAutoLandmarks(sampleTemplate().V, sampleTemplate().F, three), InvalidInput);
}

TEST(AutoLandmarks, CancelStopsThePlacementInEachStage) {
  const Head& h = sampleTemplate();
  // Cancelled once the placement has passed `at` of the bar: the pose search, the registration, the second fit.
  for (const double at : {0.2, 0.5, 0.9}) {
    struct Cancelling : Progress {
      void report(double fraction, const std::string& stage) override {
        Progress::report(fraction, stage);
        highest = std::max(highest, fraction);
        if (fraction > at) cancel();
      }
      double at = 0.0, highest = 0.0;
    } cancelling;
    cancelling.at = at;
    EXPECT_THROW((void)autoLandmarks(*quick(), h.V, h.F, &cancelling), Cancelled) << at;
    EXPECT_LT(cancelling.highest, at + 0.1) << at;  // stopped soon after
  }
}

}  // namespace mien

namespace mien {
namespace {

// A 68-point set (ict_0 .. ict_67) of points on a grid, with the inner lips (61-63 over 65-67)
// `gap` mouth widths apart and the inner corners 60, 64 one unit apart.
std::vector<Landmark> points68(double gap) {
  std::vector<Landmark> out;
  for (int k = 0; k < 68; ++k) out.push_back({"ict_" + std::to_string(k), -1, Vec3(k % 9, k / 9, 0.3 * (k % 4))});
  const auto at = [&](int k, double x, double y) { out[static_cast<size_t>(k)].position = Vec3(x, y, 5.0); };
  at(60, 0.0, 0.0);
  at(64, 1.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    at(61 + i, 0.25 * (i + 1), 0.5 * gap);
    at(67 - i, 0.25 * (i + 1), -0.5 * gap);
  }
  return out;
}

}  // namespace

TEST(AutoLandmarks, TheMouthCheckSaysAnOpenMouth) {
  const std::vector<Landmark> templ = points68(0.02);
  for (auto& [gap, open] : std::vector<std::pair<double, bool>>{{0.02, false}, {0.1, false}, {0.25, true}}) {
    const MouthCheck m = checkMouth(templ, points68(gap));
    EXPECT_NEAR(m.gap, gap, 1e-12);
    EXPECT_NEAR(m.templateGap, 0.02, 1e-12);
    EXPECT_EQ(m.open, open) << gap;
  }
  // Without inner lips (Mien's 25 names) there is no gap to measure, and it is not taken for open.
  const Head& h = sampleTemplate();
  const MouthCheck named = checkMouth(h.landmarks, h.landmarks);
  EXPECT_EQ(named.gap, -1.0);
  EXPECT_FALSE(named.open);
  // Coincident inner corners are no gap either.
  std::vector<Landmark> folded = points68(0.3);
  folded[64].position = folded[60].position;
  EXPECT_EQ(checkMouth(templ, folded).gap, -1.0);
  EXPECT_FALSE(checkMouth(templ, folded).open);
}

}  // namespace mien
