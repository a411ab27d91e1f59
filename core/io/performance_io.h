#pragma once
/// \file
/// Captured performances as CSV, in the two layouts face-capture tools write (per-frame weights with a
/// time column, and Epic's Live Link Face).
/// Layouts and name matching: docs/expressions.md ("Driving the shapes with a captured performance").

#include "core/anim/performance.h"

#include <string>

namespace mien {

struct PerformanceReadOptions {
  double frameRate = 30.0;     ///< frames per second of a `frame` column
  double timecodeRate = 60.0;  ///< frames per second of Live Link timecodes (the app records at 60)
};

struct PerformanceFile {
  Performance take;
  std::string layout;   ///< "weights" or "live-link"
  int droppedRows = 0;  ///< rows that repeated the previous time
};

/// Limits: 64 MiB of text, 4096 channels.
/// \throws IoError naming the source and line for an empty or malformed file: no header, no time
///         column, a duplicate or empty channel name, a row with the wrong number of fields, a value
///         that is not a finite number, a bad timecode, times that go back
[[nodiscard]] PerformanceFile parsePerformance(const std::string& text, const std::string& source,
                                               const PerformanceReadOptions& options = {});
[[nodiscard]] PerformanceFile loadPerformance(const std::string& path, const PerformanceReadOptions& options = {});

/// CSV text of a take in the first layout (`time_s,<channels>`), which parsePerformance reads back.
[[nodiscard]] std::string performanceCsv(const Performance& take);

}  // namespace mien
