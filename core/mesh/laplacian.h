#pragma once
/// \file
/// The cotangent Laplacian and the lumped mass of a triangle mesh (Pinkall & Polthier 1993; Meyer et
/// al. 2003), the operators behind surface editing and the bone-heat weights.
/// Definitions: docs/expressions.md ("Authoring expressions": the operators).

#include "core/base/types.h"

#include <Eigen/SparseCore>

namespace mien {

struct LaplacianOptions {
  /// Drop negative cotangents (angles over 90°), which keeps L an M-matrix: a solve with it obeys
  /// the maximum principle (heat weights stay in [0, 1]). Editing keeps them (it is more accurate).
  bool clampNegative = false;
  /// Each cotangent is clamped to this magnitude, so a sliver triangle cannot dominate its rows.
  double maxCotangent = 1e5;
};

/// \param V \#V by 3 positions \param F \#F by 3 triangles (indices in range)
/// \returns \#V by \#V symmetric stiffness with zero row sums
/// \throws InvalidInput for an index out of range or a non-finite position
[[nodiscard]] Eigen::SparseMatrix<double> cotanLaplacian(const MatrixX3d& V, const MatrixX3i& F,
                                                         const LaplacianOptions& options = {});

/// A third of the area of the triangles around each vertex (\#V). Vertices without area (isolated, or
/// only on degenerate triangles) get the mean over the others, so `M` is always invertible.
/// \throws InvalidInput as cotanLaplacian
[[nodiscard]] Eigen::VectorXd lumpedMass(const MatrixX3d& V, const MatrixX3i& F);

}  // namespace mien
