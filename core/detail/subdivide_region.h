#pragma once
/// \file
/// Local subdivision of a region (Lin 2011 §2.3: "subdivide the vertices to make the meshes fine
/// enough"): each level splits every face whose corners are all in the region 1-to-4 (a triangle into
/// four, an n-gon into n quads around its centre), with new vertices at edge midpoints and face
/// centres, so the surface keeps its shape exactly. Faces outside that share a split edge get the
/// edge's midpoint as a corner and are triangulated as a fan from their first new corner (never a
/// degenerate triangle), so the result has no T-junctions and no cracks; every other face and every
/// vertex outside the region are left as they were, with their indices.
///
/// Every vertex is a fixed blend of the input's vertices (`parents`), so morph targets, skin weights
/// (the blend of the parents' weights, the 4 largest kept, normalised) and anything per vertex carry
/// over; corner UVs are blended from the face they come from. Corner normals are dropped (they are
/// recomputed on export).
///
/// OpenMesh's subdividers refine whole meshes (Loop, √3, Catmull-Clark) or triangle meshes only
/// (adaptive composite), without a record of parents; this one is region-limited, keeps quads and
/// keeps the parents.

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
