#include "core/rig/skin_weights.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/laplacian.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace mien {

double BoneSegment::distance(const Vec3& p) const {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Bones solved together: a block of right-hand sides (8 columns of a million doubles is 64 MB).
constexpr Eigen::Index kBonesPerSolve = 8;

// One factorisation of the heat system serves every bone.
class HeatFactor {
 public:
  [[nodiscard]] bool ok() const { return m_supernodal || (m_simplicial && m_simplicial->info() == Eigen::Success); }
  /// An empty matrix when the solve fails.
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const {
    Eigen::MatrixXd x;
    if (m_supernodal) {
      x = m_supernodal->solve(rhs);
      if (m_supernodal->info() != Eigen::Success) x.resize(0, 0);
    } else if (m_simplicial) {
      x = m_simplicial->solve(rhs);
      if (m_simplicial->info() != Eigen::Success) x.resize(0, 0);
    }
    return x;
  }

  std::unique_ptr<Eigen::CholmodSupernodalLLT<SparseMatrix>> m_supernodal;
  std::unique_ptr<Eigen::SimplicialLDLT<SparseMatrix>> m_simplicial;
};

std::shared_ptr<const HeatFactor> factorise(const SparseMatrix& A, HeatSolver solver) {
  auto f = std::make_shared<HeatFactor>();
  if (solver == HeatSolver::Supernodal) {
    f->m_supernodal = std::make_unique<Eigen::CholmodSupernodalLLT<SparseMatrix>>();
    f->m_supernodal->cholmod().print = 0;  // its failures become a SolverFailure, not text on stdout
    f->m_supernodal->compute(A);
    if (f->m_supernodal->info() == Eigen::Success) return f;
    // Rounding left a pivot that is not positive (A is positive definite in exact arithmetic):
    // the LDLᵀ below does not need one.
    f->m_supernodal.reset();
  }
  f->m_simplicial = std::make_unique<Eigen::SimplicialLDLT<SparseMatrix>>(A);
  return f;
}

// Per vertex, the kept influences: one joint's segments added up, those under the minimum share
// dropped, normalised to sum 1, largest first.
SkinWeights keptInfluences(std::vector<std::vector<std::pair<float, int>>>& best, const std::vector<int>& nearest,
                           const std::vector<BoneSegment>& bones, const HeatOptions& options) {
  const auto n = static_cast<Eigen::Index>(best.size());
  SkinWeights out;
  out.offsets.assign(1, 0);
  for (Eigen::Index v = 0; v < n; ++v) {
    auto& list = best[static_cast<size_t>(v)];
    // Influences of one joint (a joint with several segments) add up.
    std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    std::vector<std::pair<float, int>> merged;
    for (const auto& e : list) {
      if (!merged.empty() && merged.back().second == e.second)
        merged.back().first += e.first;
      else
        merged.push_back(e);
    }
    const float total = std::accumulate(merged.begin(), merged.end(), 0.0f, [](float s, const auto& e) { return s + e.first; });
    std::erase_if(merged, [&](const auto& e) { return !(e.first > static_cast<float>(options.minWeight) * total); });
    float sum = 0.0f;
    for (const auto& e : merged) sum += e.first;
    if (merged.empty() || !(sum > 0.0f)) {  // cannot happen with H > 0, but never leave a vertex out
      merged = {{1.0f, bones[static_cast<size_t>(nearest[static_cast<size_t>(v)])].joint}};
      sum = 1.0f;
    }
    std::sort(merged.begin(), merged.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (const auto& e : merged) {
      out.joints.push_back(e.second);
      out.weights.push_back(e.first / sum);
    }
    out.offsets.push_back(static_cast<int>(out.joints.size()));
  }
  return out;
}

}  // namespace

SkinWeights heatWeights(const MatrixX3d& V, const MatrixX3i& F, const std::vector<BoneSegment>& bones, const HeatOptions& options,
                        Progress* progress) {
  const Eigen::Index n = V.rows();
  if (bones.empty()) throw InvalidInput("bone heat: no bones");
  if (options.maxInfluences < 1) throw InvalidInput("bone heat: needs at least one influence per vertex");
  if (n > 0 && F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= n))
    throw InvalidInput("bone heat: a face index is out of range");
  // Cotangent stiffness (negative cotangents dropped: the solve then keeps weights in [0, 1]) and
  // lumped areas. The stiffness assembly is one step of seconds on a million vertices: waited for,
  // cancellably, on copies of the surface.
  auto surface = std::make_shared<const std::pair<MatrixX3d, MatrixX3i>>(V, F);
  const Eigen::SparseMatrix<double> stiffness = runCancellable(progress, 0.0, "bone heat: the surface", [surface] {
    return cotanLaplacian(surface->first, surface->second, {.clampNegative = true});
  });
  const Eigen::VectorXd area = lumpedMass(V, F);
  checkpoint(progress, 0.01, "bone heat: the surface");
  double meanEdge = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) meanEdge += (V.row(F(f, 1)) - V.row(F(f, 0))).norm();
  meanEdge = F.rows() > 0 ? meanEdge / static_cast<double>(F.rows()) : 1.0;
  // Nearest bone per vertex; H = 1 / d², bounded where a bone touches the surface.
  std::vector<int> nearest(static_cast<size_t>(n), 0);
  Eigen::VectorXd heat(n);
  const double floor = std::max(1e-3 * meanEdge, 1e-12);
  parallelFor(static_cast<int>(n), 1024, [&](int from, int to) {
    for (Eigen::Index v = from; v < to; ++v) {
      const Vec3 p = V.row(v).transpose();
      double best = std::numeric_limits<double>::infinity();
      for (size_t b = 0; b < bones.size(); ++b) {
        const double d = bones[b].distance(p);
        if (d < best) {
          best = d;
          nearest[static_cast<size_t>(v)] = static_cast<int>(b);
        }
      }
      const double d = std::max(best, floor);
      // Vertices without area (isolated) still get heat, so they are never left out.
      heat(v) = std::max(area(v), floor * floor) / (d * d);
    }
  });
  checkpoint(progress, 0.015, "bone heat: the surface");
  // A = stiffness + diag(H): a sparse sum (a vertex in no triangle has no diagonal entry to add to).
  Eigen::SparseMatrix<double> H(n, n);
  H.reserve(Eigen::VectorXi::Constant(n, 1));
  for (Eigen::Index v = 0; v < n; ++v) H.insert(v, v) = heat(v);
  auto A = std::make_shared<Eigen::SparseMatrix<double>>(stiffness + H);
  // The factorisation is one call (tens of seconds for a million vertices): waited for, cancellably.
  checkpoint(progress, 0.02, "bone heat");
  const std::shared_ptr<const HeatFactor> factor =
      runCancellable(progress, 0.02, "bone heat", [A, solver = options.solver] { return factorise(*A, solver); });
  if (!factor->ok()) throw SolverFailure("bone heat: the system could not be factorised");
  // Bones a block at a time (one multi-column solve: the supernodal factor then works in dense blocks),
  // then the largest influences per vertex.
  const int keep = options.maxInfluences;
  std::vector<std::vector<std::pair<float, int>>> best(static_cast<size_t>(n));
  const auto boneCount = static_cast<Eigen::Index>(bones.size());
  for (Eigen::Index first = 0; first < boneCount; first += kBonesPerSolve) {
    const Eigen::Index count = std::min<Eigen::Index>(kBonesPerSolve, boneCount - first);
    // The factorisation is most of the work: the solves take the second half of the bar.
    const double done = 0.5 + 0.5 * static_cast<double>(first) / static_cast<double>(boneCount);
    checkpoint(progress, done, "bone heat");
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, count);
    for (Eigen::Index v = 0; v < n; ++v) {
      const Eigen::Index column = nearest[static_cast<size_t>(v)] - first;
      if (column >= 0 && column < count) rhs(v, column) = heat(v);
    }
    // One block takes seconds on a million vertices: waited for, cancellably (the factor is shared).
    const Eigen::MatrixXd w = runCancellable(progress, done, "bone heat",
                                             [factor, rhs = std::move(rhs)]() -> Eigen::MatrixXd { return factor->solve(rhs); });
    if (w.rows() != n || w.cols() != count || !w.allFinite()) throw SolverFailure("bone heat: the solve failed");
    for (Eigen::Index c = 0; c < count; ++c) {
      const int joint = bones[static_cast<size_t>(first + c)].joint;
      for (Eigen::Index v = 0; v < n; ++v) {
        const auto value = static_cast<float>(w(v, c));
        if (!(value > 0.0f)) continue;
        auto& list = best[static_cast<size_t>(v)];
        if (static_cast<int>(list.size()) < keep) {
          list.push_back({value, joint});
        } else {
          auto low = std::min_element(list.begin(), list.end());
          if (value > low->first) *low = {value, joint};
        }
      }
    }
  }
  return keptInfluences(best, nearest, bones, options);
}

SkinWeights rigidWeights(const std::vector<int>& jointOfVertex) {
  SkinWeights out;
  out.offsets.resize(jointOfVertex.size() + 1);
  std::iota(out.offsets.begin(), out.offsets.end(), 0);
  for (int j : jointOfVertex)
    if (j < 0) throw InvalidInput("rigid weights: a vertex has no joint");
  out.joints = jointOfVertex;
  out.weights.assign(jointOfVertex.size(), 1.0f);
  return out;
}

SkinWeights copiedWeights(const SkinWeights& from, const std::vector<int>& source) {
  SkinWeights out;
  out.offsets.assign(1, 0);
  for (int s : source) {
    if (s < 0 || s + 1 >= static_cast<int>(from.offsets.size()))
      throw InvalidInput("copied weights: a source vertex is out of range");
    for (int k = from.offsets[static_cast<size_t>(s)]; k < from.offsets[static_cast<size_t>(s) + 1]; ++k) {
      out.joints.push_back(from.joints[static_cast<size_t>(k)]);
      out.weights.push_back(from.weights[static_cast<size_t>(k)]);
    }
    out.offsets.push_back(static_cast<int>(out.joints.size()));
  }
  return out;
}

std::vector<int> leadingJointCounts(const Scene& scene) {
  std::vector<int> counts(scene.skeleton.joints.size(), 0);
  for (const MeshPart& m : scene.meshes) {
    if (m.skin.empty()) continue;
    for (int v = 0; v < m.vertexCount() && v + 1 < static_cast<int>(m.skin.offsets.size()); ++v) {
      int best = -1;
      float w = -1.0f;
      for (int k = m.skin.offsets[static_cast<size_t>(v)]; k < m.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
        if (m.skin.weights[static_cast<size_t>(k)] > w) {
          w = m.skin.weights[static_cast<size_t>(k)];
          best = m.skin.joints[static_cast<size_t>(k)];
        }
      if (best >= 0 && best < static_cast<int>(counts.size())) ++counts[static_cast<size_t>(best)];
    }
  }
  return counts;
}

WeightStats weightStats(const SkinWeights& w, int vertexCount) {
  WeightStats s;
  s.vertices = vertexCount;
  s.minSum = std::numeric_limits<double>::infinity();
  s.maxSum = 0.0;
  if (w.empty()) {
    s.unweighted = vertexCount;
    s.minSum = 0.0;
    return s;
  }
  for (int v = 0; v < vertexCount && v + 1 < static_cast<int>(w.offsets.size()); ++v) {
    const int begin = w.offsets[static_cast<size_t>(v)], end = w.offsets[static_cast<size_t>(v) + 1];
    s.maxInfluences = std::max(s.maxInfluences, end - begin);
    double sum = 0.0;
    for (int k = begin; k < end; ++k) {
      sum += w.weights[static_cast<size_t>(k)];
      s.negative = s.negative || w.weights[static_cast<size_t>(k)] < 0.0f;
    }
    if (end == begin || !(sum > 0.0)) ++s.unweighted;
    s.minSum = std::min(s.minSum, sum);
    s.maxSum = std::max(s.maxSum, sum);
  }
  if (static_cast<int>(w.offsets.size()) < vertexCount + 1) s.unweighted += vertexCount + 1 - static_cast<int>(w.offsets.size());
  return s;
}

}  // namespace mien
