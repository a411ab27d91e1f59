#pragma once
/// \file
/// Grouping vertices (Lin 2011 §4.3): average-linkage agglomerative grouping with its whole merge
/// history, and k-means.
///
/// Average linkage (§4.3.1): the distance of two groups is the mean distance over all pairs of their
/// members, d_avg(Ci, Cj) = 1/(ni nj) Σ Σ |v - v'|. Starting from single points, the two closest groups
/// merge until one is left; the merges (a dendrogram, heights non-decreasing) are returned, so the group
/// count is chosen afterwards ("go back to see the operation of each merge to choose the group
/// number"). Three entry points, all exact:
///  - a distance matrix (the seed's Table 4.1): nearest-neighbour chain over a copy, O(n²) time and memory;
///  - points in any dimension: the same over the pair distances, O(n²) time and n²/2 doubles of memory
///    (1.6 GB at 20,000 points, as fastcluster), or n²/2 floats with `singlePrecision` (half of it;
///    heights then agree to about 1e-5 relative, but near-ties may merge in another order and change
///    the upper tree). Refused above `maxPoints` (30,000 by default); group larger sets along one axis
///    or with k-means;
///  - values on one axis (the seed groups the head along its depth): there, groups are always intervals
///    of the sorted values and the average distance of two disjoint intervals is the difference of their
///    means, so only neighbouring intervals can be closest (d(A, C) = d(A, B) + d(B, C) for A < B < C)
///    and an indexed heap over neighbouring pairs gives the exact dendrogram in O(n log n).
/// Ties merge the pair found first (lowest positions); merges are listed in height order with SciPy's
/// labelling (points are 0..n-1, the group made by merge i is n + i), so results compare one to one
/// with SciPy and fastcluster.
///
/// k-means (§4.3.2): initial centres from dense regions and well separated (the first is the densest
/// point, each next one maximises density × squared distance to the chosen centres; restarts after the
/// first draw in proportion to it, as k-means++ does), then Lloyd iterations until no point changes
/// group, with Hamerly's bounds so most points skip most distance computations (the same result as
/// plain Lloyd). Several restarts; the lowest squared error E = Σ w |v - μ|² wins. Optional per-point
/// weights (denser bones where the weight is higher). Deterministic for a seed.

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

/// The initial centres of restart `restart` (0: deterministic densest-and-farthest; others: drawn).
[[nodiscard]] Eigen::MatrixXd kmeansInitialCentres(const Eigen::MatrixXd& points, int k, const KMeansOptions& options = {},
                                                   int restart = 0);

/// Lloyd iterations (with Hamerly's bounds) from given centres, at most `maxIterations`.
/// \throws InvalidInput for centres of another dimension or no centres
[[nodiscard]] KMeansResult kmeansFrom(const Eigen::MatrixXd& points, const Eigen::MatrixXd& centres, int maxIterations,
                                      const std::vector<double>& weights = {}, Progress* progress = nullptr);

}  // namespace mien
