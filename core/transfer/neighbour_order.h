#pragma once
/// \file
/// The neighbour-order check: the fold-overs of a mapped template (neighbours turning the wrong way
/// on the target's tangent plane, or triangles facing against the target).
/// Seed: Lin 2011 §5.4 (the neighbour-order constraint, Fig. 5.4).
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 6).

#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <vector>

namespace mien {

struct OrderCheckOptions {
  /// Vertices to check (\#V flags, nonzero = check); empty checks all. Triangles are checked when all
  /// their corners are.
  std::vector<char> mask;
  /// Neighbours closer than this to w_v, relative to the mean mapped edge length, count as overlapping.
  double overlap = 1e-6;
};

struct OrderCheckResult {
  std::vector<int> violations;        ///< vertices that break the order or touch a flipped triangle, sorted
  std::vector<int> orderChanged;      ///< vertices whose neighbours turn the wrong way (or twice), sorted
  std::vector<int> flippedTriangles;  ///< fan triangles (PolygonList::triangulate order) facing against the target
  int degenerateTriangles = 0;        ///< triangles collapsed to (nearly) zero area: allowed, reported
  [[nodiscard]] int count() const { return static_cast<int>(violations.size()); }
};

/// The check, with what depends only on the template (one-rings, its own turns) computed once, for
/// callers that check many mapped positions of one template (the refine's untangling rounds).
class NeighbourOrderCheck {
 public:
  /// \param templateV \#V by 3 template positions (for its one-rings) \param faces template polygons
  /// \throws InvalidInput for a mask of the wrong size
  NeighbourOrderCheck(const MatrixX3d& templateV, const PolygonList& faces, const OrderCheckOptions& options = {});
  /// \param mapped \#V by 3 mapped positions \param normals \#V by 3 target surface normals at the mapped points
  /// \throws InvalidInput for mismatched sizes or non-finite values
  [[nodiscard]] OrderCheckResult operator()(const MatrixX3d& mapped, const MatrixX3d& normals) const;

 private:
  struct Ring {
    std::vector<int> neighbours;  // in the fitted part, counter-clockwise
    bool closed = false;          // an interior vertex whose whole ring is fitted
    std::vector<double> turns;    // the template's own turns between consecutive neighbours
  };
  Eigen::Index m_vertexCount = 0;
  MatrixX3i m_triangles;
  std::vector<char> m_mask;
  double m_overlap = 0.0;
  std::vector<Ring> m_rings;  // empty neighbours: not checked
};

/// One check (see NeighbourOrderCheck). \throws InvalidInput as NeighbourOrderCheck
OrderCheckResult checkNeighbourOrder(const MatrixX3d& templateV, const PolygonList& faces, const MatrixX3d& mapped,
                                     const MatrixX3d& normals, const OrderCheckOptions& options = {});

}  // namespace mien
