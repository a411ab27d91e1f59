#pragma once
/// \file
/// The seeded random number generator every randomised algorithm takes (docs/architecture.md, Contracts).

#include <cstdint>
#include <random>

namespace mien {

/// A reproducible generator: the same seed gives the same sequence on every platform
/// (std::mt19937_64 is fully specified; the distributions below are written out for that reason).
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : m_engine(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n must be positive.
  std::uint64_t index(std::uint64_t n) { return static_cast<std::uint64_t>(uniform() * static_cast<double>(n)) % n; }
  std::mt19937_64& engine() { return m_engine; }

 private:
  std::mt19937_64 m_engine;
};

}  // namespace mien
