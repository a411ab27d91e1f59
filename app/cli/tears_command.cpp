#include "app/cli/tears_command.h"

#include "app/cli/choices.h"
#include "app/cli/cli_support.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"
#include "core/io/tears_io.h"
#include "core/tears/tear_bake.h"

#include <nlohmann/json.hpp>

#include <chrono>

namespace mien::cli {

namespace {
const Choices<TearKinds> kKinds = {{"both", TearKinds::Both}, {"drip", TearKinds::Drip}, {"shed", TearKinds::Shed}};
const Choices<DropMotion> kDropMotions = {{"joint", DropMotion::Joint}, {"baked", DropMotion::Baked}};
}  // namespace

CLI::App* addTearsCommand(CLI::App& app, TearsArgs& args) {
  auto* cTears = app.add_subcommand("tears", "A dripping and a shedding tear from an eye of a head, baked to morph targets");
  cTears->add_option("in", args.in, "the head")->required();
  cTears->add_option("--out", args.out, "the result: glb, gltf or fbx")->required();
  cTears->add_option("--eye", args.eye, "which eye: L or R")->check(CLI::IsMember({"L", "R"}));
  addChoice(cTears, "--kind", args.kind, kKinds, "drip, shed or both");
  cTears->add_option("--landmarks", args.landmarks, "landmarks of the head (eyelid_lower_L/R or eye_outer_L/R)");
  cTears->add_option("--vertex", args.vertex, "start at this vertex instead of the eye's landmark");
  cTears->add_option("--tears", args.tearsFile, "the tears from a JSON file (kinds, starts, painted paths, parameters)");
  cTears->add_option("--frames", args.frames, "baked frames (default 48, or the followed clip's length)")
      ->check(CLI::Range(1, 10000));
  cTears->add_option("--fps", args.fps, "frames per second")->check(CLI::Range(0.1, 1000.0));
  cTears->add_option("--seed", args.seed, "seed of the roughness");
  cTears->add_option("--mesh", args.mesh, "which mesh of the scene is the skin (default the first)");
  addChoice(cTears, "--up", args.up, upAxisChoices(), "the head's up axis");
  cTears->add_option("--follow", args.follow, "a clip of the head: the tears stay on the skin as it plays and join it");
  addChoice(cTears, "--drop-motion", args.dropMotion, kDropMotions,
            "the drop's fall: a joint's motion (node motion) or baked in its shapes");
  addPresetOption(cTears, args.preset);
  cTears->add_option("--report", args.report, "write a JSON report: start, meshes, path, timings");
  return cTears;
}

int tears(const TearsArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const std::string ext = writableFormat(args.out);
    if (ext != "glb" && ext != "gltf" && ext != "fbx")
      throw IoError(args.out, "baked tears need glTF, GLB or FBX ('." + ext + "' holds no morph animation)");
    if (args.eye != "L" && args.eye != "R") throw InvalidInput("--eye takes L or R");
    checkOutputs({{"--out", args.out}, {"--report", args.report}},
                 {{"the head", args.in}, {"--landmarks", args.landmarks}, {"--tears", args.tearsFile}});
    const ExportOptions eo = presetExportOptions(args.preset, args.out);
    const Scene scene = importScene(args.in).scene;
    if (args.mesh < 0 || args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": the scene has " + std::to_string(scene.meshes.size()) +
                         " meshes");
    int vertex = -1;
    std::string from;
    std::vector<TearSpec> fromFile;
    if (!args.tearsFile.empty()) {
      if (args.vertex || !args.landmarks.empty())
        throw InvalidInput("--tears gives the starts: no --vertex or --landmarks with it");
      fromFile = loadTearSpecs(args.tearsFile, scene.meshes[static_cast<size_t>(args.mesh)]);
      if (fromFile.empty()) throw InvalidInput(args.tearsFile + ": no tears in the file");
      vertex = fromFile.front().start;
      from = args.tearsFile;
    } else if (args.vertex) {
      vertex = *args.vertex;
      from = "vertex " + std::to_string(vertex);
    } else {
      if (args.landmarks.empty())
        throw InvalidInput("give --landmarks (with eyelid_lower_" + args.eye + " or eye_outer_" + args.eye + ") or --vertex");
      const std::vector<Landmark> marks = landmarksFor(args.landmarks, scene.meshes[static_cast<size_t>(args.mesh)]);
      for (const std::string& name : {"eyelid_lower_" + args.eye, "eye_outer_" + args.eye})
        for (const Landmark& l : marks)
          if (vertex < 0 && l.name == name) {
            vertex = l.vertex >= 0 ? l.vertex : -1;
            from = name;
          }
      if (vertex < 0)
        throw InvalidInput(args.landmarks + ": no eyelid_lower_" + args.eye + " or eye_outer_" + args.eye +
                           " landmark by vertex");
    }
    TearBakeOptions o;
    o.settings.mesh = args.mesh;
    o.settings.frames = args.frames ? *args.frames : args.follow.empty() ? 48 : 0;  // following: the clip's length
    o.settings.fps = args.fps;
    o.settings.follow = args.follow;
    o.settings.dropMotion = args.dropMotion;
    o.drip = args.kind != TearKinds::Shed;
    o.shed = args.kind != TearKinds::Drip;
    o.side = args.eye;
    o.shedTear.shedShape.up = args.up == UpAxis::Z ? Vec3::UnitZ() : Vec3::UnitY();
    if (args.seed) o.shedTear.shedShape.seed = *args.seed;
    SubProgress bakeProgress(&progress, 0.0, 0.85);
    const std::vector<TearSpec> specs = fromFile.empty() ? tearsAt(vertex, o) : fromFile;
    // A tear of the file that cannot be built is the file's fault: the message names it.
    const TearBakeResult r = [&] {
      try {
        return bakeTears(scene, specs, o.settings, bakeProgress.get());
      } catch (const InvalidInput& e) {
        if (args.tearsFile.empty()) throw;
        throw IoError(args.tearsFile, e.what());
      }
    }();
    nlohmann::json listed = nlohmann::json::array();
    for (const TearSpec& t : specs)
      listed.push_back({{"mesh", t.meshName()},
                        {"kind", t.kind == TearKind::Drip ? "drip" : "shed"},
                        {"start", t.start},
                        {"painted", !t.painted.empty()}});
    checkpoint(&progress, 0.85, "writing");
    AtomicWriteGroup outputs;  // the scene and the report together, or neither
    const ExportResult written = exportScene(r.scene, args.out, eo);
    const nlohmann::json report = {
        {"input", args.in},
        {"output", args.out},
        {"start", {{"from", from}, {"vertex", vertex}}},
        {"frames", r.frames},
        {"clip", args.follow.empty() ? "tears" : args.follow},
        {"drop_motion", nameOf(kDropMotions, args.dropMotion)},
        {"fps", args.fps},
        {"tears", listed},
        {"drip", {{"vertices", r.dripVertices}}},
        {"shed",
         {{"vertices", r.shedVertices},
          {"path_drop", r.shedPathDrop},
          {"base_lift", r.baseLift},
          {"covered", {{"s", o.shedTear.shedShape.s}, {"c", o.shedTear.shedShape.c}}}}},
        {"warnings", written.warnings},
        {"seconds", {{"build", r.buildSeconds}, {"per_frame", r.frameSeconds}, {"total", secondsSince(start)}}}};
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    outputs.commit();
    std::cout << "Tears on " << args.in << " from " << from << ": " << specs.size()
              << (specs.size() == 1 ? " tear, " : " tears, ") << r.frames << " frames; wrote " << args.out << "\n";
    printWarnings(args.out, written.warnings);
    return kExitOk;
  });
}

}  // namespace mien::cli
