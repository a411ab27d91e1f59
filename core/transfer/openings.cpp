#include "core/transfer/openings.h"

#include "core/base/errors.h"
#include "core/mesh/landmark_names.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <span>

namespace mien {

const std::vector<OpeningSpec>& faceOpenings() {
  static const std::vector<OpeningSpec> specs = {
      {"eye_L",
       "eye_inner_L",
       "eye_outer_L",
       {"eyelid_upper_L"},
       {"eyelid_lower_L"},
       {43, 44},
       {46, 47},
       {43, 44},
       {46, 47},
       {42, 43, 44, 45},
       {42, 47, 46, 45},
       true},
      {"eye_R",
       "eye_inner_R",
       "eye_outer_R",
       {"eyelid_upper_R"},
       {"eyelid_lower_R"},
       {37, 38},
       {40, 41},
       {37, 38},
       {40, 41},
       {39, 38, 37, 36},
       {39, 40, 41, 36},
       true},
      {"mouth",
       "mouth_corner_R",
       "mouth_corner_L",
       {"lip_upper"},
       {"lip_lower"},
       {49, 50, 51, 52, 53, 61, 62, 63},
       {55, 56, 57, 58, 59, 65, 66, 67},
       {61, 62, 63},
       {65, 66, 67},
       {60, 61, 62, 63, 64},
       {60, 67, 66, 65, 64},
       false},
  };
  return specs;
}

int OpeningMap::find(const std::string& name) const {
  for (size_t k = 0; k < openings.size(); ++k)
    if (openings[k].name == name) return static_cast<int>(k);
  return -1;
}

namespace {

// The mesh's boundary loops from its polygons' edges (an edge of one polygon only), traced through
// the boundary edges; vertices where several loops touch are left to whichever loop reaches them first.
std::vector<std::vector<int>> boundaryLoops(const PolygonList& F, int n) {
  std::vector<std::pair<int, int>> edges;  // (min, max), one per polygon side
  edges.reserve(static_cast<size_t>(F.corners()));
  for (int f = 0; f < F.size(); ++f) {
    const auto c = F.face(f);
    for (size_t k = 0; k < c.size(); ++k) {
      const int a = c[k], b = c[(k + 1) % c.size()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<int>> next(static_cast<size_t>(n));
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1 && edges[i].first != edges[i].second) {
      next[static_cast<size_t>(edges[i].first)].push_back(edges[i].second);
      next[static_cast<size_t>(edges[i].second)].push_back(edges[i].first);
    }
    i = j;
  }
  std::vector<char> used(static_cast<size_t>(n), 0);
  std::vector<std::vector<int>> loops;
  for (int s = 0; s < n; ++s) {
    if (used[static_cast<size_t>(s)] || next[static_cast<size_t>(s)].size() < 2) continue;
    std::vector<int> loop{s};
    used[static_cast<size_t>(s)] = 1;
    int prev = -1, at = s;
    for (;;) {
      int step = -1;
      for (int u : next[static_cast<size_t>(at)])
        if (u != prev && !used[static_cast<size_t>(u)]) {
          step = u;
          break;
        }
      if (step < 0) break;
      used[static_cast<size_t>(step)] = 1;
      loop.push_back(step);
      prev = at;
      at = step;
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

// Vertex neighbours in compressed rows: the neighbours of v are at [begin[v], begin[v+1]) of `next`.
struct Adjacency {
  std::vector<int> begin, next;
  Adjacency(const PolygonList& F, int n) : begin(static_cast<size_t>(n) + 1, 0) {
    std::vector<std::pair<int, int>> pairs;
    pairs.reserve(2 * static_cast<size_t>(F.corners()));
    for (int f = 0; f < F.size(); ++f) {
      const auto c = F.face(f);
      for (size_t k = 0; k < c.size(); ++k) {
        const int a = c[k], b = c[(k + 1) % c.size()];
        if (a == b) continue;
        pairs.emplace_back(a, b);
        pairs.emplace_back(b, a);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    next.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      ++begin[static_cast<size_t>(a) + 1];
      next.push_back(b);
    }
    for (size_t v = 0; v < static_cast<size_t>(n); ++v) begin[v + 1] += begin[v];
  }
  [[nodiscard]] std::span<const int> of(int v) const {
    return {next.data() + begin[static_cast<size_t>(v)],
            static_cast<size_t>(begin[static_cast<size_t>(v) + 1] - begin[static_cast<size_t>(v)])};
  }
};

Vec3 centroid(const MatrixX3d& V, const std::vector<int>& rows) {
  Vec3 c = Vec3::Zero();
  for (int r : rows) c += V.row(r).transpose();
  return rows.empty() ? c : Vec3(c / static_cast<double>(rows.size()));
}

using LandmarkVertices = std::map<std::string, int>;

// Only the faces near an opening matter (the sides reach `reach` widths along the surface, which is
// never shorter than straight): the loops, pieces and adjacency are of those, so a million-vertex
// head costs what its face costs. Cutting the mesh there adds a loop far from every opening.
PolygonList facesNearOpenings(const MatrixX3d& V, const PolygonList& F, const LandmarkVertices& byName, double reach) {
  std::vector<std::pair<Vec3, double>> balls;
  for (const OpeningSpec& spec : faceOpenings()) {
    const auto a = byName.find(spec.cornerA), b = byName.find(spec.cornerB);
    if (a == byName.end() || b == byName.end()) continue;
    const Vec3 pa = V.row(a->second).transpose(), pb = V.row(b->second).transpose();
    balls.emplace_back(0.5 * (pa + pb), (reach + 1.5) * (pb - pa).norm());
  }
  PolygonList nearF;
  for (int f = 0; f < F.size(); ++f) {
    const auto c = F.face(f);
    const Vec3 p = V.row(c[0]).transpose();
    for (const auto& [centre, radius] : balls)
      if ((p - centre).norm() <= radius) {
        nearF.add(c);
        break;
      }
  }
  return nearF;
}

// An opening's corners and its sides' seed points from the landmarks (either convention); the name of
// a landmark it lacks, or empty.
std::string seedOpening(const OpeningSpec& spec, const LandmarkVertices& byName, const std::map<int, int>& by68, Opening& o) {
  auto vertexOf = [&](const std::string& name) {
    const auto it = byName.find(name);
    return it == byName.end() ? -1 : it->second;
  };
  o.name = spec.name;
  o.cornerA = vertexOf(spec.cornerA);
  o.cornerB = vertexOf(spec.cornerB);
  std::string lacking;
  if (o.cornerA < 0) lacking = spec.cornerA;
  if (o.cornerB < 0) lacking = spec.cornerB;
  for (const std::string& s : spec.upper)
    if (int v = vertexOf(s); v >= 0) o.upperSeeds.push_back(v);
  for (const std::string& s : spec.lower)
    if (int v = vertexOf(s); v >= 0) o.lowerSeeds.push_back(v);
  auto add68 = [&](const std::vector<int>& ids, std::vector<int>& into) {
    for (int i : ids)
      if (auto it = by68.find(i); it != by68.end() && std::find(into.begin(), into.end(), it->second) == into.end())
        into.push_back(it->second);
  };
  add68(spec.upper68, o.upperSeeds);
  add68(spec.lower68, o.lowerSeeds);
  if (o.upperSeeds.empty()) lacking = spec.upper.front();
  if (o.lowerSeeds.empty()) lacking = spec.lower.front();
  // Margin points for the gap: the inner margin's where the convention has them, else the sides' points.
  o.upperGap = o.upperSeeds;
  o.lowerGap = o.lowerSeeds;
  std::vector<int> iu, il;
  add68(spec.innerUpper68, iu);
  add68(spec.innerLower68, il);
  if (!iu.empty() && !il.empty()) {
    o.upperGap = iu;
    o.lowerGap = il;
  }
  return lacking;
}

// A boundary loop around the opening, on the corners' own piece: its middle near the corners'
// middle, its size about the opening's, within half the width of each corner (corners may be
// marked a little outside a coarse hole). It is split at its vertices nearest the corners.
void splitLoop(const MatrixX3d& V, const std::vector<std::vector<int>>& loops, const std::vector<int>& component, Opening& o) {
  const Vec3 a = V.row(o.cornerA).transpose(), b = V.row(o.cornerB).transpose();
  double bestScore = std::numeric_limits<double>::infinity();
  const std::vector<int>* bestLoop = nullptr;
  size_t atA = 0, atB = 0;
  for (const auto& loop : loops) {
    double da = std::numeric_limits<double>::infinity(), db = da;
    size_t ia = 0, ib = 0;
    Box3 box;
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec3 p = V.row(loop[k]).transpose();
      box.extend(p);
      if (double d = (p - a).norm(); d < da) da = d, ia = k;
      if (double d = (p - b).norm(); d < db) db = d, ib = k;
    }
    const double offCentre = (centroid(V, loop) - o.centre).norm();
    if (offCentre > 0.5 * o.width || da > 0.5 * o.width || db > 0.5 * o.width || ia == ib || box.diagonal() > 2.0 * o.width ||
        box.diagonal() < 0.2 * o.width || component[static_cast<size_t>(loop[0])] != component[static_cast<size_t>(o.cornerA)])
      continue;
    if (offCentre < bestScore) bestScore = offCentre, bestLoop = &loop, atA = ia, atB = ib;
  }
  if (bestLoop) {
    const auto& loop = *bestLoop;
    const size_t m = loop.size();
    std::vector<int> first, second;  // A -> B one way round, and the other
    for (size_t k = atA;; k = (k + 1) % m) {
      first.push_back(loop[k]);
      if (k == atB) break;
    }
    for (size_t k = atA;; k = (k + m - 1) % m) {
      second.push_back(loop[k]);
      if (k == atB) break;
    }
    const Vec3 up = centroid(V, o.upperSeeds), down = centroid(V, o.lowerSeeds);
    auto leaning = [&](const std::vector<int>& arc) {  // < 0: nearer the upper side's points
      double s = 0.0;
      for (int v : arc) s += (V.row(v).transpose() - up).norm() - (V.row(v).transpose() - down).norm();
      return s / static_cast<double>(arc.size());
    };
    const bool firstUp = leaning(first) < leaning(second);
    o.upperArc = firstUp ? first : second;
    o.lowerArc = firstUp ? second : first;
    // The corners belong to both sides; the arcs' inner vertices join the seeds.
    for (size_t k = 1; k + 1 < o.upperArc.size(); ++k) o.upperSeeds.push_back(o.upperArc[k]);
    for (size_t k = 1; k + 1 < o.lowerArc.size(); ++k) o.lowerSeeds.push_back(o.lowerArc[k]);
  }
}

// The sides grow along the surface from their seeds (one Dijkstra, each vertex taking its nearest
// seed's side), as far as `reach` widths. `distance` is all infinite on entry and on return.
void growSides(const MatrixX3d& V, const Adjacency& adjacent, const Opening& o, double reach, std::vector<double>& distance,
               OpeningMap& out) {
  const auto n = static_cast<int>(V.rows());
  const double limit = reach * o.width;
  const auto index = static_cast<std::int8_t>(out.openings.size());
  std::vector<int> touched;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::vector<OpeningSide> label(static_cast<size_t>(n), OpeningSide::None);
  auto seed = [&](const std::vector<int>& rows, OpeningSide s) {
    for (int v : rows) {
      if (distance[static_cast<size_t>(v)] == 0.0) continue;  // on both sides: the first keeps it
      distance[static_cast<size_t>(v)] = 0.0;
      label[static_cast<size_t>(v)] = s;
      touched.push_back(v);
      queue.emplace(0.0, v);
    }
  };
  seed(o.upperSeeds, OpeningSide::Upper);
  seed(o.lowerSeeds, OpeningSide::Lower);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<size_t>(v)]) continue;
    const Vec3 p = V.row(v).transpose();
    for (int u : adjacent.of(v)) {
      const double du = d + (V.row(u).transpose() - p).norm();
      if (du > limit || du >= distance[static_cast<size_t>(u)]) continue;
      if (distance[static_cast<size_t>(u)] == std::numeric_limits<double>::infinity()) touched.push_back(u);
      distance[static_cast<size_t>(u)] = du;
      label[static_cast<size_t>(u)] = label[static_cast<size_t>(v)];
      queue.emplace(du, u);
    }
  }
  for (int v : touched) {
    // A vertex two openings reach (a lid beside the nose's side is far from the mouth) keeps the
    // first opening's side.
    if (out.opening[static_cast<size_t>(v)] < 0) {
      out.opening[static_cast<size_t>(v)] = index;
      out.side[static_cast<size_t>(v)] = label[static_cast<size_t>(v)];
    }
    distance[static_cast<size_t>(v)] = std::numeric_limits<double>::infinity();
  }
}

}  // namespace

OpeningMap findOpenings(const MatrixX3d& V, const PolygonList& F, const std::vector<std::pair<std::string, int>>& landmarks,
                        double reach, Progress* progress) {
  const auto n = static_cast<int>(V.rows());
  OpeningMap out;
  out.opening.assign(static_cast<size_t>(n), -1);
  out.side.assign(static_cast<size_t>(n), OpeningSide::None);
  // Names of both conventions: mien-face-25 directly, 68-point by index (any one prefix).
  std::vector<Landmark> marks;
  for (const auto& [name, v] : landmarks) {
    if (v < 0 || v >= n) throw InvalidInput("openings: landmark '" + name + "' names a vertex out of range");
    marks.push_back({name, v, V.row(v).transpose()});
  }
  std::map<std::string, int> byName;
  std::map<int, int> by68;
  for (const Landmark& l : withFaceLandmarks(marks, V)) {
    byName.emplace(l.name, l.vertex);
    if (auto p = parsePoint68(l.name)) by68.emplace(p->index, l.vertex);
  }
  checkpoint(progress, 0.0, "finding the openings");
  const PolygonList nearF = facesNearOpenings(V, F, byName, reach);
  checkpoint(progress, 0.2, "finding the openings");
  const std::vector<std::vector<int>> loops = boundaryLoops(nearF, n);
  const std::vector<int> component = connectedComponents(nearF, n);  // a loop must be on the corners' piece
  checkpoint(progress, 0.4, "finding the openings");
  const Adjacency adjacent(nearF, n);  // for the distances along the surface
  checkpoint(progress, 0.6, "finding the openings");
  std::vector<double> distance(static_cast<size_t>(n), std::numeric_limits<double>::infinity());

  for (const OpeningSpec& spec : faceOpenings()) {
    Opening o;
    if (const std::string lacking = seedOpening(spec, byName, by68, o); !lacking.empty()) {
      out.missing.push_back(spec.name + ": no landmark '" + lacking + "'");
      continue;
    }
    const Vec3 a = V.row(o.cornerA).transpose(), b = V.row(o.cornerB).transpose();
    o.width = (b - a).norm();
    o.centre = 0.5 * (a + b);
    if (!(o.width > 0.0)) {
      out.missing.push_back(spec.name + ": its corners are on one point");
      continue;
    }
    splitLoop(V, loops, component, o);
    growSides(V, adjacent, o, reach, distance, out);
    out.openings.push_back(std::move(o));
    checkpoint(progress, 0.6 + 0.4 * static_cast<double>(out.openings.size()) / 3.0, "finding the openings");
  }
  return out;
}

namespace {
// The shortest path along edges from `from` to `to` (Dijkstra, stopped at `to`); empty when unreachable.
std::vector<int> shortestPath(const Adjacency& adjacent, const MatrixX3d& V, int from, int to, std::vector<double>& distance,
                              std::vector<int>& previous) {
  std::vector<int> touched{from};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  distance[static_cast<size_t>(from)] = 0.0;
  queue.emplace(0.0, from);
  bool found = from == to;
  while (!queue.empty() && !found) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<size_t>(v)]) continue;
    if (v == to) {
      found = true;
      break;
    }
    for (int u : adjacent.of(v)) {
      const double du = d + (V.row(u) - V.row(v)).norm();
      if (du >= distance[static_cast<size_t>(u)]) continue;
      if (distance[static_cast<size_t>(u)] == std::numeric_limits<double>::infinity()) touched.push_back(u);
      distance[static_cast<size_t>(u)] = du;
      previous[static_cast<size_t>(u)] = v;
      queue.emplace(du, u);
    }
  }
  std::vector<int> path;
  if (found) {
    for (int v = to; v != from; v = previous[static_cast<size_t>(v)]) path.push_back(v);
    path.push_back(from);
    std::reverse(path.begin(), path.end());
  }
  for (int v : touched) {
    distance[static_cast<size_t>(v)] = std::numeric_limits<double>::infinity();
    previous[static_cast<size_t>(v)] = -1;
  }
  return path;
}
}  // namespace

std::vector<MarginCurve> openingMargins(const MatrixX3d& V, const PolygonList& F,
                                        const std::vector<std::pair<std::string, int>>& landmarks) {
  const auto n = static_cast<int>(V.rows());
  std::vector<Landmark> marks;
  for (const auto& [name, v] : landmarks) {
    if (v < 0 || v >= n) throw InvalidInput("margins: landmark '" + name + "' names a vertex out of range");
    marks.push_back({name, v, V.row(v).transpose()});
  }
  std::map<std::string, int> byName;
  std::map<int, int> by68;
  for (const Landmark& l : withFaceLandmarks(marks, V)) {
    byName.emplace(l.name, l.vertex);
    if (auto p = parsePoint68(l.name)) by68.emplace(p->index, l.vertex);
  }
  const Adjacency adjacent(F, n);
  std::vector<double> distance(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> previous(static_cast<size_t>(n), -1);
  std::vector<MarginCurve> out;
  for (const OpeningSpec& spec : faceOpenings()) {
    for (int s = 0; s < 2; ++s) {
      std::vector<int> sequence;
      const std::vector<int>& line = s == 0 ? spec.upperLine68 : spec.lowerLine68;
      bool complete = !line.empty();
      for (int i : line) {
        const auto it = by68.find(i);
        if (it == by68.end()) {
          complete = false;
          break;
        }
        sequence.push_back(it->second);
      }
      if (!complete && spec.lineFromNames) {
        sequence.clear();
        const std::string& middle = s == 0 ? spec.upper.front() : spec.lower.front();
        complete = byName.count(spec.cornerA) && byName.count(middle) && byName.count(spec.cornerB);
        if (complete) sequence = {byName[spec.cornerA], byName[middle], byName[spec.cornerB]};
      }
      if (!complete) continue;
      MarginCurve curve{spec.name, s == 0 ? OpeningSide::Upper : OpeningSide::Lower, {sequence.front()}, {0}};
      for (size_t k = 0; k + 1 < sequence.size() && complete; ++k) {
        const std::vector<int> piece = shortestPath(adjacent, V, sequence[k], sequence[k + 1], distance, previous);
        if (piece.empty()) complete = false;
        curve.path.insert(curve.path.end(), piece.begin() + 1, piece.end());
        curve.marks.push_back(curve.path.size() - 1);
      }
      if (complete && curve.path.size() >= 2) out.push_back(std::move(curve));
    }
  }
  return out;
}

Vec3 marginPoint(const MarginCurve& curve, const MatrixX3d& V, size_t k, double t) {
  const size_t a = curve.marks[k], b = curve.marks[k + 1];
  if (a == b) return V.row(curve.path[a]).transpose();
  double total = 0.0;
  for (size_t i = a; i < b; ++i) total += (V.row(curve.path[i + 1]) - V.row(curve.path[i])).norm();
  double want = std::clamp(t, 0.0, 1.0) * total;
  for (size_t i = a; i < b; ++i) {
    const Vec3 p = V.row(curve.path[i]).transpose(), q = V.row(curve.path[i + 1]).transpose();
    const double len = (q - p).norm();
    if (want <= len || i + 1 == b) return len > 0.0 ? Vec3(p + std::min(want / len, 1.0) * (q - p)) : p;
    want -= len;
  }
  return V.row(curve.path[b]).transpose();
}

PolylinePoint nearestOnPolyline(const std::vector<int>& line, const MatrixX3d& V, const Vec3& p) {
  PolylinePoint best;
  if (line.size() == 1) best.point = V.row(line[0]).transpose();
  double d = std::numeric_limits<double>::infinity();
  for (size_t m = 0; m + 1 < line.size(); ++m) {
    const Vec3 a = V.row(line[m]).transpose(), b = V.row(line[m + 1]).transpose();
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    const Vec3 c = a + t * (b - a);
    if ((c - p).norm() < d) {
      d = (c - p).norm();
      best = {m, t, c};
    }
  }
  return best;
}

std::vector<double> marginHeights(const Opening& o, const MatrixX3d& V, const MatrixX3d* offsets, const Vec3& up) {
  if (o.upperArc.empty() || o.lowerArc.size() < 2) return {};
  // The two arcs posed, as rows of a small matrix: upper, then lower.
  MatrixX3d posed(static_cast<Eigen::Index>(o.upperArc.size() + o.lowerArc.size()), 3);
  std::vector<int> lower(o.lowerArc.size());
  for (size_t k = 0; k < o.upperArc.size() + o.lowerArc.size(); ++k) {
    const int v = k < o.upperArc.size() ? o.upperArc[k] : o.lowerArc[k - o.upperArc.size()];
    posed.row(static_cast<Eigen::Index>(k)) = V.row(v);
    if (offsets) posed.row(static_cast<Eigen::Index>(k)) += offsets->row(v);
    if (k >= o.upperArc.size()) lower[k - o.upperArc.size()] = static_cast<int>(k);
  }
  std::vector<double> out(o.upperArc.size());
  for (size_t k = 0; k < o.upperArc.size(); ++k) {
    const Vec3 p = posed.row(static_cast<Eigen::Index>(k)).transpose();
    out[k] = (p - nearestOnPolyline(lower, posed, p).point).dot(up);
  }
  return out;
}

int openingCrossings(const Opening& o, const MatrixX3d& rest, const MatrixX3d& posed, const Vec3& up) {
  if (o.upperArc.size() < 3 || o.lowerArc.size() < 2) return 0;
  const double tolerance = 0.02 * o.width;
  const std::vector<double> before = marginHeights(o, rest, nullptr, up), after = marginHeights(o, posed, nullptr, up);
  int count = 0;
  for (size_t k = 1; k + 1 < o.upperArc.size(); ++k) count += after[k] < -tolerance && before[k] >= -tolerance;
  return count;
}

Vec3 faceUp(const OpeningMap& openings) {
  const int l = openings.find("eye_L"), r = openings.find("eye_R"), m = openings.find("mouth");
  if (l < 0 || r < 0 || m < 0) return Vec3::UnitY();
  const Vec3 eyes = 0.5 * (openings.openings[static_cast<size_t>(l)].centre + openings.openings[static_cast<size_t>(r)].centre);
  const Vec3 up = eyes - openings.openings[static_cast<size_t>(m)].centre;
  return up.norm() > 0.0 ? Vec3(up.normalized()) : Vec3::UnitY();
}

namespace {
double distanceTo(const std::vector<int>& line, const MatrixX3d& V, const Vec3& p) {
  return (nearestOnPolyline(line, V, p).point - p).norm();
}
}  // namespace

double openingGap(const Opening& o, const MatrixX3d& V) {
  if (!o.upperArc.empty() && o.upperArc.size() >= 3 && o.lowerArc.size() >= 2) {
    // The middle half of the upper arc against the whole lower arc.
    const size_t m = o.upperArc.size();
    double sum = 0.0;
    int count = 0;
    for (size_t k = m / 4; k <= (3 * m) / 4 && k < m; ++k) {
      sum += distanceTo(o.lowerArc, V, V.row(o.upperArc[k]).transpose());
      ++count;
    }
    return count ? sum / count : 0.0;
  }
  // The margin points: the lower ones ordered from corner A to corner B, with the corners.
  const Vec3 a = V.row(o.cornerA).transpose(), axis = V.row(o.cornerB).transpose() - a;
  std::vector<int> lower = o.lowerGap;
  std::sort(lower.begin(), lower.end(),
            [&](int p, int q) { return (V.row(p).transpose() - a).dot(axis) < (V.row(q).transpose() - a).dot(axis); });
  double sum = 0.0;
  for (int v : o.upperGap) sum += distanceTo(lower, V, V.row(v).transpose());
  return o.upperGap.empty() ? 0.0 : sum / static_cast<double>(o.upperGap.size());
}

}  // namespace mien
