#pragma once
/// \file
/// Crack-free local subdivision of a region, 1-to-4 per level, every vertex a fixed blend of its parents
/// so morph targets, skin weights and UVs carry over.
/// Seed: Lin 2011 §2.3 ("subdivide the vertices to make the meshes fine enough").
/// Method, choices and figures: docs/detail.md ("The method, step by step", step 2).

#include "core/base/progress.h"
#include "core/detail/region.h"

#include <Eigen/SparseCore>

namespace mien {

struct RegionSubdivision {
  MeshPart mesh;        ///< vertices 0..\#V0-1 are the input's, unchanged
  VertexRegion region;  ///< the refined region: its input vertices and every vertex added inside it
  Eigen::SparseMatrix<double, Eigen::RowMajor> parents;  ///< \#V by \#V0, rows summing to 1
  int refinedFaces = 0;                                  ///< region faces split (over all levels)
  int closureFaces = 0;                                  ///< faces outside re-triangulated around a new midpoint
};

/// \param levels 1..4 (each multiplies the region's faces by about 4)
/// \throws InvalidInput for a bad region, a level count outside 1..4, or a region without a whole face
[[nodiscard]] RegionSubdivision subdivideRegion(const MeshPart& mesh, const VertexRegion& region, int levels = 1,
                                                Progress* progress = nullptr);

/// Which vertices of a subdivision belong to `region` (given over the input's vertices): its own and
/// those whose parents all are in it.
[[nodiscard]] VertexRegion refinedRegion(const RegionSubdivision& s, const VertexRegion& region);

}  // namespace mien
