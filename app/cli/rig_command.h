#pragma once
/// \file
/// `mien-cli rig`: the rig stage (core/rig/rig_stage.h) on a head file, exported with its
/// clips and a report (docs/cli.md, "rig").

#include "app/cli/commands.h"
#include "core/rig/auto_rig.h"

#include <CLI/CLI.hpp>

#include <string>

namespace mien::cli {

/// Which clips `rig` adds: `All` leaves out, with a note, those the rig cannot play.
enum class RigAnimation { All, None, Chew, Blink, Turn };

struct RigArgs {
  std::string in, out, landmarks, report;
  /// With `--landmarks auto`: the template and its landmarks they are placed from.
  std::string templatePath, templateLandmarks;
  int bones = 32;
  std::string density;  ///< "eyes=2,mouth=2"
  WeightMode weights = WeightMode::Smooth;
  bool dualQuaternion = false;  ///< --skinning dq (FBX asks for dual-quaternion skinning)
  PresetChoice preset;          ///< --preset: a client's export options (export_preset.h)
  bool denseMorphs = false;     ///< glTF: every morph target dense (ExportOptions::sparseMorphs off)
  RigAnimation animation = RigAnimation::All;
  UpAxis up = UpAxis::Y;  ///< when the landmarks do not give the frame
  unsigned long long seed = 1;
  bool fitShapes = false;  ///< fit bone poses to the first mesh's blend shapes
  std::string info;        ///< not a CLI option: `demo` writes the rigged scene's summary here, for the checks of the FBX
};

/// The words of `--weights` (also a job file's rig "weights").
const std::vector<std::pair<std::string, WeightMode>>& weightModeChoices();

/// Adds the `rig` subcommand, its options filling `args`.
CLI::App* addRigCommand(CLI::App& app, RigArgs& args);
int rig(const RigArgs& args);

}  // namespace mien::cli
