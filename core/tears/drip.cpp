#include "core/tears/drip.h"

#include "core/base/errors.h"

#include <cmath>
#include <numbers>

namespace mien {

Vec3 dripFormula(double u, double v, double t, const DripOptions& o) {
  return {o.alpha * std::sin(u) * std::cos(v) / (t * std::cos(u)), o.alpha * std::sin(u) * std::sin(v) / (t * std::cos(u)),
          o.beta * t * std::cos(u) + o.lambda * t};
}

MeshPart dripMesh(double t, const DripOptions& o) {
  if (!(o.alpha > 0.0) || !(o.beta > 0.0) || !(o.lambda >= 0.0) || !std::isfinite(o.alpha) || !std::isfinite(o.beta) ||
      !std::isfinite(o.lambda))
    throw InvalidInput("dripping tear: alpha and beta must be positive and lambda 0 or more");
  if (!(o.uMax > 0.0 && o.uMax < std::numbers::pi / 2 - 1e-3))
    throw InvalidInput("dripping tear: uMax must lie between 0 and pi/2");
  if (o.rings < 2 || o.capRings < 2 || o.segments < 3 || o.rings > 512 || o.capRings > 512 || o.segments > 1024)
    throw InvalidInput("dripping tear: 2 to 512 rings and 3 to 1024 segments");
  if (!(o.minT > 0.0)) throw InvalidInput("dripping tear: the earliest time must be positive");
  const double tt = std::isfinite(t) ? std::max(t, o.minT) : o.minT;
  // The sheet's rim and its tangent there (d/du of (r, z); z runs down the fall, so dz < 0 is up).
  const double um = o.uMax;
  const double rimR = o.alpha * std::tan(um) / tt, rimZ = o.beta * tt * std::cos(um) + o.lambda * tt;
  const Eigen::Vector2d tangent =
      Eigen::Vector2d(o.alpha / (tt * std::cos(um) * std::cos(um)), -o.beta * tt * std::sin(um)).normalized();
  // The cap's profile in (r, z): Hermite from the rim (along the sheet) to the top pole (level, inward).
  const Eigen::Vector2d p0(rimR, rimZ), p1(0.0, rimZ - rimR), m0 = rimR * tangent, m1(-rimR, 0.0);
  const auto cap = [&](double s) -> Eigen::Vector2d {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
  };
  MeshPart m;
  m.name = "tear_drop";
  const int S = o.segments;
  const int sheetRings = o.rings, capRings = o.capRings;
  // Vertices: the tip, sheetRings rings (u = uMax·i/rings, i = 1..rings), capRings − 1 cap rings, the top pole.
  const int ringCount = sheetRings + capRings - 1;
  m.positions.resize(2 + ringCount * S, 3);
  m.positions.row(0) = dripFormula(0.0, 0.0, tt, o).transpose();
  int row = 1;
  for (int i = 1; i <= sheetRings; ++i) {
    const double u = um * i / sheetRings;
    for (int k = 0; k < S; ++k) m.positions.row(row++) = dripFormula(u, 2.0 * std::numbers::pi * k / S, tt, o).transpose();
  }
  for (int i = 1; i < capRings; ++i) {
    const Eigen::Vector2d q = cap(static_cast<double>(i) / capRings);
    for (int k = 0; k < S; ++k) {
      const double v = 2.0 * std::numbers::pi * k / S;
      m.positions.row(row++) << q.x() * std::cos(v), q.x() * std::sin(v), q.y();
    }
  }
  const int top = row;
  m.positions.row(top) << 0.0, 0.0, p1.y();
  // Faces, counter-clockwise seen from outside: the tip (vertex 0) is the lowest point, rings go up.
  const auto ring = [S](int i, int k) { return 1 + i * S + ((k % S) + S) % S; };
  for (int k = 0; k < S; ++k) m.faces.add({0, ring(0, k), ring(0, k + 1)});
  for (int i = 0; i + 1 < ringCount; ++i)
    for (int k = 0; k < S; ++k) m.faces.add({ring(i, k), ring(i + 1, k), ring(i + 1, k + 1), ring(i, k + 1)});
  for (int k = 0; k < S; ++k) m.faces.add({ring(ringCount - 1, k + 1), ring(ringCount - 1, k), top});
  return m;
}

}  // namespace mien
