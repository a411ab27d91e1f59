#pragma once
/// \file
/// Linear subdivision of a triangle mesh: every triangle into four at its edges' midpoints, the
/// surface unchanged. The seed subdivides the target "to make m > n" before mapping the template's
/// vertices onto its vertices (Lin 2011 §5.4).

#include "core/base/types.h"

namespace mien {

struct SubdividedMesh {
  MatrixX3d positions;  ///< the input's vertices first, in order, then the midpoints
  MatrixX3i triangles;
  int levels = 0;  ///< how many times every triangle was split
};

/// Splits every triangle into four, `levels` times. \throws InvalidInput for an index out of range
SubdividedMesh subdivideMidpoints(const MatrixX3d& V, const MatrixX3i& F, int levels = 1);

/// Splits until the mesh has more than `vertices` vertices (no split when it already has), at most
/// `maxLevels` times. \throws InvalidInput as subdivideMidpoints
SubdividedMesh subdivideUntil(const MatrixX3d& V, const MatrixX3i& F, Eigen::Index vertices, int maxLevels = 4);

}  // namespace mien
