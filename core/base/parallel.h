#pragma once
/// \file
/// A parallel loop that a busy core does not hold up: the caller works through the chunks itself,
/// and helper threads (a pool, one per further core) take chunks only once they are running. When
/// another process holds a core, its helper arrives late or not at all and the caller does the rest;
/// it waits only for a chunk a helper has already begun (at worst one chunk's time, more if the
/// helper is pre-empted inside it). OpenMP's static loops instead wait at their end for every thread,
/// the one on the busy core too.
/// docs/performance.md ("Parallel loops on a busy machine") has the measurements.

#include <functional>

namespace mien {

/// Runs `body(begin, end)` over [0, n) in chunks of at most `grain` indices, on the calling thread and
/// the pool's idle helpers. Chunks may run in any order and at the same time; `body` must be safe for
/// that. Loops of a single chunk, and loops started inside another one's body, run on the calling
/// thread alone. The first exception thrown by `body` is rethrown here once the chunks under way have
/// finished (no new chunk starts after it).
void parallelFor(int n, int grain, const std::function<void(int begin, int end)>& body);

/// The threads parallelFor may use: the calling one and the helpers (the machine's cores, at least 1;
/// MIEN_THREADS=N in the environment at start-up sets it, 1 turning the helpers off).
[[nodiscard]] int parallelThreads();

}  // namespace mien
