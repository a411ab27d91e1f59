#include "core/rig/clustering.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/base/rng.h"
#include "core/spatial/point_index.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <type_traits>
#include <utility>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace mien {

namespace {

// A merge as the chain finds it: groups named by one of their points (the slot they live in).
struct RawMerge {
  int a, b;  // representative points
  double height;
};

// Puts chain-order merges in height order (stable: a merge that uses another's group never comes
// before it, as average linkage is reducible) and names the groups as SciPy does.
Dendrogram labelled(int n, std::vector<RawMerge> raw) {
  const auto lower = [](const RawMerge& x, const RawMerge& y) { return x.height < y.height; };
  // The one-axis grouping finds its merges in height order already (mostly: not where rounding lowers
  // a new pair's distance under the last one's).
  if (!std::is_sorted(raw.begin(), raw.end(), lower)) std::stable_sort(raw.begin(), raw.end(), lower);
  std::vector<int> parent(static_cast<size_t>(n)), label(static_cast<size_t>(n)), size(static_cast<size_t>(n), 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::iota(label.begin(), label.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x)
      x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  Dendrogram d;
  d.points = n;
  for (size_t i = 0; i < raw.size(); ++i) {
    const int ra = find(raw[i].a), rb = find(raw[i].b);
    Merge m;
    m.a = std::min(label[static_cast<size_t>(ra)], label[static_cast<size_t>(rb)]);
    m.b = std::max(label[static_cast<size_t>(ra)], label[static_cast<size_t>(rb)]);
    m.height = raw[i].height;
    m.size = size[static_cast<size_t>(ra)] + size[static_cast<size_t>(rb)];
    parent[static_cast<size_t>(rb)] = ra;
    size[static_cast<size_t>(ra)] = m.size;
    label[static_cast<size_t>(ra)] = n + static_cast<int>(i);
    d.merges.push_back(m);
  }
  return d;
}

// Condensed upper triangle of pair distances: row i holds (i, i+1) .. (i, n-1).
// The storage is left uninitialised (every entry is written before it is read) and, on Linux, asks for
// huge pages: at 20,000 points zeroing 1.6 GB and faulting it in 4 KB pages cost as much as the
// clustering itself.
template <typename T>
class Condensed {
 public:
  explicit Condensed(int n) : m_row(static_cast<size_t>(n)) {
    const size_t count = static_cast<size_t>(n) * static_cast<size_t>(n > 0 ? n - 1 : 0) / 2;
    constexpr size_t kHuge = size_t{2} << 20;
    const size_t bytes = std::max(kHuge, (count * sizeof(T) + kHuge - 1) / kHuge * kHuge);
    m_d = static_cast<T*>(std::aligned_alloc(kHuge, bytes));
    if (!m_d) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(m_d, bytes, MADV_HUGEPAGE);
#endif
    for (int i = 0; i < n; ++i)
      m_row[static_cast<size_t>(i)] = static_cast<size_t>(i) * (2 * static_cast<size_t>(n) - static_cast<size_t>(i) - 1) / 2;
  }
  ~Condensed() { std::free(m_d); }
  Condensed(const Condensed&) = delete;
  Condensed& operator=(const Condensed&) = delete;
  T& at(int i, int j) {
    if (i > j) std::swap(i, j);
    return m_d[m_row[static_cast<size_t>(i)] + static_cast<size_t>(j - i - 1)];
  }
  // Row i's entry for j > i, without the swap.
  T* row(int i) { return m_d + m_row[static_cast<size_t>(i)] - static_cast<size_t>(i) - 1; }

 private:
  std::vector<size_t> m_row;
  T* m_d = nullptr;
};

// Nearest-neighbour chain (Murtagh 1983) with the Lance-Williams update of average linkage:
// d(k, i ∪ j) = (ni d(k, i) + nj d(k, j)) / (ni + nj). Exact for reducible linkages such as this one.
// The live groups are kept in a sorted list, so a nearest-neighbour search visits only them, in slot
// order (ties go to the previous group in the chain, then to the lowest slot).
template <typename T>
Dendrogram nnChain(int n, Condensed<T>& d, Progress* progress) {
  std::vector<int> live(static_cast<size_t>(n));
  std::iota(live.begin(), live.end(), 0);
  std::vector<int> size(static_cast<size_t>(n), 1);
  std::vector<int> chain;
  std::vector<RawMerge> raw;
  raw.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
  while (static_cast<int>(raw.size()) < n - 1) {
    if (chain.empty()) chain.push_back(live.front());
    const int a = chain.back();
    const int previous = chain.size() >= 2 ? chain[chain.size() - 2] : -1;
    int b = previous;
    double best = previous >= 0 ? static_cast<double>(d.at(a, previous)) : std::numeric_limits<double>::infinity();
    const T* rowA = d.row(a);
    const auto split = std::lower_bound(live.begin(), live.end(), a);
    // Down a column the entries lie in other rows, one cache miss each: ask for them ahead.
    constexpr ptrdiff_t kAhead = 32;
    for (auto it = live.begin(); it != split; ++it) {  // groups before a: down a column
      if (split - it > kAhead) __builtin_prefetch(d.row(*(it + kAhead)) + a);
      const double v = static_cast<double>(d.row(*it)[a]);
      if (v < best) {
        best = v;
        b = *it;
      }
    }
    for (auto it = split + 1; it < live.end(); ++it) {  // after a: along its row
      const double v = static_cast<double>(rowA[*it]);
      if (v < best) {
        best = v;
        b = *it;
      }
    }
    if (b != previous) {
      chain.push_back(b);
      continue;
    }
    // a and b are each other's nearest: merge into the lower slot.
    chain.pop_back();
    chain.pop_back();
    const int keep = std::min(a, b), gone = std::max(a, b);
    raw.push_back({a, b, best});
    const double na = size[static_cast<size_t>(keep)], nb = size[static_cast<size_t>(gone)];
    const double wa = na / (na + nb), wb = nb / (na + nb);
    T* rowKeep = d.row(keep);
    T* rowGone = d.row(gone);
    for (size_t i = 0; i < live.size(); ++i) {
      const int k = live[i];
      if (i + kAhead < live.size()) {
        const int ahead = live[i + kAhead];
        if (ahead < keep) __builtin_prefetch(d.row(ahead) + keep);
        if (ahead < gone) __builtin_prefetch(d.row(ahead) + gone);
      }
      if (k == keep || k == gone) continue;
      T& dk = k > keep ? rowKeep[k] : d.row(k)[keep];
      const T dg = k > gone ? rowGone[k] : d.row(k)[gone];
      dk = static_cast<T>(wa * static_cast<double>(dk) + wb * static_cast<double>(dg));
    }
    live.erase(std::lower_bound(live.begin(), live.end(), gone));
    size[static_cast<size_t>(keep)] += size[static_cast<size_t>(gone)];
    if ((raw.size() & 255) == 0) checkpoint(progress, static_cast<double>(raw.size()) / n, "average linkage");
  }
  return labelled(n, std::move(raw));
}

}  // namespace

std::vector<int> Dendrogram::cut(int groups) const {
  if (groups < 1 || groups > points)
    throw InvalidInput("dendrogram: cannot cut " + std::to_string(points) + " points into " + std::to_string(groups) + " groups");
  std::vector<int> parent(static_cast<size_t>(2 * points), -1);
  const int done = points - groups;
  for (int i = 0; i < done; ++i) {
    parent[static_cast<size_t>(merges[static_cast<size_t>(i)].a)] = points + i;
    parent[static_cast<size_t>(merges[static_cast<size_t>(i)].b)] = points + i;
  }
  std::vector<int> root(static_cast<size_t>(points)), labels(static_cast<size_t>(points));
  std::vector<int> number(static_cast<size_t>(2 * points), -1);
  int count = 0;
  for (int p = 0; p < points; ++p) {
    int r = p;
    while (parent[static_cast<size_t>(r)] >= 0) r = parent[static_cast<size_t>(r)];
    if (number[static_cast<size_t>(r)] < 0) number[static_cast<size_t>(r)] = count++;
    labels[static_cast<size_t>(p)] = number[static_cast<size_t>(r)];
  }
  return labels;
}

Dendrogram averageLinkage(const Eigen::MatrixXd& distances, Progress* progress) {
  const auto n = static_cast<int>(distances.rows());
  if (n == 0 || distances.cols() != n)
    throw InvalidInput("average linkage: needs a square distance matrix of at least one point");
  Condensed<double> d(n);
  for (int i = 0; i < n; ++i) {
    if (distances(i, i) != 0.0) throw InvalidInput("average linkage: the distance matrix needs a zero diagonal");
    for (int j = i + 1; j < n; ++j) {
      const double v = distances(i, j);
      if (!std::isfinite(v) || v < 0.0 || v != distances(j, i))
        throw InvalidInput("average linkage: distances must be finite, non-negative and symmetric");
      d.at(i, j) = v;
    }
  }
  return nnChain(n, d, progress);
}

Dendrogram averageLinkagePoints(const Eigen::MatrixXd& points, const LinkageOptions& options, Progress* progress) {
  const auto n = static_cast<int>(points.rows());
  if (n == 0) throw InvalidInput("average linkage: no points");
  if (!points.allFinite()) throw InvalidInput("average linkage: the points are not all finite");
  if (n > options.maxPoints)
    throw InvalidInput("average linkage: " + std::to_string(n) + " points are more than " + std::to_string(options.maxPoints) +
                       " (memory grows with the square); group along one axis or use k-means");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor X = points;
  auto fill = [&](auto& d) {
    const auto dim = static_cast<int>(X.cols());
    const double* x = X.data();
    parallelFor(static_cast<int>(n), 64, [&](int from, int to) {
      for (int i = from; i < to; ++i) {
        auto* row = d.row(i);
        const double* p = x + static_cast<ptrdiff_t>(i) * dim;
        for (int j = i + 1; j < n; ++j) {
          const double* q = x + static_cast<ptrdiff_t>(j) * dim;
          double s2 = 0.0;
          for (int c = 0; c < dim; ++c) s2 += (p[c] - q[c]) * (p[c] - q[c]);
          row[j] = static_cast<std::remove_reference_t<decltype(*row)>>(std::sqrt(s2));
        }
      }
    });
  };
  if (options.singlePrecision) {
    Condensed<float> d(n);
    fill(d);
    return nnChain(n, d, progress);
  }
  Condensed<double> d(n);
  fill(d);
  return nnChain(n, d, progress);
}

namespace {

// The neighbouring pairs of averageLinkage1D: a 4-ary min-heap of (distance, left interval) with the
// keys kept in the entries, so a sift compares memory it has already read; ties go to the leftmost
// pair. `slot` finds a pair's entry for the two updates of each merge.
class PairHeap {
 public:
  explicit PairHeap(int n) : m_slot(static_cast<size_t>(n), -1) { m_heap.reserve(static_cast<size_t>(n)); }
  [[nodiscard]] bool empty() const { return m_heap.empty(); }
  [[nodiscard]] int top() const { return m_heap.front().id; }
  [[nodiscard]] double topKey() const { return m_heap.front().key; }
  // Entries added in position order before heapify() (the first keys).
  void append(int id, double key) {
    m_slot[static_cast<size_t>(id)] = static_cast<int>(m_heap.size());
    m_heap.push_back({key, id});
  }
  void heapify() {
    if (m_heap.size() < 2) return;
    for (size_t at = (m_heap.size() - 2) / 4 + 1; at-- > 0;) down(at);  // from the last parent up
  }
  // A new key for a pair in the heap (a merge changes the two pairs beside it).
  void set(int id, double key) {
    const int at = m_slot[static_cast<size_t>(id)];
    const double was = m_heap[static_cast<size_t>(at)].key;
    m_heap[static_cast<size_t>(at)].key = key;
    if (key < was)
      up(static_cast<size_t>(at));
    else
      down(static_cast<size_t>(at));
  }
  void remove(int id) {
    const int at = m_slot[static_cast<size_t>(id)];
    if (at < 0) return;
    m_slot[static_cast<size_t>(id)] = -1;
    const Entry last = m_heap.back();
    m_heap.pop_back();
    if (last.id == id) return;
    place(static_cast<size_t>(at), last);
    up(static_cast<size_t>(at));
    down(static_cast<size_t>(m_slot[static_cast<size_t>(last.id)]));
  }

 private:
  struct Entry {
    double key;
    int id;
  };
  static bool less(const Entry& a, const Entry& b) { return a.key != b.key ? a.key < b.key : a.id < b.id; }
  void place(size_t at, const Entry& e) {
    m_heap[at] = e;
    m_slot[static_cast<size_t>(e.id)] = static_cast<int>(at);
  }
  void up(size_t at) {
    const Entry e = m_heap[at];
    while (at > 0 && less(e, m_heap[(at - 1) / 4])) {
      place(at, m_heap[(at - 1) / 4]);
      at = (at - 1) / 4;
    }
    place(at, e);
  }
  void down(size_t at) {
    const Entry e = m_heap[at];
    const size_t n = m_heap.size();
    for (;;) {
      const size_t first = 4 * at + 1;
      if (first >= n) break;
      size_t best = first;
      const size_t stop = std::min(first + 4, n);
      for (size_t c = first + 1; c < stop; ++c)
        if (less(m_heap[c], m_heap[best])) best = c;
      if (!less(m_heap[best], e)) break;
      place(at, m_heap[best]);
      at = best;
    }
    place(at, e);
  }
  std::vector<Entry> m_heap;
  std::vector<int> m_slot;
};

}  // namespace

Dendrogram averageLinkage1D(const std::vector<double>& values, Progress* progress) {
  const auto n = static_cast<int>(values.size());
  if (n == 0) throw InvalidInput("average linkage: no values");
  for (double v : values)
    if (!std::isfinite(v)) throw InvalidInput("average linkage: the values are not all finite");
  // The values in order, equal ones by index (a stable sort, without its indirection).
  std::vector<std::pair<double, int>> sorted(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) sorted[static_cast<size_t>(i)] = {values[static_cast<size_t>(i)], i};
  std::sort(sorted.begin(), sorted.end());
  // Intervals of the sorted order, as a linked list; each knows its sum, count and a representative point.
  std::vector<int> left(static_cast<size_t>(n)), right(static_cast<size_t>(n)), count(static_cast<size_t>(n), 1);
  std::vector<double> sum(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    left[static_cast<size_t>(i)] = i - 1;
    right[static_cast<size_t>(i)] = i + 1 < n ? i + 1 : -1;
    sum[static_cast<size_t>(i)] = sorted[static_cast<size_t>(i)].first;
  }
  auto mean = [&](int i) { return sum[static_cast<size_t>(i)] / count[static_cast<size_t>(i)]; };
  auto gap = [&](int i) { return mean(right[static_cast<size_t>(i)]) - mean(i); };
  // One pair per interval that has a right neighbour, keyed by (distance, its left interval's position).
  PairHeap heap(n);
  for (int i = 0; i + 1 < n; ++i) heap.append(i, gap(i));
  heap.heapify();
  std::vector<RawMerge> raw;
  raw.reserve(static_cast<size_t>(n - 1));
  while (!heap.empty()) {
    if ((raw.size() & 0xffff) == 0)
      checkpoint(progress, static_cast<double>(raw.size()) / static_cast<double>(n), "grouping the head");
    const int i = heap.top();
    const int j = right[static_cast<size_t>(i)];
    raw.push_back({sorted[static_cast<size_t>(i)].second, sorted[static_cast<size_t>(j)].second, std::max(0.0, heap.topKey())});
    sum[static_cast<size_t>(i)] += sum[static_cast<size_t>(j)];
    count[static_cast<size_t>(i)] += count[static_cast<size_t>(j)];
    heap.remove(j);
    right[static_cast<size_t>(i)] = right[static_cast<size_t>(j)];
    if (right[static_cast<size_t>(i)] >= 0) {
      left[static_cast<size_t>(right[static_cast<size_t>(i)])] = i;
      heap.set(i, gap(i));
    } else {
      heap.remove(i);
    }
    if (left[static_cast<size_t>(i)] >= 0) heap.set(left[static_cast<size_t>(i)], gap(left[static_cast<size_t>(i)]));
  }
  return labelled(n, std::move(raw));
}

double averageGroupDistance(const Eigen::MatrixXd& points, const std::vector<int>& a, const std::vector<int>& b) {
  if (a.empty() || b.empty()) throw InvalidInput("average group distance: a group is empty");
  double s = 0.0;
  for (int i : a)
    for (int j : b) s += (points.row(i) - points.row(j)).norm();
  return s / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

namespace {

// Density of each point (times its weight), for the choice of initial centres.
std::vector<double> pointDensity(const Eigen::MatrixXd& points, const KMeansOptions& options) {
  const auto n = static_cast<int>(points.rows());
  // Density: inverse mean distance to the nearest neighbours (3-D through the FLANN index; other
  // dimensions by brute force, which only tests use).
  std::vector<double> density(static_cast<size_t>(n), 1.0);
  const int kn = std::min(options.densityNeighbours, n - 1);
  if (kn > 0 && points.cols() == 3) {
    const MatrixX3d P = points;
    const PointIndex index(P);
    const KnnResult near = index.knn(P, kn + 1);
    for (int i = 0; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index c = 1; c < near.indices.cols(); ++c) s += near.distances(i, c);
      density[static_cast<size_t>(i)] = 1.0 / (s / kn + 1e-12);
    }
  }
  for (int i = 0; i < n; ++i)
    if (!options.weights.empty()) density[static_cast<size_t>(i)] *= options.weights[static_cast<size_t>(i)];
  return density;
}

// The density given, or computed.
std::vector<double> startDensity(const Eigen::MatrixXd& points, const KMeansOptions& options) {
  if (options.startDensity.empty()) return pointDensity(points, options);
  if (options.startDensity.size() != static_cast<size_t>(points.rows()))
    throw InvalidInput("k-means: one start density per point is needed");
  for (double d : options.startDensity)
    if (!(d >= 0.0) || !std::isfinite(d)) throw InvalidInput("k-means: start densities must be finite and not negative");
  return options.startDensity;
}

Eigen::MatrixXd initialCentres(const Eigen::MatrixXd& points, int k, const std::vector<double>& density, std::uint64_t seed,
                               int restart) {
  const auto n = static_cast<int>(points.rows());
  Rng rng(seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(restart));
  auto draw = [&](const std::vector<double>& score) {
    const double total = std::accumulate(score.begin(), score.end(), 0.0);
    if (restart == 0 || !(total > 0.0)) return static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
    double r = rng.uniform() * total;
    for (int i = 0; i < n; ++i) {
      r -= score[static_cast<size_t>(i)];
      if (r < 0.0) return i;
    }
    return n - 1;
  };
  Eigen::MatrixXd centres(k, points.cols());
  std::vector<double> nearest(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<double> score = density;
  for (int c = 0; c < k; ++c) {
    const int pick = draw(score);
    centres.row(c) = points.row(pick);
    for (int i = 0; i < n; ++i) {
      nearest[static_cast<size_t>(i)] = std::min(nearest[static_cast<size_t>(i)], (points.row(i) - centres.row(c)).squaredNorm());
      score[static_cast<size_t>(i)] = density[static_cast<size_t>(i)] * nearest[static_cast<size_t>(i)];
    }
  }
  return centres;
}

void checkK(const Eigen::MatrixXd& points, int k, const KMeansOptions& options) {
  const auto n = static_cast<int>(points.rows());
  if (k < 1 || k > n)
    throw InvalidInput("k-means: k = " + std::to_string(k) + " needs 1 <= k <= " + std::to_string(n) + " points");
  if (!options.weights.empty() && static_cast<int>(options.weights.size()) != n)
    throw InvalidInput("k-means: one weight per point is needed");
}

}  // namespace

std::vector<double> kmeansStartDensity(const Eigen::MatrixXd& points, const KMeansOptions& options) {
  if (!options.weights.empty() && options.weights.size() != static_cast<size_t>(points.rows()))
    throw InvalidInput("k-means: one weight per point is needed");
  return pointDensity(points, options);
}

Eigen::MatrixXd kmeansInitialCentres(const Eigen::MatrixXd& points, int k, const KMeansOptions& options, int restart) {
  checkK(points, k, options);
  return initialCentres(points, k, startDensity(points, options), options.seed, restart);
}

namespace {

// Lloyd's iterations with Hamerly's bounds: per point an upper bound on the distance to its centre
// and a lower bound on the distance to every other, so most points skip the distance computations.
class Hamerly {
 public:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Hamerly(const Eigen::MatrixXd& points, const Eigen::MatrixXd& initial, const std::vector<double>& weights)
      : m_points(points),
        m_centres(initial),
        m_weights(weights),
        m_n(static_cast<int>(points.rows())),
        m_k(static_cast<int>(initial.rows())),
        m_d(static_cast<int>(points.cols())) {
    m_result.labels.assign(static_cast<size_t>(m_n), 0);
    m_upper.resize(static_cast<size_t>(m_n));
    m_lower.resize(static_cast<size_t>(m_n));
    splitCentres();
    for (int i = 0; i < m_n; ++i) assignFully(i);
  }

  KMeansResult run(int maxIterations, Progress* progress) {
    std::vector<double> moved(static_cast<size_t>(m_k));
    for (int it = 0; it < maxIterations; ++it) {
      checkpoint(progress, static_cast<double>(it) / std::max(1, maxIterations), "k-means");
      RowMajor next = newCentres();
      double maxMove = 0.0, secondMove = 0.0;
      int maxMover = -1;
      for (int c = 0; c < m_k; ++c) {
        moved[static_cast<size_t>(c)] = std::sqrt(dist2(next.data() + static_cast<ptrdiff_t>(c) * m_d, centre(c)));
        if (moved[static_cast<size_t>(c)] > maxMove) {
          secondMove = maxMove;
          maxMove = moved[static_cast<size_t>(c)];
          maxMover = c;
        } else if (moved[static_cast<size_t>(c)] > secondMove) {
          secondMove = moved[static_cast<size_t>(c)];
        }
      }
      m_centres = std::move(next);
      splitCentres();
      m_result.errorHistory.push_back(error());
      m_result.iterations = it + 1;
      if (reassign(moved, maxMover, maxMove, secondMove) == 0) {
        m_result.converged = true;
        break;
      }
    }
    m_result.centres = m_centres;
    m_result.error = error();
    return std::move(m_result);
  }

 private:
  [[nodiscard]] double weight(int i) const { return m_weights.empty() ? 1.0 : m_weights[static_cast<size_t>(i)]; }
  [[nodiscard]] double dist2(const double* a, const double* b) const {
    double s = 0.0;
    for (int j = 0; j < m_d; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
    return s;
  }
  [[nodiscard]] const double* point(int i) const { return m_points.data() + static_cast<ptrdiff_t>(i) * m_d; }
  [[nodiscard]] const double* centre(int c) const { return m_centres.data() + static_cast<ptrdiff_t>(c) * m_d; }
  [[nodiscard]] double error() const {
    double e = 0.0;
    for (int i = 0; i < m_n; ++i) e += weight(i) * dist2(point(i), centre(m_result.labels[static_cast<size_t>(i)]));
    return e;
  }

  // The centres by coordinate, for points in 3-D: one point's distances to every centre in a few
  // vector operations, the same sums in the same order as dist2.
  void splitCentres() {
    if (m_d != 3) return;
    m_byAxis = m_centres;
    m_toCentre.resize(m_k);
  }

  // A point's exact nearest and second nearest centre.
  void assignFully(int i) {
    const double* p = point(i);
    if (m_d == 3)
      m_toCentre = (m_byAxis.col(0).array() - p[0]).square() + (m_byAxis.col(1).array() - p[1]).square() +
                   (m_byAxis.col(2).array() - p[2]).square();
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    int best = 0;
    for (int c = 0; c < m_k; ++c) {
      const double e = m_d == 3 ? m_toCentre[c] : dist2(p, centre(c));
      if (e < d1) {
        d2 = d1;
        d1 = e;
        best = c;
      } else if (e < d2) {
        d2 = e;
      }
    }
    m_result.distanceEvaluations += m_k;
    m_result.labels[static_cast<size_t>(i)] = best;
    m_upper[static_cast<size_t>(i)] = std::sqrt(d1);
    m_lower[static_cast<size_t>(i)] = std::sqrt(d2);
  }

  // New centres: weighted means of their groups; an empty group takes the point farthest from its
  // centre (which only lowers the error).
  RowMajor newCentres() {
    std::vector<int>& label = m_result.labels;
    RowMajor sums = RowMajor::Zero(m_k, m_d);
    std::vector<double> mass(static_cast<size_t>(m_k), 0.0);
    for (int i = 0; i < m_n; ++i) {
      const int c = label[static_cast<size_t>(i)];
      const double w = weight(i);
      double* s = sums.data() + static_cast<ptrdiff_t>(c) * m_d;
      const double* p = point(i);
      for (int j = 0; j < m_d; ++j) s[j] += w * p[j];
      mass[static_cast<size_t>(c)] += w;
    }
    RowMajor next = m_centres;
    for (int c = 0; c < m_k; ++c)
      if (mass[static_cast<size_t>(c)] > 0.0) next.row(c) = sums.row(c) / mass[static_cast<size_t>(c)];
    for (int c = 0; c < m_k; ++c) {
      if (mass[static_cast<size_t>(c)] > 0.0) continue;
      int far = 0;
      double worst = -1.0;
      for (int i = 0; i < m_n; ++i) {
        const double e = weight(i) * dist2(point(i), next.data() + static_cast<ptrdiff_t>(label[static_cast<size_t>(i)]) * m_d);
        if (e > worst) {
          worst = e;
          far = i;
        }
      }
      next.row(c) = m_points.row(far);
      label[static_cast<size_t>(far)] = c;
      mass[static_cast<size_t>(c)] = weight(far);
      m_upper[static_cast<size_t>(far)] = 0.0;  // at its centre now; the bound to the others is unknown
      m_lower[static_cast<size_t>(far)] = 0.0;
    }
    return next;
  }

  // Hamerly: bounds follow the centres' motion; half the distance to the nearest other centre. The
  // points whose bounds no longer prove their centre are assigned again; returns how many changed.
  int reassign(const std::vector<double>& moved, int maxMover, double maxMove, double secondMove) {
    std::vector<double> half(static_cast<size_t>(m_k));
    for (int c = 0; c < m_k; ++c) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int o = 0; o < m_k; ++o)
        if (o != c) nearest = std::min(nearest, dist2(centre(c), centre(o)));
      half[static_cast<size_t>(c)] = 0.5 * std::sqrt(nearest);
    }
    int changed = 0;
    for (int i = 0; i < m_n; ++i) {
      const int a = m_result.labels[static_cast<size_t>(i)];
      double& u = m_upper[static_cast<size_t>(i)];
      double& l = m_lower[static_cast<size_t>(i)];
      u += moved[static_cast<size_t>(a)];
      l -= a == maxMover ? secondMove : maxMove;
      const double bound = std::max(half[static_cast<size_t>(a)], l);
      if (u <= bound) continue;
      u = std::sqrt(dist2(point(i), centre(a)));
      ++m_result.distanceEvaluations;
      if (u <= bound) continue;
      assignFully(i);
      changed += m_result.labels[static_cast<size_t>(i)] != a;
    }
    return changed;
  }

  const RowMajor m_points;  // row-major copies: the loops walk points and centres one row at a time
  RowMajor m_centres;
  const std::vector<double>& m_weights;
  const int m_n, m_k, m_d;
  KMeansResult m_result;
  std::vector<double> m_upper, m_lower;
  Eigen::Matrix<double, Eigen::Dynamic, 3> m_byAxis;  // 3-D only: column a holds every centre's coordinate a
  Eigen::ArrayXd m_toCentre;                          // 3-D only: one point's squared distances
};

// Progress of restarts running side by side: the parent sees the mean of their fractions, and a
// cancel reaches every one.
class RestartProgress {
 public:
  RestartProgress(Progress* parent, int runs) : m_parent(parent), m_done(static_cast<size_t>(runs)) {}
  class Run : public Progress {
   public:
    Run(RestartProgress& all, int run) : m_all(all), m_run(static_cast<size_t>(run)) {}
    void report(double fraction, const std::string& stage) override {
      m_all.m_done[m_run].store(std::clamp(fraction, 0.0, 1.0), std::memory_order_relaxed);
      double sum = 0.0;
      for (const auto& d : m_all.m_done) sum += d.load(std::memory_order_relaxed);
      // Only forward: two restarts reporting at once must not move the parent's fraction back.
      const double mean = sum / static_cast<double>(m_all.m_done.size());
      double shown = m_all.m_shown.load(std::memory_order_relaxed);
      while (mean > shown && !m_all.m_shown.compare_exchange_weak(shown, mean, std::memory_order_relaxed)) {
      }
      if (mean > shown) m_all.m_parent->report(mean, stage);
      if (m_all.m_parent->cancelled()) cancel();
    }

   private:
    RestartProgress& m_all;
    size_t m_run;
  };

 private:
  Progress* m_parent;
  std::vector<std::atomic<double>> m_done;
  std::atomic<double> m_shown{0.0};  // the largest fraction reported to the parent
};

}  // namespace

KMeansResult kmeansFrom(const Eigen::MatrixXd& points, const Eigen::MatrixXd& initial, int maxIterations,
                        const std::vector<double>& weights, Progress* progress) {
  const auto n = static_cast<int>(points.rows());
  const auto k = static_cast<int>(initial.rows());
  if (k == 0 || initial.cols() != points.cols())
    throw InvalidInput("k-means: the centres must be given in the points' dimension");
  if (!weights.empty() && static_cast<int>(weights.size()) != n) throw InvalidInput("k-means: one weight per point is needed");
  return Hamerly(points, initial, weights).run(maxIterations, progress);
}

KMeansResult kmeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options, Progress* progress) {
  if (!points.allFinite()) throw InvalidInput("k-means: the points are not all finite");
  for (double w : options.weights)
    if (!(w > 0.0) || !std::isfinite(w)) throw InvalidInput("k-means: weights must be positive and finite");
  if (options.restarts < 1 || options.maxIterations < 1)
    throw InvalidInput("k-means: needs at least one restart and one iteration");
  checkK(points, k, options);
  const std::vector<double> density = startDensity(points, options);  // once for every restart
  // The restarts are independent: they run side by side (parallelFor), and the kept one is the
  // lowest error, the earliest restart on a tie, as one after the other would keep.
  std::vector<KMeansResult> runs(static_cast<size_t>(options.restarts));
  RestartProgress shared(progress, options.restarts);
  parallelFor(options.restarts, 1, [&](int from, int to) {
    for (int run = from; run < to; ++run) {
      RestartProgress::Run sub(shared, run);
      KMeansResult& r = runs[static_cast<size_t>(run)];
      r = kmeansFrom(points, initialCentres(points, k, density, options.seed, run), options.maxIterations, options.weights,
                     progress ? &sub : nullptr);
      r.restart = run;
    }
  });
  size_t best = 0;
  for (size_t run = 1; run < runs.size(); ++run)
    if (runs[run].error < runs[best].error) best = run;
  return std::move(runs[best]);
}

}  // namespace mien
