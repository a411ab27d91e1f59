#pragma once
/// \file Copying expressions onto the fitted target (Lin 2011 §5.4: "we proportionally apply the
/// motion data to the newly generated mesh").
///
/// `Delta`: each template vertex's offset, turned by the alignment's rotation and scaled by the
/// alignment's scale times the local size ratio around the vertex (mean one-ring edge length of the
/// fitted mesh over the aligned template's), so a smaller nose gets a smaller sneer. This is the
/// seed's "proportional" application, made local.
///
/// `DeformationTransfer` (Sumner & Popović 2004, in the edge form of Botsch et al. 2006): each template
/// triangle's deformation gradient Q_t (neutral -> expression, with the usual fourth vertex along the
/// normal) is applied to the fitted triangle's edges, and the fitted vertices solve, in the least-squares
/// sense and weighted by area, for edges x_b - x_a = Q_t (f_b - f_a). The system depends only on the
/// fitted mesh and the region the expression moves: the sparsity pattern is analysed once (Eigen
/// SimplicialLDLT) and each expression is one factorisation and solve. Local rotations and scale come
/// out of the gradients, so no size ratio is needed. Vertices the expression leaves in place are held
/// (as Sumner & Popović fix the unmoved region) and the moving ones are pulled weakly toward the delta
/// copy, which fixes the free translation.
///
/// On the target's own topology (`TargetReadout`), each target vertex reads the fitted surface at its
/// closest point: the offsets of the fitted triangle's corners blended by barycentric weight. Where the
/// closest point faces the other way (across a closed mouth, the upper lip's underside is nearest the
/// lower lip's top), the vertex reads the nearest fitted triangle that faces its way instead, so the
/// lips do not swap motions. Target
/// regions the template does not cover (shoulders, the back of a bust) fade to no motion between
/// `coverNear` and `coverFar` of the target's diagonal.
///
/// Separate parts of the target's mesh (eyeballs, teeth joined into one OBJ with the skin): a connected
/// component other than the largest one, with fewer than half its vertices covered by the fitted
/// surface, is not skin. When a template part carried rigidly by the fit (see fit.h) lies at it (its
/// fitted centre within the component's radius plus 2 % of the diagonal), the component moves
/// rigidly with that part: per expression, the rotation and translation that best carry the part onto
/// its expression are applied to the component. Components with no such part read the skin as before
/// (and are counted).

#include "core/mesh/polygons.h"
#include "core/transfer/fit.h"

#include <memory>
#include <vector>

namespace mien {

struct CopyOptions {
  bool scaleLocally = true;  ///< the local size ratio; false: the alignment's scale only
  double minRatio = 0.25;    ///< clamp of the local ratio
  double maxRatio = 4.0;
};

/// The offsets (#V by 3) that give the fitted template an expression.
/// \param templateDeltas #V by 3 expression - neutral on the template, in its own frame
/// \throws InvalidInput for a size that does not match the fit
MatrixX3d copyExpressionDelta(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& templateDeltas,
                              const CopyOptions& options = {});

struct DeformationTransferOptions {
  double anchorWeight = 1e-3;  ///< pull of moving vertices toward the delta copy, relative to the mean edge weight
  double stillWeight = 10.0;   ///< hold of the vertices the expression leaves in place, same unit
};

/// Deformation transfer onto the fitted template: built once per fit, applied per expression.
class DeformationTransfer {
 public:
  /// 	hrows InvalidInput for a fit without triangles; SolverFailure when the system cannot be factorised
  DeformationTransfer(const FitResult& fit, const PolygonList& templateF, const DeformationTransferOptions& options = {});
  ~DeformationTransfer();
  DeformationTransfer(const DeformationTransfer&) = delete;
  DeformationTransfer& operator=(const DeformationTransfer&) = delete;
  /// The offsets (#V by 3) that give the fitted template the expression `templateDeltas` (#V by 3, template frame).
  /// 	hrows InvalidInput for a size mismatch or non-finite offsets; SolverFailure
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& templateDeltas) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Reads fitted-template offsets onto the target's own vertices. Built once per fit (a triangle index
/// of the fitted part and one closest point per target vertex), applied per expression.
class TargetReadout {
 public:
  /// \param targetF the target's polygons, for its normals (empty: no facing test)
  /// \param coverNear, coverFar the fade of uncovered target regions, fractions of the target diagonal
  /// \throws Cancelled
  TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF = {},
                double coverNear = 0.01, double coverFar = 0.04, Progress* progress = nullptr);
  /// #W by 3 target offsets from #V by 3 fitted-template offsets.
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& fittedDeltas) const;
  /// Target vertices that get full motion (within coverNear of the fitted part).
  [[nodiscard]] int coveredVertices() const { return m_covered; }
  /// Target vertices that read a facing triangle other than their closest one.
  [[nodiscard]] int redirectedVertices() const { return m_redirected; }
  /// Separate target parts that move rigidly with a template part, and those without one.
  [[nodiscard]] int rigidParts() const { return static_cast<int>(m_rigid.size()); }
  [[nodiscard]] int unmatchedParts() const { return m_unmatched; }

 private:
  void findRigidParts(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF,
                      double near, Progress* progress);
  struct RigidPart {
    std::vector<int> templateRows;  // the template part's vertices
    std::vector<int> targetRows;    // the target component's vertices
  };
  MatrixX3d m_fitted;   // the fitted template (for the rigid parts)
  MatrixX3d m_targetV;  // the target's vertices (for the rigid parts)
  std::vector<RigidPart> m_rigid;
  int m_unmatched = 0;
  MatrixX3i m_triangles;               // fitted-part triangles (template vertex ids)
  std::vector<SurfacePoint> m_points;  // per target vertex, on m_triangles
  std::vector<double> m_weight;        // per target vertex, the cover fade
  int m_covered = 0;
  int m_redirected = 0;
};

}  // namespace mien
