#pragma once
/// \file
/// Detail maps (core/detail/detail_map.h) as PNG or OpenEXR image files, written atomically.
/// Encodings: docs/detail.md ("The method, step by step", step 8).

#include "core/detail/detail_map.h"

#include <string>

namespace mien {

enum class DetailMapKind { Displacement, Normal };

/// \returns the PNG displacement's scale (world units at full white), else 1
/// \throws IoError for another extension, an unwritable path, or an encoder's failure (nothing is left behind)
double writeDetailMap(const std::string& path, const DetailMaps& maps, DetailMapKind kind);

}  // namespace mien
