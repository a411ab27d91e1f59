#pragma once
/// \file
/// Wall-clock seconds for the timings the stages report.

#include <chrono>

namespace mien {

/// Seconds from `start` to now, on the steady clock.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace mien
