// Bone-heat weights: the supernodal and the simplicial factorisation agree, bones solved in blocks give
// the weights of any bone order, and a Cancel during the solves stops the work.
#include "core/rig/skin_weights.h"

#include "core/base/errors.h"
#include "core/sample/sample_head.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace mien {

namespace {

struct Surface {
  MatrixX3d V;
  MatrixX3i F;
};

Surface sampleSkin() {
  SampleHeadOptions o;
  o.rig = false;
  const SampleHead head = makeSampleHead(o);
  return {head.scene.meshes.front().positions, head.scene.meshes.front().faces.triangulate()};
}

// 20 bones (three blocks of solves): segments from a vertex a little way inside the head towards its
// centre, the last two sharing one joint.
std::vector<BoneSegment> someBones(const Surface& s) {
  const Vec3 centre = s.V.colwise().mean().transpose();
  std::mt19937 rng(7);
  std::uniform_int_distribution<Eigen::Index> pick(0, s.V.rows() - 1);
  std::vector<BoneSegment> bones;
  for (int b = 0; b < 20; ++b) {
    const Vec3 p = s.V.row(pick(rng)).transpose();
    bones.push_back({std::min(b, 18), p + 0.15 * (centre - p), p + 0.3 * (centre - p)});
  }
  return bones;
}

// #V by joints: every vertex's weight per joint.
Eigen::MatrixXd dense(const SkinWeights& w, Eigen::Index vertices, int joints) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(vertices, joints);
  for (Eigen::Index v = 0; v < vertices; ++v)
    for (int k = w.offsets[static_cast<size_t>(v)]; k < w.offsets[static_cast<size_t>(v) + 1]; ++k)
      d(v, w.joints[static_cast<size_t>(k)]) += w.weights[static_cast<size_t>(k)];
  return d;
}

void expectValid(const SkinWeights& w, Eigen::Index vertices) {
  const WeightStats s = weightStats(w, static_cast<int>(vertices));
  EXPECT_EQ(s.unweighted, 0);
  EXPECT_FALSE(s.negative);
  EXPECT_LE(s.maxInfluences, 4);
  EXPECT_NEAR(s.minSum, 1.0, 1e-5);
  EXPECT_NEAR(s.maxSum, 1.0, 1e-5);
}

}  // namespace

TEST(HeatWeights, BothFactorisationsAndAnyBoneOrderGiveTheSameWeights) {
  const Surface s = sampleSkin();
  const std::vector<BoneSegment> bones = someBones(s);
  HeatOptions supernodal, simplicial;
  simplicial.solver = HeatSolver::Simplicial;
  const SkinWeights a = heatWeights(s.V, s.F, bones, supernodal);
  const SkinWeights b = heatWeights(s.V, s.F, bones, simplicial);
  std::vector<BoneSegment> reversed(bones.rbegin(), bones.rend());
  const SkinWeights c = heatWeights(s.V, s.F, reversed, supernodal);
  expectValid(a, s.V.rows());
  expectValid(b, s.V.rows());
  expectValid(c, s.V.rows());
  const Eigen::MatrixXd da = dense(a, s.V.rows(), 19), db = dense(b, s.V.rows(), 19), dc = dense(c, s.V.rows(), 19);
  EXPECT_LT((da - db).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((da - dc).cwiseAbs().maxCoeff(), 1e-4);
  // Every joint leads somewhere, the merged one too: the weights are the bones', not one block's.
  std::vector<int> leads(19, 0);
  for (Eigen::Index v = 0; v < da.rows(); ++v) {
    Eigen::Index j = 0;
    da.row(v).maxCoeff(&j);
    ++leads[static_cast<size_t>(j)];
  }
  for (int j = 0; j < 19; ++j) EXPECT_GT(leads[static_cast<size_t>(j)], 0) << "joint " << j;
}

TEST(HeatWeights, ACancelDuringTheSolvesStops) {
  const Surface s = sampleSkin();
  // Cancelled once the solves have begun (the second half of the bar).
  struct Cancelling : Progress {
    void report(double fraction, const std::string& stage) override {
      Progress::report(fraction, stage);
      highest = std::max(highest, fraction);
      if (fraction > 0.5) cancel();
    }
    double highest = 0.0;
  } cancelling;
  EXPECT_THROW((void)heatWeights(s.V, s.F, someBones(s), {}, &cancelling), Cancelled);
  // It stopped at the first block after the cancel: the last of the three never began.
  EXPECT_GT(cancelling.highest, 0.5);
  EXPECT_LT(cancelling.highest, 0.5 + 0.5 * 16.0 / 20.0);
}

TEST(HeatWeights, RefusesBadInput) {
  const Surface s = sampleSkin();
  EXPECT_THROW((void)heatWeights(s.V, s.F, {}), InvalidInput);
  HeatOptions none;
  none.maxInfluences = 0;
  EXPECT_THROW((void)heatWeights(s.V, s.F, someBones(s), none), InvalidInput);
  MatrixX3i bad = s.F;
  bad(0, 1) = static_cast<int>(s.V.rows());
  EXPECT_THROW((void)heatWeights(s.V, bad, someBones(s)), InvalidInput);
}

}  // namespace mien
