#pragma once
/// \file
/// Landmark files: Mien's JSON, ICT-FaceKit's `vertex_indices.json`, MeshLab's picked points and CSV,
/// read and written.
/// Forms and names: docs/formats.md ("Landmark files").

#include "core/mesh/scene.h"

#include <string>
#include <utility>
#include <vector>

namespace mien {

struct LandmarkSet {
  LandmarkSet() = default;
  LandmarkSet(std::string schemaName, std::vector<Landmark> marks, std::vector<double> confidences = {})
      : schema(std::move(schemaName)), landmarks(std::move(marks)), confidence(std::move(confidences)) {}
  std::string schema;  ///< e.g. "mien-face-25"; free text
  std::vector<Landmark> landmarks;
  /// Per landmark, 0 to 1, for placed ones (automatic landmarks: core/transfer/auto_landmarks.h); empty
  /// when the file gives none, and a landmark without one is read as 1. Mien's JSON only.
  std::vector<double> confidence;
  friend bool operator==(const LandmarkSet&, const LandmarkSet&) = default;
};

enum class LandmarkFormat {
  Mien,        ///< Mien's JSON
  IctIndices,  ///< ICT-FaceKit's vertex_indices.json
  MeshLabPp,   ///< MeshLab's picked points
  Csv
};

/// The format a path names by its extension (`.pp`, `.csv`; anything else is JSON, Mien's). Reading
/// tells Mien's JSON from ICT's by their content.
[[nodiscard]] LandmarkFormat landmarkFormatOf(const std::string& path);

/// \throws IoError when the file is missing or malformed (not JSON, XML or CSV, wrong types, duplicate
///         names, negative vertex ids, non-finite positions, no landmark at all in a .pp or .csv)
LandmarkSet loadLandmarks(const std::string& path);
/// The same from text (`source` names it in errors; `format` as landmarkFormatOf says, JSON forms told apart).
LandmarkSet parseLandmarks(const std::string& text, const std::string& source, LandmarkFormat format = LandmarkFormat::Mien);
/// Writes atomically, in the format of the path's extension unless one is given. Landmarks with a
/// vertex id are written by id where the format can (Mien's JSON, CSV), the others by position; a
/// MeshLab file holds positions only (a landmark by vertex needs its position, as snapLandmarks fills
/// it); ICT's form holds exactly the 68 numbered points by vertex.
/// \throws IoError when the path is unwritable or the set does not fit the format
void saveLandmarks(const std::string& path, const LandmarkSet& set);
void saveLandmarks(const std::string& path, const LandmarkSet& set, LandmarkFormat format);

}  // namespace mien
