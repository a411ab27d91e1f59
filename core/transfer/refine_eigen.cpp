#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/refine.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <set>

namespace mien {

namespace detail {

namespace {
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
}  // namespace

RefineResult refineEigen(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                         const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                         const RefineOptions& options, Progress* progress) {
  const Eigen::Index n = deformed.rows();
  const TriangleIndex surface(targetV, targetF);
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
  RefineResult r;
  r.solver = "eigen";
  r.points.assign(static_cast<size_t>(n), {});
  const auto edges = uniqueEdges(faces);
  // Edge-difference operator E (#edges by #V) and its Gram matrix.
  std::vector<Eigen::Triplet<double>> et;
  for (size_t e = 0; e < edges.size(); ++e) {
    et.emplace_back(static_cast<int>(e), edges[e].first, 1.0);
    et.emplace_back(static_cast<int>(e), edges[e].second, -1.0);
  }
  Eigen::SparseMatrix<double> E(static_cast<Eigen::Index>(edges.size()), n);
  E.setFromTriplets(et.begin(), et.end());
  const Eigen::SparseMatrix<double> EtE = E.transpose() * E;
  const MatrixX3d shapeRhs = E.transpose() * (E * deformed);
  Eigen::VectorXd dataWeight(n);
  for (Eigen::Index i = 0; i < n; ++i) dataWeight(i) = fitted(i) ? 1.0 : options.anchorWeight;

  MatrixX3d x = mapped;
  MatrixX3d closest(n, 3);
  auto project = [&](MatrixX3d& pts, std::vector<SurfacePoint>* where) {
#pragma omp parallel for schedule(dynamic, 256)
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!fitted(i)) {
        closest.row(i) = deformed.row(i);
        continue;
      }
      const SurfaceHit hit = surface.closestPoint(pts.row(i).transpose());
      closest.row(i) = hit.position.transpose();
      if (where) (*where)[static_cast<size_t>(i)] = hit.point;
    }
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (int it = 0; it < options.iterations; ++it) {
    checkpoint(progress, 0.8 * it / std::max(1, options.iterations), "refining the fit");
    const double t = options.iterations > 1 ? static_cast<double>(it) / (options.iterations - 1) : 1.0;
    const double w = options.shapeWeight * std::pow(1.0 / 8.0, t);
    project(x, nullptr);
    Eigen::SparseMatrix<double> A = w * EtE;
    for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += dataWeight(i);
    if (it == 0) solver.analyzePattern(A);
    solver.factorize(A);
    if (solver.info() != Eigen::Success) throw SolverFailure("refine: the fit's linear system could not be factorised");
    MatrixX3d b = w * shapeRhs;
    for (Eigen::Index i = 0; i < n; ++i) b.row(i) += dataWeight(i) * closest.row(i);  // the deformed position outside the mask
    x = solver.solve(b);
    if (solver.info() != Eigen::Success || !x.allFinite()) throw SolverFailure("refine: the fit's linear solve failed");
    ++r.iterations;
  }
  // Onto the surface, then untangle what is still folded.
  project(x, &r.points);
  for (Eigen::Index i = 0; i < n; ++i)
    if (fitted(i)) x.row(i) = closest.row(i);
  const FaceMesh mesh(deformed, faces);
  OrderCheckOptions check;
  check.mask = mask;
  r.after = checkNeighbourOrder(deformed, faces, x, surfaceNormalsAt(targetV, targetF, r.points), check);
  std::vector<std::vector<int>> rings(static_cast<size_t>(n));
  for (int rounds = 0; rounds < options.untangleRounds && r.after.count() > 0; ++rounds) {
    checkpoint(progress, 0.8 + 0.2 * rounds / std::max(1, options.untangleRounds), "removing fold-overs");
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
      if (!move[static_cast<size_t>(v)] || !fitted(v)) continue;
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
    r.after = checkNeighbourOrder(deformed, faces, x, surfaceNormalsAt(targetV, targetF, r.points), check);
    ++r.untangleRounds;
  }
  r.positions = x;
  checkpoint(progress, 1.0, "refined");
  return r;
}

}  // namespace detail

}  // namespace mien
