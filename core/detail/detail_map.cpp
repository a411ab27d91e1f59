#include "core/detail/detail_map.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>

namespace mien {

namespace {
// 16 bytes a texel: a 2048² map holds 64 MB of these while it is made.
struct Texel {
  int tri = -1;         // the triangle whose UVs hold the texel's centre (the last one drawn)
  float w[2] = {0, 0};  // its barycentric coordinates there (the third is 1 − both)
  float h = 0.0f;       // displacement
  [[nodiscard]] double weight(int k) const { return k < 2 ? w[k] : 1.0 - static_cast<double>(w[0]) - w[1]; }
};

// The prepared mesh's triangles as the map sees them: their corners, and each one's length in space
// per unit of u and of v (for the normals).
struct MapTriangles {
  MatrixX3i tris, corner;
  std::vector<double> perU, perV;
};

void checkMapOptions(const MeshPart& mesh, const DetailMapOptions& o) {
  if (o.size < 16 || o.size > 8192) throw InvalidInput("detail map: the size must be 16 to 8192 texels");
  if (!(o.duration > 0.0) || !std::isfinite(o.duration)) throw InvalidInput("detail map: the clip's duration must be positive");
  if (!(o.time >= 0.0) || o.time > o.duration)
    throw InvalidInput("detail map: the time must lie in the clip (0 to its duration)");
  if (!(o.intensity >= 0.0 && o.intensity <= 1.0)) throw InvalidInput("detail map: the intensity must be 0 to 1");
  if (o.padding < 0 || o.padding > 256) throw InvalidInput("detail map: the padding must be 0 to 256 texels");
  if (o.udim < 1001 || o.udim > 1100) throw InvalidInput("detail map: the UDIM tile must be 1001 to 1100");
  if (mesh.cornerUVs.rows() != mesh.faces.corners() || mesh.faces.corners() == 0)
    throw InvalidInput("detail map: mesh '" + mesh.name + "' has no UVs to bake into");
}

// Only the pieces of the mesh the regions lie on: heads often share the UV square between the skin
// and other pieces (the mouth's inside, the eyes), which would otherwise paint over the skin. Per
// vertex: whether its piece holds a region.
std::vector<char> verticesOfBakedPieces(const MeshPart& m, const MatrixX3i& tris, const PreparedDetail& prepared) {
  std::vector<int> piece(static_cast<size_t>(m.vertexCount()));
  for (size_t v = 0; v < piece.size(); ++v) piece[v] = static_cast<int>(v);
  const auto root = [&piece](int v) {
    while (piece[static_cast<size_t>(v)] != v)
      v = piece[static_cast<size_t>(v)] = piece[static_cast<size_t>(piece[static_cast<size_t>(v)])];
    return v;
  };
  for (Eigen::Index t = 0; t < tris.rows(); ++t)
    for (int k = 1; k < 3; ++k) {
      const int a = root(tris(t, 0)), b = root(tris(t, k));
      if (a != b) piece[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::vector<char> baked(static_cast<size_t>(m.vertexCount()), 0);  // by piece root
  for (const DetailEvaluator& e : prepared.evaluators)
    for (int v : e.region().vertices) baked[static_cast<size_t>(root(v))] = 1;
  std::vector<char> out(static_cast<size_t>(m.vertexCount()), 0);
  for (int v = 0; v < m.vertexCount(); ++v) out[static_cast<size_t>(v)] = baked[static_cast<size_t>(root(v))];
  return out;
}

// One triangle's texels: texel centres (i + ½, j + ½) with u = x / n and v = 1 − y / n.
void rasteriseTriangle(Eigen::Index t, const Eigen::Vector2d (&uv)[3], int n, std::vector<Texel>& map, DetailMaps& out) {
  double xs[3], ys[3];
  for (int k = 0; k < 3; ++k) {
    xs[k] = uv[k].x() * n;
    ys[k] = (1.0 - uv[k].y()) * n;
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({xs[0], xs[1], xs[2]}) - 0.5)));
  const int x1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({xs[0], xs[1], xs[2]}) - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ys[0], ys[1], ys[2]}) - 0.5)));
  const int y1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({ys[0], ys[1], ys[2]}) - 0.5)));
  const double area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = ((xs[1] - px) * (ys[2] - py) - (xs[2] - px) * (ys[1] - py)) / area;
      const double w1 = ((xs[2] - px) * (ys[0] - py) - (xs[0] - px) * (ys[2] - py)) / area;
      const double w2 = 1.0 - w0 - w1;
      constexpr double kEdge = -1e-9;  // texel centres on a shared edge belong to both triangles
      if (w0 < kEdge || w1 < kEdge || w2 < kEdge) continue;
      const size_t at = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
      constexpr double kInside = 1e-6;  // strictly inside both: the UVs overlap
      if (out.covered[at] && std::min({w0, w1, w2}) > kInside) {
        const Texel& was = map[at];
        if (std::min({was.weight(0), was.weight(1), was.weight(2)}) > kInside) ++out.overlapTexels;
      }
      Texel& tx = map[at];
      tx.tri = static_cast<int>(t);
      tx.w[0] = static_cast<float>(w0);
      tx.w[1] = static_cast<float>(w1);
      out.covered[at] = 1;
    }
}

// The triangles of the baked pieces inside the chosen UDIM tile, drawn into the map.
MapTriangles rasterise(const MeshPart& m, const PreparedDetail& prepared, const DetailMapOptions& o, std::vector<Texel>& map,
                       DetailMaps& out, Progress* progress) {
  MapTriangles mt;
  mt.tris = m.faces.triangulate(nullptr, &mt.corner);
  const MatrixX3i& tris = mt.tris;
  mt.perU.assign(static_cast<size_t>(tris.rows()), 0.0);
  mt.perV.assign(static_cast<size_t>(tris.rows()), 0.0);
  const std::vector<char> baked = verticesOfBakedPieces(m, tris, prepared);
  const Eigen::Vector2d tile((o.udim - 1001) % 10, (o.udim - 1001) / 10);
  constexpr double kTileSlack = 1e-6;
  for (Eigen::Index t = 0; t < tris.rows(); ++t) {
    if ((t & 4095) == 0) checkpoint(progress, 0.3 + 0.3 * static_cast<double>(t) / static_cast<double>(tris.rows()));
    if (!baked[static_cast<size_t>(tris(t, 0))]) continue;  // a piece without a region
    Eigen::Vector2d uv[3];
    Vec3 p[3];
    bool inTile = true;
    for (int k = 0; k < 3; ++k) {
      uv[k] = m.cornerUVs.row(mt.corner(t, k)).transpose() - tile;
      p[k] = m.positions.row(tris(t, k)).transpose();
      inTile = inTile && uv[k].x() >= -kTileSlack && uv[k].x() <= 1.0 + kTileSlack && uv[k].y() >= -kTileSlack &&
               uv[k].y() <= 1.0 + kTileSlack;
    }
    if (!inTile) continue;  // another tile, or across tiles
    const Eigen::Vector2d d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    const double det = d1.x() * d2.y() - d2.x() * d1.y();
    if (std::abs(det) < 1e-14 || !std::isfinite(det)) continue;  // no area in UV space
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    mt.perU[static_cast<size_t>(t)] = ((e1 * d2.y() - e2 * d1.y()) / det).norm();
    mt.perV[static_cast<size_t>(t)] = ((e2 * d1.x() - e1 * d2.x()) / det).norm();
    rasteriseTriangle(t, uv, o.size, map, out);
  }
  return mt;
}

// Each region's patterns at the texels of the triangles inside it, evaluated there (not interpolated
// from the vertices, so wrinkles finer than the triangles stay sharp); triangles across its border take
// the vertices' offsets interpolated (they lie where the damping has brought them to zero).
void evaluatePatterns(const MeshPart& m, const PreparedDetail& prepared, const MatrixX3i& tris, const DetailMapOptions& o,
                      std::vector<Texel>& map) {
  for (const DetailEvaluator& e : prepared.evaluators) {
    std::vector<int> local(static_cast<size_t>(m.vertexCount()), -1);
    for (size_t i = 0; i < e.region().vertices.size(); ++i)
      local[static_cast<size_t>(e.region().vertices[i])] = static_cast<int>(i);
    const std::vector<double> atVertices = e.offsets(o.time, o.duration, o.intensity);
    LayerSamples samples;
    samples.delay.resize(static_cast<size_t>(e.patternCount()));
    std::vector<size_t> sampled;
    for (size_t at = 0; at < map.size(); ++at) {
      Texel& tx = map[at];
      if (tx.tri < 0) continue;
      int c[3];
      int inside = 0;
      for (int k = 0; k < 3; ++k) {
        c[k] = local[static_cast<size_t>(tris(tx.tri, k))];
        inside += c[k] >= 0 ? 1 : 0;
      }
      if (inside == 0) continue;
      if (inside < 3) {
        for (int k = 0; k < 3; ++k)
          if (c[k] >= 0) tx.h += static_cast<float>(tx.weight(k) * atVertices[static_cast<size_t>(c[k])]);
        continue;
      }
      const auto lerp = [&](const std::vector<double>& v) {
        return tx.weight(0) * v[static_cast<size_t>(c[0])] + tx.weight(1) * v[static_cast<size_t>(c[1])] +
               tx.weight(2) * v[static_cast<size_t>(c[2])];
      };
      samples.x.push_back(lerp(e.x()));
      samples.y.push_back(lerp(e.y()));
      samples.damping.push_back(lerp(e.damping()));
      for (int k = 0; k < e.patternCount(); ++k) samples.delay[static_cast<size_t>(k)].push_back(lerp(e.delay(k)));
      sampled.push_back(at);
    }
    const std::vector<double> values = e.sampleOffsets(samples, o.time, o.duration, o.intensity);
    for (size_t j = 0; j < sampled.size(); ++j) map[sampled[j]].h += static_cast<float>(values[j]);
  }
}

// Normals from central differences of the displacement over covered texels.
void normalsFromDisplacement(const std::vector<Texel>& map, const MapTriangles& mt, const DetailMapOptions& o, DetailMaps& out) {
  const int n = o.size;
  const size_t texels = map.size();
  out.displacement.assign(texels, 0.0f);
  out.normal.assign(texels * 3, 0.0f);
  for (size_t i = 0; i < texels; ++i) out.normal[3 * i + 2] = 1.0f;
  const auto hAt = [&](int x, int y) -> const Texel* {
    if (x < 0 || y < 0 || x >= n || y >= n) return nullptr;
    const size_t at = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
    return out.covered[at] ? &map[at] : nullptr;
  };
  const double texel = 1.0 / n;  // in UV units
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Texel* c = hAt(x, y);
      if (!c) continue;
      const size_t at = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
      out.displacement[at] = c->h;
      out.peak = std::max(out.peak, static_cast<double>(std::abs(c->h)));
      if (c->h != 0.0f) ++out.patternTexels;
      const auto derivative = [&](const Texel* lo, const Texel* hi) {
        if (lo && hi) return (static_cast<double>(hi->h) - lo->h) / (2.0 * texel);
        if (hi) return (static_cast<double>(hi->h) - c->h) / texel;
        if (lo) return (static_cast<double>(c->h) - lo->h) / texel;
        return 0.0;
      };
      const double du = derivative(hAt(x - 1, y), hAt(x + 1, y));
      const double dv = derivative(hAt(x, y + 1), hAt(x, y - 1));  // v grows up the image
      const double pu = mt.perU[static_cast<size_t>(c->tri)], pv = mt.perV[static_cast<size_t>(c->tri)];
      Vec3 nt(pu > 0.0 ? -du / pu : 0.0, pv > 0.0 ? -dv / pv : 0.0, 1.0);
      nt.normalize();
      if (o.flipGreen) nt.y() = -nt.y();
      for (int k = 0; k < 3; ++k) out.normal[3 * at + static_cast<size_t>(k)] = static_cast<float>(nt[k]);
    }
}

// Padding: each ring of uncovered texels around the filled ones takes the mean of its filled
// neighbours; only the ring is visited, so the cost follows the islands' outlines, not the map.
void pad(int padding, int n, DetailMaps& out) {
  const size_t texels = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<std::uint8_t> filled = out.covered;
  const auto index = [n](int x, int y) { return static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x); };
  std::vector<size_t> ring;
  std::vector<std::uint8_t> queued(texels, 0);
  const auto enqueueAround = [&](size_t at) {
    const int x = static_cast<int>(at % static_cast<size_t>(n)), y = static_cast<int>(at / static_cast<size_t>(n));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= n || yy >= n) continue;
        const size_t b = index(xx, yy);
        if (!filled[b] && !queued[b]) {
          queued[b] = 1;
          ring.push_back(b);
        }
      }
  };
  if (padding > 0)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const size_t at = index(x, y);
        if (!filled[at]) continue;
        // Only texels on an island's edge have unfilled neighbours.
        const bool edge = x == 0 || y == 0 || x == n - 1 || y == n - 1 || !filled[at - 1] || !filled[at + 1] ||
                          !filled[at - static_cast<size_t>(n)] || !filled[at + static_cast<size_t>(n)] ||
                          !filled[at - static_cast<size_t>(n) - 1] || !filled[at - static_cast<size_t>(n) + 1] ||
                          !filled[at + static_cast<size_t>(n) - 1] || !filled[at + static_cast<size_t>(n) + 1];
        if (edge) enqueueAround(at);
      }
  for (int step = 0; step < padding && !ring.empty(); ++step) {
    for (const size_t at : ring) {
      const int x = static_cast<int>(at % static_cast<size_t>(n)), y = static_cast<int>(at / static_cast<size_t>(n));
      double d = 0.0;
      Vec3 nv = Vec3::Zero();
      int count = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= n || yy >= n) continue;
          const size_t b = index(xx, yy);
          if (!filled[b]) continue;
          d += out.displacement[b];
          nv += Vec3(out.normal[3 * b], out.normal[3 * b + 1], out.normal[3 * b + 2]);
          ++count;
        }
      out.displacement[at] = static_cast<float>(d / count);  // count ≥ 1: the ring touches a filled texel
      nv.normalize();
      for (int k = 0; k < 3; ++k) out.normal[3 * at + static_cast<size_t>(k)] = static_cast<float>(nv[k]);
    }
    const std::vector<size_t> done = std::move(ring);
    ring.clear();
    for (const size_t at : done) filled[at] = 1;
    if (step + 1 < padding)
      for (const size_t at : done) enqueueAround(at);
  }
}
}  // namespace

DetailMaps bakeDetailMaps(const MeshPart& mesh, const std::vector<DetailRegion>& regions, const DetailMapOptions& o,
                          Progress* progress) {
  checkMapOptions(mesh, o);
  // Still pictures have no null vertices: every vertex is valid.
  std::vector<DetailRegion> still = regions;
  for (DetailRegion& r : still) r.options.validPercent = 100.0;
  SubProgress prepProgress(progress, 0.0, 0.3);
  const PreparedDetail prepared = prepareDetail(mesh, still, o.levels, prepProgress.get());
  const MeshPart& m = prepared.mesh;
  checkpoint(progress, 0.3, "rasterising");
  const size_t texels = static_cast<size_t>(o.size) * static_cast<size_t>(o.size);
  std::vector<Texel> map(texels);
  DetailMaps out;
  out.size = o.size;
  out.covered.assign(texels, 0);
  const MapTriangles triangles = rasterise(m, prepared, o, map, out, progress);
  checkpoint(progress, 0.6, "patterns");
  evaluatePatterns(m, prepared, triangles.tris, o, map);
  checkpoint(progress, 0.8, "normals");
  normalsFromDisplacement(map, triangles, o, out);
  checkpoint(progress, 0.9, "padding");
  pad(o.padding, o.size, out);
  checkpoint(progress, 1.0, "done");
  return out;
}

}  // namespace mien
