#pragma once
/// \file ICT-FaceKit's 68 Multi-PIE landmark vertices (its vertex_indices.json) under the names of the
/// mien-face-25 schema, for tests and benchmarks on ../shared/data/ict-facekit.

#include "core/io/atomic_file.h"
#include "core/mesh/landmark_names.h"
#include "core/mesh/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mien::test {

/// The mien-face-25 landmarks of ICT's topology, derived (core/mesh/landmark_names.h) from its 68
/// Multi-PIE vertices in `vertexIndicesJson` (ict-facekit/vertex_indices.json); `positions` (the head's)
/// choose between the two points of each eyelid, the other names do without.
inline std::vector<Landmark> ictLandmarks(const std::string& vertexIndicesJson, const MatrixX3d& positions = MatrixX3d()) {
  const auto j = nlohmann::json::parse(readFile(vertexIndicesJson));
  const std::vector<int> ids = j["idx_to_landmark_verts"].get<std::vector<int>>();
  std::vector<Landmark> marks;
  for (size_t k = 0; k < ids.size(); ++k) marks.push_back({"ict_" + std::to_string(k), ids[k], Vec3::Zero()});
  std::vector<Landmark> out;
  for (Landmark& l : withFaceLandmarks(marks, positions))
    if (!parsePoint68(l.name)) out.push_back(std::move(l));
  return out;
}

}  // namespace mien::test
