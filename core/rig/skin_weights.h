#pragma once
/// \file
/// Skin weights for a placed rig.
///
/// Rigid (Lin 2011 §4.3: each bone controls the vertices of its group): one influence of weight 1 per
/// vertex.
///
/// Smooth: bone heat (Baran & Popović 2007, "Automatic rigging and animation of 3D characters"): for
/// each bone i, solve (L + M H) w_i = M H p_i, where L is the cotangent Laplacian (negative cotangents
/// clamped to 0, so the system stays an M-matrix on poor triangles), M the lumped vertex areas,
/// H_vv = 1 / d(v)² with d(v) the distance to the nearest bone, and p_i(v) = 1 where bone i is the
/// nearest. One sparse factorisation serves every bone: CHOLMOD's supernodal Cholesky (SuiteSparse,
/// through Eigen's CholmodSupport; A is symmetric positive definite since H > 0), the bones solved
/// eight at a time. It was Eigen's SimplicialLDLT: measured in bench_rig, the supernodal factor is
/// faster and grows more slowly with the head; SimplicialLDLT stays as the fallback when rounding
/// leaves a pivot that is not positive, and as the benchmark's comparison. Without Baran's
/// visibility test every vertex has a nearest bone, so every connected piece gets weights (Blender's
/// bone heat leaves islands unweighted when that test fails). Then at most `maxInfluences` largest
/// weights are kept, tiny ones dropped, and the rest normalised to sum 1.

#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/mesh/scene.h"

#include <vector>

namespace mien {

/// A bone as heat sees it: the segment from `a` to `b` (a point when they coincide), driving `joint`.
struct BoneSegment {
  int joint = -1;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  [[nodiscard]] double distance(const Vec3& p) const;
};

enum class HeatSolver {
  Supernodal,  ///< CHOLMOD supernodal LLᵀ (its own choice of AMD or METIS ordering)
  Simplicial,  ///< Eigen SimplicialLDLT (AMD ordering)
};

struct HeatOptions {
  int maxInfluences = 4;
  HeatSolver solver = HeatSolver::Supernodal;
  double minWeight = 1e-3;  ///< smaller weights are dropped before normalising
};

/// \param V \#V by 3 \param F \#T by 3 triangles over V \param bones at least one
/// \throws InvalidInput for no bones, bad sizes or a face index out of range; SolverFailure; Cancelled
[[nodiscard]] SkinWeights heatWeights(const MatrixX3d& V, const MatrixX3i& F, const std::vector<BoneSegment>& bones,
                                      const HeatOptions& options = {}, Progress* progress = nullptr);

/// One influence of weight 1 per vertex. \throws InvalidInput for a negative joint
[[nodiscard]] SkinWeights rigidWeights(const std::vector<int>& jointOfVertex);

/// Every vertex takes the weights of another (`source[v]` in `from`): a part that follows the skin.
[[nodiscard]] SkinWeights copiedWeights(const SkinWeights& from, const std::vector<int>& source);

/// Per joint of the scene's skeleton: how many vertices (over every skinned mesh) have it as their
/// strongest influence.
[[nodiscard]] std::vector<int> leadingJointCounts(const Scene& scene);

struct WeightStats {
  int vertices = 0;
  int maxInfluences = 0;
  int unweighted = 0;  ///< vertices with no influence or a zero sum
  double minSum = 0.0, maxSum = 0.0;
  bool negative = false;
};
[[nodiscard]] WeightStats weightStats(const SkinWeights& weights, int vertexCount);

}  // namespace mien
