#pragma once
/// \file
/// `mien-cli animate`: drive a head's blend shapes with a captured performance (CSV of per-frame
/// weights, or Live Link Face) and write it as a morph-weight clip (core/anim/performance.h).

#include <string>
#include <vector>
#include "app/cli/commands.h"

namespace mien::cli {

struct AnimateArgs {
  std::string in, weights, out, report;
  PresetChoice preset;             ///< --preset: a client's export options (export_preset.h)
  double fps = 0.0;                ///< key rate; 0: one key per captured frame
  double smooth = 0.0;             ///< Gaussian sigma in seconds
  std::vector<std::string> gains;  ///< NAME=GAIN
  int mesh = -1;                   ///< -1: every mesh with shapes
  std::string clip = "performance";
  double frameRate = 30.0;     ///< of a `frame` column
  double timecodeRate = 60.0;  ///< of Live Link timecodes
};

int animate(const AnimateArgs& args);

}  // namespace mien::cli
