#pragma once
/// \file
/// Detail region files: the regions of a mesh with their pattern layers (core/detail), as JSON.
/// Fields and an example: docs/formats.md ("Detail region files").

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
