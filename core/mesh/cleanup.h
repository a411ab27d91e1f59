#pragma once
/// \file
/// Mesh inspection and cleanup: dangling pieces (Lin 2011 §5.4: "pre-defined models have
/// extra dangling mesh pieces"), exact duplicate vertices, degenerate faces, non-manifold edges,
/// NaN/Inf coordinates. Inspection never changes the mesh; cleanup returns a new one with index maps.

#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <string>
#include <vector>

namespace mien {

struct CleanupOptions {
  /// A component is dangling when it has fewer vertices than this fraction of the largest one.
  double danglingFraction = 0.02;
  /// A face is degenerate when its area is below this fraction of the squared bounding-box diagonal.
  double degenerateAreaFraction = 1e-14;
  bool removeDangling = true;    ///< cleanMesh: drop dangling components
  bool weldDuplicates = true;    ///< cleanMesh: merge vertices with bit-identical positions
  bool removeDegenerate = true;  ///< cleanMesh: drop degenerate faces
  bool removeUnused = true;      ///< cleanMesh: drop vertices no face uses
};

struct CleanupReport {
  int vertices = 0;
  int faces = 0;
  std::vector<int> nonFiniteVertices;  ///< vertices with a NaN or infinite coordinate
  int duplicateVertices = 0;           ///< vertices whose position equals an earlier vertex's exactly
  std::vector<int> degenerateFaces;    ///< repeated corner or (near) zero area
  int nonManifoldEdges = 0;            ///< edges with more than two faces
  int components = 0;                  ///< connected components (isolated vertices excluded)
  int danglingComponents = 0;
  int danglingVertices = 0;
  int isolatedVertices = 0;  ///< vertices no face uses

  /// One line per problem found, structured English ("3 degenerate faces"); empty when clean.
  [[nodiscard]] std::vector<std::string> problems() const;
};

/// Inspects a mesh. Never throws on bad geometry: that is what it reports.
/// \param V \#V by 3 positions \param F polygons (indices must be in range)
/// \throws InvalidInput only when a face index is out of range
CleanupReport inspectMesh(const MatrixX3d& V, const PolygonList& F, const CleanupOptions& options = {});

struct CleanupResult {
  MatrixX3d positions;         ///< cleaned \#V' by 3
  PolygonList faces;           ///< cleaned faces
  std::vector<int> newToOld;   ///< \#V': source vertex of every kept vertex
  std::vector<int> oldToNew;   ///< \#V: new index of every source vertex, -1 when removed
  std::vector<int> keptFaces;  ///< source face of every kept face
  CleanupReport before;        ///< report of the input
};

/// Removes what `options` asks for. Faces touching a non-finite vertex are always removed.
/// \throws InvalidInput when a face index is out of range
CleanupResult cleanMesh(const MatrixX3d& V, const PolygonList& F, const CleanupOptions& options = {});

/// Per-vertex flag: the vertex belongs to a dangling component (as defined by CleanupOptions).
std::vector<char> danglingVertexMask(const MatrixX3d& V, const PolygonList& F, double danglingFraction);

}  // namespace mien
