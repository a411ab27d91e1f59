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

/// Binary FBX 7.4 (fbx_format.cpp).
std::string writeFbx(const Scene& scene, ExportResult& result, bool dualQuaternion = false, Progress* progress = nullptr);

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
