#include "core/transfer/displacement_field.h"

#include "core/base/errors.h"

#include <gtest/gtest.h>

namespace mien {

TEST(DisplacementField, ReproducesTheLandmarksAndTheirAffinePart) {
  MatrixX3d c(6, 3), d(6, 3);
  c << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0.5, 0.2, 0.9;
  for (Eigen::Index i = 0; i < 6; ++i) d.row(i) = Eigen::RowVector3d(0.1, -0.2, 0.3) + 0.5 * c.row(i);
  const DisplacementField f(c, d);
  for (Eigen::Index i = 0; i < 6; ++i) EXPECT_LT((f(c.row(i).transpose()).transpose() - d.row(i)).norm(), 1e-9);
  const Vec3 p(0.3, 0.7, -0.4);
  EXPECT_LT((f(p) - (Vec3(0.1, -0.2, 0.3) + 0.5 * p)).norm(), 1e-9);  // affine fields are kept exactly
}

// Two landmarks on one point (a coarse target where two names snap to the same vertex) used to make the
// thin-plate system singular and the fit fail.
TEST(DisplacementField, LandmarksOnOnePointCountAsOne) {
  MatrixX3d c(6, 3), d(6, 3);
  c << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 0;
  d << 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.2, 0, 0;  // the twin of (1,0,0) says 0.2; together 0.1
  const DisplacementField f(c, d);
  EXPECT_NEAR(f(Vec3(1, 0, 0)).x(), 0.1, 1e-9);
  MatrixX3d same(4, 3);
  same << 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0;
  EXPECT_THROW(DisplacementField(same, MatrixX3d::Zero(4, 3)), InvalidInput);  // two distinct points are too few
}

}  // namespace mien
