// Detail maps: the displacement map holds the patterns' offsets (matching the vertices' where texels
// sit on them, zero outside the regions), the normal map the slope of that displacement in the
// tangent frame (OpenGL green, DirectX when flipped), bad input refused, overlapping UVs counted.
#include "core/detail/detail_map.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mien {

namespace {
// A 20 by 20 quad grid over [0,1]² (normal +Z, UVs = (x, y)), a disk region at its centre.
DetailRegion disk(const MeshPart& m, PatternKind kind, const std::string& formula = {}) {
  DetailRegion r;
  r.region = regionAround(m, Vec3(0.5, 0.5, 0.0), 0.3, "disk");
  DetailPattern p;
  p.kind = kind;
  p.params = defaultParams(kind);
  p.formula = formula;
  p.amplitude = 0.01;
  r.patterns.push_back(p);
  return r;
}
float texel(const DetailMaps& maps, int x, int y) {
  return maps.displacement[static_cast<size_t>(y) * static_cast<size_t>(maps.size) + static_cast<size_t>(x)];
}
}  // namespace

TEST(DetailMap, DisplacementMatchesTheVerticesAndIsFlatOutsideTheRegion) {
  const MeshPart m = test::gridQuads(20);
  // A pattern smooth everywhere (the cheek's and forehead's arctangents turn sharply at the layer's origin).
  const DetailRegion r = disk(m, PatternKind::Dimple);
  DetailMapOptions o;
  o.size = 400;
  o.levels = 0;
  o.time = 0.5;
  const DetailMaps maps = bakeDetailMaps(m, {r}, o);
  ASSERT_EQ(maps.size, 400);
  ASSERT_EQ(maps.displacement.size(), 400u * 400u);
  EXPECT_GT(maps.patternTexels, 1000);
  EXPECT_EQ(maps.overlapTexels, 0);
  EXPECT_GT(maps.peak, 0.0);
  const DetailEvaluator e(m, r);
  const std::vector<double> off = e.offsets(0.5, 1.0, 1.0);
  double peak = 0.0;
  for (double v : off) peak = std::max(peak, std::abs(v));
  // Vertex (i, j) at uv (i/20, j/20) lies between texels 20i − 1 and 20i, rows 400 − 20j − 1 and 400 − 20j.
  int compared = 0;
  for (size_t k = 0; k < off.size(); ++k) {
    const int v = e.region().vertices[k];
    const int i = v % 21, j = v / 21;
    if (i == 0 || j == 0 || i == 20 || j == 20) continue;
    const int x = 20 * i, y = 400 - 20 * j;
    const double mean = (texel(maps, x - 1, y - 1) + texel(maps, x, y - 1) + texel(maps, x - 1, y) + texel(maps, x, y)) / 4.0;
    EXPECT_NEAR(mean, off[k], 0.03 * peak) << "vertex " << v;
    ++compared;
  }
  EXPECT_GT(compared, 50);
  // Outside the disk: no displacement, a flat normal.
  for (int y = 0; y < 400; y += 7)
    for (int x = 0; x < 400; x += 7) {
      const double u = (x + 0.5) / 400.0, w = 1.0 - (y + 0.5) / 400.0;
      if (std::hypot(u - 0.5, w - 0.5) < 0.36) continue;
      const size_t at = static_cast<size_t>(y) * 400 + static_cast<size_t>(x);
      EXPECT_EQ(maps.displacement[at], 0.0f);
      EXPECT_EQ(maps.normal[3 * at + 2], 1.0f);
      EXPECT_EQ(maps.covered[at], 1);
    }
  // Every texel of the unit square is covered by the grid.
  EXPECT_EQ(std::count(maps.covered.begin(), maps.covered.end(), 1), 400 * 400);
}

TEST(DetailMap, NormalsFollowTheSlopeWithGreenUpOrFlippedForDirectX) {
  const MeshPart m = test::gridQuads(20);
  // A ramp along the layer's x (world +X, as the layer's y is world up, +Y): h = A·(X − 0.5)/0.3 inside,
  // A = amplitude × the mesh's diagonal (√2); the border's damping kept to a thin band.
  DetailRegion rx = disk(m, PatternKind::Formula, "x");
  rx.options.dampingWidth = 0.01;
  DetailMapOptions o;
  o.size = 256;
  o.levels = 0;
  const double slope = 0.01 * std::sqrt(2.0) / 0.3;  // dh/du on a grid where a unit of u is a unit of length
  const double nx = -slope / std::sqrt(1.0 + slope * slope);
  const auto check = [&](const DetailMaps& maps, int axis, double expected) {
    int checked = 0;
    for (int y = 0; y < 256; y += 5)
      for (int x = 0; x < 256; x += 5) {
        const double u = (x + 0.5) / 256.0, w = 1.0 - (y + 0.5) / 256.0;
        if (std::hypot(u - 0.5, w - 0.5) > 0.2) continue;
        const size_t at = static_cast<size_t>(y) * 256 + static_cast<size_t>(x);
        EXPECT_NEAR(maps.normal[3 * at + static_cast<size_t>(axis)], expected, 2e-3) << x << "," << y;
        EXPECT_NEAR(maps.normal[3 * at + static_cast<size_t>(1 - axis)], 0.0, 2e-3) << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 100);
  };
  check(bakeDetailMaps(m, {rx}, o), 0, nx);
  DetailRegion ry = disk(m, PatternKind::Formula, "y");
  ry.options.dampingWidth = 0.01;
  check(bakeDetailMaps(m, {ry}, o), 1, nx);  // green: the normal leans down the slope in +v
  o.flipGreen = true;
  check(bakeDetailMaps(m, {ry}, o), 1, -nx);
}

TEST(DetailMap, FinerThanTheTrianglesTheTexelsFollowThePatternNotTheMesh) {
  // A wave of 8 periods across the disk on a coarse grid: the map has the wave's highs and lows between
  // vertices (a vertex-interpolated map would flatten it).
  const MeshPart m = test::gridQuads(10);
  DetailRegion r = disk(m, PatternKind::Formula, "sin(25 * x)");
  r.options.dampingWidth = 0.01;
  DetailMapOptions o;
  o.size = 256;
  o.levels = 0;
  const DetailMaps maps = bakeDetailMaps(m, {r}, o);
  int signChanges = 0;
  const int y = 128;
  for (int x = 90; x < 166; ++x)
    if ((texel(maps, x, y) > 0) != (texel(maps, x + 1, y) > 0)) ++signChanges;
  // sin(25 x) over x in [−0.25, 0.25] (the layer's units over 76 texels ≈ 0.3 of the region's 0.6): about 4 crossings.
  EXPECT_GE(signChanges, 3);
}

TEST(DetailMap, OnlyThePiecesWithARegionInTheChosenUdimTileAreBaked) {
  const MeshPart m = test::gridQuads(20);
  const DetailRegion r = disk(m, PatternKind::Dimple);
  DetailMapOptions o;
  o.size = 128;
  o.levels = 0;
  const DetailMaps alone = bakeDetailMaps(m, {r}, o);
  // A second piece with the same UVs (as a mouth's inside may share the skin's square), inside the
  // first's bounds (the amplitude follows the mesh's size).
  MeshPart two = m;
  const int nv = m.vertexCount();
  two.positions.conservativeResize(2 * nv, 3);
  two.positions.bottomRows(nv) = (m.positions.array() - 0.5) * 0.5 + 0.5;
  two.positions.bottomRows(nv).col(2).setZero();
  for (int f = 0; f < m.faces.size(); ++f) {
    std::vector<int> face(m.faces.face(f).begin(), m.faces.face(f).end());
    for (int& v : face) v += nv;
    two.faces.add(face);
  }
  two.cornerUVs.conservativeResize(2 * m.cornerUVs.rows(), 2);
  two.cornerUVs.bottomRows(m.cornerUVs.rows()) = m.cornerUVs;
  const DetailMaps both = bakeDetailMaps(two, {r}, o);
  EXPECT_EQ(both.overlapTexels, 0);
  EXPECT_EQ(both.displacement, alone.displacement);
  EXPECT_EQ(both.normal, alone.normal);
  // The UVs moved to tile 1002: nothing in 1001, the same map in 1002.
  MeshPart shifted = m;
  shifted.cornerUVs.col(0).array() += 1.0;
  const DetailMaps empty = bakeDetailMaps(shifted, {r}, o);
  EXPECT_EQ(std::count(empty.covered.begin(), empty.covered.end(), 1), 0);
  EXPECT_EQ(empty.patternTexels, 0);
  o.udim = 1002;
  EXPECT_EQ(bakeDetailMaps(shifted, {r}, o).displacement, alone.displacement);
  o.udim = 1000;
  EXPECT_THROW((void)bakeDetailMaps(shifted, {r}, o), InvalidInput);
}

TEST(DetailMap, BadInputIsRefusedAndOverlappingUvsAreCounted) {
  MeshPart m = test::gridQuads(20);
  const DetailRegion r = disk(m, PatternKind::Dimple);
  DetailMapOptions o;
  o.size = 64;
  o.levels = 0;
  using Edit = void (*)(DetailMapOptions&);
  for (const Edit bad :
       std::initializer_list<Edit>{[](DetailMapOptions& b) { b.size = 8; }, [](DetailMapOptions& b) { b.size = 9000; },
                                   [](DetailMapOptions& b) { b.time = -1; }, [](DetailMapOptions& b) { b.time = 2; },
                                   [](DetailMapOptions& b) { b.duration = 0; }, [](DetailMapOptions& b) { b.intensity = 1.5; },
                                   [](DetailMapOptions& b) { b.padding = -1; }}) {
    DetailMapOptions b = o;
    bad(b);
    EXPECT_THROW((void)bakeDetailMaps(m, {r}, b), InvalidInput);
  }
  MeshPart bare = m;
  bare.cornerUVs.resize(0, 2);
  try {
    (void)bakeDetailMaps(bare, {r}, o);
    ADD_FAILURE() << "a mesh without UVs was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no UVs"), std::string::npos) << e.what();
  }
  // Mirrored UVs (the right half folded onto the left) overlap.
  for (Eigen::Index k = 0; k < m.cornerUVs.rows(); ++k) m.cornerUVs(k, 0) = 0.5 - std::abs(m.cornerUVs(k, 0) - 0.5);
  EXPECT_GT(bakeDetailMaps(m, {r}, o).overlapTexels, 100);
}

}  // namespace mien
