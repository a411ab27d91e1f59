#include "core/transfer/self_check.h"

#include "core/base/errors.h"
#include "core/spatial/triangle_index.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace mien {

const char* selfCheckRegionName(int region) {
  switch (region) {
    case kRegionEyes:
      return "eyes";
    case kRegionMouth:
      return "mouth";
    default:
      return "rest";
  }
}

namespace {
// Signed height of an upper-arc point over the lower arc's nearest point, along `up`.
double heightOverLower(const Opening& o, const MatrixX3d& posed, size_t k, const Vec3& up) {
  const Vec3 p = posed.row(o.upperArc[k]).transpose();
  double best = std::numeric_limits<double>::infinity();
  Vec3 closest = p;
  for (size_t m = 0; m + 1 < o.lowerArc.size(); ++m) {
    const Vec3 a = posed.row(o.lowerArc[m]).transpose(), b = posed.row(o.lowerArc[m + 1]).transpose();
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    const Vec3 c = a + t * (b - a);
    if ((c - p).norm() < best) {
      best = (c - p).norm();
      closest = c;
    }
  }
  return (p - closest).dot(up);
}
}  // namespace

int openingCrossings(const Opening& o, const MatrixX3d& rest, const MatrixX3d& posed, const Vec3& up) {
  if (o.upperArc.size() < 3 || o.lowerArc.size() < 2) return 0;
  const double tolerance = 0.02 * o.width;
  int count = 0;
  for (size_t k = 1; k + 1 < o.upperArc.size(); ++k)
    count += heightOverLower(o, posed, k, up) < -tolerance && heightOverLower(o, rest, k, up) >= -tolerance;
  return count;
}

Vec3 faceUp(const OpeningMap& openings) {
  const int l = openings.find("eye_L"), r = openings.find("eye_R"), m = openings.find("mouth");
  if (l < 0 || r < 0 || m < 0) return Vec3::UnitY();
  const Vec3 eyes = 0.5 * (openings.openings[static_cast<size_t>(l)].centre + openings.openings[static_cast<size_t>(r)].centre);
  const Vec3 up = eyes - openings.openings[static_cast<size_t>(m)].centre;
  return up.norm() > 0.0 ? Vec3(up.normalized()) : Vec3::UnitY();
}

SelfCheck::SelfCheck(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV, const PolygonList& targetF,
                     const TargetReadout& readout)
    : m_fit(fit), m_targetV(targetV), m_readout(readout), m_targetT(targetF.triangulate()) {
  (void)templateF;
  if (m_targetT.rows() == 0) throw InvalidInput("self-check: the target has no faces");
  const TriangleIndex surface(targetV, m_targetT);
  const OpeningMap& openings = readout.targetOpenings();
  for (size_t i = 0; i < fit.mask.size(); ++i)
    if (fit.mask[i]) m_rows.push_back(static_cast<int>(i));
  m_points.resize(m_rows.size());
  m_region.assign(m_rows.size(), kRegionRest);
#pragma omp parallel for schedule(dynamic, 256)
  for (size_t k = 0; k < m_rows.size(); ++k) {
    const Vec3 p = fit.fitted.row(m_rows[k]).transpose();
    m_points[k] = surface.closestPoint(p).point;
    for (const Opening& o : openings.openings)
      if ((p - o.centre).norm() <= 0.75 * o.width) m_region[k] = o.name == "mouth" ? kRegionMouth : kRegionEyes;
  }
  m_up = faceUp(openings);
}

SelfCheck::~SelfCheck() = default;

SelfCheckFigures SelfCheck::operator()(const MatrixX3d& fittedOffsets, const MatrixX3d& targetOffsets, int worstCount) const {
  if (fittedOffsets.rows() != m_fit.fitted.rows() || targetOffsets.rows() != m_targetV.rows())
    throw InvalidInput("self-check: the offsets do not match the fitted template and the target");
  SelfCheckFigures out;
  out.perVertex.assign(static_cast<size_t>(m_fit.fitted.rows()), 0.0);
  const double unit = 100.0 / std::max(m_fit.targetDiagonal, 1e-300);
  double sum[kRegionCount] = {0, 0, 0};
  int count[kRegionCount] = {0, 0, 0};
  for (size_t k = 0; k < m_rows.size(); ++k) {
    const SurfacePoint& p = m_points[k];
    Vec3 back = Vec3::Zero();
    for (int c = 0; c < 3; ++c) back += p.bary(c) * targetOffsets.row(m_targetT(p.face, c)).transpose();
    const double e = unit * (back - fittedOffsets.row(m_rows[k]).transpose()).norm();
    out.perVertex[static_cast<size_t>(m_rows[k])] = e;
    sum[m_region[k]] += e;
    ++count[m_region[k]];
    out.maxPercent[m_region[k]] = std::max(out.maxPercent[m_region[k]], e);
  }
  for (int r = 0; r < kRegionCount; ++r) out.meanPercent[r] = count[r] ? sum[r] / count[r] : 0.0;
  std::vector<int> order = m_rows;
  const size_t keep = std::min(order.size(), static_cast<size_t>(std::max(worstCount, 0)));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](int a, int b) { return out.perVertex[static_cast<size_t>(a)] > out.perVertex[static_cast<size_t>(b)]; });
  out.worst.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep));

  // Contact figures on both meshes.
  const OpeningMap& target = m_readout.targetOpenings();
  const OpeningMap& tmpl = m_readout.templateOpenings();
  const MatrixX3d targetPosed = m_targetV + targetOffsets, templatePosed = m_fit.fitted + fittedOffsets;
  auto opening = [](const OpeningMap& map, const char* name, const MatrixX3d& rest, const MatrixX3d& posed) {
    const int o = map.find(name);
    if (o < 0) return -1.0;
    const double before = openingGap(map.openings[static_cast<size_t>(o)], rest);
    return before > 0.0 ? 100.0 * openingGap(map.openings[static_cast<size_t>(o)], posed) / before : -1.0;
  };
  out.eyeOpeningL = opening(target, "eye_L", m_targetV, targetPosed);
  out.eyeOpeningR = opening(target, "eye_R", m_targetV, targetPosed);
  out.templateEyeOpeningL = opening(tmpl, "eye_L", m_fit.fitted, templatePosed);
  out.templateEyeOpeningR = opening(tmpl, "eye_R", m_fit.fitted, templatePosed);
  if (const int m = target.find("mouth"); m >= 0) {
    out.lipGap = openingGap(target.openings[static_cast<size_t>(m)], targetPosed);
    out.lipCrossings = openingCrossings(target.openings[static_cast<size_t>(m)], m_targetV, targetPosed, m_up);
  }
  if (const int m = tmpl.find("mouth"); m >= 0)
    out.templateLipGap = openingGap(tmpl.openings[static_cast<size_t>(m)], templatePosed);
  return out;
}

}  // namespace mien
