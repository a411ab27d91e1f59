#pragma once
/// \file
/// Polygon lists in compressed form: the user's topology (quads, n-gons) kept as is.

#include "core/base/types.h"

#include <initializer_list>
#include <span>
#include <vector>

namespace mien {

/// Faces as a compressed list: face f has the vertices `indices[offsets[f]]` to `indices[offsets[f + 1] - 1]`,
/// counter-clockwise seen from outside. Corner c (an index into `indices`) is the unit that
/// per-corner attributes (UVs, split normals) are stored against.
struct PolygonList {
  std::vector<int> offsets{0};  ///< \#F+1 offsets into `indices`, first 0
  std::vector<int> indices;     ///< vertex index of every corner

  [[nodiscard]] int size() const { return static_cast<int>(offsets.size()) - 1; }
  [[nodiscard]] bool empty() const { return size() == 0; }
  [[nodiscard]] int corners() const { return static_cast<int>(indices.size()); }
  [[nodiscard]] int faceSize(int f) const { return offsets[f + 1] - offsets[f]; }
  [[nodiscard]] std::span<const int> face(int f) const { return {indices.data() + offsets[f], static_cast<size_t>(faceSize(f))}; }
  void add(std::span<const int> face);
  void add(std::initializer_list<int> face) { add(std::span<const int>(face.begin(), face.size())); }
  void reserve(int faces, int corners);

  /// All faces are triangles.
  [[nodiscard]] bool triangular() const;
  /// Fan triangulation (a polygon of n corners gives n-2 triangles), \#T by 3.
  /// \param triToFace if given, receives the source face of every triangle (\#T)
  /// \param triToCorner if given, receives the source corner of every triangle corner (\#T by 3)
  [[nodiscard]] MatrixX3i triangulate(std::vector<int>* triToFace = nullptr, MatrixX3i* triToCorner = nullptr) const;
  /// Wraps a triangle matrix.
  static PolygonList fromTriangles(const MatrixX3i& F);

  friend bool operator==(const PolygonList&, const PolygonList&) = default;
};

/// The connected component (0, 1, ...) of each of `vertexCount` vertices, vertices sharing a face
/// being connected (union-find: no mesh structure is built); a vertex in no face is a component of
/// its own. \param count if given, receives the number of components.
std::vector<int> connectedComponents(const PolygonList& faces, int vertexCount, int* count = nullptr);

}  // namespace mien
