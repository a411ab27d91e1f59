// The refine stage's entry point: checks, solver choice, the "before" report. The solvers are in
// refine_eigen.cpp (and refine_ceres.cpp when built with Ceres).
#include "core/transfer/refine.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"

#include <algorithm>
#include <set>

namespace mien {

namespace detail {

std::vector<std::pair<int, int>> uniqueEdges(const PolygonList& faces) {
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < faces.size(); ++f) {
    const auto c = faces.face(f);
    for (size_t k = 0; k < c.size(); ++k) {
      const int a = c[k], b = c[(k + 1) % c.size()];
      if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return {edges.begin(), edges.end()};
}

MatrixX3d normalsAt(const MatrixX3d& targetNormals, const MatrixX3i& targetF, const std::vector<SurfacePoint>& points) {
  MatrixX3d out = MatrixX3d::Zero(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    if (!p.valid()) continue;
    Vec3 n = Vec3::Zero();
    for (int k = 0; k < 3; ++k) n += p.bary(k) * targetNormals.row(targetF(p.face, k)).transpose();
    out.row(static_cast<Eigen::Index>(i)) = n.normalized().transpose();
  }
  return out;
}

void projectAndUntangle(const MatrixX3d& deformed, const PolygonList& faces, const std::vector<char>& mask,
                        const MatrixX3i& targetF, const TriangleIndex& surface, const MatrixX3d& targetNormals,
                        const NeighbourOrderCheck& check, MatrixX3d x, const RefineOptions& options, Progress* progress,
                        RefineResult& r) {
  const Eigen::Index n = deformed.rows();
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
  r.points.assign(static_cast<size_t>(n), {});
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!fitted(i)) continue;
    const SurfaceHit hit = surface.closestPoint(x.row(i).transpose());
    x.row(i) = hit.position.transpose();
    r.points[static_cast<size_t>(i)] = hit.point;
  }
  // Pins (already on the target) are exact and stay where they are.
  std::vector<char> pinned(static_cast<size_t>(n), 0);
  for (const FitPin& pin : options.pins) {
    const SurfaceHit hit = surface.closestPoint(pin.position);
    x.row(pin.vertex) = hit.position.transpose();
    r.points[static_cast<size_t>(pin.vertex)] = hit.point;
    pinned[static_cast<size_t>(pin.vertex)] = 1;
  }
  // Then untangle what is still folded.
  const FaceMesh mesh(deformed, faces);
  r.after = check(x, normalsAt(targetNormals, targetF, r.points));
  std::vector<std::vector<int>> rings(static_cast<size_t>(n));
  for (int rounds = 0; rounds < options.untangleRounds && r.after.count() > 0; ++rounds) {
    checkpoint(progress, static_cast<double>(rounds) / std::max(1, options.untangleRounds), "removing fold-overs");
    std::vector<char> move(static_cast<size_t>(n), 0);
    for (int v : r.after.violations) move[static_cast<size_t>(v)] = 1;
    // A fold is often wider than one vertex: the region grows by a ring every few rounds.
    const int grow = 1 + rounds / 5;
    for (int g = 0; g < grow; ++g) {
      std::vector<char> next = move;
      for (int v = 0; v < n; ++v) {
        if (!move[static_cast<size_t>(v)]) continue;
        auto& ring = rings[static_cast<size_t>(v)];
        if (ring.empty()) ring = mesh.oneRing(v);
        for (int u : ring)
          if (fitted(u)) next[static_cast<size_t>(u)] = 1;
      }
      move.swap(next);
    }
    // Each moved vertex goes where its neighbours put it with the template's local shape (the mean of
    // x_u + d_v - d_u; in later rounds blended toward their plain centroid, which always unfolds), then
    // back onto the surface.
    const double shape = rounds < options.untangleRounds / 2 ? 1.0 : 0.0;
    for (int v = 0; v < n; ++v) {
      if (!move[static_cast<size_t>(v)] || !fitted(v) || pinned[static_cast<size_t>(v)]) continue;
      auto& ring = rings[static_cast<size_t>(v)];
      if (ring.empty()) ring = mesh.oneRing(v);
      if (ring.empty()) continue;
      Vec3 c = Vec3::Zero();
      for (int u : ring) c += (x.row(u) + shape * (deformed.row(v) - deformed.row(u))).transpose();
      c /= static_cast<double>(ring.size());
      const SurfaceHit hit = surface.closestPoint(c);
      x.row(v) = hit.position.transpose();
      r.points[static_cast<size_t>(v)] = hit.point;
    }
    r.after = check(x, normalsAt(targetNormals, targetF, r.points));
    ++r.untangleRounds;
  }
  r.positions = x;
}

}  // namespace detail

MatrixX3d surfaceNormalsAt(const MatrixX3d& targetV, const MatrixX3i& targetF, const std::vector<SurfacePoint>& points) {
  return detail::normalsAt(vertexNormals(targetV, PolygonList::fromTriangles(targetF), Vec3(0, 0, 1)), targetF, points);
}

RefineResult refineCorrespondence(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                                  const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                                  const RefineOptions& options, Progress* progress) {
  if (targetF.rows() == 0) throw InvalidInput("refine: the target has no triangles");
  const auto surface = buildTriangleIndex(targetV, targetF, progress, 0.0, "refining the fit");
  SubProgress rest(progress, 0.05, 1.0);
  return refineCorrespondence(deformed, faces, mapped, mask, targetV, targetF, *surface, options, rest.get());
}

RefineResult refineCorrespondence(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                                  const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                                  const TriangleIndex& surface, const RefineOptions& options, Progress* progress) {
  const Eigen::Index n = deformed.rows();
  if (mapped.rows() != n) throw InvalidInput("refine: the mapped and template vertex counts differ");
  if (!mask.empty() && static_cast<Eigen::Index>(mask.size()) != n)
    throw InvalidInput("refine: the mask needs one flag per vertex");
  if (targetF.rows() == 0) throw InvalidInput("refine: the target has no triangles");
  if (options.iterations < 0 || options.untangleRounds < 0 || !(options.shapeWeight > 0.0) || !(options.anchorWeight > 0.0))
    throw InvalidInput("refine: iterations and rounds must be >= 0, weights > 0");
  RefineSolver solver = options.solver;
  if (solver == RefineSolver::Auto) solver = MIEN_HAVE_CERES ? RefineSolver::Ceres : RefineSolver::Eigen;
  if (solver == RefineSolver::Ceres && !MIEN_HAVE_CERES)
    throw SolverFailure("refine: this build of Mien has no Ceres (configure with MIEN_WITH_CERES=ON); use the Eigen solver");
  // Built once for every stage below: the target's normals and the order check (the index is given).
  checkpoint(progress, 0.0, "refining the fit");
  RefineOptions o = options;  // the pins projected onto the target
  for (FitPin& pin : o.pins) {
    if (pin.vertex < 0 || pin.vertex >= n)
      throw InvalidInput("refine: a pin names vertex " + std::to_string(pin.vertex) + ", out of range");
    if (!mask.empty() && !mask[static_cast<size_t>(pin.vertex)])
      throw InvalidInput("refine: pinned vertex " + std::to_string(pin.vertex) + " is outside the fitted part");
    if (!pin.position.allFinite())
      throw InvalidInput("refine: the pin of vertex " + std::to_string(pin.vertex) + " is not finite");
    pin.position = surface.closestPoint(pin.position).position;
  }
  const MatrixX3d targetNormals = vertexNormals(targetV, PolygonList::fromTriangles(targetF), Vec3(0, 0, 1));
  checkpoint(progress, 0.1, "refining the fit");
  OrderCheckOptions checkOptions;
  checkOptions.mask = mask;
  const NeighbourOrderCheck check(deformed, faces, checkOptions);
  RefineResult r;
  std::vector<SurfacePoint> start(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    if (mask.empty() || mask[static_cast<size_t>(i)])
      start[static_cast<size_t>(i)] = surface.closestPoint(mapped.row(i).transpose()).point;
  r.before = check(mapped, detail::normalsAt(targetNormals, targetF, start));
  if (solver == RefineSolver::None) {
    r.solver = "none";
    r.positions = mapped;
    r.points = std::move(start);
    r.after = r.before;
    return r;
  }
  SubProgress solveProgress(progress, 0.0, 0.8);
#if MIEN_HAVE_CERES
  const bool ceres = solver == RefineSolver::Ceres;
#else
  const bool ceres = false;
#endif
  r.solver = ceres ? "ceres" : "eigen";
  const MatrixX3d solved = ceres
                               ? detail::solveCeres(deformed, faces, mapped, mask, surface, o, solveProgress.get(), r.iterations)
                               : detail::solveEigen(deformed, faces, mapped, mask, surface, o, solveProgress.get(), r.iterations);
  SubProgress untangleProgress(progress, 0.8, 1.0);
  detail::projectAndUntangle(deformed, faces, mask, targetF, surface, targetNormals, check, solved, o, untangleProgress.get(), r);
  if (ceres && r.after.count() > 0) {
    // Folds the Ceres result kept through untangling: the Eigen refine from the same start, and the
    // result with fewer folds is kept (on ICT -> facecap Ceres alone left 19, Eigen none).
    int more = 0;
    const MatrixX3d again = detail::solveEigen(deformed, faces, mapped, mask, surface, o, nullptr, more);
    RefineResult second;
    detail::projectAndUntangle(deformed, faces, mask, targetF, surface, targetNormals, check, again, o, nullptr, second);
    if (second.after.count() < r.after.count()) {
      r.positions = std::move(second.positions);
      r.points = std::move(second.points);
      r.after = std::move(second.after);
      r.untangleRounds += second.untangleRounds;
      r.iterations += more;
      r.solver = "eigen (Ceres left folds)";
    }
  }
  if (o.pins.empty() && r.after.count() > r.before.count()) {
    // The refine must never leave more folds than it was given (a coarse template onto a dense head
    // with many inner parts can be pulled into them): the mapping is kept as it was.
    r.positions = mapped;
    r.points = std::move(start);
    r.after = r.before;
    r.solver += " (added folds: the mapping was kept)";
  }
  return r;
}

}  // namespace mien
