#pragma once
/// \file
/// The left/right mirror map of a face: for every vertex, the point of the surface where its mirror
/// image lies, about a plane x = c found by a one-parameter ICP.
/// Method, choices and figures: docs/expressions.md ("Authoring expressions": mirror map).

#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <vector>

namespace mien {

struct MirrorOptions {
  /// The plane's x; NaN: estimate it (docs/expressions.md).
  double planeX = std::numeric_limits<double>::quiet_NaN();
  int planeIterations = 5;  ///< ICP rounds when estimating the plane
};

struct MirrorMap {
  double planeX = 0.0;              ///< the mirror plane x = planeX
  std::vector<SurfacePoint> image;  ///< per vertex: the closest surface point to its mirror image
  std::vector<int> nearestVertex;   ///< per vertex: the vertex nearest its mirror image
  std::vector<double> distance;     ///< per vertex: how far the mirror image is from the surface
  double meanEdge = 0.0;            ///< of the mesh, for judging `distance`
  MatrixX3i triangles;              ///< the triangulation `image` refers to
  /// A per-vertex field (\#V by 3) read at the mirror image of vertex v (barycentric interpolation).
  [[nodiscard]] Vec3 sample(const MatrixX3d& field, int v) const;
  /// Mirrors a position or an offset about the plane (offsets: set `offset`, which ignores planeX).
  [[nodiscard]] Vec3 reflect(const Vec3& p, bool offset = false) const;
};

/// \param V \#V by 3 \param F faces (at least one triangle after triangulation)
/// \throws InvalidInput for an empty mesh or non-finite positions
[[nodiscard]] MirrorMap mirrorMap(const MatrixX3d& V, const PolygonList& F, const MirrorOptions& options = {});

}  // namespace mien
