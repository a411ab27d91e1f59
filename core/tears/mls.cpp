#include "core/tears/mls.h"

#include "core/base/errors.h"
#include "core/spatial/point_index.h"

#include <Eigen/Cholesky>

#include <array>
#include <cmath>
#include <optional>

namespace mien {

namespace {
// Exponents of every monomial of total degree ≤ r in d variables, lowest degree first (the constant first).
std::vector<std::array<int, 3>> monomials(int d, int r) {
  std::vector<std::array<int, 3>> out;
  for (int total = 0; total <= r; ++total)
    for (int a = total; a >= 0; --a)
      for (int b = (d > 1 ? total - a : 0); b >= 0; --b) {
        const int c = total - a - b;
        if ((d < 2 && b != 0) || (d < 3 && c != 0)) continue;
        out.push_back({a, b, c});
      }
  return out;
}
}  // namespace

struct MovingLeastSquares::Impl {
  Eigen::MatrixXd points;
  Eigen::VectorXd values;
  MlsOptions options;
  std::vector<std::vector<std::array<int, 3>>> bases;  // per degree 0..r
  std::optional<PointIndex> index;                     // over the points padded to 3-D

  [[nodiscard]] double fit(const Eigen::VectorXd& x, const std::vector<int>& near, int* dropped) const {
    const Eigen::Index d = points.cols();
    // The fit interpolates at a sample when ε = 0.
    if (options.epsilon == 0.0)
      for (int i : near)
        if ((points.row(i).transpose() - x).squaredNorm() == 0.0) return values[i];
    const double e2 = options.epsilon * options.epsilon;
    for (int r = options.degree; r >= 0; --r) {
      const auto& basis = bases[static_cast<size_t>(r)];
      const auto m = static_cast<Eigen::Index>(basis.size());
      if (static_cast<Eigen::Index>(near.size()) < m) continue;
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m), b(m);
      double scale = 0.0;  // of the centred coordinates, so the monomials stay near 1
      for (int i : near) scale = std::max(scale, (points.row(i).transpose() - x).cwiseAbs().maxCoeff());
      if (scale == 0.0) scale = 1.0;
      for (int i : near) {
        const Eigen::VectorXd q = (points.row(i).transpose() - x) / scale;
        const double theta2 = (points.row(i).transpose() - x).squaredNorm();
        const double w = 1.0 / (theta2 + e2);
        for (Eigen::Index j = 0; j < m; ++j) {
          double v = 1.0;
          for (Eigen::Index k = 0; k < d; ++k) v *= std::pow(q[k], basis[static_cast<size_t>(j)][static_cast<size_t>(k)]);
          b[j] = v;
        }
        A.noalias() += w * b * b.transpose();
        rhs.noalias() += w * values[i] * b;
      }
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
      // Singular, or so near it that the solve is meaningless: a lower degree.
      const Eigen::VectorXd diag = ldlt.vectorD().cwiseAbs();
      if (ldlt.info() != Eigen::Success || diag.minCoeff() <= 1e-12 * diag.maxCoeff()) continue;
      const Eigen::VectorXd c = ldlt.solve(rhs);
      if (!c.allFinite()) continue;
      if (r < options.degree) ++*dropped;
      return c[0];  // b(x − x) = (1, 0, 0, ...)
    }
    ++*dropped;
    return values[near.front()];
  }
};

MovingLeastSquares::MovingLeastSquares(const Eigen::MatrixXd& points, const Eigen::VectorXd& values, const MlsOptions& options)
    : m_impl(std::make_unique<Impl>()) {
  if (points.rows() == 0) throw InvalidInput("moving least squares: no samples");
  if (points.cols() < 1 || points.cols() > 3) throw InvalidInput("moving least squares: samples need 1 to 3 coordinates");
  if (values.size() != points.rows()) throw InvalidInput("moving least squares: one value per sample");
  if (!points.allFinite() || !values.allFinite()) throw InvalidInput("moving least squares: samples must be finite");
  if (options.degree < 0 || options.degree > 4) throw InvalidInput("moving least squares: the degree must be 0 to 4");
  if (!(options.epsilon >= 0.0) || !std::isfinite(options.epsilon))
    throw InvalidInput("moving least squares: epsilon must be 0 or more");
  if (options.neighbours < 0) throw InvalidInput("moving least squares: the neighbour count must be 0 or more");
  m_impl->points = points;
  m_impl->values = values;
  m_impl->options = options;
  for (int r = 0; r <= options.degree; ++r) m_impl->bases.push_back(monomials(static_cast<int>(points.cols()), r));
  if (options.neighbours > 0 && options.neighbours < points.rows()) {
    MatrixX3d padded = MatrixX3d::Zero(points.rows(), 3);
    padded.leftCols(points.cols()) = points;
    m_impl->index.emplace(padded);
  }
}

MovingLeastSquares::~MovingLeastSquares() = default;
MovingLeastSquares::MovingLeastSquares(MovingLeastSquares&&) noexcept = default;
MovingLeastSquares& MovingLeastSquares::operator=(MovingLeastSquares&&) noexcept = default;

int MovingLeastSquares::basisSize(int dimensions, int degree) { return static_cast<int>(monomials(dimensions, degree).size()); }

double MovingLeastSquares::operator()(const Eigen::VectorXd& x) const { return evaluate(x.transpose())[0]; }

Eigen::VectorXd MovingLeastSquares::evaluate(const Eigen::MatrixXd& queries) const {
  const Impl& s = *m_impl;
  if (queries.cols() != s.points.cols())
    throw InvalidInput("moving least squares: a query needs as many coordinates as the samples");
  Eigen::VectorXd out(queries.rows());
  std::vector<int> all(static_cast<size_t>(s.points.rows()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  int dropped = 0;
  if (s.index) {
    MatrixX3d padded = MatrixX3d::Zero(queries.rows(), 3);
    padded.leftCols(queries.cols()) = queries;
    const KnnResult knn = s.index->knn(padded, s.options.neighbours);
    std::vector<int> near(static_cast<size_t>(knn.indices.cols()));
    for (Eigen::Index q = 0; q < queries.rows(); ++q) {
      for (Eigen::Index k = 0; k < knn.indices.cols(); ++k) near[static_cast<size_t>(k)] = knn.indices(q, k);
      out[q] = s.fit(queries.row(q).transpose(), near, &dropped);
    }
  } else {
    for (Eigen::Index q = 0; q < queries.rows(); ++q) out[q] = s.fit(queries.row(q).transpose(), all, &dropped);
  }
  m_fallbacks = dropped;
  return out;
}

}  // namespace mien
