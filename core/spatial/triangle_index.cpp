#include "core/spatial/triangle_index.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mien {

namespace {
constexpr int kLeafSize = 8;

double boxDistance2(const Box3& b, const Vec3& p) {
  const Vec3 d = (b.min - p).cwiseMax(Vec3::Zero()).cwiseMax(p - b.max);
  return d.squaredNorm();
}

bool rayHitsBox(const Box3& b, const Vec3& o, const Vec3& invDir, double tMax) {
  double t0 = 0.0, t1 = tMax;
  for (int k = 0; k < 3; ++k) {
    double a = (b.min[k] - o[k]) * invDir[k], c = (b.max[k] - o[k]) * invDir[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}
}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& bary) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return bary = Vec3(1, 0, 0), a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bary = Vec3(0, 1, 0), b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    bary = Vec3(1 - v, v, 0);
    return a + v * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return bary = Vec3(0, 0, 1), c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    bary = Vec3(1 - w, 0, w);
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    bary = Vec3(0, 1 - w, w);
    return b + w * (c - b);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return bary = Vec3(1, 0, 0), a;  // zero-area triangle
  const double v = vb / denom, w = vc / denom;
  bary = Vec3(1 - v - w, v, w);
  return a + v * ab + w * ac;
}

TriangleIndex::TriangleIndex(const MatrixX3d& V, const MatrixX3i& F) : m_V(V), m_F(F) {
  if (F.rows() == 0) throw InvalidInput("triangle index: no triangles");
  if (!V.allFinite()) throw InvalidInput("triangle index: non-finite coordinates");
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()) throw InvalidInput("triangle index: vertex index out of range");
  std::vector<Vec3> centroids(static_cast<size_t>(F.rows()));
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    centroids[static_cast<size_t>(t)] = (V.row(F(t, 0)) + V.row(F(t, 1)) + V.row(F(t, 2))).transpose() / 3.0;
  m_order.resize(static_cast<size_t>(F.rows()));
  std::iota(m_order.begin(), m_order.end(), 0);
  m_nodes.reserve(static_cast<size_t>(2 * F.rows() / kLeafSize + 2));
  build(0, static_cast<int>(F.rows()), centroids);
}

int TriangleIndex::build(int begin, int end, std::vector<Vec3>& centroids) {
  const int id = static_cast<int>(m_nodes.size());
  m_nodes.emplace_back();
  Box3 box, cbox;
  for (int i = begin; i < end; ++i) {
    const int t = m_order[static_cast<size_t>(i)];
    for (int k = 0; k < 3; ++k) box.extend(m_V.row(m_F(t, k)).transpose());
    cbox.extend(centroids[static_cast<size_t>(t)]);
  }
  m_nodes[static_cast<size_t>(id)].box = box;
  if (end - begin <= kLeafSize) {
    m_nodes[static_cast<size_t>(id)].begin = begin;
    m_nodes[static_cast<size_t>(id)].end = end;
    return id;
  }
  int axis = 0;
  cbox.size().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end, [&](int a, int b) {
    return centroids[static_cast<size_t>(a)][axis] < centroids[static_cast<size_t>(b)][axis];
  });
  const int left = build(begin, mid, centroids);
  const int right = build(mid, end, centroids);
  m_nodes[static_cast<size_t>(id)].left = left;
  m_nodes[static_cast<size_t>(id)].right = right;
  return id;
}

void TriangleIndex::closestIn(int nodeId, const Vec3& q, SurfaceHit& best) const {
  const Node& node = m_nodes[static_cast<size_t>(nodeId)];
  if (node.left < 0) {
    for (int i = node.begin; i < node.end; ++i) {
      const int t = m_order[static_cast<size_t>(i)];
      Vec3 bary;
      const Vec3 p = closestPointOnTriangle(q, m_V.row(m_F(t, 0)), m_V.row(m_F(t, 1)), m_V.row(m_F(t, 2)), bary);
      const double d = (p - q).squaredNorm();
      if (d < best.distance) {
        best.distance = d;
        best.position = p;
        best.point = {t, bary};
      }
    }
    return;
  }
  const int a = node.left, b = node.right;
  const double da = boxDistance2(m_nodes[static_cast<size_t>(a)].box, q);
  const double db = boxDistance2(m_nodes[static_cast<size_t>(b)].box, q);
  const int first = da <= db ? a : b, second = da <= db ? b : a;
  const double dFirst = std::min(da, db), dSecond = std::max(da, db);
  if (dFirst < best.distance) closestIn(first, q, best);
  if (dSecond < best.distance) closestIn(second, q, best);
}

SurfaceHit TriangleIndex::closestPoint(const Vec3& query) const {
  SurfaceHit best;
  best.distance = std::numeric_limits<double>::infinity();
  closestIn(0, query, best);
  best.distance = std::sqrt(best.distance);
  return best;
}

std::optional<SurfaceHit> TriangleIndex::raycast(const Vec3& origin, const Vec3& direction, double maxS) const {
  if (!(direction.squaredNorm() > 0) || !direction.allFinite() || !origin.allFinite()) return std::nullopt;
  const Vec3 inv = direction.cwiseInverse();
  double bestT = maxS;
  SurfaceHit hit;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = m_nodes[static_cast<size_t>(stack.back())];
    stack.pop_back();
    if (!rayHitsBox(node.box, origin, inv, bestT)) continue;
    if (node.left >= 0) {
      stack.push_back(node.left);
      stack.push_back(node.right);
      continue;
    }
    for (int i = node.begin; i < node.end; ++i) {
      const int t = m_order[static_cast<size_t>(i)];
      const Vec3 a = m_V.row(m_F(t, 0)), b = m_V.row(m_F(t, 1)), c = m_V.row(m_F(t, 2));
      // Moller-Trumbore, two-sided.
      const Vec3 e1 = b - a, e2 = c - a, pv = direction.cross(e2);
      const double det = e1.dot(pv);
      if (std::abs(det) < 1e-300) continue;
      const double invDet = 1.0 / det;
      const Vec3 tv = origin - a;
      const double u = tv.dot(pv) * invDet;
      if (u < 0 || u > 1) continue;
      const Vec3 qv = tv.cross(e1);
      const double v = direction.dot(qv) * invDet;
      if (v < 0 || u + v > 1) continue;
      const double s = e2.dot(qv) * invDet;
      if (s >= 0 && s < bestT) {
        bestT = s;
        hit.point = {t, Vec3(1 - u - v, u, v)};
        hit.position = origin + s * direction;
        hit.distance = s;
      }
    }
  }
  if (!hit.point.valid()) return std::nullopt;
  return hit;
}

Vec3 TriangleIndex::position(const SurfacePoint& p) const {
  if (p.face < 0 || p.face >= m_F.rows()) throw InvalidInput("triangle index: surface point on a missing triangle");
  return p.bary[0] * m_V.row(m_F(p.face, 0)).transpose() + p.bary[1] * m_V.row(m_F(p.face, 1)).transpose() +
         p.bary[2] * m_V.row(m_F(p.face, 2)).transpose();
}

std::shared_ptr<const TriangleIndex> buildTriangleIndex(const MatrixX3d& V, const MatrixX3i& F, Progress* progress,
                                                        double fraction, const std::string& stage) {
  if (!progress) return std::make_shared<const TriangleIndex>(V, F);
  checkpoint(progress, fraction, stage);
  // The work owns copies of its input: on Cancel it finishes in the background after the caller has gone.
  auto input = std::make_shared<const std::pair<MatrixX3d, MatrixX3i>>(V, F);
  return runCancellable(progress, fraction, stage,
                        [input] { return std::make_shared<const TriangleIndex>(input->first, input->second); });
}

}  // namespace mien
