#pragma once
/// \file
/// The dripping tear (Lin 2011 §3.3.1): a teardrop that changes shape as it falls,
///
///   x = α sin u cos v / (t cos u),   y = α sin u sin v / (t cos u),   z = β t cos u + λ t,
///
/// α and β its size, λ its speed, t the time; z points the way the drop falls (down the face's up axis).
///
/// Read as printed, the surface is a funnel: radius (α/t)·tan u, its tip (u = 0) at z = (β + λ) t, the
/// lowest point, widening upward without bound as u → π/2 (cos u = 0), and the same funnel mirrored for
/// u in (π/2, π]: it is not a closed drop. What is chosen here (the seed's Fig. 3.1 shows closed drops):
/// the printed sheet for u in [0, uMax] (uMax < π/2, default 1 rad) is the drop's leading, lower part,
/// round at its tip; above its rim a surface of revolution closes it, its profile a cubic Hermite curve
/// tangent to the sheet at the rim (no crease) and level at the top pole (no point), rising as high as the
/// rim is wide. As t grows the printed radius shrinks as 1/t and the sheet's height grows as t: the drop
/// starts wide and round and stretches as it falls (Fig. 3.1, left to right). t = 0 is singular
/// (infinite radius): times below `minT` are taken as `minT`. The mesh is closed and consistently
/// oriented (normals out), one vertex at each pole.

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
