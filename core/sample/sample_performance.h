#pragma once
/// \file
/// A short built-in performance for the sample heads: four seconds at 30 fps of ARKit-named
/// weights for the sample's six expressions — a greeting with the brows up, two blinks, a few
/// syllables of speech (the jaw opening and closing), and a lopsided smile that settles. Smooth curves
/// (raised cosines), so the result plays as a capture would, without a capture file.

#include "core/anim/performance.h"

namespace mien {

/// \param fps frames per second (the default is the captures' 30)
/// \throws InvalidInput for a rate outside 1 .. 240
[[nodiscard]] Performance samplePerformance(double fps = 30.0);

}  // namespace mien
