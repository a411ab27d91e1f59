#include "core/mesh/face_mesh.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace mien {

TEST(FaceMesh, KeepsVertexOrderAndQuads) {
  const MeshPart cube = test::cubeQuads();
  const FaceMesh m(cube.positions, cube.faces);
  EXPECT_EQ(m.vertexCount(), 8);
  EXPECT_EQ(m.faceCount(), 6);
  EXPECT_EQ(m.edgeCount(), 12);
  EXPECT_TRUE(m.positions().isApprox(cube.positions));
  EXPECT_EQ(m.polygons(), cube.faces);
  EXPECT_EQ(m.triangles().rows(), 12);
  EXPECT_TRUE(m.rejectedFaces().empty());
}

TEST(FaceMesh, NormalsPointOutwardOnClosedCube) {
  const MeshPart cube = test::cubeQuads();
  const FaceMesh m(cube.positions, cube.faces);
  const MatrixX3d N = m.vertexNormals();
  const Vec3 c(0.5, 0.5, 0.5);
  for (int v = 0; v < 8; ++v) {
    EXPECT_NEAR(N.row(v).norm(), 1.0, 1e-12);
    EXPECT_GT(N.row(v).dot(m.position(v) - c), 0.0);
  }
}

TEST(FaceMesh, BoundsEdgesComponentsBoundary) {
  const MeshPart g = test::gridQuads(4);
  const FaceMesh m(g.positions, g.faces);
  EXPECT_NEAR(m.bounds().diagonal(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.meanEdgeLength(), 0.25, 1e-12);
  int count = 0;
  const auto comp = m.connectedComponents(&count);
  EXPECT_EQ(count, 1);
  const auto loops = m.boundaryLoops();
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 16u);
  EXPECT_TRUE(m.isBoundaryVertex(0));
  EXPECT_FALSE(m.isBoundaryVertex(6));
}

TEST(FaceMesh, OneRingIsOrderedCounterClockwise) {
  const MeshPart g = test::gridQuads(2);  // centre vertex 4 has neighbours 1, 5, 7, 3
  const FaceMesh m(g.positions, g.faces);
  const auto ring = m.oneRing(4);
  ASSERT_EQ(ring.size(), 4u);
  const std::set<int> expected{1, 3, 5, 7};
  EXPECT_EQ(std::set<int>(ring.begin(), ring.end()), expected);
  // Counter-clockwise seen from +z: consecutive neighbours turn left around the centre.
  for (size_t k = 0; k < ring.size(); ++k) {
    const Vec3 a = m.position(ring[k]) - m.position(4), b = m.position(ring[(k + 1) % ring.size()]) - m.position(4);
    EXPECT_GT(a.cross(b).z(), 0.0);
  }
  EXPECT_THROW((void)m.oneRing(99), InvalidInput);
}

TEST(FaceMesh, SeparateComponentsAreCounted) {
  MeshPart a = test::cubeQuads();
  MatrixX3d V(16, 3);
  V << a.positions, (a.positions.array() + 5.0).matrix();
  PolygonList F = a.faces;
  for (int f = 0; f < a.faces.size(); ++f) {
    std::vector<int> c;
    for (int v : a.faces.face(f)) c.push_back(v + 8);
    F.add(c);
  }
  const FaceMesh m(V, F);
  int count = 0;
  const auto comp = m.connectedComponents(&count);
  EXPECT_EQ(count, 2);
  EXPECT_NE(comp[0], comp[8]);
}

TEST(FaceMesh, NonManifoldFaceIsKeptAsideNotLost) {
  // Three triangles on one edge: OpenMesh takes two, the third is kept in rejectedFaces.
  MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  PolygonList F;
  F.add({0, 1, 2});
  F.add({1, 0, 3});
  F.add({0, 1, 4});
  const FaceMesh m(V, F);
  EXPECT_EQ(m.faceCount() + static_cast<int>(m.rejectedFaces().size()), 3);
  EXPECT_FALSE(m.rejectedFaces().empty());
  EXPECT_EQ(m.polygons().size(), 3);
  EXPECT_EQ(m.triangles().rows(), 3);
}

TEST(FaceMesh, BadIndicesThrow) {
  MatrixX3d V(3, 3);
  V.setZero();
  PolygonList F;
  F.add({0, 1, 3});
  EXPECT_THROW(FaceMesh(V, F), InvalidInput);
  PolygonList G;
  G.add({0, -1, 2});
  EXPECT_THROW(FaceMesh(V, G), InvalidInput);
}

TEST(FaceMesh, SetPositionsChecksSize) {
  const MeshPart cube = test::cubeQuads();
  FaceMesh m(cube.positions, cube.faces);
  MatrixX3d moved = cube.positions.array() + 1.0;
  m.setPositions(moved);
  EXPECT_TRUE(m.positions().isApprox(moved));
  EXPECT_THROW(m.setPositions(MatrixX3d::Zero(3, 3)), InvalidInput);
  const FaceMesh copy = m;
  EXPECT_TRUE(copy.positions().isApprox(moved));
}

}  // namespace mien
