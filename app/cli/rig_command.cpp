#include "app/cli/rig_command.h"

#include "app/cli/cli_support.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_info.h"
#include "core/io/scene_io.h"
#include "core/mesh/landmark_names.h"
#include "core/rig/auto_rig.h"
#include "core/rig/fit_bones.h"
#include "core/rig/rig_clips.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include <chrono>
#include <sstream>

namespace mien::cli {

namespace {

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

}  // namespace

int rig(const RigArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const std::string ext = writableFormat(args.out);
    if (ext != "glb" && ext != "gltf" && ext != "fbx")
      throw IoError(args.out, "a rig needs glTF, GLB or FBX ('." + ext + "' holds no skeleton)");
    checkOutputs({{"--out", args.out}, {"--report", args.report}}, {{"the head", args.in}, {"--landmarks", args.landmarks}});
    AutoRigOptions o;
    o.bones = args.bones;
    parseDensity(args.density, o);
    o.weights = args.weights == "rigid" ? WeightMode::Rigid : WeightMode::Smooth;
    o.up = args.up == "z" ? UpAxis::Z : UpAxis::Y;
    o.kmeans.seed = args.seed;
    const Scene scene = importScene(args.in).scene;
    // A 68-point (Multi-PIE / iBUG) file also names the rig's landmarks.
    const std::vector<Landmark> marks =
        withFaceLandmarks(landmarksFor(args.landmarks, scene.meshes.front()), scene.meshes.front().positions);
    if (!args.landmarks.empty()) {
      // A file given for the rig must name something the rig places bones by.
      static const char* const used[] = {"eye_inner_L",    "eye_inner_R",
                                         "eye_outer_L",    "eye_outer_R",
                                         "eyelid_upper_L", "eyelid_upper_R",
                                         "eyelid_lower_L", "eyelid_lower_R",
                                         "mouth_corner_L", "mouth_corner_R",
                                         "lip_upper",      "lip_lower",
                                         "nose_tip",       "chin"};
      const bool any = std::any_of(marks.begin(), marks.end(), [](const Landmark& l) {
        return std::find(std::begin(used), std::end(used), l.name) != std::end(used);
      });
      if (!any)
        throw IoError(args.landmarks,
                      "names none of the landmarks the rig uses (the mien-face-25 eye corners and lids, mouth corners, lips, "
                      "nose tip, chin, or the 68-point Multi-PIE set)");
    }
    SubProgress rigProgress(&progress, 0.0, 0.8);
    AutoRigResult r = autoRig(scene, marks, o, rigProgress.get());
    // The clips.
    std::vector<RigClip> clips;
    if (args.animation == "chew" || args.animation == "all") clips.push_back(RigClip::Chew);
    if (args.animation == "blink" || args.animation == "all") clips.push_back(RigClip::Blink);
    if (args.animation == "turn" || args.animation == "all") clips.push_back(RigClip::HeadTurn);
    nlohmann::json clipReport = nlohmann::json::array();
    for (RigClip c : clips) {
      try {
        Animation a = rigClip(r, marks, c);
        clipReport.push_back({{"name", a.name}, {"seconds", a.duration()}, {"channels", a.channelCount()}});
        r.scene.animations.push_back(std::move(a));
      } catch (const InvalidInput& e) {
        if (args.animation != "all") throw;
        r.notes.push_back(std::string("clip left out: ") + e.what());
      }
    }
    // Bone poses fitted to the blend shapes, reported and played in turn by a clip "shapes".
    nlohmann::json shapeFit = nlohmann::json::array();
    if (args.fitShapes) {
      const MeshPart& skin = r.scene.meshes.front();
      if (skin.morphTargets.empty()) throw InvalidInput("--fit-shapes: the head's first mesh has no blend shapes");
      Animation clip;
      clip.name = "shapes";
      const auto& joints = r.scene.skeleton.joints;
      std::vector<JointChannel> channels(joints.size());
      for (size_t j = 0; j < joints.size(); ++j) channels[j].joint = static_cast<int>(j);
      auto key = [&](double t, const std::vector<Affine3>& local) {
        for (size_t j = 0; j < joints.size(); ++j) {
          Vec3 tr, sc;
          Quat q;
          decomposeTransform(local[j], tr, q, sc);
          channels[j].times.push_back(t);
          channels[j].translations.push_back(tr);
          channels[j].rotations.push_back(q);
        }
      };
      const std::vector<Affine3> bind = [&] {
        std::vector<Affine3> out;
        for (const Joint& j : joints) out.push_back(j.local());
        return out;
      }();
      double t = 0.0;
      key(t, bind);
      for (size_t s = 0; s < skin.morphTargets.size(); ++s) {
        checkpoint(&progress, 0.8 + 0.05 * static_cast<double>(s) / static_cast<double>(skin.morphTargets.size()),
                   "fitting bones to shapes");
        const BoneFitResult f = fitBonesToShape(skin, r.scene.skeleton, skin.morphTargets[s].deltas);
        shapeFit.push_back({{"name", skin.morphTargets[s].name},
                            {"rms", f.rms},
                            {"motion_rms", f.motionRms},
                            {"relative", f.motionRms > 0 ? f.rms / f.motionRms : 0.0},
                            {"max", f.maxError}});
        key(t + 0.5, f.local);
        t += 1.0;
        key(t, bind);
      }
      for (JointChannel& c : channels) clip.jointChannels.push_back(std::move(c));
      r.scene.animations.push_back(std::move(clip));
    }
    checkpoint(&progress, 0.85, "writing");
    ExportOptions eo;
    eo.dualQuaternionSkinning = args.skinning == "dq";
    AtomicWriteGroup outputs;  // the rig, the report and the info together, or none
    const ExportResult written = exportScene(r.scene, args.out, eo);

    const auto bind = r.scene.skeleton.globalBind();
    const std::vector<int> counts = leadingJointCounts(r.scene);
    nlohmann::json bones = nlohmann::json::array();
    for (size_t j = 0; j < r.scene.skeleton.joints.size(); ++j) {
      const Joint& joint = r.scene.skeleton.joints[j];
      const Vec3 at = bind[j].translation();
      bones.push_back(
          {{"name", joint.name},
           {"parent", joint.parent >= 0 ? nlohmann::json(r.scene.skeleton.joints[static_cast<size_t>(joint.parent)].name)
                                        : nlohmann::json(nullptr)},
           {"position", {at.x(), at.y(), at.z()}},
           {"facial", std::find(r.facialJoints.begin(), r.facialJoints.end(), static_cast<int>(j)) != r.facialJoints.end()},
           {"vertices", counts[j]}});
    }
    nlohmann::json weights = nlohmann::json::array();
    int unweighted = 0, maxInfluences = 0;
    for (const MeshPart& m : r.scene.meshes) {
      const WeightStats s = weightStats(m.skin, m.vertexCount());
      unweighted += s.unweighted;
      maxInfluences = std::max(maxInfluences, s.maxInfluences);
      weights.push_back({{"mesh", m.name},
                         {"vertices", s.vertices},
                         {"max_influences", s.maxInfluences},
                         {"unweighted", s.unweighted},
                         {"min_sum", s.minSum},
                         {"max_sum", s.maxSum}});
    }
    nlohmann::json parts = nlohmann::json::array();
    for (const BoundPart& p : r.parts)
      parts.push_back(
          {{"mesh", r.scene.meshes[static_cast<size_t>(p.mesh)].name}, {"vertices", p.vertices}, {"bound_to", p.binding}});
    const nlohmann::json report = {
        {"input", args.in},
        {"output", args.out},
        {"options",
         {{"bones", args.bones},
          {"eye_density", o.eyeDensity},
          {"mouth_density", o.mouthDensity},
          {"weights", args.weights},
          {"skinning", args.skinning},
          {"seed", args.seed}}},
        {"frame",
         {{"from_landmarks", r.frameFromLandmarks},
          {"up", {r.up.x(), r.up.y(), r.up.z()}},
          {"front", {r.front.x(), r.front.y(), r.front.z()}}}},
        {"bones", bones},
        {"facial_kmeans",
         {{"iterations", r.facial.iterations},
          {"converged", r.facial.converged},
          {"error", r.facial.error},
          {"restart", r.facial.restart}}},
        {"weights", weights},
        {"islands", parts},
        {"clips", clipReport},
        {"shape_fit", shapeFit},
        {"notes", r.notes},
        {"warnings", written.warnings},
        {"seconds",
         {{"rig", r.seconds}, {"total", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}}}};
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    if (!args.info.empty()) {
      ImportResult rigged;
      rigged.scene = r.scene;
      rigged.format = "rig";
      writeFileAtomic(args.info, sceneInfoJson(args.out, rigged) + "\n");
    }
    outputs.commit();
    std::cout << "Rigged " << args.in << ": " << r.scene.skeleton.joints.size() << " joints (" << r.facialJoints.size()
              << " facial), " << (args.weights == "rigid" ? "rigid" : "smooth") << " weights, at most " << maxInfluences
              << " influences, " << unweighted << " unweighted vertices, " << r.parts.size() << " separate parts bound, "
              << clipReport.size() << " clips; wrote " << args.out << "\n";
    for (const auto& n : r.notes) std::cerr << "mien-cli: note: " << n << "\n";
    for (const auto& w : written.warnings) std::cerr << "mien-cli: warning: " << w << "\n";
    return kExitOk;
  });
}

}  // namespace mien::cli
