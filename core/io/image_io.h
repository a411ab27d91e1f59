#pragma once
/// \file
/// Detail maps (core/detail/detail_map.h) as image files, written atomically.
///
/// By the file's extension:
/// - `.png`: a displacement map is 16-bit grey, 32768 at rest and ±32767 at ± `scale` world units
///   (scale = the map's peak, returned, so a shader multiplies (value − 0.5) × 2 × scale); a normal map
///   is 8-bit RGB, each component n × 0.5 + 0.5.
/// - `.exr` (OpenEXR, ZIP-compressed, 32-bit float): a displacement map is one channel Y in world
///   units; a normal map is R, G, B, encoded n × 0.5 + 0.5 as in the PNG.

#include "core/detail/detail_map.h"

#include <string>

namespace mien {

enum class DetailMapKind { Displacement, Normal };

/// \returns the PNG displacement's scale (world units at full white), else 1
/// \throws IoError for another extension, an unwritable path, or an encoder's failure (nothing is left behind)
double writeDetailMap(const std::string& path, const DetailMaps& maps, DetailMapKind kind);

}  // namespace mien
