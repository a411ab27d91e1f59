#include "app/cli/rig_command.h"

#include "app/cli/choices.h"
#include "app/cli/cli_support.h"
#include "app/cli/landmarks_command.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_info.h"
#include "core/io/scene_io.h"
#include "core/mesh/landmark_names.h"
#include "core/rig/rig_stage.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <optional>
#include <sstream>

namespace mien::cli {

namespace {

using nlohmann::json;

const Choices<bool> kSkinnings = {{"lbs", false}, {"dq", true}};
const Choices<RigAnimation> kAnimations = {{"all", RigAnimation::All},
                                           {"none", RigAnimation::None},
                                           {"chew", RigAnimation::Chew},
                                           {"blink", RigAnimation::Blink},
                                           {"turn", RigAnimation::Turn}};

// "eyes=2,mouth=3" -> the options' densities.
void parseDensity(const std::string& text, AutoRigOptions& o) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    double value = 0.0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument(item);
      size_t used = 0;
      value = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InvalidInput("--density: '" + item + "' is not REGION=NUMBER (regions: eyes, mouth)");
    }
    const std::string region = item.substr(0, eq);
    if (!(value > 0.0) || value > 100.0) throw InvalidInput("--density: " + region + " must be in (0, 100]");
    if (region == "eyes")
      o.eyeDensity = value;
    else if (region == "mouth")
      o.mouthDensity = value;
    else
      throw InvalidInput("--density: unknown region '" + region + "' (regions: eyes, mouth)");
  }
}

RigStageOptions stageOptions(const RigArgs& args) {
  RigStageOptions o;
  o.rig.bones = args.bones;
  parseDensity(args.density, o.rig);
  o.rig.weights = args.weights;
  o.rig.up = args.up;
  o.rig.kmeans.seed = args.seed;
  switch (args.animation) {
    case RigAnimation::All:
      break;  // every clip the rig can play
    case RigAnimation::None:
      o.clips.clear();
      break;
    case RigAnimation::Chew:
      o.clips = {RigClip::Chew};
      break;
    case RigAnimation::Blink:
      o.clips = {RigClip::Blink};
      break;
    case RigAnimation::Turn:
      o.clips = {RigClip::HeadTurn};
      break;
  }
  o.skipImpossibleClips = args.animation == RigAnimation::All;
  o.fitShapes = args.fitShapes;
  return o;
}

// The head's landmarks; a 68-point (Multi-PIE / iBUG) file also names the rig's landmarks. With
// `--landmarks auto` they are placed from the template's (`placed` receives how).
std::vector<Landmark> rigLandmarks(const RigArgs& args, const MeshPart& skin, std::optional<AutoLandmarkResult>& placed,
                                   Progress* progress) {
  if (args.landmarks == kAutoLandmarks) {
    try {
      placed = placeLandmarks(args.templatePath, args.templateLandmarks, skin, 1, progress);
    } catch (const InvalidInput& e) {
      throw InvalidInput("--landmarks auto: " + args.in + ": " + e.what());
    }
    std::vector<Landmark> marks = withFaceLandmarks(placed->landmarks, skin.positions);
    if (!namesRigLandmarks(marks))
      throw IoError(args.templateLandmarks,
                    "names none of the landmarks the rig uses (the mien-face-25 names or the 68-point set)");
    return marks;
  }
  std::vector<Landmark> marks = withFaceLandmarks(landmarksFor(args.landmarks, skin), skin.positions);
  if (!args.landmarks.empty() && !namesRigLandmarks(marks))
    throw IoError(args.landmarks,
                  "names none of the landmarks the rig uses (the mien-face-25 eye corners and lids, mouth corners, lips, "
                  "nose tip, chin, or the 68-point Multi-PIE set)");
  return marks;
}

json bonesReport(const AutoRigResult& r) {
  const auto bind = r.scene.skeleton.globalBind();
  const std::vector<int> counts = leadingJointCounts(r.scene);
  const auto& joints = r.scene.skeleton.joints;
  json bones = json::array();
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    const Vec3 at = bind[j].translation();
    bones.push_back(
        {{"name", joint.name},
         {"parent", joint.parent >= 0 ? json(joints[static_cast<size_t>(joint.parent)].name) : json(nullptr)},
         {"position", {at.x(), at.y(), at.z()}},
         {"facial", std::find(r.facialJoints.begin(), r.facialJoints.end(), static_cast<int>(j)) != r.facialJoints.end()},
         {"vertices", counts[j]}});
  }
  return bones;
}

// Per mesh of the rig, its weights' statistics.
std::vector<WeightStats> weightStatsOf(const Scene& scene) {
  std::vector<WeightStats> stats;
  for (const MeshPart& m : scene.meshes) stats.push_back(weightStats(m.skin, m.vertexCount()));
  return stats;
}

json weightsReport(const Scene& scene, const std::vector<WeightStats>& stats) {
  json weights = json::array();
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const WeightStats& s = stats[i];
    weights.push_back({{"mesh", scene.meshes[i].name},
                       {"vertices", s.vertices},
                       {"max_influences", s.maxInfluences},
                       {"unweighted", s.unweighted},
                       {"min_sum", s.minSum},
                       {"max_sum", s.maxSum}});
  }
  return weights;
}

json rigReport(const RigArgs& args, const RigStageOptions& o, const RigStageResult& stage, const std::vector<WeightStats>& stats,
               const ExportResult& written, double totalSeconds) {
  const AutoRigResult& r = stage.rig;
  json parts = json::array();
  for (const BoundPart& p : r.parts)
    parts.push_back(
        {{"mesh", r.scene.meshes[static_cast<size_t>(p.mesh)].name}, {"vertices", p.vertices}, {"bound_to", p.binding}});
  json clips = json::array();
  for (const Animation* a : stage.rigClips())
    clips.push_back({{"name", a->name}, {"seconds", a->duration()}, {"channels", a->channelCount()}});
  json shapeFit = json::array();
  for (const ShapeFit& f : stage.shapeFit)
    shapeFit.push_back(
        {{"name", f.name}, {"rms", f.rms}, {"motion_rms", f.motionRms}, {"relative", f.relative()}, {"max", f.maxError}});
  return {{"input", args.in},
          {"output", args.out},
          {"options",
           {{"bones", args.bones},
            {"eye_density", o.rig.eyeDensity},
            {"mouth_density", o.rig.mouthDensity},
            {"weights", nameOf(weightModeChoices(), args.weights)},
            {"skinning", nameOf(kSkinnings, args.dualQuaternion)},
            {"seed", args.seed}}},
          {"frame",
           {{"from_landmarks", r.frameFromLandmarks},
            {"up", {r.up.x(), r.up.y(), r.up.z()}},
            {"front", {r.front.x(), r.front.y(), r.front.z()}}}},
          {"bones", bonesReport(r)},
          {"facial_kmeans",
           {{"iterations", r.facial.iterations},
            {"converged", r.facial.converged},
            {"error", r.facial.error},
            {"restart", r.facial.restart}}},
          {"weights", weightsReport(r.scene, stats)},
          {"islands", parts},
          {"clips", clips},
          {"shape_fit", shapeFit},
          {"notes", r.notes},
          {"warnings", written.warnings},
          {"written", writtenReport(written)},
          {"seconds", {{"rig", r.seconds}, {"total", totalSeconds}}}};
}

void printSummary(const RigArgs& args, const RigStageResult& stage, const std::vector<WeightStats>& stats,
                  const ExportResult& written) {
  const AutoRigResult& r = stage.rig;
  int unweighted = 0, maxInfluences = 0;
  for (const WeightStats& s : stats) {
    unweighted += s.unweighted;
    maxInfluences = std::max(maxInfluences, s.maxInfluences);
  }
  const std::size_t clips = stage.rigClips().size();
  std::cout << "Rigged " << args.in << ": " << r.scene.skeleton.joints.size() << " joints (" << r.facialJoints.size()
            << " facial), " << nameOf(weightModeChoices(), args.weights) << " weights, at most " << maxInfluences
            << " influences, " << unweighted << " unweighted vertices, " << r.parts.size() << " separate parts bound, " << clips
            << " clips; wrote " << args.out << "\n";
  for (const auto& n : r.notes) std::cerr << "mien-cli: note: " << n << "\n";
  for (const auto& w : written.warnings) std::cerr << "mien-cli: warning: " << w << "\n";
}

}  // namespace

const std::vector<std::pair<std::string, WeightMode>>& weightModeChoices() {
  static const Choices<WeightMode> choices = {{"smooth", WeightMode::Smooth}, {"rigid", WeightMode::Rigid}};
  return choices;
}

CLI::App* addRigCommand(CLI::App& app, RigArgs& args) {
  auto* c = app.add_subcommand("rig", "Place head, neck, jaw, eye and facial bones on a static head, weight and export it");
  c->add_option("in", args.in, "the head (its first mesh is the skin)")->required();
  c->add_option("--out", args.out, "the rig: glb, gltf or fbx")->required();
  c->add_option(
      "--landmarks", args.landmarks,
      "landmark JSON on the head: the frame, eyes, jaw and denser regions come from it; auto: placed from --template's");
  c->add_option("--template", args.templatePath, "with --landmarks auto: the head the landmarks are placed from");
  c->add_option("--template-landmarks", args.templateLandmarks, "with --landmarks auto: that head's landmark file");
  c->add_option("--bones", args.bones, "facial bones (k-means groups on the facial mask)")->check(CLI::Range(1, 2000));
  c->add_option("--density", args.density, "relative bone density of regions, e.g. eyes=2,mouth=2 (default both 2)");
  addChoice(c, "--weights", args.weights, weightModeChoices(),
            "smooth: bone heat, at most 4 influences; rigid: the seed's one bone per vertex");
  addChoice(c, "--skinning", args.dualQuaternion, kSkinnings,
            "lbs: linear blend skinning; dq: dual quaternions (written to FBX; glTF is linear)");
  addChoice(c, "--animation", args.animation, kAnimations,
            "clips to add: chew, blink, turn, all (those the rig can play) or none");
  addChoice(c, "--up", args.up, upAxisChoices(), "the head's up axis when the landmarks do not give it");
  c->add_option("--seed", args.seed, "seed of the k-means restarts");
  addPresetOption(c, args.preset);
  c->add_flag("--dense-morphs", args.denseMorphs,
              "glTF: write every morph target dense, for a reader without sparse accessors (default: sparse where smaller)");
  c->add_flag("--fit-shapes", args.fitShapes,
              "fit bone poses to the head's blend shapes: the RMS error per shape in the report, a clip 'shapes' playing them");
  c->add_option("--report", args.report,
                "write a JSON report: bones with parents, positions and vertex counts, weights, islands, timings");
  return c;
}

int rig(const RigArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const std::string ext = writableFormat(args.out);
    if (ext != "glb" && ext != "gltf" && ext != "fbx")
      throw IoError(args.out, "a rig needs glTF, GLB or FBX ('." + ext + "' holds no skeleton)");
    const bool automatic = args.landmarks == kAutoLandmarks;
    if (automatic && (args.templatePath.empty() || args.templateLandmarks.empty()))
      throw UsageError("--landmarks auto needs --template and --template-landmarks to place them from");
    if (!automatic && (!args.templatePath.empty() || !args.templateLandmarks.empty()))
      throw UsageError("--template and --template-landmarks go with --landmarks auto");
    checkOutputs({{"--out", args.out}, {"--report", args.report}}, {{"the head", args.in},
                                                                    {"--landmarks", automatic ? std::string() : args.landmarks},
                                                                    {"--template", args.templatePath},
                                                                    {"--template-landmarks", args.templateLandmarks}});
    ExportOptions eo = presetExportOptions(args.preset, args.out);
    const RigStageOptions o = stageOptions(args);
    const Scene scene = importScene(args.in).scene;
    if (args.fitShapes && scene.meshes.front().morphTargets.empty())
      throw InvalidInput("--fit-shapes: the head's first mesh has no blend shapes");
    std::optional<AutoLandmarkResult> placed;
    SubProgress placing(&progress, 0.0, automatic ? 0.3 : 0.0), rigging(&progress, automatic ? 0.3 : 0.0, 1.0);
    const std::vector<Landmark> marks = rigLandmarks(args, scene.meshes.front(), placed, placing.get());
    const RigStageResult stage = runRigStage(scene, marks, o, rigging.get());
    checkpoint(&progress, 0.85, "writing");
    eo.dualQuaternionSkinning = args.dualQuaternion;
    eo.sparseMorphs = eo.sparseMorphs && !args.denseMorphs;
    AtomicWriteGroup outputs;  // the rig, the report and the info together, or none
    const ExportResult written = exportScene(stage.rig.scene, args.out, eo);
    const double total = secondsSince(start);
    const std::vector<WeightStats> stats = weightStatsOf(stage.rig.scene);
    if (!args.report.empty()) {
      json report = rigReport(args, o, stage, stats, written, total);
      report["head_landmarks"] = placed ? autoLandmarkReport(*placed) : json{{"automatic", false}, {"file", args.landmarks}};
      writeFileAtomic(args.report, report.dump(2) + "\n");
    }
    if (!args.info.empty()) {
      ImportResult rigged;
      rigged.scene = stage.rig.scene;
      rigged.format = "rig";
      writeFileAtomic(args.info, sceneInfoJson(args.out, rigged) + "\n");
    }
    outputs.commit();
    printSummary(args, stage, stats, written);
    if (placed) printAutoLandmarks(*placed);
    return kExitOk;
  });
}

}  // namespace mien::cli
