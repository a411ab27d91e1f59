#include "core/spatial/point_index.h"

#include "core/base/errors.h"
#include "core/base/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace mien {

namespace {
MatrixX3d randomPoints(int n, std::uint64_t seed) {
  Rng rng(seed);
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
  return P;
}
int bruteNearest(const MatrixX3d& P, const Vec3& q) {
  Eigen::Index best;
  (P.rowwise() - q.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}
}  // namespace

TEST(PointIndex, NearestMatchesBruteForce) {
  const MatrixX3d P = randomPoints(5000, 1), Q = randomPoints(2000, 2);
  const PointIndex index(P);
  std::vector<double> d;
  const auto nn = index.nearest(Q, &d);
  ASSERT_EQ(nn.size(), 2000u);
  for (int i = 0; i < Q.rows(); ++i) {
    const int b = bruteNearest(P, Q.row(i));
    EXPECT_NEAR((P.row(nn[static_cast<size_t>(i)]) - Q.row(i)).norm(), (P.row(b) - Q.row(i)).norm(), 1e-12);
    EXPECT_NEAR(d[static_cast<size_t>(i)], (P.row(b) - Q.row(i)).norm(), 1e-12);
  }
  double single = 0;
  EXPECT_EQ(index.nearest(Vec3(Q.row(0)), &single), nn[0]);
  EXPECT_NEAR(single, d[0], 1e-12);
}

TEST(PointIndex, SingleAndMultiThreadedAgree) {
  const MatrixX3d P = randomPoints(3000, 3), Q = randomPoints(3000, 4);
  PointIndexOptions one;
  one.threads = 1;
  EXPECT_EQ(PointIndex(P, one).nearest(Q), PointIndex(P).nearest(Q));
}

TEST(PointIndex, KnnSortedAndRadiusComplete) {
  const MatrixX3d P = randomPoints(2000, 5);
  const PointIndex index(P);
  const MatrixX3d q = MatrixX3d::Zero(1, 3);
  const KnnResult k = index.knn(q, 10);
  ASSERT_EQ(k.indices.cols(), 10);
  for (int j = 1; j < 10; ++j) EXPECT_LE(k.distances(0, j - 1), k.distances(0, j));
  std::vector<double> dist;
  const auto inside = index.radius(Vec3::Zero(), 0.3, &dist);
  const auto norms = P.rowwise().norm();
  EXPECT_EQ(static_cast<Eigen::Index>(inside.size()), (norms.array() <= 0.3).count());
  for (double x : dist) EXPECT_LE(x, 0.3 + 1e-12);
  EXPECT_EQ(index.knn(q, 5000).indices.cols(), 2000);  // clamped to the point count
}

TEST(PointIndex, RejectsBadInput) {
  EXPECT_THROW(PointIndex(MatrixX3d(0, 3)), InvalidInput);
  MatrixX3d P = randomPoints(10, 6);
  P(3, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(PointIndex{P}, InvalidInput);
  const PointIndex ok(randomPoints(10, 7));
  EXPECT_THROW((void)ok.radius(Vec3::Zero(), -1.0), InvalidInput);
  EXPECT_TRUE(ok.nearest(MatrixX3d(0, 3)).empty());
  // A query whose squared distances would overflow, or not a number: refused, never index -1.
  for (const Vec3& far : {Vec3(1e300, 0, 0), Vec3(0, -1e200, 0), Vec3(std::nan(""), 0, 0)}) {
    EXPECT_THROW((void)ok.nearest(far), InvalidInput);
    EXPECT_THROW((void)ok.radius(far, 1.0), InvalidInput);
    EXPECT_THROW((void)ok.knn(MatrixX3d(far.transpose()), 2), InvalidInput);
  }
  EXPECT_THROW(PointIndex{randomPoints(5, 8) * 1e160}, InvalidInput);
}

}  // namespace mien
