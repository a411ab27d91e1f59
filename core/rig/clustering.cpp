#include "core/rig/clustering.h"

#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/spatial/point_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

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
  std::stable_sort(raw.begin(), raw.end(), [](const RawMerge& x, const RawMerge& y) { return x.height < y.height; });
  std::vector<int> parent(static_cast<size_t>(n)), label(static_cast<size_t>(n)), size(static_cast<size_t>(n), 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::iota(label.begin(), label.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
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

// Condensed upper triangle of pair distances.
template <typename T>
class Condensed {
 public:
  explicit Condensed(int n) : m_n(n), m_d(static_cast<size_t>(n) * static_cast<size_t>(n - 1) / 2) {}
  T& at(int i, int j) {
    if (i > j) std::swap(i, j);
    return m_d[static_cast<size_t>(i) * (2 * static_cast<size_t>(m_n) - static_cast<size_t>(i) - 1) / 2 +
               static_cast<size_t>(j - i - 1)];
  }

 private:
  int m_n;
  std::vector<T> m_d;
};

// Nearest-neighbour chain (Murtagh 1983) with the Lance-Williams update of average linkage:
// d(k, i ∪ j) = (ni d(k, i) + nj d(k, j)) / (ni + nj). Exact for reducible linkages such as this one.
template <typename T>
Dendrogram nnChain(int n, Condensed<T>& d, Progress* progress) {
  std::vector<char> active(static_cast<size_t>(n), 1);
  std::vector<int> size(static_cast<size_t>(n), 1);
  std::vector<int> chain;
  std::vector<RawMerge> raw;
  raw.reserve(static_cast<size_t>(n > 0 ? n - 1 : 0));
  int next = 0;  // lowest slot that may still be active
  while (static_cast<int>(raw.size()) < n - 1) {
    if (chain.empty()) {
      while (!active[static_cast<size_t>(next)]) ++next;
      chain.push_back(next);
    }
    const int a = chain.back();
    const int previous = chain.size() >= 2 ? chain[chain.size() - 2] : -1;
    // The nearest active group; the previous one in the chain wins ties, then the lowest slot.
    int b = previous;
    double best = previous >= 0 ? static_cast<double>(d.at(a, previous)) : std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      if (k == a || !active[static_cast<size_t>(k)]) continue;
      const double v = static_cast<double>(d.at(a, k));
      if (v < best) {
        best = v;
        b = k;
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
    for (int k = 0; k < n; ++k) {
      if (k == keep || k == gone || !active[static_cast<size_t>(k)]) continue;
      d.at(k, keep) = static_cast<T>((na * static_cast<double>(d.at(k, keep)) + nb * static_cast<double>(d.at(k, gone))) / (na + nb));
    }
    active[static_cast<size_t>(gone)] = 0;
    size[static_cast<size_t>(keep)] += size[static_cast<size_t>(gone)];
    if ((raw.size() & 255) == 0) checkpoint(progress, static_cast<double>(raw.size()) / n, "average linkage");
  }
  return labelled(n, std::move(raw));
}


}  // namespace

std::vector<int> Dendrogram::cut(int groups) const {
  if (groups < 1 || groups > points) throw InvalidInput("dendrogram: cannot cut " + std::to_string(points) + " points into " + std::to_string(groups) + " groups");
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
  if (n == 0 || distances.cols() != n) throw InvalidInput("average linkage: needs a square distance matrix of at least one point");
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
  Condensed<float> d(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d.at(i, j) = static_cast<float>((points.row(i) - points.row(j)).norm());
  return nnChain(n, d, progress);
}

Dendrogram averageLinkage1D(const std::vector<double>& values) {
  const auto n = static_cast<int>(values.size());
  if (n == 0) throw InvalidInput("average linkage: no values");
  for (double v : values)
    if (!std::isfinite(v)) throw InvalidInput("average linkage: the values are not all finite");
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[static_cast<size_t>(a)] < values[static_cast<size_t>(b)]; });
  // Intervals of the sorted order, as a linked list; each knows its sum, count and a representative point.
  std::vector<int> left(static_cast<size_t>(n)), right(static_cast<size_t>(n)), count(static_cast<size_t>(n), 1);
  std::vector<double> sum(static_cast<size_t>(n));
  std::vector<int> version(static_cast<size_t>(n), 0);
  std::vector<char> alive(static_cast<size_t>(n), 1);
  for (int i = 0; i < n; ++i) {
    left[static_cast<size_t>(i)] = i - 1;
    right[static_cast<size_t>(i)] = i + 1 < n ? i + 1 : -1;
    sum[static_cast<size_t>(i)] = values[static_cast<size_t>(order[static_cast<size_t>(i)])];
  }
  auto mean = [&](int i) { return sum[static_cast<size_t>(i)] / count[static_cast<size_t>(i)]; };
  // (distance, position of the left interval, its version, the right one's version): smallest first,
  // then leftmost.
  struct Pair {
    double distance;
    int at, leftVersion, rightVersion;
    bool operator>(const Pair& o) const { return distance != o.distance ? distance > o.distance : at > o.at; }
  };
  std::priority_queue<Pair, std::vector<Pair>, std::greater<>> queue;
  auto push = [&](int i) {
    const int j = right[static_cast<size_t>(i)];
    if (i >= 0 && j >= 0) queue.push({mean(j) - mean(i), i, version[static_cast<size_t>(i)], version[static_cast<size_t>(j)]});
  };
  for (int i = 0; i + 1 < n; ++i) push(i);
  std::vector<RawMerge> raw;
  raw.reserve(static_cast<size_t>(n - 1));
  while (!queue.empty()) {
    const Pair p = queue.top();
    queue.pop();
    const int i = p.at;
    if (!alive[static_cast<size_t>(i)] || version[static_cast<size_t>(i)] != p.leftVersion) continue;
    const int j = right[static_cast<size_t>(i)];
    if (j < 0 || version[static_cast<size_t>(j)] != p.rightVersion) continue;
    raw.push_back({order[static_cast<size_t>(i)], order[static_cast<size_t>(j)], std::max(0.0, p.distance)});
    sum[static_cast<size_t>(i)] += sum[static_cast<size_t>(j)];
    count[static_cast<size_t>(i)] += count[static_cast<size_t>(j)];
    alive[static_cast<size_t>(j)] = 0;
    right[static_cast<size_t>(i)] = right[static_cast<size_t>(j)];
    if (right[static_cast<size_t>(i)] >= 0) left[static_cast<size_t>(right[static_cast<size_t>(i)])] = i;
    ++version[static_cast<size_t>(i)];
    push(i);
    if (left[static_cast<size_t>(i)] >= 0) push(left[static_cast<size_t>(i)]);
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

Eigen::MatrixXd kmeansInitialCentres(const Eigen::MatrixXd& points, int k, const KMeansOptions& options, int restart) {
  const auto n = static_cast<int>(points.rows());
  if (k < 1 || k > n) throw InvalidInput("k-means: k = " + std::to_string(k) + " needs 1 <= k <= " + std::to_string(n) + " points");
  if (!options.weights.empty() && static_cast<int>(options.weights.size()) != n)
    throw InvalidInput("k-means: one weight per point is needed");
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
  Rng rng(options.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(restart));
  auto draw = [&](const std::vector<double>& score) {
    const double total = std::accumulate(score.begin(), score.end(), 0.0);
    if (restart == 0 || !(total > 0.0))
      return static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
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

KMeansResult kmeansFrom(const Eigen::MatrixXd& points, const Eigen::MatrixXd& initial, int maxIterations,
                        const std::vector<double>& weights, Progress* progress) {
  const auto n = static_cast<int>(points.rows());
  const auto k = static_cast<int>(initial.rows());
  if (k == 0 || initial.cols() != points.cols()) throw InvalidInput("k-means: the centres must be given in the points' dimension");
  if (!weights.empty() && static_cast<int>(weights.size()) != n) throw InvalidInput("k-means: one weight per point is needed");
  auto weight = [&](int i) { return weights.empty() ? 1.0 : weights[static_cast<size_t>(i)]; };
  KMeansResult r;
  r.centres = initial;
  r.labels.assign(static_cast<size_t>(n), 0);
  std::vector<double> upper(static_cast<size_t>(n)), lower(static_cast<size_t>(n));
  // Every point's exact nearest and second nearest centre, once.
  auto assignFully = [&](int i) {
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    int best = 0;
    for (int c = 0; c < k; ++c) {
      const double d = (points.row(i) - r.centres.row(c)).squaredNorm();
      if (d < d1) {
        d2 = d1;
        d1 = d;
        best = c;
      } else if (d < d2) {
        d2 = d;
      }
    }
    r.distanceEvaluations += k;
    r.labels[static_cast<size_t>(i)] = best;
    upper[static_cast<size_t>(i)] = std::sqrt(d1);
    lower[static_cast<size_t>(i)] = std::sqrt(d2);
  };
  for (int i = 0; i < n; ++i) assignFully(i);
  const auto d = points.cols();
  Eigen::MatrixXd sums(k, d);
  std::vector<double> mass(static_cast<size_t>(k));
  std::vector<double> half(static_cast<size_t>(k)), moved(static_cast<size_t>(k));
  for (int it = 0; it < maxIterations; ++it) {
    checkpoint(progress, static_cast<double>(it) / std::max(1, maxIterations), "k-means");
    // New centres: weighted means of their groups.
    sums.setZero();
    std::fill(mass.begin(), mass.end(), 0.0);
    for (int i = 0; i < n; ++i) {
      sums.row(r.labels[static_cast<size_t>(i)]) += weight(i) * points.row(i);
      mass[static_cast<size_t>(r.labels[static_cast<size_t>(i)])] += weight(i);
    }
    Eigen::MatrixXd next = r.centres;
    for (int c = 0; c < k; ++c)
      if (mass[static_cast<size_t>(c)] > 0.0) next.row(c) = sums.row(c) / mass[static_cast<size_t>(c)];
    // An empty group takes the point farthest from its centre (which only lowers the error).
    for (int c = 0; c < k; ++c) {
      if (mass[static_cast<size_t>(c)] > 0.0) continue;
      int far = 0;
      double worst = -1.0;
      for (int i = 0; i < n; ++i) {
        const double e = weight(i) * (points.row(i) - next.row(r.labels[static_cast<size_t>(i)])).squaredNorm();
        if (e > worst) {
          worst = e;
          far = i;
        }
      }
      next.row(c) = points.row(far);
      r.labels[static_cast<size_t>(far)] = c;
      mass[static_cast<size_t>(c)] = weight(far);
      upper[static_cast<size_t>(far)] = 0.0;  // at its centre now; the bound to the others is unknown
      lower[static_cast<size_t>(far)] = 0.0;
    }
    double maxMove = 0.0, secondMove = 0.0;
    int maxMover = -1;
    for (int c = 0; c < k; ++c) {
      moved[static_cast<size_t>(c)] = (next.row(c) - r.centres.row(c)).norm();
      if (moved[static_cast<size_t>(c)] > maxMove) {
        secondMove = maxMove;
        maxMove = moved[static_cast<size_t>(c)];
        maxMover = c;
      } else if (moved[static_cast<size_t>(c)] > secondMove) {
        secondMove = moved[static_cast<size_t>(c)];
      }
    }
    r.centres = next;
    double error = 0.0;
    for (int i = 0; i < n; ++i) error += weight(i) * (points.row(i) - r.centres.row(r.labels[static_cast<size_t>(i)])).squaredNorm();
    r.errorHistory.push_back(error);
    r.iterations = it + 1;
    // Hamerly: bounds follow the centres' motion; half the distance to the nearest other centre.
    for (int c = 0; c < k; ++c) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int o = 0; o < k; ++o)
        if (o != c) nearest = std::min(nearest, (r.centres.row(c) - r.centres.row(o)).norm());
      half[static_cast<size_t>(c)] = 0.5 * nearest;
    }
    int changed = 0;
    for (int i = 0; i < n; ++i) {
      const int a = r.labels[static_cast<size_t>(i)];
      upper[static_cast<size_t>(i)] += moved[static_cast<size_t>(a)];
      lower[static_cast<size_t>(i)] -= a == maxMover ? secondMove : maxMove;
      const double bound = std::max(half[static_cast<size_t>(a)], lower[static_cast<size_t>(i)]);
      if (upper[static_cast<size_t>(i)] <= bound) continue;
      upper[static_cast<size_t>(i)] = (points.row(i) - r.centres.row(a)).norm();
      ++r.distanceEvaluations;
      if (upper[static_cast<size_t>(i)] <= bound) continue;
      assignFully(i);
      changed += r.labels[static_cast<size_t>(i)] != a;
    }
    if (changed == 0) {
      r.converged = true;
      break;
    }
  }
  r.error = 0.0;
  for (int i = 0; i < n; ++i) r.error += weight(i) * (points.row(i) - r.centres.row(r.labels[static_cast<size_t>(i)])).squaredNorm();
  return r;
}

KMeansResult kmeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options, Progress* progress) {
  if (!points.allFinite()) throw InvalidInput("k-means: the points are not all finite");
  for (double w : options.weights)
    if (!(w > 0.0) || !std::isfinite(w)) throw InvalidInput("k-means: weights must be positive and finite");
  if (options.restarts < 1 || options.maxIterations < 1) throw InvalidInput("k-means: needs at least one restart and one iteration");
  KMeansResult best;
  for (int run = 0; run < options.restarts; ++run) {
    SubProgress sub(progress, static_cast<double>(run) / options.restarts, static_cast<double>(run + 1) / options.restarts);
    KMeansResult r = kmeansFrom(points, kmeansInitialCentres(points, k, options, run), options.maxIterations, options.weights, sub.get());
    r.restart = run;
    if (run == 0 || r.error < best.error) best = std::move(r);
  }
  return best;
}

}  // namespace mien
