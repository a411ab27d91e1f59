#pragma once
/// \file
/// Shared numeric types. Matrices are row-per-element: `V` is \#V by 3, `F` is \#F by 3.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace mien {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Affine3 = Eigen::Affine3d;

/// Row-per-vertex positions or directions: \#V by 3.
using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Row-per-element 2-D data (UVs): \#N by 2.
using MatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
/// Row-per-triangle vertex indices: \#F by 3.
using MatrixX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Axis-aligned bounding box. Empty when min > max.
struct Box3 {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  [[nodiscard]] bool empty() const { return (min.array() > max.array()).any(); }
  [[nodiscard]] Vec3 center() const { return 0.5 * (min + max); }
  [[nodiscard]] Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
  [[nodiscard]] double diagonal() const { return size().norm(); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

/// A point on a triangulated surface: triangle index and barycentric coordinates (sum 1).
struct SurfacePoint {
  int face = -1;             ///< triangle index into the triangulation, -1 when invalid
  Vec3 bary = Vec3::Zero();  ///< weights of the triangle's corners 0, 1, 2
  [[nodiscard]] bool valid() const { return face >= 0; }
};

}  // namespace mien
