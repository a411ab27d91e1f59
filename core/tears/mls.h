#pragma once
/// \file
/// Moving least squares, as Lin 2011 §3.3.2 (step four) gives it: the value at a point x is the
/// polynomial of total degree r in d variables that best fits the samples (p_i, f_i) under the weights
/// w_i = w(‖x − p_i‖), w(θ) = 1 / (θ² + ε²), evaluated at x:
///
///   f(x) = bᵀ(x) A⁻¹ Σ w_i b(p_i) f_i,   A = Σ w_i b(p_i) bᵀ(p_i),
///
/// b the m = (d + r)! / (d! r!) monomials. ε = 0 makes w singular at a sample, so the fit interpolates
/// (at a sample point the value is that sample's). The basis is centred at x (b(p − x)), which spans the
/// same polynomials and keeps A well conditioned; f(x) is then the constant coefficient. A is solved by
/// Eigen's LDLT. Where A is singular (fewer samples around x than the degree needs, or samples on a line)
/// the degree drops until it is not, down to the weighted mean; `fallbacks()` counts those points.
///
/// Evaluated at a point, the fit uses its k nearest samples (FLANN; all of them when k = 0), so large
/// sample sets cost O(k·m²) a point. A polynomial of degree ≤ r is reproduced exactly, whatever ε and k.

#include "core/base/types.h"

#include <memory>
#include <vector>

namespace mien {

struct MlsOptions {
  int degree = 2;        ///< r, 0 to 4
  double epsilon = 0.0;  ///< ε of the weight, in the samples' units; 0 interpolates
  int neighbours = 32;   ///< samples per fit; 0: all
};

class MovingLeastSquares {
 public:
  /// \param points \#P by d (d = 1, 2 or 3) \param values \#P
  /// \throws InvalidInput for no points, d outside 1..3, a value count other than \#P, non-finite input
  ///         or options out of range
  MovingLeastSquares(const Eigen::MatrixXd& points, const Eigen::VectorXd& values, const MlsOptions& options = {});
  ~MovingLeastSquares();
  MovingLeastSquares(MovingLeastSquares&&) noexcept;
  MovingLeastSquares& operator=(MovingLeastSquares&&) noexcept;

  /// f at one point (d values).
  [[nodiscard]] double operator()(const Eigen::VectorXd& x) const;
  /// f at every row of `queries` (\#Q by d).
  [[nodiscard]] Eigen::VectorXd evaluate(const Eigen::MatrixXd& queries) const;
  /// The number of monomials of total degree ≤ r in d variables: (d + r)! / (d! r!).
  [[nodiscard]] static int basisSize(int dimensions, int degree);
  /// Points of the last evaluate() whose fit fell back to a lower degree.
  [[nodiscard]] int fallbacks() const { return m_fallbacks; }

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  mutable int m_fallbacks = 0;
};

}  // namespace mien
