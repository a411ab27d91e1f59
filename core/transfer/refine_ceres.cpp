// The Ceres solve of the refine stage (see refine.h): point-to-plane data, edge-shape and a barrier
// against inverted triangles. The only file that includes Ceres.
#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/refine.h"

#include <ceres/ceres.h>

#include <Eigen/SparseCholesky>

#include <cmath>

namespace mien::detail {

namespace {

// The residuals are linear but for the barrier, so each cost gives its Jacobian itself (no automatic
// differentiation), and reads what changes between rounds (the closest points, the shape weight)
// from the solve's own arrays: the problem is built once for every round.

// n · (x - c), plus a weaker pull along the surface so a vertex cannot drift away tangentially.
// `target` points at the current closest point (or the pin, or the rest position).
class DataCost final : public ceres::SizedCostFunction<4, 3> {
 public:
  DataCost(const Vec3* target, const Vec3& normal, double tangential) : m_target(target), m_normal(normal), m_t(tangential) {}
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    const Vec3 d = Eigen::Map<const Vec3>(x[0]) - *m_target;
    r[0] = m_normal.dot(d);
    for (int k = 0; k < 3; ++k) r[1 + k] = m_t * d(k);
    if (jacobians && jacobians[0]) {
      double* J = jacobians[0];  // 4 x 3, row-major
      for (int k = 0; k < 3; ++k) J[k] = m_normal(k);
      for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 3; ++k) J[3 * (1 + row) + k] = row == k ? m_t : 0.0;
    }
    return true;
  }

 private:
  const Vec3* m_target;
  Vec3 m_normal;
  double m_t;
};

// sqrt(w) ((x_i - x_j) - (d_i - d_j)), sqrt(w) read from `weight` (it falls round by round).
class ShapeCost final : public ceres::SizedCostFunction<3, 3, 3> {
 public:
  ShapeCost(const Vec3& rest, const double* weight) : m_rest(rest), m_weight(weight) {}
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    const double w = *m_weight;
    for (int k = 0; k < 3; ++k) r[k] = w * ((x[0][k] - x[1][k]) - m_rest(k));
    for (int b = 0; b < 2; ++b)
      if (jacobians && jacobians[b])
        for (int row = 0; row < 3; ++row)
          for (int k = 0; k < 3; ++k) jacobians[b][3 * row + k] = row == k ? (b == 0 ? w : -w) : 0.0;
    return true;
  }

 private:
  Vec3 m_rest;
  const double* m_weight;
};

// Penalises a triangle whose area along the target normal falls below `floor` (a fraction of its
// template area); zero above it, growing linearly below (and through inversion). With u = b - a,
// v = c - a the area is n · (u × v) / 2, whose gradient is (v × n) / 2 in b and (n × u) / 2 in c.
class BarrierCost final : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  BarrierCost(const Vec3& normal, double floor, double weight) : m_normal(normal), m_floor(floor), m_weight(weight) {}
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    const Eigen::Map<const Vec3> a(x[0]), b(x[1]), c(x[2]);
    const Vec3 u = b - a, v = c - a;
    const double area = 0.5 * m_normal.dot(u.cross(v));
    const bool below = area < m_floor;
    r[0] = below ? m_weight * (m_floor - area) / m_floor : 0.0;
    if (jacobians) {
      const double s = below ? -m_weight / m_floor : 0.0;  // dr / d(area)
      const Vec3 db = s * 0.5 * v.cross(m_normal), dc = s * 0.5 * m_normal.cross(u), da = -(db + dc);
      const Vec3* d[3] = {&da, &db, &dc};
      for (int k = 0; k < 3; ++k)
        if (jacobians[k]) Eigen::Map<Vec3>{jacobians[k]} = *d[k];
    }
    return true;
  }

 private:
  Vec3 m_normal;
  double m_floor, m_weight;
};

}  // namespace

namespace {

// The vertices the Ceres solve moves: the fitted ones and `rings` rings of neighbours around them.
// The rest are held at their mapped positions during the rounds and placed afterwards by
// continueOutside (one pass: the band does not see them move).
std::vector<char> solveBand(Eigen::Index n, const std::vector<std::pair<int, int>>& edges, const std::vector<char>& mask,
                            int rings) {
  std::vector<char> band(static_cast<size_t>(n), 1);
  if (mask.empty()) return band;
  band = mask;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> grown = band;
    for (const auto& [a, b] : edges) {
      if (band[static_cast<size_t>(a)]) grown[static_cast<size_t>(b)] = 1;
      if (band[static_cast<size_t>(b)]) grown[static_cast<size_t>(a)] = 1;
    }
    band = std::move(grown);
  }
  return band;
}

// The vertices outside the band where the shape and anchor terms alone put them with the band held:
// min w Σ_edges |(x_i - x_j) - (d_i - d_j)|² + w_anchor Σ |x_i - d_i|² over those vertices, as the
// Eigen refine's last round would (one sparse solve, three right-hand sides).
void continueOutside(const MatrixX3d& deformed, const std::vector<std::pair<int, int>>& edges, const std::vector<char>& band,
                     double w, double anchorWeight, MatrixX3d& x) {
  const auto n = static_cast<Eigen::Index>(band.size());
  std::vector<int> index(static_cast<size_t>(n), -1);
  int free = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!band[static_cast<size_t>(i)]) index[static_cast<size_t>(i)] = free++;
  if (free == 0) return;
  std::vector<Eigen::Triplet<double>> at;
  MatrixX3d rhs = MatrixX3d::Zero(free, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    if (const int k = index[static_cast<size_t>(i)]; k >= 0) {
      at.emplace_back(k, k, anchorWeight);
      rhs.row(k) = anchorWeight * deformed.row(i);
    }
  for (const auto& [a, b] : edges) {
    const int ka = index[static_cast<size_t>(a)], kb = index[static_cast<size_t>(b)];
    if (ka < 0 && kb < 0) continue;
    const Eigen::RowVector3d rest = deformed.row(a) - deformed.row(b);
    // w |x_a - x_b - rest|²: each free end's row gains w (x_own - x_other - ±rest).
    if (ka >= 0) {
      at.emplace_back(ka, ka, w);
      rhs.row(ka) += w * rest;
      if (kb >= 0)
        at.emplace_back(ka, kb, -w);
      else
        rhs.row(ka) += w * x.row(b);
    }
    if (kb >= 0) {
      at.emplace_back(kb, kb, w);
      rhs.row(kb) -= w * rest;
      if (ka >= 0)
        at.emplace_back(kb, ka, -w);
      else
        rhs.row(kb) += w * x.row(a);
    }
  }
  Eigen::SparseMatrix<double> A(free, free);
  A.setFromTriplets(at.begin(), at.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) throw SolverFailure("refine (Ceres): the part outside the fit could not be solved");
  const MatrixX3d y = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !y.allFinite()) throw SolverFailure("refine (Ceres): the part outside the fit failed");
  for (Eigen::Index i = 0; i < n; ++i)
    if (const int k = index[static_cast<size_t>(i)]; k >= 0) x.row(i) = y.row(k);
}

}  // namespace

MatrixX3d solveCeres(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped, const std::vector<char>& mask,
                     const TriangleIndex& surface, const RefineOptions& options, Progress* progress, int& iterations) {
  const Eigen::Index n = deformed.rows();
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
  // Ceres wants contiguous parameter blocks of 3: a column-major copy would not be, so use a row-major one.
  MatrixX3d x = mapped;
  const auto edges = uniqueEdges(faces);
  const MatrixX3i T = faces.triangulate();
  const MatrixX3d templateNormals = vertexNormals(deformed, faces, Vec3(0, 0, 1));
  const std::vector<char> band = solveBand(n, edges, mask, 2);
  auto moves = [&](Eigen::Index i) { return band[static_cast<size_t>(i)] != 0; };
  std::vector<const FitPin*> pinOf(static_cast<size_t>(n), nullptr);
  for (const FitPin& pin : options.pins) pinOf[static_cast<size_t>(pin.vertex)] = &pin;
  // Levenberg-Marquardt follows the nonlinear terms within a round, so fewer closest-point rounds
  // than the Eigen solve's are needed: a quarter of them, 2 iterations each (a third moved the ICT
  // errors by 0.1 % of the motion at most: docs/transfer.md, "Speed"). Only the fitted vertices and a band of two
  // rings around them are solved for (on ICT a third of the head, the rest of whose residuals only
  // carry the shape along); the rest follow the band afterwards (continueOutside).
  const int rounds = std::max(1, (options.iterations + 2) / 4);
  // Where each moving vertex is pulled: its pin, its closest point on the target (renewed every
  // round) or its rest position; and the shape weight of the round.
  std::vector<Vec3> target(static_cast<size_t>(n), Vec3::Zero());
  std::vector<Eigen::Index> closestOf;  // the fitted moving vertices without a pin
  double shapeWeight = 0.0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  po.disable_all_safety_checks = true;  // the blocks below are well formed by construction
  ceres::Problem problem(po);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!moves(i)) continue;
    double* xi = x.row(i).data();
    problem.AddParameterBlock(xi, 3);
    Vec3* at = &target[static_cast<size_t>(i)];
    if (const FitPin* pin = pinOf[static_cast<size_t>(i)]) {
      *at = pin->position;
      problem.AddResidualBlock(new DataCost(at, Vec3::Zero(), std::sqrt(options.pinWeight)), nullptr, xi);
    } else if (fitted(i)) {
      closestOf.push_back(i);
      problem.AddResidualBlock(new DataCost(at, templateNormals.row(i).transpose(), 0.2), nullptr, xi);
    } else {
      *at = deformed.row(i).transpose();
      problem.AddResidualBlock(new DataCost(at, Vec3::Zero(), std::sqrt(options.anchorWeight)), nullptr, xi);
    }
  }
  // Edges from a moving vertex to a still one hold the band's rim to the rest (a constant block).
  for (const auto& [a, b] : edges) {
    if (!moves(a) && !moves(b)) continue;
    for (int v : {a, b})
      if (!moves(v) && !problem.HasParameterBlock(x.row(v).data())) {
        problem.AddParameterBlock(x.row(v).data(), 3);
        problem.SetParameterBlockConstant(x.row(v).data());
      }
    problem.AddResidualBlock(new ShapeCost((deformed.row(a) - deformed.row(b)).transpose(), &shapeWeight), nullptr,
                             x.row(a).data(), x.row(b).data());
  }
  for (Eigen::Index f = 0; f < T.rows(); ++f) {
    const int a = T(f, 0), b = T(f, 1), c = T(f, 2);
    if (!fitted(a) || !fitted(b) || !fitted(c)) continue;
    const Vec3 cross = (deformed.row(b) - deformed.row(a)).cross(deformed.row(c) - deformed.row(a)).transpose();
    const double area = 0.5 * cross.norm();
    if (!(area > 0.0)) continue;
    problem.AddResidualBlock(new BarrierCost(cross / cross.norm(), 0.2 * area, 1.0), nullptr, x.row(a).data(), x.row(b).data(),
                             x.row(c).data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::CGNR;
  so.preconditioner_type = ceres::JACOBI;
  so.max_linear_solver_iterations = 30;
  so.max_num_iterations = 2;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  for (int it = 0; it < rounds; ++it) {
    checkpoint(progress, static_cast<double>(it) / rounds, "refining the fit (Ceres)");
    const double t = rounds > 1 ? static_cast<double>(it) / (rounds - 1) : 1.0;
    shapeWeight = std::sqrt(options.shapeWeight * std::pow(1.0 / 8.0, t));
    parallelFor(static_cast<int>(closestOf.size()), 256, [&](int from, int to) {
      for (int k = from; k < to; ++k) {
        const Eigen::Index i = closestOf[static_cast<size_t>(k)];
        target[static_cast<size_t>(i)] = surface.closestPoint(x.row(i).transpose()).position;
      }
    });
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (!summary.IsSolutionUsable() || !x.allFinite())
      throw SolverFailure("refine (Ceres): no usable solution: " + summary.message);
    ++iterations;
  }
  continueOutside(deformed, edges, band, options.shapeWeight / 8.0, options.anchorWeight, x);
  return x;
}

}  // namespace mien::detail
