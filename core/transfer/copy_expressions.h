#pragma once
/// \file
/// Copying expressions onto the fitted target (Lin 2011 §5.4: "we proportionally apply the
/// motion data to the newly generated mesh").
///
/// `Delta`: each template vertex's offset, turned by the alignment's rotation and scaled by the
/// alignment's scale times the local size ratio around the vertex (mean one-ring edge length of the
/// fitted mesh over the aligned template's, the median of it over the vertex and its neighbours,
/// clamped to [minRatio, maxRatio]), so a smaller nose gets a smaller sneer. This is the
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
/// Reading the offsets onto the target's own topology is target_readout.h.

#include "core/mesh/polygons.h"
#include "core/transfer/fit.h"

#include <memory>
#include <vector>

namespace mien {

struct CopyOptions {
  bool scaleLocally = true;  ///< the local size ratio; false: the alignment's scale only
  double minRatio = 0.5;     ///< clamp of the local ratio
  double maxRatio = 2.0;
};

/// The offsets (\#V by 3) that give the fitted template an expression.
/// \param templateDeltas \#V by 3 expression - neutral on the template, in its own frame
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
  /// \throws InvalidInput for a fit without triangles; SolverFailure when the system cannot be factorised
  DeformationTransfer(const FitResult& fit, const PolygonList& templateF, const DeformationTransferOptions& options = {});
  ~DeformationTransfer();
  DeformationTransfer(const DeformationTransfer&) = delete;
  DeformationTransfer& operator=(const DeformationTransfer&) = delete;
  /// The offsets (\#V by 3) that give the fitted template the expression `templateDeltas` (\#V by 3, template frame).
  /// \throws InvalidInput for a size mismatch or non-finite offsets; SolverFailure
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& templateDeltas) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace mien
