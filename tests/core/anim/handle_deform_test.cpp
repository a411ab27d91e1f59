#include "core/anim/handle_deform.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace mien {
namespace {

const MeshPart& skin() { return test::sampleHead().scene.meshes[0]; }

std::vector<int> farFrom(const MatrixX3d& V, const Vec3& c, double r) {
  std::vector<int> out;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if ((V.row(v).transpose() - c).norm() > r) out.push_back(static_cast<int>(v));
  return out;
}

TEST(HandleDeform, FixedVerticesStayExactlyAndHandlesArriveExactly) {
  const MeshPart& m = skin();
  const int corner = test::sampleLandmark("mouth_corner_L");
  const Vec3 c = m.positions.row(corner);
  const double size = m.positions.colwise().maxCoeff().norm();
  const std::vector<int> fixed = farFrom(m.positions, c, 0.25 * size);
  const HandleDeformer deformer(m.positions, m.faces, {corner}, fixed);
  MatrixX3d target(1, 3);
  target.row(0) = (c + Vec3(0.3, 0.8, 0.1)).transpose();
  const MatrixX3d d = deformer.displacements(target);
  for (int v : fixed) EXPECT_EQ(d.row(v).norm(), 0.0) << v;
  EXPECT_EQ((m.positions.row(corner) + d.row(corner) - target.row(0)).norm(), 0.0);
  // Something between moved, and nothing further than the handle.
  int moved = 0;
  for (int v : deformer.freeVertices()) {
    moved += d.row(v).norm() > 1e-3;
    EXPECT_LE(d.row(v).norm(), d.row(corner).norm() * 1.05) << v;
  }
  EXPECT_GT(moved, 20);
}

TEST(HandleDeform, ARigidMotionOfAllHandlesMovesTheSurfaceRigidly) {
  const MeshPart& m = skin();
  std::mt19937 rng(7);
  std::vector<int> handles;
  std::uniform_int_distribution<int> pick(0, m.vertexCount() - 1);
  while (handles.size() < 12) {
    const int v = pick(rng);
    if (std::find(handles.begin(), handles.end(), v) == handles.end()) handles.push_back(v);
  }
  Affine3 motion = Affine3::Identity();
  motion.rotate(Eigen::AngleAxisd(0.6, Vec3(0.3, 1.0, 0.2).normalized()));
  motion.translation() = Vec3(1.5, -2.0, 0.7);
  MatrixX3d targets(static_cast<Eigen::Index>(handles.size()), 3);
  for (size_t h = 0; h < handles.size(); ++h)
    targets.row(static_cast<Eigen::Index>(h)) = (motion * Vec3(m.positions.row(handles[h]).transpose())).transpose();
  for (DeformOrder order : {DeformOrder::Biharmonic, DeformOrder::Harmonic}) {
    HandleDeformOptions o;
    o.order = order;
    const HandleDeformer deformer(m.positions, m.faces, handles, {}, o);
    const MatrixX3d d = deformer.displacements(targets);
    ASSERT_GT(deformer.freeVertices().size(), static_cast<size_t>(m.vertexCount() / 2));
    double worst = 0.0;
    for (int v : deformer.freeVertices()) {
      const Vec3 p = m.positions.row(v).transpose();
      worst = std::max(worst, (p + Vec3(d.row(v).transpose()) - motion * p).norm());
    }
    EXPECT_LT(worst, 1e-9) << static_cast<int>(order);
    // Pure linear editing cannot: it shears the surface between the handles.
    o.keepRigid = false;
    const MatrixX3d linear = HandleDeformer(m.positions, m.faces, handles, {}, o).displacements(targets);
    double linearWorst = 0.0;
    for (int v : deformer.freeVertices()) {
      const Vec3 p = m.positions.row(v).transpose();
      linearWorst = std::max(linearWorst, (p + Vec3(linear.row(v).transpose()) - motion * p).norm());
    }
    EXPECT_GT(linearWorst, 0.1);
  }
}

// On a flat sheet pulled up at its centre with the border held, the biharmonic surface is smooth: it
// falls monotonically from the handle, is flat-topped (no cusp, unlike the harmonic one) and has the
// least thin-plate energy.
TEST(HandleDeform, BiharmonicEditingIsSmooth) {
  const int n = 40;
  const MeshPart grid = test::gridQuads(n);
  const int centre = (n / 2) * (n + 1) + n / 2;
  std::vector<int> border;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n) border.push_back(j * (n + 1) + i);
  MatrixX3d target(1, 3);
  target.row(0) = grid.positions.row(centre) + Eigen::RowVector3d(0, 0, 0.2);
  HandleDeformOptions bi, harm;
  harm.order = DeformOrder::Harmonic;
  const MatrixX3d db = deformWithHandles(grid.positions, grid.faces, {centre}, target, border, bi);
  const MatrixX3d dh = deformWithHandles(grid.positions, grid.faces, {centre}, target, border, harm);
  // Along the row through the handle: monotone from the handle to the border, no overshoot.
  for (int i = n / 2; i < n; ++i) {
    const int v = (n / 2) * (n + 1) + i;
    EXPECT_GE(db(v, 2), db(v + 1, 2) - 1e-12) << i;
    EXPECT_GE(db(v + 1, 2), -1e-12);
  }
  const int ring = centre + 1;
  EXPECT_GT(db(ring, 2) / 0.2, 0.97);               // flat top
  EXPECT_LT(dh(ring, 2) / 0.2, db(ring, 2) / 0.2);  // the membrane has a cusp
  // Thin-plate energy (second differences) of the biharmonic field is the lowest.
  auto bending = [&](const MatrixX3d& d) {
    double e = 0.0;
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) {
        const int v = j * (n + 1) + i;
        const double lap = d(v - 1, 2) + d(v + 1, 2) + d(v - n - 1, 2) + d(v + n + 1, 2) - 4.0 * d(v, 2);
        e += lap * lap;
      }
    return e;
  };
  EXPECT_LT(bending(db), bending(dh));
  EXPECT_EQ(db.col(0).norm() + db.col(1).norm(), 0.0);  // a vertical pull stays vertical on a flat sheet
}

TEST(HandleDeform, OnlyTheRegionAndThePiecesTouchedMove) {
  // Two sheets side by side: a handle on the first never moves the second.
  MeshPart a = test::gridQuads(10);
  const int na = a.vertexCount();
  MatrixX3d V(2 * na, 3);
  V.topRows(na) = a.positions;
  V.bottomRows(na) = a.positions.rowwise() + Eigen::RowVector3d(2.0, 0.0, 0.0);
  PolygonList F = a.faces;
  for (int f = 0; f < a.faces.size(); ++f) {
    std::vector<int> face(a.faces.face(f).begin(), a.faces.face(f).end());
    for (int& v : face) v += na;
    F.add(face);
  }
  std::vector<int> region;
  for (int v = 0; v < na; ++v)
    if (V(v, 0) < 0.75) region.push_back(v);
  for (int v = na; v < 2 * na; ++v) region.push_back(v);  // the other piece may move, but nothing pulls it
  HandleDeformOptions o;
  o.region = region;
  const int handle = 5 * 11 + 3;
  MatrixX3d target(1, 3);
  target.row(0) = V.row(handle) + Eigen::RowVector3d(0.0, 0.0, 0.3);
  const HandleDeformer deformer(V, F, {handle}, {}, o);
  const MatrixX3d d = deformer.displacements(target);
  for (int v = 0; v < 2 * na; ++v) {
    const bool inRegion = std::find(region.begin(), region.end(), v) != region.end();
    if (!inRegion || v >= na) {
      EXPECT_EQ(d.row(v).norm(), 0.0) << v;
    }
  }
  EXPECT_GT(d(handle + 1, 2), 0.05);
  for (int v : deformer.freeVertices()) EXPECT_LT(v, na);
}

TEST(HandleDeform, RefusesBadInput) {
  const MeshPart grid = test::gridQuads(4);
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {}, {}), InvalidInput);
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {99}, {}), InvalidInput);
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {-1}, {}), InvalidInput);
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {3, 3}, {}), InvalidInput);
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {3}, {100}), InvalidInput);
  HandleDeformOptions o;
  o.region = {1, 2, 500};
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {3}, {}, o), InvalidInput);
  MatrixX3d bad = grid.positions;
  bad(2, 1) = std::nan("");
  EXPECT_THROW(HandleDeformer(bad, grid.faces, {3}, {}), InvalidInput);
  const HandleDeformer d(grid.positions, grid.faces, {3, 7}, {0});
  EXPECT_THROW((void)d.displacements(MatrixX3d::Zero(1, 3)), InvalidInput);
  MatrixX3d t = MatrixX3d::Zero(2, 3);
  t(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)d.displacements(t), InvalidInput);
  Progress cancelled;
  cancelled.cancel();
  EXPECT_THROW(HandleDeformer(grid.positions, grid.faces, {3}, {}, {}, &cancelled), Cancelled);
}

TEST(HandleDeform, BestRigidMotionRecoversAMotionAndFallsBackToTranslation) {
  MatrixX3d P(4, 3);
  P << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Affine3 m = Affine3::Identity();
  m.rotate(Eigen::AngleAxisd(1.0, Vec3(1, 2, 3).normalized()));
  m.translation() = Vec3(3, 2, 1);
  MatrixX3d Q(4, 3);
  for (int i = 0; i < 4; ++i) Q.row(i) = (m * Vec3(P.row(i).transpose())).transpose();
  EXPECT_LT((bestRigidMotion(P, Q).matrix() - m.matrix()).norm(), 1e-12);
  // Collinear points: translation only.
  MatrixX3d L(3, 3), L2(3, 3);
  L << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  L2 = L.rowwise() + Eigen::RowVector3d(0, 1, 0);
  const Affine3 t = bestRigidMotion(L, L2);
  EXPECT_LT((t.linear() - Mat3::Identity()).norm(), 1e-15);
  EXPECT_LT((t.translation() - Vec3(0, 1, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace mien
