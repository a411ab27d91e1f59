// Moving least squares (Lin 2011 §3.3.2): degree-r polynomials reproduced exactly, interpolation at
// ε = 0, smoothing of noise, the fallback where a fit is singular, and bad input refused.
#include "core/tears/mls.h"

#include "core/base/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mien {

namespace {
Eigen::MatrixXd scatter(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd p(n, d);
  for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] = u(rng);
  return p;
}
// A polynomial of total degree r in up to three variables.
double poly(const Eigen::VectorXd& x, int r) {
  const double a = x[0], b = x.size() > 1 ? x[1] : 0.0, c = x.size() > 2 ? x[2] : 0.0;
  double v = 0.7 - 1.3 * a + 0.4 * b + 0.2 * c;
  if (r >= 2) v += 0.9 * a * a - 0.5 * a * b + 0.3 * b * b + 0.1 * c * a;
  if (r >= 3) v += 0.25 * a * a * a - 0.6 * a * b * b + 0.2 * b * b * b;
  return v;
}
}  // namespace

TEST(MovingLeastSquares, BasisSizeIsTheSeedsBinomial) {
  EXPECT_EQ(MovingLeastSquares::basisSize(3, 2), 10);  // (3 + 2)! / (3! 2!)
  EXPECT_EQ(MovingLeastSquares::basisSize(2, 2), 6);
  EXPECT_EQ(MovingLeastSquares::basisSize(2, 3), 10);
  EXPECT_EQ(MovingLeastSquares::basisSize(1, 4), 5);
  EXPECT_EQ(MovingLeastSquares::basisSize(3, 0), 1);
}

TEST(MovingLeastSquares, ReproducesAPolynomialOfItsDegreeExactly) {
  for (int d = 1; d <= 3; ++d)
    for (int r = 1; r <= 3; ++r) {
      const Eigen::MatrixXd p = scatter(400, d, 7u + static_cast<unsigned>(10 * d + r));
      Eigen::VectorXd f(p.rows());
      for (Eigen::Index i = 0; i < p.rows(); ++i) f[i] = poly(p.row(i).transpose(), r);
      for (const double eps : {0.0, 0.05, 1.0})
        for (const int k : {0, 40}) {
          const MovingLeastSquares mls(p, f, {r, eps, k});
          const Eigen::MatrixXd q = 0.8 * scatter(50, d, 99u);
          const Eigen::VectorXd got = mls.evaluate(q);
          for (Eigen::Index i = 0; i < q.rows(); ++i)
            EXPECT_NEAR(got[i], poly(q.row(i).transpose(), r), 1e-8) << "d " << d << " r " << r << " eps " << eps << " k " << k;
          EXPECT_EQ(mls.fallbacks(), 0);
        }
    }
}

TEST(MovingLeastSquares, InterpolatesAtEpsilonZeroAndSmoothsNoiseOtherwise) {
  const Eigen::MatrixXd p = scatter(900, 2, 3u);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  Eigen::VectorXd truth(p.rows()), noisy(p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    truth[i] = std::sin(2.0 * p(i, 0)) * std::cos(1.5 * p(i, 1));
    noisy[i] = truth[i] + noise(rng);
  }
  // ε = 0: the fit passes through every sample.
  const MovingLeastSquares exact(p, noisy, {2, 0.0, 24});
  const Eigen::VectorXd at = exact.evaluate(p);
  EXPECT_LT((at - noisy).cwiseAbs().maxCoeff(), 1e-12);
  // ε about the samples' spacing: the fit is closer to the smooth function than the samples are.
  const MovingLeastSquares smooth(p, noisy, {2, 0.3, 60});
  const Eigen::VectorXd s = smooth.evaluate(p);
  const double before = std::sqrt((noisy - truth).squaredNorm() / static_cast<double>(p.rows()));
  const double after = std::sqrt((s - truth).squaredNorm() / static_cast<double>(p.rows()));
  EXPECT_LT(after, 0.6 * before) << before << " -> " << after;
}

TEST(MovingLeastSquares, FallsBackToALowerDegreeWhereTheFitIsSingular) {
  // Samples on a line in the plane: a quadratic in two variables is not determined, a line fit is.
  Eigen::MatrixXd p(30, 2);
  Eigen::VectorXd f(30);
  for (int i = 0; i < 30; ++i) {
    p(i, 0) = i / 29.0;
    p(i, 1) = 2.0 * i / 29.0;
    f[i] = 1.0 + 3.0 * p(i, 0);
  }
  const MovingLeastSquares mls(p, f, {2, 0.1, 0});
  Eigen::VectorXd x(2);
  x << 0.5, 1.0;
  EXPECT_NEAR(mls(x), 2.5, 1e-6);
  EXPECT_EQ(mls.fallbacks(), 1);
  // One sample: the weighted mean.
  const MovingLeastSquares one(Eigen::MatrixXd::Zero(1, 2), Eigen::VectorXd::Constant(1, 4.0), {2, 0.1, 0});
  EXPECT_EQ(one(x), 4.0);
}

TEST(MovingLeastSquares, BadInputIsRefused) {
  const Eigen::MatrixXd p = scatter(10, 2, 1u);
  const Eigen::VectorXd f = Eigen::VectorXd::Zero(10);
  EXPECT_THROW(MovingLeastSquares(Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)), InvalidInput);
  EXPECT_THROW(MovingLeastSquares(scatter(10, 4, 1u), f), InvalidInput);
  EXPECT_THROW(MovingLeastSquares(p, Eigen::VectorXd::Zero(9)), InvalidInput);
  EXPECT_THROW(MovingLeastSquares(p, f, {5, 0.0, 0}), InvalidInput);
  EXPECT_THROW(MovingLeastSquares(p, f, {2, -1.0, 0}), InvalidInput);
  EXPECT_THROW(MovingLeastSquares(p, f, {2, 0.0, -3}), InvalidInput);
  Eigen::MatrixXd bad = p;
  bad(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(MovingLeastSquares(bad, f), InvalidInput);
  const MovingLeastSquares ok(p, f);
  EXPECT_THROW((void)ok.evaluate(Eigen::MatrixXd::Zero(2, 3)), InvalidInput);
}

}  // namespace mien
