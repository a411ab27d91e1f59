#include "app/cli/detail_command.h"

#include "app/cli/choices.h"
#include "app/cli/cli_support.h"
#include "core/base/stopwatch.h"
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

namespace {

using nlohmann::json;

const Choices<DetailMotion> kMotions = {{"none", DetailMotion::None},   {"up", DetailMotion::Up},
                                        {"down", DetailMotion::Down},   {"left", DetailMotion::Left},
                                        {"right", DetailMotion::Right}, {"radial", DetailMotion::Radial}};

// Every output checked before any work: formats, folders, collisions with the inputs.
void checkDetailOutputs(const DetailArgs& args) {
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
  if (!args.out.empty()) (void)presetExportOptions(args.preset, args.out);  // a preset for another format stops here
}

bool wantsMaps(const DetailArgs& args) { return !args.normalMap.empty() || !args.displacementMap.empty(); }

// The command line's pattern for regions without patterns of their own.
std::optional<DetailPattern> commandPattern(const DetailArgs& args) {
  if (args.pattern.empty() && args.formula.empty()) return std::nullopt;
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
  if (args.motion == DetailMotion::Radial) {
    p.motion.kind = MotionKind::Radial;
  } else if (args.motion != DetailMotion::None) {
    p.motion.kind = MotionKind::Linear;
    p.motion.direction = args.motion == DetailMotion::Up     ? 90.0
                         : args.motion == DetailMotion::Down ? 270.0
                         : args.motion == DetailMotion::Left ? 180.0
                                                             : 0.0;
  }
  (void)PatternFunction(p.kind, p.params, p.formula);  // a bad formula is refused before any work
  return p;
}

// The regions file; a region placed at a landmark the landmarks file lacks names both files.
std::vector<DetailRegion> readRegions(const DetailArgs& args, const MeshPart& mesh) {
  const std::vector<Landmark> marks = landmarksFor(args.landmarks, mesh);
  std::vector<DetailRegion> regions = [&] {
    try {
      return loadDetailRegions(args.region, mesh, marks);
    } catch (const IoError& e) {
      if (args.landmarks.empty() || e.problem().find("landmarks given") == std::string::npos) throw;
      throw IoError(e.path(), e.problem() + " in " + args.landmarks);
    }
  }();
  const std::optional<DetailPattern> given = commandPattern(args);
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
  return regions;
}

// The maps, made before the morph targets; written by `write`, which fills the report's "maps".
struct Maps {
  DetailMaps maps;
  double time = 0.0, seconds = 0.0;
  json report = json::object();
  void write(const DetailArgs& args);
};

Maps bakeMaps(const DetailArgs& args, const MeshPart& mesh, const std::vector<DetailRegion>& regions, double mapTime,
              double clipLength, Progress* progress) {
  Maps m;
  m.time = mapTime;
  if (!wantsMaps(args)) return m;
  DetailMapOptions mo;
  mo.size = args.mapSize;
  mo.time = mapTime;
  mo.duration = clipLength;
  mo.levels = args.levels;
  mo.flipGreen = args.flipGreen;
  mo.udim = args.udim;
  SubProgress mapProgress(progress, 0.0, args.out.empty() ? 0.9 : 0.3);
  const auto mapStart = std::chrono::steady_clock::now();
  m.maps = bakeDetailMaps(mesh, regions, mo, mapProgress.get());
  m.seconds = secondsSince(mapStart);
  if (m.maps.patternTexels == 0)
    std::cerr << "mien-cli: note: the patterns cover no texel of the maps at " << mapTime
              << " s (no UVs under the regions, or the pattern is at rest then)\n";
  return m;
}

void Maps::write(const DetailArgs& args) {
  if (!wantsMaps(args)) return;
  report = {{"size", maps.size},
            {"time", time},
            {"peak_displacement", maps.peak},
            {"pattern_texels", maps.patternTexels},
            {"overlapping_texels", maps.overlapTexels},
            {"normal_convention", args.flipGreen ? "directx" : "opengl"},
            {"udim", args.udim},
            {"seconds", seconds}};
  if (!args.normalMap.empty()) {
    writeDetailMap(args.normalMap, maps, DetailMapKind::Normal);
    report["normal_map"] = args.normalMap;
  }
  if (!args.displacementMap.empty()) {
    report["displacement_map"] = args.displacementMap;
    report["displacement_scale"] = writeDetailMap(args.displacementMap, maps, DetailMapKind::Displacement);
  }
  std::cout << "Detail maps of " << args.in << " at " << time << " s: " << maps.size << " x " << maps.size << " texels, "
            << maps.patternTexels << " under the patterns (peak " << maps.peak << ")\n";
}

json regionsReport(const std::vector<DetailRegion>& regions, const DetailBakeResult& r) {
  json out = json::array();
  for (size_t k = 0; k < regions.size(); ++k) {
    const DetailRegion& d = regions[k];
    json patterns = json::array();
    for (const DetailPattern& p : d.patterns)
      patterns.push_back({{"pattern", patternName(p.kind)},
                          {"formula", p.formula},
                          {"alpha", p.params.alpha},
                          {"beta", p.params.beta},
                          {"gamma", p.params.gamma},
                          {"amplitude", p.amplitude}});
    out.push_back({{"name", d.region.name},
                   {"vertices", d.region.vertices.size()},
                   {"vertices_subdivided", r.regions[k].vertices.size()},
                   {"valid_percent", d.options.validPercent},
                   {"repeats", d.options.repeats},
                   {"seed", d.options.seed},
                   {"patterns", patterns}});
  }
  return out;
}

}  // namespace

CLI::App* addDetailCommand(CLI::App& app, DetailArgs& d) {
  auto* cDetail = app.add_subcommand(
      "detail", "Animated wrinkles, dimples and eye-pouch trembling on regions of a head, baked to morph targets");
  cDetail->add_option("in", d.in, "the head")->required();
  cDetail->add_option("--region", d.region, "the regions (JSON: vertices, or a ball at a point or landmark; optional patterns)")
      ->required();
  cDetail->add_option("--out", d.out, "the result: glb, gltf or fbx (morph targets and a clip)");
  addPresetOption(cDetail, d.preset);
  cDetail->add_option("--normal-map", d.normalMap, "a tangent-space normal map of the patterns at --map-time (png or exr)");
  cDetail->add_option("--displacement-map", d.displacementMap, "a displacement map of the patterns at --map-time (png or exr)");
  cDetail->add_option("--map-size", d.mapSize, "texels per side of the maps")->check(CLI::Range(16, 8192));
  cDetail->add_option("--map-time", d.mapTime, "seconds into the clip for the maps (default its middle)");
  cDetail->add_flag("--flip-green", d.flipGreen, "DirectX normal map (Unreal): green points down the texture");
  cDetail->add_option("--map-udim", d.udim, "the UV tile the maps cover (1001: u and v in 0 to 1)")
      ->check(CLI::Range(1001, 1100));
  cDetail->add_option("--landmarks", d.landmarks, "landmarks of the head, for regions placed at a landmark");
  cDetail->add_option("--pattern", d.pattern,
                      "built-in pattern for regions without their own: forehead, eye-corner, cheek, frown, dimple, eye-pouch");
  cDetail->add_option("--formula", d.formula, "or a formula in x, y, t, alpha, beta, gamma (muparser syntax)");
  cDetail->add_option("--alpha", d.alpha, "the pattern's alpha");
  cDetail->add_option("--beta", d.beta, "the pattern's beta");
  cDetail->add_option("--gamma", d.gamma, "the pattern's gamma");
  cDetail->add_option("--extent", d.extent, "the pattern's units across the region (default per pattern)")
      ->check(CLI::Range(1e-3, 1e3));
  cDetail
      ->add_option("--amplitude", d.amplitude, "peak offset as a fraction of the head's bounding-box diagonal (negative sinks)")
      ->check(CLI::Range(-0.1, 0.1));
  addChoice(cDetail, "--motion", d.motion, kMotions, "how the pattern appears as the expression grows");
  cDetail->add_option("--frames", d.frames, "baked frames (one morph target each)")->check(CLI::Range(1, 10000));
  cDetail->add_option("--fps", d.fps, "frames per second")->check(CLI::Range(0.1, 1000.0));
  cDetail->add_option("--valid-percent", d.validPercent, "share of a region's vertices that move in each period (seed 2.3.2)")
      ->check(CLI::Range(0.1, 100.0));
  cDetail->add_option("--repeats", d.repeats, "r of the systematic sampling")->check(CLI::Range(1, 1000));
  cDetail->add_option("--seed", d.seed, "seed of the valid-vertex sampling");
  cDetail->add_option("--levels", d.levels, "local subdivision levels of the regions")->check(CLI::Range(0, 4));
  cDetail->add_option("--mesh", d.mesh, "which mesh of the scene (default the first)");
  cDetail->add_option("--driver", d.driver,
                      "what drives the intensity: a blend shape's weight in the scene's first clip, or joint:NAME (its turn)");
  cDetail->add_option("--report", d.report, "write a JSON report: regions, patterns, subdivision, frames, offsets, timings");
  return cDetail;
}

int detail(const DetailArgs& args) {
  return guarded([&] {
    const auto start = std::chrono::steady_clock::now();
    ConsoleProgress progress;
    checkDetailOutputs(args);
    const double clipLength = args.frames / args.fps;
    const double mapTime = args.mapTime.value_or(clipLength / 2.0);
    if (wantsMaps(args) && !(mapTime >= 0.0 && mapTime <= clipLength))
      throw InvalidInput("--map-time " + std::to_string(mapTime) + " lies outside the clip (0 to " + std::to_string(clipLength) +
                         " s)");
    if (!args.pattern.empty() && !args.formula.empty()) throw InvalidInput("give --pattern or --formula, not both");
    const Scene scene = importScene(args.in).scene;
    if (args.mesh < 0 || args.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("--mesh " + std::to_string(args.mesh) + ": the scene has " + std::to_string(scene.meshes.size()) +
                         " meshes");
    const MeshPart& mesh = scene.meshes[static_cast<size_t>(args.mesh)];
    const std::vector<DetailRegion> regions = readRegions(args, mesh);
    Maps maps = bakeMaps(args, mesh, regions, mapTime, clipLength, &progress);
    if (args.out.empty()) {
      AtomicWriteGroup outputs;  // the maps and the report together, or none
      maps.write(args);
      if (!args.report.empty()) writeFileAtomic(args.report, json{{"input", args.in}, {"maps", maps.report}}.dump(2) + "\n");
      outputs.commit();
      return kExitOk;
    }
    DetailBakeOptions b;
    b.mesh = args.mesh;
    b.levels = args.levels;
    b.frames = args.frames;
    b.fps = args.fps;
    b.driver = args.driver;
    SubProgress bakeProgress(&progress, maps.maps.size > 0 ? 0.3 : 0.0, 0.85);
    const auto bakeStart = std::chrono::steady_clock::now();
    const DetailBakeResult r = bakeDetail(scene, regions, b, bakeProgress.get());
    const double bakeSeconds = secondsSince(bakeStart);
    checkpoint(&progress, 0.85, "writing");
    AtomicWriteGroup outputs;  // the scene, the maps and the report together, or none
    maps.write(args);
    const ExportResult written = exportScene(r.scene, args.out, presetExportOptions(args.preset, args.out));
    const auto [minValid, maxValid] = std::minmax_element(r.validPerFrame.begin(), r.validPerFrame.end());
    const json report = {{"input", args.in},
                         {"output", args.out},
                         {"mesh", mesh.name},
                         {"regions", regionsReport(regions, r)},
                         {"subdivision", {{"levels", args.levels}, {"added_vertices", r.addedVertices}}},
                         {"frames", args.frames},
                         {"fps", args.fps},
                         {"peak_offset", r.peakOffset},
                         {"computed_vertices_per_frame", {{"min", *minValid}, {"max", *maxValid}}},
                         {"notes", r.notes},
                         {"maps", maps.report},
                         {"warnings", written.warnings},
                         {"seconds", {{"bake", bakeSeconds}, {"total", secondsSince(start)}}}};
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
