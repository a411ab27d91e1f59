#pragma once
/// \file
/// The landmark displacement field: every vertex moves by an interpolation of the landmarks' motion
/// (Shepard, affine Shepard or thin-plate spline).
/// Seed: Lin 2011 §5.4 (the displacement field; the printed weight inverted, as the seed intends).
/// Method, choices and figures: docs/transfer.md ("The method, step by step", step 3).

#include "core/base/types.h"

namespace mien {

enum class FieldKernel { Shepard, ThinPlate, AffineShepard };

struct FieldOptions {
  FieldKernel kernel = FieldKernel::AffineShepard;
  double shepardPower = 1.0;    ///< p of the inverse-distance weights, > 0
  double regularization = 0.0;  ///< thin-plate smoothing λ (0 interpolates exactly), in units² of the input
  friend bool operator==(const FieldOptions&, const FieldOptions&) = default;
};

/// An interpolated displacement field, built once from the landmarks and evaluated anywhere.
class DisplacementField {
 public:
  /// \param centres \#N by 3 landmark positions (template) \param displacements \#N by 3 (target - template)
  /// \throws InvalidInput for no landmarks, different counts, non-finite values, a bad power, or
  ///         (thin-plate) fewer than 4 distinct landmarks or landmarks all in one plane. Landmarks on the
  ///         same point (two names snapped to one vertex of a coarse mesh) count as one, with their
  ///         mean displacement.
  DisplacementField(const MatrixX3d& centres, const MatrixX3d& displacements, const FieldOptions& options = {});
  [[nodiscard]] Vec3 operator()(const Vec3& p) const;
  /// Every row of a \#Q by 3 matrix, in parallel.
  [[nodiscard]] MatrixX3d evaluate(const MatrixX3d& points) const;

 private:
  MatrixX3d m_centres, m_displacements;
  FieldOptions m_options;
  Eigen::MatrixXd m_weights;  // thin-plate: (N + 4) by 3, kernel weights then the affine part
  Eigen::Matrix<double, 4, 3> m_affine = Eigen::Matrix<double, 4, 3>::Zero();  // affine Shepard: [A^T; t^T]
  MatrixX3d m_residuals;                                                       // affine Shepard: per landmark
  [[nodiscard]] Vec3 shepard(const Vec3& p, const MatrixX3d& values) const;
};

/// The displacement of every point (\#Q by 3). \throws InvalidInput as DisplacementField
MatrixX3d interpolateDisplacements(const MatrixX3d& centres, const MatrixX3d& displacements, const MatrixX3d& points,
                                   const FieldOptions& options = {});

}  // namespace mien
