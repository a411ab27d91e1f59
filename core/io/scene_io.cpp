#include "core/io/scene_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/formats.h"
#include "core/mesh/normals.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace mien {

std::string fileExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const std::vector<std::string>& importFormats() {
  static const std::vector<std::string> f{"obj", "gltf", "glb", "fbx", "dae", "ply", "stl", "off"};
  return f;
}

const std::vector<std::string>& exportFormats() {
  static const std::vector<std::string> f{"glb", "gltf", "fbx", "obj", "ply", "stl", "dae"};
  return f;
}

namespace detail {
MatrixX3d smoothNormals(const MatrixX3d& V, const PolygonList& F) { return vertexNormals(V, F, Vec3(0, 1, 0)); }
}  // namespace detail

namespace {

void checkImported(const std::string& path, ImportResult& r, const ImportOptions& options) {
  if (r.scene.meshes.empty()) throw IoError(path, "contains no mesh");
  long total = 0;
  for (const auto& m : r.scene.meshes) {
    total += m.vertexCount();
    if (!m.positions.allFinite()) throw IoError(path, "mesh '" + m.name + "' has NaN or infinite coordinates");
  }
  if (total == 0) throw IoError(path, "contains no vertices");
  if (total > options.maxVertices)
    throw IoError(path,
                  "has " + std::to_string(total) + " vertices, more than the limit of " + std::to_string(options.maxVertices));
  try {
    validateScene(r.scene);
  } catch (const InvalidInput& e) {
    throw IoError(path, e.what());
  }
}

}  // namespace

ImportResult importScene(const std::string& path, const ImportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(importFormats().begin(), importFormats().end(), ext) == importFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell its format" : "unsupported format '." + ext + "'");
  checkpoint(progress, 0.0, "reading");
  const std::string bytes = readFile(path, options.maxFileBytes);
  if (bytes.empty()) throw IoError(path, "file is empty");
  checkpoint(progress, 0.1, "parsing");
  ImportResult r;
  if (ext == "obj") {
    SubProgress sub(progress, 0.1, 0.95);
    r = detail::readObj(path, bytes, options, sub.get());
  } else if (ext == "gltf" || ext == "glb") {
    r = detail::readGltf(path, bytes, ext == "glb", options);
  } else if (ext == "fbx") {
    r = detail::readFbx(path, bytes, options);
  } else {
    r = detail::readWithAssimp(path, bytes, options);
  }
  r.format = ext;
  checkImported(path, r, options);
  checkpoint(progress, 1.0, "done");
  return r;
}

ExportResult exportScene(const Scene& scene, const std::string& path, const ExportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(exportFormats().begin(), exportFormats().end(), ext) == exportFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell the format to write" : "cannot write format '." + ext + "'");
  validateScene(scene);
  if (scene.totalVertices() == 0) throw InvalidInput("scene: nothing to export (no vertices)");
  for (const auto& m : scene.meshes)
    if (!m.positions.allFinite()) throw InvalidInput("scene: mesh '" + m.name + "' has NaN or infinite coordinates");
  ExportResult result;
  checkpoint(progress, 0.0, "encoding");
  std::string bytes;
  if (ext == "obj") {
    bytes = detail::writeObj(scene, options, result);
  } else if (ext == "fbx") {
    bytes = detail::writeFbx(scene, result);
  } else if (ext == "glb" || ext == "gltf") {
    SubProgress sub(progress, 0.0, 0.9);
    bytes = detail::writeGltf(scene, ext == "glb", options, sub.get(), result);
  } else {
    bytes = detail::writeWithAssimp(scene, ext, result);
  }
  checkpoint(progress, 0.9, "writing");
  writeFileAtomic(path, bytes);
  checkpoint(progress, 1.0, "done");
  return result;
}

}  // namespace mien
