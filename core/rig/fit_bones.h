#pragma once
/// \file
/// Bones fitted to blend shapes (beyond the seed): the joint poses that make the skinned mesh
/// reproduce a shape, so a face rigged with bones can play the expressions a template came with, and
/// the rigger sees how many bones a face needs.
///
/// With linear blend skinning, x'_v = Σ_j w_vj S_j x_v, where S_j = G_j B_j⁻¹ is joint j's skinning
/// transform. For a target shape x_v + d_v this is linear in the S_j: one least-squares solve gives
/// affine S_j (a small dense system, 12 unknowns per joint, with a weak pull toward the identity so
/// joints that move nothing stay put). Joints keep no shear or scale in glTF and FBX, so each S_j is
/// then projected to the nearest rotation (SVD) and the translations solved again with the rotations
/// fixed (as in skinning decomposition, Le & Deng 2012, with the weights given). That is done with a
/// weak and a stronger pull toward the identity, and a translations-only solve is tried too; the
/// candidate with the lowest error wins, so the result is never worse than not moving. The poses become
/// local joint transforms (translation and rotation) under the bind hierarchy.

#include "core/mesh/scene.h"

#include <vector>

namespace mien {

struct BoneFitOptions {
  double identityWeight = 1e-8;        ///< weak pull of every joint toward not moving (joints that move nothing stay put)
  double strongIdentityWeight = 1e-4;  ///< the second, stronger pull tried (see the file comment)
};

struct BoneFitResult {
  std::vector<Affine3> local;  ///< per joint: its posed local transform (rotation and translation)
  double rms = 0.0;            ///< RMS distance between the skinned pose and the shape, over the vertices
  double motionRms = 0.0;      ///< RMS length of the shape's offsets (the error of not moving at all)
  double maxError = 0.0;
};

/// \param mesh a skinned mesh (weights on `skeleton`) in bind pose \param deltas \#V by 3, the shape
/// \throws InvalidInput for a mesh without weights, a size mismatch or non-finite offsets
[[nodiscard]] BoneFitResult fitBonesToShape(const MeshPart& mesh, const Skeleton& skeleton, const MatrixX3d& deltas,
                                            const BoneFitOptions& options = {});

}  // namespace mien
