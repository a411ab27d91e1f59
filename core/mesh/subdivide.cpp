#include "core/mesh/subdivide.h"

#include "core/base/errors.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace mien {

namespace {
SubdividedMesh splitOnce(const MatrixX3d& V, const MatrixX3i& F) {
  const Eigen::Index n = V.rows(), t = F.rows();
  // One midpoint per edge: the edges sorted by (min, max), each numbered after the vertices.
  std::vector<std::pair<std::pair<int, int>, Eigen::Index>> edges;
  edges.reserve(static_cast<size_t>(3 * t));
  for (Eigen::Index f = 0; f < t; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      edges.push_back({{std::min(a, b), std::max(a, b)}, 3 * f + k});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<int> midpoint(static_cast<size_t>(3 * t), -1);
  std::vector<std::pair<int, int>> unique;
  for (size_t i = 0; i < edges.size(); ++i) {
    if (i == 0 || edges[i].first != edges[i - 1].first) unique.push_back(edges[i].first);
    midpoint[static_cast<size_t>(edges[i].second)] = static_cast<int>(n + static_cast<Eigen::Index>(unique.size()) - 1);
  }
  SubdividedMesh out;
  out.positions.resize(n + static_cast<Eigen::Index>(unique.size()), 3);
  out.positions.topRows(n) = V;
  for (size_t e = 0; e < unique.size(); ++e)
    out.positions.row(n + static_cast<Eigen::Index>(e)) = 0.5 * (V.row(unique[e].first) + V.row(unique[e].second));
  out.triangles.resize(4 * t, 3);
  for (Eigen::Index f = 0; f < t; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const int ab = midpoint[static_cast<size_t>(3 * f)], bc = midpoint[static_cast<size_t>(3 * f + 1)],
              ca = midpoint[static_cast<size_t>(3 * f + 2)];
    out.triangles.row(4 * f) << a, ab, ca;
    out.triangles.row(4 * f + 1) << ab, b, bc;
    out.triangles.row(4 * f + 2) << ca, bc, c;
    out.triangles.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}
}  // namespace

SubdividedMesh subdivideMidpoints(const MatrixX3d& V, const MatrixX3i& F, int levels) {
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw InvalidInput("subdivide: a triangle names a vertex out of range");
  SubdividedMesh out{V, F, 0};
  for (int l = 0; l < levels; ++l) {
    const int done = out.levels;
    out = splitOnce(out.positions, out.triangles);
    out.levels = done + 1;
  }
  return out;
}

SubdividedMesh subdivideUntil(const MatrixX3d& V, const MatrixX3i& F, Eigen::Index vertices, int maxLevels) {
  SubdividedMesh out = subdivideMidpoints(V, F, 0);
  while (out.positions.rows() <= vertices && out.levels < maxLevels && out.triangles.rows() > 0) {
    const int done = out.levels;
    out = splitOnce(out.positions, out.triangles);
    out.levels = done + 1;
  }
  return out;
}

}  // namespace mien
