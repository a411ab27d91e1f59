// The evaluation of automatic landmarks on real heads (label real-data): the ICT generic neutral with
// its 68 landmarks as the template; as targets ICT identities 000-005 re-tessellated by isotropic
// remeshing (skin only, or with the eye and mouth parts of the identity's own mesh), each turned to
// random orientations, Z-up and Y-up, and scaled by 0.1, 1, 10 and 100; the exaggerated identity;
// and facecap against resources/landmarks/facecap-68.json. Per head: the mean and largest error in mm
// at the head's true scale and in % of its diagonal, the time and the flagged landmarks. The sanitized
// tree runs one pose of identities 0, 1 and 4 and the transfer onto identity 1; the plain build all.
#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/transfer/auto_landmarks.h"
#include "core/transfer/fit.h"
#include "core/transfer/transfer_stage.h"
#include "tests/support/fixtures.h"
#include "tests/support/ict_data.h"
#include "tests/support/remesh.h"
#include "tests/support/sanitizers.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace mien {

namespace {

constexpr int kSkinVertices = test::kIctSkinVertices;
const test::IctData& ict() { return test::ictData(); }

struct Target {
  std::string name;
  MatrixX3d V;
  PolygonList F;
  std::vector<Landmark> truth;  // by position
  double mmPerUnit = 10.0;      // ICT is in centimetres
  bool openMouth = false;
};

const std::shared_ptr<const AutoLandmarkTemplate>& ictTemplate() {
  static const auto t = prepareAutoLandmarks(ict().neutral.positions, ict().neutral.faces, ict().landmarks);
  return t;
}

MatrixX3d identity(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "ict-facekit/identity%03d.obj", k);
  return importScene(test::sharedData(name)).scene.meshes[0].positions;
}

// The identity's skin remeshed to `vertices`; with `parts`, the identity's own eyeballs, sockets,
// teeth and mouth bag appended (ICT's vertices past the skin).
Target remeshed(const std::string& name, const MatrixX3d& V, int vertices, bool parts) {
  const test::RemeshResult m = test::remeshIsotropic(V.topRows(kSkinVertices), ict().skin, vertices);
  Target t{name, m.positions, PolygonList::fromTriangles(m.triangles), {}};
  if (parts) {
    const auto offset = static_cast<int>(t.V.rows()) - kSkinVertices;
    const MatrixX3d rest = V.bottomRows(V.rows() - kSkinVertices);
    t.V.conservativeResize(t.V.rows() + rest.rows(), 3);
    t.V.bottomRows(rest.rows()) = rest;
    const MatrixX3i all = ict().neutral.faces.triangulate();
    for (Eigen::Index f = 0; f < all.rows(); ++f)
      if (all.row(f).minCoeff() >= kSkinVertices) t.F.add({all(f, 0) + offset, all(f, 1) + offset, all(f, 2) + offset});
  }
  for (const Landmark& l : ict().landmarks) t.truth.push_back({l.name, -1, V.row(l.vertex).transpose()});
  return t;
}

struct Pose {
  std::string name;
  Similarity s;
};

Pose pose(int kind, double scale, Rng& rng) {
  Pose p;
  p.s.scale = scale;
  if (kind == 0) {
    p.name = "random";
    p.s.rotation = test::randomRotation(rng);
  } else if (kind == 1) {
    p.name = "Z-up";
    p.s.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  } else {
    p.name = "Y-up turned";
    p.s.rotation = Eigen::AngleAxisd(rng.uniform(0, 2 * std::numbers::pi), Vec3::UnitY()).toRotationMatrix();
  }
  p.s.translation = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 20.0 * scale;
  p.name += " x" + std::to_string(scale).substr(0, std::to_string(scale).find('.') + (scale < 1 ? 2 : 0));
  return p;
}

struct Tally {
  int landmarks = 0, flagged = 0, wrong = 0, wrongFlagged = 0, farUnflagged = 0;
  void print() const {
    std::printf(
        "landmarks %d, flagged %d (%.1f %%); off by more than 2.5 mm: %d, of them flagged %d; P(wrong | flagged) %.3f, "
        "P(wrong | unflagged) %.4f; more than 5 mm off and unflagged: %d\n",
        landmarks, flagged, 100.0 * flagged / std::max(1, landmarks), wrong, wrongFlagged,
        static_cast<double>(wrongFlagged) / std::max(1, flagged),
        static_cast<double>(wrong - wrongFlagged) / std::max(1, landmarks - flagged), farUnflagged);
  }
};

// Places the landmarks on `t` posed by `p`; prints the row and adds to the tally. Returns the mean error in mm.
double evaluate(const Target& t, const Pose& p, Tally& tally, double* largestUnflagged = nullptr) {
  const MatrixX3d V = p.s.apply(t.V);
  const AutoLandmarkResult r = autoLandmarks(*ictTemplate(), V, t.F);
  const double diagonal = (t.V.colwise().maxCoeff() - t.V.colwise().minCoeff()).norm();
  EXPECT_EQ(r.mouth.open, t.openMouth) << t.name << ": inner lip gap " << r.mouth.gap;
  double sum = 0.0, worst = 0.0, worstUnflagged = 0.0;
  EXPECT_EQ(r.landmarks.size(), t.truth.size());
  for (size_t k = 0; k < r.landmarks.size() && k < t.truth.size(); ++k) {
    EXPECT_EQ(r.landmarks[k].name, t.truth[k].name);
    const double units = (r.landmarks[k].position - p.s.apply(t.truth[k].position)).norm() / p.s.scale;
    const double mm = units * t.mmPerUnit;
    sum += mm;
    worst = std::max(worst, mm);
    const bool flagged = r.confidence[k].flagged;
    if (std::getenv("MIEN_EVAL_LANDMARKS")) {  // every landmark's error and signals, for calibrating the flags
      const LandmarkConfidence& c = r.confidence[k];
      std::printf("  %-8s %6.2f mm %c res %.4f str %.3f agr %.4f mir %.4f snap %.4f bnd %.3f conf %.2f\n",
                  r.landmarks[k].name.c_str(), mm, flagged ? 'F' : ' ', c.residual, c.stretch, c.agreement, c.mirror, c.snap,
                  c.boundary, c.confidence);
    }
    if (!flagged) worstUnflagged = std::max(worstUnflagged, mm);
    ++tally.landmarks;
    tally.flagged += flagged ? 1 : 0;
    tally.wrong += mm > 2.5 ? 1 : 0;
    tally.wrongFlagged += mm > 2.5 && flagged ? 1 : 0;
    tally.farUnflagged += mm > 5.0 && !flagged ? 1 : 0;
  }
  const double mean = sum / static_cast<double>(std::max<size_t>(1, r.landmarks.size()));
  std::printf("| %-26s | %-16s | %5.2f | %5.2f | %5.3f | %5.3f | %2d | %5.2f | %4.2f | %5.3f |\n", t.name.c_str(), p.name.c_str(),
              mean, worst, 100.0 * mean / (t.mmPerUnit * diagonal), 100.0 * worst / (t.mmPerUnit * diagonal), r.flaggedCount(),
              r.times.total, r.poseScore, r.landmarkMotion);
  std::fflush(stdout);
  if (largestUnflagged) *largestUnflagged = worstUnflagged;
  return mean;
}

void header() {
  std::printf(
      "| head | pose | mean mm | largest mm | mean %% diag | largest %% diag | flagged | seconds | pose score |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
}

}  // namespace

TEST(AutoLandmarksEval, IctIdentitiesInEveryPoseAndScale) {
  Rng rng(2028);
  const std::vector<double> scales{0.1, 1.0, 10.0, 100.0};
  Tally tally;
  header();
  for (int k = 0; k <= 5; ++k) {
    if (test::kSanitized && k != 0 && k != 1 && k != 4) continue;  // sanitized: skin, with parts, skin
    const Target t =
        remeshed("identity " + std::to_string(k) + (k % 2 ? " with parts" : " skin"), identity(k), 9000 + 1000 * k, k % 2 == 1);
    // Sanitized: one pose and scale per identity, the kinds and scales taken in turn.
    const int poses = test::kSanitized ? 1 : 8;
    for (int i = 0; i < poses; ++i) {
      const int n = test::kSanitized ? k : i;
      const Pose p = pose(n % 3, scales[static_cast<size_t>(n) % scales.size()], rng);
      double unflagged = 0.0;
      const double mean = evaluate(t, p, tally, &unflagged);
      EXPECT_LE(mean, 1.5) << t.name << ", " << p.name;
      EXPECT_LE(unflagged, 5.0) << t.name << ", " << p.name << ": a landmark more than 5 mm off is not flagged";
    }
  }
  tally.print();
  EXPECT_EQ(tally.farUnflagged, 0);
  // A flagged landmark is wrong more often than an unflagged one.
  if (tally.wrong > 0) {
    EXPECT_GT(static_cast<double>(tally.wrongFlagged) / std::max(1, tally.flagged),
              static_cast<double>(tally.wrong - tally.wrongFlagged) / std::max(1, tally.landmarks - tally.flagged));
  }
}

namespace {

// Every ICT expression copied onto `t` (unposed) with the given target landmarks, the shapes of the
// target's first mesh in the order of ict().deltas.
std::vector<MatrixX3d> transferred(const Target& t, const std::vector<Landmark>& marks) {
  const FitResult fit = fitTemplate(ict().neutral.positions, ict().neutral.faces, ict().landmarks, t.V, t.F, marks);
  std::vector<MorphTarget> expressions;
  for (const auto& [name, delta] : ict().deltas) expressions.push_back({name, delta});
  Scene target;
  target.meshes.push_back({});
  target.meshes[0].name = "head";
  target.meshes[0].positions = t.V;
  target.meshes[0].faces = t.F;
  CopyStageOptions o;
  o.clip = false;
  const CopyStageResult c = runCopyStage(fit, ict().neutral, expressions, target, o, nullptr);
  std::vector<MatrixX3d> out;
  for (const MorphTarget& m : c.scene.meshes[0].morphTargets) out.push_back(m.deltas);
  return out;
}

// Σ|a - b| / Σ|b| over every vertex of every shape.
double relative(const std::vector<MatrixX3d>& a, const std::vector<MatrixX3d>& b) {
  double err = 0.0, size = 0.0;
  for (size_t e = 0; e < a.size() && e < b.size(); ++e) {
    err += (a[e] - b[e]).rowwise().norm().sum();
    size += b[e].rowwise().norm().sum();
  }
  return size > 0.0 ? err / size : 0.0;
}

}  // namespace

// `transfer` with automatic target landmarks against the same run with the true ones: each one's
// relative error against ICT's ground truth, and how far the two results are apart.
TEST(AutoLandmarksEval, TransferWithAutomaticLandmarksAgainstTrueOnes) {
  std::printf(
      "| head | error with true landmarks %% | error with automatic %% | ratio | automatic run against true run %% |\n"
      "|---|---|---|---|---|\n");
  for (int k = 0; k < 6; ++k) {
    if (test::kSanitized && k != 1) continue;  // sanitized: the identity with the largest ratio
    const MatrixX3d id = identity(k);
    const Target t = remeshed("identity " + std::to_string(k), id, 9000 + 1000 * k, false);
    const AutoLandmarkResult placed = autoLandmarks(*ictTemplate(), t.V, t.F);
    const test::SkinTruth truth(id);
    const std::vector<SurfacePoint> on = truth.locate(t.V);
    std::vector<MatrixX3d> gt;
    for (const auto& [name, delta] : ict().deltas) gt.push_back(test::SkinTruth::at(on, delta));
    const std::vector<MatrixX3d> withTrue = transferred(t, t.truth), withAuto = transferred(t, placed.landmarks);
    const double eTrue = relative(withTrue, gt), eAuto = relative(withAuto, gt), apart = relative(withAuto, withTrue);
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", t.name.c_str(), 100 * eTrue, 100 * eAuto, eAuto / eTrue, 100 * apart);
    std::fflush(stdout);
    // The automatic run's result is within 10 % (relative error) of the run with the true landmarks.
    EXPECT_LE(apart, 0.10) << t.name;
  }
}

// Targets with an open mouth: ICT identities with jawOpen (at 40 % and in full), re-tessellated, and
// facecap's own jawOpen. The result says so, and on ICT every landmark more than 5 mm off is flagged
// (the lips, chin and jaw line of a closed mouth are laid on them).
TEST(AutoLandmarksEval, AnOpenMouthIsSaid) {
  const auto delta = [](const std::string& name) -> const MatrixX3d& {
    for (const auto& [n, d] : ict().deltas)
      if (n == name) return d;
    throw InvalidInput("no ICT expression " + name);
  };
  Rng rng(11);
  Tally tally;
  header();
  struct Case {
    int identity;
    const char* expression;
    double weight;
  };
  for (const Case& c : std::vector<Case>{{1, "jawOpen", 0.4}, {3, "jawOpen", 1.0}, {4, "jawOpen", 0.25}}) {
    if (test::kSanitized && c.identity != 1) continue;  // sanitized: one case
    Target t =
        remeshed("identity " + std::to_string(c.identity) + " " + c.expression + " " + std::to_string(c.weight).substr(0, 4),
                 identity(c.identity) + c.weight * delta(c.expression), 10000, false);
    t.openMouth = true;
    double unflagged = 0.0;
    (void)evaluate(t, pose(0, 1.0, rng), tally, &unflagged);
    EXPECT_LE(unflagged, 5.0) << t.name;
  }
  if (!test::kSanitized) {
    const MeshPart head = importScene(test::sharedData("facecap/facecap_head_jawOpen.obj")).scene.meshes[0];
    Target f{"facecap jawOpen", head.positions, head.faces, {}, 10.0, true};
    for (const Landmark& l : loadLandmarks(std::string(MIEN_SOURCE_DIR) + "/resources/landmarks/facecap-68.json").landmarks)
      f.truth.push_back({l.name, -1, head.positions.row(l.vertex).transpose()});
    (void)evaluate(f, pose(1, 1.0, rng), tally);
  }
  tally.print();
}

TEST(AutoLandmarksEval, ExaggeratedIdentityAndFacecap) {
  Rng rng(7);
  Tally tally;
  header();
  const MatrixX3d exaggerated = ict().neutral.positions + 2.5 * (identity(0) - ict().neutral.positions);
  const Target t = remeshed("identity 0 x2.5", exaggerated, 10000, false);
  double unflagged = 0.0;
  EXPECT_LE(evaluate(t, pose(0, 1.0, rng), tally, &unflagged), 1.5);
  EXPECT_LE(unflagged, 5.0);
  // facecap: its own topology, against the committed landmark ids.
  const MeshPart head = importScene(test::sharedData("facecap/facecap_head_neutral.obj")).scene.meshes[0];
  Target f{"facecap", head.positions, head.faces, {}, 10.0};
  for (const Landmark& l : loadLandmarks(std::string(MIEN_SOURCE_DIR) + "/resources/landmarks/facecap-68.json").landmarks)
    f.truth.push_back({l.name, -1, head.positions.row(l.vertex).transpose()});
  const double mean = evaluate(f, pose(1, 1.0, rng), tally);
  EXPECT_LE(mean, 3.0);
  tally.print();
}

}  // namespace mien
