#pragma once
/// \file `mien-cli rig`: the automatic rig of a static head (core/rig), exported with its clips.

#include <string>

namespace mien::cli {

struct RigArgs {
  std::string in, out, landmarks, report;
  int bones = 32;
  std::string density;             ///< "eyes=2,mouth=2"
  std::string weights = "smooth";  ///< smooth | rigid
  std::string skinning = "lbs";    ///< lbs | dq
  std::string animation = "all";   ///< chew | blink | turn | all | none
  std::string up = "y";            ///< y | z, when the landmarks do not give the frame
  unsigned long long seed = 1;
  bool fitShapes = false;  ///< fit bone poses to the first mesh's blend shapes
  std::string info;        ///< not a CLI option: `demo` writes the rigged scene's summary here, for the checks of the FBX
};

int rig(const RigArgs& args);

}  // namespace mien::cli
