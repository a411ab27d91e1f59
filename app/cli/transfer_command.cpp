#include "app/cli/transfer_command.h"

#include "app/cli/cli_support.h"
#include "app/cli/landmarks_command.h"
#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/mesh/cleanup.h"
#include "core/transfer/fit.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

namespace mien::cli {

namespace {

// The expression's name from its file: the stem, less the prefix that it shares with the template's
// file up to an underscore ("facecap_head_jawOpen.obj" beside "facecap_head_neutral.obj" is
// "jawOpen"), so the shapes carry the names captures and engines use.
std::string expressionName(const std::string& path, const std::string& templatePath) {
  std::string stem = std::filesystem::path(path).stem().string();
  const std::string base = std::filesystem::path(templatePath).stem().string();
  size_t common = 0;
  while (common < stem.size() && common < base.size() && stem[common] == base[common]) ++common;
  const size_t cut = stem.rfind('_', common == 0 ? 0 : common - 1);
  if (common == 0 || cut == std::string::npos || cut + 1 >= stem.size()) return stem;
  return stem.substr(cut + 1);
}

std::vector<MorphTarget> readExpressions(const TransferArgs& args, const MeshPart& tmpl) {
  std::vector<MorphTarget> out;  // offsets on the template's first mesh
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

// The inputs, read and checked before any work, so a bad input costs nothing.
struct TransferInputs {
  Scene templateScene, targetScene;
  std::optional<FittedTarget> cleanTarget;  // the target less its dangling pieces (--clean)
  LandmarkSet templateMarks, targetMarks;
  std::optional<AutoLandmarkResult> autoMarks;  // --target-landmarks auto: how they were placed
  std::vector<MorphTarget> expressions;         // offsets on the template's first mesh
  int removedTemplate = 0, removedTarget = 0;
};

// The target's first mesh as the fit sees it.
const MeshPart& fittedTarget(const TransferInputs& in) {
  return in.cleanTarget ? in.cleanTarget->mesh : in.targetScene.meshes.front();
}

// --clean (seed §5.4: "pre-defined models have extra dangling mesh pieces"): small pieces are taken
// off one first mesh; the landmarks follow. Returns the removed count and the new -> old vertex map.
std::pair<int, std::vector<int>> cleanHead(MeshPart& m, LandmarkSet& marks, const std::string& file) {
  CleanupOptions c;
  c.weldDuplicates = false;
  c.removeDegenerate = false;
  const CleanupResult r = cleanMesh(m.positions, m.faces, c);
  for (Landmark& l : marks.landmarks) {
    if (l.vertex < 0 || l.vertex >= m.vertexCount()) continue;
    if (r.oldToNew[static_cast<size_t>(l.vertex)] < 0)
      throw InvalidInput("transfer: landmark '" + l.name + "' of " + file + " lies on a dangling piece that --clean removes");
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
  return {removed, r.newToOld};
}

TransferInputs readInputs(const TransferArgs& args, Progress* progress) {
  (void)writableFormat(args.out);
  const bool automatic = args.targetLandmarks == kAutoLandmarks;
  std::vector<std::pair<std::string, std::string>> inputs{
      {"--template", args.templatePath},
      {"--target", args.targetPath},
      {"--template-landmarks", args.templateLandmarks},
      {"--target-landmarks", automatic ? std::string() : args.targetLandmarks},
      {"--expressions-from", args.expressionsFrom}};
  for (const std::string& e : args.expressions) inputs.emplace_back("--expressions", e);
  checkOutputs({{"--out", args.out}, {"--report", args.report}, {"--save-target-landmarks", args.saveTargetLandmarks}}, inputs);
  (void)presetExportOptions(args.preset, args.out);  // a preset for another format stops here
  TransferInputs in;
  in.templateScene = importScene(args.templatePath).scene;
  in.targetScene = importScene(args.targetPath).scene;
  if (in.templateScene.meshes.front().faces.empty()) throw IoError(args.templatePath, "its first mesh has no faces");
  if (in.targetScene.meshes.front().faces.empty()) throw IoError(args.targetPath, "its first mesh has no faces");
  in.templateMarks = loadLandmarks(args.templateLandmarks);
  checkLandmarkFile(args.templateLandmarks, in.templateMarks, in.templateScene.meshes.front());
  if (automatic) {
    try {
      in.autoMarks = placeLandmarks(args.templatePath, args.templateLandmarks, in.targetScene.meshes.front(), 1, progress);
    } catch (const InvalidInput& e) {
      throw InvalidInput("--target-landmarks auto: " + args.targetPath + ": " + e.what());
    }
    in.targetMarks = LandmarkSet("automatic", in.autoMarks->landmarks, in.autoMarks->confidences());
  } else {
    in.targetMarks = loadLandmarks(args.targetLandmarks);
    checkLandmarkFile(args.targetLandmarks, in.targetMarks, in.targetScene.meshes.front());
  }
  in.expressions = readExpressions(args, in.templateScene.meshes.front());
  // The index maps carry landmarks and expressions over, and the result back onto every vertex of
  // the target file (the removed ones do not move).
  if (args.clean) {
    const auto [tRemoved, tMap] = cleanHead(in.templateScene.meshes.front(), in.templateMarks, args.templateLandmarks);
    in.removedTemplate = tRemoved;
    for (MorphTarget& e : in.expressions) {
      MatrixX3d d(static_cast<Eigen::Index>(tMap.size()), 3);
      for (size_t k = 0; k < tMap.size(); ++k) d.row(static_cast<Eigen::Index>(k)) = e.deltas.row(tMap[k]);
      e.deltas = std::move(d);
    }
    FittedTarget cleaned{in.targetScene.meshes.front(), {}};
    const auto [gRemoved, gMap] = cleanHead(cleaned.mesh, in.targetMarks, args.targetLandmarks);
    in.removedTarget = gRemoved;
    cleaned.sceneVertex = gMap;
    in.cleanTarget = std::move(cleaned);
  }
  return in;
}

FitOptions fitOptions(const TransferArgs& args) {
  FitOptions fit;
  fit.map.method = args.map;
  fit.field.kernel = args.field;
  fit.field.shepardPower = args.shepardPower;
  fit.subdivideTarget = args.subdivideTarget;
  fit.margins = args.margins;
  fit.refine.solver = args.refine;
  return fit;
}

// The fit; a reflection between the landmark sets cannot be fitted and is refused, a large residual
// is a warning (`alignment` says which).
FitResult fitInputs(const TransferArgs& args, const TransferInputs& in, std::string& alignment, Progress* progress) {
  const MeshPart& tmpl = in.templateScene.meshes.front();
  const MeshPart& target = fittedTarget(in);
  SubProgress fitProgress(progress, 0.0, 0.6);
  FitResult r;
  try {
    r = fitTemplate(tmpl.positions, tmpl.faces, in.templateMarks.landmarks, target.positions, target.faces,
                    in.targetMarks.landmarks, fitOptions(args), fitProgress.get());
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(e.what()) + " (" + args.templateLandmarks + ", " + args.targetLandmarks + ")");
  }
  alignment = alignmentProblem(r.alignment, r.targetDiagonal);
  if (r.alignment.mirrored)
    throw InvalidInput("transfer: " + alignment + " (" + args.templateLandmarks + ", " + args.targetLandmarks + ")");
  if (!alignment.empty()) std::cerr << "mien-cli: warning: " << oneLine(alignment) << "\n";
  return r;
}

struct Timings {
  double read = 0.0, setup = 0.0, write = 0.0, total = 0.0, clip = 0.0;
};

nlohmann::json optionsReport(const TransferArgs& args, const FitResult& r) {
  return {{"map", nameOf(mapChoices(), args.map)},
          {"field", nameOf(fieldChoices(), args.field)},
          {"field_used", r.fieldFellBack ? "thin-plate" : nameOf(fieldChoices(), args.field)},
          {"field_fallback_fold_overs", r.fieldFellBack ? nlohmann::json(r.fieldFallbackFolds) : nlohmann::json(nullptr)},
          {"shepard_power", args.shepardPower},
          {"subdivide_target", args.subdivideTarget},
          {"target_subdivision_levels", r.subdivisionLevels},
          {"margins", args.margins},
          {"margin_pins", r.marginPins},
          {"margins_missing", r.marginsMissing},
          {"keep_sides", args.keepSides},
          {"refine", r.refine.solver},
          {"method", nameOf(methodChoices(), args.method)}};
}

nlohmann::json fitReport(const FitResult& r, const std::string& alignment) {
  const double pct = 100.0;
  return {{"landmarks",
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
            {"untangle_rounds", r.refine.untangleRounds}}}};
}

nlohmann::json expressionsReport(const CopyStageResult& c) {
  nlohmann::json out = nlohmann::json::array();
  for (const CopiedExpression& e : c.expressions) {
    out.push_back({{"name", e.name}, {"seconds", e.seconds}});
    if (e.check) out.back()["self_check"] = selfCheckReport(*e.check);
  }
  return out;
}

nlohmann::json transferReport(const TransferArgs& args, const TransferInputs& in, const FitResult& r, const CopyStageResult& c,
                              const std::string& alignment, const Timings& t, const ExportResult& written) {
  const MeshPart& tmpl = in.templateScene.meshes.front();
  const MeshPart& target = fittedTarget(in);
  nlohmann::json report = {
      {"template", {{"file", args.templatePath}, {"vertices", tmpl.vertexCount()}, {"faces", tmpl.faces.size()}}},
      {"target", {{"file", args.targetPath}, {"vertices", target.vertexCount()}, {"faces", target.faces.size()}}},
      {"output",
       {{"file", args.out},
        {"topology", nameOf(topologyChoices(), args.topology)},
        {"expressions", in.expressions.size()},
        {"written", writtenReport(written)},
        {"animation", args.sequence ? nlohmann::json{{"name", "expressions"}, {"seconds", t.clip}} : nlohmann::json(nullptr)}}},
      {"options", optionsReport(args, r)},
      {"clean",
       {{"requested", args.clean},
        {"template_vertices_removed", in.removedTemplate},
        {"target_vertices_removed", in.removedTarget}}},
      {"seconds",
       {{"read", t.read},
        {"pair", r.times.pair},
        {"align", r.times.align},
        {"field", r.times.field},
        {"map", r.times.map},
        {"refine", r.times.refine},
        {"fit_total", r.times.total},
        {"target_readout_and_transfer_setup", t.setup},
        {"write", t.write},
        {"total", t.total}}},
      {"expressions", expressionsReport(c)}};
  report.update(fitReport(r, alignment));
  report["target_landmarks"] =
      in.autoMarks ? autoLandmarkReport(*in.autoMarks) : nlohmann::json{{"automatic", false}, {"file", args.targetLandmarks}};
  if (c.readout) report["readout"] = readoutReport(*c.readout);
  return report;
}

}  // namespace

const Choices<TransferTopology>& topologyChoices() {
  static const Choices<TransferTopology> c = {{"target", TransferTopology::Target}, {"template", TransferTopology::Template}};
  return c;
}
const Choices<RefineSolver>& refineChoices() {
  static const Choices<RefineSolver> c = {
      {"eigen", RefineSolver::Eigen}, {"ceres", RefineSolver::Ceres}, {"none", RefineSolver::None}};
  return c;
}
const Choices<TransferMethod>& methodChoices() {
  static const Choices<TransferMethod> c = {{"delta", TransferMethod::Delta}, {"deformation", TransferMethod::Deformation}};
  return c;
}
const Choices<MapMethod>& mapChoices() {
  static const Choices<MapMethod> c = {{"closest", MapMethod::ClosestPoint}, {"nearest", MapMethod::NearestVertex}};
  return c;
}
const Choices<FieldKernel>& fieldChoices() {
  static const Choices<FieldKernel> c = {
      {"affine-shepard", FieldKernel::AffineShepard}, {"thin-plate", FieldKernel::ThinPlate}, {"shepard", FieldKernel::Shepard}};
  return c;
}

const Choices<bool> kSequenceChoices = {{"sequence", true}, {"none", false}};

CLI::App* addTransferCommand(CLI::App& app, TransferArgs& t) {
  auto* cTransfer =
      app.add_subcommand("transfer", "Fit the template to the target from landmarks and copy the template's expressions onto it");
  cTransfer->add_option("--template", t.templatePath, "template mesh (its first mesh is fitted)")->required();
  cTransfer->add_option("--target", t.targetPath, "target head")->required();
  cTransfer->add_option("--template-landmarks", t.templateLandmarks, "landmark JSON for the template")->required();
  cTransfer
      ->add_option("--target-landmarks", t.targetLandmarks, "landmark JSON for the target, or auto: placed from the template's")
      ->required();
  auto* exprFiles = cTransfer->add_option(
      "--expressions", t.expressions,
      "expression meshes: absolute positions on the template's topology, named after the file (less a prefix shared with the "
      "template's file name: facecap_head_jawOpen beside facecap_head_neutral is jawOpen)");
  auto* exprFrom = cTransfer->add_option("--expressions-from", t.expressionsFrom,
                                         "a scene whose first mesh carries the expressions as morph targets");
  exprFiles->excludes(exprFrom);
  cTransfer->add_option("--out", t.out, "output scene (glb, gltf, fbx, ...): one morph target per expression")->required();
  addChoice(cTransfer, "--topology", t.topology, topologyChoices(),
            "target: the target's own mesh gets the expressions; template: the fitted template");
  addChoice(cTransfer, "--refine", t.refine, refineChoices(),
            "eigen: remove fold-overs while keeping the template's shape (fast); ceres: the same with a barrier "
            "against inverted triangles (slower, a little more accurate); none: keep the mapping");
  addChoice(cTransfer, "--method", t.method, methodChoices(),
            "delta: offsets turned and scaled locally (the seed's); deformation: deformation transfer (Sumner & Popovic)");
  addChoice(cTransfer, "--map", t.map, mapChoices(),
            "closest: closest point on the target surface; nearest: nearest target vertex (the seed's)");
  addChoice(cTransfer, "--field", t.field, fieldChoices(),
            "landmark displacement interpolation: affine-shepard (default: the best affine motion plus the "
            "inverse-distance blend of the rest), thin-plate (a 3-D thin-plate spline), or shepard (inverse distance)");
  addChoice(cTransfer, "--animation", t.sequence, kSequenceChoices,
            "sequence: add a clip playing each expression from neutral and back (linear weights, 1.25 s each); none");
  cTransfer->add_option("--shepard-power", t.shepardPower, "p of --field shepard's inverse-distance weights (1: the seed's)")
      ->check(CLI::PositiveNumber);
  cTransfer->add_flag("--subdivide-target", t.subdivideTarget,
                      "split the target's triangles at their midpoints until it has more vertices than the template, before the "
                      "map (the seed's m > n; with --map nearest --field shepard it is the seed's method)");
  cTransfer->add_flag("--margins", t.margins,
                      "pin the template's lid margins and lip line to the target's, as contours (needs the lids' and inner "
                      "lips' landmarks)");
  cTransfer->add_flag("--keep-sides", t.keepSides,
                      "on the target's topology, never read a triangle lying wholly on the other side of an eye or the mouth");
  cTransfer->add_flag("--clean", t.clean,
                      "remove dangling pieces (components under 2 % of the largest) from both meshes before the fit");
  cTransfer->add_option("--save-target-landmarks", t.saveTargetLandmarks,
                        "write the target's landmarks (with --target-landmarks auto: as placed, with a confidence each)");
  addPresetOption(cTransfer, t.preset);
  cTransfer->add_flag("--dense-morphs", t.denseMorphs,
                      "glTF: write every morph target dense, for a reader without sparse accessors (default: sparse where "
                      "smaller)");
  cTransfer->add_option("--report", t.report, "write a JSON report: per-stage times, landmark RMS, residuals, violations");
  return cTransfer;
}

int transfer(const TransferArgs& args) {
  if (args.refine == RefineSolver::Ceres && !MIEN_HAVE_CERES) {
    std::cerr << "mien-cli: --refine ceres: this build of Mien has no Ceres (configure with -DMIEN_WITH_CERES=ON)\n";
    return kExitUsage;
  }
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const TransferInputs in = readInputs(args, &progress);
    Timings t;
    t.read = secondsSince(start);
    std::string alignment;
    const FitResult r = fitInputs(args, in, alignment, &progress);
    SubProgress copyProgress(&progress, 0.6, 0.9);
    CopyStageOptions copy;
    copy.topology = args.topology;
    copy.method = args.method;
    copy.readout.keepSides = args.keepSides;
    copy.clip = args.sequence;
    const CopyStageResult c = runCopyStage(r, in.templateScene.meshes.front(), in.expressions, in.targetScene, copy,
                                           copyProgress.get(), in.cleanTarget ? &*in.cleanTarget : nullptr);
    t.setup = c.setupSeconds;
    t.clip = c.clipSeconds;
    checkpoint(&progress, 0.9, "writing");
    const auto writeStart = std::chrono::steady_clock::now();
    AtomicWriteGroup outputs;  // the scene and the report together, or neither
    ExportOptions eo = presetExportOptions(args.preset, args.out);
    eo.sparseMorphs = eo.sparseMorphs && !args.denseMorphs;
    const ExportResult written = exportScene(c.scene, args.out, eo);
    printWarnings(args.out, written.warnings);
    if (!args.saveTargetLandmarks.empty()) saveLandmarks(args.saveTargetLandmarks, in.targetMarks, LandmarkFormat::Mien);
    t.write = secondsSince(writeStart);
    t.total = secondsSince(start);
    if (!args.report.empty()) writeFileAtomic(args.report, transferReport(args, in, r, c, alignment, t, written).dump(2) + "\n");
    outputs.commit();
    std::cout << "Transferred " << in.expressions.size() << " expressions onto " << args.out << " ("
              << nameOf(topologyChoices(), args.topology) << " topology): landmark RMS " << r.alignment.rms << ", violations "
              << r.refine.before.count() << " -> " << r.refine.after.count() << ", residual mean " << 100.0 * r.residualMean
              << " % of the diagonal, " << secondsSince(start) << " s\n";
    if (in.autoMarks) printAutoLandmarks(*in.autoMarks);
    if (!r.landmarks.onlyInTemplate.empty() || !r.landmarks.onlyInTarget.empty())
      std::cerr << "mien-cli: warning: " << r.landmarks.onlyInTemplate.size() << " template and "
                << r.landmarks.onlyInTarget.size() << " target landmarks have no partner of the same name\n";
    return kExitOk;
  });
}
}  // namespace mien::cli
