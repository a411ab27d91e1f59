#include "core/spatial/point_index.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"

#include <flann/flann.hpp>

#include <cmath>
#include <sstream>

namespace mien {

namespace {
// Exact search on the calling thread: batches split themselves (parallelFor).
flann::SearchParams searchParams() {
  flann::SearchParams p(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);
  p.cores = 1;
  return p;
}
}  // namespace

struct PointIndex::Impl {
  MatrixX3d points;  // FLANN keeps a pointer to its dataset matrix: the storage lives here
  std::unique_ptr<flann::Index<flann::L2_Simple<double>>> index;
  int threads = 0;
};

namespace {
// Queries per chunk of a batch: enough that a chunk's work (about 0.5 ms) dwarfs claiming it.
constexpr int kQueriesPerChunk = 1024;

// Squared distances must stay finite: a coordinate past 1e150 (a region's centre at 1e300) would make
// every distance infinite, and the search would find nothing.
constexpr double kFarthest = 1e150;

void checkQuery(const Vec3& q) {
  if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kFarthest) {
    std::ostringstream o;
    o << "point index: the query point (" << q.x() << ", " << q.y() << ", " << q.z()
      << ") is not finite or too far away to measure distances to";
    throw InvalidInput(o.str());
  }
}
}  // namespace

PointIndex::PointIndex(const MatrixX3d& points, const PointIndexOptions& options) : m_impl(std::make_unique<Impl>()) {
  if (points.rows() == 0) throw InvalidInput("point index: empty point set");
  if (!points.allFinite()) throw InvalidInput("point index: non-finite coordinates");
  if (points.cwiseAbs().maxCoeff() > kFarthest) throw InvalidInput("point index: coordinates too large to measure distances");
  m_impl->points = points;
  m_impl->threads = options.threads;
  flann::Matrix<double> data(m_impl->points.data(), static_cast<size_t>(points.rows()), 3);
  m_impl->index = std::make_unique<flann::Index<flann::L2_Simple<double>>>(
      data, flann::KDTreeSingleIndexParams(std::max(1, options.leafSize), true));
  m_impl->index->buildIndex();
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

int PointIndex::size() const { return static_cast<int>(m_impl->points.rows()); }

int PointIndex::nearest(const Vec3& query, double* distance) const {
  checkQuery(query);
  double q[3] = {query.x(), query.y(), query.z()};
  int idx = -1;
  double d2 = 0.0;
  flann::Matrix<double> qm(q, 1, 3);
  flann::Matrix<int> im(&idx, 1, 1);
  flann::Matrix<double> dm(&d2, 1, 1);
  m_impl->index->knnSearch(qm, im, dm, 1, searchParams());
  if (idx < 0 || idx >= size()) throw InvalidInput("point index: no point found for the query");
  if (distance) *distance = std::sqrt(d2);
  return idx;
}

std::vector<int> PointIndex::nearest(const MatrixX3d& queries, std::vector<double>* distances) const {
  const KnnResult r = knn(queries, 1);
  if (distances) distances->assign(r.distances.data(), r.distances.data() + r.distances.size());
  return {r.indices.data(), r.indices.data() + r.indices.size()};
}

KnnResult PointIndex::knn(const MatrixX3d& queries, int k) const {
  k = std::clamp(k, 1, size());
  KnnResult r;
  r.indices.resize(queries.rows(), k);
  r.distances.resize(queries.rows(), k);
  if (queries.rows() == 0) return r;
  for (Eigen::Index q = 0; q < queries.rows(); ++q) checkQuery(queries.row(q).transpose());
  // Chunks of queries in their order (parallelFor: a busy core does not hold the batch up), each
  // one FLANN search on one thread. FLANN's matrix type wants a mutable pointer but only reads the
  // queries: no copy is needed.
  const auto searchRows = [&](int begin, int end) {
    const auto rows = static_cast<size_t>(end - begin);
    flann::Matrix<double> qm(const_cast<double*>(queries.row(begin).data()), rows, 3);
    flann::Matrix<int> im(r.indices.row(begin).data(), rows, static_cast<size_t>(k));
    flann::Matrix<double> dm(r.distances.row(begin).data(), rows, static_cast<size_t>(k));
    m_impl->index->knnSearch(qm, im, dm, static_cast<size_t>(k), searchParams());
  };
  const auto n = static_cast<int>(queries.rows());
  if (m_impl->threads == 1)
    searchRows(0, n);
  else
    parallelFor(n, kQueriesPerChunk, searchRows);
  if (r.indices.size() > 0 && (r.indices.minCoeff() < 0 || r.indices.maxCoeff() >= size()))
    throw InvalidInput("point index: no point found for a query");
  r.distances = r.distances.cwiseSqrt();
  return r;
}

std::vector<int> PointIndex::radius(const Vec3& query, double radius, std::vector<double>* distances) const {
  if (!(radius >= 0.0) || !std::isfinite(radius)) throw InvalidInput("point index: radius must be finite and non-negative");
  checkQuery(query);
  double q[3] = {query.x(), query.y(), query.z()};
  flann::Matrix<double> qm(q, 1, 3);
  std::vector<std::vector<int>> idx;
  std::vector<std::vector<double>> d2;
  m_impl->index->radiusSearch(qm, idx, d2, static_cast<float>(radius * radius), searchParams());
  if (distances) {
    distances->clear();
    for (double v : d2[0]) distances->push_back(std::sqrt(v));
  }
  return idx[0];
}

struct FeatureIndex::Impl {
  Matrix points;
  std::unique_ptr<flann::Index<flann::L2_Simple<double>>> index;
  int threads = 0;
};

FeatureIndex::FeatureIndex(const Matrix& points, const PointIndexOptions& options) : m_impl(std::make_unique<Impl>()) {
  if (points.rows() == 0 || points.cols() == 0) throw InvalidInput("feature index: empty point set");
  if (!points.allFinite()) throw InvalidInput("feature index: non-finite coordinates");
  if (points.cwiseAbs().maxCoeff() > kFarthest) throw InvalidInput("feature index: coordinates too large to measure distances");
  m_impl->points = points;
  m_impl->threads = options.threads;
  flann::Matrix<double> data(m_impl->points.data(), static_cast<size_t>(points.rows()), static_cast<size_t>(points.cols()));
  m_impl->index = std::make_unique<flann::Index<flann::L2_Simple<double>>>(
      data, flann::KDTreeSingleIndexParams(std::max(1, options.leafSize), true));
  m_impl->index->buildIndex();
}

FeatureIndex::~FeatureIndex() = default;
FeatureIndex::FeatureIndex(FeatureIndex&&) noexcept = default;
FeatureIndex& FeatureIndex::operator=(FeatureIndex&&) noexcept = default;

int FeatureIndex::size() const { return static_cast<int>(m_impl->points.rows()); }
int FeatureIndex::dimension() const { return static_cast<int>(m_impl->points.cols()); }

std::vector<int> FeatureIndex::nearest(const Matrix& queries) const {
  if (queries.rows() == 0) return {};
  if (queries.cols() != m_impl->points.cols())
    throw InvalidInput("feature index: the queries have another dimension than the points");
  if (!queries.allFinite() || queries.cwiseAbs().maxCoeff() > kFarthest)
    throw InvalidInput("feature index: a query is not finite or too far away to measure distances to");
  std::vector<int> idx(static_cast<size_t>(queries.rows()), -1);
  std::vector<double> d2(idx.size(), 0.0);
  const auto cols = static_cast<size_t>(queries.cols());
  const auto searchRows = [&](int begin, int end) {
    const auto rows = static_cast<size_t>(end - begin);
    flann::Matrix<double> qm(const_cast<double*>(queries.row(begin).data()), rows, cols);
    flann::Matrix<int> im(idx.data() + begin, rows, 1);
    flann::Matrix<double> dm(d2.data() + begin, rows, 1);
    m_impl->index->knnSearch(qm, im, dm, 1, searchParams());
  };
  const auto n = static_cast<int>(queries.rows());
  if (m_impl->threads == 1)
    searchRows(0, n);
  else
    parallelFor(n, kQueriesPerChunk, searchRows);
  for (int i : idx)
    if (i < 0 || i >= size()) throw InvalidInput("feature index: no point found for a query");
  return idx;
}

}  // namespace mien
