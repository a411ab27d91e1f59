#include "core/io/scene_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/formats.h"
#include "core/mesh/normals.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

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

std::string firstBadNumber(const Scene& scene, bool floatRange) {
  constexpr double kMax = std::numeric_limits<float>::max();
  const auto bad = [floatRange](double v) { return !std::isfinite(v) || (floatRange && std::abs(v) > kMax); };
  const std::string notFinite = floatRange ? " is not a finite 32-bit number" : " is not a finite number";
  const auto show = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  const auto firstBad = [&](const auto& matrix, const std::string& what, const char* row) -> std::string {
    for (Eigen::Index r = 0; r < matrix.rows(); ++r)
      for (Eigen::Index c = 0; c < matrix.cols(); ++c)
        if (bad(static_cast<double>(matrix(r, c))))
          return what + ", " + row + " " + std::to_string(r) + ": " + show(static_cast<double>(matrix(r, c))) + notFinite;
    return {};
  };
  const auto firstBadList = [&](const auto& values, const std::string& what, const char* item) -> std::string {
    for (size_t k = 0; k < values.size(); ++k)
      if (bad(static_cast<double>(values[k])))
        return what + ", " + item + " " + std::to_string(k) + ": " + show(static_cast<double>(values[k])) + notFinite;
    return {};
  };
  for (const MeshPart& m : scene.meshes) {
    const std::string mesh = "mesh '" + m.name + "'";
    for (const std::string& p :
         {firstBad(m.positions, mesh + " positions", "vertex"), firstBad(m.cornerUVs, mesh + " UVs", "corner"),
          firstBad(m.cornerNormals, mesh + " normals", "corner"), firstBadList(m.skin.weights, mesh + " skin weights", "weight")})
      if (!p.empty()) return p;
    for (const MorphTarget& t : m.morphTargets)
      if (std::string p = firstBad(t.deltas, mesh + " morph target '" + t.name + "'", "vertex"); !p.empty()) return p;
    const Material& mat = m.material;
    for (double v : {mat.baseColor[0], mat.baseColor[1], mat.baseColor[2], mat.baseColor[3], mat.metallic, mat.roughness,
                     mat.transmission, mat.ior})
      if (bad(v)) return mesh + " material '" + mat.name + "': " + show(v) + notFinite;
  }
  for (const Joint& j : scene.skeleton.joints) {
    const std::string joint = "joint '" + j.name + "'";
    for (double v : {j.translation.x(), j.translation.y(), j.translation.z(), j.rotation.w(), j.rotation.x(), j.rotation.y(),
                     j.rotation.z(), j.scale.x(), j.scale.y(), j.scale.z()})
      if (bad(v)) return joint + " bind: " + show(v) + notFinite;
    if (j.rotation.norm() == 0.0) return joint + " bind: the rotation is zero (no rotation at all)";
    if (j.scale.cwiseAbs().minCoeff() < 1e-12)
      return joint + " bind: a scale of " + show(j.scale.cwiseAbs().minCoeff()) +
             " cannot be inverted (the inverse bind matrix would be infinite)";
  }
  for (const Animation& a : scene.animations) {
    const std::string clip = "animation '" + a.name + "'";
    for (const JointChannel& c : a.jointChannels) {
      const std::string ch = clip + " joint " + std::to_string(c.joint);
      if (std::string p = firstBadList(c.times, ch + " times", "key"); !p.empty()) return p;
      for (size_t k = 0; k < c.translations.size(); ++k)
        for (int i = 0; i < 3; ++i)
          if (bad(c.translations[k][i]))
            return ch + " translation, key " + std::to_string(k) + ": " + show(c.translations[k][i]) + notFinite;
      for (size_t k = 0; k < c.rotations.size(); ++k)
        for (double v : {c.rotations[k].w(), c.rotations[k].x(), c.rotations[k].y(), c.rotations[k].z()})
          if (bad(v)) return ch + " rotation, key " + std::to_string(k) + ": " + show(v) + notFinite;
      for (size_t k = 0; k < c.scales.size(); ++k)
        for (int i = 0; i < 3; ++i)
          if (bad(c.scales[k][i])) return ch + " scale, key " + std::to_string(k) + ": " + show(c.scales[k][i]) + notFinite;
    }
    for (const MorphChannel& c : a.morphChannels) {
      const std::string ch = clip + " morph weights of mesh " + std::to_string(c.mesh);
      if (std::string p = firstBadList(c.times, ch + " times", "key"); !p.empty()) return p;
      if (std::string p = firstBad(c.weights, ch, "key"); !p.empty()) return p;
    }
  }
  return {};
}

namespace {

void checkImported(const std::string& path, ImportResult& r, const ImportOptions& options) {
  if (r.scene.meshes.empty()) throw IoError(path, "contains no mesh");
  long total = 0;
  for (auto& m : r.scene.meshes) {
    total += m.vertexCount();
    if (!m.positions.allFinite()) throw IoError(path, "mesh '" + m.name + "' has NaN or infinite coordinates");
    if (!m.cornerNormals.allFinite()) {  // derived data: made again from the surface
      m.cornerNormals.resize(0, 3);
      r.warnings.push_back("mesh '" + m.name + "': normals that are not finite were dropped (smooth ones are made)");
    }
  }
  // Every other number the scene holds, checked where the reader hands it on.
  if (const std::string problem = firstBadNumber(r.scene); !problem.empty()) throw IoError(path, problem);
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
  } else if (format == "off") {
    SubProgress sub(progress, 0.1, 0.95);
    r = detail::readOff(name, bytes, options, sub.get());
  } else if (format == "gltf" || format == "glb") {
    SubProgress sub(progress, 0.1, 0.95);
    r = detail::readGltf(name, bytes, format == "glb", options, sub.get());
  } else if (format == "fbx") {
    r = detail::readFbx(name, bytes, options);
  } else {
    r = detail::readWithAssimp(name, bytes, options);
  }
  r.format = format;
  checkImported(name, r, options);
  if (options.scale != 1.0 || options.upAxis != UpAxis::Y) {
    try {
      transformScene(r.scene, options.scale, upAxisRotation(options.upAxis, UpAxis::Y));
    } catch (const InvalidInput& e) {
      throw IoError(name, std::string("import options: ") + e.what());
    }
  }
  checkpoint(progress, 1.0, "done");
  return r;
}

ImportResult importScene(const std::string& path, const ImportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(importFormats().begin(), importFormats().end(), ext) == importFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell its format" : "unsupported format '." + ext + "'");
  checkpoint(progress, 0.0, "reading");
  return decodeScene(readFile(path, options.maxFileBytes, progress), ext, path, options, progress);
}

std::string encodeScene(const Scene& scene, const std::string& format, ExportResult& result, const ExportOptions& options,
                        Progress* progress) {
  if (std::find(exportFormats().begin(), exportFormats().end(), format) == exportFormats().end())
    throw IoError("." + format, "cannot write this format");
  validateScene(scene);
  if (scene.totalVertices() == 0) throw InvalidInput("scene: nothing to export (no vertices)");
  if (const std::string problem = firstBadNumber(scene, true); !problem.empty()) throw InvalidInput("scene: " + problem);
  checkpoint(progress, 0.0, "encoding");
  // The client's units, axes, names and triangles on a copy; the writers see a scene ready to write.
  const bool transform = options.scale != 1.0 || options.upAxis != UpAxis::Y;
  const bool triangulate = options.triangulate && format == "fbx";
  std::optional<Scene> prepared;
  if (transform || triangulate || options.engineNames) prepared = scene;
  if (transform) transformScene(*prepared, options.scale, upAxisRotation(UpAxis::Y, options.upAxis));
  if (triangulate) detail::triangulateScene(*prepared);
  if (options.engineNames) detail::useEngineNames(*prepared, result.warnings);
  const Scene& s = prepared ? *prepared : scene;
  detail::warnMorphLimit(s, options.maxMorphTargets, result.warnings);
  ExportOptions plain = options;
  plain.scale = 1.0;
  plain.upAxis = UpAxis::Y;
  if (format == "obj") return detail::writeObj(s, plain, result);
  if (format == "fbx")
    return detail::writeFbx(
        s, result,
        {options.dualQuaternionSkinning, options.upAxis, 1.0 / options.scale, options.morphNormals, options.maxInfluences},
        progress);
  if (options.dualQuaternionSkinning)
    result.warnings.push_back("." + format + " defines linear skinning only: dual-quaternion skinning is not written");
  if (format == "glb" || format == "gltf") return detail::writeGltf(s, format == "glb", plain, progress, result);
  return detail::writeWithAssimp(s, format, result);
}

ExportCheck checkExport(const Scene& written, const std::string& path, const ExportOptions& options) {
  ExportCheck check;
  ImportResult back;
  try {
    ImportOptions undo;
    undo.scale = 1.0 / options.scale;
    // FBX declares its axes, and the reader turns them into Mien's.
    undo.upAxis = fileExtension(path) == "fbx" ? UpAxis::Y : options.upAxis;
    back = importScene(path, undo);
  } catch (const Error& e) {
    check.summary = std::string("cannot read the file back: ") + e.what();
    return check;
  }
  const std::string ext = fileExtension(path);
  const bool gltf = ext == "glb" || ext == "gltf";
  // glTF without Mien's source vertex ids comes back split at its UV seams: compared by its bounds.
  const bool welded = !gltf || options.sourceVertexIds;
  const bool identity = (gltf && welded) || ext == "fbx" || ext == "ply";
  // 16-bit positions (KHR_mesh_quantization) are within half a step, 1/65534 of the widest extent.
  const double tol = (gltf && options.quantize ? 5e-5 : 1e-5) * std::max(written.bounds().diagonal(), 1e-300);
  const auto boundsOf = [](const MatrixX3d& positions) {
    Box3 box;
    for (Eigen::Index v = 0; v < positions.rows(); ++v) box.extend(positions.row(v).transpose());
    return box;
  };
  std::vector<std::string> problems;
  int shapes = 0;
  if (ext == "obj" || ext == "stl" || ext == "ply" || ext == "dae") {
    // Geometry-only formats (OBJ keeps one vertex list): compare totals and bounds.
    if (back.scene.totalVertices() != written.totalVertices() && ext != "dae")
      problems.push_back(std::to_string(back.scene.totalVertices()) + " vertices read back, " +
                         std::to_string(written.totalVertices()) + " written");
    const Box3 a = written.bounds(), b = back.scene.bounds();
    if ((a.min - b.min).norm() > tol || (a.max - b.max).norm() > tol) problems.emplace_back("the bounds differ");
  } else {
    if (back.scene.meshes.size() != written.meshes.size()) {
      problems.push_back(std::to_string(back.scene.meshes.size()) + " meshes read back, " +
                         std::to_string(written.meshes.size()) + " written");
    } else {
      for (size_t i = 0; i < written.meshes.size(); ++i) {
        const MeshPart& a = written.meshes[i];
        const MeshPart& b = back.scene.meshes[i];
        if (!welded) {
          const Box3 wa = boundsOf(a.positions), wb = boundsOf(b.positions);
          if (b.vertexCount() < a.vertexCount() || (wa.min - wb.min).norm() > tol || (wa.max - wb.max).norm() > tol)
            problems.push_back("mesh '" + a.name + "': its vertices moved");
        } else if (b.vertexCount() != a.vertexCount()) {
          problems.push_back("mesh '" + a.name + "': " + std::to_string(b.vertexCount()) + " vertices read back, " +
                             std::to_string(a.vertexCount()) + " written");
          continue;
        }
        if (identity && a.vertexCount() > 0 && (a.positions - b.positions).cwiseAbs().maxCoeff() > tol)
          problems.push_back("mesh '" + a.name + "': positions moved");
        if (b.morphTargets.size() != a.morphTargets.size()) problems.push_back("mesh '" + a.name + "': blend shapes lost");
        shapes += static_cast<int>(b.morphTargets.size());
      }
    }
    if (back.scene.skeleton.joints.size() != written.skeleton.joints.size()) problems.emplace_back("the skeleton differs");
  }
  check.ok = problems.empty();
  if (check.ok) {
    check.summary = "read back: " + std::to_string(back.scene.meshes.size()) + " meshes, " +
                    std::to_string(back.scene.totalVertices()) + " vertices, " + std::to_string(shapes) + " blend shapes, " +
                    std::to_string(back.scene.skeleton.joints.size()) + " bones";
  } else {
    check.summary = "read back differs: " + problems.front() +
                    (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more)" : "");
  }
  return check;
}

ExportResult exportScene(const Scene& scene, const std::string& path, const ExportOptions& options, Progress* progress) {
  const std::string ext = fileExtension(path);
  if (std::find(exportFormats().begin(), exportFormats().end(), ext) == exportFormats().end())
    throw IoError(path, ext.empty() ? "has no file extension to tell the format to write" : "cannot write format '." + ext + "'");
  // Named with the file it was to be written to; nothing is written.
  if (const std::string problem = firstBadNumber(scene, true); !problem.empty())
    throw InvalidInput(path + ": cannot be written: " + problem);
  ExportResult result;
  SubProgress sub(progress, 0.0, 0.9);
  const std::string bytes = encodeScene(scene, ext, result, options, sub.get());
  result.bytes = static_cast<long long>(bytes.size());
  checkpoint(progress, 0.9, "writing");
  SubProgress writing(progress, 0.9, 1.0);
  writeFileAtomic(path, bytes, writing.get());
  if (progress) progress->report(1.0, "done");  // written: a cancel now is too late to undo it
  return result;
}

}  // namespace mien
