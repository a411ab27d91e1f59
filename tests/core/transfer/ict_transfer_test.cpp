// Expression transfer on real data (../shared/data/ict-facekit): the generic neutral template with its
// 68 landmark vertices, onto an ICT identity re-tessellated to another topology by quadric
// decimation of its skin (face, head, neck). Decimation keeps the surviving vertices where they
// were, so the ground truth on the target is exact: identity + (expression - neutral) at each
// surviving vertex. The figures are printed; the assertions are the bars.
#include "core/base/build_config.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/mesh/decimate.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/fit.h"
#include "core/transfer/self_check.h"
#include "core/transfer/target_readout.h"
#include "tests/support/fixtures.h"
#include "tests/support/ict_data.h"
#include "tests/support/sanitizers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace mien {

namespace {

constexpr int kSkinVertices = test::kIctSkinVertices;

struct Ict : test::IctData {
  MatrixX3d identity;  // identity000
};

const Ict& ict() {
  static const Ict data = [] {
    Ict d{test::ictData(), {}};
    d.identity = importScene(test::sharedData("ict-facekit/identity000.obj")).scene.meshes[0].positions;
    return d;
  }();
  return data;
}

struct Target {
  MatrixX3d V;
  PolygonList F;
  std::vector<int> source;  // ICT vertex of each target vertex
  std::vector<Landmark> landmarks;
};

// The identity's skin, decimated to `vertices`; landmarks by position (snapped on the new surface).
Target makeTarget(const MatrixX3d& identity, int vertices) {
  const Ict& d = ict();
  PolygonList skin;
  for (int f = 0; f < d.neutral.faces.size(); ++f) {
    const auto c = d.neutral.faces.face(f);
    if (std::all_of(c.begin(), c.end(), [](int v) { return v < kSkinVertices; })) skin.add(std::vector<int>(c.begin(), c.end()));
  }
  const DecimateResult dec = decimate(identity.topRows(kSkinVertices), skin, {vertices});
  Target t{dec.positions, PolygonList::fromTriangles(dec.triangles), dec.sourceVertex, {}};
  for (const Landmark& l : d.landmarks) t.landmarks.push_back({l.name, -1, identity.row(l.vertex).transpose()});
  return t;
}

struct Figures {
  double relative = 0, mean = 0, p95 = 0, max = 0;
  int violations = 0;
  int masked = 0;
  double seconds = 0;
};

// Transfers every expression onto the target's topology and compares with the ground truth.
Figures measure(const Target& target, const FitOptions& options, bool deformation = false) {
  const Ict& d = ict();
  const FitResult r =
      fitTemplate(d.neutral.positions, d.neutral.faces, d.landmarks, target.V, target.F, target.landmarks, options);
  const TargetReadout readout(r, d.neutral.faces, target.V, target.F);
  std::unique_ptr<DeformationTransfer> transfer;
  if (deformation) transfer = std::make_unique<DeformationTransfer>(r, d.neutral.faces);
  Figures f;
  f.violations = r.refine.after.count();
  f.masked = r.maskedVertices;
  f.seconds = r.times.total;
  std::vector<double> errors;
  double sumErr = 0, sumMotion = 0;
  for (const auto& [name, delta] : d.deltas) {
    const MatrixX3d out = readout.apply(transfer ? transfer->apply(delta) : copyExpressionDelta(r, d.neutral.faces, delta));
    for (Eigen::Index k = 0; k < target.V.rows(); ++k) {
      const int src = target.source[static_cast<size_t>(k)];
      const double e = (out.row(k) - delta.row(src)).norm();  // out - gt, both on the same neutral vertex
      errors.push_back(e / r.targetDiagonal);
      sumErr += e;
      sumMotion += delta.row(src).norm();
    }
  }
  std::sort(errors.begin(), errors.end());
  f.relative = sumErr / sumMotion;
  for (double e : errors) f.mean += e;
  f.mean /= static_cast<double>(errors.size());
  f.p95 = errors[static_cast<size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  f.max = errors.back();
  return f;
}

void print(const char* label, const Figures& f) {
  std::printf(
      "%-34s relative %5.1f %%  vertex error mean %.4f %%  p95 %.4f %%  max %.3f %% of the diagonal  violations %d"
      "  fitted vertices %d  fit %.2f s\n",
      label, 100 * f.relative, 100 * f.mean, 100 * f.p95, 100 * f.max, f.violations, f.masked, f.seconds);
}

// `withCeres`: also the Ceres refine (minutes under the sanitizers, where one head has it).
void compareMethods(const MatrixX3d& identity, const char* title, bool withCeres = true) {
  const Target target = makeTarget(identity, 4000);
  std::printf("%s: template %d vertices -> target %d vertices (decimated skin), %zu expressions\n", title,
              ict().neutral.vertexCount(), static_cast<int>(target.V.rows()), ict().deltas.size());
  FitOptions seed;  // the seed's method: the target split until m > n, nearest vertex, inverse distance (power 1)
  seed.subdivideTarget = true;
  seed.map.method = MapMethod::NearestVertex;
  seed.field.kernel = FieldKernel::Shepard;
  seed.field.shepardPower = 1.0;
  seed.refine.solver = RefineSolver::None;
  FitOptions closest;
  closest.refine.solver = RefineSolver::None;
  FitOptions refined;
  refined.refine.solver = RefineSolver::Eigen;
  FitOptions ceres;
  ceres.refine.solver = RefineSolver::Ceres;
  const Figures a = measure(target, seed), b = measure(target, closest), c = measure(target, refined),
                e = measure(target, refined, true);
  print("the seed: subdivided, nearest vertex", a);
  print("closest point, no refine", b);
  print("closest point + Eigen refine", c);
  print("  + deformation transfer", e);
  if (MIEN_HAVE_CERES && withCeres) {
    const Figures g = measure(target, ceres);
    print("closest point + Ceres refine", g);
    EXPECT_EQ(g.violations, 0);
    EXPECT_LT(g.relative, 0.5);
  }
  // A decimated target keeps its vertices on the identity's, so the seed's nearest vertex of the split
  // target snaps onto them and is nearly exact there, but leaves the neighbour order broken; the
  // refine leaves none. transfer_eval_test's remeshed targets are the measure of sliding.
  EXPECT_GT(a.violations, 0);
  EXPECT_EQ(c.violations, 0);
  EXPECT_EQ(e.violations, 0);
  EXPECT_LT(c.relative, 0.5);  // far better than leaving the face neutral (100 %)
  EXPECT_LT(e.relative, 0.5);
}

}  // namespace

TEST(IctTransfer, OntoADecimatedIdentity) { compareMethods(ict().identity, "ICT identity000"); }

TEST(IctTransfer, OntoAnExaggeratedIdentity) {
  const MatrixX3d exaggerated = ict().neutral.positions + 2.5 * (ict().identity - ict().neutral.positions);
  // The sanitized tree checks the Ceres refine on the decimated identity only (OntoADecimatedIdentity).
  compareMethods(exaggerated, "ICT neutral + 2.5 x (identity000 - neutral)", !test::kSanitized);
}

// ICT -> facecap (a different artist head, 2,694 vertices, no neck). Its landmark ids
// (resources/landmarks/facecap-68.json) were chosen by aligning the ICT face to it (scaled ICP) and
// taking the facecap vertex nearest each of ICT's 68 landmarks, then checked by eye. facecap's own
// morph targets are an approximate reference (another artist's shapes): the error is reported only.
TEST(IctTransfer, OntoFacecap) {
  const Ict& d = ict();
  const std::string dir = test::sharedData("facecap");
  const MeshPart target = importScene(dir + "/facecap_head_neutral.obj").scene.meshes[0];
  const LandmarkSet landmarks = loadLandmarks(std::string(MIEN_SOURCE_DIR) + "/resources/landmarks/facecap-68.json");
  ASSERT_EQ(landmarks.landmarks.size(), 68u);
  for (RefineSolver solver : {RefineSolver::Eigen, RefineSolver::Ceres}) {
    if (solver == RefineSolver::Ceres && !MIEN_HAVE_CERES) continue;
    // The Ceres fit of this head takes about four minutes under the sanitizers: there the Ceres
    // refine is left to the solver tests (FitSolver.*), and the plain build runs it here.
    if (solver == RefineSolver::Ceres && test::kSanitized) continue;
    FitOptions o;
    o.refine.solver = solver;
    const FitResult r =
        fitTemplate(d.neutral.positions, d.neutral.faces, d.landmarks, target.positions, target.faces, landmarks.landmarks, o);
    EXPECT_EQ(r.refine.after.count(), 0);
    // The fall-back to the thin-plate field (FitOptions::fieldFallback) never leaves more fold-overs
    // than the field asked for alone (checked with the Eigen refine: a Ceres fit takes minutes
    // under the sanitizers).
    if (solver == RefineSolver::Eigen) {
      FitOptions alone = o;
      alone.fieldFallback = false;
      const FitResult single = fitTemplate(d.neutral.positions, d.neutral.faces, d.landmarks, target.positions, target.faces,
                                           landmarks.landmarks, alone);
      EXPECT_LE(r.refine.after.count(), single.refine.after.count());
      EXPECT_EQ(r.fieldFellBack, single.refine.after.count() > 0 && r.refine.after.count() < single.refine.after.count());
      if (r.fieldFellBack) {
        EXPECT_EQ(r.fieldFallbackFolds, single.refine.after.count());
      }
      std::printf("ICT -> facecap: the affine Shepard field alone leaves %d fold-overs; the result is the %s field's\n",
                  single.refine.after.count(), r.fieldFellBack ? "thin-plate" : "affine Shepard");
    }
    const TargetReadout readout(r, d.neutral.faces, target.positions, target.faces);
    const SelfCheck check(r, target.positions, target.faces, readout);
    std::printf(
        "ICT -> facecap (asked %s, result from %s): landmark RMS %.3f cm, %d fitted vertices, fold-overs %d -> %d, residual mean "
        "%.3f %%\n",
        solver == RefineSolver::Ceres ? "ceres" : "eigen", r.refine.solver.c_str(), r.alignment.rms, r.maskedVertices,
        r.refine.before.count(), r.refine.after.count(), 100 * r.residualMean);
    double sumErr = 0, sumMotion = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string stem = e.path().stem().string();
      const std::string prefix = "facecap_head_";
      if (stem.rfind(prefix, 0) != 0 || stem == "facecap_head_neutral") continue;
      const std::string name = stem.substr(prefix.size());
      // The ICT offsets of the same expression (facecap's browInnerUp is ICT's _L plus _R).
      MatrixX3d delta = MatrixX3d::Zero(d.neutral.vertexCount(), 3);
      int found = 0;
      for (const auto& [n, dd] : d.deltas)
        if (n == name || n == name + "_L" || n == name + "_R") {
          delta += dd;
          ++found;
        }
      if (found == 0) continue;
      const MatrixX3d truth = importScene(e.path().string()).scene.meshes[0].positions - target.positions;
      const MatrixX3d onTemplate = copyExpressionDelta(r, d.neutral.faces, delta);
      const MatrixX3d out = readout.apply(onTemplate);
      const double err = (out - truth).rowwise().norm().sum(), motion = truth.rowwise().norm().sum();
      sumErr += err;
      sumMotion += motion;
      // Contact figures: the transferred shape against facecap's own (self_check.h).
      const SelfCheckFigures ours = check(onTemplate, out), theirs = check(onTemplate, truth);
      std::printf(
          "  %-14s relative error %5.1f %%  eye opening L %5.1f / R %5.1f %% (facecap's own %5.1f / %5.1f)  lip gap %.3f "
          "(own %.3f) cm  lips crossing %d (own %d)\n",
          name.c_str(), 100 * err / motion, ours.eyeOpeningL, ours.eyeOpeningR, theirs.eyeOpeningL, theirs.eyeOpeningR,
          ours.lipGap, theirs.lipGap, ours.lipCrossings, theirs.lipCrossings);
      EXPECT_EQ(ours.lipCrossings, 0) << name;  // lips that meet, not pass through each other
      if (name.rfind("eyeBlink", 0) == 0) {
        const bool left = name.back() == 'L';
        EXPECT_NEAR(left ? ours.eyeOpeningL : ours.eyeOpeningR, left ? theirs.eyeOpeningL : theirs.eyeOpeningR, 10.0) << name;
      }
    }
    std::printf("  all            relative error %5.1f %%\n", 100 * sumErr / sumMotion);
    EXPECT_GT(sumMotion, 0.0);
  }
}

}  // namespace mien
