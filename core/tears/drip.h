#pragma once
/// \file
/// The dripping tear: the seed's teardrop x = α sin u cos v / (t cos u), y = α sin u sin v / (t cos u),
/// z = β t cos u + λ t, closed above its rim, as a mesh at time t.
/// Seed: Lin 2011 §3.3.1 (the dripping tear).
/// Method, choices and figures: docs/tears.md ("The method": dripping tear).

#include "core/mesh/scene.h"

namespace mien {

struct DripOptions {
  double alpha = 1.0;   ///< α: the drop's width
  double beta = 1.0;    ///< β: the drop's height
  double lambda = 1.0;  ///< λ: the speed of the fall
  double uMax = 1.0;    ///< the printed sheet's extent in u, 0 < uMax < π/2
  int rings = 12;       ///< rings of the printed sheet (u)
  int capRings = 10;    ///< rings of the closing cap
  int segments = 24;    ///< around (v)
  double minT = 0.05;   ///< earliest time used
};

/// The seed's formula at (u, v, t), exactly (no guard: cos u = 0 or t = 0 give non-finite values).
[[nodiscard]] Vec3 dripFormula(double u, double v, double t, const DripOptions& options);

/// The closed drop at time t, in its own frame (z down the fall, origin where it was emitted).
/// \throws InvalidInput for α, β ≤ 0, λ < 0, uMax outside (0, π/2), too few rings or segments, minT ≤ 0
[[nodiscard]] MeshPart dripMesh(double t, const DripOptions& options = {});

}  // namespace mien
