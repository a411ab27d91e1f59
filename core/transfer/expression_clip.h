#pragma once
/// \file
/// Neutral -> expression sequences as a morph-weight animation clip.
/// Seed: Lin 2011 §5.4 (interpolating the vertices' positions from the neutral face to an expression).
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 9).

#include "core/mesh/scene.h"

#include <string>
#include <vector>

namespace mien {

struct ClipOptions {
  double rise = 0.5;                 ///< seconds from neutral to the full expression (and back)
  double hold = 0.25;                ///< seconds the full expression is held
  std::string name = "expressions";  ///< the clip's name
};

/// A clip of mesh `mesh` that plays the listed morph targets one after another: each rises linearly
/// from 0 to 1, is held, and falls back to 0 before the next starts; the others stay at 0.
/// \param morphs morph target indices in playing order (empty: all of them, in order)
/// \throws InvalidInput for a mesh without morph targets, an index out of range, or timings that are
///         not positive (rise) and non-negative (hold)
[[nodiscard]] Animation expressionClip(const Scene& scene, int mesh, const std::vector<int>& morphs = {},
                                       const ClipOptions& options = {});

/// Replaces the scene's animation of the same name (or adds it).
void setAnimation(Scene& scene, Animation clip);

}  // namespace mien
