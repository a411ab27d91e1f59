#pragma once
/// \file
/// Detail files: the regions of a mesh with their pattern layers (core/detail), as JSON.
///
/// ```
/// {"regions": [{
///    "name": "forehead",
///    "vertices": [12, 13, ...]                            (the region: its vertex indices, or
///    "centre": [x, y, z], "radius": r                      a ball, connected around its centre, or
///    "landmark": "nose_bridge", "offset": [dx, dy, dz], "radius": r   a ball at a landmark),
///    "damping": 0.35, "valid_percent": 100, "repeats": 1, "period": 0.1, "seed": 1,
///    "layer": {"rotation": 0, "offset": [0, 0], "size": [0, 0], "scale": 1, "up": [0, 1, 0], "centre": [x, y, z]},
///    "patterns": [{"pattern": "forehead" | "eye-corner" | "cheek" | "frown" | "dimple" | "eye-pouch" | "formula",
///                  "formula": "alpha * sin(beta * x) * t", "alpha": 1, "beta": 1, "gamma": 1, "extent": 3, "params": {"k": 2},
///                  "amplitude": 0.003, "t0": 0, "t1": 1, "enabled": true,
///                  "motion": "none" | "linear" | "radial", "direction": 90, "origin": [0, 0], "spread": 0.3}]
/// }]}
/// ```
/// A file may also hold one region object. Omitted fields take the defaults of core/detail (a
/// built-in pattern's α, β, γ its defaultParams). Saving writes every region by its vertices.

#include "core/detail/detail_layer.h"

#include <string>
#include <vector>

namespace mien {

/// \param mesh resolves balls to vertices \param landmarks resolves "landmark" (may be empty)
/// \throws IoError naming the file for a missing or malformed file, an unknown pattern or field
///         value, a formula that does not compile, or a region that selects nothing
[[nodiscard]] std::vector<DetailRegion> loadDetailRegions(const std::string& path, const MeshPart& mesh,
                                                          const std::vector<Landmark>& landmarks = {});
/// The same from text (`source` names it in errors).
[[nodiscard]] std::vector<DetailRegion> parseDetailRegions(const std::string& text, const std::string& source,
                                                           const MeshPart& mesh, const std::vector<Landmark>& landmarks = {});
/// Regions by their vertices alone (as `detailRegionsJson` writes them), each vertex below
/// `vertexCount`: what a project keeps, read without its mesh. \throws IoError naming `source`, as above,
/// and for a region given as a ball
[[nodiscard]] std::vector<DetailRegion> parseDetailRegions(const std::string& text, const std::string& source, int vertexCount);
/// JSON text of the regions (by vertices).
[[nodiscard]] std::string detailRegionsJson(const std::vector<DetailRegion>& regions);
/// Writes atomically. \throws IoError when the path is unwritable
void saveDetailRegions(const std::string& path, const std::vector<DetailRegion>& regions);

}  // namespace mien
