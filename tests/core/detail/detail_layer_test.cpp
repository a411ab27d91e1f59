// Regions, their local subdivision, the valid-vertex sampler, the pattern layer with damping and
// motion, and the bake into morph targets (Lin 2011 §2.3).
#include "core/detail/detail_layer.h"
#include "core/base/errors.h"
#include "core/detail/subdivide_region.h"
#include "core/mesh/face_mesh.h"
#include "core/sample/sample_head.h"
#include "core/spatial/triangle_index.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace mien {

namespace {
// A 20 by 20 quad grid over [0,1]² with UVs = (x, y) and a morph target linear in position.
MeshPart grid() {
  MeshPart m = test::gridQuads(20);
  m.morphTargets.push_back({"lift", MatrixX3d::Zero(m.vertexCount(), 3)});
  m.morphTargets[0].deltas.col(2) = 0.1 * m.positions.col(0) + 0.2 * m.positions.col(1);
  return m;
}
VertexRegion centreDisk(const MeshPart& m) { return regionAround(m, Vec3(0.5, 0.5, 0.0), 0.3, "disk"); }
}  // namespace

TEST(Region, BallGrowShrinkMirrorBorderAndDistance) {
  const MeshPart m = grid();
  const VertexRegion r = centreDisk(m);
  EXPECT_GT(r.vertices.size(), 100u);
  for (int v : r.vertices) EXPECT_LE((m.positions.row(v) - Eigen::RowVector3d(0.5, 0.5, 0)).norm(), 0.3 + 1e-12);
  const VertexRegion grown = growRegion(m, r, 1), shrunk = shrinkRegion(m, r, 1);
  EXPECT_GT(grown.vertices.size(), r.vertices.size());
  EXPECT_LT(shrunk.vertices.size(), r.vertices.size());
  EXPECT_TRUE(std::includes(grown.vertices.begin(), grown.vertices.end(), r.vertices.begin(), r.vertices.end()));
  EXPECT_TRUE(std::includes(r.vertices.begin(), r.vertices.end(), shrunk.vertices.begin(), shrunk.vertices.end()));
  // Mirrored through x = 0.5 the centred disk is itself; a disk on the left becomes one on the right.
  EXPECT_EQ(mirrorRegion(m, r, "m", Vec3(0.5, 0, 0)).vertices, r.vertices);
  const VertexRegion left = regionAround(m, Vec3(0.25, 0.5, 0), 0.15, "left");
  const VertexRegion right = mirrorRegion(m, left, "right", Vec3(0.5, 0, 0));
  EXPECT_EQ(right.vertices, regionAround(m, Vec3(0.75, 0.5, 0), 0.15, "r").vertices);
  // Border: the ring of vertices with a neighbour outside; distance 0 there and growing inward.
  const std::vector<bool> border = regionBorder(m, r);
  const std::vector<double> d = borderDistance(m, r);
  int onBorder = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (border[i]) {
      EXPECT_EQ(d[i], 0.0);
      ++onBorder;
    } else {
      EXPECT_GT(d[i], 0.0);
    }
  }
  EXPECT_GT(onBorder, 8);
  EXPECT_GT(*std::max_element(d.begin(), d.end()), 0.2);
  // Bad input.
  EXPECT_THROW((void)regionAround(m, Vec3(0.5, 0.5, 0), 0.0, "x"), InvalidInput);
  EXPECT_THROW((void)regionAround(m, Vec3(5, 5, 5), 0.1, "x"), InvalidInput);
  EXPECT_THROW((void)checkedRegion(m, {"x", {}}), InvalidInput);
  EXPECT_THROW((void)checkedRegion(m, {"x", {0, 9999}}), InvalidInput);
  EXPECT_THROW((void)shrinkRegion(m, r, 50), InvalidInput);
  EXPECT_THROW((void)mirrorRegion(m, r, "m", Vec3(5, 0, 0)), InvalidInput);
}

TEST(SubdivideRegion, RefinesOnlyTheRegionWithoutCracksAndCarriesEverythingThroughParents) {
  const MeshPart m = grid();
  const VertexRegion r = centreDisk(m);
  const RegionSubdivision s = subdivideRegion(m, r, 2);
  EXPECT_GT(s.mesh.vertexCount(), m.vertexCount() + 1000);
  EXPECT_GT(s.closureFaces, 0);
  // Every input vertex is where it was, with its index.
  EXPECT_EQ((s.mesh.positions.topRows(m.vertexCount()) - m.positions).cwiseAbs().maxCoeff(), 0.0);
  // No cracks: the refined grid has one boundary loop, as the input, and every edge at most two faces.
  EXPECT_EQ(FaceMesh(s.mesh.positions, s.mesh.faces).boundaryLoops().size(), 1u);
  EXPECT_TRUE(FaceMesh(s.mesh.positions, s.mesh.faces).rejectedFaces().empty());
  // Parents: rows sum to 1; positions, the morph target and UVs are the parents' blend (all linear in
  // position here, so they must match exactly).
  for (Eigen::Index v = 0; v < s.parents.rows(); ++v) EXPECT_NEAR(s.parents.row(v).sum(), 1.0, 1e-12);
  ASSERT_EQ(s.mesh.morphTargets.size(), 1u);
  const Eigen::VectorXd expected = 0.1 * s.mesh.positions.col(0) + 0.2 * s.mesh.positions.col(1);
  EXPECT_LT((s.mesh.morphTargets[0].deltas.col(2) - expected).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_EQ(s.mesh.cornerUVs.rows(), s.mesh.faces.corners());
  for (int c = 0; c < s.mesh.faces.corners(); ++c) {
    const int v = s.mesh.faces.indices[static_cast<size_t>(c)];
    EXPECT_LT((s.mesh.cornerUVs.row(c) - s.mesh.positions.row(v).head<2>()).norm(), 1e-12);
  }
  // Outside the region nothing was split: faces far away are the input's.
  const VertexRegion refined = refinedRegion(s, r);
  EXPECT_EQ(refined.vertices, s.region.vertices);
  EXPECT_THROW((void)subdivideRegion(m, r, 0), InvalidInput);
  EXPECT_THROW((void)subdivideRegion(m, r, 5), InvalidInput);
  EXPECT_THROW((void)subdivideRegion(m, {"one", {0}}, 1), InvalidInput);  // no whole face
}

TEST(SubdivideRegion, KeepsACurvedSurfaceAndCarriesSkinWeights) {
  MeshPart sphere = test::uvSphere(16, 24);
  const VertexRegion cap = regionAround(sphere, Vec3(0, 0, 1), 0.6, "cap");
  sphere.skin.offsets.push_back(0);
  for (int v = 0; v < sphere.vertexCount(); ++v) {
    const double w = 0.5 + 0.5 * sphere.positions(v, 2);
    sphere.skin.joints.insert(sphere.skin.joints.end(), {0, 1});
    sphere.skin.weights.insert(sphere.skin.weights.end(), {static_cast<float>(w), static_cast<float>(1.0 - w)});
    sphere.skin.offsets.push_back(static_cast<int>(sphere.skin.joints.size()));
  }
  const RegionSubdivision s = subdivideRegion(sphere, cap, 1);
  EXPECT_EQ(FaceMesh(s.mesh.positions, s.mesh.faces).boundaryLoops().size(), 0u);  // still closed
  // New vertices lie on the input surface (midpoints and centres of its faces).
  const FaceMesh input(sphere.positions, sphere.faces);
  const TriangleIndex surface(sphere.positions, input.triangles());
  for (Eigen::Index v = sphere.vertexCount(); v < s.mesh.positions.rows(); ++v)
    EXPECT_LT(surface.closestPoint(s.mesh.positions.row(v).transpose()).distance, 1e-9);
  // Weights: the parents' blend, normalised.
  ASSERT_EQ(s.mesh.skin.offsets.size(), static_cast<size_t>(s.mesh.vertexCount() + 1));
  for (int v = 0; v < s.mesh.vertexCount(); ++v) {
    double sum = 0.0;
    for (int k = s.mesh.skin.offsets[static_cast<size_t>(v)]; k < s.mesh.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
      sum += s.mesh.skin.weights[static_cast<size_t>(k)];
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
}

TEST(ValidVertices, SystematicSamplingCoversEveryWindowAndIsReproducible) {
  const int count = 1000;
  for (int r : {1, 3}) {
    const std::vector<int> v = validVertices(count, 20.0, r, 7, 0);
    EXPECT_NEAR(static_cast<double>(v.size()), 200.0, r);
    EXPECT_TRUE(std::adjacent_find(v.begin(), v.end()) == v.end());  // distinct
    const double kr = r * 5.0;                                       // k = N / n = 5
    const auto whole = static_cast<size_t>(count / kr);
    std::vector<int> perWindow(whole + 1, 0);
    for (int i : v) ++perWindow[static_cast<size_t>(i / kr)];
    for (size_t w = 0; w < whole; ++w) EXPECT_EQ(perWindow[w], r) << "window " << w;
    EXPECT_EQ(v, validVertices(count, 20.0, r, 7, 0));
    // Re-chosen each period and by seed (k_r = 5 or 15 start choices: over 8 periods some differ).
    std::set<std::vector<int>> periods, seeds;
    for (int k = 0; k < 8; ++k) {
      periods.insert(validVertices(count, 20.0, r, 7, k));
      seeds.insert(validVertices(count, 20.0, r, 7 + static_cast<std::uint64_t>(k), 0));
    }
    EXPECT_GE(periods.size(), 3u);
    EXPECT_GE(seeds.size(), 3u);
  }
  EXPECT_EQ(validVertices(10, 100.0, 1, 1, 0).size(), 10u);
  EXPECT_THROW((void)validVertices(0, 50, 1, 1, 0), InvalidInput);
  EXPECT_THROW((void)validVertices(10, 0, 1, 1, 0), InvalidInput);
  EXPECT_THROW((void)validVertices(10, 101, 1, 1, 0), InvalidInput);
  EXPECT_THROW((void)validVertices(10, 50, 0, 1, 0), InvalidInput);
}

TEST(DetailLayer, DampedToZeroOnTheBorderRevealedAlongTheMotionAndOnlyValidVerticesMove) {
  const RegionSubdivision s = subdivideRegion(grid(), centreDisk(grid()), 1);
  DetailRegion spec;
  spec.region = s.region;
  DetailPattern p;
  p.kind = PatternKind::CheekWrinkles;
  p.params = defaultParams(p.kind);
  p.amplitude = 0.01;
  spec.patterns.push_back(p);
  const DetailEvaluator e(s.mesh, spec);
  const std::vector<bool> border = regionBorder(s.mesh, e.region());
  const std::vector<double> full = e.offsets(0.5, 1.0, 1.0);
  double peak = 0.0;
  for (size_t i = 0; i < full.size(); ++i) {
    if (border[i]) {
      EXPECT_EQ(full[i], 0.0);
    }
    EXPECT_GE(e.damping()[i], 0.0);
    EXPECT_LE(e.damping()[i], 1.0);
    peak = std::max(peak, std::abs(full[i]));
  }
  EXPECT_GT(peak, 0.3 * 0.01 * std::sqrt(2.0));    // the diagonal of the unit grid is √2
  EXPECT_LE(peak, 1.001 * 0.01 * std::sqrt(2.0));  // the corners of the layer's square lie outside its unit disk
  // Damping is continuous: between neighbours it changes at most by the smoothstep's slope (1.5) over
  // the damping width times their distance along the edge.
  const std::vector<double> toBorder = borderDistance(s.mesh, e.region());
  const double width = 0.35 * *std::max_element(toBorder.begin(), toBorder.end());
  const auto nb = vertexNeighbours(s.mesh.faces, s.mesh.vertexCount());
  std::vector<int> slot(static_cast<size_t>(s.mesh.vertexCount()), -1);
  for (size_t i = 0; i < e.region().vertices.size(); ++i) slot[static_cast<size_t>(e.region().vertices[i])] = static_cast<int>(i);
  for (size_t i = 0; i < e.region().vertices.size(); ++i)
    for (int w : nb[static_cast<size_t>(e.region().vertices[i])])
      if (slot[static_cast<size_t>(w)] >= 0) {
        const double edge = (s.mesh.positions.row(e.region().vertices[i]) - s.mesh.positions.row(w)).norm();
        EXPECT_LE(std::abs(e.damping()[i] - e.damping()[static_cast<size_t>(slot[static_cast<size_t>(w)])]),
                  1.5 * edge / width + 1e-12);
      }
  // Intensity 0: nothing moves; vertices outside the region never move.
  for (double o : e.offsets(0.5, 1.0, 0.0)) EXPECT_EQ(o, 0.0);
  const MeshPart base = s.mesh;
  const MatrixX3d moved = e.displaced(base.positions, 0.5, 1.0, 1.0);
  std::vector<char> in(static_cast<size_t>(base.vertexCount()), 0);
  for (int v : e.region().vertices) in[static_cast<size_t>(v)] = 1;
  for (int v = 0; v < base.vertexCount(); ++v)
    if (!in[static_cast<size_t>(v)]) {
      EXPECT_EQ((moved.row(v) - base.positions.row(v)).norm(), 0.0);
    }
  // A linear upward sweep: half-way, the lower part shows the pattern and the upper part not yet.
  spec.patterns[0].motion.kind = MotionKind::Linear;
  spec.patterns[0].motion.direction = 90.0;
  const DetailEvaluator sweep(s.mesh, spec);
  const std::vector<double> half = sweep.offsets(0.5, 1.0, 0.35);  // the front at 0.35 × 1.3 < 0.5
  int lowShown = 0, highShown = 0;
  for (size_t i = 0; i < half.size(); ++i) {
    if (half[i] == 0.0) continue;
    (sweep.y()[i] < 0.0 ? lowShown : highShown) += 1;
  }
  EXPECT_GT(lowShown, 20);
  EXPECT_EQ(highShown, 0);
  // 30 % valid vertices: about that share moves in a period, another share in the next.
  spec.patterns[0].motion.kind = MotionKind::None;
  spec.options.validPercent = 30.0;
  const DetailEvaluator sparse(s.mesh, spec);
  auto moving = [&](double seconds) {
    std::set<size_t> out;
    const std::vector<double> o = sparse.offsets(seconds, 1.0, 1.0);
    for (size_t i = 0; i < o.size(); ++i)
      if (o[i] != 0.0) out.insert(i);
    return out;
  };
  const auto a = moving(0.05), b = moving(0.15);
  EXPECT_LE(a.size(), static_cast<size_t>(0.31 * e.region().vertices.size()));
  EXPECT_GT(a.size(), static_cast<size_t>(0.2 * e.region().vertices.size()));
  EXPECT_GT(b.size(), a.size());  // the period-0 vertices keep their offsets, the period-1 ones join
  // A null vertex keeps the offset it had at the end of its last valid period (not computed now).
  const std::vector<int> now = validVertices(static_cast<int>(e.region().vertices.size()), 30.0, 1, 1, 1);
  const std::vector<double> later = sparse.offsets(0.15, 1.0, 1.0), atEnd = e.offsets(0.1, 1.0, 1.0);
  int held = 0;
  for (size_t i : a)
    if (!std::binary_search(now.begin(), now.end(), static_cast<int>(i))) {
      EXPECT_NEAR(later[i], atEnd[i], 1e-12);
      ++held;
    }
  EXPECT_GT(held, 10);
  int recomputed = 0;
  (void)sparse.offsets(
      0.15, 1.0, [](double) { return 1.0; }, &recomputed);
  EXPECT_EQ(recomputed, static_cast<int>(now.size()));
  // Bad options.
  spec.options.validPercent = 0.0;
  EXPECT_THROW(DetailEvaluator(s.mesh, spec), InvalidInput);
  spec.options.validPercent = 100.0;
  spec.options.dampingWidth = 0.0;
  EXPECT_THROW(DetailEvaluator(s.mesh, spec), InvalidInput);
}

// The panel's live edits: a preparation with other parameters over the same regions reuses the
// subdivision and gives what a fresh preparation gives.
TEST(DetailLayer, PrepareReusesTheSubdivisionWhenOnlyThePatternsChange) {
  const MeshPart m = grid();
  DetailRegion r;
  r.region = centreDisk(m);
  r.patterns.push_back(DetailPattern{});
  const PreparedDetail first = prepareDetail(m, {r}, 2);
  ASSERT_TRUE(first.subdivision);
  r.patterns[0].amplitude = 0.01;
  r.options.validPercent = 50.0;
  const PreparedDetail reused = prepareDetail(m, {r}, 2, nullptr, &first);
  EXPECT_EQ(reused.subdivision, first.subdivision);  // the very same subdivision
  const PreparedDetail fresh = prepareDetail(m, {r}, 2);
  EXPECT_NE(fresh.subdivision, first.subdivision);
  EXPECT_EQ(reused.evaluators[0].region().vertices, fresh.evaluators[0].region().vertices);
  EXPECT_EQ(reused.evaluators[0].offsets(0.45, 1.0, 1.0), fresh.evaluators[0].offsets(0.45, 1.0, 1.0));
  // Other vertices or levels: a new subdivision.
  EXPECT_NE(prepareDetail(m, {r}, 1, nullptr, &first).subdivision, first.subdivision);
  r.region = growRegion(m, r.region, 1);
  EXPECT_NE(prepareDetail(m, {r}, 2, nullptr, &first).subdivision, first.subdivision);
}

TEST(DetailBake, BakesFramesIntoMorphTargetsWithAClipAndKeepsTheSampleHeadsShapes) {
  SampleHeadOptions o;
  o.rig = false;
  const SampleHead head = makeSampleHead(o);
  const MeshPart& skin = head.scene.meshes[0];
  const Vec3 brow = [&] {
    for (const Landmark& l : head.landmarks)
      if (l.name == "nose_bridge") return Vec3(skin.positions.row(l.vertex).transpose());
    return Vec3(Vec3::Zero());
  }();
  const double size = FaceMesh(skin.positions, skin.faces).bounds().diagonal();
  DetailRegion forehead;
  forehead.region = regionAround(skin, brow + Vec3(0, 0.12 * size, 0), 0.12 * size, "forehead");
  DetailPattern p;
  forehead.patterns.push_back(p);
  DetailBakeOptions b;
  b.frames = 6;
  b.fps = 12.0;
  const DetailBakeResult r = bakeDetail(head.scene, {forehead}, b);
  const MeshPart& out = r.scene.meshes[0];
  EXPECT_GT(r.addedVertices, 0);
  ASSERT_EQ(out.morphTargets.size(), skin.morphTargets.size() + 6);
  for (size_t t = 0; t < skin.morphTargets.size(); ++t) EXPECT_EQ(out.morphTargets[t].name, skin.morphTargets[t].name);
  EXPECT_EQ(out.morphTargets.back().name, "detail_005");
  ASSERT_FALSE(r.scene.animations.empty());
  const Animation& clip = r.scene.animations.back();
  EXPECT_EQ(clip.name, "detail");
  ASSERT_EQ(clip.morphChannels.size(), 1u);
  EXPECT_EQ(clip.morphChannels[0].weights.cols(), static_cast<Eigen::Index>(out.morphTargets.size()));
  EXPECT_GT(r.peakOffset, 0.0);
  ASSERT_EQ(r.validPerFrame.size(), 6u);
  EXPECT_EQ(r.validPerFrame.front(), static_cast<int>(r.regions[0].vertices.size()));       // 100 %: every vertex, every frame
  EXPECT_EQ(out.morphTargets[skin.morphTargets.size()].deltas.cwiseAbs().maxCoeff(), 0.0);  // intensity 0 at the start
  EXPECT_THROW((void)bakeDetail(head.scene, {forehead}, DetailBakeOptions{0, 1, 0, 24, ""}), InvalidInput);
  EXPECT_THROW((void)bakeDetail(head.scene, {forehead}, DetailBakeOptions{3, 1, 6, 24, ""}), InvalidInput);
  EXPECT_THROW((void)bakeDetail(head.scene, {forehead}, DetailBakeOptions{0, 1, 6, 24, "noSuchShape"}), InvalidInput);
  EXPECT_THROW((void)bakeDetail(head.scene, {}, b), InvalidInput);
  EXPECT_THROW((void)bakeDetail(head.scene, {forehead}, DetailBakeOptions{0, 1, 6, 24, "joint:nothing"}), InvalidInput);
}

// Driven by the face: the sample's demo clip smiles from 0.8 s to 2 s and opens the jaw from 0.2 s to
// 1.6 s; patterns follow the smile's weight or the jaw's turn, like an engine's wrinkle maps.
TEST(DetailBake, IntensityFollowsABlendShapeWeightOrAJointTurn) {
  SampleHeadOptions o;
  o.rig = true;
  const SampleHead head = makeSampleHead(o);
  const MeshPart& skin = head.scene.meshes[0];
  const double size = FaceMesh(skin.positions, skin.faces).bounds().diagonal();
  DetailRegion cheek;
  for (const Landmark& l : head.landmarks)
    if (l.name == "mouth_corner_L")
      cheek.region = regionAround(skin, skin.positions.row(l.vertex).transpose(), 0.06 * size, "cheek");
  ASSERT_FALSE(cheek.region.vertices.empty());
  DetailPattern p;
  p.kind = PatternKind::CheekWrinkles;
  p.params = defaultParams(p.kind);
  cheek.patterns.push_back(p);
  auto peak = [&](const DetailBakeResult& r, int frame) {
    return r.scene.meshes[0].morphTargets[skin.morphTargets.size() + static_cast<size_t>(frame)].deltas.cwiseAbs().maxCoeff();
  };
  DetailBakeOptions b;
  b.levels = 0;
  b.frames = 20;
  b.fps = 10.0;  // frame f at f / 10 s
  b.driver = "mouthSmile_L";
  const DetailBakeResult smile = bakeDetail(head.scene, {cheek}, b);
  EXPECT_EQ(peak(smile, 5), 0.0);   // 0.5 s: no smile yet
  EXPECT_GT(peak(smile, 14), 0.0);  // 1.4 s: full smile
  EXPECT_EQ(smile.notes.size(), 1u);
  b.driver = "joint:jaw";
  const DetailBakeResult jaw = bakeDetail(head.scene, {cheek}, b);
  EXPECT_EQ(peak(jaw, 0), 0.0);            // closed
  EXPECT_GT(peak(jaw, 10), 0.0);           // 1.0 s: open
  EXPECT_EQ(peak(jaw, 19), 0.0);           // 1.9 s: closed again
  EXPECT_GT(peak(jaw, 10), peak(jaw, 3));  // fully open beats half open
}

}  // namespace mien

namespace mien {

namespace {
// A flat grid of rows × columns vertices, one unit apart.
Scene gridScene(int rows, int cols) {
  Scene s;
  MeshPart m;
  m.name = "grid";
  m.positions.resize(rows * cols, 3);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.positions.row(r * cols + c) << c, r, 0;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) m.faces.add({r * cols + c, r * cols + c + 1, (r + 1) * cols + c + 1, (r + 1) * cols + c});
  s.meshes.push_back(std::move(m));
  return s;
}
}  // namespace

// A bake's size is counted before its work: frames times vertices past 50 million offsets, frames
// times shapes past 25 million weight keys, or a subdivision past 20 million vertices are refused
// naming the limit; at each limit the work begins (here it is cancelled at its first step).
TEST(DetailBake, OffsetsWeightKeysAndSubdivisionPastTheLimitsAreRefusedBeforeTheWork) {
  const auto expect = [](const Scene& scene, int frames, int levels, const char* says, int regionVertices = 200) {
    DetailRegion all;
    all.region.name = "all";
    for (int v = 0; v < std::min(scene.meshes[0].vertexCount(), regionVertices); ++v) all.region.vertices.push_back(v);
    all.patterns.push_back(DetailPattern{});
    DetailBakeOptions b;
    b.frames = frames;
    b.levels = levels;
    Progress stop;
    stop.cancel();
    try {
      (void)bakeDetail(scene, {all}, b, &stop);
      ADD_FAILURE() << "baked " << frames << " frames";
    } catch (const Cancelled&) {
      EXPECT_EQ(says, nullptr) << frames << " frames of " << scene.meshes[0].vertexCount() << " vertices were not refused";
    } catch (const InvalidInput& e) {
      ASSERT_NE(says, nullptr) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  const Scene atOffsets = gridScene(100, 125);  // 12,500 vertices × 4,000 frames: 50 million offsets
  expect(atOffsets, 4000, 0, nullptr);
  expect(gridScene(3, 4167), 4000, 0, "limit of 50000000");  // 12,501 vertices
  const Scene small = gridScene(20, 20);
  expect(small, 5000, 0, nullptr);  // 25 million weight keys
  expect(small, 5001, 0, "limit of 25000000");
  // 78,400 vertices, all in the region, at 4 levels: 78,400 × 256 = 20,070,400 vertices.
  expect(gridScene(280, 280), 1, 4, "limit of 20000000", 78400);
}

}  // namespace mien
