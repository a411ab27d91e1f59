#include "core/transfer/nonrigid_register.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/normals.h"
#include "core/transfer/head_pose.h"
#include "core/transfer/refine.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mien {

namespace {

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

// Unit outward vertex normals: the winding is turned when the normals point into the mesh on the whole.
MatrixX3d outwardNormals(const MatrixX3d& V, const MatrixX3i& T) {
  MatrixX3d N = vertexNormals(V, PolygonList::fromTriangles(T));
  const Vec3 c = V.colwise().mean().transpose();
  if (((V.rowwise() - c.transpose()).array() * N.array()).sum() < 0.0) N = -N;
  return N;
}

}  // namespace

RegistrationSurface::RegistrationSurface(const MatrixX3d& V, const MatrixX3i& T, double normalWeight)
    : m_V(V), m_T(T), m_normalWeight(normalWeight) {
  if (T.rows() == 0) throw InvalidInput("registration: the target has no triangles");
  if (T.minCoeff() < 0 || T.maxCoeff() >= V.rows()) throw InvalidInput("registration: a triangle's index is out of range");
  m_triangles = std::make_shared<const TriangleIndex>(V, T);
  m_normals = outwardNormals(V, T);
  // Samples at four points of every triangle (one of a large mesh's), so a coarse target is searched as
  // finely as a dense one.
  const std::vector<Vec3> spots = T.rows() < 50000 ? std::vector<Vec3>{{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                                                       {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                                       {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                                       {1.0 / 6, 1.0 / 6, 2.0 / 3}}
                                                   : std::vector<Vec3>{{1.0 / 3, 1.0 / 3, 1.0 / 3}};
  FeatureIndex::Matrix features(T.rows() * static_cast<Eigen::Index>(spots.size()), 6);
  m_sampleTriangle.resize(static_cast<size_t>(features.rows()));
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    for (size_t k = 0; k < spots.size(); ++k) {
      const Eigen::Index r = f * static_cast<Eigen::Index>(spots.size()) + static_cast<Eigen::Index>(k);
      Vec3 p = Vec3::Zero(), n = Vec3::Zero();
      for (int c = 0; c < 3; ++c) {
        p += spots[k](c) * V.row(T(f, c)).transpose();
        n += spots[k](c) * m_normals.row(T(f, c)).transpose();
      }
      if (n.norm() > 0.0) n.normalize();
      features.row(r).head<3>() = p.transpose();
      features.row(r).tail<3>() = normalWeight * n.transpose();
      m_sampleTriangle[static_cast<size_t>(r)] = static_cast<int>(f);
    }
  m_features = std::make_unique<FeatureIndex>(features);
  m_openVertex.assign(static_cast<size_t>(V.rows()), 0);
  const auto open = openEdges(T);
  for (const auto& [a, b] : open) {
    m_openEdges.insert(edgeKey(a, b));
    m_openVertex[static_cast<size_t>(a)] = m_openVertex[static_cast<size_t>(b)] = 1;
  }
  if (!open.empty()) m_boundary = std::make_unique<PointIndex>(pointsAlong(V, open));
}

bool RegistrationSurface::onBoundary(int triangle, const Vec3& bary) const {
  constexpr double kEps = 1e-6;
  int zeros = 0, largest = 0;
  for (int k = 0; k < 3; ++k) {
    if (bary(k) < kEps) ++zeros;
    if (bary(k) > bary(largest)) largest = k;
  }
  const auto f = static_cast<Eigen::Index>(triangle);
  if (zeros == 1)  // on an edge: the one opposite the zero corner
    for (int k = 0; k < 3; ++k)
      if (bary(k) < kEps) return m_openEdges.count(edgeKey(m_T(f, (k + 1) % 3), m_T(f, (k + 2) % 3))) > 0;
  if (zeros >= 2) return m_openVertex[static_cast<size_t>(m_T(f, largest))] != 0;
  return false;
}

std::vector<RegistrationSurface::Match> RegistrationSurface::match(const MatrixX3d& points, const MatrixX3d& normals) const {
  FeatureIndex::Matrix q(points.rows(), 6);
  q.leftCols<3>() = points;
  q.rightCols<3>() = m_normalWeight * normals;
  const std::vector<int> nearest = m_features->nearest(q);
  std::vector<Match> out(static_cast<size_t>(points.rows()));
  parallelFor(static_cast<int>(points.rows()), 256, [&](int from, int to) {
    for (Eigen::Index i = from; i < to; ++i) {
      const auto u = static_cast<size_t>(i);
      const int t = m_sampleTriangle[static_cast<size_t>(nearest[u])];
      Vec3 bary;
      const Vec3 p = points.row(i).transpose();
      out[u].point = closestPointOnTriangle(p, m_V.row(m_T(t, 0)).transpose(), m_V.row(m_T(t, 1)).transpose(),
                                            m_V.row(m_T(t, 2)).transpose(), bary);
      Vec3 n = Vec3::Zero();
      for (int c = 0; c < 3; ++c) n += bary(c) * m_normals.row(m_T(t, c)).transpose();
      out[u].normal = n.norm() > 0.0 ? Vec3(n.normalized()) : n;
      out[u].distance = (out[u].point - p).norm();
      out[u].boundary = onBoundary(t, bary);
    }
  });
  return out;
}

double RegistrationSurface::boundaryDistance(const Vec3& p) const {
  if (!m_boundary) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  (void)m_boundary->nearest(p, &d);
  return d;
}

NonrigidResult registerNonrigid(const MatrixX3d& V, const MatrixX3i& T, const RegistrationSurface& target,
                                const NonrigidOptions& o, Progress* progress) {
  if (o.stiffness.empty()) throw InvalidInput("registration: the stiffness schedule is empty");
  const Eigen::Index n = V.rows();
  const auto edges = detail::uniqueEdges(PolygonList::fromTriangles(T));
  std::vector<Eigen::Triplet<double>> lt;
  lt.reserve(edges.size() * 4);
  for (const auto& [a, b] : edges) {
    lt.emplace_back(a, a, 1.0);
    lt.emplace_back(b, b, 1.0);
    lt.emplace_back(a, b, -1.0);
    lt.emplace_back(b, a, -1.0);
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(lt.begin(), lt.end());
  const Vec3 centre = V.colwise().mean().transpose();
  const double radius = std::sqrt((V.rowwise() - centre.transpose()).rowwise().squaredNorm().mean());
  const double maxDistance = o.maxDistance > 0.0 ? o.maxDistance : 0.15 * radius;
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
  NonrigidResult r;
  MatrixX3d D = MatrixX3d::Zero(n, 3);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  const auto stages = static_cast<double>(o.stiffness.size());
  for (size_t s = 0; s < o.stiffness.size(); ++s) {
    const double alpha2 = o.stiffness[s] * o.stiffness[s];
    for (int round = 0; round < std::max(1, o.maxRounds); ++round) {
      checkpoint(progress, (static_cast<double>(s) + static_cast<double>(round) / o.maxRounds) / stages,
                 "registering the template");
      const MatrixX3d Y = V + D;
      const MatrixX3d N = outwardNormals(Y, T);
      const std::vector<RegistrationSurface::Match> m = target.match(Y, N);
      Eigen::VectorXd w(n);
      MatrixX3d rhs = o.anchor * D;
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto& mi = m[static_cast<size_t>(i)];
        const bool ok = !mi.boundary && mi.distance < maxDistance && mi.normal.dot(N.row(i).transpose()) > o.minCosine;
        w(i) = ok ? 1.0 : 0.0;
        if (ok) rhs.row(i) += (mi.point - V.row(i).transpose()).transpose();
      }
      r.matched = w.mean();
      Eigen::SparseMatrix<double> A = alpha2 * L + o.anchor * I;
      for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += w(i);
      if (!analysed) solver.analyzePattern(A);
      analysed = true;
      solver.factorize(A);
      if (solver.info() != Eigen::Success) throw SolverFailure("registration: the system could not be factorised");
      const MatrixX3d next = solver.solve(rhs);
      if (solver.info() != Eigen::Success || !next.allFinite()) throw SolverFailure("registration: the solve failed");
      const double change = (next - D).norm() / std::sqrt(static_cast<double>(n));
      D = next;
      ++r.rounds;
      if (round + 1 >= o.minRounds && change < 1e-3 * radius) break;
    }
  }
  r.positions = V + D;
  return r;
}

}  // namespace mien
