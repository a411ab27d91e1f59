#pragma once
/// \file
/// Named vertex regions of a mesh (the seed's "selected region", Lin 2011 §2.3): made from a
/// ball around a point, grown, shrunk and mirrored; their border and the distance to it along the
/// surface, which the damping uses.

#include "core/mesh/scene.h"

#include <string>
#include <vector>

namespace mien {

struct VertexRegion {
  std::string name;
  std::vector<int> vertices;  ///< sorted, unique indices into the mesh's positions
};

/// Neighbours of every vertex along the polygons' edges (sorted, unique).
[[nodiscard]] std::vector<std::vector<int>> vertexNeighbours(const PolygonList& faces, int vertexCount);

/// Sorts and de-duplicates; \throws InvalidInput for an empty region or an index outside the mesh
[[nodiscard]] VertexRegion checkedRegion(const MeshPart& mesh, VertexRegion region);
/// The same against a vertex count alone (regions kept by their vertices, without the mesh).
[[nodiscard]] VertexRegion checkedRegion(int vertexCount, VertexRegion region);

/// The vertices within `radius` of `centre` that are connected, inside the ball, to the vertex nearest
/// the centre (so a ball on the cheek does not take the lip across the mouth).
/// \throws InvalidInput for radius <= 0, a mesh without vertices, or a centre farther than `radius` from it
[[nodiscard]] VertexRegion regionAround(const MeshPart& mesh, const Vec3& centre, double radius, const std::string& name);

/// Adds `rings` rings of neighbours.
[[nodiscard]] VertexRegion growRegion(const MeshPart& mesh, const VertexRegion& region, int rings = 1);
/// Removes `rings` rings of border vertices. \throws InvalidInput when nothing would be left
[[nodiscard]] VertexRegion shrinkRegion(const MeshPart& mesh, const VertexRegion& region, int rings = 1);

/// The region reflected through the plane (point, unit normal; the face's x = 0 plane by default):
/// each vertex's mirror image taken to the nearest vertex, kept when that is within two mean edge
/// lengths (a region over an asymmetric part loses what has no mirror).
/// \throws InvalidInput when no vertex has a mirror image on the mesh
[[nodiscard]] VertexRegion mirrorRegion(const MeshPart& mesh, const VertexRegion& region, const std::string& name,
                                        const Vec3& planePoint = Vec3::Zero(), const Vec3& planeNormal = Vec3::UnitX());

/// Per region vertex (region order): true when it has a neighbour outside the region or lies on the
/// mesh's boundary.
[[nodiscard]] std::vector<bool> regionBorder(const MeshPart& mesh, const VertexRegion& region);

/// Per region vertex (region order): the shortest path along edges inside the region to a border
/// vertex (0 on the border), in the mesh's units.
[[nodiscard]] std::vector<double> borderDistance(const MeshPart& mesh, const VertexRegion& region);

}  // namespace mien
