#pragma once
/// \file
/// Nearest-vertex search over a point set, backed by a FLANN k-d tree (exact search).
/// Batches run in chunks of consecutive queries on parallelFor (core/base/parallel.h: the calling
/// thread and the idle cores, so a busy core does not hold a batch up), so queries that come in
/// mesh order keep their cache locality.

#include "core/base/types.h"

#include <memory>
#include <vector>

namespace mien {

struct PointIndexOptions {
  int leafSize = 12;  ///< points per k-d tree leaf
  int threads = 0;    ///< batch queries: 1 = on the calling thread alone; otherwise parallelFor's threads
};

/// k nearest neighbours of a batch: row q holds the k nearest points of query q, nearest first.
struct KnnResult {
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> indices;       ///< \#Q by k
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> distances;  ///< \#Q by k, Euclidean
};

class PointIndex {
 public:
  /// \param points \#P by 3, copied; at least one point, all finite
  /// \throws InvalidInput for an empty or non-finite point set
  explicit PointIndex(const MatrixX3d& points, const PointIndexOptions& options = {});
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  [[nodiscard]] int size() const;
  /// Index of the nearest point.
  [[nodiscard]] int nearest(const Vec3& query, double* distance = nullptr) const;
  /// Nearest point of every query (\#Q), in parallel.
  /// \param distances if given, receives the Euclidean distances (\#Q)
  [[nodiscard]] std::vector<int> nearest(const MatrixX3d& queries, std::vector<double>* distances = nullptr) const;
  /// k nearest of every query; k is clamped to the point count.
  [[nodiscard]] KnnResult knn(const MatrixX3d& queries, int k) const;
  /// All points within `radius` of the query, nearest first.
  [[nodiscard]] std::vector<int> radius(const Vec3& query, double radius, std::vector<double>* distances = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Nearest-neighbour search over points of any dimension (rows of a matrix), on a FLANN k-d tree
/// (exact search): a point and its normal scaled by a length, for instance, so that the nearest
/// sample is near in position and in orientation.
class FeatureIndex {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// \param points \#P by D, copied; at least one point, all finite
  /// \throws InvalidInput for an empty, zero-dimensional or non-finite point set
  explicit FeatureIndex(const Matrix& points, const PointIndexOptions& options = {});
  ~FeatureIndex();
  FeatureIndex(FeatureIndex&&) noexcept;
  FeatureIndex& operator=(FeatureIndex&&) noexcept;
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;
  [[nodiscard]] int size() const;
  [[nodiscard]] int dimension() const;
  /// The nearest point of every query row (\#Q by D), in parallel.
  /// \throws InvalidInput for a query of another dimension or with non-finite values
  [[nodiscard]] std::vector<int> nearest(const Matrix& queries) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace mien
