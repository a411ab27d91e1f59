#include "app/cli/commands.h"

#include "app/cli/animate_command.h"
#include "app/cli/cli_support.h"
#include "app/cli/detail_command.h"
#include "app/cli/rig_command.h"
#include "app/cli/tears_command.h"
#include "app/cli/transfer_command.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/landmarks_io.h"
#include "core/io/performance_io.h"
#include "core/io/scene_info.h"
#include "core/io/scene_io.h"
#include "core/project/project_file.h"

#include <nlohmann/json.hpp>
#include "core/sample/sample_head.h"
#include "core/sample/sample_performance.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>

namespace mien::cli {

namespace {

SampleHeadOptions sampleOptions(SampleTessellation tess, int vertices) {
  SampleHeadOptions o;
  o.tessellation = tess;
  o.vertices = vertices;
  if (tess == SampleTessellation::Target) o.identity = sampleTargetIdentity();  // a different character
  return o;
}

}  // namespace

namespace {

// A project's summary: its meshes by role (with what each holds), landmark sets, options, fit edits,
// detail regions and tears.
std::string projectInfo(const std::string& file, const Project& p, bool asJson) {
  nlohmann::json j{{"file", file}, {"format", "mien-project"}, {"meshes", nlohmann::json::array()}};
  for (const SourceMesh& m : p.meshes) {
    nlohmann::json e{{"role", m.role}, {"embedded", m.embedded}};
    if (!m.path.empty()) e["path"] = m.path;
    if (m.scene) {
      e["meshes"] = m.scene->meshes.size();
      e["vertices"] = m.scene->totalVertices();
      size_t shapes = 0;
      for (const MeshPart& part : m.scene->meshes) shapes += part.morphTargets.size();
      e["morphTargets"] = shapes;
      e["bones"] = m.scene->skeleton.joints.size();
    }
    j["meshes"].push_back(e);
  }
  j["landmarks"] = nlohmann::json::object();
  for (const auto& [role, set] : p.landmarks) j["landmarks"][role] = set.landmarks.size();
  j["options"] = p.options;
  j["fitPins"] = p.fitPins.size();
  j["maskEdits"] = p.maskExclude.size() + p.maskInclude.size();
  j["detailRegions"] = p.detailRegions ? p.detailRegions->size() : 0;
  j["tears"] = p.tears ? p.tears->size() : 0;
  if (!p.rigSource.empty()) j["rigSource"] = p.rigSource;
  if (asJson) return j.dump(1) + "\n";
  std::ostringstream out;
  out << file << " (Mien project)\n";
  for (const auto& e : j["meshes"])
    out << "  " << e["role"].get<std::string>() << ": " << (e["embedded"].get<bool>() ? "embedded" : e.value("path", "")) << ", "
        << e.value("vertices", 0) << " vertices, " << e.value("morphTargets", 0) << " morph targets, " << e.value("bones", 0)
        << " bones\n";
  for (const auto& [role, n] : j["landmarks"].items()) out << "  landmarks on " << role << ": " << n.get<size_t>() << "\n";
  out << "  options: " << p.options.size() << ", fit pins: " << p.fitPins.size()
      << ", mask edits: " << j["maskEdits"].get<size_t>() << ", detail regions: " << j["detailRegions"].get<size_t>()
      << ", tears: " << j["tears"].get<size_t>() << "\n";
  return out.str();
}

}  // namespace

int info(const std::string& file, bool json) {
  return guarded([&] {
    if (fileExtension(file) == "mien") {
      std::cout << projectInfo(file, loadProject(file), json);
      return kExitOk;
    }
    ConsoleProgress progress;
    const ImportResult r = importScene(file, {}, &progress);
    std::cout << (json ? sceneInfoJson(file, r) + "\n" : sceneInfoText(file, r));
    return kExitOk;
  });
}

int convert(const std::string& in, const std::string& out, const PresetChoice& preset) {
  return guarded([&] {
    checkOutputs({{"OUT", out}}, {{"IN", in}});
    const ExportOptions eo = presetExportOptions(preset, out);
    ConsoleProgress progress;
    SubProgress read(&progress, 0.0, 0.5);
    const ImportResult r = importScene(in, {}, read.get());
    printWarnings(in, r.warnings);
    SubProgress write(&progress, 0.5, 1.0);
    const ExportResult w = exportScene(r.scene, out, eo, write.get());
    printWarnings(out, w.warnings);
    return kExitOk;
  });
}

int sample(const SampleArgs& args) {
  return guarded([&] {
    const SampleTessellation tess = args.variant;
    SampleHeadOptions options = sampleOptions(tess, args.vertices);
    options.identity = parseSampleIdentity(args.identity, options.identity);
    if (args.bare) options.eyeballs = options.expressions = options.rig = false;
    checkOutputs({{"--out", args.out}, {"--landmarks", args.landmarks}});  // both files or neither
    const ExportOptions eo = presetExportOptions(args.preset, args.out);
    const SampleHead head = makeSampleHead(options);
    ConsoleProgress progress;
    AtomicWriteGroup outputs;  // the head and its landmarks together, or neither
    const ExportResult written = exportScene(head.scene, args.out, eo, &progress);
    if (!args.landmarks.empty()) saveLandmarks(args.landmarks, {"mien-face-25", head.landmarks});
    outputs.commit();
    printWarnings(args.out, written.warnings);
    return kExitOk;
  });
}

namespace {

namespace fs = std::filesystem;

// The sample template and target as GLB, FBX and OBJ, with their landmarks and summaries.
void demoHeads(const std::string& outDir, int vertices, Progress* progress, std::vector<std::string>& written) {
  const std::pair<const char*, SampleTessellation> variants[] = {{"template", SampleTessellation::Template},
                                                                 {"target", SampleTessellation::Target}};
  for (size_t i = 0; i < 2; ++i) {
    SubProgress sub(progress, i * 0.5, (i + 1) * 0.5);
    const auto& [name, tess] = variants[i];
    const SampleHead head = makeSampleHead(sampleOptions(tess, vertices));
    const std::string base = (fs::path(outDir) / (std::string("sample_") + name)).string();
    exportScene(head.scene, base + ".glb", {}, sub.get());
    written.push_back(base + ".glb");
    exportScene(head.scene, base + ".fbx");
    written.push_back(base + ".fbx");
    exportScene(head.scene, base + ".obj");
    written.push_back(base + ".obj");
    saveLandmarks(base + "_landmarks.json", {"mien-face-25", head.landmarks});
    written.push_back(base + "_landmarks.json");
    // The report describes the scene as generated, so checks of the exported files compare with it.
    ImportResult generated;
    generated.scene = head.scene;
    generated.format = "sample";
    writeFileAtomic(base + "_info.json", sceneInfoJson(std::string("sample ") + name, generated) + "\n");
    written.push_back(base + "_info.json");
  }
}

// The main job: the template's expressions onto the target (its OBJ: a bare head, as a scan would be).
TransferArgs demoTransferArgs(const std::string& outDir) {
  TransferArgs t;
  const std::string dir = fs::path(outDir).string();
  t.templatePath = (fs::path(dir) / "sample_template.glb").string();
  t.expressionsFrom = t.templatePath;
  t.targetPath = (fs::path(dir) / "sample_target.obj").string();
  t.templateLandmarks = (fs::path(dir) / "sample_template_landmarks.json").string();
  t.targetLandmarks = (fs::path(dir) / "sample_target_landmarks.json").string();
  t.out = (fs::path(dir) / "sample_target_transferred.glb").string();
  t.report = (fs::path(dir) / "sample_target_transferred_report.json").string();
  return t;
}

// The sample head rigged automatically, with its clips (chew, blink, head turn) and bone poses
// fitted to its six expressions (clip "shapes"), as GLB and FBX.
int demoRig(const std::string& dir, const TransferArgs& t, std::vector<std::string>& written) {
  for (const char* ext : {".glb", ".fbx"}) {
    RigArgs rigging;
    rigging.in = (fs::path(dir) / "sample_template.glb").string();
    rigging.fitShapes = true;
    rigging.landmarks = t.templateLandmarks;
    rigging.out = (fs::path(dir) / (std::string("sample_rig") + ext)).string();
    if (std::string(ext) == ".glb") rigging.report = (fs::path(dir) / "sample_rig_report.json").string();
    if (std::string(ext) == ".fbx") rigging.info = (fs::path(dir) / "sample_rig_info.json").string();
    if (const int code = rig(rigging); code != kExitOk) return code;
    written.push_back(rigging.out);
    if (!rigging.report.empty()) written.push_back(rigging.report);
    if (!rigging.info.empty()) written.push_back(rigging.info);
  }
  return kExitOk;
}

// A written GLB again as `base`.fbx, with the summary (`base`_info.json) the checks of the FBX compare with.
void alsoAsFbx(const std::string& glb, const std::string& dir, const std::string& base, std::vector<std::string>& written) {
  const ImportResult baked = importScene(glb);
  const std::string fbx = (fs::path(dir) / (base + ".fbx")).string();
  exportScene(baked.scene, fbx);
  written.push_back(fbx);
  const std::string info = (fs::path(dir) / (base + "_info.json")).string();
  writeFileAtomic(info, sceneInfoJson(glb, baked) + "\n");
  written.push_back(info);
}

// Detail patterns on the template (seed ch. 2): forehead wrinkles sweeping up, a frown between the
// brows and dimples beside the mouth corners, from a region file placed by the landmarks (sizes
// relative to the head, so it works at any --vertices).
int demoDetail(const std::string& dir, const TransferArgs& t, std::vector<std::string>& written) {
  const Scene tmpl = importScene(t.templatePath).scene;
  const double size = tmpl.bounds().diagonal();
  const nlohmann::json regions = {
      {"regions",
       {{{"name", "forehead"},
         {"landmark", "nose_bridge"},
         {"offset", {0.0, 0.14 * size, 0.0}},
         {"radius", 0.11 * size},
         {"layer", {{"offset", {0.0, -0.9}}}},  // the rings' centre below the forehead: folds across the brow
         {"patterns", {{{"pattern", "forehead"}, {"amplitude", 0.0025}, {"motion", "linear"}, {"direction", 90}}}}},
        {{"name", "frown"},
         {"landmark", "nose_bridge"},
         {"offset", {0.0, 0.045 * size, 0.0}},
         {"radius", 0.04 * size},
         {"patterns", {{{"pattern", "frown"}, {"beta", 0.02}, {"amplitude", -0.002}}}}},
        {{"name", "dimple_L"},
         {"landmark", "mouth_corner_L"},
         {"offset", {0.035 * size, 0.0, 0.0}},
         {"radius", 0.035 * size},
         {"patterns", {{{"pattern", "dimple"}, {"amplitude", 0.002}}}}},
        {{"name", "dimple_R"},
         {"landmark", "mouth_corner_R"},
         {"offset", {-0.035 * size, 0.0, 0.0}},
         {"radius", 0.035 * size},
         {"patterns", {{{"pattern", "dimple"}, {"amplitude", 0.002}}}}}}}};
  DetailArgs dt;
  dt.in = t.templatePath;
  dt.landmarks = t.templateLandmarks;
  dt.region = (fs::path(dir) / "sample_detail_regions.json").string();
  writeFileAtomic(dt.region, regions.dump(2) + "\n");
  written.push_back(dt.region);
  dt.out = (fs::path(dir) / "sample_detail.glb").string();
  dt.report = (fs::path(dir) / "sample_detail_report.json").string();
  // And the patterns at the clip's middle as an engine's wrinkle map.
  dt.normalMap = (fs::path(dir) / "sample_detail_normal.png").string();
  dt.mapSize = 1024;
  if (const int code = detail(dt); code != kExitOk) return code;
  written.push_back(dt.out);
  written.push_back(dt.normalMap);
  written.push_back(dt.report);
  // As FBX too, with the summary its checks compare against.
  alsoAsFbx(dt.out, dir, "sample_detail", written);
  return kExitOk;
}

// A dripping and a shedding tear from the template's left eye, on the skin as its clip 'demo' moves
// it (the tears join that clip).
int demoTears(const std::string& dir, const TransferArgs& t, std::vector<std::string>& written) {
  TearsArgs tr;
  tr.follow = "demo";
  tr.in = t.templatePath;
  tr.landmarks = t.templateLandmarks;
  tr.out = (fs::path(dir) / "sample_tears.glb").string();
  tr.report = (fs::path(dir) / "sample_tears_report.json").string();
  if (const int code = tears(tr); code != kExitOk) return code;
  written.push_back(tr.out);
  written.push_back(tr.report);
  alsoAsFbx(tr.out, dir, "sample_tears", written);
  return kExitOk;
}

// The transferred target driven by a short built-in performance (its CSV written beside it, in the
// layout captures use), as GLB and FBX.
int demoPerformance(const std::string& dir, const TransferArgs& t, std::vector<std::string>& written) {
  AnimateArgs an;
  an.in = t.out;
  an.weights = (fs::path(dir) / "sample_performance.csv").string();
  writeFileAtomic(an.weights, performanceCsv(samplePerformance()));
  written.push_back(an.weights);
  for (const char* ext : {".glb", ".fbx"}) {
    an.out = (fs::path(dir) / (std::string("sample_target_performance") + ext)).string();
    an.report = std::string(ext) == ".glb" ? (fs::path(dir) / "sample_target_performance_report.json").string() : "";
    if (const int code = animate(an); code != kExitOk) return code;
    written.push_back(an.out);
    if (!an.report.empty()) written.push_back(an.report);
  }
  const std::string info = (fs::path(dir) / "sample_target_performance_info.json").string();
  const std::string glb = (fs::path(dir) / "sample_target_performance.glb").string();
  writeFileAtomic(info, sceneInfoJson(glb, importScene(glb)) + "\n");
  written.push_back(info);
  return kExitOk;
}

}  // namespace

int demo(const std::string& outDir, int vertices) {
  return guarded([&] {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir)) throw IoError(outDir, "cannot create the output folder");
    ConsoleProgress progress;
    std::vector<std::string> written;
    demoHeads(outDir, vertices, &progress, written);
    const std::string dir = fs::path(outDir).string();
    const TransferArgs t = demoTransferArgs(dir);
    if (const int code = transfer(t); code != kExitOk) return code;
    written.push_back(t.out);
    if (const int code = demoRig(dir, t, written); code != kExitOk) return code;
    if (const int code = demoDetail(dir, t, written); code != kExitOk) return code;
    if (const int code = demoTears(dir, t, written); code != kExitOk) return code;
    // The same result as FBX, for Maya, Unreal and Unity.
    const std::string fbx = (fs::path(dir) / "sample_target_transferred.fbx").string();
    exportScene(importScene(t.out).scene, fbx);
    written.push_back(fbx);
    written.push_back(t.report);
    if (const int code = demoPerformance(dir, t, written); code != kExitOk) return code;
    std::cout << "Mien demo: wrote " << written.size() << " files to " << fs::absolute(outDir).string() << "\n";
    for (const auto& w : written) std::cout << "  " << w << "\n";
    return kExitOk;
  });
}

}  // namespace mien::cli
