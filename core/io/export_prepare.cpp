// What export does to a scene for its client before a writer sees it: names engines take as they
// are, Mien's triangles for formats that keep polygons, skin influences cut to a count, shape
// normals, and the morph target limit's warning. docs/formats.md, "Presets".
#include "core/io/formats.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace mien::detail {

namespace {

// ASCII letters, digits, '_' and '-'; anything else becomes '_' (three.js, Godot and Unreal strip or
// replace the rest, each its own way).
std::string engineName(const std::string& name, const char* fallback) {
  std::string out;
  for (const unsigned char c : name) out += std::isalnum(c) || c == '_' || c == '-' ? static_cast<char>(c) : '_';
  return out.empty() ? fallback : out;
}

// `name`, or `name` + `suffix` (+ a number) when `taken` has it already.
std::string uniqueName(const std::string& name, const std::string& suffix, std::set<std::string>& taken) {
  if (taken.insert(name).second) return name;
  for (int k = 1;; ++k) {
    std::string candidate = name + suffix + (k == 1 ? "" : std::to_string(k));
    if (taken.insert(candidate).second) return candidate;
  }
}

class Renamer {
 public:
  std::string operator()(const std::string& name, const char* fallback, const std::string& suffix, std::set<std::string>& taken) {
    std::string out = uniqueName(engineName(name, fallback), suffix, taken);
    if (out != name) changes.push_back("'" + name + "' -> '" + out + "'");
    return out;
  }
  std::vector<std::string> changes;
};

}  // namespace

void useEngineNames(Scene& scene, std::vector<std::string>& warnings) {
  Renamer rename;
  std::set<std::string> nodes{"skeleton", "skin"};  // the glTF writer's own nodes
  for (Joint& j : scene.skeleton.joints) j.name = rename(j.name, "joint", "_", nodes);
  for (MeshPart& m : scene.meshes) {
    m.name = rename(m.name, "mesh", "_mesh", nodes);
    std::set<std::string> shapes;
    std::map<std::string, std::string> renamed;
    for (MorphTarget& t : m.morphTargets) {
      const std::string before = t.name;
      t.name = rename(t.name, "shape", "_", shapes);
      renamed.emplace(before, t.name);
    }
    const auto follow = [&renamed](std::string& name) {
      if (const auto it = renamed.find(name); it != renamed.end()) name = it->second;
    };
    for (MorphCombination& c : m.combinations) {
      follow(c.target);
      for (std::string& d : c.drivers) follow(d);
    }
  }
  std::set<std::string> clips;
  for (Animation& a : scene.animations) a.name = rename(a.name, "clip", "_", clips);
  if (rename.changes.empty()) return;
  std::string list;
  for (size_t i = 0; i < std::min<size_t>(rename.changes.size(), 4); ++i) list += (i ? ", " : "") + rename.changes[i];
  if (rename.changes.size() > 4) list += " and " + std::to_string(rename.changes.size() - 4) + " more";
  warnings.push_back("renamed for engines (ASCII letters, digits, _ and -; no mesh named like a bone): " + list);
}

void triangulateScene(Scene& scene) {
  for (MeshPart& m : scene.meshes) {
    if (m.faces.corners() == 3 * m.faces.size()) continue;
    MatrixX3i corner;
    const MatrixX3i tris = m.faces.triangulate(nullptr, &corner);
    PolygonList faces;
    faces.reserve(static_cast<int>(tris.rows()), static_cast<int>(3 * tris.rows()));
    for (Eigen::Index t = 0; t < tris.rows(); ++t) faces.add({tris(t, 0), tris(t, 1), tris(t, 2)});
    const auto remap = [&corner](const auto& perCorner) {
      std::decay_t<decltype(perCorner)> out(3 * corner.rows(), perCorner.cols());
      for (Eigen::Index t = 0; t < corner.rows(); ++t)
        for (int k = 0; k < 3; ++k) out.row(3 * t + k) = perCorner.row(corner(t, k));
      return out;
    };
    if (m.cornerUVs.rows() == m.faces.corners()) m.cornerUVs = remap(m.cornerUVs);
    if (m.cornerNormals.rows() == m.faces.corners()) m.cornerNormals = remap(m.cornerNormals);
    m.faces = std::move(faces);
  }
}

void warnMorphLimit(const Scene& scene, int maxMorphTargets, std::vector<std::string>& warnings) {
  if (maxMorphTargets <= 0) return;
  for (const MeshPart& m : scene.meshes)
    if (static_cast<int>(m.morphTargets.size()) > maxMorphTargets)
      warnings.push_back("mesh '" + m.name + "' has " + std::to_string(m.morphTargets.size()) + " blend shapes, more than the " +
                         std::to_string(maxMorphTargets) + " its client shows at once: the shapes past " +
                         std::to_string(maxMorphTargets) +
                         " may be ignored there (split the head's shapes over two files, or leave some out)");
}

std::vector<std::pair<double, int>> strongestInfluences(const SkinWeights& skin, int vertex, int maxInfluences) {
  std::vector<std::pair<double, int>> inf;
  for (int k = skin.offsets[static_cast<size_t>(vertex)]; k < skin.offsets[static_cast<size_t>(vertex) + 1]; ++k)
    if (skin.weights[static_cast<size_t>(k)] > 0)
      inf.emplace_back(skin.weights[static_cast<size_t>(k)], skin.joints[static_cast<size_t>(k)]);
  std::sort(inf.begin(), inf.end(),
            [](auto& a, auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  if (maxInfluences > 0 && static_cast<int>(inf.size()) > maxInfluences) inf.resize(static_cast<size_t>(maxInfluences));
  double sum = 0;
  for (const auto& [w, j] : inf) sum += w;
  if (!(sum > 0)) return {};
  for (auto& [w, j] : inf) w /= sum;
  return inf;
}

MatrixX3d morphNormalDeltas(const MeshPart& mesh, const MorphTarget& target, const MatrixX3d& neutralNormals) {
  const MatrixX3d shaped = smoothNormals(mesh.positions + target.deltas, mesh.faces);
  return shaped - neutralNormals;
}

}  // namespace mien::detail
