#pragma once
/// \file
/// Landmarks of the template and the target paired by name. A landmark given by vertex reads
/// that vertex; one given by position snaps to the closest point of its mesh's surface (and the
/// nearest corner becomes its vertex).

#include "core/base/types.h"
#include "core/mesh/scene.h"

#include <string>
#include <vector>

namespace mien {

struct LandmarkPair {
  std::string name;
  int templateVertex = -1;
  int targetVertex = -1;
  Vec3 templatePosition = Vec3::Zero();  ///< on the template surface
  Vec3 targetPosition = Vec3::Zero();    ///< on the target surface
};

struct PairedLandmarks {
  std::vector<LandmarkPair> pairs;          ///< in the template's landmark order
  std::vector<std::string> onlyInTemplate;  ///< names without a partner (diagnostics)
  std::vector<std::string> onlyInTarget;
  [[nodiscard]] MatrixX3d templatePositions() const;
  [[nodiscard]] MatrixX3d targetPositions() const;
};

/// Pairs landmarks by name.
/// \param templateV, templateF the template mesh (\#V by 3, \#F by 3 triangles); likewise the target
/// \throws InvalidInput for a vertex id out of range, a non-finite position, a name used twice in one
///         list, or a mesh without triangles
PairedLandmarks pairLandmarks(const std::vector<Landmark>& templateLandmarks, const MatrixX3d& templateV,
                              const MatrixX3i& templateF, const std::vector<Landmark>& targetLandmarks, const MatrixX3d& targetV,
                              const MatrixX3i& targetF);

/// Snaps landmarks given by position onto a surface (vertex = nearest corner of the closest point);
/// landmarks given by vertex keep it and take its position. \throws InvalidInput as pairLandmarks
std::vector<Landmark> snapLandmarks(const std::vector<Landmark>& landmarks, const MatrixX3d& V, const MatrixX3i& F);

}  // namespace mien
