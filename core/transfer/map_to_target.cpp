#include "core/transfer/map_to_target.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

namespace mien {

MapResult mapToTarget(const MatrixX3d& points, const MatrixX3d& targetV, const MatrixX3i& targetF, const MapOptions& options,
                      Progress* progress) {
  if (targetV.rows() == 0 || targetF.rows() == 0) throw InvalidInput("map to target: the target has no triangles");
  if (!points.allFinite()) throw InvalidInput("map to target: a template position is NaN or infinite");
  const auto surface = buildTriangleIndex(targetV, targetF, progress, 0.0, "mapping onto the target");
  SubProgress rest(progress, 0.5, 1.0);
  return mapToTarget(points, targetV, targetF, *surface, options, rest.get());
}

MapResult mapToTarget(const MatrixX3d& points, const MatrixX3d& targetV, const MatrixX3i& targetF, const TriangleIndex& surface,
                      const MapOptions& options, Progress* progress) {
  if (targetV.rows() == 0 || targetF.rows() == 0) throw InvalidInput("map to target: the target has no triangles");
  if (!points.allFinite()) throw InvalidInput("map to target: a template position is NaN or infinite");
  checkpoint(progress, 0.0, "mapping onto the target");
  MapResult r;
  const Eigen::Index n = points.rows();
  r.positions.resize(n, 3);
  r.points.assign(static_cast<size_t>(n), {});
  r.nearestVertex.assign(static_cast<size_t>(n), -1);
  if (options.method == MapMethod::NearestVertex) {
    const PointIndex index(targetV);
    r.nearestVertex = index.nearest(points);
    // The surface point of a vertex: a triangle that has it as a corner.
    std::vector<SurfacePoint> atVertex(static_cast<size_t>(targetV.rows()));
    for (Eigen::Index t = 0; t < targetF.rows(); ++t)
      for (int k = 0; k < 3; ++k) {
        SurfacePoint& s = atVertex[static_cast<size_t>(targetF(t, k))];
        if (s.valid()) continue;
        s.face = static_cast<int>(t);
        s.bary = Vec3::Zero();
        s.bary(k) = 1.0;
      }
    for (Eigen::Index i = 0; i < n; ++i) {
      const int j = r.nearestVertex[static_cast<size_t>(i)];
      r.positions.row(i) = targetV.row(j);
      r.points[static_cast<size_t>(i)] = atVertex[static_cast<size_t>(j)];
    }
  } else {
    parallelFor(static_cast<int>(n), 256, [&](int from, int to) {
      for (Eigen::Index i = from; i < to; ++i) {
        const SurfaceHit hit = surface.closestPoint(points.row(i).transpose());
        r.positions.row(i) = hit.position.transpose();
        r.points[static_cast<size_t>(i)] = hit.point;
      }
    });
  }
  checkpoint(progress, 0.9, "mapping onto the target");
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = (r.positions.row(i) - points.row(i)).norm();
    sum += d;
    r.maxDistance = std::max(r.maxDistance, d);
  }
  r.meanDistance = n > 0 ? sum / static_cast<double>(n) : 0.0;
  return r;
}

}  // namespace mien
