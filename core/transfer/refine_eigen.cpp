#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/refine.h"

#include <Eigen/SparseCholesky>

#include <algorithm>

namespace mien {

namespace detail {

MatrixX3d solveEigen(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped, const std::vector<char>& mask,
                     const TriangleIndex& surface, const RefineOptions& options, Progress* progress, int& iterations) {
  const Eigen::Index n = deformed.rows();
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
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
  for (const FitPin& pin : options.pins) dataWeight(pin.vertex) = options.pinWeight;

  MatrixX3d x = mapped;
  MatrixX3d closest(n, 3);
  auto project = [&](const MatrixX3d& pts) {
    parallelFor(static_cast<int>(n), 256, [&](int from, int to) {
      for (Eigen::Index i = from; i < to; ++i) {
        if (fitted(i))
          closest.row(i) = surface.closestPoint(pts.row(i).transpose()).position.transpose();
        else
          closest.row(i) = deformed.row(i);
      }
    });
    for (const FitPin& pin : options.pins) closest.row(pin.vertex) = pin.position.transpose();
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (int it = 0; it < options.iterations; ++it) {
    checkpoint(progress, static_cast<double>(it) / std::max(1, options.iterations), "refining the fit");
    const double t = options.iterations > 1 ? static_cast<double>(it) / (options.iterations - 1) : 1.0;
    const double w = options.shapeWeight * std::pow(1.0 / 8.0, t);
    project(x);
    Eigen::SparseMatrix<double> A = w * EtE;
    for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += dataWeight(i);
    if (it == 0) solver.analyzePattern(A);
    solver.factorize(A);
    if (solver.info() != Eigen::Success) throw SolverFailure("refine: the fit's linear system could not be factorised");
    MatrixX3d b = w * shapeRhs;
    for (Eigen::Index i = 0; i < n; ++i) b.row(i) += dataWeight(i) * closest.row(i);  // the deformed position outside the mask
    x = solver.solve(b);
    if (solver.info() != Eigen::Success || !x.allFinite()) throw SolverFailure("refine: the fit's linear solve failed");
    ++iterations;
  }
  return x;
}

}  // namespace detail

}  // namespace mien
