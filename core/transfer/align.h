#pragma once
/// \file
/// Similarity alignment from landmark pairs (Lin 2011 §5.4: "resize the template ... then
/// superpose [it] on the target according to correspondence between features"): the rotation,
/// uniform scale and translation minimising the squared landmark distances (Umeyama 1991, Eigen's
/// `umeyama`).

#include "core/base/types.h"

#include <string>
#include <vector>

namespace mien {

/// x -> scale * rotation * x + translation.
struct Similarity {
  double scale = 1.0;
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
  [[nodiscard]] Vec3 apply(const Vec3& p) const { return scale * (rotation * p) + translation; }
  /// Every row of a \#N by 3 matrix.
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& P) const;
  /// Vectors (offsets, blend-shape deltas): scale and rotation only.
  [[nodiscard]] MatrixX3d applyToVectors(const MatrixX3d& D) const;
};

struct AlignOptions {
  bool allowScale = true;  ///< false: rigid (rotation and translation only)
  friend bool operator==(const AlignOptions&, const AlignOptions&) = default;
};

struct AlignResult {
  Similarity transform;           ///< maps the `from` points onto the `to` points
  double rms = 0.0;               ///< root mean square landmark residual after alignment (units of `to`)
  std::vector<double> residuals;  ///< per pair, after alignment
  /// The residual of the best alignment of the mirror image of `from` (x -> -x) onto `to`.
  double mirroredRms = 0.0;
  /// The two sets differ by a reflection: the mirrored residual is under half the residual, which is
  /// itself more than a millionth of the points' spread. One head is mirrored, or its left and right
  /// landmark names are swapped, which no rotation can mend.
  bool mirrored = false;
};

/// The alignment's residual past which a fit is not to be trusted: the landmarks disagree on the
/// face's shape by more than this share of the target's diagonal.
inline constexpr double kAlignmentWarnShare = 0.05;

/// Why a fit should not go on from this alignment, in a sentence (empty: nothing is wrong): the
/// landmark sets differ by a reflection (`mirrored`), or disagree by more than kAlignmentWarnShare of
/// the target's diagonal. \param targetDiagonal the target's bounding-box diagonal
[[nodiscard]] std::string alignmentProblem(const AlignResult& alignment, double targetDiagonal);

/// \param from \#N by 3 (template landmarks) \param to \#N by 3 (target landmarks), N >= 3
/// \throws InvalidInput for fewer than 3 pairs, different counts, non-finite values, or points that
///         do not span a plane (all coincident or collinear)
AlignResult alignSimilarity(const MatrixX3d& from, const MatrixX3d& to, const AlignOptions& options = {});

}  // namespace mien
