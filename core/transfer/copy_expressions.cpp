#include "core/transfer/copy_expressions.h"

#include "core/base/errors.h"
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

TargetReadout::TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV,
                             const PolygonList& targetF, double coverNear, double coverFar, Progress* progress) {
  if (!(coverNear >= 0.0) || !(coverFar > coverNear)) throw InvalidInput("target readout: needs 0 <= coverNear < coverFar");
  m_triangles = fittedTriangles(templateF, fit.mask);
  if (m_triangles.rows() == 0) throw InvalidInput("target readout: the fit has no fitted triangles");
  checkpoint(progress, 0.0, "reading out the target");
  const TriangleIndex surface(fit.fitted, m_triangles);
  const Eigen::Index w = targetV.rows();
  m_points.assign(static_cast<size_t>(w), {});
  m_weight.assign(static_cast<size_t>(w), 0.0);
  const double near = coverNear * fit.targetDiagonal, far = coverFar * fit.targetDiagonal;
  // For the facing test: target and fitted normals, the fitted triangles around each vertex, and an
  // index of the fitted vertices.
  const bool facing = !targetF.empty();
  MatrixX3d targetN, fittedN;
  std::vector<std::vector<int>> around;
  std::vector<int> fittedRows;
  std::unique_ptr<PointIndex> fittedIndex;
  if (facing) {
    targetN = vertexNormals(targetV, targetF, Vec3(0, 0, 1));
    checkpoint(progress, 0.02, "reading out the target");
    fittedN = vertexNormals(fit.fitted, PolygonList::fromTriangles(m_triangles), Vec3(0, 0, 1));
    around.resize(static_cast<size_t>(fit.fitted.rows()));
    for (Eigen::Index f = 0; f < m_triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k) around[static_cast<size_t>(m_triangles(f, k))].push_back(static_cast<int>(f));
    for (Eigen::Index v = 0; v < fit.fitted.rows(); ++v)
      if (!around[static_cast<size_t>(v)].empty()) fittedRows.push_back(static_cast<int>(v));
    MatrixX3d P(static_cast<Eigen::Index>(fittedRows.size()), 3);
    for (size_t k = 0; k < fittedRows.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = fit.fitted.row(fittedRows[k]);
    fittedIndex = std::make_unique<PointIndex>(P);
  }
  int covered = 0, redirected = 0;
  // In blocks, with a checkpoint between them (Cancel is honoured there, a fraction of a second apart).
  constexpr Eigen::Index kBlock = 1 << 16;
  for (Eigen::Index begin = 0; begin < w; begin += kBlock) {
    checkpoint(progress, static_cast<double>(begin) / static_cast<double>(w), "reading out the target");
    const Eigen::Index end = std::min(w, begin + kBlock);
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : covered, redirected)
    for (Eigen::Index j = begin; j < end; ++j) {
      const Vec3 q = targetV.row(j).transpose();
      SurfaceHit hit = surface.closestPoint(q);
      if (facing) {
        const Vec3 n = targetN.row(j).transpose();
        Vec3 at = Vec3::Zero();
        for (int k = 0; k < 3; ++k) at += hit.point.bary(k) * fittedN.row(m_triangles(hit.point.face, k)).transpose();
        if (n.dot(at) < 0.3 * at.norm()) {
          // The nearest fitted triangle around a nearby vertex that faces this vertex's way.
          const KnnResult near16 = fittedIndex->knn(q.transpose(), 16);
          double best = std::numeric_limits<double>::infinity();
          SurfaceHit found;
          for (Eigen::Index c = 0; c < near16.indices.cols(); ++c) {
            const int v = fittedRows[static_cast<size_t>(near16.indices(0, c))];
            if (fittedN.row(v).dot(n) < 0.5) continue;
            for (int f : around[static_cast<size_t>(v)]) {
              Vec3 bary;
              const Vec3 p = closestPointOnTriangle(q, fit.fitted.row(m_triangles(f, 0)).transpose(),
                                                    fit.fitted.row(m_triangles(f, 1)).transpose(),
                                                    fit.fitted.row(m_triangles(f, 2)).transpose(), bary);
              const double d = (p - q).norm();
              if (d < best) {
                best = d;
                found.point = {f, bary};
                found.position = p;
                found.distance = d;
              }
            }
          }
          if (found.point.valid()) {
            hit = found;
            ++redirected;
          }
        }
      }
      m_points[static_cast<size_t>(j)] = hit.point;
      const double t = std::clamp((hit.distance - near) / (far - near), 0.0, 1.0);
      m_weight[static_cast<size_t>(j)] = 1.0 - t * t * (3.0 - 2.0 * t);
      covered += hit.distance <= near;
    }
  }
  checkpoint(progress, 0.9, "reading out the target");
  m_covered = covered;
  m_redirected = redirected;
  if (facing) findRigidParts(fit, templateF, targetV, targetF, near, progress);
  checkpoint(progress, 1.0, "reading out the target");
}

void TargetReadout::findRigidParts(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV,
                                   const PolygonList& targetF, double near, Progress* progress) {
  int targetCount = 0;
  const std::vector<int> targetComponent = connectedComponents(targetF, static_cast<int>(targetV.rows()), &targetCount);
  checkpoint(progress, 0.95, "reading out the target");
  if (targetCount < 2) return;
  // Template parts carried rigidly: components without a fitted vertex.
  int templateCount = 0;
  const std::vector<int> templateComponent = connectedComponents(templateF, static_cast<int>(fit.fitted.rows()), &templateCount);
  std::vector<std::vector<int>> templateParts(static_cast<size_t>(templateCount));
  std::vector<char> hasFitted(static_cast<size_t>(templateCount), 0);
  for (size_t v = 0; v < templateComponent.size(); ++v) {
    templateParts[static_cast<size_t>(templateComponent[v])].push_back(static_cast<int>(v));
    if (fit.mask[v]) hasFitted[static_cast<size_t>(templateComponent[v])] = 1;
  }
  auto centre = [](const MatrixX3d& V, const std::vector<int>& rows) {
    Vec3 c = Vec3::Zero();
    for (int r : rows) c += V.row(r).transpose();
    return Vec3(c / static_cast<double>(rows.size()));
  };
  std::vector<std::vector<int>> targetParts(static_cast<size_t>(targetCount));
  for (size_t v = 0; v < targetComponent.size(); ++v)
    targetParts[static_cast<size_t>(targetComponent[v])].push_back(static_cast<int>(v));
  size_t largest = 0;
  for (size_t c = 1; c < targetParts.size(); ++c)
    if (targetParts[c].size() > targetParts[largest].size()) largest = c;
  for (size_t c = 0; c < targetParts.size(); ++c) {
    const std::vector<int>& rows = targetParts[c];
    if (c == largest || rows.empty()) continue;
    int coveredHere = 0;
    for (int v : rows) {
      const SurfacePoint& p = m_points[static_cast<size_t>(v)];
      Vec3 at = Vec3::Zero();
      for (int k = 0; k < 3; ++k) at += p.bary(k) * fit.fitted.row(m_triangles(p.face, k)).transpose();
      coveredHere += (at - targetV.row(v).transpose()).norm() <= near;
    }
    if (2 * coveredHere >= static_cast<int>(rows.size())) continue;  // skin
    const Vec3 g = centre(targetV, rows);
    double radius = 0.0;
    for (int v : rows) radius = std::max(radius, (targetV.row(v).transpose() - g).norm());
    int best = -1;
    double bestDistance = radius + 0.02 * fit.targetDiagonal;
    for (int t = 0; t < templateCount; ++t) {
      if (hasFitted[static_cast<size_t>(t)]) continue;
      const double d = (centre(fit.fitted, templateParts[static_cast<size_t>(t)]) - g).norm();
      if (d < bestDistance) {
        bestDistance = d;
        best = t;
      }
    }
    if (best < 0) {
      ++m_unmatched;
      continue;
    }
    m_rigid.push_back({templateParts[static_cast<size_t>(best)], rows});
  }
  if (!m_rigid.empty()) {
    m_fitted = fit.fitted;
    m_targetV = targetV;
  }
}

MatrixX3d TargetReadout::apply(const MatrixX3d& fittedDeltas) const {
  MatrixX3d out(static_cast<Eigen::Index>(m_points.size()), 3);
  for (size_t j = 0; j < m_points.size(); ++j) {
    const SurfacePoint& p = m_points[j];
    Vec3 d = Vec3::Zero();
    for (int k = 0; k < 3; ++k) d += p.bary(k) * fittedDeltas.row(m_triangles(p.face, k)).transpose();
    out.row(static_cast<Eigen::Index>(j)) = m_weight[j] * d.transpose();
  }
  // Separate parts: the rigid motion of their template part.
  for (const RigidPart& part : m_rigid) {
    const auto n = static_cast<Eigen::Index>(part.templateRows.size());
    MatrixX3d from(n, 3), to(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      const int v = part.templateRows[static_cast<size_t>(k)];
      from.row(k) = m_fitted.row(v);
      to.row(k) = m_fitted.row(v) + fittedDeltas.row(v);
    }
    Similarity s;
    if ((to - from).cwiseAbs().maxCoeff() > 0.0) {
      try {
        AlignOptions rigid;
        rigid.allowScale = false;
        s = alignSimilarity(from, to, rigid).transform;
      } catch (const InvalidInput&) {  // a point or a line: moved along
        s.translation = (to.colwise().mean() - from.colwise().mean()).transpose();
      }
    }
    for (int v : part.targetRows) {
      const Vec3 x = m_targetV.row(v).transpose();
      out.row(v) = (s.apply(x) - x).transpose();
    }
  }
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
#pragma omp parallel for schedule(static)
  for (Eigen::Index f = 0; f < t; ++f) {
    if (d.weight[static_cast<size_t>(f)] <= 0.0) continue;
    const int a = d.triangles(f, 0), b = d.triangles(f, 1), c = d.triangles(f, 2);
    const Mat3 q = frame(moved.row(a).transpose(), moved.row(b).transpose(), moved.row(c).transpose()) *
                   d.sourceFrameInverse[static_cast<size_t>(f)];
    const double w = std::sqrt(d.weight[static_cast<size_t>(f)]);
    rhs.row(2 * f) = w * (q * (fit.fitted.row(b) - fit.fitted.row(a)).transpose()).transpose();
    rhs.row(2 * f + 1) = w * (q * (fit.fitted.row(c) - fit.fitted.row(a)).transpose()).transpose();
  }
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
