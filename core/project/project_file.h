#pragma once
/// \file
/// Project files (`.mien`): JSON, versioned, saved atomically, meshes referenced or embedded.
/// Fields and versions: docs/formats.md ("Project files (`.mien`)").

#include "core/base/progress.h"
#include "core/project/project.h"

#include <string>

namespace mien {

/// The newest project format version this build reads and writes.
/// 2: detail regions, tears and the rig's head as members of their own (1 kept them as JSON text
/// among the options; read still).
constexpr int kProjectFormatVersion = 2;

/// Writes the project (embedded meshes as GLB inside the file).
/// \throws IoError when the path is unwritable; InvalidInput for an embedded mesh with no scene
void saveProject(const std::string& path, const Project& project, Progress* progress = nullptr);

/// Reads a project and the meshes it references or embeds.
/// \throws IoError for a missing or damaged file, a newer format version (naming both versions), or a
///         referenced mesh that cannot be read (naming it); Cancelled
Project loadProject(const std::string& path, Progress* progress = nullptr);

}  // namespace mien
