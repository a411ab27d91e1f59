#pragma once
/// \file
/// A summary of a scene for people and scripts: `mien-cli info` prints it, the GUI shows it.

#include "core/io/scene_io.h"
#include "core/mesh/cleanup.h"

#include <string>

namespace mien {

/// JSON summary. Keys: `file`, `format`, `meshes[].{name,vertices,faces,polygons,triangles,corners,
/// morphTargets[],skinned,weightSums{joint: sum},problems[]}`, `bones[]`, `animations[].{name,duration,channels}`,
/// `bounds.{min,max,diagonal}`, `problems[]` (every mesh's cleanup report, prefixed by mesh name),
/// `warnings[]` (what the reader could not keep).
std::string sceneInfoJson(const std::string& file, const ImportResult& imported, const CleanupOptions& cleanup = {});

/// The same as readable lines of text.
std::string sceneInfoText(const std::string& file, const ImportResult& imported, const CleanupOptions& cleanup = {});

}  // namespace mien
