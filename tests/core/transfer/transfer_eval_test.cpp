// The evaluation of expression transfer on real heads (../shared/data/ict-facekit): the ICT generic
// neutral with its 68 landmarks and every expression in the folder, onto ICT identities re-tessellated
// by isotropic remeshing (tests/support/remesh.h) to about 5,000 and 15,000 vertices, and onto an
// exaggerated identity (neutral + 2.5 x (identity000 - neutral)). A remeshed target's vertices lie
// anywhere on the identity's surface, so the ground truth of each is the expression's offset
// interpolated at its place on the identity: identity + (expression - neutral) there, exact for ICT's
// linear model. Per expression and region (eyes, mouth, rest) the table gives the relative error on
// the target's and on the template's topology, the largest vertex error, the blink's eye opening and
// the lips' gap, for the default pipeline, the seed's method and deformation transfer.
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/fit.h"
#include "core/transfer/openings.h"
#include "core/transfer/self_check.h"
#include "core/transfer/target_readout.h"
#include "tests/support/fixtures.h"
#include "tests/support/ict_data.h"
#include "tests/support/remesh.h"
#include "tests/support/sanitizers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace mien {

namespace {

constexpr int kSkinVertices = test::kIctSkinVertices;
using Ict = test::IctData;
const Ict& ict() { return test::ictData(); }

// A head of the evaluation: the target mesh and, for the ground truth, where each point lies on the identity.
struct Case {
  std::string name;
  MatrixX3d identity;  // ICT topology
  MatrixX3d V;
  PolygonList F;
  std::vector<Landmark> landmarks;  // by position
};

Case remeshed(const std::string& name, const MatrixX3d& identity, int vertices) {
  const test::RemeshResult m = test::remeshIsotropic(identity.topRows(kSkinVertices), ict().skin, vertices);
  Case c{name, identity, m.positions, PolygonList::fromTriangles(m.triangles), {}};
  for (const Landmark& l : ict().landmarks) c.landmarks.push_back({l.name, -1, identity.row(l.vertex).transpose()});
  return c;
}

using Truth = test::SkinTruth;

enum Region { kEyes, kMouth, kRest, kRegions };

// Eyes and mouth: within 0.75 of the opening's width of its corners' middle (the target's openings).
std::vector<int> regions(const MatrixX3d& P, const OpeningMap& openings) {
  std::vector<int> out(static_cast<size_t>(P.rows()), kRest);
  for (const Opening& o : openings.openings) {
    const int region = o.name == "mouth" ? kMouth : kEyes;
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      if ((P.row(i).transpose() - o.centre).norm() <= 0.75 * o.width) out[static_cast<size_t>(i)] = region;
  }
  return out;
}

struct Row {
  double relative = 0, region[kRegions] = {0, 0, 0};
  double relativeTemplate = 0, maxTarget = 0, maxTemplate = 0;
  double blinkL = -1, blinkR = -1, blinkTruthL = -1, blinkTruthR = -1;  // eye opening, % of neutral
  double lipGap = -1, lipGapTruth = -1;                                 // cm
  int lipCrossings = 0;
};

struct Pipeline {
  std::string name;
  FitOptions fit;
  bool deformation = false;
  bool nearestRead = false;   // the target's vertices take their nearest fitted vertex's offset (the seed's way)
  bool previousRead = false;  // the read-out as it was: the fit mask only, no openings, parts moved rigidly
  bool exactFit = false;      // the fit replaced by the truth: every template vertex at its place on the identity
  bool unscaled = false;      // the copy without the size ratio (the template's offsets turned, not scaled)
};

std::vector<Pipeline> pipelines() {
  Pipeline seed{"seed", {}, false};
  seed.fit.subdivideTarget = true;
  seed.fit.map.method = MapMethod::NearestVertex;
  seed.fit.field.kernel = FieldKernel::Shepard;
  seed.fit.field.shepardPower = 1.0;
  seed.fit.refine.solver = RefineSolver::None;
  seed.nearestRead = true;
  Pipeline shepard{"shepard field", {}, false, false, false};
  shepard.fit.field.kernel = FieldKernel::Shepard;
  seed.fit.fieldFallback = false;
  Pipeline thinPlate{"thin-plate field", {}, false, false, false};
  thinPlate.fit.field.kernel = FieldKernel::ThinPlate;
  // What the copy and the read-out lose with no fit error at all: the floor of the method.
  Pipeline exact{"exact fit", {}, false, false, false, true, false};
  Pipeline exactUnscaled{"exact fit, unscaled", {}, false, false, false, true, true};
  return {{"default", {}, false, false, false},
          {"default, read-out as before", {}, false, false, true},
          seed,
          {"deformation", {}, true, false, false},
          shepard,
          thinPlate,
          exact,
          exactUnscaled};
}

double relativeError(const MatrixX3d& out, const MatrixX3d& truth, const std::vector<int>* region = nullptr, int which = -1) {
  double err = 0, motion = 0;
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    if (region && (*region)[static_cast<size_t>(i)] != which) continue;
    err += (out.row(i) - truth.row(i)).norm();
    motion += truth.row(i).norm();
  }
  return motion > 0 ? err / motion : 0.0;
}

struct CaseResult {
  std::map<std::string, std::vector<std::pair<std::string, Row>>> rows;  // pipeline -> expression rows
  std::map<std::string, int> foldOvers;
};

CaseResult evaluate(const Case& c) {
  const Ict& d = ict();
  const Truth truth(c.identity);
  const std::vector<SurfacePoint> targetOnIdentity = truth.locate(c.V);
  CaseResult result;
  // Pipelines that differ only after the fit (read-out, copy, exact fit) share the default fit.
  std::optional<FitResult> defaultFit;
  const FitOptions defaults;
  for (const Pipeline& p : pipelines()) {
    const bool isDefault = p.fit.align == defaults.align && p.fit.field == defaults.field && p.fit.map == defaults.map &&
                           p.fit.refine == defaults.refine && p.fit.subdivideTarget == defaults.subdivideTarget &&
                           p.fit.margins == defaults.margins && p.fit.fieldFallback == defaults.fieldFallback;
    if (isDefault && !defaultFit)
      defaultFit = fitTemplate(d.neutral.positions, d.neutral.faces, d.landmarks, c.V, c.F, c.landmarks, defaults);
    FitResult r =
        isDefault ? *defaultFit : fitTemplate(d.neutral.positions, d.neutral.faces, d.landmarks, c.V, c.F, c.landmarks, p.fit);
    if (p.exactFit) r.fitted = c.identity;  // every part (sockets, lashes, teeth) where it is on the identity
    result.foldOvers[p.name] = r.refine.after.count();
    ReadoutOptions readoutOptions;
    if (p.previousRead) {
      readoutOptions.openings = false;
      readoutOptions.wholeComponents = false;
      readoutOptions.rigidTolerance = 1e9;
    }
    const TargetReadout readout(r, d.neutral.faces, c.V, c.F, readoutOptions);
    std::unique_ptr<DeformationTransfer> gradients;
    if (p.deformation) gradients = std::make_unique<DeformationTransfer>(r, d.neutral.faces);
    // The template's fitted part, located on the identity for its ground truth.
    std::vector<int> fittedRows;
    for (size_t i = 0; i < r.mask.size(); ++i)
      if (r.mask[i]) fittedRows.push_back(static_cast<int>(i));
    MatrixX3d fittedP(static_cast<Eigen::Index>(fittedRows.size()), 3);
    for (size_t k = 0; k < fittedRows.size(); ++k) fittedP.row(static_cast<Eigen::Index>(k)) = r.fitted.row(fittedRows[k]);
    const std::vector<SurfacePoint> fittedOnIdentity = truth.locate(fittedP);
    const OpeningMap& openings = readout.targetOpenings();
    const std::vector<int> region = regions(c.V, openings);
    std::vector<int> nearestFitted;  // the seed's read: each target vertex's nearest fitted vertex
    if (p.nearestRead) {
      const PointIndex index(fittedP);
      for (int k : index.nearest(c.V)) nearestFitted.push_back(fittedRows[static_cast<size_t>(k)]);
    }
    const int eyeL = openings.find("eye_L"), eyeR = openings.find("eye_R"), mouth = openings.find("mouth");
    const Vec3 up = faceUp(openings);
    auto gap = [&](int o, const MatrixX3d& posed) {
      return o < 0 ? -1.0 : openingGap(openings.openings[static_cast<size_t>(o)], posed);
    };
    for (const auto& [name, delta] : d.deltas) {
      CopyOptions copy;
      copy.scaleLocally = !p.unscaled;
      MatrixX3d onTemplate = gradients ? gradients->apply(delta) : copyExpressionDelta(r, d.neutral.faces, delta, copy);
      if (p.unscaled) onTemplate /= r.alignment.transform.scale;  // the alignment's turn only
      MatrixX3d out(c.V.rows(), 3);
      if (p.nearestRead)
        for (Eigen::Index j = 0; j < c.V.rows(); ++j) out.row(j) = onTemplate.row(nearestFitted[static_cast<size_t>(j)]);
      else
        out = readout.apply(onTemplate);
      const MatrixX3d gt = Truth::at(targetOnIdentity, delta);
      Row row;
      row.relative = relativeError(out, gt);
      for (int k = 0; k < kRegions; ++k) row.region[k] = relativeError(out, gt, &region, k);
      MatrixX3d templateOut(static_cast<Eigen::Index>(fittedRows.size()), 3);
      for (size_t k = 0; k < fittedRows.size(); ++k)
        templateOut.row(static_cast<Eigen::Index>(k)) = onTemplate.row(fittedRows[k]);
      const MatrixX3d templateGt = Truth::at(fittedOnIdentity, delta);
      row.relativeTemplate = relativeError(templateOut, templateGt);
      row.maxTarget = (out - gt).rowwise().norm().maxCoeff() / r.targetDiagonal;
      row.maxTemplate = (templateOut - templateGt).rowwise().norm().maxCoeff() / r.targetDiagonal;
      const double openL = gap(eyeL, c.V), openR = gap(eyeR, c.V);
      if (openL > 0) row.blinkL = 100 * gap(eyeL, c.V + out) / openL, row.blinkTruthL = 100 * gap(eyeL, c.V + gt) / openL;
      if (openR > 0) row.blinkR = 100 * gap(eyeR, c.V + out) / openR, row.blinkTruthR = 100 * gap(eyeR, c.V + gt) / openR;
      if (mouth >= 0) {
        row.lipGap = gap(mouth, c.V + out);
        row.lipGapTruth = gap(mouth, c.V + gt);
        row.lipCrossings = openingCrossings(openings.openings[static_cast<size_t>(mouth)], c.V, c.V + out, up);
      }
      result.rows[p.name].emplace_back(name, row);
    }
  }
  return result;
}

void print(const Case& c, const CaseResult& result) {
  std::printf("\n%s: %d vertices, %d triangles\n", c.name.c_str(), static_cast<int>(c.V.rows()), c.F.size());
  std::printf("%-12s %-16s %7s %7s %7s %7s %7s | %7s | %6s %6s | %11s %11s | %9s %4s\n", "pipeline", "expression", "target",
              "eyes", "mouth", "rest", "max", "templ.", "tmax", "ratio", "blink L/gt", "blink R/gt", "lip gap/gt", "x");
  for (const auto& [pipeline, rows] : result.rows) {
    for (const auto& [name, r] : rows)
      std::printf(
          "%-12s %-16s %6.1f%% %6.1f%% %6.1f%% %6.1f%% %6.2f%% | %6.1f%% | %5.2f%% %6.2f | %5.0f/%-5.0f %5.0f/%-5.0f | "
          "%4.2f/%-4.2f %4d\n",
          pipeline.c_str(), name.c_str(), 100 * r.relative, 100 * r.region[kEyes], 100 * r.region[kMouth], 100 * r.region[kRest],
          100 * r.maxTarget, 100 * r.relativeTemplate, 100 * r.maxTemplate,
          r.relativeTemplate > 0 ? r.relative / r.relativeTemplate : 0.0, r.blinkL, r.blinkTruthL, r.blinkR, r.blinkTruthR,
          r.lipGap, r.lipGapTruth, r.lipCrossings);
    std::printf("%-12s fold-overs %d\n", pipeline.c_str(), result.foldOvers.at(pipeline));
  }
  // One line per pipeline: the mean over the expressions, and the worst.
  for (const auto& [pipeline, rows] : result.rows) {
    double target = 0, templ = 0, worstRatio = 0, blink = 0, maxT = 0, maxP = 0;
    int blinks = 0, crossed = 0;
    for (const auto& [name, r] : rows) {
      target += r.relative / rows.size();
      templ += r.relativeTemplate / rows.size();
      worstRatio = std::max(worstRatio, r.relative / std::max(r.relativeTemplate, 1e-12));
      maxT = std::max(maxT, r.maxTarget);
      maxP = std::max(maxP, r.maxTemplate);
      crossed += r.lipCrossings;
      if (name.rfind("eyeBlink", 0) == 0) blink = std::max(blink, r.relative), ++blinks;
    }
    std::printf("SUMMARY | %s | %s | %.1f %% | %.1f %% | %.2f | %.1f %% | %.2f %% | %.2f %% | %d | %d |\n", c.name.c_str(),
                pipeline.c_str(), 100 * target, 100 * templ, worstRatio, 100 * blink, 100 * maxT, 100 * maxP,
                result.foldOvers.at(pipeline), crossed);
  }
}

std::vector<std::pair<std::string, MatrixX3d>> identities() {
  std::vector<std::pair<std::string, MatrixX3d>> out;
  const char* env = std::getenv("MIEN_EVAL_IDENTITIES");  // for a quick look: "0" or "0,3"
  std::string which = env ? env : (test::kSanitized ? "0" : "0,1,2,3,4,5");
  for (int k = 0; k < 6; ++k) {
    if (which.find(std::to_string(k)) == std::string::npos) continue;
    char file[64];
    std::snprintf(file, sizeof file, "ict-facekit/identity%03d.obj", k);
    out.emplace_back(file + 12, importScene(test::sharedData(file)).scene.meshes[0].positions);
  }
  return out;
}

}  // namespace

// Template = target: a head onto itself gives every shape back on every vertex, on both topologies
// and with both copy methods.
void expectEveryShapeBack(const MeshPart& head, const std::vector<Landmark>& landmarks,
                          const std::vector<std::pair<std::string, MatrixX3d>>& deltas, const char* label) {
  ASSERT_FALSE(deltas.empty()) << label;
  const FitResult r = fitTemplate(head.positions, head.faces, landmarks, head.positions, head.faces, landmarks);
  EXPECT_LE((r.fitted - head.positions).rowwise().norm().maxCoeff(), 1e-5 * r.targetDiagonal) << label;
  const TargetReadout readout(r, head.faces, head.positions, head.faces);
  const DeformationTransfer gradients(r, head.faces);
  for (const auto& [name, delta] : deltas) {
    for (int method = 0; method < 2; ++method) {
      const MatrixX3d onTemplate = method == 0 ? copyExpressionDelta(r, head.faces, delta) : gradients.apply(delta);
      const MatrixX3d onTarget = readout.apply(onTemplate);
      const double a = (onTemplate - delta).rowwise().norm().maxCoeff() / r.targetDiagonal;
      Eigen::Index worst = 0;
      const double b = (onTarget - delta).rowwise().norm().maxCoeff(&worst) / r.targetDiagonal;
      const char* how = method ? " deformation" : " delta";
      EXPECT_LE(a, 1e-5) << label << " " << name << how << " on the template's topology";
      EXPECT_LE(b, 1e-5) << label << " " << name << how << " on the target's topology (vertex " << worst << ")";
    }
  }
}

TEST(TransferEval, TemplateOntoItselfGivesEveryShapeBack) {
  expectEveryShapeBack(ict().neutral, ict().landmarks, ict().deltas, "ICT neutral");
  const SampleHead& sample = test::sampleHead();
  std::vector<std::pair<std::string, MatrixX3d>> sampleDeltas;
  for (const MorphTarget& t : sample.scene.meshes[0].morphTargets) sampleDeltas.emplace_back(t.name, t.deltas);
  expectEveryShapeBack(sample.scene.meshes[0], sample.landmarks, sampleDeltas, "sample template");
  const std::string dir = test::sharedData("facecap");
  const MeshPart facecap = importScene(dir + "/facecap_head_neutral.obj").scene.meshes[0];
  std::vector<std::pair<std::string, MatrixX3d>> facecapDeltas;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string stem = e.path().stem().string();
    if (stem.rfind("facecap_head_", 0) == 0 && stem != "facecap_head_neutral")
      facecapDeltas.emplace_back(stem, importScene(e.path().string()).scene.meshes[0].positions - facecap.positions);
  }
  const LandmarkSet marks = loadLandmarks(std::string(MIEN_SOURCE_DIR) + "/resources/landmarks/facecap-68.json");
  expectEveryShapeBack(facecap, marks.landmarks, facecapDeltas, "facecap");
}

// What the evaluation holds to on every head: on the target's topology the default pipeline's mean
// error over the expressions is within 1.25 times the fitted template's own, and below the seed's
// method's and the previous read-out's.
void expectBars(const Case& c, const CaseResult& result) {
  auto mean = [&](const std::string& pipeline, bool onTemplate) {
    double m = 0;
    const auto& rows = result.rows.at(pipeline);
    for (const auto& [name, r] : rows) m += (onTemplate ? r.relativeTemplate : r.relative) / static_cast<double>(rows.size());
    return m;
  };
  EXPECT_LE(mean("default", false), 1.25 * mean("default", true)) << c.name;
  EXPECT_LT(mean("default", false), mean("seed", false)) << c.name;
  EXPECT_LT(mean("default", false), mean("default, read-out as before", false)) << c.name;
}

namespace {
// The sanitized tree remeshes each head once (identity000 to 15,000 vertices, the exaggerated one to
// 5,000): there each case takes most of a minute.
std::vector<int> remeshSizes(bool exaggerated) {
  if (test::kSanitized) return {exaggerated ? 5000 : 15000};
  return {5000, 15000};
}
}  // namespace

TEST(TransferEval, RemeshedIdentities) {
  const Ict& d = ict();
  for (const auto& [name, identity] : identities()) {
    for (int vertices : remeshSizes(false)) {
      const Case c = remeshed(name + " remeshed " + std::to_string(vertices), identity, vertices);
      const CaseResult result = evaluate(c);
      print(c, result);
      expectBars(c, result);
    }
  }
  const MatrixX3d exaggerated =
      d.neutral.positions +
      2.5 * (importScene(test::sharedData("ict-facekit/identity000.obj")).scene.meshes[0].positions - d.neutral.positions);
  for (int vertices : remeshSizes(true)) {
    const Case c = remeshed("exaggerated identity000 remeshed " + std::to_string(vertices), exaggerated, vertices);
    const CaseResult result = evaluate(c);
    print(c, result);
    expectBars(c, result);
  }
}

}  // namespace mien
