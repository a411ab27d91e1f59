#pragma once
/// \file
/// FaceMesh: the polygon mesh every algorithm works on, backed by OpenMesh. Vertex i is the
/// i-th row of the positions it was built from; polygons are kept as given (quads stay quads) and a
/// fan triangulation is available. OpenMesh types stay inside core (see openmesh_access.h).

#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <memory>
#include <vector>

namespace mien {

class FaceMesh {
 public:
  FaceMesh();
  /// Builds the mesh. Faces that OpenMesh's halfedge structure cannot hold (a third face on an edge,
  /// a flipped neighbour) are kept aside in `rejectedFaces()` so no data is lost; the cleanup report
  /// lists them.
  /// \param V \#V by 3 positions
  /// \param F polygons over V, each with at least 3 corners
  /// \throws InvalidInput when an index is out of range or a face has fewer than 3 corners
  FaceMesh(const MatrixX3d& V, const PolygonList& F);
  ~FaceMesh();
  FaceMesh(const FaceMesh& other);
  FaceMesh& operator=(const FaceMesh& other);
  FaceMesh(FaceMesh&&) noexcept;
  FaceMesh& operator=(FaceMesh&&) noexcept;

  [[nodiscard]] int vertexCount() const;
  /// Faces in the halfedge structure (excludes rejected faces).
  [[nodiscard]] int faceCount() const;
  [[nodiscard]] int edgeCount() const;

  /// \#V by 3.
  [[nodiscard]] MatrixX3d positions() const;
  /// \param V \#V by 3 with the same vertex count. \throws InvalidInput otherwise
  void setPositions(const MatrixX3d& V);
  [[nodiscard]] Vec3 position(int v) const;

  /// The polygons: accepted faces in input order, then the rejected ones.
  [[nodiscard]] PolygonList polygons() const;
  /// Indices (into the input list) of the faces the halfedge structure refused.
  [[nodiscard]] const std::vector<int>& rejectedFaces() const { return m_rejected; }

  /// Fan triangulation of all polygons (rejected ones included), \#T by 3.
  [[nodiscard]] MatrixX3i triangles(std::vector<int>* triToFace = nullptr) const;
  /// Area-weighted vertex normals from the triangulation, \#V by 3 (zero for isolated vertices).
  [[nodiscard]] MatrixX3d vertexNormals() const;
  [[nodiscard]] Box3 bounds() const;
  /// Mean length of the halfedge structure's edges; 0 for a mesh without edges.
  [[nodiscard]] double meanEdgeLength() const;

  /// Component id of every vertex (\#V; isolated vertices get a component of their own).
  /// \param count if given, receives the number of components
  [[nodiscard]] std::vector<int> connectedComponents(int* count = nullptr) const;
  /// Boundary loops as vertex cycles, each in halfedge order.
  [[nodiscard]] std::vector<std::vector<int>> boundaryLoops() const;
  /// Neighbours of v in counter-clockwise order (starting at the boundary for boundary vertices).
  [[nodiscard]] std::vector<int> oneRing(int v) const;
  [[nodiscard]] bool isBoundaryVertex(int v) const;

 private:
  friend struct OpenMeshAccess;
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  std::vector<int> m_rejected;
  PolygonList m_rejectedFaces;
};

}  // namespace mien
