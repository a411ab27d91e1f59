#pragma once
/// \file
/// Vertex normals of a polygon mesh.

#include "core/base/types.h"
#include "core/mesh/polygons.h"

namespace mien {

/// Area-weighted vertex normals from the fan triangulation of F, \#V by 3 unit vectors.
/// \param fallback the normal given to vertices no face touches (or whose faces have no area)
MatrixX3d vertexNormals(const MatrixX3d& V, const PolygonList& F, const Vec3& fallback = Vec3::Zero());

}  // namespace mien
