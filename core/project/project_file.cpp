#include "core/project/project_file.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/detail_io.h"
#include "core/io/scene_io.h"
#include "core/io/tears_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

namespace mien {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Large embedded meshes are hundreds of megabytes: both directions checkpoint every 12 MiB.
constexpr size_t kBase64Block = size_t{3} << 22;

std::string base64Encode(const std::string& in, Progress* progress, double fraction) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    if (i % kBase64Block == 0) checkpoint(progress, fraction, "saving project");
    const auto b0 = static_cast<unsigned char>(in[i]);
    const auto b1 = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0u;
    const auto b2 = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0u;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < in.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

bool base64Decode(const std::string& in, std::string& out, Progress* progress) {
  std::array<int, 256> map{};
  map.fill(-1);
  for (int i = 0; i < 64; ++i) map[static_cast<unsigned char>(kAlphabet[i])] = i;
  if (in.size() % 4 != 0) return false;
  out.clear();
  out.reserve(in.size() / 4 * 3);
  for (size_t i = 0; i < in.size(); i += 4) {
    if (i % (kBase64Block / 3 * 4) == 0) checkpoint(progress, 0.0, "reading project");
    int v[4];
    for (int k = 0; k < 4; ++k) {
      const char c = in[i + static_cast<size_t>(k)];
      v[k] = c == '=' ? 0 : map[static_cast<unsigned char>(c)];
      if (v[k] < 0 || (c == '=' && i + 4 != in.size())) return false;
    }
    const unsigned n = (static_cast<unsigned>(v[0]) << 18) | (static_cast<unsigned>(v[1]) << 12) |
                       (static_cast<unsigned>(v[2]) << 6) | static_cast<unsigned>(v[3]);
    out += static_cast<char>((n >> 16) & 255);
    if (in[i + 2] != '=') out += static_cast<char>((n >> 8) & 255);
    if (in[i + 3] != '=') out += static_cast<char>(n & 255);
  }
  return true;
}

json landmarksJson(const LandmarkSet& set) {
  json j{{"schema", set.schema}, {"landmarks", json::array()}};
  for (const auto& l : set.landmarks) {
    json e{{"name", l.name}};
    if (l.vertex >= 0)
      e["vertex"] = l.vertex;
    else
      e["position"] = {l.position.x(), l.position.y(), l.position.z()};
    if (set.confidence.size() == set.landmarks.size()) e["confidence"] = set.confidence[j["landmarks"].size()];
    j["landmarks"].push_back(e);
  }
  return j;
}

LandmarkSet landmarksFrom(const json& j, const std::string& path) {
  auto bad = [&](const std::string& why) -> LandmarkSet { throw IoError(path, "damaged project: " + why); };
  if (!j.is_object() || !j.contains("landmarks") || !j["landmarks"].is_array()) return bad("a landmark set is malformed");
  LandmarkSet set;
  if (j.contains("schema")) {
    if (!j["schema"].is_string()) return bad("a landmark set's schema is not a name");
    set.schema = j["schema"].get<std::string>();
  }
  for (const auto& e : j["landmarks"]) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) return bad("a landmark has no name");
    Landmark l;
    l.name = e["name"].get<std::string>();
    if (e.contains("vertex")) {
      if (!e["vertex"].is_number_integer() || e["vertex"].get<long long>() < 0 ||
          e["vertex"].get<long long>() > std::numeric_limits<int>::max())
        return bad("landmark '" + l.name + "' has a bad vertex id");
      l.vertex = e["vertex"].get<int>();
    } else if (e.contains("position") && e["position"].is_array() && e["position"].size() == 3) {
      for (int k = 0; k < 3; ++k) {
        if (!e["position"][static_cast<size_t>(k)].is_number()) return bad("landmark '" + l.name + "' has a bad position");
        l.position[k] = e["position"][static_cast<size_t>(k)].get<double>();
      }
      if (!l.position.allFinite()) return bad("landmark '" + l.name + "' has a position that is not finite");
    } else {
      return bad("landmark '" + l.name + "' has neither vertex nor position");
    }
    if (e.contains("confidence")) {  // automatic landmarks (0-1); one without is certain
      if (!e["confidence"].is_number() || !(e["confidence"].get<double>() >= 0.0 && e["confidence"].get<double>() <= 1.0))
        return bad("landmark '" + l.name + "' has a confidence that is not from 0 to 1");
      set.confidence.resize(set.landmarks.size(), 1.0);
      set.confidence.push_back(e["confidence"].get<double>());
    }
    set.landmarks.push_back(l);
  }
  if (!set.confidence.empty()) set.confidence.resize(set.landmarks.size(), 1.0);
  return set;
}

std::string storedPath(const std::string& meshPath, const fs::path& projectDir) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(meshPath), ec);
  const fs::path dir = fs::weakly_canonical(fs::absolute(projectDir), ec);
  const fs::path rel = abs.lexically_relative(dir);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return abs.generic_string();
}

// The stages' state: detail regions, tears and the rig's head (version 1 kept them as text among
// the options, "detail.regions", "tears.list" and "rig.source"), and the other options.
void readStageState(const json& j, const std::string& path, Project& p) {
  if (j.contains("options")) {
    if (!j["options"].is_object()) throw IoError(path, "damaged project: \"options\" is not an object");
    for (const auto& [k, v] : j["options"].items()) {
      if (!v.is_string()) throw IoError(path, "damaged project: option '" + k + "' is not a string");
      p.options[k] = v.get<std::string>();
    }
  }
  auto text = [&](const char* key, const char* legacy) -> std::optional<std::string> {
    std::optional<std::string> out;
    if (const auto it = p.options.find(legacy); it != p.options.end()) {
      out = it->second;
      p.options.erase(it);
    }
    if (j.contains(key)) out = j[key].dump();
    return out;
  };
  // Kept by their vertices, read without the mesh: the panels show them only on a head they fit.
  constexpr int kAnyVertex = std::numeric_limits<int>::max();
  if (const auto regions = text("detail_regions", "detail.regions")) {
    try {
      p.detailRegions = std::make_shared<const std::vector<DetailRegion>>(
          parseDetailRegions(*regions, "the project's detail regions", kAnyVertex));
    } catch (const IoError& e) {
      throw IoError(path, std::string("damaged project: ") + e.what());
    }
  }
  if (const auto tears = text("tears", "tears.list")) {
    try {
      p.tears = std::make_shared<const std::vector<TearSpec>>(parseTearSpecs(*tears, "the project's tears", kAnyVertex));
    } catch (const IoError& e) {
      throw IoError(path, std::string("damaged project: ") + e.what());
    }
  }
  if (const auto it = p.options.find("rig.source"); it != p.options.end()) {
    p.rigSource = it->second;
    p.options.erase(it);
  }
  if (j.contains("rig_source")) {
    if (!j["rig_source"].is_string()) throw IoError(path, "damaged project: \"rig_source\" is not a role");
    p.rigSource = j["rig_source"].get<std::string>();
  }
}

// One entry of "meshes": a referenced file, read, or an embedded GLB, decoded.
SourceMesh readMesh(const json& e, const std::string& path, const fs::path& dir, SubProgress& sub) {
  if (!e.is_object() || !e.contains("role") || !e["role"].is_string()) throw IoError(path, "damaged project: a mesh has no role");
  SourceMesh m;
  m.role = e["role"].get<std::string>();
  if (e.contains("path")) {
    if (!e["path"].is_string()) throw IoError(path, "damaged project: mesh '" + m.role + "' has a bad path");
    const fs::path stored(e["path"].get<std::string>());
    m.path = (stored.is_absolute() ? stored : dir / stored).lexically_normal().string();
  }
  if (e.contains("embedded")) {
    std::string bytes;
    if (e["embedded"] != "glb" || !e.contains("data") || !e["data"].is_string() ||
        !base64Decode(e["data"].get_ref<const std::string&>(), bytes, sub.get()))
      throw IoError(path, "damaged project: embedded mesh '" + m.role + "' is malformed");
    sub.report(0.05, "reading project");
    m.embedded = true;
    m.scene = std::make_shared<const Scene>(decodeScene(bytes, "glb", path + " (embedded " + m.role + ")", {}, sub.get()).scene);
  } else if (!m.path.empty()) {
    try {
      m.scene = std::make_shared<const Scene>(importScene(m.path, {}, sub.get()).scene);
    } catch (const IoError& err) {
      throw IoError(path, "referenced mesh '" + m.role + "' cannot be read: " + err.what());
    }
  } else {
    throw IoError(path, "damaged project: mesh '" + m.role + "' is neither referenced nor embedded");
  }
  return m;
}

}  // namespace

void saveProject(const std::string& path, const Project& project, Progress* progress) {
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  json j{{"format", "mien-project"},   {"version", kProjectFormatVersion},
         {"meshes", json::array()},    {"landmarks", json::object()},
         {"options", project.options}, {"fit_mask", {{"exclude", project.maskExclude}, {"include", project.maskInclude}}}};
  // Each mesh's share of the progress: 0 .. 0.8; the text and its write: the rest.
  const double share = 0.8 / static_cast<double>(std::max<size_t>(project.meshes.size(), 1));
  for (size_t i = 0; i < project.meshes.size(); ++i) {
    checkpoint(progress, share * static_cast<double>(i), "saving project");
    const SourceMesh& m = project.meshes[i];
    json e{{"role", m.role}};
    if (!m.path.empty()) e["path"] = storedPath(m.path, dir);
    if (m.embedded) {
      if (!m.scene) throw InvalidInput("project: embedded mesh '" + m.role + "' has no content");
      ExportResult ignored;
      e["embedded"] = "glb";
      SubProgress encoding(progress, share * static_cast<double>(i), share * (static_cast<double>(i) + 0.8));
      const std::string glb = encodeScene(*m.scene, "glb", ignored, {}, encoding.get());
      checkpoint(progress, share * (static_cast<double>(i) + 0.8), "saving project");
      e["data"] = base64Encode(glb, progress, share * (static_cast<double>(i) + 0.8));
    } else if (m.path.empty()) {
      throw InvalidInput("project: mesh '" + m.role + "' is neither referenced nor embedded");
    }
    j["meshes"].push_back(std::move(e));
  }
  for (const auto& [role, set] : project.landmarks) j["landmarks"][role] = landmarksJson(set);
  if (project.detailRegions) j["detail_regions"] = json::parse(detailRegionsJson(*project.detailRegions));
  if (project.tears) j["tears"] = json::parse(tearSpecsJson(*project.tears));
  if (!project.rigSource.empty()) j["rig_source"] = project.rigSource;
  if (!project.fitPins.empty()) {
    json pins = json::array();
    for (const FitPin& pin : project.fitPins) {
      if (!pin.position.allFinite())
        throw InvalidInput("project: the pin of vertex " + std::to_string(pin.vertex) + " is not finite");
      pins.push_back({{"vertex", pin.vertex}, {"position", {pin.position.x(), pin.position.y(), pin.position.z()}}});
    }
    j["fit_pins"] = pins;
  }
  checkpoint(progress, 0.85, "saving project");
  // One call of the JSON library (a second or more with large embedded meshes): cancellable.
  auto doc = std::make_shared<const json>(std::move(j));
  const std::string text = runCancellable(progress, 0.85, "saving project", [doc] { return doc->dump(1) + "\n"; });
  SubProgress writing(progress, 0.9, 1.0);
  writeFileAtomic(path, text, writing.get());
  if (progress) progress->report(1.0, "saved");  // written: a cancel now is too late to undo it
}

Project loadProject(const std::string& path, Progress* progress) {
  checkpoint(progress, 0.0, "reading project");
  std::string text = readFile(path, std::size_t{4} << 30, progress);
  checkpoint(progress, 0.01, "reading project");
  json j;
  try {
    // One call of the JSON library (seconds for a project with large embedded meshes): cancellable.
    auto shared = std::make_shared<const std::string>(std::move(text));
    j = runCancellable(progress, 0.01, "reading project", [shared] { return json::parse(*shared); });
  } catch (const json::exception&) {
    throw IoError(path, "damaged project: not valid JSON");
  }
  checkpoint(progress, 0.05, "reading project");
  // Members are checked for their type before they are read: the JSON library throws its own
  // exception for a "format" that is a number, and a damaged file gets a message, not a crash.
  if (!j.is_object() || !j.contains("format") || j["format"] != "mien-project") throw IoError(path, "not a Mien project file");
  if (!j.contains("version") || !j["version"].is_number_integer()) throw IoError(path, "damaged project: no format version");
  const int version = j["version"].get<int>();
  if (version > kProjectFormatVersion)
    throw IoError(path, "project format version " + std::to_string(version) + " is newer than this Mien reads (" +
                            std::to_string(kProjectFormatVersion) + "); open it with a newer Mien");
  if (version < 1) throw IoError(path, "damaged project: format version " + std::to_string(version));
  const fs::path dir = fs::path(path).parent_path();
  Project p;
  // A reference, not a copy: the list holds the embedded meshes' text (hundreds of megabytes).
  const json none = json::array();
  const auto found = j.find("meshes");
  const json& meshes = found != j.end() ? *found : none;
  if (!meshes.is_array()) throw IoError(path, "damaged project: \"meshes\" is not a list");
  for (size_t i = 0; i < meshes.size(); ++i) {
    SubProgress sub(progress, 0.05 + 0.9 * static_cast<double>(i) / static_cast<double>(meshes.size()),
                    0.05 + 0.9 * static_cast<double>(i + 1) / static_cast<double>(meshes.size()));
    p.meshes.push_back(readMesh(meshes[i], path, dir, sub));
  }
  if (j.contains("landmarks")) {
    if (!j["landmarks"].is_object()) throw IoError(path, "damaged project: \"landmarks\" is not an object");
    for (const auto& [role, set] : j["landmarks"].items()) p.landmarks[role] = landmarksFrom(set, path);
  }
  readStageState(j, path, p);
  if (j.contains("fit_mask")) {
    const json& m = j["fit_mask"];
    auto ids = [&](const char* key, std::vector<int>& out) {
      if (!m.contains(key)) return;
      if (!m[key].is_array()) throw IoError(path, std::string("damaged project: \"fit_mask.") + key + "\" is not a list");
      for (const auto& v : m[key]) {
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 2'000'000'000)
          throw IoError(path, std::string("damaged project: \"fit_mask.") + key + "\" holds something that is not a vertex id");
        out.push_back(v.get<int>());
      }
    };
    if (!m.is_object()) throw IoError(path, "damaged project: \"fit_mask\" is not an object");
    ids("exclude", p.maskExclude);
    ids("include", p.maskInclude);
  }
  if (j.contains("fit_pins")) {
    const json& pins = j["fit_pins"];
    if (!pins.is_array()) throw IoError(path, "damaged project: \"fit_pins\" is not a list");
    for (const json& e : pins) {
      const bool vertexOk = e.is_object() && e.contains("vertex") && e["vertex"].is_number_integer() &&
                            e["vertex"].get<long long>() >= 0 && e["vertex"].get<long long>() <= 2'000'000'000;
      const bool positionOk =
          e.is_object() && e.contains("position") && e["position"].is_array() && e["position"].size() == 3 &&
          std::all_of(e["position"].begin(), e["position"].end(), [](const json& c) { return c.is_number(); });
      if (!vertexOk || !positionOk)
        throw IoError(path, "damaged project: a \"fit_pins\" entry needs a vertex id and a position [x, y, z]");
      FitPin pin;
      pin.vertex = e["vertex"].get<int>();
      pin.position = Vec3(e["position"][0].get<double>(), e["position"][1].get<double>(), e["position"][2].get<double>());
      if (!pin.position.allFinite()) throw IoError(path, "damaged project: a \"fit_pins\" position is not finite");
      p.fitPins.push_back(pin);
    }
  }
  checkpoint(progress, 1.0, "project read");
  return p;
}

}  // namespace mien
