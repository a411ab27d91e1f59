#include "core/anim/mirror_map.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <cmath>

namespace mien {

Vec3 MirrorMap::reflect(const Vec3& p, bool offset) const {
  return offset ? Vec3(-p.x(), p.y(), p.z()) : Vec3(2.0 * planeX - p.x(), p.y(), p.z());
}

Vec3 MirrorMap::sample(const MatrixX3d& field, int v) const {
  const SurfacePoint& s = image[static_cast<size_t>(v)];
  Vec3 out = Vec3::Zero();
  for (int k = 0; k < 3; ++k) out += s.bary(k) * field.row(triangles(s.face, k)).transpose();
  return out;
}

MirrorMap mirrorMap(const MatrixX3d& V, const PolygonList& F, const MirrorOptions& options) {
  if (V.rows() == 0) throw InvalidInput("mirror map: the mesh has no vertices");
  if (!V.allFinite()) throw InvalidInput("mirror map: a position is not finite");
  MirrorMap m;
  m.triangles = F.triangulate();
  if (m.triangles.rows() == 0) throw InvalidInput("mirror map: the mesh has no faces");
  const PointIndex points(V);
  auto reflected = [&](double c) {
    MatrixX3d R = V;
    R.col(0) = (2.0 * c) - V.col(0).array();
    return R;
  };
  if (std::isfinite(options.planeX)) {
    m.planeX = options.planeX;
  } else {
    m.planeX = 0.5 * (V.col(0).minCoeff() + V.col(0).maxCoeff());
    for (int it = 0; it < options.planeIterations; ++it) {
      const std::vector<int> pair = points.nearest(reflected(m.planeX));
      double sum = 0.0;
      for (Eigen::Index v = 0; v < V.rows(); ++v) sum += 0.5 * (V(v, 0) + V(pair[static_cast<size_t>(v)], 0));
      m.planeX = sum / static_cast<double>(V.rows());
    }
  }
  const MatrixX3d R = reflected(m.planeX);
  m.nearestVertex = points.nearest(R);
  const TriangleIndex surface(V, m.triangles);
  m.image.resize(static_cast<size_t>(V.rows()));
  m.distance.resize(static_cast<size_t>(V.rows()));
  parallelFor(static_cast<int>(V.rows()), 1024, [&](int from, int to) {
    for (Eigen::Index v = from; v < to; ++v) {
      const SurfaceHit hit = surface.closestPoint(R.row(v).transpose());
      m.image[static_cast<size_t>(v)] = hit.point;
      m.distance[static_cast<size_t>(v)] = hit.distance;
    }
  });
  double edges = 0.0;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) edges += (V.row(m.triangles(t, 1)) - V.row(m.triangles(t, 0))).norm();
  m.meanEdge = edges / static_cast<double>(m.triangles.rows());
  return m;
}

}  // namespace mien
