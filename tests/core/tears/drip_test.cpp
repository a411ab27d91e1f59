// The dripping tear (Lin 2011 §3.3.1): the printed formula at sample parameters, a closed, outward-facing
// drop with no non-finite vertex at any time, whose sheet is the formula's, and which stretches and
// falls as t grows; bad parameters refused.
#include "core/tears/drip.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace mien {

TEST(Drip, TheFormulaAsPrinted) {
  DripOptions o;
  o.alpha = 0.8;
  o.beta = 1.7;
  o.lambda = 2.5;
  for (const double t : {0.3, 1.0, 2.2})
    for (const double u : {0.1, 0.6, 1.2})
      for (const double v : {0.0, 1.0, 4.0}) {
        const Vec3 p = dripFormula(u, v, t, o);
        EXPECT_NEAR(p.x(), 0.8 * std::sin(u) * std::cos(v) / (t * std::cos(u)), 1e-14);
        EXPECT_NEAR(p.y(), 0.8 * std::sin(u) * std::sin(v) / (t * std::cos(u)), 1e-14);
        EXPECT_NEAR(p.z(), 1.7 * t * std::cos(u) + 2.5 * t, 1e-14);
      }
}

TEST(Drip, TheDropIsClosedOutwardFiniteAndItsLowerPartIsTheFormulas) {
  DripOptions o;
  for (const double t : {-1.0, 0.0, 1e-9, 0.05, 0.3, 1.0, 4.0, 50.0, std::numeric_limits<double>::infinity()}) {
    const MeshPart m = dripMesh(t, o);
    ASSERT_TRUE(m.positions.allFinite()) << t;
    // Watertight and consistently oriented: every directed edge once, its reverse once.
    std::map<std::pair<int, int>, int> edges;
    for (int f = 0; f < m.faces.size(); ++f) {
      const auto c = m.faces.face(f);
      for (size_t k = 0; k < c.size(); ++k) ++edges[{c[k], c[(k + 1) % c.size()]}];
    }
    for (const auto& [e, n] : edges) {
      EXPECT_EQ(n, 1) << t;
      EXPECT_EQ(edges.count({e.second, e.first}), 1u) << t;
    }
    EXPECT_GT(test::signedVolume(m), 0.0) << t;  // normals point out
  }
  // The lower part is the printed sheet: each of its vertices is the formula at its (u, v), at t = 1.
  const MeshPart m = dripMesh(1.0, o);
  EXPECT_LT((Vec3(m.positions.row(0)) - dripFormula(0.0, 0.0, 1.0, o)).norm(), 1e-12);
  for (int i = 1; i <= o.rings; ++i)
    for (int k = 0; k < o.segments; k += 5) {
      const Vec3 want = dripFormula(o.uMax * i / o.rings, 2.0 * std::numbers::pi * k / o.segments, 1.0, o);
      EXPECT_LT((Vec3(m.positions.row(1 + (i - 1) * o.segments + k)) - want).norm(), 1e-12) << i << " " << k;
    }
  // The tip is the lowest point (largest z: z runs down the fall).
  EXPECT_NEAR(m.positions.col(2).maxCoeff(), m.positions(0, 2), 1e-12);
}

TEST(Drip, StretchesAndFallsAsTimeGoesOn) {
  DripOptions o;
  double lastWidth = std::numeric_limits<double>::infinity(), lastAspect = 0.0, lastTip = -1.0;
  for (const double t : {0.5, 1.0, 1.5, 2.0}) {
    const MeshPart m = dripMesh(t, o);
    const double width = 2.0 * m.positions.leftCols(2).rowwise().norm().maxCoeff();
    const double height = m.positions.col(2).maxCoeff() - m.positions.col(2).minCoeff();
    EXPECT_LT(width, lastWidth) << t;
    EXPECT_GT(height / width, lastAspect) << t;
    EXPECT_GT(m.positions(0, 2), lastTip) << t;  // further down
    lastWidth = width;
    lastAspect = height / width;
    lastTip = m.positions(0, 2);
  }
}

TEST(Drip, BadParametersAreRefused) {
  const auto refused = [](DripOptions o) { EXPECT_THROW((void)dripMesh(1.0, o), InvalidInput); };
  DripOptions o;
  o.alpha = 0;
  refused(o);
  o = {};
  o.beta = -1;
  refused(o);
  o = {};
  o.lambda = -0.5;
  refused(o);
  o = {};
  o.uMax = std::numbers::pi / 2;
  refused(o);
  o = {};
  o.segments = 2;
  refused(o);
  o = {};
  o.rings = 1;
  refused(o);
  o = {};
  o.minT = 0;
  refused(o);
}

}  // namespace mien
