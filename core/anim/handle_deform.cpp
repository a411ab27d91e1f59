#include "core/anim/handle_deform.h"

#include "core/base/errors.h"
#include "core/mesh/laplacian.h"

#include <Eigen/SVD>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <deque>
#include <string>

namespace mien {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct HandleDeformer::Solver {
  Eigen::SimplicialLDLT<SparseMatrix> ldlt;
  SparseMatrix coupling;  // K_fc: #free by #boundary
};

HandleDeformer::~HandleDeformer() = default;
HandleDeformer::HandleDeformer(HandleDeformer&&) noexcept = default;
HandleDeformer& HandleDeformer::operator=(HandleDeformer&&) noexcept = default;

namespace {
// Per vertex: reached from a handle through free candidates (kind 0) over the mesh's edges.
std::vector<char> reachedFromHandles(const MatrixX3i& T, int n, const std::vector<int>& handles, const std::vector<char>& kind) {
  std::vector<std::vector<int>> adjacency(static_cast<size_t>(n));
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = T(t, k), b = T(t, (k + 1) % 3);
      adjacency[static_cast<size_t>(a)].push_back(b);
      adjacency[static_cast<size_t>(b)].push_back(a);
    }
  std::vector<char> reached(static_cast<size_t>(n), 0);
  std::deque<int> queue(handles.begin(), handles.end());
  for (int h : handles) reached[static_cast<size_t>(h)] = 1;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int w : adjacency[static_cast<size_t>(v)])
      if (!reached[static_cast<size_t>(w)] && kind[static_cast<size_t>(w)] == 0) {
        reached[static_cast<size_t>(w)] = 1;
        queue.push_back(w);
      }
  }
  return reached;
}
}  // namespace

HandleDeformer::HandleDeformer(const MatrixX3d& V, const PolygonList& F, std::vector<int> handles, const std::vector<int>& fixed,
                               const HandleDeformOptions& options, Progress* progress)
    : m_V(V), m_handles(std::move(handles)), m_solver(std::make_unique<Solver>()) {
  const int n = static_cast<int>(V.rows());
  if (m_handles.empty()) throw InvalidInput("handle deformation: no handle vertices");
  if (!V.allFinite()) throw InvalidInput("handle deformation: a position is not finite");
  auto inRange = [n](int v) { return v >= 0 && v < n; };
  // 0 free candidate, 1 fixed, 2 handle.
  std::vector<char> kind(static_cast<size_t>(n), 0);
  if (!options.region.empty()) {
    std::fill(kind.begin(), kind.end(), 1);
    for (int v : options.region) {
      if (!inRange(v)) throw InvalidInput("handle deformation: region vertex " + std::to_string(v) + " is not on the mesh");
      kind[static_cast<size_t>(v)] = 0;
    }
  }
  for (int v : fixed) {
    if (!inRange(v)) throw InvalidInput("handle deformation: fixed vertex " + std::to_string(v) + " is not on the mesh");
    kind[static_cast<size_t>(v)] = 1;
  }
  std::vector<int> handleSlot(static_cast<size_t>(n), -1);
  for (size_t h = 0; h < m_handles.size(); ++h) {
    const int v = m_handles[h];
    if (!inRange(v)) throw InvalidInput("handle deformation: handle vertex " + std::to_string(v) + " is not on the mesh");
    if (handleSlot[static_cast<size_t>(v)] >= 0)
      throw InvalidInput("handle deformation: vertex " + std::to_string(v) + " is a handle twice");
    handleSlot[static_cast<size_t>(v)] = static_cast<int>(h);
    kind[static_cast<size_t>(v)] = 2;
  }
  const MatrixX3i T = F.triangulate();
  if (T.size() > 0 && (T.minCoeff() < 0 || T.maxCoeff() >= n))
    throw InvalidInput("handle deformation: a face index is out of range");
  checkpoint(progress, 0.05, "handle deformation: operators");
  const SparseMatrix L = cotanLaplacian(V, T);
  SparseMatrix K;
  if (options.order == DeformOrder::Biharmonic) {
    const Eigen::VectorXd invMass = lumpedMass(V, T).cwiseInverse();
    K = L * invMass.asDiagonal() * L;
  } else {
    K = L;
  }
  // The free vertices: candidates reachable from a handle through candidates (over mesh edges).
  const std::vector<char> reached = reachedFromHandles(T, n, m_handles, kind);
  std::vector<int> freeIndex(static_cast<size_t>(n), -1);
  for (int v = 0; v < n; ++v)
    if (reached[static_cast<size_t>(v)] && kind[static_cast<size_t>(v)] == 0) {
      freeIndex[static_cast<size_t>(v)] = static_cast<int>(m_free.size());
      m_free.push_back(v);
    }
  checkpoint(progress, 0.3, "handle deformation: system");
  // Split K into the free block and its coupling to the constrained vertices (the boundary).
  std::vector<int> boundaryIndex(static_cast<size_t>(n), -1);
  std::vector<Eigen::Triplet<double>> ff, fc;
  for (int col = 0; col < K.outerSize(); ++col) {
    const int fcol = freeIndex[static_cast<size_t>(col)];
    for (SparseMatrix::InnerIterator it(K, col); it; ++it) {
      const int row = static_cast<int>(it.row());
      const int frow = freeIndex[static_cast<size_t>(row)];
      if (frow < 0) continue;
      if (fcol >= 0) {
        ff.emplace_back(frow, fcol, it.value());
      } else {
        int& b = boundaryIndex[static_cast<size_t>(col)];
        if (b < 0) {
          b = static_cast<int>(m_boundary.size());
          m_boundary.push_back(col);
        }
        fc.emplace_back(frow, b, it.value());
      }
    }
  }
  // Every handle is a boundary condition (for the rigid fit), coupled to free vertices or not.
  for (int h : m_handles)
    if (boundaryIndex[static_cast<size_t>(h)] < 0) {
      boundaryIndex[static_cast<size_t>(h)] = static_cast<int>(m_boundary.size());
      m_boundary.push_back(h);
    }
  for (int b : m_boundary) m_boundaryHandle.push_back(handleSlot[static_cast<size_t>(b)]);
  const auto nf = static_cast<Eigen::Index>(m_free.size());
  SparseMatrix Kff(nf, nf);
  Kff.setFromTriplets(ff.begin(), ff.end());
  m_solver->coupling.resize(nf, static_cast<Eigen::Index>(m_boundary.size()));
  m_solver->coupling.setFromTriplets(fc.begin(), fc.end());
  checkpoint(progress, 0.5, "handle deformation: factorising");
  if (nf > 0) {
    m_solver->ldlt.compute(Kff);
    if (m_solver->ldlt.info() != Eigen::Success)
      throw SolverFailure("handle deformation: the system could not be factorised (degenerate faces in the region?)");
  }
  checkpoint(progress, 1.0, "handle deformation: ready");
  m_keepRigid = options.keepRigid;
}

MatrixX3d HandleDeformer::displacements(const MatrixX3d& targets) const {
  if (targets.rows() != static_cast<Eigen::Index>(m_handles.size()))
    throw InvalidInput("handle deformation: " + std::to_string(targets.rows()) + " handle positions given for " +
                       std::to_string(m_handles.size()) + " handles");
  if (!targets.allFinite()) throw InvalidInput("handle deformation: a handle position is not finite");
  MatrixX3d d = MatrixX3d::Zero(m_V.rows(), 3);
  const auto nb = static_cast<Eigen::Index>(m_boundary.size());
  MatrixX3d from(nb, 3), to(nb, 3);
  for (Eigen::Index b = 0; b < nb; ++b) {
    const int v = m_boundary[static_cast<size_t>(b)];
    from.row(b) = m_V.row(v);
    const int h = m_boundaryHandle[static_cast<size_t>(b)];
    to.row(b) = h >= 0 ? targets.row(h) : m_V.row(v);
  }
  const Affine3 rigid = m_keepRigid ? bestRigidMotion(from, to) : Affine3::Identity();
  // Boundary values less the rigid part: what the linear solve carries.
  MatrixX3d residual(nb, 3);
  for (Eigen::Index b = 0; b < nb; ++b) residual.row(b) = to.row(b) - (rigid * Vec3(from.row(b).transpose())).transpose();
  if (!m_free.empty()) {
    const Eigen::MatrixXd rhs = -(m_solver->coupling * residual);
    const Eigen::MatrixXd x = m_solver->ldlt.solve(rhs);
    for (size_t i = 0; i < m_free.size(); ++i) {
      const int v = m_free[i];
      const Vec3 p = m_V.row(v).transpose();
      d.row(v) = (rigid * p - p).transpose() + x.row(static_cast<Eigen::Index>(i));
    }
  }
  for (size_t h = 0; h < m_handles.size(); ++h)
    d.row(m_handles[h]) = targets.row(static_cast<Eigen::Index>(h)) - m_V.row(m_handles[h]);
  return d;
}

MatrixX3d deformWithHandles(const MatrixX3d& V, const PolygonList& F, const std::vector<int>& handles, const MatrixX3d& targets,
                            const std::vector<int>& fixed, const HandleDeformOptions& options, Progress* progress) {
  return HandleDeformer(V, F, handles, fixed, options, progress).displacements(targets);
}

Affine3 bestRigidMotion(const MatrixX3d& from, const MatrixX3d& to) {
  if (from.rows() != to.rows()) throw InvalidInput("rigid motion: point counts differ");
  Affine3 a = Affine3::Identity();
  if (from.rows() == 0) return a;
  const Vec3 cf = from.colwise().mean().transpose(), ct = to.colwise().mean().transpose();
  a.translation() = ct - cf;
  if (from.rows() < 3) return a;
  const Eigen::MatrixXd P = from.rowwise() - cf.transpose(), Q = to.rowwise() - ct.transpose();
  const Mat3 H = P.transpose() * Q;
  // Points on a line (or one point repeated) leave the rotation about the line undetermined.
  const Eigen::JacobiSVD<Mat3> spread(P.transpose() * P);
  const Eigen::Vector3d& s = spread.singularValues();
  if (!(s(0) > 0.0) || s(1) <= 1e-12 * s(0)) return a;
  const Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  const Mat3 R = svd.matrixV() * D * svd.matrixU().transpose();
  a.linear() = R;
  a.translation() = ct - R * cf;
  return a;
}

}  // namespace mien
