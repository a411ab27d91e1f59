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

ImportResult decodeScene(const std::string& bytes, const std::string& format, const std::string& name,
                         const ImportOptions& options, Progress* progress) {
  if (std::find(importFormats().begin(), importFormats().end(), format) == importFormats().end())
    throw IoError(name, format.empty() ? "has no file extension to tell its format" : "unsupported format '." + format + "'");
  if (bytes.empty()) throw IoError(name, "file is empty");
  checkpoint(progress, 0.1, "parsing");
  ImportResult r;
  if (format == "obj") {
    SubProgress sub(progress, 0.1, 0.95);
    r = detail::readObj(name, bytes, options, sub.get());
  } else if (format == "gltf" || format == "glb") {
    r = detail::readGltf(name, bytes, format == "glb", options);
  } else if (format == "fbx") {
    r = detail::readFbx(name, bytes, options);
  } else {
    r = detail::readWithAssimp(name, bytes, options);
  }
  r.format = format;
  checkImported(name, r, options);
  checkpoint(progress, 1.0, "done");
  return r;
}

ImportResult importScene(const std::string& path, const ImportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(importFormats().begin(), importFormats().end(), ext) == importFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell its format" : "unsupported format '." + ext + "'");
  checkpoint(progress, 0.0, "reading");
  return decodeScene(readFile(path, options.maxFileBytes), ext, path, options, progress);
}

std::string encodeScene(const Scene& scene, const std::string& format, ExportResult& result, const ExportOptions& options,
                        Progress* progress) {
  if (std::find(exportFormats().begin(), exportFormats().end(), format) == exportFormats().end())
    throw IoError("." + format, "cannot write this format");
  validateScene(scene);
  if (scene.totalVertices() == 0) throw InvalidInput("scene: nothing to export (no vertices)");
  for (const auto& m : scene.meshes)
    if (!m.positions.allFinite()) throw InvalidInput("scene: mesh '" + m.name + "' has NaN or infinite coordinates");
  checkpoint(progress, 0.0, "encoding");
  if (format == "obj") return detail::writeObj(scene, options, result);
  if (format == "fbx") return detail::writeFbx(scene, result);
  if (format == "glb" || format == "gltf") return detail::writeGltf(scene, format == "glb", options, progress, result);
  return detail::writeWithAssimp(scene, format, result);
}

ExportResult exportScene(const Scene& scene, const std::string& path, const ExportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(exportFormats().begin(), exportFormats().end(), ext) == exportFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell the format to write" : "cannot write format '." + ext + "'");
  ExportResult result;
  SubProgress sub(progress, 0.0, 0.9);
  const std::string bytes = encodeScene(scene, ext, result, options, sub.get());
  checkpoint(progress, 0.9, "writing");
  writeFileAtomic(path, bytes);
  checkpoint(progress, 1.0, "done");
  return result;
}

}  // namespace mien
