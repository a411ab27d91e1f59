#include "core/mesh/vertex_clustering.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mien {

ClusteredMesh clusterVertices(const MatrixX3d& V, const MatrixX3i& T, int targetTriangles) {
  if (T.rows() > 0 && (T.minCoeff() < 0 || T.maxCoeff() >= V.rows()))
    throw InvalidInput("clustering: triangle index out of range");
  ClusteredMesh out;
  targetTriangles = std::max(targetTriangles, 100);
  if (T.rows() <= targetTriangles) {
    out.positions = V;
    out.triangles = T;
    return out;
  }
  Box3 box;
  for (Eigen::Index i = 0; i < V.rows(); ++i) box.extend(V.row(i).transpose());
  // A surface of area A with cell size h keeps about 2 A / h^2 triangles; estimate A from the input.
  double area = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    area += 0.5 * (V.row(T(t, 1)) - V.row(T(t, 0))).cross(V.row(T(t, 2)) - V.row(T(t, 0))).norm();
  const double h = std::max(std::sqrt(2.0 * area / targetTriangles), 1e-12 * std::max(box.diagonal(), 1e-300));
  std::unordered_map<std::uint64_t, int> cellOf;
  cellOf.reserve(static_cast<size_t>(targetTriangles));
  std::vector<int> cluster(static_cast<size_t>(V.rows()));
  std::vector<Vec3> sum;
  std::vector<int> count;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Vec3 q = ((V.row(i).transpose() - box.min) / h).array().floor();
    const auto key = (static_cast<std::uint64_t>(q.x()) & 0x1fffff) | ((static_cast<std::uint64_t>(q.y()) & 0x1fffff) << 21) |
                     ((static_cast<std::uint64_t>(q.z()) & 0x1fffff) << 42);
    auto [it, inserted] = cellOf.emplace(key, static_cast<int>(sum.size()));
    if (inserted) {
      sum.emplace_back(Vec3::Zero());
      count.push_back(0);
    }
    cluster[static_cast<size_t>(i)] = it->second;
    sum[static_cast<size_t>(it->second)] += V.row(i).transpose();
    ++count[static_cast<size_t>(it->second)];
  }
  out.positions.resize(static_cast<Eigen::Index>(sum.size()), 3);
  for (size_t c = 0; c < sum.size(); ++c) out.positions.row(static_cast<Eigen::Index>(c)) = (sum[c] / count[c]).transpose();
  std::vector<int> kept;
  kept.reserve(static_cast<size_t>(targetTriangles) * 3);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const int a = cluster[static_cast<size_t>(T(t, 0))], b = cluster[static_cast<size_t>(T(t, 1))],
              c = cluster[static_cast<size_t>(T(t, 2))];
    if (a != b && b != c && a != c) kept.insert(kept.end(), {a, b, c});
  }
  out.triangles = Eigen::Map<const MatrixX3i>(kept.data(), static_cast<Eigen::Index>(kept.size() / 3), 3);
  return out;
}

}  // namespace mien
