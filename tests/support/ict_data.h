#pragma once
/// \file ICT-FaceKit on ../shared/data/ict-facekit for the real-data tests: the generic neutral, its 68
/// landmark vertices, every expression in the folder as offsets from the neutral, and the skin's
/// triangles (face, head and neck, without sockets, eyeballs, teeth and lashes).

#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/mesh/scene.h"
#include "core/spatial/triangle_index.h"
#include "tests/support/fixtures.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mien::test {

/// ICT's skin: vertices 0-9408 are the face, 9409-11247 the head and neck (README of the data).
inline constexpr int kIctSkinVertices = 11248;

struct IctData {
  MeshPart neutral;
  std::vector<Landmark> landmarks;                        ///< the 68 vertex ids, named ict_0 .. ict_67
  std::vector<std::pair<std::string, MatrixX3d>> deltas;  ///< expression - neutral, by file stem, sorted
  MatrixX3i skin;                                         ///< the triangles with every corner on the skin
};

/// Loaded once per process.
inline const IctData& ictData() {
  static const IctData data = [] {
    IctData d;
    d.neutral = importScene(sharedData("ict-facekit/generic_neutral_mesh.obj")).scene.meshes[0];
    const auto j = nlohmann::json::parse(readFile(sharedData("ict-facekit/vertex_indices.json")));
    int k = 0;
    for (int v : j["idx_to_landmark_verts"]) d.landmarks.push_back({"ict_" + std::to_string(k++), v, Vec3::Zero()});
    std::vector<std::string> files;  // every expression file in the folder (the list is not fixed)
    for (const auto& e : std::filesystem::directory_iterator(sharedData("ict-facekit"))) {
      const std::string stem = e.path().stem().string();
      if (e.path().extension() == ".obj" && stem != "generic_neutral_mesh" && stem.rfind("identity", 0) != 0)
        files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files)
      d.deltas.emplace_back(std::filesystem::path(f).stem().string(),
                            importScene(f).scene.meshes[0].positions - d.neutral.positions);
    const MatrixX3i all = d.neutral.faces.triangulate();
    std::vector<Eigen::Index> keep;
    for (Eigen::Index f = 0; f < all.rows(); ++f)
      if (all.row(f).maxCoeff() < kIctSkinVertices) keep.push_back(f);
    d.skin.resize(static_cast<Eigen::Index>(keep.size()), 3);
    for (size_t i = 0; i < keep.size(); ++i) d.skin.row(static_cast<Eigen::Index>(i)) = all.row(keep[i]);
    return d;
  }();
  return data;
}

/// The ground truth of an expression at points on an identity's skin: each point's closest point on the
/// skin, and the expression's offset (ICT's model is linear: identity + (expression - neutral)) blended there.
class SkinTruth {
 public:
  explicit SkinTruth(const MatrixX3d& identity) : m_index(identity.topRows(kIctSkinVertices), ictData().skin) {}
  [[nodiscard]] std::vector<SurfacePoint> locate(const MatrixX3d& P) const {
    std::vector<SurfacePoint> out(static_cast<size_t>(P.rows()));
    for (Eigen::Index i = 0; i < P.rows(); ++i) out[static_cast<size_t>(i)] = m_index.closestPoint(P.row(i).transpose()).point;
    return out;
  }
  static MatrixX3d at(const std::vector<SurfacePoint>& points, const MatrixX3d& delta) {
    MatrixX3d out(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t i = 0; i < points.size(); ++i) {
      Vec3 d = Vec3::Zero();
      for (int k = 0; k < 3; ++k) d += points[i].bary(k) * delta.row(ictData().skin(points[i].face, k)).transpose();
      out.row(static_cast<Eigen::Index>(i)) = d.transpose();
    }
    return out;
  }

 private:
  TriangleIndex m_index;
};

}  // namespace mien::test
