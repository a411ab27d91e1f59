#include "core/io/scene_info.h"

#include <nlohmann/json.hpp>

#include <sstream>

namespace mien {

namespace {

nlohmann::json describe(const std::string& file, const ImportResult& r, const CleanupOptions& cleanup) {
  using nlohmann::json;
  json j;
  j["file"] = file;
  j["format"] = r.format;
  j["meshes"] = json::array();
  j["problems"] = json::array();
  for (const auto& m : r.scene.meshes) {
    json mj;
    mj["name"] = m.name;
    mj["vertices"] = m.vertexCount();
    mj["faces"] = m.faces.size();
    int polygons = 0, triangles = 0;
    for (int f = 0; f < m.faces.size(); ++f) {
      polygons += m.faces.faceSize(f) > 3;
      triangles += m.faces.faceSize(f) - 2;
    }
    mj["polygons"] = polygons;
    mj["triangles"] = triangles;
    mj["corners"] = m.faces.corners();
    mj["uvs"] = m.cornerUVs.rows() > 0;
    mj["skinned"] = !m.skin.empty();
    // Per joint, the sum of its normalised weights over the vertices: what a DCC tool shows as the
    // vertex group's total, and a quick check that a round trip kept the skinning.
    mj["weightSums"] = json::object();
    if (!m.skin.empty()) {
      std::vector<double> sums(r.scene.skeleton.joints.size(), 0.0);
      for (int v = 0; v < m.vertexCount(); ++v) {
        double total = 0;
        for (int k = m.skin.offsets[static_cast<size_t>(v)]; k < m.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
          total += m.skin.weights[static_cast<size_t>(k)];
        if (!(total > 0)) continue;
        for (int k = m.skin.offsets[static_cast<size_t>(v)]; k < m.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
          sums[static_cast<size_t>(m.skin.joints[static_cast<size_t>(k)])] += m.skin.weights[static_cast<size_t>(k)] / total;
      }
      for (size_t b = 0; b < sums.size(); ++b)
        if (sums[b] > 0) mj["weightSums"][r.scene.skeleton.joints[b].name] = sums[b];
    }
    mj["morphTargets"] = json::array();
    for (const auto& t : m.morphTargets) mj["morphTargets"].push_back(t.name);
    mj["problems"] = inspectMesh(m.positions, m.faces, cleanup).problems();
    for (const auto& p : mj["problems"]) j["problems"].push_back(m.name + ": " + p.get<std::string>());
    j["meshes"].push_back(mj);
  }
  j["bones"] = json::array();
  for (const auto& b : r.scene.skeleton.joints) j["bones"].push_back(b.name);
  j["animations"] = json::array();
  for (const auto& a : r.scene.animations)
    j["animations"].push_back({{"name", a.name}, {"duration", a.duration()}, {"channels", a.channelCount()}});
  const Box3 b = r.scene.bounds();
  j["bounds"] = {
      {"min", {b.min.x(), b.min.y(), b.min.z()}}, {"max", {b.max.x(), b.max.y(), b.max.z()}}, {"diagonal", b.diagonal()}};
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace

std::string sceneInfoJson(const std::string& file, const ImportResult& imported, const CleanupOptions& cleanup) {
  return describe(file, imported, cleanup).dump(2);
}

std::string sceneInfoText(const std::string& file, const ImportResult& imported, const CleanupOptions& cleanup) {
  const auto j = describe(file, imported, cleanup);
  std::ostringstream out;
  out << file << " (" << imported.format << ")\n";
  for (const auto& m : j["meshes"]) {
    out << "  mesh " << m["name"].get<std::string>() << ": " << m["vertices"] << " vertices, " << m["faces"] << " faces ("
        << m["polygons"] << " polygons), " << m["morphTargets"].size() << " morph targets"
        << (m["skinned"].get<bool>() ? ", skinned" : "") << "\n";
    if (!m["morphTargets"].empty()) {
      out << "    morph targets:";
      for (const auto& t : m["morphTargets"]) out << " " << t.get<std::string>();
      out << "\n";
    }
  }
  out << "  bones: " << j["bones"].size() << "\n";
  for (const auto& a : j["animations"])
    out << "  animation " << a["name"].get<std::string>() << ": " << a["duration"].get<double>() << " s, " << a["channels"]
        << " channels\n";
  const auto& b = j["bounds"];
  out << "  bounds: [" << b["min"][0] << ", " << b["min"][1] << ", " << b["min"][2] << "] to [" << b["max"][0] << ", "
      << b["max"][1] << ", " << b["max"][2] << "], diagonal " << b["diagonal"] << "\n";
  for (const auto& p : j["problems"]) out << "  problem: " << p.get<std::string>() << "\n";
  for (const auto& w : j["warnings"]) out << "  warning: " << w.get<std::string>() << "\n";
  return out.str();
}

}  // namespace mien
