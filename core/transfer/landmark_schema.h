#pragma once
/// \file
/// Landmark schemas: the named feature points a face is marked with, their order (the order the
/// landmark dock asks for them) and their mirror partners. The built-in schema, `mien-face-25`, is
/// `resources/landmarks/mien-face-25.json`, compiled in: the feature points of Lin 2011 §5.4 (eye
/// corners, eyelids, mouth corners, lip extremes, nose tip, wings and bridge) plus brows, chin, jaw
/// angles and earlobes. Landmark files may also carry names outside any schema.

#include <string>
#include <vector>

namespace mien {

struct LandmarkSchemaEntry {
  std::string name;
  std::string mirror;  ///< the partner on the other side, empty on the midline
  std::string description;
};

struct LandmarkSchema {
  std::string name;
  std::string description;
  std::vector<LandmarkSchemaEntry> entries;
  /// Index of a landmark name, -1 when it is not in the schema.
  [[nodiscard]] int find(const std::string& landmark) const;
  /// The mirror partner of a name ("" on the midline or outside the schema).
  [[nodiscard]] std::string mirrorOf(const std::string& landmark) const;
};

/// Parses a schema from JSON text: `{"schema": NAME, "landmarks": [{"name", "mirror"?, "description"?}]}`.
/// \throws InvalidInput for malformed JSON, missing names, duplicates, or a mirror that is not a
///         name of the schema or does not point back
LandmarkSchema parseLandmarkSchema(const std::string& json);

/// The built-in `mien-face-25` schema.
const LandmarkSchema& builtinLandmarkSchema();

}  // namespace mien
