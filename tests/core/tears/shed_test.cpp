// The shedding tear (Lin 2011 §3.3.2) on the sample head: the path runs down, the body is closed and
// outward, it never enters the skin at any frame, the covered part grows as h = s + c·t, roughness only
// raises and is reproducible, the tear follows the skin's blend shapes, bad input is refused.
#include "core/tears/shed.h"

#include "core/base/errors.h"
#include "core/sample/sample_head.h"
#include "core/spatial/triangle_index.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <map>

namespace mien {

namespace {
const SampleHead& head() { return test::sampleHead(); }
int landmark(const char* name) { return test::sampleLandmark(name); }
}  // namespace

TEST(ShedTear, ThePathRunsDownFromTheEye) {
  const MeshPart& skin = head().scene.meshes[0];
  const int start = landmark("eyelid_lower_L");
  ASSERT_GE(start, 0);
  const std::vector<int> path = tearPath(skin, start, Vec3::UnitY(), 1e9);
  ASSERT_GT(path.size(), 5u);
  EXPECT_EQ(path.front(), start);
  const std::vector<std::vector<int>> next = vertexNeighbours(skin.faces, skin.vertexCount());
  for (size_t k = 1; k < path.size(); ++k) {
    EXPECT_LT(skin.positions(path[k], 1), skin.positions(path[k - 1], 1));
    const auto& nk = next[static_cast<size_t>(path[k - 1])];
    EXPECT_NE(std::find(nk.begin(), nk.end(), path[k]), nk.end());
  }
  // At its end no neighbour is lower: a low point of the surface.
  for (int w : next[static_cast<size_t>(path.back())]) EXPECT_GE(skin.positions(w, 1), skin.positions(path.back(), 1));
  // A shorter limit stops it earlier.
  const std::vector<int> short_ = tearPath(skin, start, Vec3::UnitY(), 2.0);
  EXPECT_LT(short_.size(), path.size());
}

TEST(ShedTear, ClosedOutwardAndNeverInsideTheSkinAtAnyFrame) {
  const MeshPart& skin = head().scene.meshes[0];
  const ShedTear tear = buildShedTear(skin, landmark("eyelid_lower_L"));
  ASSERT_GT(tear.base.vertexCount(), 50);
  const MatrixX3i triangles = skin.faces.triangulate();
  const TriangleIndex surface(skin.positions, triangles);
  for (const double covered : {0.0, 0.1, 0.35, 0.7, 1.0}) {
    const MeshPart m = shedTearMesh(tear, skin.positions, covered);
    ASSERT_TRUE(m.positions.allFinite());
    std::map<std::pair<int, int>, int> edges;
    for (int f = 0; f < m.faces.size(); ++f) {
      const auto c = m.faces.face(f);
      for (size_t k = 0; k < c.size(); ++k) ++edges[{c[k], c[(k + 1) % c.size()]}];
    }
    for (const auto& [e, count] : edges) {
      ASSERT_EQ(count, 1) << covered;
      ASSERT_EQ(edges.count({e.second, e.first}), 1u) << covered;
    }
    if (covered > 0.0) {
      EXPECT_GT(test::signedVolume(m), 0.0) << covered;
    }
    // Clearance: every vertex on the outer side of the skin's surface.
    double least = std::numeric_limits<double>::max();
    for (Eigen::Index i = 0; i < m.vertexCount(); ++i) {
      const Vec3 p = m.positions.row(i).transpose();
      const SurfaceHit hit = surface.closestPoint(p);
      // The side: against the hit triangle's normal.
      const Eigen::RowVector3i tri = triangles.row(hit.point.face);
      const Vec3 a = skin.positions.row(tri[0]), b = skin.positions.row(tri[1]), c = skin.positions.row(tri[2]);
      const Vec3 faceNormal = (b - a).cross(c - a).normalized();
      const double side = (p - hit.position).dot(faceNormal);
      least = std::min(least, side);
    }
    EXPECT_GE(least, -1e-9) << "covered " << covered;
  }
}

TEST(ShedTear, TheCoveredPartGrowsAsSPlusCTime) {
  const MeshPart& skin = head().scene.meshes[0];
  ShedOptions o;
  o.s = 0.1;
  o.c = 0.4;
  const ShedTear tear = buildShedTear(skin, landmark("eyelid_lower_L"), o);
  EXPECT_DOUBLE_EQ(coveredDrop(o, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(coveredDrop(o, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(coveredDrop(o, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(coveredDrop(o, -5.0), 0.0);
  const Eigen::Index n = tear.base.vertexCount();
  int last = -1;
  for (const double t : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5}) {
    const double h = coveredDrop(o, t);
    const MeshPart m = shedTearMesh(tear, skin.positions, h);
    // Water where the drop is within h of the path's drop; the rest folded into one point.
    int water = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool inside = tear.drop[static_cast<size_t>(i)] <= h * tear.pathDrop;
      water += inside ? 1 : 0;
      if (inside) {
        EXPECT_GE((m.positions.row(n + i) - m.positions.row(i)).norm(), 0.0);
      } else {
        EXPECT_EQ(m.positions.row(i), m.positions.row(n + i));  // folded: base and top in one point
      }
    }
    EXPECT_GT(water, last) << t;
    last = water;
  }
  EXPECT_EQ(last, n);  // all of it by the end
}

TEST(ShedTear, RoughnessOnlyRaisesIsSmoothedAndReproducible) {
  const MeshPart& skin = head().scene.meshes[0];
  ShedOptions o;
  o.roughPercent = 30;
  const ShedTear a = buildShedTear(skin, landmark("eyelid_lower_L"), o), b = buildShedTear(skin, landmark("eyelid_lower_L"), o);
  EXPECT_EQ(a.roughness, b.roughness);
  const auto raised = std::count(a.raised.begin(), a.raised.end(), 1);
  EXPECT_NEAR(static_cast<double>(raised), 0.3 * static_cast<double>(a.base.vertexCount()), 1.0);
  double peak = 0.0;
  for (double r : a.roughness) {
    EXPECT_GE(r, 0.0);
    peak = std::max(peak, r);
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LE(peak, 0.6 * a.thickness * 1.5);  // smoothed: no taller than the raises (allowing the fit's overshoot)
  o.seed = 2;
  EXPECT_NE(buildShedTear(skin, landmark("eyelid_lower_L"), o).roughness, a.roughness);
}

TEST(ShedTear, FollowsTheSkinsBlendShapes) {
  const MeshPart& skin = head().scene.meshes[0];
  const ShedTear tear = buildShedTear(skin, landmark("eyelid_lower_L"));
  const MorphTarget& smile = skin.morphTargets.front();
  const MatrixX3d moved = skin.positions + smile.deltas;
  const MeshPart rest = shedTearMesh(tear, skin.positions, 1.0), posed = shedTearMesh(tear, moved, 1.0);
  const MatrixX3d baseShift = tear.parents * smile.deltas;
  const Eigen::Index n = tear.base.vertexCount();
  // The base moves with the skin under it (its lift follows the normals, which change little).
  EXPECT_LT((posed.positions.topRows(n) - rest.positions.topRows(n) - baseShift).cwiseAbs().maxCoeff(), 0.05 * tear.thickness);
  EXPECT_THROW((void)shedTearMesh(tear, skin.positions.topRows(10), 1.0), InvalidInput);
}

TEST(ShedTear, ATracedStripIsAsWideAsAskedAndTapersAtTheStart) {
  const MeshPart& skin = head().scene.meshes[0];
  const int start = landmark("eyelid_lower_L");
  const double diagonal = (skin.positions.colwise().maxCoeff() - skin.positions.colwise().minCoeff()).norm();
  // The farthest base vertex from the path's polyline, over base vertices whose drop is in [lo, hi) of
  // the path's.
  const auto spread = [&](const ShedTear& t, double lo, double hi) {
    double most = 0.0;
    for (Eigen::Index v = 0; v < t.base.vertexCount(); ++v) {
      const double d = t.drop[static_cast<size_t>(v)] / t.pathDrop;
      if (d < lo || d >= hi) continue;
      const Vec3 p = t.base.positions.row(v).transpose();
      double best = std::numeric_limits<double>::max();
      for (size_t k = 0; k + 1 < t.path.size(); ++k) {
        const Vec3 a = skin.positions.row(t.path[k]).transpose(), b = skin.positions.row(t.path[k + 1]).transpose();
        const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + u * (b - a))).norm());
      }
      most = std::max(most, best);
    }
    return most;
  };
  ShedOptions narrow, wide;
  narrow.width = 0.002;
  narrow.taper = 0.0;
  wide.width = 0.03;
  wide.taper = 0.0;
  const ShedTear n = buildShedTear(skin, start, narrow), w = buildShedTear(skin, start, wide);
  EXPECT_LT(n.base.faces.size(), w.base.faces.size() / 2);
  EXPECT_LT(spread(n, 0.1, 0.9), 0.5 * spread(w, 0.1, 0.9));
  EXPECT_GT(spread(w, 0.1, 0.9), 0.8 * wide.width * diagonal);  // the wide one is as wide as asked
  // Narrow or not, the strip runs the whole path.
  EXPECT_EQ(n.pathBase.size(), n.path.size());
  // Tapered: thinner by the lid than halfway down.
  ShedOptions tapered = wide;
  tapered.taper = 0.5;
  const ShedTear t = buildShedTear(skin, start, tapered);
  EXPECT_LT(spread(t, 0.0, 0.08), 0.7 * spread(t, 0.5, 0.9));
  EXPECT_LT(spread(t, 0.0, 0.08), 0.7 * spread(w, 0.0, 0.08));
  // Still one closed, outward body, thinning to a third of its height on the outline.
  const MeshPart m = shedTearMesh(t, skin.positions, 1.0);
  EXPECT_GT(test::signedVolume(m), 0.0);
  const Eigen::Index nb = t.base.vertexCount();
  const double most = *std::max_element(t.roughness.begin(), t.roughness.end());
  std::vector<char> onOutline(static_cast<size_t>(nb), 0);
  for (const auto& [a, b] : t.outline) onOutline[static_cast<size_t>(a)] = onOutline[static_cast<size_t>(b)] = 1;
  double interior = 0.0;
  for (Eigen::Index v = 0; v < nb; ++v) {
    const double height = (m.positions.row(nb + v) - m.positions.row(v)).norm();
    if (onOutline[static_cast<size_t>(v)])
      EXPECT_LE(height, (t.thickness * (1.0 + tapered.headBulge) + most) / 3.0 + 1e-12);
    else
      interior = std::max(interior, height);
  }
  EXPECT_GE(interior, 0.99 * t.thickness);
}

TEST(ShedTear, BadInputIsRefused) {
  const MeshPart& skin = head().scene.meshes[0];
  EXPECT_THROW((void)buildShedTear(skin, -1), InvalidInput);
  EXPECT_THROW((void)buildShedTear(skin, skin.vertexCount()), InvalidInput);
  // The lowest vertex has nowhere to run.
  Eigen::Index lowest = 0;
  skin.positions.col(1).minCoeff(&lowest);
  EXPECT_THROW((void)buildShedTear(skin, static_cast<int>(lowest)), InvalidInput);
  const int start = landmark("eyelid_lower_L");
  for (const auto& bad : std::initializer_list<void (*)(ShedOptions&)>{
           [](ShedOptions& o) { o.up = Vec3::Zero(); }, [](ShedOptions& o) { o.width = 0; },
           [](ShedOptions& o) { o.thickness = -1; }, [](ShedOptions& o) { o.levels = 5; },
           [](ShedOptions& o) { o.roughPercent = 101; }, [](ShedOptions& o) { o.length = 2; },
           [](ShedOptions& o) { o.mlsEpsilon = 0; }, [](ShedOptions& o) { o.taper = 2; }}) {
    ShedOptions o;
    bad(o);
    EXPECT_THROW((void)buildShedTear(skin, start, o), InvalidInput);
  }
}

}  // namespace mien
