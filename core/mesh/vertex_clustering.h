#pragma once
/// \file
/// A coarse stand-in for a large mesh, by vertex clustering on a uniform grid (Rossignac and
/// Borrel 1993): vertices in the same cell merge at their mean, triangles that collapse are dropped.
/// Linear time, so a million-vertex head gets its proxy in a fraction of a second; quality is what a
/// viewport needs while the camera moves, not what an algorithm needs (use OpenMesh's decimater there).

#include "core/base/types.h"
#include "core/mesh/polygons.h"

namespace mien {

struct ClusteredMesh {
  MatrixX3d positions;  ///< \#C by 3 cluster means
  MatrixX3i triangles;  ///< \#T by 3 over the clusters
};

/// \param V \#V by 3 \param T \#T by 3 triangles
/// \param targetTriangles roughly how many triangles the result should have (at least 100)
/// \throws InvalidInput for an out-of-range index
ClusteredMesh clusterVertices(const MatrixX3d& V, const MatrixX3i& T, int targetTriangles);

}  // namespace mien
