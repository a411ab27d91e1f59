#include "core/transfer/copy_expressions.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/normals.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace mien {

MatrixX3d copyExpressionDelta(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& templateDeltas,
                              const CopyOptions& options) {
  const Eigen::Index n = fit.fitted.rows();
  if (templateDeltas.rows() != n) throw InvalidInput("copy expression: the expression and the template differ in vertex count");
  if (!templateDeltas.allFinite()) throw InvalidInput("copy expression: NaN or infinite offsets");
  MatrixX3d out = fit.alignment.transform.applyToVectors(templateDeltas);
  if (!options.scaleLocally) return out;
  const FaceMesh mesh(fit.aligned, templateF);
  // The local size ratio of each vertex's one-ring, then the median over the vertex and its
  // neighbours: a one-ring the fit squashed or stretched (inside a socket, at a fold it untangled)
  // does not scale the expression there alone.
  std::vector<double> ratio(static_cast<size_t>(n), 1.0);
  parallelFor(static_cast<int>(n), 512, [&](int from, int to) {
    for (Eigen::Index v = from; v < to; ++v) {
      double a = 0.0, b = 0.0;
      for (int u : mesh.oneRing(static_cast<int>(v))) {
        a += (fit.fitted.row(u) - fit.fitted.row(v)).norm();
        b += (fit.aligned.row(u) - fit.aligned.row(v)).norm();
      }
      if (b > 0.0) ratio[static_cast<size_t>(v)] = a / b;
    }
  });
  parallelFor(static_cast<int>(n), 512, [&](int from, int to) {
    for (Eigen::Index v = from; v < to; ++v) {
      if (out.row(v).squaredNorm() == 0.0) continue;
      std::vector<double> around{ratio[static_cast<size_t>(v)]};
      for (int u : mesh.oneRing(static_cast<int>(v))) around.push_back(ratio[static_cast<size_t>(u)]);
      std::nth_element(around.begin(), around.begin() + static_cast<std::ptrdiff_t>(around.size() / 2), around.end());
      out.row(v) *= std::clamp(around[around.size() / 2], options.minRatio, options.maxRatio);
    }
  });
  return out;
}

}  // namespace mien

namespace mien {

struct DeformationTransfer::Impl {
  const FitResult* fit = nullptr;
  PolygonList faces;
  MatrixX3i triangles;
  std::vector<double> weight;            // per triangle: area of the fitted triangle (0: skipped)
  std::vector<Mat3> sourceFrameInverse;  // per triangle: V^-1 of the aligned template neutral
  Eigen::SparseMatrix<double> edges;     // #T*2 by #V, weighted: rows (x_b - x_a) for the two edges of each triangle
  Eigen::SparseMatrix<double> gram;      // edges^T edges
  double meanWeight = 0.0;
  DeformationTransferOptions options;
  mutable Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;  // pattern analysed once, factorised per expression
};

namespace {
// The triangle frame of Sumner & Popović: two edges and a scaled normal as the third column.
Mat3 frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 n = e1.cross(e2);
  Mat3 m;
  m.col(0) = e1;
  m.col(1) = e2;
  m.col(2) = n / std::sqrt(std::max(n.norm(), 1e-300));
  return m;
}
}  // namespace

DeformationTransfer::DeformationTransfer(const FitResult& fit, const PolygonList& templateF,
                                         const DeformationTransferOptions& options)
    : m_impl(std::make_unique<Impl>()) {
  Impl& d = *m_impl;
  d.fit = &fit;
  d.faces = templateF;
  d.triangles = templateF.triangulate();
  const Eigen::Index n = fit.fitted.rows(), t = d.triangles.rows();
  if (t == 0) throw InvalidInput("deformation transfer: the template has no triangles");
  d.weight.assign(static_cast<size_t>(t), 0.0);
  d.sourceFrameInverse.assign(static_cast<size_t>(t), Mat3::Identity());
  std::vector<Eigen::Triplet<double>> et;
  double weightSum = 0.0;
  int used = 0;
  for (Eigen::Index f = 0; f < t; ++f) {
    const int a = d.triangles(f, 0), b = d.triangles(f, 1), c = d.triangles(f, 2);
    const Mat3 src = frame(fit.aligned.row(a).transpose(), fit.aligned.row(b).transpose(), fit.aligned.row(c).transpose());
    const double area = 0.5 * (fit.fitted.row(b) - fit.fitted.row(a)).cross(fit.fitted.row(c) - fit.fitted.row(a)).norm();
    if (std::abs(src.determinant()) < 1e-300 || !(area > 0.0)) continue;  // degenerate: no gradient to carry
    d.sourceFrameInverse[static_cast<size_t>(f)] = src.inverse();
    d.weight[static_cast<size_t>(f)] = area;
    const double w = std::sqrt(area);
    et.emplace_back(static_cast<int>(2 * f), b, w);
    et.emplace_back(static_cast<int>(2 * f), a, -w);
    et.emplace_back(static_cast<int>(2 * f + 1), c, w);
    et.emplace_back(static_cast<int>(2 * f + 1), a, -w);
    weightSum += area;
    ++used;
  }
  if (used == 0) throw InvalidInput("deformation transfer: every template triangle is degenerate");
  d.edges.resize(2 * t, n);
  d.edges.setFromTriplets(et.begin(), et.end());
  d.meanWeight = weightSum / used;
  d.options = options;
  d.gram = d.edges.transpose() * d.edges;
  Eigen::SparseMatrix<double> A = d.gram;
  for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += 1.0;
  d.solver.analyzePattern(A);
}

DeformationTransfer::~DeformationTransfer() = default;

MatrixX3d DeformationTransfer::apply(const MatrixX3d& templateDeltas) const {
  const Impl& d = *m_impl;
  const FitResult& fit = *d.fit;
  const Eigen::Index n = fit.fitted.rows(), t = d.triangles.rows();
  if (templateDeltas.rows() != n)
    throw InvalidInput("deformation transfer: the expression and the template differ in vertex count");
  if (!templateDeltas.allFinite()) throw InvalidInput("deformation transfer: NaN or infinite offsets");
  // The expression in the aligned frame (deformation gradients do not see the scale).
  const MatrixX3d moved = fit.aligned + fit.alignment.transform.applyToVectors(templateDeltas);
  MatrixX3d rhs = MatrixX3d::Zero(2 * t, 3);
  parallelFor(static_cast<int>(t), 1024, [&](int from, int to) {
    for (Eigen::Index f = from; f < to; ++f) {
      if (d.weight[static_cast<size_t>(f)] <= 0.0) continue;
      const int a = d.triangles(f, 0), b = d.triangles(f, 1), c = d.triangles(f, 2);
      const Mat3 q = frame(moved.row(a).transpose(), moved.row(b).transpose(), moved.row(c).transpose()) *
                     d.sourceFrameInverse[static_cast<size_t>(f)];
      const double w = std::sqrt(d.weight[static_cast<size_t>(f)]);
      rhs.row(2 * f) = w * (q * (fit.fitted.row(b) - fit.fitted.row(a)).transpose()).transpose();
      rhs.row(2 * f + 1) = w * (q * (fit.fitted.row(c) - fit.fitted.row(a)).transpose()).transpose();
    }
  });
  // Anchors: vertices the expression leaves in place are held (as deformation transfer fixes the
  // unmoved region), the moving ones are pulled weakly toward the delta copy, which fixes the free
  // translation. The factorisation follows the anchors, on the pattern analysed once.
  const MatrixX3d guess = fit.fitted + copyExpressionDelta(fit, d.faces, templateDeltas);
  const double still = 1e-6 * fit.targetDiagonal / std::max(fit.alignment.transform.scale, 1e-300);
  Eigen::SparseMatrix<double> A = d.gram;
  Eigen::VectorXd anchor(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    anchor(i) = d.meanWeight * (templateDeltas.row(i).norm() <= still ? d.options.stillWeight : d.options.anchorWeight);
    A.coeffRef(i, i) += anchor(i);
  }
  auto& solver = d.solver;
  solver.factorize(A);
  if (solver.info() != Eigen::Success) throw SolverFailure("deformation transfer: the system could not be factorised");
  MatrixX3d b = d.edges.transpose() * rhs;
  for (Eigen::Index i = 0; i < n; ++i) b.row(i) += anchor(i) * guess.row(i);
  const MatrixX3d x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite()) throw SolverFailure("deformation transfer: the solve failed");
  return x - fit.fitted;
}

}  // namespace mien
