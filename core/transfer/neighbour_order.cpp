#include "core/transfer/neighbour_order.h"

#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mien {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Signed turns between consecutive ring neighbours around v, in the tangent plane of `normal`; NaN
// where a neighbour overlaps the centre (allowed, skipped).
std::vector<double> turns(const MatrixX3d& P, int v, const std::vector<int>& ring, const Vec3& normal, bool closed, double tol) {
  const Vec3 e1 = (std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
  const Vec3 e2 = normal.cross(e1);
  std::vector<double> angle(ring.size(), std::nan(""));
  for (size_t k = 0; k < ring.size(); ++k) {
    const Vec3 d = (P.row(ring[k]) - P.row(v)).transpose();
    const Vec3 t = d - d.dot(normal) * normal;
    if (t.norm() > tol) angle[k] = std::atan2(t.dot(e2), t.dot(e1));
  }
  std::vector<double> out;
  const size_t steps = closed ? ring.size() : ring.size() - 1;
  for (size_t k = 0; k < steps; ++k) {
    const double a0 = angle[k], a1 = angle[(k + 1) % ring.size()];
    double d = a1 - a0;
    while (d <= -std::numbers::pi) d += kTwoPi;
    while (d > std::numbers::pi) d -= kTwoPi;
    out.push_back(std::isnan(a0) || std::isnan(a1) ? std::nan("") : d);
  }
  return out;
}
}  // namespace

NeighbourOrderCheck::NeighbourOrderCheck(const MatrixX3d& templateV, const PolygonList& faces, const OrderCheckOptions& options)
    : m_vertexCount(templateV.rows()), m_triangles(faces.triangulate()), m_mask(options.mask), m_overlap(options.overlap) {
  const Eigen::Index n = m_vertexCount;
  if (!m_mask.empty() && static_cast<Eigen::Index>(m_mask.size()) != n)
    throw InvalidInput("neighbour order: the mask needs one flag per vertex");
  auto checked = [&](int v) { return m_mask.empty() || m_mask[static_cast<size_t>(v)] != 0; };
  const FaceMesh mesh(templateV, faces);
  const MatrixX3d normals = mesh.vertexNormals();
  m_rings.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) {
    if (!checked(v) || normals.row(v).norm() < 1e-12) continue;
    Ring& r = m_rings[static_cast<size_t>(v)];
    const std::vector<int> full = mesh.oneRing(v);
    for (int u : full)
      if (checked(u)) r.neighbours.push_back(u);  // neighbours outside the fitted part are not on the target
    if (r.neighbours.size() < 2) {
      r.neighbours.clear();
      continue;
    }
    r.closed = !mesh.isBoundaryVertex(v) && r.neighbours.size() == full.size();
    // The template's own turns are the reference: where its surface is so curved that its neighbours
    // already turn back in the tangent plane (nostril rims, eyelid margins), that is no change.
    r.turns = turns(templateV, v, r.neighbours, normals.row(v).transpose().normalized(), r.closed, 0.0);
  }
}

OrderCheckResult NeighbourOrderCheck::operator()(const MatrixX3d& mapped, const MatrixX3d& normals) const {
  const Eigen::Index n = m_vertexCount;
  if (mapped.rows() != n || normals.rows() != n) throw InvalidInput("neighbour order: template, mapped and normal counts differ");
  if (!mapped.allFinite() || !normals.allFinite()) throw InvalidInput("neighbour order: NaN or infinite input");
  auto checked = [&](int v) { return m_mask.empty() || m_mask[static_cast<size_t>(v)] != 0; };
  const MatrixX3i& T = m_triangles;
  OrderCheckResult r;
  // Scale for "overlapping": the mean mapped edge length over the triangles.
  double edgeSum = 0.0;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int k = 0; k < 3; ++k) edgeSum += (mapped.row(T(t, k)) - mapped.row(T(t, (k + 1) % 3))).norm();
  const double meanEdge = T.rows() > 0 ? edgeSum / static_cast<double>(3 * T.rows()) : 1.0;
  const double eps = m_overlap * std::max(meanEdge, 1e-300);
  std::vector<char> bad(static_cast<size_t>(n), 0);

  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const int a = T(t, 0), b = T(t, 1), c = T(t, 2);
    if (!checked(a) || !checked(b) || !checked(c)) continue;
    const Vec3 m = (mapped.row(b) - mapped.row(a)).cross(mapped.row(c) - mapped.row(a)).transpose();
    const Vec3 ref = (normals.row(a) + normals.row(b) + normals.row(c)).transpose();
    if (m.norm() <= eps * eps) {
      ++r.degenerateTriangles;
      continue;
    }
    if (m.dot(ref) < 0.0) {
      r.flippedTriangles.push_back(static_cast<int>(t));
      bad[static_cast<size_t>(a)] = bad[static_cast<size_t>(b)] = bad[static_cast<size_t>(c)] = 1;
    }
  }

  for (int v = 0; v < n; ++v) {
    const Ring& ring = m_rings[static_cast<size_t>(v)];
    if (ring.neighbours.empty()) continue;
    Vec3 nm = normals.row(v).transpose();
    if (nm.norm() < 1e-12) continue;
    nm.normalize();
    const std::vector<double> now = turns(mapped, v, ring.neighbours, nm, ring.closed, eps);
    bool wrong = false, complete = true;
    double totalRef = 0.0, totalNow = 0.0;
    for (size_t k = 0; k < ring.turns.size(); ++k) {
      if (std::isnan(now[k]) || std::isnan(ring.turns[k])) {
        complete = false;
        continue;
      }
      // A turn of about half a circle reads as +π or -π: take the reading nearest the template's.
      double turn = now[k];
      if (turn - ring.turns[k] > std::numbers::pi) turn -= kTwoPi;
      if (turn - ring.turns[k] < -std::numbers::pi) turn += kTwoPi;
      if (ring.turns[k] > 1e-9 && turn < -1e-9) wrong = true;
      totalRef += ring.turns[k];
      totalNow += turn;
    }
    if (ring.closed && complete && std::abs(totalNow - totalRef) > std::numbers::pi) wrong = true;  // wound round another time
    if (wrong) {
      r.orderChanged.push_back(v);
      bad[static_cast<size_t>(v)] = 1;
    }
  }
  for (int v = 0; v < n; ++v)
    if (bad[static_cast<size_t>(v)]) r.violations.push_back(v);
  return r;
}

OrderCheckResult checkNeighbourOrder(const MatrixX3d& templateV, const PolygonList& faces, const MatrixX3d& mapped,
                                     const MatrixX3d& normals, const OrderCheckOptions& options) {
  if (mapped.rows() != templateV.rows() || normals.rows() != templateV.rows())
    throw InvalidInput("neighbour order: template, mapped and normal counts differ");
  return NeighbourOrderCheck(templateV, faces, options)(mapped, normals);
}

}  // namespace mien
