#include "app/cli/detail_command.h"

#include "app/cli/cli_support.h"
#include "core/io/atomic_file.h"
#include "core/io/detail_io.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>

namespace mien::cli {

int detail(const DetailArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    const std::string ext = writableFormat(args.out);
    if (ext != "glb" && ext != "gltf" && ext != "fbx")
      throw IoError(args.out, "baked detail needs glTF, GLB or FBX ('." + ext + "' holds no morph animation)");
    if (!args.pattern.empty() && !args.formula.empty()) throw InvalidInput("give --pattern or --formula, not both");
    const Scene scene = importScene(args.in).scene;
    if (args.mesh < 0 || args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": the scene has " + std::to_string(scene.meshes.size()) +
                         " meshes");
    const MeshPart& mesh = scene.meshes[static_cast<size_t>(args.mesh)];
    const std::vector<Landmark> marks =
        args.landmarks.empty() ? std::vector<Landmark>{} : loadLandmarks(args.landmarks).landmarks;
    std::vector<DetailRegion> regions = loadDetailRegions(args.region, mesh, marks);
    // The command line's pattern for regions without patterns of their own.
    std::optional<DetailPattern> given;
    if (!args.pattern.empty() || !args.formula.empty()) {
      DetailPattern p;
      p.kind = args.formula.empty() ? patternKind(args.pattern) : PatternKind::Formula;
      if (p.kind == PatternKind::Formula && args.formula.empty()) throw InvalidInput("--pattern formula needs --formula");
      p.params = defaultParams(p.kind);
      if (args.alpha) p.params.alpha = *args.alpha;
      if (args.beta) p.params.beta = *args.beta;
      if (args.gamma) p.params.gamma = *args.gamma;
      if (args.extent) p.params.extent = *args.extent;
      p.formula = args.formula;
      p.amplitude = args.amplitude;
      if (args.motion == "radial") {
        p.motion.kind = MotionKind::Radial;
      } else if (args.motion != "none") {
        p.motion.kind = MotionKind::Linear;
        p.motion.direction = args.motion == "up" ? 90.0 : args.motion == "down" ? 270.0 : args.motion == "left" ? 180.0 : 0.0;
      }
      (void)PatternFunction(p.kind, p.params, p.formula);  // a bad formula is refused before any work
      given = p;
    }
    for (DetailRegion& r : regions) {
      if (r.patterns.empty()) {
        if (!given)
          throw InvalidInput("region '" + r.region.name + "' has no patterns: give --pattern or --formula, or patterns in " +
                             args.region);
        r.patterns.push_back(*given);
      }
      if (args.validPercent) r.options.validPercent = *args.validPercent;
      if (args.repeats) r.options.repeats = *args.repeats;
      if (args.seed) r.options.seed = *args.seed;
    }
    DetailBakeOptions b;
    b.mesh = args.mesh;
    b.levels = args.levels;
    b.frames = args.frames;
    b.fps = args.fps;
    b.driver = args.driver;
    SubProgress bakeProgress(&progress, 0.0, 0.85);
    const auto bakeStart = std::chrono::steady_clock::now();
    const DetailBakeResult r = bakeDetail(scene, regions, b, bakeProgress.get());
    const double bakeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bakeStart).count();
    checkpoint(&progress, 0.85, "writing");
    const ExportResult written = exportScene(r.scene, args.out);
    nlohmann::json regionReport = nlohmann::json::array();
    for (size_t k = 0; k < regions.size(); ++k) {
      const DetailRegion& d = regions[k];
      nlohmann::json patterns = nlohmann::json::array();
      for (const DetailPattern& p : d.patterns)
        patterns.push_back({{"pattern", patternName(p.kind)},
                            {"formula", p.formula},
                            {"alpha", p.params.alpha},
                            {"beta", p.params.beta},
                            {"gamma", p.params.gamma},
                            {"amplitude", p.amplitude}});
      regionReport.push_back({{"name", d.region.name},
                              {"vertices", d.region.vertices.size()},
                              {"vertices_subdivided", r.regions[k].vertices.size()},
                              {"valid_percent", d.options.validPercent},
                              {"repeats", d.options.repeats},
                              {"seed", d.options.seed},
                              {"patterns", patterns}});
    }
    const auto [minValid, maxValid] = std::minmax_element(r.validPerFrame.begin(), r.validPerFrame.end());
    const nlohmann::json report = {
        {"input", args.in},
        {"output", args.out},
        {"mesh", mesh.name},
        {"regions", regionReport},
        {"subdivision", {{"levels", args.levels}, {"added_vertices", r.addedVertices}}},
        {"frames", args.frames},
        {"fps", args.fps},
        {"peak_offset", r.peakOffset},
        {"computed_vertices_per_frame", {{"min", *minValid}, {"max", *maxValid}}},
        {"notes", r.notes},
        {"warnings", written.warnings},
        {"seconds",
         {{"bake", bakeSeconds}, {"total", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}}}};
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    std::cout << "Detail on " << args.in << ": " << regions.size() << " regions, " << r.addedVertices
              << " vertices added by subdivision, " << args.frames << " frames baked (peak offset " << r.peakOffset << "); wrote "
              << args.out << "\n";
    for (const auto& n : r.notes) std::cerr << "mien-cli: note: " << n << "\n";
    printWarnings(args.out, written.warnings);
    return kExitOk;
  });
}

}  // namespace mien::cli
