#pragma once
// What every rig test checks of skin weights: every vertex of every mesh weighted, none negative, at
// most 4 influences, summing to 1.
#include "core/rig/skin_weights.h"

#include <gtest/gtest.h>

namespace mien::test {

inline void expectValidWeights(const Scene& s) {
  for (const MeshPart& m : s.meshes) {
    const WeightStats w = weightStats(m.skin, m.vertexCount());
    EXPECT_EQ(w.unweighted, 0) << m.name;
    EXPECT_FALSE(w.negative) << m.name;
    EXPECT_LE(w.maxInfluences, 4) << m.name;
    EXPECT_NEAR(w.minSum, 1.0, 1e-5) << m.name;
    EXPECT_NEAR(w.maxSum, 1.0, 1e-5) << m.name;
  }
}

}  // namespace mien::test
