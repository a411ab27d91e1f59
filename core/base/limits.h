#pragma once
/// \file
/// What a bake may make, counted from its inputs before the memory is taken, so a request past
/// a limit is refused at once with the count and the limit instead of exhausting the machine. The
/// table of every limit is docs/limits.md.

#include "core/base/errors.h"

#include <string>

namespace mien::limits {

/// Vertices a mesh may reach by local subdivision (the import limit's 20 million).
inline constexpr long long kSubdividedVertices = 20'000'000;
/// Vertex offsets one bake makes in all: frames times the vertices of each baked mesh (and of the
/// skin a bake follows through a clip). 50 million: 1.2 GB as Mien holds them, 600 MB in a file.
inline constexpr long long kBakedOffsets = 50'000'000;
/// Morph-weight keys the clip of one bake holds: frames times shapes, over every baked mesh. A bake
/// of one shape per frame grows with the square of the frames. 25 million: 200 MB.
inline constexpr long long kWeightKeys = 25'000'000;
/// Tears in one tear file or bake (each is its own mesh with a shape per frame).
inline constexpr int kTears = 1000;

/// \throws InvalidInput "STAGE: WHAT ... more than the limit of LIMIT" when `count` > `limit`
inline void check(const std::string& stage, const std::string& what, long long count, long long limit) {
  if (count > limit)
    throw InvalidInput(stage + ": " + what + " come to " + std::to_string(count) + ", more than the limit of " +
                       std::to_string(limit));
}

}  // namespace mien::limits
