#include "core/transfer/displacement_field.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mien {

namespace {

// Landmarks on the same point (two clicks on one vertex, or a coarse mesh where two landmarks snap to one
// vertex) make the thin-plate system singular; they become one centre with their mean displacement.
void mergeCoincident(MatrixX3d& centres, MatrixX3d& displacements) {
  const Eigen::Index n = centres.rows();
  double extent = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) extent = std::max(extent, (centres.row(i) - centres.row(0)).norm());
  const double tol = 1e-9 * std::max(extent, 1e-300);
  std::vector<Eigen::Index> keep;
  std::vector<int> count;
  MatrixX3d c(n, 3), d(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    size_t k = 0;
    while (k < keep.size() && (centres.row(i) - c.row(static_cast<Eigen::Index>(k))).norm() > tol) ++k;
    if (k == keep.size()) {
      keep.push_back(i);
      count.push_back(0);
      c.row(static_cast<Eigen::Index>(k)) = centres.row(i);
      d.row(static_cast<Eigen::Index>(k)).setZero();
    }
    d.row(static_cast<Eigen::Index>(k)) += displacements.row(i);
    ++count[k];
  }
  if (keep.size() == static_cast<size_t>(n)) return;
  const auto m = static_cast<Eigen::Index>(keep.size());
  for (Eigen::Index k = 0; k < m; ++k) d.row(k) /= count[static_cast<size_t>(k)];
  centres = c.topRows(m);
  displacements = d.topRows(m);
}

}  // namespace

DisplacementField::DisplacementField(const MatrixX3d& centresIn, const MatrixX3d& displacementsIn, const FieldOptions& options)
    : m_centres(centresIn), m_displacements(displacementsIn), m_options(options) {
  if (m_centres.rows() == 0) throw InvalidInput("displacement field: no landmarks");
  if (m_displacements.rows() != m_centres.rows())
    throw InvalidInput("displacement field: landmark and displacement counts differ");
  if (!m_centres.allFinite() || !m_displacements.allFinite())
    throw InvalidInput("displacement field: a landmark or displacement is NaN or infinite");
  mergeCoincident(m_centres, m_displacements);
  const MatrixX3d& centres = m_centres;
  const MatrixX3d& displacements = m_displacements;
  const Eigen::Index n = centres.rows();
  if (options.kernel == FieldKernel::Shepard || options.kernel == FieldKernel::AffineShepard) {
    if (!(options.shepardPower > 0.0) || !std::isfinite(options.shepardPower))
      throw InvalidInput("displacement field: the Shepard power must be above zero");
    if (options.kernel == FieldKernel::Shepard) return;
    if (n < 4) throw InvalidInput("displacement field: the affine Shepard field needs at least 4 landmarks");
    // The best affine motion [x 1] M = d in least squares, then what it leaves at each landmark.
    Eigen::MatrixXd P(n, 4);
    P.leftCols(3) = centres;
    P.col(3).setOnes();
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
    if (qr.rank() < 4) throw InvalidInput("displacement field: the landmarks lie in one plane or coincide");
    m_affine = qr.solve(Eigen::MatrixXd(displacements));
    m_residuals = displacements - P * m_affine;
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

Vec3 DisplacementField::shepard(const Vec3& p, const MatrixX3d& values) const {
  Vec3 sum = Vec3::Zero();
  double total = 0.0;
  for (Eigen::Index i = 0; i < m_centres.rows(); ++i) {
    const double d = (m_centres.row(i).transpose() - p).norm();
    if (d < 1e-12) return values.row(i).transpose();  // on a landmark: its own value
    const double w = std::pow(d, -m_options.shepardPower);
    sum += w * values.row(i).transpose();
    total += w;
  }
  return sum / total;
}

Vec3 DisplacementField::operator()(const Vec3& p) const {
  const Eigen::Index n = m_centres.rows();
  if (m_options.kernel == FieldKernel::Shepard) return shepard(p, m_displacements);
  if (m_options.kernel == FieldKernel::AffineShepard) {
    const Vec3 affine = m_affine.topRows(3).transpose() * p + m_affine.row(3).transpose();
    return affine + shepard(p, m_residuals);
  }
  Vec3 out = m_weights.row(n + 3).transpose();
  for (int k = 0; k < 3; ++k) out += p(k) * m_weights.row(n + k).transpose();
  for (Eigen::Index i = 0; i < n; ++i) out += (m_centres.row(i).transpose() - p).norm() * m_weights.row(i).transpose();
  return out;
}

MatrixX3d DisplacementField::evaluate(const MatrixX3d& points) const {
  MatrixX3d out(points.rows(), 3);
  parallelFor(static_cast<int>(points.rows()), 256, [&](int from, int to) {
    for (Eigen::Index i = from; i < to; ++i) out.row(i) = (*this)(points.row(i).transpose()).transpose();
  });
  return out;
}

MatrixX3d interpolateDisplacements(const MatrixX3d& centres, const MatrixX3d& displacements, const MatrixX3d& points,
                                   const FieldOptions& options) {
  return DisplacementField(centres, displacements, options).evaluate(points);
}

}  // namespace mien
