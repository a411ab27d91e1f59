#pragma once
/// \file
/// Skin weights for a placed rig: rigid (one bone per vertex) or smooth bone heat (Baran & Popović
/// 2007) with one sparse factorisation for every bone.
/// Seed: Lin 2011 §4.3 (each bone controls the vertices of its group: the rigid weights).
/// Method, choices and figures: docs/rig.md ("Bone-heat weights").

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
