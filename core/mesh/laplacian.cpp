#include "core/mesh/laplacian.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mien {

namespace {

void check(const MatrixX3d& V, const MatrixX3i& F, const char* what) {
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw InvalidInput(std::string(what) + ": a face index is out of range");
  if (!V.allFinite()) throw InvalidInput(std::string(what) + ": a position is not finite");
}

}  // namespace

Eigen::SparseMatrix<double> cotanLaplacian(const MatrixX3d& V, const MatrixX3i& F, const LaplacianOptions& options) {
  check(V, F, "cotangent Laplacian");
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(F.rows()) * 12);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int idx[3] = {F(f, 0), F(f, 1), F(f, 2)};
    const Vec3 p[3] = {V.row(idx[0]).transpose(), V.row(idx[1]).transpose(), V.row(idx[2]).transpose()};
    const double a2 = (p[1] - p[0]).cross(p[2] - p[0]).norm();  // twice the area
    if (!(a2 > 0.0)) continue;                                  // degenerate: no angle is defined
    for (int k = 0; k < 3; ++k) {
      const int i = idx[(k + 1) % 3], j = idx[(k + 2) % 3];
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      double cot = std::clamp(u.dot(v) / a2, -options.maxCotangent, options.maxCotangent);
      if (options.clampNegative) cot = std::max(0.0, cot);
      const double w = 0.5 * cot;
      t.emplace_back(i, j, -w);
      t.emplace_back(j, i, -w);
      t.emplace_back(i, i, w);
      t.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(V.rows(), V.rows());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd lumpedMass(const MatrixX3d& V, const MatrixX3i& F) {
  check(V, F, "lumped mass");
  Eigen::VectorXd m = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) m(F(f, k)) += third;
  }
  double sum = 0.0;
  int count = 0;
  for (Eigen::Index v = 0; v < m.size(); ++v)
    if (m(v) > 0.0) {
      sum += m(v);
      ++count;
    }
  const double fill = count > 0 ? sum / count : 1.0;
  for (Eigen::Index v = 0; v < m.size(); ++v)
    if (!(m(v) > 0.0)) m(v) = fill;
  return m;
}

}  // namespace mien
