#pragma once
/// \file The heads the benchmarks measure on: the built-in sample head, and the ICT-FaceKit neutral
/// (26,719 vertices) when ../shared/data is here, each with the vertex of one named landmark.

#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/ict_landmarks.h"

#include <filesystem>
#include <optional>
#include <string>

namespace mien::bench {

struct BenchHead {
  Scene scene;
  int landmark = -1;  ///< the vertex of the landmark asked for, or -1
};

/// \param which 0: the sample head at `sampleVertices`; 1: the ICT neutral (nothing when ../shared is not here)
inline std::optional<BenchHead> loadBenchHead(int which, const std::string& landmark, int sampleVertices = 6000) {
  if (which == 0) {
    SampleHeadOptions o;
    o.vertices = sampleVertices;
    const SampleHead s = makeSampleHead(o);
    BenchHead h{s.scene, -1};
    for (const Landmark& l : s.landmarks)
      if (l.name == landmark) h.landmark = l.vertex;
    return h;
  }
  const std::string dir = std::string(MIEN_SHARED_DATA) + "/ict-facekit";
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) return std::nullopt;
  BenchHead h{importScene(dir + "/generic_neutral_mesh.obj").scene, -1};
  for (const Landmark& l : test::ictLandmarks(dir + "/vertex_indices.json", h.scene.meshes.front().positions))
    if (l.name == landmark) h.landmark = l.vertex;
  return h;
}

}  // namespace mien::bench
