#pragma once
/// \file
/// The mien-cli commands. Each returns the process exit code:
/// 0 ok, 2 usage, 3 bad input (missing, unreadable, empty or malformed file; invalid mesh), 4 internal.

#include "core/sample/sample_head.h"

#include <optional>
#include <string>

namespace mien::cli {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitBadInput = 3;
constexpr int kExitInternal = 4;

/// `--preset NAME` and `--morph-normals` / `--no-morph-normals` of the commands that write a scene.
struct PresetChoice {
  std::string name;                  ///< empty: the defaults
  std::optional<bool> morphNormals;  ///< over the preset's (or the default's) choice
};

struct SampleArgs {
  std::string out;
  SampleTessellation variant = SampleTessellation::Template;  ///< --variant template (quads) or target
  int vertices = 6000;
  std::string identity;   ///< NAME=FACTOR,... over the variant's own identity
  std::string landmarks;  ///< when set, the landmark JSON is written there too
  bool bare = false;      ///< the skin alone: no eyeballs, expressions or rig (as a scan would be)
  PresetChoice preset;    ///< --preset: a client's export options (export_preset.h)
};

int info(const std::string& file, bool json);
int convert(const std::string& in, const std::string& out, const PresetChoice& preset = {});
int sample(const SampleArgs& args);
int demo(const std::string& outDir, int vertices);

}  // namespace mien::cli
