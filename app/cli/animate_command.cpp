#include "app/cli/animate_command.h"

#include "app/cli/cli_support.h"
#include "core/anim/performance.h"
#include "core/base/stopwatch.h"
#include "core/io/atomic_file.h"
#include "core/io/performance_io.h"
#include "core/io/scene_io.h"
#include "core/transfer/expression_clip.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mien::cli {

namespace {

std::map<std::string, double> parseGains(const std::vector<std::string>& specs) {
  std::map<std::string, double> out;
  for (const std::string& s : specs) {
    const auto eq = s.find('=');
    double g = 0.0;
    bool ok = eq != std::string::npos && eq > 0 && eq + 1 < s.size();
    if (ok) {
      try {
        size_t used = 0;
        g = std::stod(s.substr(eq + 1), &used);
        ok = used == s.size() - eq - 1 && std::isfinite(g);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok) throw InvalidInput("--gain takes NAME=NUMBER, not '" + s + "'");
    out[s.substr(0, eq)] = g;
  }
  return out;
}

}  // namespace

int animate(const AnimateArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const std::string ext = writableFormat(args.out);
    if (ext != "glb" && ext != "gltf" && ext != "fbx")
      throw IoError(args.out, "a performance needs glTF, GLB or FBX ('." + ext + "' holds no morph animation)");
    checkOutputs({{"--out", args.out}, {"--report", args.report}}, {{"the head", args.in}, {"--weights", args.weights}});
    const ExportOptions eo = presetExportOptions(args.preset, args.out);
    DriveOptions o;
    o.mesh = args.mesh;
    o.smooth = args.smooth;
    o.fps = args.fps;
    o.gains = parseGains(args.gains);
    o.clipName = args.clip;
    if (o.clipName.empty()) throw InvalidInput("--clip needs a name");
    PerformanceReadOptions read;
    read.frameRate = args.frameRate;
    read.timecodeRate = args.timecodeRate;
    SubProgress reading(&progress, 0.0, 0.4);
    Scene scene = importScene(args.in, {}, reading.get()).scene;
    // What the head lacks is the head's fault; what the take lacks, the take's.
    if (args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": the scene has " + std::to_string(scene.meshes.size()) +
                         " meshes");
    const bool shapes = args.mesh >= 0 ? !scene.meshes[static_cast<size_t>(args.mesh)].morphTargets.empty()
                                       : std::any_of(scene.meshes.begin(), scene.meshes.end(),
                                                     [](const MeshPart& m) { return !m.morphTargets.empty(); });
    if (!shapes)
      throw IoError(args.in, args.mesh >= 0 ? "that mesh has no blend shapes to drive" : "has no blend shapes to drive");
    const PerformanceFile take = loadPerformance(args.weights, read);
    checkpoint(&progress, 0.5, "driving");
    // The take's fault when nothing in it fits the head: the message names it.
    DriveResult driven = [&] {
      try {
        return drivePerformance(scene, take.take, o);
      } catch (const InvalidInput& e) {
        throw IoError(args.weights, e.what());
      }
    }();
    const DriveReport& rep = driven.report;
    setAnimation(scene, std::move(driven.clip));
    SubProgress writing(&progress, 0.6, 1.0);
    AtomicWriteGroup outputs;  // the scene and the report together, or neither
    const ExportResult written = exportScene(scene, args.out, eo, writing.get());
    nlohmann::json matched = nlohmann::json::array();
    for (const auto& m : rep.matched) matched.push_back({{"channel", m.channel}, {"shapes", m.shapes}});
    const nlohmann::json report = {{"input", args.in},
                                   {"weights", args.weights},
                                   {"output", args.out},
                                   {"layout", take.layout},
                                   {"clip", args.clip},
                                   {"captured_frames", take.take.frames()},
                                   {"dropped_rows", take.droppedRows},
                                   {"start_time", rep.startTime},
                                   {"keys", rep.frames},
                                   {"duration", rep.duration},
                                   {"fps", args.fps},
                                   {"smooth", args.smooth},
                                   {"matched", matched},
                                   {"unmatched_channels", rep.unmatchedChannels},
                                   {"near_misses", rep.nearMisses},
                                   {"undriven_shapes", rep.undrivenShapes},
                                   {"combination_shapes", rep.combinationShapes},
                                   {"unused_gains", rep.unusedGains},
                                   {"warnings", written.warnings},
                                   {"seconds", secondsSince(start)}};
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    outputs.commit();
    std::cout << "Performance " << args.weights << " (" << take.layout << ", " << take.take.frames() << " frames) on " << args.in
              << ": " << rep.matched.size() << " of " << take.take.channels.size() << " channels drive shapes; " << rep.frames
              << " keys over " << rep.duration << " s in clip '" << args.clip << "'; wrote " << args.out << "\n";
    if (!rep.unmatchedChannels.empty()) {
      std::cout << "  channels without a shape:";
      for (const auto& c : rep.unmatchedChannels) std::cout << " " << c;
      std::cout << "\n";
    }
    if (!rep.undrivenShapes.empty()) {
      std::cout << "  shapes without a channel (kept at 0):";
      for (const auto& s : rep.undrivenShapes) std::cout << " " << s;
      std::cout << "\n";
    }
    for (const auto& [channel, shape] : rep.nearMisses)
      std::cerr << "mien-cli: warning: " << args.weights << ": channel '" << channel << "' drives nothing; did you mean '"
                << shape << "'?\n";
    for (const auto& g : rep.unusedGains) std::cerr << "mien-cli: warning: --gain " << g << " names no channel or shape\n";
    if (take.droppedRows > 0)
      std::cerr << "mien-cli: warning: " << args.weights << ": " << take.droppedRows
                << " rows repeated the previous time and were dropped\n";
    printWarnings(args.out, written.warnings);
    return kExitOk;
  });
}

}  // namespace mien::cli
