#pragma once
/// \file Landmark files: `{"schema": NAME, "landmarks": [{"name": N, "vertex": I} | {"name": N,
/// "position": [x, y, z]}]}`. Names pair landmarks across files; names outside a schema are allowed.

#include "core/mesh/scene.h"

#include <string>
#include <vector>

namespace mien {

struct LandmarkSet {
  std::string schema;  ///< e.g. "mien-face-25"; free text
  std::vector<Landmark> landmarks;
  friend bool operator==(const LandmarkSet&, const LandmarkSet&) = default;
};

/// \throws IoError when the file is missing or malformed (not JSON, wrong types, duplicate names,
///         negative vertex ids, non-finite positions)
LandmarkSet loadLandmarks(const std::string& path);
/// The same from text (`source` names it in errors).
LandmarkSet parseLandmarks(const std::string& text, const std::string& source);
/// Writes atomically. Landmarks with a vertex id are written by id, the others by position.
/// \throws IoError when the path is unwritable
void saveLandmarks(const std::string& path, const LandmarkSet& set);

}  // namespace mien
