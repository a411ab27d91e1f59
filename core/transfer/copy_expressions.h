#pragma once
/// \file
/// Copying expressions onto the fitted template: the delta copy scaled by the local size ratio, or
/// deformation transfer (Sumner & Popović 2004); target_readout.h reads them onto the target's topology.
/// Seed: Lin 2011 §5.4 ("we proportionally apply the motion data to the newly generated mesh").
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 8).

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
