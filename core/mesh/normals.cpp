#include "core/mesh/normals.h"

namespace mien {

MatrixX3d vertexNormals(const MatrixX3d& V, const PolygonList& F, const Vec3& fallback) {
  MatrixX3d N = MatrixX3d::Zero(V.rows(), 3);
  const MatrixX3i T = F.triangulate();
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Vec3 a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2));
    const Vec3 n = (b - a).cross(c - a);  // length is twice the area: area weighting for free
    for (int k = 0; k < 3; ++k) N.row(T(t, k)) += n.transpose();
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    N.row(i) = len > 0 ? Eigen::RowVector3d(N.row(i) / len) : fallback.transpose();
  }
  return N;
}

}  // namespace mien
