#pragma once
/// \file ICT-FaceKit's 68 Multi-PIE landmark vertices (its vertex_indices.json) under the names of the
/// mien-face-25 schema, for tests and benchmarks on ../shared/data/ict-facekit.

#include "core/io/atomic_file.h"
#include "core/mesh/scene.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace mien::test {

/// Multi-PIE 68 (0-based; 36-41 the subject's right eye, 42-47 the left) -> mien-face-25.
inline const std::map<std::string, int>& multiPieNames() {
  static const std::map<std::string, int> names{{"eye_outer_R", 36},
                                                {"eye_inner_R", 39},
                                                {"eyelid_upper_R", 37},
                                                {"eyelid_lower_R", 41},
                                                {"eye_inner_L", 42},
                                                {"eye_outer_L", 45},
                                                {"eyelid_upper_L", 44},
                                                {"eyelid_lower_L", 46},
                                                {"mouth_corner_R", 48},
                                                {"mouth_corner_L", 54},
                                                {"lip_upper", 51},
                                                {"lip_lower", 57},
                                                {"nose_tip", 30},
                                                {"nose_wing_R", 31},
                                                {"nose_wing_L", 35},
                                                {"nose_bridge", 27},
                                                {"chin", 8},
                                                {"brow_outer_R", 17},
                                                {"brow_inner_R", 21},
                                                {"brow_inner_L", 22},
                                                {"brow_outer_L", 26},
                                                {"jaw_angle_R", 3},
                                                {"jaw_angle_L", 13},
                                                {"earlobe_R", 0},
                                                {"earlobe_L", 16}};
  return names;
}

/// The landmarks of ICT's topology, read from `vertexIndicesJson` (ict-facekit/vertex_indices.json).
inline std::vector<Landmark> ictLandmarks(const std::string& vertexIndicesJson) {
  const auto j = nlohmann::json::parse(readFile(vertexIndicesJson));
  const std::vector<int> ids = j["idx_to_landmark_verts"].get<std::vector<int>>();
  std::vector<Landmark> out;
  for (const auto& [name, k] : multiPieNames()) out.push_back({name, ids.at(static_cast<size_t>(k)), Vec3::Zero()});
  return out;
}

}  // namespace mien::test
