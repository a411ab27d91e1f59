#include "core/project/project.h"

namespace mien {

const SourceMesh* Project::find(const std::string& role) const {
  for (const auto& m : meshes)
    if (m.role == role) return &m;
  return nullptr;
}

void Project::setMesh(SourceMesh mesh) {
  for (auto& m : meshes)
    if (m.role == mesh.role) {
      m = std::move(mesh);
      return;
    }
  meshes.push_back(std::move(mesh));
}

bool Project::fitIsCurrent() const {
  if (!fit.result) return false;
  const SourceMesh* t = find("template");
  const SourceMesh* g = find("target");
  auto landmarksOf = [this](const std::string& role) {
    const auto it = landmarks.find(role);
    return it == landmarks.end() ? LandmarkSet{} : it->second;
  };
  return t && g && t->scene == fit.templateScene && g->scene == fit.targetScene &&
         landmarksOf("template") == fit.templateLandmarks && landmarksOf("target") == fit.targetLandmarks &&
         maskExclude == fit.maskExclude && maskInclude == fit.maskInclude && fitPins == fit.pins;
}

}  // namespace mien
