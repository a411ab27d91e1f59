#include "core/transfer/expression_clip.h"

#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

namespace mien {

namespace {
// The weights of a channel at time t, interpolated linearly between keys.
Eigen::RowVectorXd weightsAt(const MorphChannel& c, double t) {
  for (size_t k = 0; k + 1 < c.times.size(); ++k)
    if (t >= c.times[k] && t <= c.times[k + 1]) {
      const double u = (t - c.times[k]) / (c.times[k + 1] - c.times[k]);
      return (1.0 - u) * c.weights.row(static_cast<Eigen::Index>(k)) + u * c.weights.row(static_cast<Eigen::Index>(k + 1));
    }
  return c.weights.row(c.weights.rows() - 1);
}
}  // namespace

TEST(ExpressionClip, PlaysEachExpressionInTurnFromNeutralAndBack) {
  SampleHeadOptions o;
  o.rig = false;
  Scene s = makeSampleHead(o).scene;
  const int count = static_cast<int>(s.meshes[0].morphTargets.size());
  ASSERT_GE(count, 3);
  ClipOptions options;
  options.rise = 0.4;
  options.hold = 0.2;
  const Animation clip = expressionClip(s, 0, {2, 0}, options);
  ASSERT_EQ(clip.morphChannels.size(), 1u);
  const MorphChannel& c = clip.morphChannels[0];
  EXPECT_EQ(c.weights.cols(), count);
  EXPECT_NEAR(clip.duration(), 2 * (2 * 0.4 + 0.2), 1e-12);
  for (size_t k = 1; k < c.times.size(); ++k) EXPECT_GT(c.times[k], c.times[k - 1]);
  // Neutral at the start, between the two and at the end; each at full weight alone at its peak; half
  // way up, half weight (linear, as the seed interpolates).
  EXPECT_EQ(weightsAt(c, 0.0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(weightsAt(c, 1.0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(weightsAt(c, 2.0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(weightsAt(c, 0.4)(2), 1.0);
  EXPECT_DOUBLE_EQ(weightsAt(c, 0.5)(2), 1.0);
  EXPECT_DOUBLE_EQ(weightsAt(c, 0.4).sum(), 1.0);
  EXPECT_NEAR(weightsAt(c, 0.2)(2), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(weightsAt(c, 1.4)(0), 1.0);
  EXPECT_EQ(weightsAt(c, 1.4)(2), 0.0);
  // All of them by default; no hold means no extra keys.
  options.hold = 0.0;
  const Animation all = expressionClip(s, 0, {}, options);
  EXPECT_EQ(all.morphChannels[0].times.size(), static_cast<size_t>(1 + 2 * count));
  // In the scene, the clip is valid and survives a glTF round trip.
  setAnimation(s, clip);
  setAnimation(s, clip);  // same name: replaced, not added twice
  int named = 0;
  for (const auto& a : s.animations) named += a.name == "expressions";
  EXPECT_EQ(named, 1);
  EXPECT_NO_THROW(validateScene(s));
  test::TempDir dir;
  exportScene(s, dir.file("clip.glb"));
  const Scene back = importScene(dir.file("clip.glb")).scene;
  const Animation* read = nullptr;
  for (const auto& a : back.animations)
    if (a.name == "expressions") read = &a;
  ASSERT_NE(read, nullptr);
  ASSERT_EQ(read->morphChannels.size(), 1u);
  EXPECT_LT((read->morphChannels[0].weights - c.weights).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ExpressionClip, RefusesBadInput) {
  SampleHeadOptions o;
  o.rig = false;
  const Scene s = makeSampleHead(o).scene;
  EXPECT_THROW((void)expressionClip(s, 5), InvalidInput);
  EXPECT_THROW((void)expressionClip(s, 0, {99}), InvalidInput);
  ClipOptions bad;
  bad.rise = 0.0;
  EXPECT_THROW((void)expressionClip(s, 0, {}, bad), InvalidInput);
  bad.rise = 0.5;
  bad.hold = -1.0;
  EXPECT_THROW((void)expressionClip(s, 0, {}, bad), InvalidInput);
  o.expressions = false;
  EXPECT_THROW((void)expressionClip(makeSampleHead(o).scene, 0), InvalidInput);
}

}  // namespace mien
