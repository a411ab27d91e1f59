#include "app/cli/landmarks_command.h"

#include "app/cli/cli_support.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace mien::cli {

namespace {

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The flagged landmarks, the least confident first.
std::vector<size_t> doubtful(const AutoLandmarkResult& r) {
  std::vector<size_t> order;
  for (size_t k = 0; k < r.confidence.size(); ++k)
    if (r.confidence[k].flagged) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return r.confidence[a].confidence < r.confidence[b].confidence; });
  return order;
}

nlohmann::json landmarkRows(const AutoLandmarkResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (size_t k = 0; k < r.landmarks.size(); ++k) {
    const LandmarkConfidence& c = r.confidence[k];
    rows.push_back({{"name", r.landmarks[k].name},
                    {"position", vec(r.landmarks[k].position)},
                    {"confidence", c.confidence},
                    {"flagged", c.flagged},
                    {"reasons", c.reasons},
                    {"signals",
                     {{"residual", c.residual},
                      {"stretch", c.stretch},
                      {"agreement", c.agreement},
                      {"mirror", c.mirror},
                      {"snap", c.snap},
                      {"boundary", std::isfinite(c.boundary) ? nlohmann::json(c.boundary) : nlohmann::json(nullptr)}}}});
  }
  return rows;
}

}  // namespace

CLI::App* addLandmarksCommand(CLI::App& app, LandmarksArgs& args) {
  auto* c = app.add_subcommand("landmarks", "Place a head's landmarks automatically from a template's, each with a confidence");
  c->add_option("target", args.target, "the head to place landmarks on")->required();
  c->add_option("--template", args.templatePath, "the template head (its first mesh)")->required();
  c->add_option("--template-landmarks", args.templateLandmarks, "the template's landmark file")->required();
  c->add_option("--out", args.out, "the landmark file to write (Mien's JSON, with a confidence per landmark)")->required();
  c->add_option("--report", args.report, "write a JSON report: the pose, every landmark's signals and reasons, timings");
  c->add_option("--mesh", args.mesh, "which mesh of the target scene is the head (default the first)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--seed", args.seed, "seed of the surface samples (the same seed, the same landmarks)");
  return c;
}

AutoLandmarkResult placeLandmarks(const std::string& templatePath, const std::string& templateLandmarks, const MeshPart& target,
                                  std::uint64_t seed, Progress* progress) {
  const Scene templ = importScene(templatePath).scene;
  if (templ.meshes.empty()) throw IoError(templatePath, "holds no mesh");
  const MeshPart& head = templ.meshes.front();
  const std::vector<Landmark> marks = landmarksFor(templateLandmarks, head);
  AutoLandmarkOptions o;
  o.seed = seed;
  SubProgress preparing(progress, 0.0, 0.2);
  const auto prepared = [&] {
    try {
      return prepareAutoLandmarks(head.positions, head.faces, marks, o, preparing.get());
    } catch (const InvalidInput& e) {  // the template's fault: say which files
      throw InvalidInput(templatePath + " with " + templateLandmarks + ": " + e.what());
    }
  }();
  SubProgress placing(progress, 0.2, 1.0);
  AutoLandmarkResult r = autoLandmarks(*prepared, target.positions, target.faces, placing.get());
  r.times.total += prepared->seconds;
  return r;
}

nlohmann::json autoLandmarkReport(const AutoLandmarkResult& r) {
  nlohmann::json flagged = nlohmann::json::array();
  for (size_t k : doubtful(r))
    flagged.push_back(
        {{"name", r.landmarks[k].name}, {"confidence", r.confidence[k].confidence}, {"reasons", r.confidence[k].reasons}});
  return {{"automatic", true},
          {"placed", r.landmarks.size()},
          {"pose_score", r.poseScore},
          {"second_pose_score", r.secondPoseScore},
          {"landmark_motion", r.landmarkMotion},
          {"mouth", {{"open", r.mouth.open}, {"inner_lip_gap", r.mouth.gap}, {"template_inner_lip_gap", r.mouth.templateGap}}},
          {"flagged_count", flagged.size()},
          {"flagged", flagged},
          {"warnings", r.warnings},
          {"seconds", r.times.total}};
}

void printAutoLandmarks(const AutoLandmarkResult& r) {
  const std::vector<size_t> flagged = doubtful(r);
  std::cerr << "mien-cli: the head's " << r.landmarks.size() << " landmarks were placed automatically; " << flagged.size()
            << (flagged.size() == 1 ? " needs" : " need") << " a look";
  for (size_t i = 0; i < flagged.size(); ++i) std::cerr << (i == 0 ? ": " : ", ") << r.landmarks[flagged[i]].name;
  std::cerr << "\n";
  for (const std::string& w : r.warnings) std::cerr << "mien-cli: warning: " << w << "\n";
}

int landmarks(const LandmarksArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    checkOutputs(
        {{"--out", args.out}, {"--report", args.report}},
        {{"the target", args.target}, {"--template", args.templatePath}, {"--template-landmarks", args.templateLandmarks}});
    const Scene scene = importScene(args.target).scene;
    if (args.mesh < 0 || args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": " + args.target + " has " +
                         std::to_string(scene.meshes.size()) + " meshes");
    const MeshPart& head = scene.meshes[static_cast<size_t>(args.mesh)];
    const AutoLandmarkResult r = [&] {
      try {
        return placeLandmarks(args.templatePath, args.templateLandmarks, head, args.seed, &progress);
      } catch (const InvalidInput& e) {
        throw InvalidInput(args.target + ": " + e.what());
      }
    }();
    const LandmarkSet set("automatic", r.landmarks, r.confidences());
    nlohmann::json report = autoLandmarkReport(r);
    report["target"] = args.target;
    report["mesh"] = head.name;
    report["template"] = args.templatePath;
    report["output"] = args.out;
    report["pose"] = {{"scale", r.pose.scale},
                      {"rotation",
                       {vec(r.pose.rotation.row(0).transpose()), vec(r.pose.rotation.row(1).transpose()),
                        vec(r.pose.rotation.row(2).transpose())}},
                      {"translation", vec(r.pose.translation)}};
    report["mirror_plane"] = {{"normal", vec(r.symmetry.normal)}, {"offset", r.symmetry.offset}};
    report["signals_unit"] =
        "face sizes: the RMS distance of the template's landmarks from their centroid (stretch: a log ratio)";
    report["landmarks"] = landmarkRows(r);
    report["seconds"] = {{"samples", r.times.samples},       {"mirror_plane", r.times.symmetry}, {"pose", r.times.pose},
                         {"registration", r.times.nonrigid}, {"confidence", r.times.confidence}, {"total", secondsSince(start)}};
    AtomicWriteGroup outputs;  // the landmarks and the report together, or neither
    saveLandmarks(args.out, set, LandmarkFormat::Mien);
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    outputs.commit();
    const std::vector<size_t> flagged = doubtful(r);
    std::cout << "Placed " << r.landmarks.size() << " landmarks on " << args.target << " (the pose covers "
              << std::lround(100.0 * r.poseScore) << " %); " << flagged.size() << (flagged.size() == 1 ? " needs" : " need")
              << " a look";
    for (size_t i = 0; i < flagged.size() && i < 5; ++i)
      std::cout << (i == 0 ? ": " : ", ") << r.landmarks[flagged[i]].name << " (" << r.confidence[flagged[i]].reasons.front()
                << ")";
    if (flagged.size() > 5) std::cout << ", ...";
    std::cout << "; wrote " << args.out << "\n";
    printWarnings(args.target, r.warnings);
    return kExitOk;
  });
}

}  // namespace mien::cli
