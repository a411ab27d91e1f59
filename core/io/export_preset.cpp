#include "core/io/export_preset.h"

#include "core/base/errors.h"

namespace mien {

namespace {

// Mien's scenes are in centimetres (docs/formats.md, "Conventions"); glTF is in metres.
constexpr double kCentimetresToMetres = 0.01;

std::vector<ExportPreset> makePresets() {
  std::vector<ExportPreset> presets;
  ExportOptions web;
  web.scale = kCentimetresToMetres;
  web.sourceVertexIds = false;
  web.quantize = true;
  web.morphNormals = true;
  web.maxInfluences = 4;
  web.engineNames = true;
  web.maxMorphTargets = 256;  // three.js keeps a mesh's targets in one texture array: WebGL 2 guarantees 256 layers
  presets.push_back({"web", "glb", "three.js, Babylon.js, model-viewer", web});

  ExportOptions unreal;
  unreal.triangulate = true;
  unreal.morphNormals = true;
  unreal.maxInfluences = 8;
  unreal.engineNames = true;
  presets.push_back({"unreal", "fbx", "Unreal Engine's FBX importer", unreal});

  ExportOptions unity = unreal;
  unity.maxInfluences = 4;
  presets.push_back({"unity", "fbx", "Unity's FBX importer", unity});

  ExportOptions godot;
  godot.scale = kCentimetresToMetres;
  // Godot before 4.1 reads a sparse accessor without a buffer view (glTF's way, and Mien's) from
  // buffer view 0 (godotengine/godot#76875): its shapes come out wrong, so they are written dense.
  godot.sparseMorphs = false;
  godot.sourceVertexIds = false;
  godot.morphNormals = true;
  godot.maxInfluences = 4;
  godot.engineNames = true;
  presets.push_back({"godot", "glb", "Godot's glTF importer", godot});

  ExportOptions blender;
  blender.scale = kCentimetresToMetres;
  blender.maxInfluences = 8;
  presets.push_back({"blender", "glb", "Blender's glTF importer", blender});
  return presets;
}

}  // namespace

const std::vector<ExportPreset>& exportPresets() {
  static const std::vector<ExportPreset> presets = makePresets();
  return presets;
}

std::string exportPresetNames() {
  std::string names;
  for (const ExportPreset& p : exportPresets()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

const ExportPreset& exportPreset(const std::string& name) {
  for (const ExportPreset& p : exportPresets())
    if (p.name == name) return p;
  throw InvalidInput("unknown export preset '" + name + "' (the presets: " + exportPresetNames() + ")");
}

ExportOptions presetOptionsFor(const std::string& preset, const std::string& path) {
  const ExportPreset& p = exportPreset(preset);
  if (fileExtension(path) != p.format)
    throw InvalidInput("the " + p.name + " preset writes ." + p.format + " files: name the output '" +
                       path.substr(0, path.size() - fileExtension(path).size() - (fileExtension(path).empty() ? 0 : 1)) + "." +
                       p.format + "'");
  return p.options;
}

}  // namespace mien
