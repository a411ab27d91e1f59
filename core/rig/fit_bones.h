#pragma once
/// \file
/// Bones fitted to blend shapes (beyond the seed): the joint poses (rotation and translation) that make
/// the skinned mesh reproduce a shape.
/// Method, choices and figures: docs/rig.md ("Bones fitted to blend shapes (`--fit-shapes`, beyond the seed)").

#include "core/mesh/scene.h"

#include <vector>

namespace mien {

struct BoneFitOptions {
  double identityWeight = 1e-8;        ///< weak pull of every joint toward not moving (joints that move nothing stay put)
  double strongIdentityWeight = 1e-4;  ///< the second, stronger pull tried (docs/rig.md, "Bones fitted to blend shapes")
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
