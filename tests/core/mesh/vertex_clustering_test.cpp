#include "core/mesh/vertex_clustering.h"

#include "core/base/errors.h"
#include "core/sample/sample_head.h"

#include <gtest/gtest.h>

namespace mien {

TEST(VertexClustering, ProxyIsSmallValidAndCoversTheMesh) {
  SampleHeadOptions o;
  o.vertices = 200000;
  o.eyeballs = o.expressions = o.rig = false;
  const MeshPart m = makeSampleHead(o).scene.meshes[0];
  const MatrixX3i T = m.faces.triangulate();
  const ClusteredMesh c = clusterVertices(m.positions, T, 20000);
  EXPECT_LT(c.triangles.rows(), 40000);
  EXPECT_GT(c.triangles.rows(), 8000);
  EXPECT_GE(c.triangles.minCoeff(), 0);
  EXPECT_LT(c.triangles.maxCoeff(), c.positions.rows());
  Box3 a, b;
  for (Eigen::Index i = 0; i < m.positions.rows(); ++i) a.extend(m.positions.row(i).transpose());
  for (Eigen::Index i = 0; i < c.positions.rows(); ++i) b.extend(c.positions.row(i).transpose());
  EXPECT_LT((a.min - b.min).norm(), 0.02 * a.diagonal());
  EXPECT_LT((a.max - b.max).norm(), 0.02 * a.diagonal());
  for (Eigen::Index t = 0; t < c.triangles.rows(); ++t) {  // no collapsed triangles
    EXPECT_NE(c.triangles(t, 0), c.triangles(t, 1));
    EXPECT_NE(c.triangles(t, 1), c.triangles(t, 2));
  }
}

TEST(VertexClustering, SmallMeshesPassThroughAndBadIndicesThrow) {
  MatrixX3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  MatrixX3i T(1, 3);
  T << 0, 1, 2;
  const ClusteredMesh c = clusterVertices(V, T, 1000);
  EXPECT_EQ(c.triangles, T);
  T(0, 2) = 5;
  EXPECT_THROW(clusterVertices(V, T, 1000), InvalidInput);
}

}  // namespace mien
