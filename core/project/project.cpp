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

}  // namespace mien
