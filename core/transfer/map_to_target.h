#pragma once
/// \file
/// Mapping the deformed template onto the target (Lin 2011 §5.4). The seed maps every template
/// vertex to its nearest target vertex (W_i = V_j, j = argmin |V_i - V_j|), which needs a subdivided
/// target to be accurate and collapses neighbours onto one vertex on a coarse one. The default here
/// is the closest point of the target surface, which needs no subdivision.

#include "core/base/progress.h"
#include "core/base/types.h"

#include <vector>

namespace mien {

enum class MapMethod {
  NearestVertex,  ///< the seed's method (FLANN k-d tree)
  ClosestPoint,   ///< closest point on the target triangles (BVH)
};

struct MapOptions {
  MapMethod method = MapMethod::ClosestPoint;
  friend bool operator==(const MapOptions&, const MapOptions&) = default;
};

struct MapResult {
  MatrixX3d positions;               ///< \#V by 3, on the target
  std::vector<SurfacePoint> points;  ///< \#V: where each lies on the target's triangles
  std::vector<int> nearestVertex;    ///< \#V: the target vertex (NearestVertex), else -1
  double meanDistance = 0.0;         ///< mean distance moved onto the target
  double maxDistance = 0.0;
};

/// \param points \#V by 3 (the deformed template) \param targetV \#W by 3 \param targetF \#T by 3 triangles
/// \throws InvalidInput for an empty target or non-finite input; Cancelled
MapResult mapToTarget(const MatrixX3d& points, const MatrixX3d& targetV, const MatrixX3i& targetF, const MapOptions& options = {},
                      Progress* progress = nullptr);

class TriangleIndex;
/// The same with the target's surface index built already (`surface` indexes targetV, targetF).
MapResult mapToTarget(const MatrixX3d& points, const MatrixX3d& targetV, const MatrixX3i& targetF, const TriangleIndex& surface,
                      const MapOptions& options, Progress* progress);

}  // namespace mien
