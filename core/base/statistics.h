#pragma once
/// \file
/// Order statistics of a sample, for robust thresholds (trimmed fits, per-head limits).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace mien {

/// The value at rank q (0 the smallest, 1 the largest; nearest rank, no interpolation); 0 for no values.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

/// The upper median (the value at rank n / 2); 0 for no values.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t k = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace mien
