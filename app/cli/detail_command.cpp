#include "app/cli/detail_command.h"

#include "app/cli/cli_support.h"
#include "core/io/atomic_file.h"
#include "core/io/detail_io.h"
#include "core/io/image_io.h"
#include "core/io/landmarks_io.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace mien::cli {

int detail(const DetailArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    if (args.out.empty() && args.normalMap.empty() && args.displacementMap.empty())
      throw InvalidInput("give --out (morph targets), --normal-map or --displacement-map");
    if (!args.out.empty()) {
      const std::string ext = writableFormat(args.out);
      if (ext != "glb" && ext != "gltf" && ext != "fbx")
        throw IoError(args.out, "baked detail needs glTF, GLB or FBX ('." + ext + "' holds no morph animation)");
    }
    for (const std::string& map : {args.normalMap, args.displacementMap}) {
      if (map.empty()) continue;
      const std::string ext = fileExtension(map);
      if (ext != "png" && ext != "exr") throw IoError(map, "detail maps are written as .png or .exr, not '." + ext + "'");
      const std::filesystem::path folder = std::filesystem::absolute(map).parent_path();
      if (!std::filesystem::is_directory(folder)) throw IoError(map, "the folder " + folder.string() + " does not exist");
    }
    checkOutputs({{"--out", args.out},
                  {"--report", args.report},
                  {"--normal-map", args.normalMap},
                  {"--displacement-map", args.displacementMap}},
                 {{"the head", args.in}, {"--region", args.region}, {"--landmarks", args.landmarks}});
    const double clipLength = args.frames / args.fps;
    const double mapTime = args.mapTime.value_or(clipLength / 2.0);
    if (!args.normalMap.empty() || !args.displacementMap.empty())
      if (!(mapTime >= 0.0 && mapTime <= clipLength))
        throw InvalidInput("--map-time " + std::to_string(mapTime) + " lies outside the clip (0 to " +
                           std::to_string(clipLength) + " s)");
    if (!args.pattern.empty() && !args.formula.empty()) throw InvalidInput("give --pattern or --formula, not both");
    const Scene scene = importScene(args.in).scene;
    if (args.mesh < 0 || args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": the scene has " + std::to_string(scene.meshes.size()) +
                         " meshes");
    const MeshPart& mesh = scene.meshes[static_cast<size_t>(args.mesh)];
    const std::vector<Landmark> marks = landmarksFor(args.landmarks, mesh);
    // A region placed at a landmark the landmarks file lacks: the message names both files.
    std::vector<DetailRegion> regions = [&] {
      try {
        return loadDetailRegions(args.region, mesh, marks);
      } catch (const IoError& e) {
        if (args.landmarks.empty() || e.problem().find("landmarks given") == std::string::npos) throw;
        throw IoError(e.path(), e.problem() + " in " + args.landmarks);
      }
    }();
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
    // The maps are made before the morph targets, and every output is checked before any work.
    DetailMaps maps;
    double mapSeconds = 0.0;
    if (!args.normalMap.empty() || !args.displacementMap.empty()) {
      DetailMapOptions mo;
      mo.size = args.mapSize;
      mo.time = mapTime;
      mo.duration = clipLength;
      mo.levels = args.levels;
      mo.flipGreen = args.flipGreen;
      mo.udim = args.udim;
      SubProgress mapProgress(&progress, 0.0, args.out.empty() ? 0.9 : 0.3);
      const auto mapStart = std::chrono::steady_clock::now();
      maps = bakeDetailMaps(mesh, regions, mo, mapProgress.get());
      mapSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - mapStart).count();
      if (maps.patternTexels == 0)
        std::cerr << "mien-cli: note: the patterns cover no texel of the maps at " << mapTime
                  << " s (no UVs under the regions, or the pattern is at rest then)\n";
    }
    nlohmann::json mapReport = nlohmann::json::object();
    const auto writeMaps = [&] {
      if (args.normalMap.empty() && args.displacementMap.empty()) return;
      mapReport = {{"size", maps.size},
                   {"time", mapTime},
                   {"peak_displacement", maps.peak},
                   {"pattern_texels", maps.patternTexels},
                   {"overlapping_texels", maps.overlapTexels},
                   {"normal_convention", args.flipGreen ? "directx" : "opengl"},
                   {"udim", args.udim},
                   {"seconds", mapSeconds}};
      if (!args.normalMap.empty()) {
        writeDetailMap(args.normalMap, maps, DetailMapKind::Normal);
        mapReport["normal_map"] = args.normalMap;
      }
      if (!args.displacementMap.empty()) {
        mapReport["displacement_map"] = args.displacementMap;
        mapReport["displacement_scale"] = writeDetailMap(args.displacementMap, maps, DetailMapKind::Displacement);
      }
      std::cout << "Detail maps of " << args.in << " at " << mapTime << " s: " << maps.size << " x " << maps.size << " texels, "
                << maps.patternTexels << " under the patterns (peak " << maps.peak << ")\n";
    };
    if (args.out.empty()) {
      AtomicWriteGroup outputs;  // the maps and the report together, or none
      writeMaps();
      if (!args.report.empty())
        writeFileAtomic(args.report, nlohmann::json{{"input", args.in}, {"maps", mapReport}}.dump(2) + "\n");
      outputs.commit();
      return kExitOk;
    }
    DetailBakeOptions b;
    b.mesh = args.mesh;
    b.levels = args.levels;
    b.frames = args.frames;
    b.fps = args.fps;
    b.driver = args.driver;
    SubProgress bakeProgress(&progress, maps.size > 0 ? 0.3 : 0.0, 0.85);
    const auto bakeStart = std::chrono::steady_clock::now();
    const DetailBakeResult r = bakeDetail(scene, regions, b, bakeProgress.get());
    const double bakeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bakeStart).count();
    checkpoint(&progress, 0.85, "writing");
    AtomicWriteGroup outputs;  // the scene, the maps and the report together, or none
    writeMaps();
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
        {"maps", mapReport},
        {"warnings", written.warnings},
        {"seconds",
         {{"bake", bakeSeconds}, {"total", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}}}};
    if (!args.report.empty()) writeFileAtomic(args.report, report.dump(2) + "\n");
    outputs.commit();
    std::cout << "Detail on " << args.in << ": " << regions.size() << " regions, " << r.addedVertices
              << " vertices added by subdivision, " << args.frames << " frames baked (peak offset " << r.peakOffset << "); wrote "
              << args.out << "\n";
    for (const auto& n : r.notes) std::cerr << "mien-cli: note: " << n << "\n";
    printWarnings(args.out, written.warnings);
    return kExitOk;
  });
}

}  // namespace mien::cli
