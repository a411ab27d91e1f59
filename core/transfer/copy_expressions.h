#pragma once
/// \file Copying expressions onto the fitted target (Lin 2011 §5.4: "we proportionally apply the
/// motion data to the newly generated mesh").
///
/// `Delta`: each template vertex's offset, turned by the alignment's rotation and scaled by the
/// alignment's scale times the local size ratio around the vertex (mean one-ring edge length of the
/// fitted mesh over the aligned template's), so a smaller nose gets a smaller sneer. This is the
/// seed's "proportional" application, made local.
///
/// On the target's own topology (`TargetReadout`), each target vertex reads the fitted surface at its
/// closest point: the offsets of the fitted triangle's corners blended by barycentric weight. Target
/// regions the template does not cover (shoulders, the back of a bust) fade to no motion between
/// `coverNear` and `coverFar` of the target's diagonal.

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

/// Reads fitted-template offsets onto the target's own vertices. Built once per fit (a triangle index
/// of the fitted part and one closest point per target vertex), applied per expression.
class TargetReadout {
 public:
  /// \param coverNear, coverFar the fade of uncovered target regions, fractions of the target diagonal
  TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, double coverNear = 0.01,
                double coverFar = 0.04);
  /// #W by 3 target offsets from #V by 3 fitted-template offsets.
  [[nodiscard]] MatrixX3d apply(const MatrixX3d& fittedDeltas) const;
  /// Target vertices that get full motion (within coverNear of the fitted part).
  [[nodiscard]] int coveredVertices() const { return m_covered; }

 private:
  MatrixX3i m_triangles;               // fitted-part triangles (template vertex ids)
  std::vector<SurfacePoint> m_points;  // per target vertex, on m_triangles
  std::vector<double> m_weight;        // per target vertex, the cover fade
  int m_covered = 0;
};

}  // namespace mien
