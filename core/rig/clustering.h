#pragma once
/// \file
/// Grouping points: average-linkage agglomerative grouping with its whole merge history (exact, in
/// O(n log n) on one axis), and weighted k-means with Hamerly's bounds.
/// Seed: Lin 2011 §4.3.1 (average linkage, Table 4.1) and §4.3.2 (k-means).
/// Method, choices and figures: docs/rig.md ("Average linkage and k-means").

#include "core/base/progress.h"
#include "core/base/types.h"

#include <cstdint>
#include <vector>

namespace mien {

/// One merge of the dendrogram: groups `a` and `b` (SciPy labels) joined at `height`, `size` points.
struct Merge {
  int a = -1, b = -1;
  double height = 0.0;
  int size = 0;
};

struct Dendrogram {
  int points = 0;
  std::vector<Merge> merges;  ///< points - 1 merges, heights non-decreasing
  /// Group of every point when `groups` groups are left (the first points - groups merges done),
  /// numbered 0.. in the order of each group's first point.
  /// \throws InvalidInput unless 1 <= groups <= points
  [[nodiscard]] std::vector<int> cut(int groups) const;
};

/// \param distances n by n, symmetric, zero diagonal, finite and non-negative
/// \throws InvalidInput otherwise, or for no points
[[nodiscard]] Dendrogram averageLinkage(const Eigen::MatrixXd& distances, Progress* progress = nullptr);

struct LinkageOptions {
  int maxPoints = 30000;         ///< larger point sets are refused (memory grows with n²)
  bool singlePrecision = false;  ///< store the distances as floats: half the memory, not exact
};

/// \param points n by d (Euclidean distances between rows)
/// \throws InvalidInput for no points, non-finite values or more than `maxPoints`; Cancelled
[[nodiscard]] Dendrogram averageLinkagePoints(const Eigen::MatrixXd& points, const LinkageOptions& options = {},
                                              Progress* progress = nullptr);

/// \param values n values on one axis, any n
/// \throws InvalidInput for no values or non-finite ones
[[nodiscard]] Dendrogram averageLinkage1D(const std::vector<double>& values, Progress* progress = nullptr);

/// The average distance between two groups of points (rows of `points`), as the seed defines it.
[[nodiscard]] double averageGroupDistance(const Eigen::MatrixXd& points, const std::vector<int>& a, const std::vector<int>& b);

struct KMeansOptions {
  int restarts = 8;             ///< runs from different initial centres; the lowest error is kept
  int maxIterations = 300;      ///< per run; a run that reaches it is reported as not converged
  std::uint64_t seed = 1;       ///< for the restarts' initial centres
  std::vector<double> weights;  ///< per point, > 0 (empty: all 1)
  int densityNeighbours = 16;   ///< density of a point: inverse mean distance to this many neighbours
  /// Per point, the density the initial centres are chosen by, when already known (kmeansStartDensity
  /// of the same points and options: k-means of several k on one point set); empty: computed.
  std::vector<double> startDensity;
};

struct KMeansResult {
  Eigen::MatrixXd centres;            ///< k by d
  std::vector<int> labels;            ///< per point, 0..k-1
  double error = 0.0;                 ///< Σ w |v - centre|²
  int iterations = 0;                 ///< of the kept run
  bool converged = false;             ///< the kept run ended with no point changing group
  std::vector<double> errorHistory;   ///< the kept run's error after each iteration (non-increasing)
  int restart = 0;                    ///< which restart was kept
  long long distanceEvaluations = 0;  ///< point-centre distances computed by the kept run (Hamerly's saving)
};

/// \param points n by d \param k groups, 1 <= k <= n
/// \throws InvalidInput for a bad k, bad weights or non-finite points; Cancelled
[[nodiscard]] KMeansResult kmeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options = {},
                                  Progress* progress = nullptr);

/// The density of each point (times its weight) that the initial centres are chosen by.
/// \throws InvalidInput for bad weights
[[nodiscard]] std::vector<double> kmeansStartDensity(const Eigen::MatrixXd& points, const KMeansOptions& options = {});

/// The initial centres of restart `restart` (0: deterministic densest-and-farthest; others: drawn).
[[nodiscard]] Eigen::MatrixXd kmeansInitialCentres(const Eigen::MatrixXd& points, int k, const KMeansOptions& options = {},
                                                   int restart = 0);

/// Lloyd iterations (with Hamerly's bounds) from given centres, at most `maxIterations`.
/// \throws InvalidInput for centres of another dimension or no centres
[[nodiscard]] KMeansResult kmeansFrom(const Eigen::MatrixXd& points, const Eigen::MatrixXd& centres, int maxIterations,
                                      const std::vector<double>& weights = {}, Progress* progress = nullptr);

}  // namespace mien
