#include "core/transfer/self_check.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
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

SelfCheck::SelfCheck(const FitResult& fit, const MatrixX3d& targetV, const PolygonList& targetF, const TargetReadout& readout)
    : m_fit(fit), m_targetV(targetV), m_readout(readout), m_targetT(targetF.triangulate()) {
  if (m_targetT.rows() == 0) throw InvalidInput("self-check: the target has no faces");
  const TriangleIndex surface(targetV, m_targetT);
  const OpeningMap& openings = readout.targetOpenings();
  for (size_t i = 0; i < fit.mask.size(); ++i)
    if (fit.mask[i]) m_rows.push_back(static_cast<int>(i));
  m_points.resize(m_rows.size());
  m_region.assign(m_rows.size(), kRegionRest);
  parallelFor(static_cast<int>(m_rows.size()), 256, [&](int from, int to) {
    for (auto k = static_cast<size_t>(from); k < static_cast<size_t>(to); ++k) {
      const Vec3 p = fit.fitted.row(m_rows[k]).transpose();
      m_points[k] = surface.closestPoint(p).point;
      for (const Opening& o : openings.openings)
        if ((p - o.centre).norm() <= 0.75 * o.width) m_region[k] = o.name == "mouth" ? kRegionMouth : kRegionEyes;
    }
  });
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
