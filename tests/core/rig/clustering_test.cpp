#include "core/rig/clustering.h"

#include "core/base/errors.h"
#include "core/base/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace mien {

namespace {
Eigen::MatrixXd randomPoints(int n, int d, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd P(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) P(i, j) = rng.uniform(-1.0, 1.0);
  return P;
}

Eigen::MatrixXd distanceMatrix(const Eigen::MatrixXd& P) {
  Eigen::MatrixXd D(P.rows(), P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    for (Eigen::Index j = 0; j < P.rows(); ++j) D(i, j) = (P.row(i) - P.row(j)).norm();
  return D;
}

// The seed's procedure done literally: recompute every group distance, merge the closest pair.
std::vector<double> greedyHeights(const Eigen::MatrixXd& P, std::vector<std::vector<int>>* partitionAt3 = nullptr) {
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < P.rows(); ++i) groups.push_back({i});
  std::vector<double> heights;
  while (groups.size() > 1) {
    double best = std::numeric_limits<double>::infinity();
    size_t a = 0, b = 0;
    for (size_t i = 0; i < groups.size(); ++i)
      for (size_t j = i + 1; j < groups.size(); ++j) {
        const double d = averageGroupDistance(P, groups[i], groups[j]);
        if (d < best) {
          best = d;
          a = i;
          b = j;
        }
      }
    heights.push_back(best);
    groups[a].insert(groups[a].end(), groups[b].begin(), groups[b].end());
    groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(b));
    if (partitionAt3 && groups.size() == 3) *partitionAt3 = groups;
  }
  return heights;
}

// Same partition, whatever the group numbers.
bool samePartition(const std::vector<int>& x, const std::vector<int>& y) {
  if (x.size() != y.size()) return false;
  std::set<std::pair<int, int>> pairs;
  std::set<int> xs, ys;
  for (size_t i = 0; i < x.size(); ++i) {
    pairs.insert({x[i], y[i]});
    xs.insert(x[i]);
    ys.insert(y[i]);
  }
  return pairs.size() == xs.size() && pairs.size() == ys.size();
}

void expectMonotone(const Dendrogram& d) {
  ASSERT_EQ(static_cast<int>(d.merges.size()), d.points - 1);
  for (size_t i = 1; i < d.merges.size(); ++i) EXPECT_GE(d.merges[i].height, d.merges[i - 1].height);
  EXPECT_EQ(d.merges.back().size, d.points);
  for (size_t i = 0; i < d.merges.size(); ++i) {  // a merge only uses groups made before it
    EXPECT_LT(d.merges[i].a, d.points + static_cast<int>(i));
    EXPECT_LT(d.merges[i].b, d.points + static_cast<int>(i));
  }
}
}  // namespace

// Lin 2011 Table 4.1 and Fig. 4.5: five points, the distances as printed.
TEST(AverageLinkage, ReproducesTheSeedsTable41) {
  Eigen::MatrixXd D(5, 5);
  D << 0.00, 0.26, 0.22, 0.39, 0.34,  //
      0.26, 0.00, 0.15, 0.20, 0.14,   //
      0.22, 0.15, 0.00, 0.15, 0.28,   //
      0.39, 0.20, 0.15, 0.00, 0.29,   //
      0.34, 0.14, 0.28, 0.29, 0.00;
  const Dendrogram d = averageLinkage(D);
  expectMonotone(d);
  // P2 and P5 first (0.14), then P3 and P4 (0.15): three groups {1}, {2, 5}, {3, 4} (Fig. 4.5 b).
  EXPECT_EQ(d.merges[0].a, 1);
  EXPECT_EQ(d.merges[0].b, 4);
  EXPECT_DOUBLE_EQ(d.merges[0].height, 0.14);
  EXPECT_EQ(d.merges[1].a, 2);
  EXPECT_EQ(d.merges[1].b, 3);
  EXPECT_DOUBLE_EQ(d.merges[1].height, 0.15);
  EXPECT_EQ(d.cut(3), (std::vector<int>{0, 1, 2, 2, 1}));
  // The seed's three candidate distances: {3, 4}-{1} = (0.22 + 0.39) / 2 (printed 0.31),
  // {2, 5}-{1} = 0.30 and {3, 4}-{2, 5} = 0.23, the smallest, so those two merge (Fig. 4.5 c).
  auto groupDistance = [&](std::vector<int> a, std::vector<int> b) {
    double s = 0.0;
    for (int i : a)
      for (int j : b) s += D(i - 1, j - 1);
    return s / static_cast<double>(a.size() * b.size());
  };
  EXPECT_NEAR(groupDistance({3, 4}, {1}), 0.305, 1e-12);
  EXPECT_NEAR(groupDistance({2, 5}, {1}), 0.30, 1e-12);
  EXPECT_NEAR(groupDistance({3, 4}, {2, 5}), 0.23, 1e-12);
  EXPECT_EQ(d.merges[2].a, 5);  // the group made by merge 0 ...
  EXPECT_EQ(d.merges[2].b, 6);  // ... with the one made by merge 1
  EXPECT_NEAR(d.merges[2].height, 0.23, 1e-12);
  EXPECT_EQ(d.cut(2), (std::vector<int>{0, 1, 1, 1, 1}));  // two groups, the termination condition
  EXPECT_NEAR(d.merges[3].height, (0.26 + 0.22 + 0.39 + 0.34) / 4.0, 1e-12);
}

TEST(AverageLinkage, MatchesTheLiteralProcedureOnRandomPoints) {
  const Eigen::MatrixXd P = randomPoints(40, 3, 7);
  std::vector<std::vector<int>> three;
  const std::vector<double> greedy = greedyHeights(P, &three);
  const Dendrogram fromMatrix = averageLinkage(distanceMatrix(P));
  const Dendrogram fromPoints = averageLinkagePoints(P);
  expectMonotone(fromMatrix);
  expectMonotone(fromPoints);
  for (size_t i = 0; i < greedy.size(); ++i) {
    EXPECT_NEAR(fromMatrix.merges[i].height, greedy[i], 1e-12) << i;
    EXPECT_NEAR(fromPoints.merges[i].height, greedy[i], 1e-6 * greedy.back()) << i;
  }
  std::vector<int> reference(40);
  for (size_t g = 0; g < three.size(); ++g)
    for (int v : three[g]) reference[static_cast<size_t>(v)] = static_cast<int>(g);
  EXPECT_TRUE(samePartition(fromMatrix.cut(3), reference));
  EXPECT_TRUE(samePartition(fromPoints.cut(3), reference));
}

TEST(AverageLinkage, OneAxisGivesTheExactDendrogramOfTheGeneralMethod) {
  const Eigen::MatrixXd P = randomPoints(600, 1, 11);
  std::vector<double> values(600);
  for (int i = 0; i < 600; ++i) values[static_cast<size_t>(i)] = P(i, 0);
  const Dendrogram axis = averageLinkage1D(values);
  const Dendrogram general = averageLinkage(distanceMatrix(P));
  expectMonotone(axis);
  for (size_t i = 0; i < general.merges.size(); ++i) EXPECT_NEAR(axis.merges[i].height, general.merges[i].height, 1e-12) << i;
  for (int k : {2, 3, 5, 8}) EXPECT_TRUE(samePartition(axis.cut(k), general.cut(k))) << k;
  // Groups on one axis are intervals: the 3 groups do not interleave.
  const std::vector<int> g = axis.cut(3);
  std::vector<std::pair<double, int>> sorted;
  for (int i = 0; i < 600; ++i) sorted.push_back({values[static_cast<size_t>(i)], g[static_cast<size_t>(i)]});
  std::sort(sorted.begin(), sorted.end());
  int changes = 0;
  for (size_t i = 1; i < sorted.size(); ++i) changes += sorted[i].second != sorted[i - 1].second;
  EXPECT_EQ(changes, 2);
  // Equal values merge first, at height 0.
  const Dendrogram same = averageLinkage1D({2.0, 1.0, 2.0, 5.0});
  EXPECT_EQ(same.merges[0].height, 0.0);
  EXPECT_EQ(same.merges[0].a, 0);
  EXPECT_EQ(same.merges[0].b, 2);
  EXPECT_EQ(averageLinkage1D({3.0}).merges.size(), 0u);
  // Equal distances: the leftmost pair first (evenly spaced depths, as a grid-like mesh has).
  const Dendrogram even = averageLinkage1D({3.0, 0.0, 2.0, 1.0});
  ASSERT_EQ(even.merges.size(), 3u);
  EXPECT_EQ(std::make_pair(even.merges[0].a, even.merges[0].b), std::make_pair(1, 3));  // 0 and 1
  EXPECT_EQ(std::make_pair(even.merges[1].a, even.merges[1].b), std::make_pair(0, 2));  // 2 and 3
  EXPECT_EQ(even.merges[1].height, 1.0);
  EXPECT_EQ(even.merges[2].height, 2.0);
}

TEST(AverageLinkage, OneAxisScalesToAWholeHead) {
  Rng rng(3);
  std::vector<double> values(200000);
  for (double& v : values) v = rng.uniform(0.0, 30.0);
  const Dendrogram d = averageLinkage1D(values);
  expectMonotone(d);
  const std::vector<int> g = d.cut(3);
  EXPECT_EQ(*std::max_element(g.begin(), g.end()), 2);
}

TEST(AverageLinkage, RefusesBadInput) {
  EXPECT_THROW((void)averageLinkage(Eigen::MatrixXd(0, 0)), InvalidInput);
  EXPECT_THROW((void)averageLinkage(Eigen::MatrixXd::Zero(2, 3)), InvalidInput);
  Eigen::MatrixXd D = distanceMatrix(randomPoints(4, 2, 1));
  Eigen::MatrixXd asym = D;
  asym(0, 1) += 0.1;
  EXPECT_THROW((void)averageLinkage(asym), InvalidInput);
  Eigen::MatrixXd negative = D;
  negative(0, 1) = negative(1, 0) = -1.0;
  EXPECT_THROW((void)averageLinkage(negative), InvalidInput);
  Eigen::MatrixXd nan = D;
  nan(2, 3) = nan(3, 2) = std::nan("");
  EXPECT_THROW((void)averageLinkage(nan), InvalidInput);
  LinkageOptions small;
  small.maxPoints = 10;
  EXPECT_THROW((void)averageLinkagePoints(randomPoints(11, 3, 1), small), InvalidInput);
  EXPECT_THROW((void)averageLinkage1D({1.0, std::numeric_limits<double>::infinity()}), InvalidInput);
  EXPECT_THROW((void)averageLinkage1D({}), InvalidInput);
  const Dendrogram d = averageLinkage(D);
  EXPECT_THROW((void)d.cut(0), InvalidInput);
  EXPECT_THROW((void)d.cut(5), InvalidInput);
  EXPECT_EQ(d.cut(4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(d.cut(1), (std::vector<int>{0, 0, 0, 0}));
}

namespace {
// Three blobs of 200 points around (0,0,0), (10,0,0), (0,10,0).
Eigen::MatrixXd blobs(std::vector<int>* truth = nullptr) {
  Eigen::MatrixXd P = randomPoints(600, 3, 5);
  const Eigen::RowVector3d centre[3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  for (int i = 0; i < 600; ++i) {
    P.row(i) += centre[i / 200];
    if (truth) truth->push_back(i / 200);
  }
  return P;
}

// Plain Lloyd, for reference.
KMeansResult lloyd(const Eigen::MatrixXd& P, Eigen::MatrixXd C, int iterations) {
  KMeansResult r;
  r.labels.assign(static_cast<size_t>(P.rows()), 0);
  for (int it = 0; it <= iterations; ++it) {
    bool changed = false;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      Eigen::Index best = 0;
      (C.rowwise() - P.row(i)).rowwise().squaredNorm().minCoeff(&best);
      changed = changed || r.labels[static_cast<size_t>(i)] != static_cast<int>(best);
      r.labels[static_cast<size_t>(i)] = static_cast<int>(best);
    }
    if (it > 0 && !changed) break;
    if (it == iterations) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(C.rows(), 3);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(C.rows());
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      sums.row(r.labels[static_cast<size_t>(i)]) += P.row(i);
      count(r.labels[static_cast<size_t>(i)]) += 1;
    }
    for (Eigen::Index c = 0; c < C.rows(); ++c)
      if (count(c) > 0) C.row(c) = sums.row(c) / count(c);
  }
  r.centres = C;
  for (Eigen::Index i = 0; i < P.rows(); ++i) r.error += (P.row(i) - C.row(r.labels[static_cast<size_t>(i)])).squaredNorm();
  return r;
}
}  // namespace

TEST(KMeans, FindsSeparatedGroupsNeverRaisesTheErrorAndIsReproducible) {
  std::vector<int> truth;
  const Eigen::MatrixXd P = blobs(&truth);
  const KMeansResult r = kmeans(P, 3);
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(samePartition(r.labels, truth));
  for (size_t i = 1; i < r.errorHistory.size(); ++i) EXPECT_LE(r.errorHistory[i], r.errorHistory[i - 1] * (1 + 1e-12));
  // Initial centres are well separated: one in each blob.
  const Eigen::MatrixXd start = kmeansInitialCentres(P, 3);
  std::set<int> blobsHit;
  for (int c = 0; c < 3; ++c) blobsHit.insert(start(c, 0) > 5 ? 1 : start(c, 1) > 5 ? 2 : 0);
  EXPECT_EQ(blobsHit.size(), 3u);
  const KMeansResult again = kmeans(P, 3);
  EXPECT_EQ(again.labels, r.labels);
  EXPECT_EQ(again.error, r.error);
  // More groups than blobs: the kept restart has the lowest error of all restarts.
  KMeansOptions o;
  o.restarts = 5;
  const KMeansResult many = kmeans(P, 7, o);
  for (int run = 0; run < 5; ++run)
    EXPECT_LE(many.error, kmeansFrom(P, kmeansInitialCentres(P, 7, o, run), o.maxIterations).error * (1 + 1e-12)) << run;
}

TEST(KMeans, HamerlysBoundsGiveLloydsResultWithFewerDistances) {
  const Eigen::MatrixXd P = randomPoints(3000, 3, 9);
  const Eigen::MatrixXd C = kmeansInitialCentres(P, 20);
  const KMeansResult fast = kmeansFrom(P, C, 100);
  const KMeansResult plain = lloyd(P, C, 100);
  EXPECT_EQ(fast.labels, plain.labels);
  EXPECT_NEAR(fast.error, plain.error, 1e-9 * plain.error);
  EXPECT_LT(fast.distanceEvaluations, static_cast<long long>(fast.iterations + 1) * 3000 * 20 / 2);
}

TEST(KMeans, WeightsDrawMoreCentresAndBadInputIsRefused) {
  Eigen::MatrixXd P = randomPoints(400, 3, 2);
  for (int i = 200; i < 400; ++i) P(i, 0) += 10.0;
  KMeansOptions o;
  o.restarts = 10;
  const KMeansResult even = kmeans(P, 6, o);
  o.weights.assign(400, 1.0);
  for (int i = 0; i < 200; ++i) o.weights[static_cast<size_t>(i)] = 8.0;
  const KMeansResult weighted = kmeans(P, 6, o);
  auto centresLeft = [](const KMeansResult& r) {
    int n = 0;
    for (Eigen::Index c = 0; c < r.centres.rows(); ++c) n += r.centres(c, 0) < 5.0;
    return n;
  };
  EXPECT_EQ(centresLeft(even), 3);
  EXPECT_GE(centresLeft(weighted), 4);
  EXPECT_THROW((void)kmeans(P, 0), InvalidInput);
  EXPECT_THROW((void)kmeans(P, 401), InvalidInput);
  KMeansOptions bad;
  bad.weights.assign(400, 1.0);
  bad.weights[3] = 0.0;
  EXPECT_THROW((void)kmeans(P, 3, bad), InvalidInput);
  bad.weights.assign(10, 1.0);
  EXPECT_THROW((void)kmeans(P, 3, bad), InvalidInput);
  Eigen::MatrixXd nan = P;
  nan(5, 1) = std::nan("");
  EXPECT_THROW((void)kmeans(nan, 3), InvalidInput);
  // Every point its own group.
  const KMeansResult all = kmeans(P.topRows(10), 10);
  EXPECT_NEAR(all.error, 0.0, 1e-20);
}

}  // namespace mien
