#pragma once
/// \file
/// Refining the correspondence (beyond the seed): the mapped template pulled onto the target surface
/// while it keeps the template's local shape (Eigen or Ceres solver), then every fold-over untangled.
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 7).

#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/mesh/polygons.h"
#include "core/transfer/neighbour_order.h"

#include <string>
#include <vector>

namespace mien {

/// A rigger's fix of the correspondence: this template vertex goes to this point, projected onto the
/// target. Pinned vertices are held there by a strong data term in the solve and are never moved while
/// fold-overs are untangled; their neighbours follow through the shape term.
struct FitPin {
  int vertex = -1;
  Vec3 position = Vec3::Zero();
  friend bool operator==(const FitPin& a, const FitPin& b) { return a.vertex == b.vertex && a.position == b.position; }
};

enum class RefineSolver {
  Auto,   ///< Ceres when Mien is built with it (MIEN_WITH_CERES), else Eigen
  Ceres,  ///< fails with SolverFailure when Mien is built without Ceres
  Eigen,
  None,  ///< no refine: the mapped positions are returned as they are (violations reported)
};

struct RefineOptions {
  /// Eigen by default: the fastest (1.0 s for a fit and twelve expressions onto a 27k-vertex ICT
  /// head); Ceres takes about twice as long and is a little more accurate (docs/transfer.md, "Speed").
  RefineSolver solver = RefineSolver::Eigen;
  int iterations = 8;          ///< closest-point / solve rounds
  double shapeWeight = 4.0;    ///< w_shape at the first round; relaxed to shapeWeight / 8 at the last
  double anchorWeight = 1e-3;  ///< w_anchor for vertices outside the mask
  int untangleRounds = 100;    ///< fold-over removal rounds after the solve
  std::vector<FitPin> pins;    ///< manual fixes; each vertex must be in the mask
  double pinWeight = 100.0;    ///< data weight of a pinned vertex (fitted vertices have 1)
  friend bool operator==(const RefineOptions&, const RefineOptions&) = default;
};

struct RefineResult {
  MatrixX3d positions;               ///< \#V by 3; masked vertices lie on the target
  std::vector<SurfacePoint> points;  ///< \#V: target surface point of each masked vertex (invalid outside the mask)
  OrderCheckResult before;           ///< violations of the mapped positions given
  OrderCheckResult after;            ///< violations of the result
  int iterations = 0;                ///< solve rounds done
  int untangleRounds = 0;            ///< untangle rounds done
  std::string solver;  ///< "eigen", "ceres", "eigen (Ceres left folds)" (the Eigen refine's result, kept because it has fewer
                       ///< fold-overs) or "none"; with " (added folds: the mapping was kept)" when the refined
                       ///< result had more fold-overs than the mapping it started from (then `positions` is
                       ///< that mapping; never with pins, which the mapping does not honour)
};

/// \param deformed \#V by 3 template after alignment and displacement field \param faces template polygons
/// \param mapped \#V by 3 initial positions on the target \param mask \#V flags of the fitted part (empty: all)
/// \param targetV, targetF the target (\#W by 3, \#T by 3 triangles)
/// \throws InvalidInput for inconsistent sizes, a pin on a vertex out of range or outside the mask, or a
///         non-finite pin; SolverFailure when the linear system cannot be solved or
///         Ceres is asked for without being built in; Cancelled
RefineResult refineCorrespondence(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                                  const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                                  const RefineOptions& options = {}, Progress* progress = nullptr);

class TriangleIndex;
/// The same with the target's surface index built already (`surface` indexes targetV, targetF).
RefineResult refineCorrespondence(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped,
                                  const std::vector<char>& mask, const MatrixX3d& targetV, const MatrixX3i& targetF,
                                  const TriangleIndex& surface, const RefineOptions& options, Progress* progress);

/// Target surface normals (interpolated vertex normals) at surface points; zero for invalid points.
MatrixX3d surfaceNormalsAt(const MatrixX3d& targetV, const MatrixX3i& targetF, const std::vector<SurfacePoint>& points);

class TriangleIndex;

namespace detail {
/// Unique undirected edges of the polygons.
std::vector<std::pair<int, int>> uniqueEdges(const PolygonList& faces);
/// The solve stage (data + shape), before projection: refine_eigen.cpp and refine_ceres.cpp.
MatrixX3d solveEigen(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped, const std::vector<char>& mask,
                     const TriangleIndex& surface, const RefineOptions& options, Progress* progress, int& iterations);
MatrixX3d solveCeres(const MatrixX3d& deformed, const PolygonList& faces, const MatrixX3d& mapped, const std::vector<char>& mask,
                     const TriangleIndex& surface, const RefineOptions& options, Progress* progress, int& iterations);
/// Interpolated target normals (\#W by 3 vertex normals given) at surface points.
MatrixX3d normalsAt(const MatrixX3d& targetNormals, const MatrixX3i& targetF, const std::vector<SurfacePoint>& points);
/// Projects the fitted part of `x` onto the target and untangles remaining fold-overs; fills
/// `r.positions`, `r.points`, `r.after` and `r.untangleRounds`.
void projectAndUntangle(const MatrixX3d& deformed, const PolygonList& faces, const std::vector<char>& mask,
                        const MatrixX3i& targetF, const TriangleIndex& surface, const MatrixX3d& targetNormals,
                        const NeighbourOrderCheck& check, MatrixX3d x, const RefineOptions& options, Progress* progress,
                        RefineResult& r);
}  // namespace detail

}  // namespace mien
