#pragma once
/// \file
/// Decimation by quadric-error halfedge collapses (OpenMesh's Decimater with ModQuadric; Garland &
/// Heckbert 1997). Halfedge collapses move no vertex: every remaining vertex is one of the input's,
/// at its input position, which `sourceVertex` names (used to build different-topology test targets
/// with exact ground truth, and as a mesh-reduction tool).

#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <vector>

namespace mien {

struct DecimateOptions {
  int targetVertices = 0;  ///< stop at this many vertices (> 0, at most the input's)
};

struct DecimateResult {
  MatrixX3d positions;            ///< \#V' by 3
  MatrixX3i triangles;            ///< \#F' by 3
  std::vector<int> sourceVertex;  ///< \#V': the input vertex each one is
};

/// \param V \#V by 3 \param F polygons (fan-triangulated first)
/// \throws InvalidInput for a bad target count or a mesh OpenMesh cannot hold as a manifold
DecimateResult decimate(const MatrixX3d& V, const PolygonList& F, const DecimateOptions& options, Progress* progress = nullptr);

}  // namespace mien
