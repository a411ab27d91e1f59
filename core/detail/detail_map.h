#pragma once
/// \file
/// Detail maps for engines: the regions' patterns at one moment baked into the mesh's UV space as a
/// displacement map and a tangent-space normal map (beyond the seed).
/// Method, choices and figures: docs/detail.md ("The method, step by step", step 8).

#include "core/detail/detail_layer.h"

#include <cstdint>
#include <vector>

namespace mien {

struct DetailMapOptions {
  int size = 1024;         ///< texels per side (16 to 8192)
  double time = 0.5;       ///< seconds into the clip
  double duration = 1.0;   ///< the clip's length (motion sweeps and pattern time run over it)
  double intensity = 1.0;  ///< 0..1
  int levels = 2;          ///< local subdivision of the regions (0: none)
  int padding = 8;         ///< texels filled beyond the UV islands' edges
  bool flipGreen = false;  ///< DirectX normal maps (Unreal)
  int udim = 1001;         ///< the UV tile baked: 1001 is u, v in [0, 1]; 1002 is u in [1, 2]; 1011 is v in [1, 2]
};

struct DetailMaps {
  int size = 0;
  std::vector<float> displacement;    ///< size² texels, row-major from the top row, world units along the normal
  std::vector<float> normal;          ///< size² × 3, tangent-space unit vectors (x, y, z) in [−1, 1]
  std::vector<std::uint8_t> covered;  ///< size² texels: 1 where a triangle of the mesh lies
  double peak = 0.0;                  ///< the largest |displacement|
  int patternTexels = 0;              ///< texels with a displacement other than 0
  int overlapTexels = 0;              ///< texels two triangles with different displacements cover (overlapping UVs)
};

/// \throws InvalidInput for a mesh without UVs, options out of range, or bad regions (as prepareDetail)
/// \throws Cancelled
[[nodiscard]] DetailMaps bakeDetailMaps(const MeshPart& mesh, const std::vector<DetailRegion>& regions,
                                        const DetailMapOptions& options = {}, Progress* progress = nullptr);

}  // namespace mien
