// The Ceres solve of the refine stage (see refine.h): point-to-plane data, edge-shape and a barrier
// against inverted triangles. The only file that includes Ceres.
#include "core/base/errors.h"
#include "core/mesh/normals.h"
#include "core/spatial/triangle_index.h"
#include "core/transfer/refine.h"

#include <ceres/ceres.h>

#include <cmath>

namespace mien::detail {

namespace {

// n · (x - c), plus a weaker pull along the surface so a vertex cannot drift away tangentially.
struct DataCost {
  Vec3 closest, normal;
  double tangential;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    const T d[3] = {x[0] - T(closest.x()), x[1] - T(closest.y()), x[2] - T(closest.z())};
    r[0] = T(normal.x()) * d[0] + T(normal.y()) * d[1] + T(normal.z()) * d[2];
    for (int k = 0; k < 3; ++k) r[1 + k] = T(tangential) * d[k];
    return true;
  }
};

// sqrt(w) ((x_i - x_j) - (d_i - d_j)).
struct ShapeCost {
  Vec3 rest;
  double weight;
  template <typename T>
  bool operator()(const T* xi, const T* xj, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * ((xi[k] - xj[k]) - T(rest(k)));
    return true;
  }
};

// Penalises a triangle whose area along the target normal falls below `floor` (a fraction of its
// template area); zero above it, growing linearly below (and through inversion).
struct BarrierCost {
  Vec3 normal;
  double floor, weight;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    const T u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const T n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const T area = T(0.5) * (n[0] * T(normal.x()) + n[1] * T(normal.y()) + n[2] * T(normal.z()));
    r[0] = area < T(floor) ? T(weight) * (T(floor) - area) / T(floor) : T(0.0);
    return true;
  }
};

}  // namespace

MatrixX3d solveCeres(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped, const std::vector<char>& mask,
                     const TriangleIndex& surface, const RefineOptions& options, Progress* progress, int& iterations) {
  const Eigen::Index n = deformed.rows();
  auto fitted = [&](Eigen::Index i) { return mask.empty() || mask[static_cast<size_t>(i)] != 0; };
  const auto edges = uniqueEdges(faces);
  const MatrixX3i T = faces.triangulate();
  const MatrixX3d templateNormals = vertexNormals(deformed, faces, Vec3(0, 0, 1));
  // Ceres wants contiguous parameter blocks of 3: a column-major copy would not be, so use a row-major one.
  MatrixX3d x = mapped;
  // Levenberg-Marquardt follows the nonlinear terms within a round, so fewer closest-point rounds
  // than the Eigen solve's are needed: a third of them.
  const int rounds = std::max(1, (options.iterations + 2) / 3);
  std::vector<const FitPin*> pinOf(static_cast<size_t>(n), nullptr);
  for (const FitPin& pin : options.pins) pinOf[static_cast<size_t>(pin.vertex)] = &pin;
  for (int it = 0; it < rounds; ++it) {
    checkpoint(progress, static_cast<double>(it) / rounds, "refining the fit (Ceres)");
    const double t = rounds > 1 ? static_cast<double>(it) / (rounds - 1) : 1.0;
    const double w = options.shapeWeight * std::pow(1.0 / 8.0, t);
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (Eigen::Index i = 0; i < n; ++i) {
      double* xi = x.row(i).data();
      problem.AddParameterBlock(xi, 3);
      if (const FitPin* pin = pinOf[static_cast<size_t>(i)]) {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DataCost, 4, 3>(
                                     new DataCost{pin->position, Vec3::Zero(), std::sqrt(options.pinWeight)}),
                                 nullptr, xi);
      } else if (fitted(i)) {
        const SurfaceHit hit = surface.closestPoint(x.row(i).transpose());
        Vec3 normal = templateNormals.row(i).transpose();
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DataCost, 4, 3>(new DataCost{hit.position, normal, 0.2}),
                                 nullptr, xi);
      } else {
        const double s = std::sqrt(options.anchorWeight);
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<DataCost, 4, 3>(new DataCost{deformed.row(i).transpose(), Vec3::Zero(), s}), nullptr,
            xi);
      }
    }
    const double sw = std::sqrt(w);
    for (const auto& [a, b] : edges)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ShapeCost, 3, 3, 3>(new ShapeCost{(deformed.row(a) - deformed.row(b)).transpose(), sw}),
          nullptr, x.row(a).data(), x.row(b).data());
    for (Eigen::Index f = 0; f < T.rows(); ++f) {
      const int a = T(f, 0), b = T(f, 1), c = T(f, 2);
      if (!fitted(a) || !fitted(b) || !fitted(c)) continue;
      const Vec3 cross = (deformed.row(b) - deformed.row(a)).cross(deformed.row(c) - deformed.row(a)).transpose();
      const double area = 0.5 * cross.norm();
      if (!(area > 0.0)) continue;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<BarrierCost, 1, 3, 3, 3>(new BarrierCost{cross / cross.norm(), 0.2 * area, 1.0}),
          nullptr, x.row(a).data(), x.row(b).data(), x.row(c).data());
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = 6;
    so.num_threads = 2;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (!summary.IsSolutionUsable() || !x.allFinite())
      throw SolverFailure("refine (Ceres): no usable solution: " + summary.message);
    ++iterations;
  }
  return x;
}

}  // namespace mien::detail
