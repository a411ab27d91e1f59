#pragma once
/// \file
/// Non-rigid ICP of a coarse template onto a target surface, with a stiffness that relaxes from
/// round to round (Amberg, Romdhani and Vetter 2007, in the displacement form of the fit's refine).
/// Method, choices and figures: docs/landmarks.md ("Automatic landmarks", step 3).
#include "core/base/progress.h"
#include "core/base/types.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <memory>
#include <unordered_set>
#include <vector>

namespace mien {

/// The target of a registration: its triangles, outward normals and open boundary, and samples of
/// it searched by position and normal together.
class RegistrationSurface {
 public:
  /// \param normalWeight the length a unit normal counts as in the search (0: by position only)
  /// \throws InvalidInput for a mesh without triangles or with indices out of range
  RegistrationSurface(const MatrixX3d& V, const MatrixX3i& T, double normalWeight);

  struct Match {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();  ///< the surface's interpolated unit normal there
    double distance = 0.0;
    bool boundary = false;  ///< on an open boundary edge or vertex (no evidence of correspondence)
  };
  /// For every query point and its unit normal: the sample nearest in (position, normalWeight ·
  /// normal), then the closest point of that sample's triangle. In parallel.
  [[nodiscard]] std::vector<Match> match(const MatrixX3d& points, const MatrixX3d& normals) const;
  /// The closest point of the whole surface.
  [[nodiscard]] SurfaceHit closest(const Vec3& p) const { return m_triangles->closestPoint(p); }
  /// Distance from `p` to the nearest point of the open boundary (infinity for a closed surface).
  [[nodiscard]] double boundaryDistance(const Vec3& p) const;
  [[nodiscard]] const MatrixX3d& positions() const { return m_V; }
  [[nodiscard]] const MatrixX3i& triangles() const { return m_T; }

 private:
  [[nodiscard]] bool onBoundary(int triangle, const Vec3& bary) const;
  MatrixX3d m_V;
  MatrixX3i m_T;
  MatrixX3d m_normals;
  std::shared_ptr<const TriangleIndex> m_triangles;
  std::unique_ptr<FeatureIndex> m_features;
  std::vector<int> m_sampleTriangle;
  std::unordered_set<std::uint64_t> m_openEdges;
  std::vector<char> m_openVertex;
  std::unique_ptr<PointIndex> m_boundary;  ///< points along the open edges; null when there are none
  double m_normalWeight;
};

struct NonrigidOptions {
  /// Stiffness per stage, stiff to soft: the weight of the displacement's differences along edges
  /// against the distance to the target (dimensionless on a mesh of the coarse template's density).
  std::vector<double> stiffness{8, 5.6, 4, 2.8, 2, 1.4, 1, 0.7, 0.5, 0.35, 0.25, 0.18, 0.12};
  int minRounds = 3;         ///< rounds per stage at least ...
  int maxRounds = 4;         ///< ... and at most (a round: match, then solve)
  double maxDistance = 0.0;  ///< pairs further apart are left out; 0: 0.15 of the mesh's RMS radius
  double minCosine = 0.5;    ///< pairs whose normals disagree more are left out
  double anchor = 1e-3;      ///< pull to the previous round's displacement (keeps unmatched parts solvable)
};

struct NonrigidResult {
  MatrixX3d positions;  ///< the coarse template's vertices, registered
  int rounds = 0;
  double matched = 0.0;  ///< share of vertices paired in the last round
};

/// Registers the mesh `V`, `T` (in the target's frame, roughly aligned) onto `target`: each round
/// pairs every vertex with the target (the normal-aware match; pairs too far, at the boundary or with
/// opposed normals dropped) and solves (α² L + W + εI) D = W (U - V) + ε D_prev for the displacements D,
/// L the mesh's graph Laplacian. \throws InvalidInput for an empty schedule; SolverFailure; Cancelled
NonrigidResult registerNonrigid(const MatrixX3d& V, const MatrixX3i& T, const RegistrationSurface& target,
                                const NonrigidOptions& options = {}, Progress* progress = nullptr);

}  // namespace mien
