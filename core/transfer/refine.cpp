// The refine stage's entry point: checks, solver choice, the "before" report. The solvers are in
// refine_eigen.cpp (and refine_ceres.cpp when built with Ceres).
#include "core/transfer/refine.h"

#include "core/base/build_config.h"
#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <optional>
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

// The harmonic layout of each connected region of `move` (fitted, unpinned vertices): every vertex
// the mean of its neighbours, the region's rim (its neighbours outside it) held, solved exactly
// (sparse Cholesky). Seen along the region's mean target normal this is Tutte's embedding of the rim,
// which has no fold-over where the rim is convex. Each solved point goes back onto the target along
// that normal (the nearer hit in either direction, the closest point where neither hits), so the order
// seen on the tangent plane is kept.
template <typename RingOf, typename Fitted>
void harmonicRegions(RingOf ringOf, const std::vector<char>& move, Fitted fitted, const std::vector<char>& pinned,
                     const TriangleIndex& surface, const MatrixX3d& targetNormals, const MatrixX3i& targetF, MatrixX3d& x,
                     std::vector<SurfacePoint>& points) {
  const int n = static_cast<int>(x.rows());
  auto free = [&](int v) { return move[static_cast<size_t>(v)] && fitted(v) && !pinned[static_cast<size_t>(v)]; };
  std::vector<int> local(static_cast<size_t>(n), -1);
  for (int seed = 0; seed < n; ++seed) {
    if (!free(seed) || local[static_cast<size_t>(seed)] != -1) continue;
    std::vector<int> region{seed};
    local[static_cast<size_t>(seed)] = 0;
    for (size_t k = 0; k < region.size(); ++k)
      for (int u : ringOf(region[k]))
        if (free(u) && local[static_cast<size_t>(u)] == -1) {
          local[static_cast<size_t>(u)] = static_cast<int>(region.size());
          region.push_back(u);
        }
    const auto m = static_cast<Eigen::Index>(region.size());
    std::vector<Eigen::Triplet<double>> entries;
    MatrixX3d b = MatrixX3d::Zero(m, 3);
    Vec3 normal = Vec3::Zero();
    for (Eigen::Index i = 0; i < m; ++i) {
      const int v = region[static_cast<size_t>(i)];
      const std::vector<int>& ring = ringOf(v);
      entries.emplace_back(i, i, static_cast<double>(std::max<size_t>(ring.size(), 1)));
      for (int u : ring) {
        if (local[static_cast<size_t>(u)] >= 0)
          entries.emplace_back(i, local[static_cast<size_t>(u)], -1.0);
        else
          b.row(i) += x.row(u);
      }
      if (points[static_cast<size_t>(v)].valid())
        for (int k = 0; k < 3; ++k)
          normal += points[static_cast<size_t>(v)].bary(k) *
                    targetNormals.row(targetF(points[static_cast<size_t>(v)].face, k)).transpose();
    }
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    const MatrixX3d solved = solver.info() == Eigen::Success ? MatrixX3d(solver.solve(b)) : MatrixX3d();
    const bool along = normal.norm() > 1e-12;
    if (along) normal.normalize();
    for (Eigen::Index i = 0; i < m; ++i) {
      const int v = region[static_cast<size_t>(i)];
      local[static_cast<size_t>(v)] = -2;  // done: not in a later region
      if (solved.rows() != m || !solved.row(i).allFinite()) continue;
      const Vec3 p = solved.row(i).transpose();
      // Along the normal, no further than a few times the closest point's distance (a ray that misses
      // the face would cross the whole head).
      const SurfaceHit closest = surface.closestPoint(p);
      std::optional<SurfaceHit> hit;
      if (along) {
        const double reach = 4.0 * closest.distance + 1e-9;
        const auto up = surface.raycast(p, normal, reach), down = surface.raycast(p, -normal, reach);
        hit = up && (!down || up->distance < down->distance) ? up : down;
      }
      const SurfaceHit h = hit ? *hit : closest;
      x.row(v) = h.position.transpose();
      points[static_cast<size_t>(v)] = h.point;
    }
  }
}

void projectAndUntangle(const MatrixX3d& deformed, const PolygonList& faces, const std::vector<char>& mask,
                        const MatrixX3i& targetF, const TriangleIndex& surface, const MatrixX3d& targetNormals,
                        const NeighbourOrderCheck& check, MatrixX3d x, const RefineOptions& options, Progress* progress,
                        RefineResult& r) {
  const Eigen::Index n = deformed.rows();
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
  r.points.assign(static_cast<size_t>(n), {});
  parallelFor(static_cast<int>(n), 256, [&](int from, int to) {
    for (Eigen::Index i = from; i < to; ++i) {
      if (!fitted(i)) continue;
      const SurfaceHit hit = surface.closestPoint(x.row(i).transpose());
      x.row(i) = hit.position.transpose();
      r.points[static_cast<size_t>(i)] = hit.point;
    }
  });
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
  auto ringOf = [&](int v) -> const std::vector<int>& {
    auto& ring = rings[static_cast<size_t>(v)];
    if (ring.empty()) ring = mesh.oneRing(v);
    return ring;
  };
  auto grown = [&](const std::vector<int>& seeds, int by) {
    std::vector<char> move(static_cast<size_t>(n), 0);
    for (int v : seeds) move[static_cast<size_t>(v)] = 1;
    for (int g = 0; g < by; ++g) {
      std::vector<char> next = move;
      for (int v = 0; v < n; ++v) {
        if (!move[static_cast<size_t>(v)]) continue;
        for (int u : ringOf(v))
          if (fitted(u)) next[static_cast<size_t>(u)] = 1;
      }
      move.swap(next);
    }
    return move;
  };
  // The fewest folds seen: a round may add some elsewhere, and the result is the best state.
  MatrixX3d best = x;
  std::vector<SurfacePoint> bestPoints = r.points;
  OrderCheckResult bestReport = r.after;
  for (int rounds = 0; rounds < options.untangleRounds && r.after.count() > 0; ++rounds) {
    checkpoint(progress, static_cast<double>(rounds) / std::max(1, options.untangleRounds), "removing fold-overs");
    // A fold is often wider than one vertex: the region grows by a ring every few rounds.
    const std::vector<char> move = grown(r.after.violations, 1 + rounds / 5);
    // Each moved vertex goes where its neighbours put it with the template's local shape (the mean of
    // x_u + d_v - d_u; in later rounds their plain centroid, which always unfolds), then back onto
    // the surface.
    const double shape = rounds < options.untangleRounds / 2 ? 1.0 : 0.0;
    MatrixX3d smoothed = x;
    std::vector<SurfacePoint> smoothedPoints = r.points;
    for (int v = 0; v < n; ++v) {
      if (!move[static_cast<size_t>(v)] || !fitted(v) || pinned[static_cast<size_t>(v)]) continue;
      const std::vector<int>& ring = ringOf(v);
      if (ring.empty()) continue;
      Vec3 c = Vec3::Zero();
      for (int u : ring) c += (x.row(u) + shape * (deformed.row(v) - deformed.row(u))).transpose();
      c /= static_cast<double>(ring.size());
      const SurfaceHit hit = surface.closestPoint(c);
      smoothed.row(v) = hit.position.transpose();
      smoothedPoints[static_cast<size_t>(v)] = hit.point;
    }
    OrderCheckResult after = check(smoothed, normalsAt(targetNormals, targetF, smoothedPoints));
    if (rounds % 2 == 1 || shape == 0.0) {
      // Every other round, and every round once the shape is let go: also the harmonic layout of small
      // regions round the folds (harmonicRegions); the better of the two goes on.
      MatrixX3d laid = x;
      std::vector<SurfacePoint> laidPoints = r.points;
      harmonicRegions(ringOf, grown(r.after.violations, 1 + (rounds % 4)), fitted, pinned, surface, targetNormals, targetF, laid,
                      laidPoints);
      OrderCheckResult laidAfter = check(laid, normalsAt(targetNormals, targetF, laidPoints));
      if (laidAfter.count() < after.count()) {
        smoothed.swap(laid);
        smoothedPoints.swap(laidPoints);
        after = std::move(laidAfter);
      }
    }
    x.swap(smoothed);
    r.points.swap(smoothedPoints);
    r.after = std::move(after);
    ++r.untangleRounds;
    if (r.after.count() < bestReport.count()) {
      best = x;
      bestPoints = r.points;
      bestReport = r.after;
    }
  }
  x = std::move(best);
  r.points = std::move(bestPoints);
  r.after = std::move(bestReport);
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
