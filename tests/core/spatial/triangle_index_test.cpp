#include "core/spatial/triangle_index.h"

#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/mesh/face_mesh.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
double bruteDistance(const MatrixX3d& V, const MatrixX3i& F, const Vec3& q) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    Vec3 bary;
    const Vec3 p = closestPointOnTriangle(q, V.row(F(t, 0)), V.row(F(t, 1)), V.row(F(t, 2)), bary);
    best = std::min(best, (p - q).norm());
  }
  return best;
}
}  // namespace

TEST(TriangleIndex, ClosestPointMatchesBruteForce) {
  const MeshPart s = test::uvSphere(16, 24);
  const MatrixX3i F = s.faces.triangulate();
  const TriangleIndex index(s.positions, F);
  Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    const Vec3 q(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const SurfaceHit h = index.closestPoint(q);
    EXPECT_NEAR(h.distance, bruteDistance(s.positions, F, q), 1e-12);
    EXPECT_TRUE(index.position(h.point).isApprox(h.position, 1e-12));
    EXPECT_NEAR(h.point.bary.sum(), 1.0, 1e-12);
    EXPECT_GE(h.point.bary.minCoeff(), -1e-12);
  }
}

TEST(TriangleIndex, RaycastHitsFrontSurface) {
  const MeshPart s = test::uvSphere(16, 24);
  const TriangleIndex index(s.positions, s.faces.triangulate());
  const auto hit = index.raycast(Vec3(0, 0, 5), Vec3(0, 0, -1));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->position.z(), 1.0, 0.02);
  EXPECT_NEAR(hit->distance, 4.0, 0.02);
  EXPECT_FALSE(index.raycast(Vec3(0, 0, 5), Vec3(0, 0, 1)).has_value());
  EXPECT_FALSE(index.raycast(Vec3(3, 3, 5), Vec3(0, 0, -1)).has_value());
  EXPECT_FALSE(index.raycast(Vec3(0, 0, 5), Vec3::Zero()).has_value());
}

TEST(TriangleIndex, RejectsBadInput) {
  EXPECT_THROW(TriangleIndex(MatrixX3d::Zero(3, 3), MatrixX3i(0, 3)), InvalidInput);
  MatrixX3i F(1, 3);
  F << 0, 1, 5;
  EXPECT_THROW(TriangleIndex(MatrixX3d::Zero(3, 3), F), InvalidInput);
}

TEST(TriangleIndex, ClosestPointOnTriangleRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  Vec3 bary;
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-1, -1, 0), a, b, c, bary).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.25, 0.25, 3), a, b, c, bary).isApprox(Vec3(0.25, 0.25, 0)));
  EXPECT_TRUE(bary.isApprox(Vec3(0.5, 0.25, 0.25)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(1, 1, 0), a, b, c, bary).isApprox(Vec3(0.5, 0.5, 0)));
}

}  // namespace mien
