#pragma once
/// \file
/// A check of a transfer onto the target's own topology without ground truth: the target's result read
/// back onto the fitted template, per region, with the eyes' and lips' contact figures.
/// Method, choices and figures: docs/transfer.md ("The self-check").

#include "core/mesh/polygons.h"
#include "core/transfer/fit.h"
#include "core/transfer/target_readout.h"

#include <memory>
#include <string>
#include <vector>

namespace mien {

class TriangleIndex;

enum SelfCheckRegion { kRegionEyes = 0, kRegionMouth = 1, kRegionRest = 2, kRegionCount = 3 };
[[nodiscard]] const char* selfCheckRegionName(int region);

struct SelfCheckFigures {
  double meanPercent[kRegionCount] = {0, 0, 0};  ///< mean read-back difference, % of the diagonal
  double maxPercent[kRegionCount] = {0, 0, 0};   ///< largest
  std::vector<int> worst;                        ///< fitted template vertices, largest difference first
  std::vector<double> perVertex;  ///< \#V: difference of each fitted vertex, % of the diagonal (0 outside the fitted part)
  double eyeOpeningL = -1, eyeOpeningR = -1;                  ///< target, % of its neutral opening (-1: no such opening)
  double templateEyeOpeningL = -1, templateEyeOpeningR = -1;  ///< the fitted template's own
  double lipGap = -1, templateLipGap = -1;                    ///< the lips' gap, target's units (-1: no mouth)
  int lipCrossings = 0;  ///< target upper-lip margin points that passed below the lower lip (openingCrossings)
};

class SelfCheck {
 public:
  /// \param readout the read-out the target's offsets came from (its openings are used)
  SelfCheck(const FitResult& fit, const MatrixX3d& targetV, const PolygonList& targetF, const TargetReadout& readout);
  ~SelfCheck();
  SelfCheck(const SelfCheck&) = delete;
  SelfCheck& operator=(const SelfCheck&) = delete;
  /// \param fittedOffsets \#V by 3, the fitted template's result; targetOffsets \#W by 3, the target's
  /// \param worstCount how many worst vertices to list
  /// \throws InvalidInput for sizes that do not match
  [[nodiscard]] SelfCheckFigures operator()(const MatrixX3d& fittedOffsets, const MatrixX3d& targetOffsets,
                                            int worstCount = 10) const;

 private:
  const FitResult& m_fit;
  const MatrixX3d& m_targetV;
  const TargetReadout& m_readout;
  MatrixX3i m_targetT;
  std::vector<int> m_rows;             // the fitted vertices checked
  std::vector<SurfacePoint> m_points;  // their closest points on the target
  std::vector<int> m_region;           // per checked vertex
  Vec3 m_up = Vec3::UnitY();
};

}  // namespace mien
