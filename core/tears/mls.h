#pragma once
/// \file
/// Moving least squares: at each point the polynomial of total degree r that best fits the nearest
/// samples under the weights 1 / (θ² + ε²), evaluated there.
/// Seed: Lin 2011 §3.3.2 (step four, the tear's roughness).
/// Method, choices and figures: docs/tears.md ("The method": moving least squares).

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
