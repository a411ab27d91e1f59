#pragma once
/// \file
/// Clips that show what an automatic rig does: chewing, a blink and a head turn, keyed at 30 fps on
/// the rig's joints.
/// Seed: Lin 2011 §4.3 (Fig. 4.8 b, 4.11-4.13).
/// Method, choices and figures: docs/rig.md ("The clips").

#include "core/mesh/scene.h"
#include "core/rig/auto_rig.h"

#include <string>
#include <vector>

namespace mien {

enum class RigClip { Chew, Blink, HeadTurn };

/// \throws InvalidInput when the rig lacks what the clip moves (no jaw for Chew; no eyelid landmarks
///         or no bones over the eyelids for Blink)
[[nodiscard]] Animation rigClip(const AutoRigResult& rig, const std::vector<Landmark>& landmarks, RigClip clip);

}  // namespace mien
