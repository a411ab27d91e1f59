#include "core/mesh/polygons.h"

#include <gtest/gtest.h>

namespace mien {

TEST(PolygonList, FanTriangulationKeepsFaceAndCornerMaps) {
  PolygonList p;
  p.add({0, 1, 2, 3});
  p.add({3, 2, 4});
  p.add({5, 6, 7, 8, 9});
  EXPECT_EQ(p.size(), 3);
  EXPECT_EQ(p.corners(), 12);
  EXPECT_FALSE(p.triangular());
  std::vector<int> toFace;
  MatrixX3i toCorner;
  const MatrixX3i T = p.triangulate(&toFace, &toCorner);
  ASSERT_EQ(T.rows(), 2 + 1 + 3);
  EXPECT_EQ(T.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(T.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(toFace, (std::vector<int>{0, 0, 1, 2, 2, 2}));
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.indices[static_cast<size_t>(toCorner(t, k))], T(t, k));
}

TEST(PolygonList, FromTrianglesRoundTrip) {
  MatrixX3i F(2, 3);
  F << 0, 1, 2, 2, 1, 3;
  const PolygonList p = PolygonList::fromTriangles(F);
  EXPECT_TRUE(p.triangular());
  EXPECT_EQ(p.triangulate(), F);
}

TEST(PolygonList, ConnectedComponentsJoinVerticesSharingAFace) {
  PolygonList p;
  p.add({0, 1, 2, 3});  // one quad ...
  p.add({3, 2, 4});     // ... and a triangle on its edge: one part
  p.add({6, 7, 8});     // a second part; vertex 5 lies in no face
  int count = 0;
  const std::vector<int> c = connectedComponents(p, 9, &count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(c, (std::vector<int>{0, 0, 0, 0, 0, 1, 2, 2, 2}));
  EXPECT_EQ(connectedComponents(PolygonList{}, 2, &count), (std::vector<int>{0, 1}));
  EXPECT_EQ(count, 2);
  EXPECT_TRUE(connectedComponents(PolygonList{}, 0).empty());
}

}  // namespace mien
