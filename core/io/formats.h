#pragma once
/// \file
/// Core-internal entry points of the per-format readers and writers behind scene_io.h.

#include "core/io/scene_io.h"

#include <algorithm>
#include <optional>
#include <string_view>
#include <vector>

namespace mien::detail {

ImportResult readObj(const std::string& path, std::string_view bytes, const ImportOptions& options, Progress* progress);
/// OFF read by Mien (off_format.cpp): every face checked against the file's vertices.
ImportResult readOff(const std::string& path, std::string_view bytes, const ImportOptions& options, Progress* progress);
std::string writeObj(const Scene& scene, const ExportOptions& options, ExportResult& result);

ImportResult readGltf(const std::string& path, const std::string& bytes, bool binary, const ImportOptions& options,
                      Progress* progress = nullptr);
std::string writeGltf(const Scene& scene, bool binary, const ExportOptions& options, Progress* progress, ExportResult& result);

/// Binary FBX 7.x read by Mien, ASCII FBX through Assimp (fbx_reader.cpp).
ImportResult readFbx(const std::string& path, const std::string& bytes, const ImportOptions& options);

/// What an FBX file declares and holds beyond the scene (the scene is already in the file's units and axes).
struct FbxSettings {
  bool dualQuaternion = false;
  UpAxis upAxis = UpAxis::Y;     ///< declared in GlobalSettings
  double unitScaleFactor = 1.0;  ///< centimetres per file unit, declared in GlobalSettings
  bool morphNormals = false;     ///< each shape's normal offsets (zero otherwise)
  int maxInfluences = 0;         ///< joints kept per vertex (0: every one)
};

/// Binary FBX 7.4 (fbx_format.cpp).
std::string writeFbx(const Scene& scene, ExportResult& result, const FbxSettings& settings = {}, Progress* progress = nullptr);

/// Export's preparation of a scene for its client (export_preset.cpp): names engines take, Mien's
/// triangles instead of polygons, a warning for meshes past a morph target limit.
void useEngineNames(Scene& scene, std::vector<std::string>& warnings);
void triangulateScene(Scene& scene);
void warnMorphLimit(const Scene& scene, int maxMorphTargets, std::vector<std::string>& warnings);

/// Each vertex's `maxInfluences` largest weights (all of them for 0 or fewer), in decreasing order,
/// summing to 1; an unweighted vertex gets none.
std::vector<std::pair<double, int>> strongestInfluences(const SkinWeights& skin, int vertex, int maxInfluences);

/// Normal offsets of a shape: the smooth normals of the shaped mesh less the neutral's, per vertex.
MatrixX3d morphNormalDeltas(const MeshPart& mesh, const MorphTarget& target, const MatrixX3d& neutralNormals);

ImportResult readWithAssimp(const std::string& path, const std::string& bytes, const ImportOptions& options);
std::string writeWithAssimp(const Scene& scene, const std::string& format, ExportResult& result);

/// Values of a keyframed track at the times `at`: linear between keys, held before the first and
/// after the last. `times` is increasing and as long as `values`.
template <typename T, typename Lerp>
std::vector<T> resample(const std::vector<double>& times, const std::vector<T>& values, const std::vector<double>& at,
                        Lerp lerp) {
  std::vector<T> out;
  out.reserve(at.size());
  for (double t : at) {
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    if (it == times.begin()) {
      out.push_back(values.front());
    } else if (it == times.end()) {
      out.push_back(values.back());
    } else {
      const auto i = static_cast<size_t>(it - times.begin());
      out.push_back(lerp(values[i - 1], values[i], (t - times[i - 1]) / (times[i] - times[i - 1])));
    }
  }
  return out;
}

/// Sets the skeleton's rest pose to the file's bind pose (Mien skins from the rest), bind_pose.cpp.
/// `poseGlobal` is each joint's joint-to-scene transform as the file's nodes pose it, `bindGlobal`
/// the inverse of the joint's inverse bind matrix where the file gives one; a joint without one
/// keeps its pose relative to its parent. Where the pose is away from the bind it is kept as the
/// one-key clip "pose", with a warning. Joints must have their names and parents set.
/// \throws IoError when a transform is not finite or a bind matrix is not invertible
void restFromBind(const std::string& path, ImportResult& result, const std::vector<Affine3>& poseGlobal,
                  const std::vector<std::optional<Affine3>>& bindGlobal);

/// Smooth per-vertex normals (area-weighted) of a polygon mesh, \#V by 3.
MatrixX3d smoothNormals(const MatrixX3d& V, const PolygonList& F);

}  // namespace mien::detail
