/// \file
/// Export presets: what an engine, a web viewer or a DCC tool expects of a file. Docs:
/// docs/formats.md, "Presets".
#pragma once

#include "core/io/scene_io.h"

#include <string>
#include <vector>

namespace mien {

/// One client's settings for a written file.
struct ExportPreset {
  std::string name;       ///< "web", "unreal", "unity", "godot", "blender"
  std::string format;     ///< the extension it writes: "glb" or "fbx"
  std::string client;     ///< who reads it, for help texts ("three.js, Babylon.js, model-viewer")
  ExportOptions options;  ///< units, axes, normals, influences, names, sparse and quantized data, limits
};

/// Every preset, in the order help texts and the Export dialog list them.
const std::vector<ExportPreset>& exportPresets();

/// "web, unreal, unity, godot, blender".
std::string exportPresetNames();

/// The preset called `name`.
/// \throws InvalidInput naming the presets there are, for any other name
const ExportPreset& exportPreset(const std::string& name);

/// The preset's options for writing `path`.
/// \throws InvalidInput when the path's extension is not the preset's format (the message says the
///         extension to use)
ExportOptions presetOptionsFor(const std::string& preset, const std::string& path);

}  // namespace mien
