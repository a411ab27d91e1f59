#include "core/mesh/cleanup.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <limits>

namespace mien {

namespace {
// A big sphere plus a small dangling triangle, a duplicate vertex, an unused vertex.
struct Messy {
  MatrixX3d V;
  PolygonList F;
  int danglingFirst = 0;
};
Messy messy() {
  const MeshPart s = test::uvSphere(20, 32);
  Messy m;
  const auto n = s.positions.rows();
  m.V.resize(n + 4, 3);
  m.V.topRows(n) = s.positions;
  m.V.row(n) << 5, 5, 5;
  m.V.row(n + 1) << 5.1, 5, 5;
  m.V.row(n + 2) << 5, 5.1, 5;
  m.V.row(n + 3) << 9, 9, 9;  // unused
  m.F = s.faces;
  m.F.add({static_cast<int>(n), static_cast<int>(n + 1), static_cast<int>(n + 2)});
  m.danglingFirst = static_cast<int>(n);
  return m;
}
}  // namespace

TEST(Cleanup, CleanMeshHasNoProblems) {
  const MeshPart s = test::uvSphere(8, 12);
  const CleanupReport r = inspectMesh(s.positions, s.faces);
  EXPECT_TRUE(r.problems().empty()) << r.problems().front();
  EXPECT_EQ(r.components, 1);
}

TEST(Cleanup, ReportsEveryKindOfProblem) {
  Messy m = messy();
  m.V.row(3) = m.V.row(2);  // an exact duplicate
  m.V(5, 0) = std::numeric_limits<double>::quiet_NaN();
  m.F.add({0, 0, 1});  // repeated corner
  const CleanupReport r = inspectMesh(m.V, m.F);
  EXPECT_EQ(r.nonFiniteVertices, std::vector<int>{5});
  EXPECT_GE(r.duplicateVertices, 1);
  EXPECT_FALSE(r.degenerateFaces.empty());
  EXPECT_EQ(r.danglingComponents, 1);
  EXPECT_EQ(r.danglingVertices, 3);
  EXPECT_EQ(r.isolatedVertices, 1);
  EXPECT_GE(r.problems().size(), 5u);
}

TEST(Cleanup, NonManifoldEdgeIsReported) {
  MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  PolygonList F;
  F.add({0, 1, 2});
  F.add({1, 0, 3});
  F.add({0, 1, 4});
  EXPECT_EQ(inspectMesh(V, F).nonManifoldEdges, 1);
}

TEST(Cleanup, RemovesDanglingPiecesWithIndexMaps) {
  const Messy m = messy();
  const CleanupResult r = cleanMesh(m.V, m.F);
  EXPECT_EQ(r.positions.rows(), m.danglingFirst);
  EXPECT_EQ(r.faces.size(), m.F.size() - 1);
  for (size_t i = 0; i < r.newToOld.size(); ++i) {
    EXPECT_EQ(r.oldToNew[static_cast<size_t>(r.newToOld[i])], static_cast<int>(i));
    EXPECT_TRUE(r.positions.row(static_cast<Eigen::Index>(i)).isApprox(m.V.row(r.newToOld[i])));
  }
  EXPECT_EQ(r.oldToNew[static_cast<size_t>(m.danglingFirst)], -1);
  EXPECT_TRUE(inspectMesh(r.positions, r.faces).problems().empty());
}

TEST(Cleanup, WeldsExactDuplicatesAndMapsThem) {
  // Two quads sharing an edge through duplicated vertices.
  MatrixX3d V(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0;
  PolygonList F;
  F.add({0, 1, 2, 3});
  F.add({4, 5, 6, 7});
  CleanupOptions o;
  o.removeDangling = false;
  const CleanupResult r = cleanMesh(V, F, o);
  EXPECT_EQ(r.positions.rows(), 6);
  EXPECT_EQ(r.oldToNew[4], r.oldToNew[1]);
  EXPECT_EQ(r.oldToNew[7], r.oldToNew[2]);
  EXPECT_EQ(r.before.duplicateVertices, 2);
}

TEST(Cleanup, OutOfRangeIndexThrows) {
  MatrixX3d V = MatrixX3d::Zero(3, 3);
  PolygonList F;
  F.add({0, 1, 7});
  EXPECT_THROW(inspectMesh(V, F), InvalidInput);
  EXPECT_THROW(cleanMesh(V, F), InvalidInput);
}

}  // namespace mien
