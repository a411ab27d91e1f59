#include "core/detail/detail_layer.h"

#include "core/base/errors.h"
#include "core/base/limits.h"
#include "core/base/rng.h"
#include "core/detail/subdivide_region.h"
#include "core/mesh/normals.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace mien {

namespace {
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}
}  // namespace

std::vector<int> validVertices(int count, double percent, int repeats, std::uint64_t seed, std::int64_t period) {
  if (count < 1) throw InvalidInput("valid vertices: the region has no vertices");
  if (!(percent > 0.0 && percent <= 100.0)) throw InvalidInput("valid vertices: the percentage must be in (0, 100]");
  if (repeats < 1) throw InvalidInput("valid vertices: repeats must be >= 1");
  const int n = std::max(1, static_cast<int>(std::lround(count * percent / 100.0)));
  if (n >= count) {
    std::vector<int> all(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) all[static_cast<size_t>(i)] = i;
    return all;
  }
  const int r = std::min(repeats, n);
  const double k = static_cast<double>(count) / n, kr = r * k;
  // One stream per (seed, period): splitmix of both, so neighbouring periods are unrelated.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(period + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  Rng rng(z ^ (z >> 31));
  // r distinct whole starts below k_r (so no two picks coincide), in increasing order.
  const auto span = static_cast<std::uint64_t>(std::ceil(kr));
  std::vector<double> starts;
  while (static_cast<int>(starts.size()) < r) {
    const auto s = static_cast<double>(rng.index(span));
    if (std::find(starts.begin(), starts.end(), s) == starts.end()) starts.push_back(s);
  }
  std::sort(starts.begin(), starts.end());
  std::vector<int> chosen;
  for (int step = 0; static_cast<int>(chosen.size()) < n; ++step) {
    bool any = false;
    for (double s : starts) {
      const auto at = static_cast<int>(std::floor(s + step * kr));
      if (at >= count) continue;
      any = true;
      chosen.push_back(at);
      if (static_cast<int>(chosen.size()) == n) break;
    }
    if (!any) break;
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

DetailEvaluator::DetailEvaluator(const MeshPart& mesh, const DetailRegion& spec)
    : m_region(checkedRegion(mesh, spec.region)), m_options(spec.options), m_patterns(spec.patterns) {
  const DetailOptions& o = m_options;
  if (!(o.dampingWidth > 0.0)) throw InvalidInput("detail: the damping width must be > 0");
  if (!(o.validPercent > 0.0 && o.validPercent <= 100.0)) throw InvalidInput("detail: the valid percentage must be in (0, 100]");
  if (o.repeats < 1) throw InvalidInput("detail: repeats must be >= 1");
  if (!(o.period > 0.0)) throw InvalidInput("detail: the animation period must be > 0");
  for (const DetailPattern& p : m_patterns) {
    if (!std::isfinite(p.amplitude) || !std::isfinite(p.t0) || !std::isfinite(p.t1))
      throw InvalidInput("detail: pattern amplitude and times must be finite");
    if (p.motion.kind != MotionKind::None && !(p.motion.spread > 0.0)) throw InvalidInput("detail: motion spread must be > 0");
    m_functions.emplace_back(p.kind, p.params, p.formula);
  }
  const auto n = static_cast<Eigen::Index>(m_region.vertices.size());
  // Normals and size straight from the arrays: no halfedge structure of the whole mesh per region.
  const MatrixX3d normals = vertexNormals(mesh.positions, mesh.faces);
  m_scale = mesh.positions.rows() > 0 ? (mesh.positions.colwise().maxCoeff() - mesh.positions.colwise().minCoeff()).norm() : 1.0;
  m_normals.resize(n, 3);
  Vec3 centroid = Vec3::Zero(), normal = Vec3::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const int v = m_region.vertices[static_cast<size_t>(i)];
    Vec3 nv = normals.row(v).transpose();
    if (nv.norm() > 0.0) nv.normalize();
    m_normals.row(i) = nv.transpose();
    centroid += mesh.positions.row(v).transpose();
    normal += normals.row(v).transpose();
  }
  centroid /= static_cast<double>(n);
  if (normal.norm() == 0.0) throw InvalidInput("detail: region '" + m_region.name + "' has no normal (no faces)");
  normal.normalize();
  const PatternLayer& L = spec.layer;
  Vec3 ey = L.up - L.up.dot(normal) * normal;
  if (ey.norm() < 1e-6) ey = normal.unitOrthogonal();
  ey.normalize();
  Vec3 ex = ey.cross(normal).normalized();
  const Eigen::AngleAxisd turn(L.rotation * std::numbers::pi / 180.0, normal);
  ex = turn * ex;
  ey = turn * ey;
  const Vec3 c = L.autoCentre ? centroid : L.centre;
  std::vector<double> u(static_cast<size_t>(n)), w(static_cast<size_t>(n));
  double hx = 0.0, hy = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 d = mesh.positions.row(m_region.vertices[static_cast<size_t>(i)]).transpose() - c;
    u[static_cast<size_t>(i)] = d.dot(ex);
    w[static_cast<size_t>(i)] = d.dot(ey);
    hx = std::max(hx, std::abs(u[static_cast<size_t>(i)]));
    hy = std::max(hy, std::abs(w[static_cast<size_t>(i)]));
  }
  if (!(L.scale > 0.0) || !std::isfinite(L.scale))
    throw InvalidInput("detail: region '" + m_region.name + "': the layer's scale must be a positive number");
  const double sx = L.scale * (L.sizeX > 0.0 ? L.sizeX : (hx > 0.0 ? hx : 1.0)),
               sy = L.scale * (L.sizeY > 0.0 ? L.sizeY : (hy > 0.0 ? hy : 1.0));
  m_frame = {c, ex, ey, normal, sx, sy};
  m_x.resize(static_cast<size_t>(n));
  m_y.resize(static_cast<size_t>(n));
  for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
    m_x[i] = u[i] / sx - L.offsetX;
    m_y[i] = w[i] / sy - L.offsetY;
  }
  // Damping by the distance along the surface to the border.
  const std::vector<double> d = borderDistance(mesh, m_region);
  double far = 0.0;
  for (double v : d)
    if (v < std::numeric_limits<double>::max()) far = std::max(far, v);
  m_damping.resize(d.size());
  for (size_t i = 0; i < d.size(); ++i)
    m_damping[i] = far > 0.0 && d[i] < std::numeric_limits<double>::max() ? smoothstep(d[i] / (o.dampingWidth * far)) : 1.0;
  // Each pattern's delay along its sweep.
  for (const DetailPattern& p : m_patterns) {
    std::vector<double> delay(static_cast<size_t>(n), 0.0);
    if (p.motion.kind != MotionKind::None) {
      const double a = p.motion.direction * std::numbers::pi / 180.0;
      for (size_t i = 0; i < delay.size(); ++i)
        delay[i] = p.motion.kind == MotionKind::Linear ? m_x[i] * std::cos(a) + m_y[i] * std::sin(a)
                                                       : std::hypot(m_x[i] - p.motion.originX, m_y[i] - p.motion.originY);
      const auto [lo, hi] = std::minmax_element(delay.begin(), delay.end());
      const double a0 = *lo, span = *hi - *lo;
      for (double& v : delay) v = span > 0.0 ? (v - a0) / span : 0.0;
    }
    m_delay.push_back(std::move(delay));
  }
}

std::vector<double> DetailEvaluator::sampleOffsets(const LayerSamples& points, double seconds, double duration,
                                                   double intensity) const {
  const size_t m = points.x.size();
  if (points.y.size() != m || points.damping.size() != m || points.delay.size() != m_patterns.size())
    throw InvalidInput("detail: layer samples need x, y, damping and one delay per pattern for every point");
  std::vector<const double*> delays;
  for (const std::vector<double>& d : points.delay) {
    if (d.size() != m) throw InvalidInput("detail: layer samples need one delay per pattern for every point");
    delays.push_back(d.data());
  }
  std::vector<double> sum(m, 0.0);
  combine(points.x.data(), points.y.data(), points.damping.data(), delays, m, seconds, duration, intensity, sum.data());
  return sum;
}

void DetailEvaluator::combine(const double* x, const double* y, const double* damping, const std::vector<const double*>& delays,
                              size_t m, double seconds, double duration, double intensity, double* sum) const {
  std::fill(sum, sum + m, 0.0);
  std::vector<double> f(m);
  const double phase = duration > 0.0 ? std::clamp(seconds / duration, 0.0, 1.0) : 0.0;
  const double s = std::clamp(intensity, 0.0, 1.0);
  for (size_t k = 0; k < m_patterns.size() && m > 0; ++k) {
    const DetailPattern& p = m_patterns[k];
    if (!p.enabled || s == 0.0) continue;
    const double t = p.t0 + (p.t1 - p.t0) * phase;
    m_functions[k].evaluate(x, y, static_cast<int>(m), t, f.data());
    const double amp = p.amplitude * m_scale;
    const double* delay = delays[k];
    for (size_t j = 0; j < m; ++j) {
      const double reveal =
          p.motion.kind == MotionKind::None ? s : smoothstep((s * (1.0 + p.motion.spread) - delay[j]) / p.motion.spread);
      sum[j] += amp * reveal * f[j];
    }
  }
  for (size_t j = 0; j < m; ++j) sum[j] *= damping[j];
}

void DetailEvaluator::patternsAt(const std::vector<int>& members, double seconds, double duration, double intensity,
                                 std::vector<double>& out) const {
  const size_t m = members.size();
  if (m == 0) return;
  if (m == m_x.size()) {  // every vertex, in order: straight from the arrays
    std::vector<const double*> delays;
    for (const std::vector<double>& d : m_delay) delays.push_back(d.data());
    combine(m_x.data(), m_y.data(), m_damping.data(), delays, m, seconds, duration, intensity, out.data());
    return;
  }
  LayerSamples at;
  at.x.resize(m);
  at.y.resize(m);
  at.damping.resize(m);
  at.delay.assign(m_patterns.size(), std::vector<double>(m));
  for (size_t j = 0; j < m; ++j) {
    const auto i = static_cast<size_t>(members[j]);
    at.x[j] = m_x[i];
    at.y[j] = m_y[i];
    at.damping[j] = m_damping[i];
    for (size_t k = 0; k < m_patterns.size(); ++k) at.delay[k][j] = m_delay[k][i];
  }
  const std::vector<double> sum = sampleOffsets(at, seconds, duration, intensity);
  for (size_t j = 0; j < m; ++j) out[static_cast<size_t>(members[j])] = sum[j];
}

std::vector<double> DetailEvaluator::offsets(double seconds, double duration, const std::function<double(double)>& intensity,
                                             int* recomputed) const {
  const auto n = static_cast<int>(m_region.vertices.size());
  std::vector<double> out(static_cast<size_t>(n), 0.0);
  if (m_options.validPercent >= 100.0) {
    std::vector<int> all(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) all[static_cast<size_t>(i)] = i;
    patternsAt(all, seconds, duration, intensity(seconds), out);
    if (recomputed) *recomputed = n;
    return out;
  }
  // A null vertex is not computed in this period: it keeps the offset it had when it was last valid
  // (at the end of that period), or its rest before it ever was.
  const auto period = static_cast<std::int64_t>(std::floor(seconds / m_options.period));
  std::vector<char> assigned(static_cast<size_t>(n), 0);
  int left = n;
  for (std::int64_t q = period; q >= 0 && q > period - kLookbackPeriods && left > 0; --q) {
    std::vector<int> members;
    for (int i : validVertices(n, m_options.validPercent, m_options.repeats, m_options.seed, q))
      if (!assigned[static_cast<size_t>(i)]) {
        assigned[static_cast<size_t>(i)] = 1;
        members.push_back(i);
      }
    left -= static_cast<int>(members.size());
    const double at = q == period ? seconds : std::min(seconds, static_cast<double>(q + 1) * m_options.period);
    if (q == period && recomputed) *recomputed = static_cast<int>(members.size());
    patternsAt(members, at, duration, intensity(at), out);
  }
  return out;
}

std::vector<double> DetailEvaluator::offsets(double seconds, double duration, double intensity) const {
  return offsets(seconds, duration, [intensity](double) { return intensity; });
}

MatrixX3d DetailEvaluator::displaced(const MatrixX3d& rest, const std::vector<double>& offsets) const {
  MatrixX3d out = rest;
  for (size_t i = 0; i < offsets.size(); ++i)
    out.row(m_region.vertices[i]) += offsets[i] * m_normals.row(static_cast<Eigen::Index>(i));
  return out;
}

MatrixX3d DetailEvaluator::displaced(const MatrixX3d& rest, double seconds, double duration, double intensity) const {
  return displaced(rest, offsets(seconds, duration, intensity));
}

double rampIntensity(double seconds, double duration) {
  if (!(duration > 0.0)) return 1.0;
  const double u = std::clamp(seconds / duration, 0.0, 1.0);
  return smoothstep(std::min(u / 0.4, (1.0 - u) / 0.4));
}

std::function<double(double)> detailIntensity(const Scene& scene, int meshIndex, const std::string& driver, double duration) {
  if (driver.empty()) return [duration](double seconds) { return rampIntensity(seconds, duration); };
  if (meshIndex < 0 || meshIndex >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("detail: no mesh " + std::to_string(meshIndex) + " in the scene");
  const MeshPart& input = scene.meshes[static_cast<size_t>(meshIndex)];
  const int mesh = meshIndex;
  // The driver's curve over the scene's first clip that keys it: a blend shape's weight, or a joint's
  // turn from its bind pose as a share of its largest turn in that clip ("joint:NAME").
  std::vector<double> driverTimes, driverValues;
  const std::string jointPrefix = "joint:";
  if (driver.rfind(jointPrefix, 0) == 0) {
    const std::string name = driver.substr(jointPrefix.size());
    const int joint = scene.skeleton.find(name);
    if (joint < 0) throw InvalidInput("detail: the scene has no joint '" + name + "' to drive the patterns");
    const Quat bind = scene.skeleton.joints[static_cast<size_t>(joint)].rotation;
    for (const Animation& a : scene.animations) {
      for (const JointChannel& c : a.jointChannels)
        if (c.joint == joint && !c.rotations.empty() && c.times.size() == c.rotations.size()) {
          driverTimes = c.times;
          for (const Quat& q : c.rotations) driverValues.push_back(bind.angularDistance(q));
        }
      if (!driverTimes.empty()) break;
    }
    if (driverTimes.empty()) throw InvalidInput("detail: no clip turns the joint '" + name + "'");
    const double most = *std::max_element(driverValues.begin(), driverValues.end());
    for (double& v : driverValues) v = most > 0.0 ? v / most : 0.0;
  } else {
    int target = -1;
    for (size_t t = 0; t < input.morphTargets.size(); ++t)
      if (input.morphTargets[t].name == driver) target = static_cast<int>(t);
    if (target < 0)
      throw InvalidInput("detail: the mesh has no morph target '" + driver + "' to drive the patterns (a joint is 'joint:NAME')");
    for (const Animation& a : scene.animations) {
      for (const MorphChannel& c : a.morphChannels)
        if (c.mesh == mesh && !c.times.empty() && target < c.weights.cols()) {
          driverTimes = c.times;
          for (Eigen::Index k = 0; k < c.weights.rows(); ++k) driverValues.push_back(c.weights(k, target));
        }
      if (!driverTimes.empty()) break;
    }
    if (driverTimes.empty()) throw InvalidInput("detail: no clip keys the weight of '" + driver + "'");
  }
  return [times = std::move(driverTimes), values = std::move(driverValues)](double seconds) {
    if (seconds <= times.front()) return values.front();
    for (size_t k = 1; k < times.size(); ++k)
      if (seconds <= times[k]) {
        const double span = times[k] - times[k - 1];
        const double u = span > 0.0 ? (seconds - times[k - 1]) / span : 1.0;
        return (1.0 - u) * values[k - 1] + u * values[k];
      }
    return values.back();
  };
}

PreparedDetail prepareDetail(const MeshPart& input, const std::vector<DetailRegion>& regions, int levels, Progress* progress,
                             const PreparedDetail* reuse) {
  if (levels < 0 || levels > 4) throw InvalidInput("detail: subdivision levels must be 0..4");
  if (regions.empty()) throw InvalidInput("detail: no region");
  PreparedDetail out;
  out.levels = levels;
  std::vector<DetailRegion> specs = regions;
  VertexRegion all{"", {}};
  for (DetailRegion& r : specs) {
    r.region = checkedRegion(input, r.region);
    all.name += (all.name.empty() ? "" : " + ") + r.region.name;
    all.vertices.insert(all.vertices.end(), r.region.vertices.begin(), r.region.vertices.end());
  }
  std::sort(all.vertices.begin(), all.vertices.end());
  all.vertices.erase(std::unique(all.vertices.begin(), all.vertices.end()), all.vertices.end());
  out.subdividedVertices = all.vertices;
  // Each level about quadruples the region's vertices.
  limits::check("detail", "the vertices after " + std::to_string(levels) + " subdivision levels",
                input.vertexCount() + static_cast<long long>(all.vertices.size()) * ((1LL << (2 * levels)) - 1),
                limits::kSubdividedVertices);
  if (levels == 0) {
    out.mesh = input;
  } else {
    if (reuse && reuse->subdivision && reuse->levels == levels && reuse->subdividedVertices == all.vertices) {
      out.subdivision = reuse->subdivision;
    } else {
      SubProgress sub(progress, 0.0, 0.3);
      out.subdivision = std::make_shared<const RegionSubdivision>(subdivideRegion(input, all, levels, sub.get()));
    }
    for (DetailRegion& r : specs) r.region = refinedRegion(*out.subdivision, r.region);
    out.mesh = out.subdivision->mesh;
    out.addedVertices = out.mesh.vertexCount() - input.vertexCount();
  }
  for (const DetailRegion& r : specs) out.evaluators.emplace_back(out.mesh, r);
  return out;
}

DetailBakeResult bakeDetail(const Scene& scene, const std::vector<DetailRegion>& regions, const DetailBakeOptions& options,
                            Progress* progress) {
  if (options.mesh < 0 || options.mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("detail: no mesh " + std::to_string(options.mesh) + " in the scene");
  if (options.frames < 1 || options.frames > 10000) throw InvalidInput("detail: frames must be 1..10000");
  if (!(options.fps > 0.0) || !std::isfinite(options.fps)) throw InvalidInput("detail: fps must be > 0");
  const MeshPart& input = scene.meshes[static_cast<size_t>(options.mesh)];
  const std::function<double(double)> intensityAt =
      detailIntensity(scene, options.mesh, options.driver, options.frames / options.fps);
  DetailBakeResult out;
  out.scene = scene;
  PreparedDetail prepared = prepareDetail(input, regions, options.levels, progress);
  MeshPart& mesh = prepared.mesh;
  std::vector<DetailEvaluator>& evaluators = prepared.evaluators;
  out.addedVertices = prepared.addedVertices;
  for (const DetailEvaluator& e : evaluators) out.regions.push_back(e.region());
  const double duration = options.frames / options.fps;
  std::vector<MorphTarget> targets = mesh.morphTargets;
  const size_t own = targets.size();
  limits::check("detail", "the vertex offsets of " + std::to_string(options.frames) + " frames",
                static_cast<long long>(options.frames + static_cast<int>(own)) * mesh.vertexCount(), limits::kBakedOffsets);
  limits::check("detail", "the morph-weight keys of " + std::to_string(options.frames) + " frames",
                static_cast<long long>(options.frames) * (options.frames + static_cast<long long>(own)), limits::kWeightKeys);
  for (int f = 0; f < options.frames; ++f) {
    checkpoint(progress, 0.3 + 0.7 * f / options.frames, "detail frames");
    const double seconds = f / options.fps;
    MatrixX3d pos = mesh.positions;
    int valid = 0;
    for (const DetailEvaluator& e : evaluators) {
      int recomputed = 0;
      const std::vector<double> o = e.offsets(seconds, duration, intensityAt, &recomputed);
      pos = e.displaced(pos, o);
      valid += recomputed;
      for (double v : o) out.peakOffset = std::max(out.peakOffset, std::abs(v));
    }
    out.validPerFrame.push_back(valid);
    char name[32];
    std::snprintf(name, sizeof name, "detail_%03d", f);
    targets.push_back({name, pos - mesh.positions});
  }
  mesh.morphTargets.clear();
  out.scene.meshes[static_cast<size_t>(options.mesh)] = mesh;
  // The subdivided mesh's own targets first (same names, so the scene's channels keep them), then ours.
  out.scene.meshes[static_cast<size_t>(options.mesh)].morphTargets.assign(targets.begin(),
                                                                          targets.begin() + static_cast<long>(own));
  setMorphTargets(out.scene, options.mesh, targets);
  Animation clip;
  clip.name = "detail";
  MorphChannel ch;
  ch.mesh = options.mesh;
  ch.weights = Eigen::MatrixXd::Zero(options.frames, static_cast<Eigen::Index>(targets.size()));
  for (int f = 0; f < options.frames; ++f) {
    ch.times.push_back(f / options.fps);
    ch.weights(f, static_cast<Eigen::Index>(own) + f) = 1.0;
  }
  clip.morphChannels.push_back(std::move(ch));
  out.scene.animations.push_back(std::move(clip));
  if (!options.driver.empty()) out.notes.push_back("intensity follows '" + options.driver + "'");
  checkpoint(progress, 1.0, "detail frames");
  return out;
}

}  // namespace mien
