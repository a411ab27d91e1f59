#pragma once
/// \file
/// Closest point on a triangulated surface and ray picking, on a bounding-volume hierarchy.
/// FLANN indexes points only; a triangle query needs boxes around triangles, so this is a compact
/// median-split BVH (the structure libigl's AABB and pmp's TriangleKdTree use).

#include "core/base/progress.h"
#include "core/base/types.h"

#include <memory>
#include <string>

#include <limits>
#include <optional>
#include <vector>

namespace mien {

struct SurfaceHit {
  SurfacePoint point;  ///< triangle and barycentric coordinates
  Vec3 position = Vec3::Zero();
  double distance = 0.0;  ///< to the query point, or along the ray (in ray-direction units)
};

class TriangleIndex {
 public:
  /// \param V \#V by 3 \param F \#F by 3 triangles (at least one; indices in range; finite positions)
  /// \throws InvalidInput otherwise
  TriangleIndex(const MatrixX3d& V, const MatrixX3i& F);

  [[nodiscard]] int triangleCount() const { return static_cast<int>(m_F.rows()); }
  /// The closest point of the surface to `query`.
  [[nodiscard]] SurfaceHit closestPoint(const Vec3& query) const;
  /// The first hit of the ray `origin + s * direction`, 0 <= s < maxS, from either side of a triangle.
  [[nodiscard]] std::optional<SurfaceHit> raycast(const Vec3& origin, const Vec3& direction,
                                                  double maxS = std::numeric_limits<double>::infinity()) const;
  /// Position of a surface point.
  [[nodiscard]] Vec3 position(const SurfacePoint& p) const;

 private:
  struct Node {
    Box3 box;
    int left = -1;  ///< child index, or -1 for a leaf
    int right = -1;
    int begin = 0;  ///< leaf: range into m_order
    int end = 0;
  };
  int build(int begin, int end, std::vector<Vec3>& centroids);
  void closestIn(int node, const Vec3& q, SurfaceHit& best) const;

  MatrixX3d m_V;
  MatrixX3i m_F;
  std::vector<int> m_order;
  std::vector<Node> m_nodes;
};

/// Builds the index of `V`, `F` on a thread of its own while this one checks `progress` (runCancellable):
/// about a second for a million triangles, with Cancel honoured within 50 ms. A null `progress`
/// builds it here. \throws InvalidInput as the constructor; Cancelled
std::shared_ptr<const TriangleIndex> buildTriangleIndex(const MatrixX3d& V, const MatrixX3i& F, Progress* progress,
                                                        double fraction, const std::string& stage);

/// Closest point of triangle (a, b, c) to p, with its barycentric coordinates (Ericson, Real-Time
/// Collision Detection §5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& bary);

}  // namespace mien
