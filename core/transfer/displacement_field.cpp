#include "core/transfer/displacement_field.h"

#include "core/base/errors.h"

#include <Eigen/LU>

#include <cmath>

namespace mien {

DisplacementField::DisplacementField(const MatrixX3d& centres, const MatrixX3d& displacements, const FieldOptions& options)
    : m_centres(centres), m_displacements(displacements), m_options(options) {
  const Eigen::Index n = centres.rows();
  if (n == 0) throw InvalidInput("displacement field: no landmarks");
  if (displacements.rows() != n) throw InvalidInput("displacement field: landmark and displacement counts differ");
  if (!centres.allFinite() || !displacements.allFinite())
    throw InvalidInput("displacement field: a landmark or displacement is NaN or infinite");
  if (options.kernel == FieldKernel::Shepard) {
    if (!(options.shepardPower > 0.0) || !std::isfinite(options.shepardPower))
      throw InvalidInput("displacement field: the Shepard power must be above zero");
    return;
  }
  if (n < 4) throw InvalidInput("displacement field: the thin-plate kernel needs at least 4 landmarks");
  // [K + λI  P] [w]   [D]
  // [P^T     0] [a] = [0],  K_ij = |c_i - c_j|, P = [c 1].
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 4, n + 4);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = (centres.row(i) - centres.row(j)).norm();
    A(i, i) += options.regularization;
    A.block<1, 3>(i, n) = centres.row(i);
    A(i, n + 3) = 1.0;
  }
  A.bottomLeftCorner(4, n) = A.topRightCorner(n, 4).transpose();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n + 4, 3);
  b.topRows(n) = displacements;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (lu.rank() < n + 4) throw InvalidInput("displacement field: the landmarks lie in one plane or coincide");
  m_weights = lu.solve(b);
}

Vec3 DisplacementField::operator()(const Vec3& p) const {
  const Eigen::Index n = m_centres.rows();
  if (m_options.kernel == FieldKernel::Shepard) {
    Vec3 sum = Vec3::Zero();
    double total = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d = (m_centres.row(i).transpose() - p).norm();
      if (d < 1e-12) return m_displacements.row(i).transpose();  // on a landmark: its own displacement
      const double w = std::pow(d, -m_options.shepardPower);
      sum += w * m_displacements.row(i).transpose();
      total += w;
    }
    return sum / total;
  }
  Vec3 out = m_weights.row(n + 3).transpose();
  for (int k = 0; k < 3; ++k) out += p(k) * m_weights.row(n + k).transpose();
  for (Eigen::Index i = 0; i < n; ++i) out += (m_centres.row(i).transpose() - p).norm() * m_weights.row(i).transpose();
  return out;
}

MatrixX3d DisplacementField::evaluate(const MatrixX3d& points) const {
  MatrixX3d out(points.rows(), 3);
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.row(i) = (*this)(points.row(i).transpose()).transpose();
  return out;
}

MatrixX3d interpolateDisplacements(const MatrixX3d& centres, const MatrixX3d& displacements, const MatrixX3d& points,
                                   const FieldOptions& options) {
  return DisplacementField(centres, displacements, options).evaluate(points);
}

}  // namespace mien
