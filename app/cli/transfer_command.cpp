#include "app/cli/transfer_command.h"

#include "app/cli/cli_support.h"
#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/mesh/cleanup.h"
#include "core/transfer/copy_expressions.h"
#include "core/transfer/expression_clip.h"
#include "core/transfer/fit.h"
#include "core/transfer/self_check.h"
#include "core/transfer/target_readout.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace mien::cli {

namespace {

struct Expression {
  std::string name;
  MatrixX3d deltas;  // on the template's first mesh
};

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The expression's name from its file: the stem, less the prefix that it shares with the template's
// file up to an underscore ("facecap_head_jawOpen.obj" beside "facecap_head_neutral.obj" is
// "jawOpen"), so the shapes carry the names captures and engines use.
std::string expressionName(const std::string& path, const std::string& templatePath) {
  const std::string stem = std::filesystem::path(path).stem().string();
  const std::string base = std::filesystem::path(templatePath).stem().string();
  size_t common = 0;
  while (common < stem.size() && common < base.size() && stem[common] == base[common]) ++common;
  const size_t cut = stem.rfind('_', common == 0 ? 0 : common - 1);
  if (common == 0 || cut == std::string::npos || cut + 1 >= stem.size()) return stem;
  return stem.substr(cut + 1);
}

std::vector<Expression> readExpressions(const TransferArgs& args, const MeshPart& tmpl) {
  std::vector<Expression> out;
  for (const std::string& path : args.expressions) {
    const Scene s = importScene(path).scene;
    const MeshPart& m = s.meshes.front();
    if (m.vertexCount() != tmpl.vertexCount())
      throw IoError(path, "has " + std::to_string(m.vertexCount()) + " vertices; the template mesh has " +
                              std::to_string(tmpl.vertexCount()) + " (an expression must be on the template's topology)");
    out.push_back({expressionName(path, args.templatePath), m.positions - tmpl.positions});
  }
  if (!args.expressionsFrom.empty()) {
    const Scene s = importScene(args.expressionsFrom).scene;
    const MeshPart& m = s.meshes.front();
    if (m.vertexCount() != tmpl.vertexCount())
      throw IoError(args.expressionsFrom, "its first mesh has " + std::to_string(m.vertexCount()) +
                                              " vertices; the template mesh has " + std::to_string(tmpl.vertexCount()));
    if (m.morphTargets.empty()) throw IoError(args.expressionsFrom, "its first mesh has no morph targets");
    for (const MorphTarget& t : m.morphTargets) out.push_back({t.name, t.deltas});
  }
  if (out.empty()) throw InvalidInput("transfer: no expressions given (--expressions or --expressions-from)");
  return out;
}

// What the read-out onto the target's topology found: the openings kept to their sides and the
// separate parts that follow a template part.
nlohmann::json readoutReport(const TargetReadout& readout) {
  nlohmann::json openings = nlohmann::json::array();
  for (const ReadoutOpening& o : readout.openings())
    openings.push_back({{"name", o.name},
                        {"paired", o.onTemplate && o.onTarget},
                        {"on_template", o.onTemplate},
                        {"on_target", o.onTarget},
                        {"target_has_boundary_loop", o.targetLoop},
                        {"template_has_boundary_loop", o.templateLoop},
                        {"target_vertices_with_a_side", o.targetVertices},
                        {"target_vertices_kept_to_their_side", o.keptToSide},
                        {"note", o.note}});
  return {{"covered_vertices", readout.coveredVertices()},
          {"redirected_vertices", readout.redirectedVertices()},
          {"parts_following_a_template_part", readout.followingParts()},
          {"parts_reading_the_skin", readout.unmatchedParts()},
          {"openings", openings}};
}

// The self-check of one expression (self_check.h): read-back difference per region, worst vertices,
// contact figures (-1 where the opening is not there).
nlohmann::json selfCheckReport(const SelfCheckFigures& f) {
  nlohmann::json regions = nlohmann::json::object();
  for (int k = 0; k < kRegionCount; ++k)
    regions[selfCheckRegionName(k)] = {{"mean_percent", f.meanPercent[k]}, {"max_percent", f.maxPercent[k]}};
  return {{"regions", regions},
          {"worst_template_vertices", f.worst},
          {"eye_opening_percent", {{"L", f.eyeOpeningL}, {"R", f.eyeOpeningR}}},
          {"template_eye_opening_percent", {{"L", f.templateEyeOpeningL}, {"R", f.templateEyeOpeningR}}},
          {"lip_gap", f.lipGap},
          {"template_lip_gap", f.templateLipGap},
          {"lip_crossings", f.lipCrossings}};
}

}  // namespace

int transfer(const TransferArgs& args) {
  if (args.refine == "ceres" && !MIEN_HAVE_CERES) {
    std::cerr << "mien-cli: --refine ceres: this build of Mien has no Ceres (configure with -DMIEN_WITH_CERES=ON)\n";
    return kExitUsage;
  }
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    // Everything is read and checked before any work, so a bad input costs nothing.
    (void)writableFormat(args.out);
    std::vector<std::pair<std::string, std::string>> inputs{{"--template", args.templatePath},
                                                            {"--target", args.targetPath},
                                                            {"--template-landmarks", args.templateLandmarks},
                                                            {"--target-landmarks", args.targetLandmarks},
                                                            {"--expressions-from", args.expressionsFrom}};
    for (const std::string& e : args.expressions) inputs.emplace_back("--expressions", e);
    checkOutputs({{"--out", args.out}, {"--report", args.report}}, inputs);
    Scene tmplScene = importScene(args.templatePath).scene;
    const Scene targetScene = importScene(args.targetPath).scene;
    if (tmplScene.meshes.front().faces.empty()) throw IoError(args.templatePath, "its first mesh has no faces");
    if (targetScene.meshes.front().faces.empty()) throw IoError(args.targetPath, "its first mesh has no faces");
    LandmarkSet a = loadLandmarks(args.templateLandmarks), b = loadLandmarks(args.targetLandmarks);
    checkLandmarkFile(args.templateLandmarks, a, tmplScene.meshes.front());
    checkLandmarkFile(args.targetLandmarks, b, targetScene.meshes.front());
    std::vector<Expression> expressions = readExpressions(args, tmplScene.meshes.front());
    // --clean (seed §5.4: "pre-defined models have extra dangling mesh pieces"): small pieces are taken
    // off both first meshes before the fit; the index maps carry landmarks and expressions over, and the
    // result back onto every vertex of the target file (the removed ones do not move).
    Scene targetClean = targetScene;
    std::vector<int> targetKept;  // cleaned target vertex -> file vertex
    int removedTemplate = 0, removedTarget = 0;
    if (args.clean) {
      CleanupOptions c;
      c.weldDuplicates = false;
      c.removeDegenerate = false;
      auto clean = [&](MeshPart& m, LandmarkSet& marks, const std::string& file) {
        const CleanupResult r = cleanMesh(m.positions, m.faces, c);
        for (Landmark& l : marks.landmarks) {
          if (l.vertex < 0 || l.vertex >= m.vertexCount()) continue;
          if (r.oldToNew[static_cast<size_t>(l.vertex)] < 0)
            throw InvalidInput("transfer: landmark '" + l.name + "' of " + file +
                               " lies on a dangling piece that --clean removes");
          l.vertex = r.oldToNew[static_cast<size_t>(l.vertex)];
        }
        MeshPart out;
        out.name = m.name;
        out.positions = r.positions;
        out.faces = r.faces;
        for (const MorphTarget& t : m.morphTargets) {
          MatrixX3d d(static_cast<Eigen::Index>(r.newToOld.size()), 3);
          for (size_t k = 0; k < r.newToOld.size(); ++k) d.row(static_cast<Eigen::Index>(k)) = t.deltas.row(r.newToOld[k]);
          out.morphTargets.push_back({t.name, d});
        }
        const int removed = m.vertexCount() - out.vertexCount();
        m = std::move(out);
        return std::make_pair(removed, r.newToOld);
      };
      const auto [tRemoved, tMap] = clean(tmplScene.meshes.front(), a, args.templateLandmarks);
      removedTemplate = tRemoved;
      for (Expression& e : expressions) {
        MatrixX3d d(static_cast<Eigen::Index>(tMap.size()), 3);
        for (size_t k = 0; k < tMap.size(); ++k) d.row(static_cast<Eigen::Index>(k)) = e.deltas.row(tMap[k]);
        e.deltas = std::move(d);
      }
      const auto [gRemoved, gMap] = clean(targetClean.meshes.front(), b, args.targetLandmarks);
      removedTarget = gRemoved;
      targetKept = gMap;
    }
    const MeshPart& tmpl = tmplScene.meshes.front();
    const MeshPart& target = targetClean.meshes.front();
    const double readSeconds = seconds(start);

    FitOptions fit;
    fit.map.method = args.map == "nearest" ? MapMethod::NearestVertex : MapMethod::ClosestPoint;
    fit.field.kernel = args.field == "shepard"      ? FieldKernel::Shepard
                       : args.field == "thin-plate" ? FieldKernel::ThinPlate
                                                    : FieldKernel::AffineShepard;
    fit.field.shepardPower = args.shepardPower;
    fit.subdivideTarget = args.subdivideTarget;
    fit.margins = args.margins;
    fit.refine.solver = args.refine == "none"    ? RefineSolver::None
                        : args.refine == "ceres" ? RefineSolver::Ceres
                                                 : RefineSolver::Eigen;
    SubProgress fitProgress(&progress, 0.0, 0.6);
    FitResult r;
    try {
      r = fitTemplate(tmpl.positions, tmpl.faces, a.landmarks, target.positions, target.faces, b.landmarks, fit,
                      fitProgress.get());
    } catch (const InvalidInput& e) {
      throw InvalidInput(std::string(e.what()) + " (" + args.templateLandmarks + ", " + args.targetLandmarks + ")");
    }
    // A reflection between the landmark sets cannot be fitted: refused. A large residual is a warning.
    const std::string alignment = alignmentProblem(r.alignment, r.targetDiagonal);
    if (r.alignment.mirrored)
      throw InvalidInput("transfer: " + alignment + " (" + args.templateLandmarks + ", " + args.targetLandmarks + ")");
    if (!alignment.empty()) std::cerr << "mien-cli: warning: " << oneLine(alignment) << "\n";

    // The expressions, on the chosen topology.
    const bool onTarget = args.topology == "target";
    Scene out;
    if (onTarget) {
      out = targetScene;
    } else {
      MeshPart fitted = tmpl;
      fitted.positions = r.fitted;
      fitted.cornerNormals.resize(0, 3);  // the shape changed: normals are computed on export
      fitted.morphTargets.clear();
      fitted.skin = {};
      out.meshes.push_back(std::move(fitted));
    }
    MeshPart& dest = out.meshes.front();
    const auto readoutStart = std::chrono::steady_clock::now();
    std::unique_ptr<TargetReadout> readout;
    SubProgress readoutProgress(&progress, 0.6, 0.65);
    ReadoutOptions readoutOptions;
    readoutOptions.keepSides = args.keepSides;
    if (onTarget)
      readout =
          std::make_unique<TargetReadout>(r, tmpl.faces, target.positions, target.faces, readoutOptions, readoutProgress.get());
    std::unique_ptr<SelfCheck> selfCheck;
    if (onTarget) selfCheck = std::make_unique<SelfCheck>(r, target.positions, target.faces, *readout);
    std::unique_ptr<DeformationTransfer> gradients;
    if (args.method == "deformation") gradients = std::make_unique<DeformationTransfer>(r, tmpl.faces);
    const double readoutSeconds = seconds(readoutStart);
    nlohmann::json perExpression = nlohmann::json::array();
    std::vector<MorphTarget> copied;
    for (size_t e = 0; e < expressions.size(); ++e) {
      checkpoint(&progress, 0.65 + 0.25 * static_cast<double>(e) / static_cast<double>(expressions.size()),
                 "copying expressions");
      const auto t = std::chrono::steady_clock::now();
      MatrixX3d d =
          gradients ? gradients->apply(expressions[e].deltas) : copyExpressionDelta(r, tmpl.faces, expressions[e].deltas);
      nlohmann::json check;
      if (onTarget) {
        const MatrixX3d onTemplate = std::move(d);
        d = readout->apply(onTemplate);
        check = selfCheckReport((*selfCheck)(onTemplate, d));
      }
      if (onTarget && args.clean) {  // back onto every vertex of the target file
        MatrixX3d full = MatrixX3d::Zero(targetScene.meshes.front().vertexCount(), 3);
        for (size_t k = 0; k < targetKept.size(); ++k) full.row(targetKept[k]) = d.row(static_cast<Eigen::Index>(k));
        d = std::move(full);
      }
      copied.push_back({expressions[e].name, std::move(d)});
      perExpression.push_back({{"name", expressions[e].name}, {"seconds", seconds(t)}});
      if (!check.is_null()) perExpression.back()["self_check"] = std::move(check);
    }
    // Same-named targets of the target are replaced; its own weight animations keep their meaning.
    setMorphTargets(out, 0, std::move(copied));
    double clipSeconds = 0.0;
    if (args.animation == "sequence") {
      std::vector<int> order;
      for (const Expression& e : expressions)
        for (size_t m = 0; m < dest.morphTargets.size(); ++m)
          if (dest.morphTargets[m].name == e.name) order.push_back(static_cast<int>(m));
      Animation clip = expressionClip(out, 0, order);
      clipSeconds = clip.duration();
      setAnimation(out, std::move(clip));
    }
    checkpoint(&progress, 0.9, "writing");
    const auto writeStart = std::chrono::steady_clock::now();
    AtomicWriteGroup outputs;  // the scene and the report together, or neither
    exportScene(out, args.out);
    const double writeSeconds = seconds(writeStart);

    const double pct = 100.0;
    nlohmann::json report = {
        {"template", {{"file", args.templatePath}, {"vertices", tmpl.vertexCount()}, {"faces", tmpl.faces.size()}}},
        {"target", {{"file", args.targetPath}, {"vertices", target.vertexCount()}, {"faces", target.faces.size()}}},
        {"output",
         {{"file", args.out},
          {"topology", args.topology},
          {"expressions", expressions.size()},
          {"animation", args.animation == "sequence" ? nlohmann::json{{"name", "expressions"}, {"seconds", clipSeconds}}
                                                     : nlohmann::json(nullptr)}}},
        {"options",
         {{"map", args.map},
          {"field", args.field},
          {"field_used", r.fieldFellBack ? "thin-plate" : args.field},
          {"field_fallback_fold_overs", r.fieldFellBack ? nlohmann::json(r.fieldFallbackFolds) : nlohmann::json(nullptr)},
          {"shepard_power", args.shepardPower},
          {"subdivide_target", args.subdivideTarget},
          {"target_subdivision_levels", r.subdivisionLevels},
          {"margins", args.margins},
          {"margin_pins", r.marginPins},
          {"margins_missing", r.marginsMissing},
          {"keep_sides", args.keepSides},
          {"refine", r.refine.solver},
          {"method", args.method}}},
        {"clean",
         {{"requested", args.clean}, {"template_vertices_removed", removedTemplate}, {"target_vertices_removed", removedTarget}}},
        {"landmarks",
         {{"paired", r.landmarks.pairs.size()},
          {"only_in_template", r.landmarks.onlyInTemplate},
          {"only_in_target", r.landmarks.onlyInTarget},
          {"rms_after_alignment", r.alignment.rms},
          {"rms_after_alignment_percent_of_diagonal", pct * r.alignment.rms / r.targetDiagonal},
          {"scale", r.alignment.transform.scale},
          {"rms_mirrored_percent_of_diagonal", pct * r.alignment.mirroredRms / r.targetDiagonal},
          {"warning", alignment.empty() ? nlohmann::json(nullptr) : nlohmann::json(alignment)}}},
        {"fit",
         {{"masked_vertices", r.maskedVertices},
          {"rigid_components", r.rigidComponents},
          {"map_distance_mean_percent", pct * r.map.meanDistance / r.targetDiagonal},
          {"residual_mean_percent", pct * r.residualMean},
          {"residual_max_percent", pct * r.residualMax},
          {"violations_before_refine", r.refine.before.count()},
          {"violations_after_refine", r.refine.after.count()},
          {"flipped_triangles_after_refine", r.refine.after.flippedTriangles.size()},
          {"untangle_rounds", r.refine.untangleRounds}}},
        {"seconds",
         {{"read", readSeconds},
          {"pair", r.times.pair},
          {"align", r.times.align},
          {"field", r.times.field},
          {"map", r.times.map},
          {"refine", r.times.refine},
          {"fit_total", r.times.total},
          {"target_readout_and_transfer_setup", readoutSeconds},
          {"write", writeSeconds},
          {"total", seconds(start)}}},
        {"expressions", perExpression}};
    if (readout) report["readout"] = readoutReport(*readout);
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    outputs.commit();
    std::cout << "Transferred " << expressions.size() << " expressions onto " << args.out << " (" << args.topology
              << " topology): landmark RMS " << r.alignment.rms << ", violations " << r.refine.before.count() << " -> "
              << r.refine.after.count() << ", residual mean " << pct * r.residualMean << " % of the diagonal, " << seconds(start)
              << " s\n";
    if (!r.landmarks.onlyInTemplate.empty() || !r.landmarks.onlyInTarget.empty())
      std::cerr << "mien-cli: warning: " << r.landmarks.onlyInTemplate.size() << " template and "
                << r.landmarks.onlyInTarget.size() << " target landmarks have no partner of the same name\n";
    return kExitOk;
  });
}

}  // namespace mien::cli
