#pragma once
/// \file
/// The face's openings (both eyes and the mouth) found from landmarks (beyond the seed): the upper and
/// lower side of every vertex near one, the margins as curves, the gap and crossings of a posed opening.
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 8: openings).

#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mien {

enum class OpeningSide : std::int8_t { None = 0, Upper = 1, Lower = 2 };

/// The landmark names of one opening.
struct OpeningSpec {
  std::string name;                             ///< "eye_L", "eye_R", "mouth"
  std::string cornerA, cornerB;                 ///< mien-face-25 names
  std::vector<std::string> upper, lower;        ///< mien-face-25 names of points on each side
  std::vector<int> upper68, lower68;            ///< the same sides' points of the 68-point convention
  std::vector<int> innerUpper68, innerLower68;  ///< the inner margins (lip line), when the convention has them
  /// The margins as landmark sequences from end to end (68-point indices): the lids' edges from corner
  /// to corner, the lips' line between the inner corners.
  std::vector<int> upperLine68, lowerLine68;
  bool lineFromNames = false;  ///< without a 68-point set: corner, side point, corner (the eyes' names lie on the margin)
};

/// Eye L, eye R and mouth.
[[nodiscard]] const std::vector<OpeningSpec>& faceOpenings();

struct Opening {
  std::string name;
  int cornerA = -1, cornerB = -1;           ///< vertices
  std::vector<int> upperSeeds, lowerSeeds;  ///< vertices the sides grow from
  std::vector<int> upperGap, lowerGap;      ///< the margin points the opening's gap is measured between
  std::vector<int> upperArc, lowerArc;      ///< the boundary loop's two arcs, corner to corner (empty: no loop)
  double width = 0.0;                       ///< corner to corner
  Vec3 centre = Vec3::Zero();               ///< the corners' middle
};

struct OpeningMap {
  std::vector<Opening> openings;
  std::vector<std::int8_t> opening;  ///< per vertex: index into `openings`, -1 for none
  std::vector<OpeningSide> side;     ///< per vertex
  std::vector<std::string> missing;  ///< "mouth: no landmark 'lip_lower'" for each opening not found
  /// Index of the opening named `name`, or -1.
  [[nodiscard]] int find(const std::string& name) const;
};

/// The openings of a mesh and the side of every vertex near one.
/// \param landmarks (name, vertex) on this mesh; names of either convention
/// \param reach how far the sides reach from their points, in openings' widths
/// \throws InvalidInput for a vertex out of range; Cancelled
[[nodiscard]] OpeningMap findOpenings(const MatrixX3d& V, const PolygonList& F,
                                      const std::vector<std::pair<std::string, int>>& landmarks, double reach = 0.6,
                                      Progress* progress = nullptr);

/// A margin (a lid's edge, a lip line) on a mesh: the surface's shortest path through the margin's
/// landmarks in order (on the rim of a hole or a socket the shortest path keeps to the rim), with the
/// places of the landmarks along it.
struct MarginCurve {
  std::string opening;
  OpeningSide side = OpeningSide::None;
  std::vector<int> path;      ///< vertices, end to end
  std::vector<size_t> marks;  ///< indices into `path` of the landmarks, first 0, last path.size() - 1
};

/// The margins of every opening whose landmarks are all there (names of either convention).
/// \throws InvalidInput for a vertex out of range
[[nodiscard]] std::vector<MarginCurve> openingMargins(const MatrixX3d& V, const PolygonList& F,
                                                      const std::vector<std::pair<std::string, int>>& landmarks);

/// The point at `t` (0..1 of the length) along the part of `curve` between its landmarks `k` and k+1.
[[nodiscard]] Vec3 marginPoint(const MarginCurve& curve, const MatrixX3d& V, size_t k, double t);

/// The point of a polyline (rows of `V` in order) nearest `p`: its segment, the parameter along it, the point.
struct PolylinePoint {
  size_t segment = 0;
  double t = 0.0;
  Vec3 point = Vec3::Zero();
};
[[nodiscard]] PolylinePoint nearestOnPolyline(const std::vector<int>& line, const MatrixX3d& V, const Vec3& p);

/// Heights of an opening's upper-arc vertices over its lower arc along `up`, on `V` plus `offsets`
/// (none when null); empty without a boundary loop.
[[nodiscard]] std::vector<double> marginHeights(const Opening& o, const MatrixX3d& V, const MatrixX3d* offsets, const Vec3& up);

/// Upper-margin points of an opening with a boundary loop that pass below its lower margin along `up`
/// on the posed mesh (by more than 2 % of the opening's width) and did not at rest: lips or lids
/// passing through each other. 0 without a loop.
[[nodiscard]] int openingCrossings(const Opening& o, const MatrixX3d& rest, const MatrixX3d& posed, const Vec3& up);

/// The face's up direction from its openings: from the mouth's centre toward the eyes' middle (+Y
/// when they are not all found).
[[nodiscard]] Vec3 faceUp(const OpeningMap& openings);

/// The gap of an opening on a posed mesh (`V` + offsets): the mean distance from the upper margin
/// points to the lower ones' polyline (its boundary loop's arcs where it has one, else its margin
/// landmarks), in the mesh's units.
[[nodiscard]] double openingGap(const Opening& o, const MatrixX3d& V);

}  // namespace mien
