#include "core/transfer/copy_expressions.h"

#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"
#include "core/spatial/triangle_index.h"

#include <algorithm>

namespace mien {

MatrixX3d copyExpressionDelta(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& templateDeltas,
                              const CopyOptions& options) {
  const Eigen::Index n = fit.fitted.rows();
  if (templateDeltas.rows() != n) throw InvalidInput("copy expression: the expression and the template differ in vertex count");
  if (!templateDeltas.allFinite()) throw InvalidInput("copy expression: NaN or infinite offsets");
  MatrixX3d out = fit.alignment.transform.applyToVectors(templateDeltas);
  if (!options.scaleLocally) return out;
  const FaceMesh mesh(fit.aligned, templateF);
#pragma omp parallel for schedule(dynamic, 512)
  for (Eigen::Index v = 0; v < n; ++v) {
    if (out.row(v).squaredNorm() == 0.0) continue;
    double a = 0.0, b = 0.0;
    for (int u : mesh.oneRing(static_cast<int>(v))) {
      a += (fit.fitted.row(u) - fit.fitted.row(v)).norm();
      b += (fit.aligned.row(u) - fit.aligned.row(v)).norm();
    }
    if (b > 0.0) out.row(v) *= std::clamp(a / b, options.minRatio, options.maxRatio);
  }
  return out;
}

TargetReadout::TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, double coverNear,
                             double coverFar) {
  if (!(coverNear >= 0.0) || !(coverFar > coverNear)) throw InvalidInput("target readout: needs 0 <= coverNear < coverFar");
  const MatrixX3i T = templateF.triangulate();
  std::vector<int> keep;
  for (Eigen::Index f = 0; f < T.rows(); ++f) {
    bool all = true;
    for (int k = 0; k < 3; ++k) all = all && (fit.mask.empty() || fit.mask[static_cast<size_t>(T(f, k))]);
    if (all) keep.push_back(static_cast<int>(f));
  }
  if (keep.empty()) throw InvalidInput("target readout: the fit has no fitted triangles");
  m_triangles.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k) m_triangles.row(static_cast<Eigen::Index>(k)) = T.row(keep[k]);
  const TriangleIndex surface(fit.fitted, m_triangles);
  const Eigen::Index w = targetV.rows();
  m_points.assign(static_cast<size_t>(w), {});
  m_weight.assign(static_cast<size_t>(w), 0.0);
  const double near = coverNear * fit.targetDiagonal, far = coverFar * fit.targetDiagonal;
  int covered = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : covered)
  for (Eigen::Index j = 0; j < w; ++j) {
    const SurfaceHit hit = surface.closestPoint(targetV.row(j).transpose());
    m_points[static_cast<size_t>(j)] = hit.point;
    const double t = std::clamp((hit.distance - near) / (far - near), 0.0, 1.0);
    m_weight[static_cast<size_t>(j)] = 1.0 - t * t * (3.0 - 2.0 * t);
    covered += hit.distance <= near;
  }
  m_covered = covered;
}

MatrixX3d TargetReadout::apply(const MatrixX3d& fittedDeltas) const {
  MatrixX3d out(static_cast<Eigen::Index>(m_points.size()), 3);
  for (size_t j = 0; j < m_points.size(); ++j) {
    const SurfacePoint& p = m_points[j];
    Vec3 d = Vec3::Zero();
    for (int k = 0; k < 3; ++k) d += p.bary(k) * fittedDeltas.row(m_triangles(p.face, k)).transpose();
    out.row(static_cast<Eigen::Index>(j)) = m_weight[j] * d.transpose();
  }
  return out;
}

}  // namespace mien
