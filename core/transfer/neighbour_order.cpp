#include "core/transfer/neighbour_order.h"

#include "core/base/errors.h"
#include "core/mesh/face_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mien {

OrderCheckResult checkNeighbourOrder(const MatrixX3d& templateV, const PolygonList& faces, const MatrixX3d& mapped,
                                     const MatrixX3d& normals, const OrderCheckOptions& options) {
  const Eigen::Index n = templateV.rows();
  if (mapped.rows() != n || normals.rows() != n) throw InvalidInput("neighbour order: template, mapped and normal counts differ");
  if (!options.mask.empty() && static_cast<Eigen::Index>(options.mask.size()) != n)
    throw InvalidInput("neighbour order: the mask needs one flag per vertex");
  if (!mapped.allFinite() || !normals.allFinite()) throw InvalidInput("neighbour order: NaN or infinite input");
  auto checked = [&](int v) { return options.mask.empty() || options.mask[static_cast<size_t>(v)] != 0; };
  const FaceMesh mesh(templateV, faces);
  const MatrixX3i T = faces.triangulate();
  OrderCheckResult r;
  // Scale for "overlapping": the mean mapped edge length over the triangles.
  double edgeSum = 0.0;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int k = 0; k < 3; ++k) edgeSum += (mapped.row(T(t, k)) - mapped.row(T(t, (k + 1) % 3))).norm();
  const double meanEdge = T.rows() > 0 ? edgeSum / static_cast<double>(3 * T.rows()) : 1.0;
  const double eps = options.overlap * std::max(meanEdge, 1e-300);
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

  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (int v = 0; v < n; ++v) {
    if (!checked(v)) continue;
    const std::vector<int> ring = mesh.oneRing(v);
    if (ring.size() < 2) continue;
    Vec3 nrm = normals.row(v).transpose();
    if (nrm.norm() < 1e-12) continue;
    nrm.normalize();
    // A tangent frame at w_v.
    const Vec3 e1 = (std::abs(nrm.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(nrm).normalized();
    const Vec3 e2 = nrm.cross(e1);
    const Vec3 p = mapped.row(v).transpose();
    std::vector<double> angles;
    for (int u : ring) {
      const Vec3 d = mapped.row(u).transpose() - p;
      const Vec3 tangent = d - d.dot(nrm) * nrm;
      if (tangent.norm() <= eps) continue;  // overlapping neighbours are allowed
      angles.push_back(std::atan2(tangent.dot(e2), tangent.dot(e1)));
    }
    if (angles.size() < 2) continue;
    const bool closed = !mesh.isBoundaryVertex(v);
    double total = 0.0;
    bool wrong = false;
    const size_t steps = closed ? angles.size() : angles.size() - 1;
    for (size_t k = 0; k < steps; ++k) {
      double d = angles[(k + 1) % angles.size()] - angles[k];
      while (d <= -std::numbers::pi) d += kTwoPi;
      while (d > std::numbers::pi) d -= kTwoPi;
      if (d < -1e-9) wrong = true;
      total += d;
    }
    if (closed && total > kTwoPi + 1e-6) wrong = true;  // the neighbours go round twice
    if (closed && total < 1e-6 && angles.size() >= 3) wrong = true;
    if (wrong) {
      r.orderChanged.push_back(v);
      bad[static_cast<size_t>(v)] = 1;
    }
  }
  for (int v = 0; v < n; ++v)
    if (bad[static_cast<size_t>(v)]) r.violations.push_back(v);
  return r;
}

}  // namespace mien
