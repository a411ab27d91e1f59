#include "core/transfer/target_readout.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/mesh/normals.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace mien {

namespace {

// Each vertex's share of a polyline's length from its start.
std::vector<double> shares(const std::vector<int>& arc, const MatrixX3d& V) {
  std::vector<double> out(arc.size(), 0.0);
  for (size_t k = 1; k < arc.size(); ++k) out[k] = out[k - 1] + (V.row(arc[k]) - V.row(arc[k - 1])).norm();
  for (double& x : out) x /= std::max(out.back(), 1e-300);
  return out;
}

// The value at share `t` of a polyline whose vertices sit at `along` (increasing).
double atShare(const std::vector<double>& along, const std::vector<double>& values, double t) {
  const auto it = std::lower_bound(along.begin(), along.end(), t);
  if (it == along.begin()) return values.front();
  if (it == along.end()) return values.back();
  const size_t k = static_cast<size_t>(it - along.begin());
  const double span = along[k] - along[k - 1];
  const double s = span > 0.0 ? (t - along[k - 1]) / span : 0.0;
  return (1.0 - s) * values[k - 1] + s * values[k];
}

OpeningSide otherSide(OpeningSide s) {
  return s == OpeningSide::Upper ? OpeningSide::Lower : s == OpeningSide::Lower ? OpeningSide::Upper : OpeningSide::None;
}

}  // namespace

// The read surface near one opening for one side: the triangles that do not lie wholly on the other side.
struct TargetReadout::SideIndex {
  std::vector<int> rows;  // into the read triangles
  std::unique_ptr<TriangleIndex> index;
};

// For the facing test: target and fitted normals, the read triangles around each vertex, and an
// index of the fitted vertices.
struct TargetReadout::Facing {
  MatrixX3d targetN, fittedN;
  std::vector<std::vector<int>> around;
  std::vector<int> fittedRows;
  std::unique_ptr<PointIndex> fittedIndex;
};

TargetReadout::TargetReadout(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV,
                             const PolygonList& targetF, const ReadoutOptions& options, Progress* progress)
    : m_options(options) {
  if (!(options.coverNear >= 0.0) || !(options.coverFar > options.coverNear))
    throw InvalidInput("target readout: needs 0 <= coverNear < coverFar");
  if (!(options.openingReach > 0.0) || !(options.rigidTolerance >= 0.0))
    throw InvalidInput("target readout: needs a positive opening reach and a rigid tolerance of at least 0");
  if (!(options.facingCos >= -1.0 && options.facingCos <= 1.0))
    throw InvalidInput("target readout: the facing cosine must lie between -1 and 1");
  m_templateVertices = fit.fitted.rows();
  readSurface(fit, templateF);
  checkpoint(progress, 0.0, "reading out the target");
  const Eigen::Index w = targetV.rows();
  m_points.assign(static_cast<size_t>(w), {});
  m_weight.assign(static_cast<size_t>(w), 0.0);
  const double near = options.coverNear * fit.targetDiagonal;
  const bool withTarget = !targetF.empty();
  // Openings on both meshes, paired by name; per target vertex, the template opening it keeps to.
  std::vector<int> pairedOpening(static_cast<size_t>(w), -1);
  std::vector<std::vector<SideIndex>> sides;  // [template opening][0 upper, 1 lower]
  if (options.openings && withTarget) pairOpenings(fit, templateF, targetV, targetF, pairedOpening, sides, progress);
  std::vector<char> kept(static_cast<size_t>(w), 0);
  readVertices(fit, targetV, targetF, pairedOpening, sides, kept, progress);
  checkpoint(progress, 0.9, "reading out the target");
  for (ReadoutOpening& r : m_openings) {
    const int a = m_templateOpenings.find(r.name);
    for (Eigen::Index j = 0; j < w; ++j)
      r.keptToSide += kept[static_cast<size_t>(j)] && pairedOpening[static_cast<size_t>(j)] == a;
  }
  if (withTarget) findParts(fit, templateF, targetV, targetF, near, progress);
  if (options.seal && withTarget && options.openings) buildSeals(fit, targetV);
  checkpoint(progress, 1.0, "reading out the target");
}

// The surface read: the fitted part, or every component the fit placed.
void TargetReadout::readSurface(const FitResult& fit, const PolygonList& templateF) {
  const auto n = static_cast<int>(fit.fitted.rows());
  std::vector<char> read = fit.mask;
  if (m_options.wholeComponents && !fit.mask.empty()) {
    int count = 0;
    const std::vector<int> component = connectedComponents(templateF, n, &count);
    std::vector<char> placed(static_cast<size_t>(count), 0);
    for (int v = 0; v < n; ++v)
      if (fit.mask[static_cast<size_t>(v)]) placed[static_cast<size_t>(component[static_cast<size_t>(v)])] = 1;
    for (int v = 0; v < n; ++v) read[static_cast<size_t>(v)] = placed[static_cast<size_t>(component[static_cast<size_t>(v)])];
  }
  m_triangles = fittedTriangles(templateF, read);
  if (m_triangles.rows() == 0) throw InvalidInput("target readout: the fit has no fitted triangles");
}

// The read surface near template opening `a` (paired with the target's `o`), once per side.
void TargetReadout::sideIndexes(const FitResult& fit, int a, const Opening& o, std::vector<SideIndex>& out) const {
  const double radius = (m_options.openingReach + 1.0) * o.width;
  for (int s = 0; s < 2; ++s) {
    const OpeningSide other = s == 0 ? OpeningSide::Lower : OpeningSide::Upper;
    SideIndex& side = out.emplace_back();
    for (Eigen::Index f = 0; f < m_triangles.rows(); ++f) {
      bool across = true;
      Vec3 c = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const int v = m_triangles(f, k);
        across = across && m_templateOpenings.opening[static_cast<size_t>(v)] == a &&
                 m_templateOpenings.side[static_cast<size_t>(v)] == other;
        c += fit.fitted.row(v).transpose() / 3.0;
      }
      if (!across && (c - o.centre).norm() <= radius) side.rows.push_back(static_cast<int>(f));
    }
    if (!side.rows.empty()) {
      MatrixX3i sub(static_cast<Eigen::Index>(side.rows.size()), 3);
      for (size_t k = 0; k < side.rows.size(); ++k) sub.row(static_cast<Eigen::Index>(k)) = m_triangles.row(side.rows[k]);
      side.index = std::make_unique<TriangleIndex>(fit.fitted, sub);
    }
  }
}

// Openings on both meshes, paired by name; per target vertex, the template opening it keeps to.
void TargetReadout::pairOpenings(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV,
                                 const PolygonList& targetF, std::vector<int>& pairedOpening,
                                 std::vector<std::vector<SideIndex>>& sides, Progress* progress) {
  const Eigen::Index w = targetV.rows();
  std::vector<std::pair<std::string, int>> onTemplate, onTarget;
  for (const LandmarkPair& p : fit.landmarks.pairs) {
    onTemplate.emplace_back(p.name, p.templateVertex);
    int v = p.targetVertex;
    if (v < 0 || v >= w) {  // a vertex of the split target (FitOptions::subdivideTarget): its nearest own vertex
      Eigen::Index nearest = 0;
      (targetV.rowwise() - p.targetPosition.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
      v = static_cast<int>(nearest);
    }
    onTarget.emplace_back(p.name, v);
  }
  {
    SubProgress part(progress, 0.0, 0.01);
    m_templateOpenings = findOpenings(fit.fitted, templateF, onTemplate, m_options.openingReach, part.get());
  }
  {
    SubProgress part(progress, 0.01, 0.02);
    m_targetOpenings = findOpenings(targetV, targetF, onTarget, m_options.openingReach, part.get());
  }
  sides.resize(m_templateOpenings.openings.size());
  for (const OpeningSpec& spec : faceOpenings()) {
    ReadoutOpening r;
    r.name = spec.name;
    const int a = m_templateOpenings.find(spec.name), b = m_targetOpenings.find(spec.name);
    r.onTemplate = a >= 0;
    r.onTarget = b >= 0;
    for (const std::string& m : m_templateOpenings.missing)
      if (m.rfind(spec.name + ":", 0) == 0) r.note = "template " + m.substr(spec.name.size() + 2);
    for (const std::string& m : m_targetOpenings.missing)
      if (m.rfind(spec.name + ":", 0) == 0) r.note = "target " + m.substr(spec.name.size() + 2);
    if (b >= 0) r.targetLoop = !m_targetOpenings.openings[static_cast<size_t>(b)].upperArc.empty();
    if (a >= 0) r.templateLoop = !m_templateOpenings.openings[static_cast<size_t>(a)].upperArc.empty();
    if (a >= 0 && b >= 0) {
      for (Eigen::Index j = 0; j < w; ++j)
        if (m_targetOpenings.opening[static_cast<size_t>(j)] == b &&
            m_targetOpenings.side[static_cast<size_t>(j)] != OpeningSide::None) {
          if (m_options.keepSides) pairedOpening[static_cast<size_t>(j)] = a;
          ++r.targetVertices;
        }
      if (m_options.keepSides)
        sideIndexes(fit, a, m_targetOpenings.openings[static_cast<size_t>(b)], sides[static_cast<size_t>(a)]);
    }
    m_openings.push_back(std::move(r));
  }
}

// A triangle lies wholly on the other side of template opening `a` from a target vertex of side `s`.
bool TargetReadout::acrossOpening(Eigen::Index f, int a, OpeningSide s) const {
  if (a < 0) return false;
  const OpeningSide other = otherSide(s);
  for (int k = 0; k < 3; ++k) {
    const int v = m_triangles(f, k);
    if (m_templateOpenings.opening[static_cast<size_t>(v)] != a || m_templateOpenings.side[static_cast<size_t>(v)] != other)
      return false;
  }
  return true;
}

std::unique_ptr<TargetReadout::Facing> TargetReadout::facing(const FitResult& fit, const MatrixX3d& targetV,
                                                             const PolygonList& targetF, Progress* progress) const {
  auto f = std::make_unique<Facing>();
  const auto n = static_cast<int>(fit.fitted.rows());
  f->targetN = vertexNormals(targetV, targetF, Vec3(0, 0, 1));
  checkpoint(progress, 0.03, "reading out the target");
  f->fittedN = vertexNormals(fit.fitted, PolygonList::fromTriangles(m_triangles), Vec3(0, 0, 1));
  f->around.resize(static_cast<size_t>(n));
  for (Eigen::Index t = 0; t < m_triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) f->around[static_cast<size_t>(m_triangles(t, k))].push_back(static_cast<int>(t));
  for (int v = 0; v < n; ++v)
    if (!f->around[static_cast<size_t>(v)].empty()) f->fittedRows.push_back(v);
  MatrixX3d P(static_cast<Eigen::Index>(f->fittedRows.size()), 3);
  for (size_t k = 0; k < f->fittedRows.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = fit.fitted.row(f->fittedRows[k]);
  f->fittedIndex = std::make_unique<PointIndex>(P);
  return f;
}

// The nearest read triangle around a nearby vertex that faces the target vertex's way (and keeps to
// its side of opening `a`); an invalid point when there is none.
SurfaceHit TargetReadout::facingHit(const FitResult& fit, const Facing& f, const Vec3& q, const Vec3& nrm, int a,
                                    OpeningSide s) const {
  const KnnResult near16 = f.fittedIndex->knn(q.transpose(), 16);
  double best = std::numeric_limits<double>::infinity();
  SurfaceHit found;
  for (Eigen::Index c = 0; c < near16.indices.cols(); ++c) {
    const int v = f.fittedRows[static_cast<size_t>(near16.indices(0, c))];
    if (f.fittedN.row(v).dot(nrm) < 0.5) continue;
    for (int t : f.around[static_cast<size_t>(v)]) {
      if (acrossOpening(t, a, s)) continue;
      Vec3 bary;
      const Vec3 p =
          closestPointOnTriangle(q, fit.fitted.row(m_triangles(t, 0)).transpose(), fit.fitted.row(m_triangles(t, 1)).transpose(),
                                 fit.fitted.row(m_triangles(t, 2)).transpose(), bary);
      const double d = (p - q).norm();
      if (d < best) {
        best = d;
        found.point = {t, bary};
        found.position = p;
        found.distance = d;
      }
    }
  }
  return found;
}

// Each target vertex's point on the read surface, kept to its side of a paired opening and, with the
// facing test, to a triangle facing its way; its cover weight.
void TargetReadout::readVertices(const FitResult& fit, const MatrixX3d& targetV, const PolygonList& targetF,
                                 const std::vector<int>& pairedOpening, const std::vector<std::vector<SideIndex>>& sides,
                                 std::vector<char>& kept, Progress* progress) {
  const TriangleIndex surface(fit.fitted, m_triangles);
  const Eigen::Index w = targetV.rows();
  const double near = m_options.coverNear * fit.targetDiagonal, far = m_options.coverFar * fit.targetDiagonal;
  const bool facingTest = !targetF.empty() && m_options.facing;
  const std::unique_ptr<Facing> f = targetF.empty() ? nullptr : facing(fit, targetV, targetF, progress);
  std::atomic<int> covered{0}, redirected{0};
  // In blocks, with a checkpoint between them (Cancel is honoured there, a fraction of a second apart).
  constexpr Eigen::Index kBlock = 1 << 16;
  for (Eigen::Index begin = 0; begin < w; begin += kBlock) {
    checkpoint(progress, 0.05 + 0.85 * static_cast<double>(begin) / static_cast<double>(w), "reading out the target");
    const Eigen::Index end = std::min(w, begin + kBlock);
    parallelFor(static_cast<int>(end - begin), 256, [&](int from, int to) {
      int chunkCovered = 0, chunkRedirected = 0;
      for (Eigen::Index j = begin + from; j < begin + to; ++j) {
        const Vec3 q = targetV.row(j).transpose();
        SurfaceHit hit = surface.closestPoint(q);
        const int a = pairedOpening[static_cast<size_t>(j)];
        const OpeningSide s = a >= 0 ? m_targetOpenings.side[static_cast<size_t>(j)] : OpeningSide::None;
        if (a >= 0 && acrossOpening(hit.point.face, a, s)) {
          const SideIndex& side = sides[static_cast<size_t>(a)][s == OpeningSide::Upper ? 0 : 1];
          if (side.index) {
            hit = side.index->closestPoint(q);
            hit.point.face = side.rows[static_cast<size_t>(hit.point.face)];
            kept[static_cast<size_t>(j)] = 1;
          }
        }
        if (facingTest) {
          const Vec3 nrm = f->targetN.row(j).transpose();
          Vec3 at = Vec3::Zero();
          for (int k = 0; k < 3; ++k) at += hit.point.bary(k) * f->fittedN.row(m_triangles(hit.point.face, k)).transpose();
          if (nrm.dot(at) < m_options.facingCos * at.norm()) {
            const SurfaceHit found = facingHit(fit, *f, q, nrm, a, s);
            if (found.point.valid()) {
              hit = found;
              ++chunkRedirected;
            }
          }
        }
        m_points[static_cast<size_t>(j)] = hit.point;
        const double t = std::clamp((hit.distance - near) / (far - near), 0.0, 1.0);
        m_weight[static_cast<size_t>(j)] = 1.0 - t * t * (3.0 - 2.0 * t);
        chunkCovered += hit.distance <= near;
      }
      covered += chunkCovered;
      redirected += chunkRedirected;
    });
  }
  m_covered = covered;
  m_redirected = redirected;
}

// The seal: for each paired opening with a hole on the target, the margins' rest heights and the
// spread of a correction into each side.
void TargetReadout::buildSeals(const FitResult& fit, const MatrixX3d& targetV) {
  m_up = faceUp(m_targetOpenings);
  for (size_t b = 0; b < m_targetOpenings.openings.size(); ++b) {
    const Opening& o = m_targetOpenings.openings[b];
    if (o.upperArc.size() < 3 || o.lowerArc.size() < 2 || m_templateOpenings.find(o.name) < 0) continue;
    Seal seal;
    seal.opening = static_cast<int>(b);
    seal.restHeight = marginHeights(o, targetV, nullptr, m_up);
    seal.along = shares(o.upperArc, targetV);
    if (const int a = m_templateOpenings.find(o.name); a >= 0) {
      const Opening& t = m_templateOpenings.openings[static_cast<size_t>(a)];
      if (t.upperArc.size() >= 3 && t.lowerArc.size() >= 2) {
        seal.templateOpening = a;
        seal.templateRest = marginHeights(t, fit.fitted, nullptr, m_up);
        seal.templateAlong = shares(t.upperArc, fit.fitted);
      }
    }
    const double sigma = o.width / 7.0;
    for (Eigen::Index j = 0; j < targetV.rows(); ++j) {
      if (m_targetOpenings.opening[static_cast<size_t>(j)] != static_cast<std::int8_t>(b)) continue;
      const OpeningSide side = m_targetOpenings.side[static_cast<size_t>(j)];
      const std::vector<int>& arc = side == OpeningSide::Upper ? o.upperArc : o.lowerArc;
      Seal::Spread spread{static_cast<int>(j), {}};
      for (int a : arc) {
        const double d = (targetV.row(j) - targetV.row(a)).norm();
        if (d < 3.0 * sigma) spread.from.emplace_back(a, std::exp(-(d / sigma) * (d / sigma)));
      }
      if (!spread.from.empty()) seal.spread.push_back(std::move(spread));
    }
    m_seals.push_back(std::move(seal));
  }
  m_targetV = targetV;
  if (!m_seals.empty()) m_fitted = fit.fitted;
}

void TargetReadout::sealOpenings(MatrixX3d& out, const MatrixX3d& fittedDeltas) const {
  for (const Seal& seal : m_seals) {
    const Opening& o = m_targetOpenings.openings[static_cast<size_t>(seal.opening)];
    // How far the margins may pass each other: as far as at rest, or as the template's own do.
    std::vector<double> allowed(o.upperArc.size());
    std::vector<double> templatePosed;
    if (seal.templateOpening >= 0)
      templatePosed =
          marginHeights(m_templateOpenings.openings[static_cast<size_t>(seal.templateOpening)], m_fitted, &fittedDeltas, m_up);
    for (size_t k = 0; k < allowed.size(); ++k) {
      allowed[k] = std::min(seal.restHeight[k], 0.0);
      if (!templatePosed.empty()) {
        const double rest = atShare(seal.templateAlong, seal.templateRest, seal.along[k]);
        const double posed = atShare(seal.templateAlong, templatePosed, seal.along[k]);
        allowed[k] += std::min(0.0, posed - std::min(rest, 0.0));
      }
    }
    // The margins posed: upper arc, then lower arc, as rows of a small matrix.
    const size_t nu = o.upperArc.size(), nl = o.lowerArc.size();
    MatrixX3d posed(static_cast<Eigen::Index>(nu + nl), 3);
    std::vector<int> lower(nl);
    auto pose = [&] {
      for (size_t k = 0; k < nu; ++k)
        posed.row(static_cast<Eigen::Index>(k)) = m_targetV.row(o.upperArc[k]) + out.row(o.upperArc[k]);
      for (size_t k = 0; k < nl; ++k)
        posed.row(static_cast<Eigen::Index>(nu + k)) = m_targetV.row(o.lowerArc[k]) + out.row(o.lowerArc[k]);
    };
    for (size_t k = 0; k < nl; ++k) lower[k] = static_cast<int>(nu + k);
    pose();
    std::map<int, double> correction;  // arc vertex -> move along up
    for (size_t k = 1; k + 1 < nu; ++k) {
      const Vec3 p = posed.row(static_cast<Eigen::Index>(k)).transpose();
      const PolylinePoint at = nearestOnPolyline(lower, posed, p);
      const double h = (p - at.point).dot(m_up);
      if (h >= allowed[k]) continue;
      const double half = 0.5 * (allowed[k] - h);
      double& up = correction[o.upperArc[k]];
      up = std::max(up, half);
      double& a = correction[o.lowerArc[at.segment]];
      a = std::min(a, -half * (1.0 - at.t));
      double& b = correction[o.lowerArc[at.segment + 1]];
      b = std::min(b, -half * at.t);
    }
    if (correction.empty()) continue;
    // Spread into each side: a weighted mean of the nearby margin corrections, fading with distance.
    for (const Seal::Spread& s : seal.spread) {
      double sum = 0.0, total = 0.0, nearest = 0.0;
      for (const auto& [a, weight] : s.from) {
        const auto it = correction.find(a);
        sum += weight * (it == correction.end() ? 0.0 : it->second);
        total += weight;
        nearest = std::max(nearest, weight);
      }
      if (total > 0.0) out.row(s.vertex) += (nearest * sum / total) * m_up.transpose();
    }
    // What the spread left of a crossing, the upper margin takes up itself: the margins meet.
    pose();
    for (size_t k = 1; k + 1 < nu; ++k) {
      const Vec3 p = posed.row(static_cast<Eigen::Index>(k)).transpose();
      const double h = (p - nearestOnPolyline(lower, posed, p).point).dot(m_up);
      if (h < allowed[k]) out.row(o.upperArc[k]) += (allowed[k] - h) * m_up.transpose();
    }
  }
}

void TargetReadout::findParts(const FitResult& fit, const PolygonList& templateF, const MatrixX3d& targetV,
                              const PolygonList& targetF, double near, Progress* progress) {
  int targetCount = 0;
  const std::vector<int> targetComponent = connectedComponents(targetF, static_cast<int>(targetV.rows()), &targetCount);
  checkpoint(progress, 0.95, "reading out the target");
  if (targetCount < 2) return;
  // Template parts the fit carried: components without a fitted vertex.
  int templateCount = 0;
  const std::vector<int> templateComponent = connectedComponents(templateF, static_cast<int>(fit.fitted.rows()), &templateCount);
  std::vector<std::vector<int>> templateParts(static_cast<size_t>(templateCount));
  std::vector<char> hasFitted(static_cast<size_t>(templateCount), 0);
  for (size_t v = 0; v < templateComponent.size(); ++v) {
    templateParts[static_cast<size_t>(templateComponent[v])].push_back(static_cast<int>(v));
    if (fit.mask[v]) hasFitted[static_cast<size_t>(templateComponent[v])] = 1;
  }
  auto centre = [](const MatrixX3d& V, const std::vector<int>& rows) {
    Vec3 c = Vec3::Zero();
    for (int r : rows) c += V.row(r).transpose();
    return Vec3(c / static_cast<double>(rows.size()));
  };
  std::vector<std::vector<int>> targetParts(static_cast<size_t>(targetCount));
  for (size_t v = 0; v < targetComponent.size(); ++v)
    targetParts[static_cast<size_t>(targetComponent[v])].push_back(static_cast<int>(v));
  size_t largest = 0;
  for (size_t c = 1; c < targetParts.size(); ++c)
    if (targetParts[c].size() > targetParts[largest].size()) largest = c;
  MatrixX3i templateT;  // triangulated once, when a part needs it
  auto partTriangles = [&](int t) {
    std::vector<Eigen::Index> tris;
    for (Eigen::Index f = 0; f < templateT.rows(); ++f)
      if (templateComponent[static_cast<size_t>(templateT(f, 0))] == t) tris.push_back(f);
    MatrixX3i out(static_cast<Eigen::Index>(tris.size()), 3);
    for (size_t k = 0; k < tris.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = templateT.row(tris[k]);
    return out;
  };
  for (size_t c = 0; c < targetParts.size(); ++c) {
    const std::vector<int>& rows = targetParts[c];
    if (c == largest || rows.empty()) continue;
    // How near the skin read lies: a component the skin covers, with no template part nearer, is skin.
    const size_t step = std::max<size_t>(1, rows.size() / 64);
    int coveredHere = 0;
    double skinDistance = 0.0;
    int sampled = 0;
    for (size_t k = 0; k < rows.size(); ++k) {
      const int v = rows[k];
      const SurfacePoint& p = m_points[static_cast<size_t>(v)];
      Vec3 at = Vec3::Zero();
      for (int i = 0; i < 3; ++i) at += p.bary(i) * fit.fitted.row(m_triangles(p.face, i)).transpose();
      const double d = (at - targetV.row(v).transpose()).norm();
      coveredHere += d <= near;
      if (k % step == 0) skinDistance += d, ++sampled;
    }
    skinDistance /= std::max(sampled, 1);
    const bool skin = 2 * coveredHere >= static_cast<int>(rows.size());
    const Vec3 g = centre(targetV, rows);
    double radius = 0.0;
    for (int v : rows) radius = std::max(radius, (targetV.row(v).transpose() - g).norm());
    // The template part at its place: among the parts whose fitted centre is within the component's
    // radius plus 2 % of the diagonal, the one whose surface lies nearest the component's vertices
    // (overlapping parts, such as layered lashes, are told apart by their surfaces).
    if (templateT.rows() == 0) templateT = templateF.triangulate();
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int t = 0; t < templateCount; ++t) {
      if (hasFitted[static_cast<size_t>(t)]) continue;
      if ((centre(fit.fitted, templateParts[static_cast<size_t>(t)]) - g).norm() > radius + 0.02 * fit.targetDiagonal) continue;
      const MatrixX3i tris = partTriangles(t);
      double d = 0.0;
      int count = 0;
      if (tris.rows() > 0) {
        const TriangleIndex index(fit.fitted, tris);
        for (size_t k = 0; k < rows.size(); k += step, ++count)
          d += index.closestPoint(targetV.row(rows[k]).transpose()).distance;
      } else {
        for (size_t k = 0; k < rows.size(); k += step, ++count)
          d += (centre(fit.fitted, templateParts[static_cast<size_t>(t)]) - targetV.row(rows[k]).transpose()).norm();
      }
      d /= std::max(count, 1);
      if (d < bestDistance) {
        bestDistance = d;
        best = t;
      }
    }
    if (best < 0 || bestDistance > skinDistance) {
      m_unmatched += !skin;
      continue;
    }
    Part part{templateParts[static_cast<size_t>(best)], rows, {}, {}};
    // The part's own surface, for the motion a rigid one leaves.
    part.triangles = partTriangles(best);
    if (part.triangles.rows() > 0) {
      const TriangleIndex index(fit.fitted, part.triangles);
      part.points.reserve(rows.size());
      for (int v : rows) part.points.push_back(index.closestPoint(targetV.row(v).transpose()).point);
    }
    m_parts.push_back(std::move(part));
  }
  if (!m_parts.empty()) {
    m_fitted = fit.fitted;
    m_targetV = targetV;
  }
}

MatrixX3d TargetReadout::apply(const MatrixX3d& fittedDeltas) const {
  if (fittedDeltas.rows() != m_templateVertices)
    throw InvalidInput("target readout: the offsets do not match the fitted template");
  MatrixX3d out(static_cast<Eigen::Index>(m_points.size()), 3);
  for (size_t j = 0; j < m_points.size(); ++j) {
    const SurfacePoint& p = m_points[j];
    Vec3 d = Vec3::Zero();
    for (int k = 0; k < 3; ++k) d += p.bary(k) * fittedDeltas.row(m_triangles(p.face, k)).transpose();
    out.row(static_cast<Eigen::Index>(j)) = m_weight[j] * d.transpose();
  }
  sealOpenings(out, fittedDeltas);
  // Separate parts: the rigid motion of their template part where it explains the motion, else the
  // part read at each vertex's closest point.
  for (const Part& part : m_parts) {
    const auto n = static_cast<Eigen::Index>(part.templateRows.size());
    MatrixX3d from(n, 3), to(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      const int v = part.templateRows[static_cast<size_t>(k)];
      from.row(k) = m_fitted.row(v);
      to.row(k) = m_fitted.row(v) + fittedDeltas.row(v);
    }
    const double motion = (to - from).squaredNorm();
    if (motion == 0.0) {
      for (int v : part.targetRows) out.row(v).setZero();
      continue;
    }
    Similarity s;
    try {
      AlignOptions rigid;
      rigid.allowScale = false;
      s = alignSimilarity(from, to, rigid).transform;
    } catch (const InvalidInput&) {  // a point or a line: moved along
      s.translation = (to.colwise().mean() - from.colwise().mean()).transpose();
    }
    // The rigid motion, carried to the component's own vertices, plus what it leaves of the part's
    // motion, read at each vertex's closest point: an eyeball's turn stays a turn at any size, the lower
    // half of the gums follows the jaw.
    const MatrixX3d left = to - s.apply(from);  // per template row of the part
    // A motion the rigid one explains to within rigidTolerance is taken as rigid (the delta copy's local
    // size ratio leaves a trace of shear on a turning eyeball).
    const bool rigidOnly = left.squaredNorm() <= m_options.rigidTolerance * m_options.rigidTolerance * motion;
    std::vector<int> rowOf;
    if (!part.points.empty() && !rigidOnly) {
      rowOf.assign(static_cast<size_t>(m_fitted.rows()), -1);
      for (Eigen::Index k = 0; k < n; ++k)
        rowOf[static_cast<size_t>(part.templateRows[static_cast<size_t>(k)])] = static_cast<int>(k);
    }
    for (size_t k = 0; k < part.targetRows.size(); ++k) {
      const int v = part.targetRows[k];
      const Vec3 x = m_targetV.row(v).transpose();
      Vec3 d = s.apply(x) - x;
      if (!rowOf.empty()) {
        const SurfacePoint& p = part.points[k];
        for (int c = 0; c < 3; ++c) d += p.bary(c) * left.row(rowOf[static_cast<size_t>(part.triangles(p.face, c))]).transpose();
      }
      out.row(v) = d.transpose();
    }
  }
  return out;
}

}  // namespace mien
