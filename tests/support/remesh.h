#pragma once
/// \file Isotropic remeshing (CGAL's Polygon Mesh Processing: split, collapse, flip, tangential
/// relaxation and projection onto the input) for the evaluations: a head re-tessellated to another
/// topology whose vertices lie anywhere on the surface, not on the input's vertices as a decimation
/// leaves them, so a correspondence that slides along the surface shows in the error.

#include "core/base/types.h"

namespace mien::test {

struct RemeshResult {
  MatrixX3d positions;
  MatrixX3i triangles;
};

/// The surface of `triangles` over `positions` remeshed to about `vertices` vertices of even size
/// (edge length from the surface area); borders are kept (remeshed along themselves). Deterministic.
RemeshResult remeshIsotropic(const MatrixX3d& positions, const MatrixX3i& triangles, int vertices, int iterations = 5);

}  // namespace mien::test
