#pragma once
/// \file
/// Landmark naming conventions: Mien's `mien-face-25` and the 68-point Multi-PIE / iBUG convention of
/// face trackers, with the `mien-face-25` names the rig places its bones by derived from a 68-point set.
/// Conventions and the points used: docs/rig.md ("Landmarks").

#include "core/mesh/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace mien {

/// The index n of a 68-point landmark name (`ict_36`, `ibug_36`, `36`), with its prefix ("" for none).
struct Point68 {
  std::string prefix;
  int index = -1;
};
std::optional<Point68> parsePoint68(const std::string& name);

/// The part of the face a landmark's name places it in, for Mien's names and the 68-point ones.
struct FaceRegion {
  /// "brow", "lid", "nose", "mouth" (its corners), "lip_upper", "lip_lower", "chin", "jawline", "ear";
  /// empty for a name of neither convention
  std::string region;
  int side = 0;  ///< +1 the subject's left (`_L`, 68-point 22-26, 42-47, ...), -1 the right, 0 the middle or unknown
};
[[nodiscard]] FaceRegion faceRegionOf(const std::string& landmarkName);

/// The name of a landmark's mirror partner on the other side of the face: the 68-point convention's
/// (`ict_36` <-> `ict_45`, the prefix kept) and the `_L` / `_R` suffix of Mien's names (and of any
/// name so spelt). Empty on the midline (`ict_30`, `nose_tip`) and for names of neither form.
[[nodiscard]] std::string mirrorLandmarkName(const std::string& landmarkName);

/// `marks` plus the `mien-face-25` landmarks derived from the 68-point ones, for the names `marks` does
/// not already have and whose source points are present. Unchanged when `marks` holds no 68-point set
/// (fewer than 34 of the 68 indices under one prefix, so a few numbered marks are not taken for one); a
/// derived landmark takes the vertex (or, for position landmarks, the position) of its source.
/// `positions` are the mesh's, used to resolve vertex landmarks when choosing between two points.
std::vector<Landmark> withFaceLandmarks(const std::vector<Landmark>& marks, const MatrixX3d& positions);

}  // namespace mien
