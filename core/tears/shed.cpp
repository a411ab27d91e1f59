#include "core/tears/shed.h"

#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/detail/subdivide_region.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <span>

namespace mien {

namespace {
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

void checkOptions(const ShedOptions& o) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(o.up.norm())) throw InvalidInput("shedding tear: the up axis must not be zero");
  if (!positive(o.length) || o.length > 1.0) throw InvalidInput("shedding tear: the length must be above 0 and at most 1");
  if (!positive(o.width) || o.width > 0.2) throw InvalidInput("shedding tear: the width must be above 0 and at most 0.2");
  if (!positive(o.thickness) || o.thickness > 0.05)
    throw InvalidInput("shedding tear: the thickness must be above 0 and at most 0.05");
  if (o.levels < 0 || o.levels > 3) throw InvalidInput("shedding tear: the subdivision levels must be 0 to 3");
  if (!(o.clearance >= 0.0) || !(o.headLength > 0.0 && o.headLength <= 1.0) || !(o.headBulge >= 0.0) ||
      !(o.roughPercent >= 0.0 && o.roughPercent <= 100.0) || !(o.roughHeight >= 0.0) || !(o.mlsEpsilon > 0.0) ||
      !(o.taper >= 0.0 && o.taper <= 1.0))
    throw InvalidInput("shedding tear: clearance, head, roughness, smoothing and taper must be in range");
  if (!std::isfinite(o.s) || !std::isfinite(o.c)) throw InvalidInput("shedding tear: s and c must be finite");
}
}  // namespace

namespace {
// The steepest way down from `start` over the neighbours `next` (only through `allowed` vertices when
// given), until a low point or a drop of `maxDrop`.
std::vector<int> descend(const MeshPart& skin, const std::vector<std::vector<int>>& next, int start, const Vec3& up,
                         double maxDrop, const std::vector<char>* allowed = nullptr) {
  const double top = skin.positions.row(start).dot(up);
  std::vector<int> path{start};
  for (int v = start;;) {
    int best = -1;
    double lowest = skin.positions.row(v).dot(up);
    for (int w : next[static_cast<size_t>(v)]) {
      if (allowed && !(*allowed)[static_cast<size_t>(w)]) continue;
      if (const double h = skin.positions.row(w).dot(up); h < lowest) {
        lowest = h;
        best = w;
      }
    }
    if (best < 0 || top - lowest > maxDrop) break;  // a local low point, or far enough
    path.push_back(best);
    v = best;
  }
  return path;
}
}  // namespace

std::vector<int> tearPath(const MeshPart& skin, int start, const Vec3& up, double maxDrop) {
  if (start < 0 || start >= skin.vertexCount())
    throw InvalidInput("shedding tear: the start vertex " + std::to_string(start) + " is outside the mesh");
  if (!(up.norm() > 0.0)) throw InvalidInput("shedding tear: the up axis must not be zero");
  return descend(skin, vertexNeighbours(skin.faces, skin.vertexCount()), start, up.normalized(), maxDrop);
}

namespace {
// The distance from p to the polyline through `path`'s vertices.
double polylineDistance(const MeshPart& skin, const std::vector<int>& path, const Vec3& p) {
  if (path.size() == 1) return (p - skin.positions.row(path[0]).transpose()).norm();
  double best = std::numeric_limits<double>::max();
  for (size_t k = 0; k + 1 < path.size(); ++k)
    best =
        std::min(best, segmentDistance(p, skin.positions.row(path[k]).transpose(), skin.positions.row(path[k + 1]).transpose()));
  return best;
}

// `trim`: keep of the subdivided region the faces with a corner inside the (tapered) strip.
// Each base vertex sits on the skin's own triangles: the subdivision's face centres of curved quads
// would lie under or over them, so every vertex is taken to the closest point of the skin and kept
// there as that triangle's barycentric blend (which follows the skin however it deforms).
void pinToSkin(const MeshPart& skin, const MatrixX3d& subdivided, const std::vector<int>& global, ShedTear& tear) {
  const auto n = static_cast<Eigen::Index>(global.size());
  const MatrixX3i skinTriangles = skin.faces.triangulate();
  const TriangleIndex surface(skin.positions, skinTriangles);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < n; ++i) {
    const SurfaceHit hit = surface.closestPoint(subdivided.row(global[static_cast<size_t>(i)]).transpose());
    tear.base.positions.row(i) = hit.position.transpose();
    for (int k = 0; k < 3; ++k)
      if (hit.point.bary[k] != 0.0)
        entries.emplace_back(static_cast<int>(i), skinTriangles(hit.point.face, k), hit.point.bary[k]);
  }
  tear.parents.resize(n, skin.vertexCount());
  tear.parents.setFromTriplets(entries.begin(), entries.end());
}

// Step 4: roughness, raised at random top vertices and smoothed by moving least squares over the
// base's best-fit plane.
void roughen(const ShedOptions& o, const std::map<std::pair<int, int>, int>& directed, ShedTear& tear) {
  const auto n = static_cast<Eigen::Index>(tear.base.vertexCount());
  Rng rng(o.seed);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[static_cast<size_t>(rng.index(i))]);
  const auto raisedCount = static_cast<size_t>(std::lround(o.roughPercent / 100.0 * static_cast<double>(n)));
  tear.raised.assign(static_cast<size_t>(n), 0);
  Eigen::VectorXd raise = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < raisedCount; ++k) {
    tear.raised[static_cast<size_t>(order[k])] = 1;
    raise[order[k]] = rng.uniform() * o.roughHeight * tear.thickness;
  }
  tear.roughness.assign(static_cast<size_t>(n), 0.0);
  if (raisedCount > 0 && n >= 3) {
    const Vec3 centre = tear.base.positions.colwise().mean().transpose();
    const MatrixX3d centred = tear.base.positions.rowwise() - centre.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred);
    Eigen::MatrixXd plane(n, 2);
    plane.col(0) = centred * pca.eigenvectors().col(2);
    plane.col(1) = centred * pca.eigenvectors().col(1);
    double edges = 0.0;
    for (const auto& [e, count] : directed)
      edges += (tear.base.positions.row(e.first) - tear.base.positions.row(e.second)).norm();
    const double meanEdge = edges / static_cast<double>(directed.size());
    const MovingLeastSquares mls(plane, raise, {o.mlsDegree, o.mlsEpsilon * meanEdge, o.mlsNeighbours});
    const Eigen::VectorXd smooth = mls.evaluate(plane);
    for (Eigen::Index i = 0; i < n; ++i) tear.roughness[static_cast<size_t>(i)] = std::max(0.0, smooth[i]);  // never sinks
  }
}

ShedTear build(const MeshPart& skin, std::vector<int> path, const VertexRegion& region, const ShedOptions& o, bool trim) {
  const Vec3 up = o.up.normalized();
  const double diagonal = (skin.positions.colwise().maxCoeff() - skin.positions.colwise().minCoeff()).norm();
  ShedTear tear;
  tear.options = o;
  tear.path = std::move(path);
  tear.thickness = o.thickness * diagonal;
  tear.clearance = o.clearance * tear.thickness;
  const double top = skin.positions.row(tear.path.front()).dot(up);
  tear.pathDrop = top - skin.positions.row(tear.path.back()).dot(up);
  if (tear.path.size() < 2 || !(tear.pathDrop > 1e-9 * diagonal))
    throw InvalidInput("shedding tear: the path does not go down from its start (no lower neighbour)");
  // Step 1: the base surface, the region's faces subdivided, with parents in the skin.
  RegionSubdivision s;
  if (o.levels > 0) {
    s = subdivideRegion(skin, region, o.levels);
  } else {
    s.mesh = skin;
    s.region = checkedRegion(skin, region);
    s.parents.resize(skin.vertexCount(), skin.vertexCount());
    s.parents.setIdentity();
  }
  std::vector<char> in(static_cast<size_t>(s.mesh.vertexCount()), 0);
  for (int v : s.region.vertices) in[static_cast<size_t>(v)] = 1;
  // In the strip: a face that touches the path's polyline (midpoint subdivision keeps the path's edges
  // straight, so the faces along it always have a corner on it), or whose centre lies within the
  // half-width of it, tapered near the start.
  const double halfWidth = o.width * diagonal;
  const auto inStrip = [&](std::span<const int> c) {
    if (!trim || o.levels == 0) return true;
    Vec3 centre = Vec3::Zero();
    for (int v : c) {
      const Vec3 p = s.mesh.positions.row(v).transpose();
      if (polylineDistance(skin, tear.path, p) <= 1e-6 * diagonal) return true;
      centre += p;
    }
    centre /= static_cast<double>(c.size());
    const double along = o.taper > 0.0 ? smoothstep((top - centre.dot(up)) / (o.taper * tear.pathDrop)) : 1.0;
    return polylineDistance(skin, tear.path, centre) <= halfWidth * (1.0 / 3.0 + 2.0 / 3.0 * along);
  };
  std::vector<int> local(static_cast<size_t>(s.mesh.vertexCount()), -1), global;
  PolygonList faces;
  for (int f = 0; f < s.mesh.faces.size(); ++f) {
    const auto c = s.mesh.faces.face(f);
    if (!std::all_of(c.begin(), c.end(), [&](int v) { return in[static_cast<size_t>(v)] != 0; })) continue;
    if (!inStrip(c)) continue;
    std::vector<int> face;
    for (int v : c) {
      if (local[static_cast<size_t>(v)] < 0) {
        local[static_cast<size_t>(v)] = static_cast<int>(global.size());
        global.push_back(v);
      }
      face.push_back(local[static_cast<size_t>(v)]);
    }
    faces.add(face);
  }
  if (faces.empty()) throw InvalidInput("shedding tear: the path region '" + region.name + "' holds no whole face");
  const auto n = static_cast<Eigen::Index>(global.size());
  tear.base.name = "tear_base";
  tear.base.faces = std::move(faces);
  tear.base.positions.resize(n, 3);
  pinToSkin(skin, s.mesh.positions, global, tear);
  tear.region = region;
  for (int v : tear.path)  // the skin's own vertices keep their index through the subdivision
    if (local[static_cast<size_t>(v)] >= 0) tear.pathBase.push_back(local[static_cast<size_t>(v)]);
  if (tear.pathBase.empty()) throw InvalidInput("shedding tear: the path runs along no face of its region");
  tear.drop.resize(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) tear.drop[static_cast<size_t>(i)] = top - tear.base.positions.row(i).dot(up);
  // Fully covered is all of the base (the region reaches a little below the path's last vertex).
  tear.pathDrop = std::max(tear.pathDrop, *std::max_element(tear.drop.begin(), tear.drop.end()));
  // The outline: directed edges without their reverse.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < tear.base.faces.size(); ++f) {
    const auto c = tear.base.faces.face(f);
    for (size_t k = 0; k < c.size(); ++k) ++directed[{c[k], c[(k + 1) % c.size()]}];
  }
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) tear.outline.push_back(e);
  tear.rim.assign(static_cast<size_t>(n), 1.0);
  for (const auto& [a, c] : tear.outline) tear.rim[static_cast<size_t>(a)] = tear.rim[static_cast<size_t>(c)] = 1.0 / 3.0;
  roughen(o, directed, tear);
  return tear;
}
}  // namespace

ShedTear buildShedTear(const MeshPart& skin, int start, const ShedOptions& o) {
  checkOptions(o);
  const Vec3 up = o.up.normalized();
  const Eigen::VectorXd heights = skin.positions * up;
  const double height = heights.maxCoeff() - heights.minCoeff();
  if (start < 0 || start >= skin.vertexCount())
    throw InvalidInput("shedding tear: the start vertex " + std::to_string(start) + " is outside the mesh");
  const std::vector<std::vector<int>> next = vertexNeighbours(skin.faces, skin.vertexCount());
  std::vector<int> path = descend(skin, next, start, up, o.length * height);
  // The path region: the skin within `width` of the path's polyline, grown from the path.
  const double diagonal = (skin.positions.colwise().maxCoeff() - skin.positions.colwise().minCoeff()).norm();
  const double halfWidth = o.width * diagonal;
  const auto near = [&](int v) { return polylineDistance(skin, path, skin.positions.row(v).transpose()) <= halfWidth; };
  std::vector<char> seen(static_cast<size_t>(skin.vertexCount()), 0);
  std::queue<int> open;
  VertexRegion region{"tear_path", {}};
  for (int v : path)
    if (!seen[static_cast<size_t>(v)]) {
      seen[static_cast<size_t>(v)] = 1;
      open.push(v);
    }
  while (!open.empty()) {
    const int v = open.front();
    open.pop();
    region.vertices.push_back(v);
    for (int w : next[static_cast<size_t>(v)])
      if (!seen[static_cast<size_t>(w)] && near(w)) {
        seen[static_cast<size_t>(w)] = 1;
        open.push(w);
      }
  }
  // However coarse the mesh, the faces around the path are in it: the tear is at least one face wide.
  std::vector<char> onPath(static_cast<size_t>(skin.vertexCount()), 0);
  for (int v : path) onPath[static_cast<size_t>(v)] = 1;
  for (int f = 0; f < skin.faces.size(); ++f) {
    const auto c = skin.faces.face(f);
    if (std::none_of(c.begin(), c.end(), [&](int v) { return onPath[static_cast<size_t>(v)] != 0; })) continue;
    for (int v : c)
      if (!seen[static_cast<size_t>(v)]) {
        seen[static_cast<size_t>(v)] = 1;
        region.vertices.push_back(v);
      }
  }
  std::sort(region.vertices.begin(), region.vertices.end());
  return build(skin, std::move(path), region, o, true);
}

ShedTear buildShedTear(const MeshPart& skin, const VertexRegion& painted, const ShedOptions& o) {
  checkOptions(o);
  const VertexRegion region = checkedRegion(skin, painted);
  const Vec3 up = o.up.normalized();
  int start = region.vertices.front();
  for (int v : region.vertices)
    if (skin.positions.row(v).dot(up) > skin.positions.row(start).dot(up)) start = v;
  // The path stays in the painted region.
  std::vector<char> in(static_cast<size_t>(skin.vertexCount()), 0);
  for (int v : region.vertices) in[static_cast<size_t>(v)] = 1;
  std::vector<int> path =
      descend(skin, vertexNeighbours(skin.faces, skin.vertexCount()), start, up, std::numeric_limits<double>::max(), &in);
  return build(skin, std::move(path), region, o, false);  // a painted region is the rigger's strip
}

double coveredDrop(const ShedOptions& o, double seconds) { return std::clamp(o.s + o.c * seconds, 0.0, 1.0); }

MeshPart shedTearMesh(const ShedTear& tear, const MatrixX3d& skinPositions, double covered) {
  if (skinPositions.rows() != tear.parents.cols())
    throw InvalidInput("shedding tear: the skin has " + std::to_string(skinPositions.rows()) +
                       " vertices, the tear was built on " + std::to_string(tear.parents.cols()));
  const MeshPart& b = tear.base;
  const Eigen::Index n = b.vertexCount();
  const MatrixX3d base = tear.parents * skinPositions;
  const MatrixX3d normals = vertexNormals(base, b.faces, tear.options.up.normalized());
  const double H = std::clamp(covered, 0.0, 1.0) * tear.pathDrop;
  const double head = tear.options.headLength * tear.pathDrop;
  // The front: the first of the path's vertices at or below the covered drop (on the skin itself), or
  // the path's last.
  Eigen::Index front = tear.pathBase.back();
  for (int i : tear.pathBase)
    if (tear.drop[static_cast<size_t>(i)] >= H) {
      front = i;
      break;
    }
  const Vec3 folded = base.row(front).transpose() + tear.clearance * normals.row(front).transpose();
  MeshPart m;
  m.name = "tear_shed";
  m.positions.resize(2 * n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = tear.drop[static_cast<size_t>(i)];
    if (d > H) {  // not reached yet: folded into the front, zero area
      m.positions.row(i) = folded.transpose();
      m.positions.row(n + i) = folded.transpose();
      continue;
    }
    const double behind = head > 0.0 ? (H - d) / head : 1.0;  // head lengths behind the front
    const double rounding = smoothstep(behind / 0.25);        // the front edge comes down to the base
    const double bead = behind < 1.0 ? tear.options.headBulge * std::pow(std::sin(std::numbers::pi * behind), 2) : 0.0;
    const double lift =
        rounding * tear.rim[static_cast<size_t>(i)] * (tear.thickness * (1.0 + bead) + tear.roughness[static_cast<size_t>(i)]);
    const Vec3 nv = normals.row(i).transpose();
    m.positions.row(i) = base.row(i) + tear.clearance * nv.transpose();
    m.positions.row(n + i) = base.row(i) + (tear.clearance + lift) * nv.transpose();
  }
  // The base faces turned inward (toward the skin), the top's outward, walls along the outline.
  for (int f = 0; f < b.faces.size(); ++f) {
    const auto c = b.faces.face(f);
    std::vector<int> down(c.rbegin(), c.rend()), up(c.begin(), c.end());
    for (int& v : up) v += static_cast<int>(n);
    m.faces.add(down);
    m.faces.add(up);
  }
  // A wall under outline edge a → b: a → b (against the turned base's b → a), b → b', b' → a' (against
  // the top's a' → b'), a' → a.
  for (const auto& [a, c] : tear.outline) m.faces.add({a, c, c + static_cast<int>(n), a + static_cast<int>(n)});
  return m;
}

}  // namespace mien
