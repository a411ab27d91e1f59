#include "core/transfer/auto_landmarks.h"

#include "core/base/errors.h"
#include "core/base/parallel.h"
#include "core/base/statistics.h"
#include "core/base/stopwatch.h"
#include "core/mesh/decimate.h"
#include "core/mesh/landmark_names.h"
#include "core/mesh/normals.h"
#include "core/mesh/vertex_clustering.h"
#include "core/spatial/point_index.h"
#include "core/spatial/triangle_index.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace mien {

namespace {

using Clock = std::chrono::steady_clock;

MatrixX3i checkedTriangles(const MatrixX3d& V, const PolygonList& F, const std::string& what) {
  if (V.rows() == 0 || F.empty()) throw InvalidInput(what + " has no faces");
  if (!V.allFinite()) throw InvalidInput(what + " has non-finite vertex positions");
  MatrixX3i T = F.triangulate();
  if (T.rows() == 0) throw InvalidInput(what + " has no triangles");
  if (T.minCoeff() < 0 || T.maxCoeff() >= V.rows()) throw InvalidInput(what + " has a face index out of range");
  return T;
}

// Vertices that can be seen from outside the whole mesh: of five rays (the normal and four tilted by
// 30 degrees) at least one leaves without a hit. Sockets and the mouth's inside look into the head.
// Tested on at most 3,000 vertices of `candidate`; every other candidate takes its nearest tested one's answer.
std::vector<char> visibleFromOutside(const MatrixX3d& V, const MatrixX3i& T, const std::vector<char>& candidate,
                                     Progress* progress) {
  MatrixX3d N = vertexNormals(V, PolygonList::fromTriangles(T));
  std::vector<int> all;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (candidate[static_cast<size_t>(i)]) all.push_back(static_cast<int>(i));
  const Vec3 c = V.colwise().mean().transpose();
  double facing = 0.0;
  for (int i : all) facing += (V.row(i).transpose() - c).dot(N.row(i).transpose());
  if (facing < 0.0) N = -N;
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const size_t stride = std::max<size_t>(1, all.size() / 3000);
  std::vector<int> tested;
  for (size_t k = 0; k < all.size(); k += stride) tested.push_back(all[k]);
  const auto surface = buildTriangleIndex(V, T, progress, 0.0, "preparing the template");
  std::vector<char> free(tested.size(), 0);
  parallelFor(static_cast<int>(tested.size()), 64, [&](int from, int to) {
    for (std::ptrdiff_t k = from; k < to; ++k) {
      const Vec3 n = N.row(tested[static_cast<size_t>(k)]).transpose();
      if (n.norm() < 0.5) continue;
      Vec3 a = n.cross(Vec3(0.31, 0.55, 0.77));
      if (a.norm() < 1e-6) a = n.cross(Vec3::UnitX());
      a.normalize();
      const Vec3 b = n.cross(a);
      const Vec3 origin = V.row(tested[static_cast<size_t>(k)]).transpose() + 1e-4 * diagonal * n;
      for (const Vec3& d : {n, Vec3(n + 0.577 * a), Vec3(n - 0.577 * a), Vec3(n + 0.577 * b), Vec3(n - 0.577 * b)})
        if (!surface->raycast(origin, d.normalized(), 10.0 * diagonal)) {
          free[static_cast<size_t>(k)] = 1;
          break;
        }
    }
  });
  MatrixX3d at(static_cast<Eigen::Index>(tested.size()), 3);
  for (size_t k = 0; k < tested.size(); ++k) at.row(static_cast<Eigen::Index>(k)) = V.row(tested[k]);
  const PointIndex index(at);
  std::vector<char> out(static_cast<size_t>(V.rows()), 0);
  for (int i : all) out[static_cast<size_t>(i)] = free[static_cast<size_t>(index.nearest(Vec3(V.row(i).transpose())))];
  return out;
}

// The triangles of the parts holding landmarks whose corners can all be seen from outside, compacted.
void registrationSurface(const MatrixX3d& V, const MatrixX3i& T, const PolygonList& F, const std::vector<int>& landmarkVertices,
                         AutoLandmarkTemplate& t, Progress* progress) {
  const std::vector<int> component = connectedComponents(F, static_cast<int>(V.rows()));
  std::vector<char> part(static_cast<size_t>(V.rows()), 0);
  std::vector<char> wanted(static_cast<size_t>(*std::max_element(component.begin(), component.end()) + 1), 0);
  for (int v : landmarkVertices) wanted[static_cast<size_t>(component[static_cast<size_t>(v)])] = 1;
  for (size_t i = 0; i < part.size(); ++i) part[i] = wanted[static_cast<size_t>(component[i])];
  std::vector<char> keep = visibleFromOutside(V, T, part, progress);
  for (int v : landmarkVertices) keep[static_cast<size_t>(v)] = 1;
  std::vector<int> newIndex(static_cast<size_t>(V.rows()), -1);
  std::vector<Eigen::Index> rows;
  int used = 0;
  for (Eigen::Index f = 0; f < T.rows(); ++f) {
    if (!keep[static_cast<size_t>(T(f, 0))] || !keep[static_cast<size_t>(T(f, 1))] || !keep[static_cast<size_t>(T(f, 2))])
      continue;
    rows.push_back(f);
    for (int k = 0; k < 3; ++k)
      if (newIndex[static_cast<size_t>(T(f, k))] < 0) newIndex[static_cast<size_t>(T(f, k))] = used++;
  }
  if (rows.empty()) throw InvalidInput("automatic landmarks: the template has no outer surface around its landmarks");
  t.surfaceV.resize(used, 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (newIndex[static_cast<size_t>(i)] >= 0) t.surfaceV.row(newIndex[static_cast<size_t>(i)]) = V.row(i);
  t.surfaceT.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t r = 0; r < rows.size(); ++r)
    for (int k = 0; k < 3; ++k) t.surfaceT(static_cast<Eigen::Index>(r), k) = newIndex[static_cast<size_t>(T(rows[r], k))];
}

// The registration surface reduced to about one vertex per cell² of area, with the landmarks embedded.
AutoLandmarkTemplate::Coarse coarsen(const AutoLandmarkTemplate& t, double cell, Progress* progress) {
  const auto wanted =
      static_cast<int>(std::clamp(t.cloud.samples.area / (cell * cell), 200.0, static_cast<double>(t.surfaceV.rows())));
  AutoLandmarkTemplate::Coarse c;
  if (wanted >= t.surfaceV.rows()) {
    c.V = t.surfaceV;
    c.T = t.surfaceT;
  } else {
    try {
      DecimateResult d = decimate(t.surfaceV, PolygonList::fromTriangles(t.surfaceT), {wanted}, progress);
      c.V = std::move(d.positions);
      c.T = std::move(d.triangles);
    } catch (const InvalidInput&) {  // not a manifold OpenMesh can hold: cluster instead
      ClusteredMesh m = clusterVertices(t.surfaceV, t.surfaceT, 2 * wanted);
      c.V = std::move(m.positions);
      c.T = std::move(m.triangles);
    }
  }
  const TriangleIndex index(c.V, c.T);
  for (const Landmark& l : t.landmarks) c.landmarks.push_back(index.closestPoint(l.position).point);
  return c;
}

// The triangles of the target's large parts: every connected part with at least a quarter of the
// largest one's area. Eyeballs, teeth, lashes and a mouth bag are left out, so that neither the
// registration nor a landmark's snap lands on them. `dropped` receives how many parts were left out.
MatrixX3i largeParts(const MatrixX3d& V, const MatrixX3i& T, int& dropped) {
  int count = 0;
  const std::vector<int> component = connectedComponents(PolygonList::fromTriangles(T), static_cast<int>(V.rows()), &count);
  std::vector<double> partArea(static_cast<size_t>(count), 0.0);
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    partArea[static_cast<size_t>(component[static_cast<size_t>(T(f, 0))])] +=
        0.5 * (V.row(T(f, 1)) - V.row(T(f, 0))).cross(V.row(T(f, 2)) - V.row(T(f, 0))).norm();
  const double largest = *std::max_element(partArea.begin(), partArea.end());
  std::vector<Eigen::Index> keep;
  for (Eigen::Index f = 0; f < T.rows(); ++f)
    if (partArea[static_cast<size_t>(component[static_cast<size_t>(T(f, 0))])] >= 0.25 * largest) keep.push_back(f);
  dropped =
      static_cast<int>(std::count_if(partArea.begin(), partArea.end(), [&](double a) { return a > 0.0 && a < 0.25 * largest; }));
  MatrixX3i out(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = T.row(keep[i]);
  return out;
}

Vec3 at(const MatrixX3d& V, const MatrixX3i& T, const SurfacePoint& p) {
  return p.bary(0) * V.row(T(p.face, 0)).transpose() + p.bary(1) * V.row(T(p.face, 1)).transpose() +
         p.bary(2) * V.row(T(p.face, 2)).transpose();
}

}  // namespace

int AutoLandmarkResult::flaggedCount() const {
  return static_cast<int>(
      std::count_if(confidence.begin(), confidence.end(), [](const LandmarkConfidence& c) { return c.flagged; }));
}

std::vector<double> AutoLandmarkResult::confidences() const {
  std::vector<double> out;
  out.reserve(confidence.size());
  for (const LandmarkConfidence& c : confidence) out.push_back(c.confidence);
  return out;
}

std::shared_ptr<const AutoLandmarkTemplate> prepareAutoLandmarks(const MatrixX3d& templateV, const PolygonList& templateF,
                                                                 const std::vector<Landmark>& templateLandmarks,
                                                                 const AutoLandmarkOptions& options, Progress* progress) {
  const auto start = Clock::now();
  const MatrixX3i T = checkedTriangles(templateV, templateF, "the template");
  if (templateLandmarks.size() < 4) throw InvalidInput("automatic landmarks: the template needs at least 4 landmarks");
  auto t = std::make_shared<AutoLandmarkTemplate>();
  t->options = options;
  const PointIndex vertices(templateV);
  std::vector<int> landmarkVertices;
  for (Landmark l : templateLandmarks) {
    if (l.vertex >= templateV.rows())
      throw InvalidInput("automatic landmarks: the template's landmark '" + l.name + "' is out of range");
    if (l.vertex >= 0) l.position = templateV.row(l.vertex).transpose();
    if (!l.position.allFinite())
      throw InvalidInput("automatic landmarks: the template's landmark '" + l.name + "' is not finite");
    landmarkVertices.push_back(l.vertex >= 0 ? l.vertex : vertices.nearest(l.position));
    t->landmarks.push_back(l);
  }
  std::map<std::string, int> byName;
  for (size_t i = 0; i < t->landmarks.size(); ++i) byName[t->landmarks[i].name] = static_cast<int>(i);
  for (const Landmark& l : t->landmarks) {
    const auto m = byName.find(mirrorLandmarkName(l.name));
    t->mirror.push_back(m == byName.end() ? -1 : m->second);
  }
  MatrixX3d L(static_cast<Eigen::Index>(t->landmarks.size()), 3);
  for (size_t i = 0; i < t->landmarks.size(); ++i) L.row(static_cast<Eigen::Index>(i)) = t->landmarks[i].position.transpose();
  t->faceSize = std::sqrt((L.rowwise() - L.colwise().mean()).rowwise().squaredNorm().mean());
  const double diagonal = (templateV.colwise().maxCoeff() - templateV.colwise().minCoeff()).norm();
  if (!(t->faceSize > 0.01 * diagonal))
    throw InvalidInput(
        "automatic landmarks: the template's landmarks lie within 1 % of its size of each other: they do not mark a face");
  SubProgress surface(progress, 0.0, 0.4);
  registrationSurface(templateV, T, templateF, landmarkVertices, *t, surface.get());
  Rng rng(options.seed);
  t->cloud = makeHeadCloud(t->surfaceV, t->surfaceT, options.templateSamples, rng);
  const PointIndex marks(L);
  for (Eigen::Index i = 0; i < t->cloud.weights.size(); ++i) {
    double d = 0.0;
    (void)marks.nearest(Vec3(t->cloud.samples.points.row(i).transpose()), &d);
    t->cloud.weights(i) = d < 0.5 * t->faceSize ? 1.0 : 0.3;  // the face counts more than the cranium
  }
  SubProgress plane(progress, 0.4, 0.6);
  t->plane = findSymmetryPlane(t->cloud.samples, options.symmetry, plane.get());
  SubProgress coarse(progress, 0.6, 0.8);
  t->coarse = coarsen(*t, options.coarseCell * t->faceSize, coarse.get());
  SubProgress stiff(progress, 0.8, 1.0);
  if (options.agreement) t->stiff = coarsen(*t, options.stiffCell * t->faceSize, stiff.get());
  const auto open = openEdges(t->surfaceT);
  const std::unique_ptr<PointIndex> boundary =
      open.empty() ? nullptr : std::make_unique<PointIndex>(pointsAlong(t->surfaceV, open));
  for (size_t k = 0; k < t->landmarks.size(); ++k) {
    t->restSnap.push_back((at(t->coarse.V, t->coarse.T, t->coarse.landmarks[k]) - t->landmarks[k].position).norm());
    double d = std::numeric_limits<double>::infinity();
    if (boundary) (void)boundary->nearest(t->landmarks[k].position, &d);
    t->restBoundary.push_back(d);
  }
  t->seconds = secondsSince(start);
  return t;
}

namespace {

// The plane that best mirrors the landmark pairs onto each other (a robust fit: pairs far off after a
// fit are left out of the next), and every landmark's distance to its partner's reflection.
std::vector<double> mirrorDistances(const std::vector<Vec3>& X, const std::vector<int>& mirror) {
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < mirror.size(); ++i)
    if (mirror[i] > static_cast<int>(i)) pairs.emplace_back(static_cast<int>(i), mirror[i]);
  std::vector<double> out(X.size(), 0.0);
  if (pairs.size() < 3) return out;
  std::vector<char> in(pairs.size(), 1);
  Plane p;
  for (int it = 0; it < 5; ++it) {
    Mat3 S = Mat3::Zero();
    std::vector<double> mids;
    for (size_t k = 0; k < pairs.size(); ++k)
      if (in[k]) {
        const Vec3 d = X[static_cast<size_t>(pairs[k].first)] - X[static_cast<size_t>(pairs[k].second)];
        S += d * d.transpose();
      }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(S);
    p.normal = eig.eigenvectors().col(2);
    for (size_t k = 0; k < pairs.size(); ++k)
      if (in[k])
        mids.push_back(0.5 * (X[static_cast<size_t>(pairs[k].first)] + X[static_cast<size_t>(pairs[k].second)]).dot(p.normal));
    p.offset = median(mids);
    std::vector<double> r;
    r.reserve(pairs.size());
    for (const auto& [a, b] : pairs) r.push_back((p.reflect(X[static_cast<size_t>(a)]) - X[static_cast<size_t>(b)]).norm());
    const double limit = 2.5 * median(r) + 1e-12;
    for (size_t k = 0; k < pairs.size(); ++k) in[k] = r[k] <= limit ? 1 : 0;
  }
  for (size_t i = 0; i < X.size(); ++i)
    if (mirror[i] >= 0) out[i] = (p.reflect(X[static_cast<size_t>(mirror[i])]) - X[i]).norm();
  return out;
}

struct Fitted {
  std::vector<Vec3> carried, snapped;
  MatrixX3d positions;  // the coarse template's vertices, registered
};

Fitted fit(const AutoLandmarkTemplate::Coarse& c, const RegistrationSurface& surface, const NonrigidOptions& o,
           Progress* progress) {
  Fitted f;
  f.positions = registerNonrigid(c.V, c.T, surface, o, progress).positions;
  f.carried.reserve(c.landmarks.size());
  f.snapped.reserve(c.landmarks.size());
  for (const SurfacePoint& p : c.landmarks) {
    f.carried.push_back(at(f.positions, c.T, p));
    f.snapped.push_back(surface.closest(f.carried.back()).position);
  }
  return f;
}

// The local signals: how well the fitted coarse surface around each landmark meets the target, and how
// much the fit stretched it there.
void localSignals(const AutoLandmarkTemplate& t, const Fitted& main, const RegistrationSurface& surface,
                  std::vector<LandmarkConfidence>& out) {
  const auto& c = t.coarse;
  const double f = t.faceSize;
  std::vector<double> distance(static_cast<size_t>(c.V.rows()));
  parallelFor(static_cast<int>(c.V.rows()), 256, [&](int from, int to) {
    for (Eigen::Index i = from; i < to; ++i)
      distance[static_cast<size_t>(i)] = surface.closest(main.positions.row(i).transpose()).distance;
  });
  const PointIndex rest(c.V);
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index r = 0; r < c.T.rows(); ++r)
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(c.T(r, k), c.T(r, (k + 1) % 3)), std::max(c.T(r, k), c.T(r, (k + 1) % 3)));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  MatrixX3d mids(static_cast<Eigen::Index>(edges.size()), 3);
  std::vector<double> ratio(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    mids.row(static_cast<Eigen::Index>(e)) = 0.5 * (c.V.row(a) + c.V.row(b));
    const double before = (c.V.row(a) - c.V.row(b)).norm(), after = (main.positions.row(a) - main.positions.row(b)).norm();
    ratio[e] = std::abs(std::log(std::max(after, 1e-12) / std::max(before, 1e-12)));
  }
  const PointIndex edgeIndex(mids);
  for (size_t k = 0; k < t.landmarks.size(); ++k) {
    const Vec3 p = t.landmarks[k].position;
    std::vector<double> near, stretched;
    for (int i : rest.radius(p, 0.25 * f)) near.push_back(distance[static_cast<size_t>(i)]);
    for (int e : edgeIndex.radius(p, 0.17 * f)) stretched.push_back(ratio[static_cast<size_t>(e)]);
    out[k].residual = median(near) / f;
    out[k].stretch = quantile(stretched, 0.9);
  }
}

// Limits per signal: a multiple of the signal's median over this head's landmarks (a head unlike the
// template raises every landmark's signals alike), but never under an absolute floor.
struct Limits {
  double relative = 3.0;
  double residual = 0.004, stretch = 0.25, agreement = 0.03, mirror = 0.04, snap = 0.01;  // face sizes; stretch: log ratio
  double boundary = 0.04;  // face sizes: closer to the target's open edge is doubtful
};

void judge(const AutoLandmarkResult& r, std::vector<LandmarkConfidence>& out, bool agreement, bool mirror) {
  const Limits lim;
  const auto limitOf = [&](double LandmarkConfidence::*signal, double floor) {
    std::vector<double> v;
    v.reserve(out.size());
    for (const auto& c : out) v.push_back(c.*signal);
    return std::max(floor, lim.relative * median(v));
  };
  struct Signal {
    double LandmarkConfidence::*value;
    double limit;
    const char* reason;
  };
  std::vector<Signal> signals{
      {&LandmarkConfidence::residual, limitOf(&LandmarkConfidence::residual, lim.residual),
       "the fitted surface around it does not meet the target"},
      {&LandmarkConfidence::stretch, limitOf(&LandmarkConfidence::stretch, lim.stretch), "the fit stretches the template here"},
      {&LandmarkConfidence::snap, limitOf(&LandmarkConfidence::snap, lim.snap),
       "the fitted template does not reach the surface here"}};
  if (agreement)
    signals.push_back({&LandmarkConfidence::agreement, limitOf(&LandmarkConfidence::agreement, lim.agreement),
                       "a stiffer fit puts it elsewhere"});
  if (mirror)
    signals.push_back({&LandmarkConfidence::mirror, limitOf(&LandmarkConfidence::mirror, lim.mirror),
                       "it is not mirror-symmetric with its partner"});
  const bool uncertainPose = r.poseScore < 0.45;
  for (auto& c : out) {
    double worst = 0.0;
    for (const Signal& s : signals) {
      const double ratio = c.*(s.value) / s.limit;
      worst = std::max(worst, ratio);
      if (ratio > 1.0) c.reasons.emplace_back(s.reason);
    }
    // Near the target's open boundary, and much nearer than the template's is to it there.
    const double edge = std::max(c.boundary / lim.boundary, c.boundary / (0.5 * c.templateBoundary));
    if (edge < 1.0) c.reasons.emplace_back("the target's surface ends near it");
    worst = std::max(worst, edge > 0.0 ? 1.0 / edge : std::numeric_limits<double>::infinity());
    if (uncertainPose) {
      c.reasons.emplace_back("the head's pose is uncertain");
      worst = std::max(worst, 1.5);
    }
    c.confidence = 1.0 / (1.0 + worst * worst);
    c.flagged = !c.reasons.empty();
  }
}

// The landmarks an open mouth moves: the lips and their corners, the chin and the jaw line.
bool inMouthRegion(const std::string& name) {
  const std::string region = faceRegionOf(name).region;
  return region == "mouth" || region == "lip_upper" || region == "lip_lower" || region == "chin" || region == "jawline";
}

// The inner lips' gap in inner mouth widths (68-point 61-67, 62-66, 63-65 over 60-64), or -1.
double innerLipGap(const std::vector<Landmark>& marks) {
  std::map<int, Vec3> at;
  for (const Landmark& l : marks)
    if (const auto p = parsePoint68(l.name); p && p->index >= 60 && p->index <= 67) at[p->index] = l.position;
  if (at.size() != 8) return -1.0;
  const double width = (at[60] - at[64]).norm();
  if (!(width > 0.0)) return -1.0;
  return ((at[61] - at[67]).norm() + (at[62] - at[66]).norm() + (at[63] - at[65]).norm()) / (3.0 * width);
}

// Flags the lips', chin's and jaw line's landmarks of an open mouth, and warns.
void sayMouth(AutoLandmarkResult& r) {
  const MouthCheck& m = r.mouth;
  if (!m.open) return;
  const auto percent = [](double share) { return std::to_string(std::lround(100.0 * share)) + " %"; };
  r.warnings.push_back("the mouth looks open (the inner lips are " + percent(m.gap) + " of the mouth's width apart, " +
                       percent(m.templateGap) +
                       " on the template): the template is fitted with its mouth as it is, so the lips, chin and jaw "
                       "line need a look; a closed-mouth scan of the head places them best");
  for (size_t k = 0; k < r.landmarks.size(); ++k) {
    if (!inMouthRegion(r.landmarks[k].name)) continue;
    LandmarkConfidence& c = r.confidence[k];
    c.reasons.emplace_back("the target's mouth looks open");
    c.flagged = true;
    c.confidence = std::min(c.confidence, 0.3);
  }
}

}  // namespace

MouthCheck checkMouth(const std::vector<Landmark>& templateLandmarks, const std::vector<Landmark>& placed) {
  MouthCheck m;
  m.gap = innerLipGap(placed);
  m.templateGap = innerLipGap(templateLandmarks);
  m.open = m.gap >= 0.0 && m.templateGap >= 0.0 && m.gap - m.templateGap > kMouthOpenGap;
  return m;
}

AutoLandmarkResult autoLandmarks(const AutoLandmarkTemplate& t, const MatrixX3d& targetV, const PolygonList& targetF,
                                 Progress* progress) {
  const auto start = Clock::now();
  const AutoLandmarkOptions& o = t.options;
  int dropped = 0;
  const MatrixX3i T = largeParts(targetV, checkedTriangles(targetV, targetF, "the target"), dropped);
  AutoLandmarkResult r;
  if (dropped > 0)
    r.warnings.push_back(std::to_string(dropped) +
                         " small separate parts (eyeballs, teeth, lashes or the like) were left out of the fit");
  Rng rng(o.seed);
  auto mark = Clock::now();
  const HeadCloud target = makeHeadCloud(targetV, T, o.targetSamples, rng);
  r.times.samples = secondsSince(mark);
  mark = Clock::now();
  SubProgress symmetry(progress, 0.0, 0.15);
  r.symmetry = findSymmetryPlane(target.samples, o.symmetry, symmetry.get()).plane;
  r.times.symmetry = secondsSince(mark);
  mark = Clock::now();
  SubProgress posing(progress, 0.15, 0.45);
  const std::vector<PoseCandidate> poses =
      alignHeads(t.cloud, t.plane.plane, t.faceSize, target, r.symmetry, o.pose, posing.get());
  r.times.pose = secondsSince(mark);
  if (poses.empty() || poses.front().score < o.minPoseScore) {
    std::ostringstream m;
    m << "the target does not look like a head the template can be laid on: the best pose covers "
      << std::lround(poses.empty() ? 0.0 : 100.0 * poses.front().score) << " % (at least " << std::lround(100.0 * o.minPoseScore)
      << " % is needed)";
    throw InvalidInput(m.str());
  }
  r.pose = poses.front().pose;
  r.poseScore = poses.front().score;
  r.secondPoseScore = poses.size() > 1 ? poses[1].score : 0.0;
  mark = Clock::now();
  // The target in the template's frame and units.
  MatrixX3d local(targetV.rows(), 3);
  const Mat3 back = r.pose.rotation.transpose() / r.pose.scale;
  for (Eigen::Index i = 0; i < targetV.rows(); ++i)
    local.row(i) = (back * (targetV.row(i).transpose() - r.pose.translation)).transpose();
  const RegistrationSurface surface(local, T, o.normalWeight * t.faceSize);
  SubProgress registering(progress, 0.45, 0.85);
  const Fitted main = fit(t.coarse, surface, o.nonrigid, registering.get());
  r.times.nonrigid = secondsSince(mark);
  double motion = 0.0;
  for (size_t k = 0; k < t.landmarks.size(); ++k) motion += (main.carried[k] - t.landmarks[k].position).squaredNorm();
  r.landmarkMotion = std::sqrt(motion / static_cast<double>(t.landmarks.size())) / t.faceSize;
  if (r.landmarkMotion > o.maxLandmarkMotion) {
    std::ostringstream m;
    m << "the target does not have the template's features: fitting the template moved its landmarks by "
      << std::lround(100.0 * r.landmarkMotion) << " % of the face's size on average (at most "
      << std::lround(100.0 * o.maxLandmarkMotion) << " % is a head)";
    throw InvalidInput(m.str());
  }
  mark = Clock::now();
  r.confidence.resize(t.landmarks.size());
  const bool agreement = o.agreement && !t.stiff.landmarks.empty();
  if (agreement) {
    NonrigidOptions stiffer = o.nonrigid;
    stiffer.stiffness.resize(std::min<size_t>(stiffer.stiffness.size(), 9));  // stops at the main schedule's ninth
    SubProgress second(progress, 0.85, 0.98);
    const Fitted other = fit(t.stiff, surface, stiffer, second.get());
    for (size_t k = 0; k < t.landmarks.size(); ++k)
      r.confidence[k].agreement = (other.snapped[k] - main.snapped[k]).norm() / t.faceSize;
  }
  localSignals(t, main, surface, r.confidence);
  const std::vector<double> mirror = mirrorDistances(main.snapped, t.mirror);
  for (size_t k = 0; k < t.landmarks.size(); ++k) {
    auto& c = r.confidence[k];
    c.mirror = mirror[k] / t.faceSize;
    c.snap = std::max(0.0, (main.carried[k] - main.snapped[k]).norm() - t.restSnap[k]) / t.faceSize;
    c.boundary = surface.boundaryDistance(main.snapped[k]) / t.faceSize;
    c.templateBoundary = t.restBoundary[k] / t.faceSize;
    r.landmarks.push_back({t.landmarks[k].name, -1, r.pose.apply(main.snapped[k])});
  }
  judge(r, r.confidence, agreement, std::any_of(t.mirror.begin(), t.mirror.end(), [](int m) { return m >= 0; }));
  r.mouth = checkMouth(t.landmarks, r.landmarks);
  sayMouth(r);
  if (r.poseScore < 0.45)
    r.warnings.push_back("the head's pose is uncertain: the best pose covers only " +
                         std::to_string(static_cast<int>(100.0 * r.poseScore)) + " %");
  checkpoint(progress, 1.0, "placing landmarks");
  r.times.confidence = secondsSince(mark);
  r.times.total = secondsSince(start);
  return r;
}

}  // namespace mien
