#pragma once
/// \file
/// The shedding tear: a thin closed body of water built down the skin in the seed's five steps (path,
/// body, head, roughness, animation): the part within the covered height h = s + c·t is water.
/// Seed: Lin 2011 §3.3.2 (the shedding tear).
/// Method, choices and figures: docs/tears.md ("The method": shedding tear).

#include "core/detail/region.h"
#include "core/tears/mls.h"

#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace mien {

struct ShedOptions {
  Vec3 up = Vec3::UnitY();  ///< gravity pulls the other way
  double length = 0.3;      ///< the path's largest drop, as a fraction of the mesh's height along `up`
  double width = 0.01;      ///< half-width of the path region, fraction of the mesh's bounding-box diagonal
  double taper = 0.25;  ///< the strip widens from a third of `width` at the start to all of it over this share of the path's drop
                        ///< (0: no taper)
  double thickness = 0.0012;   ///< of the body, fraction of the diagonal
  int levels = 2;              ///< subdivision of the base surface, 0 to 3
  double clearance = 0.05;     ///< the base's lift off the skin, in thicknesses
  double headLength = 0.12;    ///< the bead at the front, as a fraction of the path's drop
  double headBulge = 1.2;      ///< the bead's extra height, in thicknesses
  double roughPercent = 20.0;  ///< top vertices raised, 0 to 100
  double roughHeight = 0.6;    ///< the largest raise, in thicknesses
  int mlsDegree = 2;
  double mlsEpsilon = 1.5;  ///< in mean base edge lengths
  int mlsNeighbours = 16;
  double s = 0.0;  ///< covered drop at t = 0, fraction of the path's drop
  double c = 0.5;  ///< covered drop per second, fraction of the path's drop
  std::uint64_t seed = 1;
};

/// The steepest way down from `start`, vertex to vertex. \returns the vertices in order, `start` first
/// \throws InvalidInput for a start outside the mesh or a zero up axis
[[nodiscard]] std::vector<int> tearPath(const MeshPart& skin, int start, const Vec3& up, double maxDrop);

/// A built tear: its base surface and what animating it needs.
struct ShedTear {
  MeshPart base;                                         ///< the subdivided path region (base surface)
  Eigen::SparseMatrix<double, Eigen::RowMajor> parents;  ///< base vertex = Σ weight × skin vertex (≤ 3 each)
  std::vector<int> path;                                 ///< the skin vertices of the path, start first
  std::vector<int> pathBase;                             ///< the same as base vertices (those on a base face)
  VertexRegion region;                                   ///< of the skin
  std::vector<double> drop;                              ///< per base vertex, its drop below the start
  std::vector<double> roughness;                         ///< per base vertex, the smoothed raise (world, ≥ 0)
  std::vector<char> raised;                              ///< per base vertex: chosen for roughness
  std::vector<double> rim;  ///< per base vertex, the share of the body's height it has: a third on the outline (the water thins
                            ///< to its edge), else 1
  std::vector<std::pair<int, int>> outline;  ///< the base's boundary edges (a → b as its faces run)
  double pathDrop = 0.0;                     ///< the drop from the start to the base's lowest vertex
  double thickness = 0.0, clearance = 0.0;   ///< world
  ShedOptions options;
};

/// Builds the tear down from skin vertex `start` (steps 1 to 4).
/// \throws InvalidInput for a bad start, options out of range, a path that does not go down, or a path
///         region without a whole face
[[nodiscard]] ShedTear buildShedTear(const MeshPart& skin, int start, const ShedOptions& options = {});
/// The same on a painted region (the path is its steepest way down from its highest vertex).
[[nodiscard]] ShedTear buildShedTear(const MeshPart& skin, const VertexRegion& region, const ShedOptions& options = {});

/// The covered drop at `seconds`: h = s + c·t, clamped to [0, 1] (a fraction of the path's drop).
[[nodiscard]] double coveredDrop(const ShedOptions& options, double seconds);

/// The closed tear body with `covered` (0..1) of the path's drop covered, on the skin as `skinPositions`
/// place it (the rest shape or a deformed one; \#V of the skin by 3). Vertices 0..n−1 lie on the base,
/// n..2n−1 on the top. \throws InvalidInput for skin positions of another vertex count
[[nodiscard]] MeshPart shedTearMesh(const ShedTear& tear, const MatrixX3d& skinPositions, double covered);

}  // namespace mien
