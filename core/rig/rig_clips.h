#pragma once
/// \file
/// Clips that show what an automatic rig does, after the seed's figures (Lin 2011 §4.3): jaw
/// open and chewing (Fig. 4.11-4.12), eyes closing (Fig. 4.13), and a head turn (Fig. 4.8 b). Keys at
/// 30 fps on the rig's joints, in the rig's own frame (up, front), so they play in any DCC tool.
///
/// - `Chew`: three cycles in 3 s, the jaw opening to 18 degrees about the side axis with a small
///   sideways grind (4 degrees about the up axis) at the bottom of each cycle.
/// - `Blink`: the facial bones over each upper eyelid (above the middle of the eye, within half the eye
///   distance of it; at least the one nearest the upper lid) move down by the gap between the lids,
///   fading with their distance from the upper lid, and back, in 1 s; needs the eyelid landmarks.
/// - `HeadTurn`: the head bone turns 30 degrees to each side and nods 10 degrees, in 3 s.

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
