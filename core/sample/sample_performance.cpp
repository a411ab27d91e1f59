#include "core/sample/sample_performance.h"

#include "core/base/errors.h"

#include <cmath>
#include <numbers>

namespace mien {

namespace {

// 0 before `start`, a raised-cosine rise over `rise` seconds, held, and back down by `end`.
double pulse(double t, double start, double rise, double end) {
  if (t <= start || t >= end) return 0.0;
  const double up = std::min(1.0, (t - start) / rise), down = std::min(1.0, (end - t) / rise);
  const double a = std::min(up, down);
  return 0.5 - 0.5 * std::cos(std::numbers::pi * a);
}

}  // namespace

Performance samplePerformance(double fps) {
  if (!(fps >= 1.0 && fps <= 240.0)) throw InvalidInput("sample performance: the rate must be 1 to 240 fps");
  Performance p;
  p.channels = {"browInnerUp", "eyeBlink_L", "eyeBlink_R", "jawOpen", "mouthSmile_L", "mouthSmile_R"};
  const double duration = 4.0;
  const int frames = static_cast<int>(std::round(duration * fps)) + 1;
  p.weights.resize(frames, static_cast<Eigen::Index>(p.channels.size()));
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    p.times.push_back(t);
    const double brow = 0.8 * pulse(t, 0.1, 0.35, 1.4);
    const double blink = pulse(t, 1.55, 0.08, 1.75) + pulse(t, 3.3, 0.08, 3.5);
    // Speech: four syllables of different openings between 0.6 s and 2.2 s.
    double jaw = 0.0;
    const double syllables[4][3] = {{0.6, 0.95, 0.55}, {0.98, 1.3, 0.35}, {1.35, 1.8, 0.7}, {1.85, 2.2, 0.4}};
    for (const auto& s : syllables) jaw += s[2] * pulse(t, s[0], 0.12, s[1]);
    const double smile = pulse(t, 2.1, 0.5, 4.2);
    p.weights.row(f) << brow, blink, 0.95 * blink, jaw, 0.9 * smile, 0.6 * smile;
  }
  return p;
}

}  // namespace mien
