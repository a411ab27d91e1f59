// The refine stage's entry point: checks, solver choice, the "before" report. The solvers are in
// refine_eigen.cpp (and refine_ceres.cpp when built with Ceres).
#include "core/transfer/refine.h"

#include "core/base/errors.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"

namespace mien {

MatrixX3d surfaceNormalsAt(const MatrixX3d& targetV, const MatrixX3i& targetF, const std::vector<SurfacePoint>& points) {
  const MatrixX3d N = vertexNormals(targetV, PolygonList::fromTriangles(targetF), Vec3(0, 0, 1));
  MatrixX3d out = MatrixX3d::Zero(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    if (!p.valid()) continue;
    Vec3 n = Vec3::Zero();
    for (int k = 0; k < 3; ++k) n += p.bary(k) * N.row(targetF(p.face, k)).transpose();
    out.row(static_cast<Eigen::Index>(i)) = n.normalized().transpose();
  }
  return out;
}

RefineResult refineCorrespondence(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                                  const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                                  const RefineOptions& options, Progress* progress) {
  const Eigen::Index n = deformed.rows();
  if (mapped.rows() != n) throw InvalidInput("refine: the mapped and template vertex counts differ");
  if (!mask.empty() && static_cast<Eigen::Index>(mask.size()) != n)
    throw InvalidInput("refine: the mask needs one flag per vertex");
  if (targetF.rows() == 0) throw InvalidInput("refine: the target has no triangles");
  if (options.iterations < 0 || options.untangleRounds < 0 || !(options.shapeWeight > 0.0) || !(options.anchorWeight > 0.0))
    throw InvalidInput("refine: iterations and rounds must be >= 0, weights > 0");
  RefineSolver solver = options.solver;
  if (solver == RefineSolver::Auto || solver == RefineSolver::Ceres) {
    // The Ceres solve is not part of this build yet: Auto uses Eigen, an explicit request fails.
    if (solver == RefineSolver::Ceres) throw SolverFailure("refine: the Ceres solver is not available in this build");
    solver = RefineSolver::Eigen;
  }
  if (solver == RefineSolver::None) {
    RefineResult r;
    r.solver = "none";
    r.positions = mapped;
    const TriangleIndex surface(targetV, targetF);
    r.points.assign(static_cast<size_t>(n), {});
    for (Eigen::Index i = 0; i < n; ++i)
      if (mask.empty() || mask[static_cast<size_t>(i)])
        r.points[static_cast<size_t>(i)] = surface.closestPoint(mapped.row(i).transpose()).point;
    OrderCheckOptions check;
    check.mask = mask;
    r.before = r.after = checkNeighbourOrder(deformed, faces, mapped, surfaceNormalsAt(targetV, targetF, r.points), check);
    return r;
  }
  RefineResult r = detail::refineEigen(deformed, faces, mapped, mask, targetV, targetF, options, progress);
  {
    std::vector<SurfacePoint> at(static_cast<size_t>(n));
    const TriangleIndex surface(targetV, targetF);
    for (Eigen::Index i = 0; i < n; ++i)
      if (mask.empty() || mask[static_cast<size_t>(i)])
        at[static_cast<size_t>(i)] = surface.closestPoint(mapped.row(i).transpose()).point;
    OrderCheckOptions check;
    check.mask = mask;
    r.before = checkNeighbourOrder(deformed, faces, mapped, surfaceNormalsAt(targetV, targetF, at), check);
  }
  return r;
}

}  // namespace mien
