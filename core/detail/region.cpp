#include "core/detail/region.h"

#include "core/base/errors.h"
#include "core/spatial/point_index.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace mien {

namespace {
// Position of each mesh vertex in the region's list, -1 outside.
std::vector<int> slots(const MeshPart& mesh, const VertexRegion& region) {
  std::vector<int> at(static_cast<size_t>(mesh.vertexCount()), -1);
  for (size_t i = 0; i < region.vertices.size(); ++i) at[static_cast<size_t>(region.vertices[i])] = static_cast<int>(i);
  return at;
}

double meanEdge(const MeshPart& mesh) {
  double sum = 0.0;
  long count = 0;
  for (int f = 0; f < mesh.faces.size(); ++f) {
    const auto face = mesh.faces.face(f);
    for (size_t c = 0; c < face.size(); ++c) {
      sum += (mesh.positions.row(face[c]) - mesh.positions.row(face[(c + 1) % face.size()])).norm();
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}
}  // namespace

std::vector<std::vector<int>> vertexNeighbours(const PolygonList& faces, int vertexCount) {
  std::vector<std::vector<int>> n(static_cast<size_t>(vertexCount));
  for (int f = 0; f < faces.size(); ++f) {
    const auto face = faces.face(f);
    for (size_t c = 0; c < face.size(); ++c) {
      const int a = face[c], b = face[(c + 1) % face.size()];
      if (a == b) continue;
      n[static_cast<size_t>(a)].push_back(b);
      n[static_cast<size_t>(b)].push_back(a);
    }
  }
  for (auto& list : n) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return n;
}

VertexRegion checkedRegion(int vertexCount, VertexRegion region) {
  std::sort(region.vertices.begin(), region.vertices.end());
  region.vertices.erase(std::unique(region.vertices.begin(), region.vertices.end()), region.vertices.end());
  if (region.vertices.empty()) throw InvalidInput("region '" + region.name + "' has no vertices");
  if (region.vertices.front() < 0 || region.vertices.back() >= vertexCount)
    throw InvalidInput("region '" + region.name + "': vertex index " +
                       std::to_string(region.vertices.front() < 0 ? region.vertices.front() : region.vertices.back()) +
                       " is outside the mesh's " + std::to_string(vertexCount) + " vertices");
  return region;
}

VertexRegion checkedRegion(const MeshPart& mesh, VertexRegion region) {
  return checkedRegion(mesh.vertexCount(), std::move(region));
}

VertexRegion regionAround(const MeshPart& mesh, const Vec3& centre, double radius, const std::string& name) {
  if (!(radius > 0.0)) throw InvalidInput("region '" + name + "': the radius must be > 0");
  if (mesh.vertexCount() == 0) throw InvalidInput("region '" + name + "': the mesh has no vertices");
  const PointIndex index(mesh.positions);
  double d = 0.0;
  const int seed = index.nearest(centre, &d);
  if (d > radius) throw InvalidInput("region '" + name + "': no vertex within the radius of the centre");
  const std::vector<int> inBall = index.radius(centre, radius);
  std::vector<char> ball(static_cast<size_t>(mesh.vertexCount()), 0), seen(ball.size(), 0);
  for (int v : inBall) ball[static_cast<size_t>(v)] = 1;
  const auto nb = vertexNeighbours(mesh.faces, mesh.vertexCount());
  VertexRegion r{name, {}};
  std::vector<int> stack{seed};
  seen[static_cast<size_t>(seed)] = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    r.vertices.push_back(v);
    for (int w : nb[static_cast<size_t>(v)])
      if (ball[static_cast<size_t>(w)] && !seen[static_cast<size_t>(w)]) {
        seen[static_cast<size_t>(w)] = 1;
        stack.push_back(w);
      }
  }
  return checkedRegion(mesh, std::move(r));
}

VertexRegion growRegion(const MeshPart& mesh, const VertexRegion& region, int rings) {
  VertexRegion r = checkedRegion(mesh, region);
  const auto nb = vertexNeighbours(mesh.faces, mesh.vertexCount());
  for (int k = 0; k < rings; ++k) {
    std::vector<int> next = r.vertices;
    for (int v : r.vertices) next.insert(next.end(), nb[static_cast<size_t>(v)].begin(), nb[static_cast<size_t>(v)].end());
    r.vertices = std::move(next);
    r = checkedRegion(mesh, std::move(r));
  }
  return r;
}

VertexRegion shrinkRegion(const MeshPart& mesh, const VertexRegion& region, int rings) {
  VertexRegion r = checkedRegion(mesh, region);
  for (int k = 0; k < rings; ++k) {
    const std::vector<bool> border = regionBorder(mesh, r);
    std::vector<int> kept;
    for (size_t i = 0; i < r.vertices.size(); ++i)
      if (!border[i]) kept.push_back(r.vertices[i]);
    if (kept.empty()) throw InvalidInput("region '" + r.name + "': shrinking leaves no vertices");
    r.vertices = std::move(kept);
  }
  return r;
}

VertexRegion mirrorRegion(const MeshPart& mesh, const VertexRegion& region, const std::string& name, const Vec3& planePoint,
                          const Vec3& planeNormal) {
  const VertexRegion r = checkedRegion(mesh, region);
  const Vec3 n = planeNormal.normalized();
  const PointIndex index(mesh.positions);
  const double tolerance = 2.0 * meanEdge(mesh);
  VertexRegion out{name, {}};
  for (int v : r.vertices) {
    const Vec3 p = mesh.positions.row(v).transpose();
    const Vec3 image = p - 2.0 * (p - planePoint).dot(n) * n;
    double d = 0.0;
    const int w = index.nearest(image, &d);
    if (d <= tolerance) out.vertices.push_back(w);
  }
  if (out.vertices.empty()) throw InvalidInput("region '" + r.name + "': no vertex has a mirror image on the mesh");
  return checkedRegion(mesh, std::move(out));
}

std::vector<bool> regionBorder(const MeshPart& mesh, const VertexRegion& region) {
  const std::vector<int> at = slots(mesh, region);
  std::vector<bool> border(region.vertices.size(), false);
  // Edges used by one face only are on the mesh's boundary; an edge to a vertex outside is the region's.
  std::vector<std::pair<int, int>> edges;
  for (int f = 0; f < mesh.faces.size(); ++f) {
    const auto face = mesh.faces.face(f);
    for (size_t c = 0; c < face.size(); ++c) {
      const int a = face[c], b = face[(c + 1) % face.size()];
      const bool ina = at[static_cast<size_t>(a)] >= 0, inb = at[static_cast<size_t>(b)] >= 0;
      if (ina && !inb) border[static_cast<size_t>(at[static_cast<size_t>(a)])] = true;
      if (inb && !ina) border[static_cast<size_t>(at[static_cast<size_t>(b)])] = true;
      if (ina && inb) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      border[static_cast<size_t>(at[static_cast<size_t>(edges[i].first)])] = true;
      border[static_cast<size_t>(at[static_cast<size_t>(edges[i].second)])] = true;
    }
    i = j;
  }
  return border;
}

std::vector<double> borderDistance(const MeshPart& mesh, const VertexRegion& region) {
  const std::vector<int> at = slots(mesh, region);
  const std::vector<bool> border = regionBorder(mesh, region);
  const auto nb = vertexNeighbours(mesh.faces, mesh.vertexCount());
  std::vector<double> dist(region.vertices.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (size_t i = 0; i < border.size(); ++i)
    if (border[i]) {
      dist[i] = 0.0;
      queue.emplace(0.0, static_cast<int>(i));
    }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[static_cast<size_t>(i)]) continue;
    const int v = region.vertices[static_cast<size_t>(i)];
    for (int w : nb[static_cast<size_t>(v)]) {
      const int j = at[static_cast<size_t>(w)];
      if (j < 0) continue;
      const double nd = d + (mesh.positions.row(v) - mesh.positions.row(w)).norm();
      if (nd < dist[static_cast<size_t>(j)]) {
        dist[static_cast<size_t>(j)] = nd;
        queue.emplace(nd, j);
      }
    }
  }
  // A region with no border (a whole closed piece): every vertex is equally far, so damping is flat.
  for (double& d : dist)
    if (!std::isfinite(d)) d = std::numeric_limits<double>::max();
  return dist;
}

}  // namespace mien
