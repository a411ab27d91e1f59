#include "core/tears/tear_bake.h"

#include "core/base/errors.h"
#include "core/base/limits.h"
#include "core/mesh/normals.h"
#include "core/rig/skinning.h"

#include <chrono>
#include <cmath>
#include <set>

namespace mien {

namespace {
using Clock = std::chrono::steady_clock;

// One morph target per frame (frame − first frame) and the one-hot weights that play them in turn.
void addBaked(Scene& out, MeshPart mesh, const std::vector<MatrixX3d>& frames, const std::vector<double>& times,
              Animation& clip) {
  mesh.positions = frames.front();
  for (size_t f = 0; f < frames.size(); ++f) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%03zu", mesh.name.c_str(), f);
    mesh.morphTargets.push_back({name, frames[f] - frames.front()});
  }
  out.meshes.push_back(std::move(mesh));
  MorphChannel ch;
  ch.mesh = static_cast<int>(out.meshes.size()) - 1;
  const auto n = static_cast<Eigen::Index>(frames.size());
  ch.weights = Eigen::MatrixXd::Identity(n, n);
  ch.times = times;
  clip.morphChannels.push_back(std::move(ch));
}

void checkFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw InvalidInput(std::string("tears: ") + what + " must be a finite number");
}
}  // namespace

std::string TearSpec::meshName() const {
  if (!name.empty()) return name;
  return (kind == TearKind::Drip ? "tear_drop_" : "tear_shed_") + side;
}

Material tearWater() {
  Material w;
  w.name = "tear_water";
  w.baseColor = Eigen::Vector4d(0.92, 0.95, 1.0, 1.0);
  w.roughness = 0.04;
  w.transmission = 1.0;
  w.ior = 1.333;
  return w;
}

TearAnimator::TearAnimator(const MeshPart& skin, const TearSpec& spec) : m_spec(spec) {
  if (spec.start < 0 || spec.start >= skin.vertexCount())
    throw InvalidInput("tears: the start vertex " + std::to_string(spec.start) + " is outside mesh '" + skin.name + "' (" +
                       std::to_string(skin.vertexCount()) + " vertices)");
  const Vec3 up = spec.shedShape.up;
  if (!(up.norm() > 0.0) || !up.allFinite()) throw InvalidInput("tears: the up axis must be a non-zero direction");
  const auto begin = Clock::now();
  if (spec.kind == TearKind::Shed) {
    m_shed = std::make_shared<const ShedTear>(
        spec.painted.empty() ? buildShedTear(skin, spec.start, spec.shedShape)
                             : buildShedTear(skin, VertexRegion{spec.meshName(), spec.painted}, spec.shedShape));
  } else {
    checkFinite(spec.dropT0, "the drop's first time");
    checkFinite(spec.dropRate, "the drop's rate");
    if (!(spec.dropScale > 0.0) || !std::isfinite(spec.dropScale) || spec.dropRate < 0.0)
      throw InvalidInput("tears: the drop's scale must be positive and its rate 0 or more");
    const MeshPart rest = dripMesh(spec.dropT0, spec.dripShape);  // checks the shape's own parameters
    // The drop's frame: z down the fall, x across the face, y out of it.
    const MatrixX3d normals = vertexNormals(skin.positions, skin.faces, up);
    const Vec3 n = normals.row(spec.start).transpose();
    const Vec3 down = -up.normalized();
    Vec3 across = down.cross(n);
    if (across.norm() < 1e-9) across = down.unitOrthogonal();
    across.normalize();
    m_frame.col(0) = across;
    m_frame.col(1) = down.cross(across).normalized();
    m_frame.col(2) = down;
    m_scale = spec.dropScale * (skin.positions.colwise().maxCoeff() - skin.positions.colwise().minCoeff()).norm();
    // It hangs from the start, a drop's half-width off the skin along the start's normal.
    m_lift = (rest.positions.col(0).maxCoeff() - rest.positions.col(0).minCoeff()) * 0.5 * m_scale;
    m_topZ = rest.positions.col(2).minCoeff();
    // Its way down: straight down in front of the skin. The skin below the start within a drop's
    // width of the fall line, by how far below the start it lies: the most it stands out (along the
    // start's normal, made level) down to each depth, plus the drop's half-width, is the drop's offset
    // there. So it slides over the cheek while the cheek bulges out, then falls free, never into it.
    Vec3 out = n - n.dot(down) * down;
    m_out = out.norm() > 1e-9 ? Vec3(out.normalized()) : Vec3(n.normalized());
    const Vec3 o = skin.positions.row(spec.start).transpose();
    std::vector<std::pair<double, double>> below;  // (depth below the start, how far it stands out)
    for (Eigen::Index v = 0; v < skin.vertexCount(); ++v) {
      const Vec3 d = skin.positions.row(v).transpose() - o;
      if (d.dot(down) < 0.0 || std::abs(d.dot(across)) > 2.0 * m_lift) continue;
      below.emplace_back(d.dot(down), d.dot(m_out));
    }
    std::sort(below.begin(), below.end());
    double most = 0.0;
    for (const auto& [depth, stands] : below) {
      most = std::max(most, stands);
      if (m_envelope.empty() || depth > m_envelope.back().first)
        m_envelope.emplace_back(depth, most);
      else
        m_envelope.back().second = most;
    }
  }
  m_buildSeconds = std::chrono::duration<double>(Clock::now() - begin).count();
}

void TearAnimator::setTiming(const TearSpec& spec) {
  if (!(spec.dropRate >= 0.0) || !std::isfinite(spec.dropRate)) throw InvalidInput("tears: the drop's rate must be 0 or more");
  checkFinite(spec.shedShape.s, "s");
  checkFinite(spec.shedShape.c, "c");
  m_spec.shedShape.s = spec.shedShape.s;
  m_spec.shedShape.c = spec.shedShape.c;
  m_spec.dropRate = spec.dropRate;
}

TearSpec TearAnimator::withoutTiming(TearSpec spec) {
  spec.shedShape.s = spec.shedShape.c = 0.0;
  spec.dropRate = 0.0;
  return spec;
}

double TearAnimator::travel(double seconds) const {
  if (m_spec.kind != TearKind::Drip) return 0.0;
  const DripOptions& d = m_spec.dripShape;
  const double t = m_spec.dropT0 + m_spec.dropRate * seconds;
  return m_scale * d.lambda * (std::max(t, d.minT) - std::max(m_spec.dropT0, d.minT));
}

Vec3 TearAnimator::dropPlace(double seconds, const MatrixX3d& skinPositions) const {
  if (skinPositions.rows() <= m_spec.start) throw InvalidInput("tears: skin positions of another mesh");
  Vec3 start = skinPositions.row(m_spec.start).transpose();
  if (m_spec.kind != TearKind::Drip) return start;
  // Down by its travel; out by the most the skin stands out above its bottom (a drop's width lower).
  const double fallen = travel(seconds);
  const double reach = fallen + 2.0 * m_lift;
  const auto it = std::upper_bound(m_envelope.begin(), m_envelope.end(), reach,
                                   [](double d, const std::pair<double, double>& e) { return d < e.first; });
  const double stands = it == m_envelope.begin() ? 0.0 : std::prev(it)->second;
  return start + fallen * m_frame.col(2) + (std::max(0.0, stands) + m_lift) * m_out;
}

Vec3 TearAnimator::origin(const MatrixX3d& skinPositions) const { return dropPlace(0.0, skinPositions); }

MeshPart TearAnimator::at(double seconds, const MatrixX3d& skinPositions, bool withTravel) const {
  MeshPart out;
  if (m_shed) {
    out = shedTearMesh(*m_shed, skinPositions, coveredDrop(m_spec.shedShape, seconds));
  } else {
    const double t = m_spec.dropT0 + m_spec.dropRate * seconds;
    out = dripMesh(t, m_spec.dripShape);
    // The printed fall λ·t moves every point alike: it is the drop's travel (dropPlace), taken out of
    // the shape, which hangs from its place by its first frame's top.
    const double z0 = m_topZ + travel(seconds) / m_scale;
    const Vec3 o = dropPlace(withTravel ? seconds : 0.0, skinPositions);
    for (Eigen::Index i = 0; i < out.vertexCount(); ++i) {
      Vec3 local = out.positions.row(i).transpose();
      local.z() -= z0;
      out.positions.row(i) = (o + m_scale * (m_frame * local)).transpose();
    }
  }
  out.name = m_spec.meshName();
  out.material = tearWater();
  return out;
}

namespace {

// The clip the tears follow (its index in the scene), or -1 for none.
int followedClip(const Scene& scene, const TearBakeSettings& o) {
  if (o.follow.empty()) return -1;
  int index = -1;
  for (size_t a = 0; a < scene.animations.size(); ++a)
    if (scene.animations[a].name == o.follow) index = static_cast<int>(a);
  if (index < 0) throw InvalidInput("tears: the scene has no clip '" + o.follow + "' to follow");
  if (!clipMovesMesh(scene, o.mesh, scene.animations[static_cast<size_t>(index)]))
    throw InvalidInput("tears: the clip '" + o.follow + "' does not move the skin (mesh " + std::to_string(o.mesh) + ")");
  return index;
}

// Every tear's mesh (and a drop's joint) needs a name no mesh or joint of the head has.
void checkNames(const Scene& scene, const std::vector<TearSpec>& tears, const TearBakeSettings& o) {
  std::set<std::string> names;
  for (const MeshPart& m : scene.meshes) names.insert(m.name);
  for (const Joint& j : scene.skeleton.joints) names.insert(j.name);
  for (const TearSpec& t : tears) {
    const std::string name = t.meshName();
    if (!names.insert(name).second)
      throw InvalidInput("tears: the name '" + name + "' is taken (two tears, or a mesh or joint of the head)");
    if (t.kind == TearKind::Drip && o.dropMotion == DropMotion::Joint && !names.insert(name + "_fall").second)
      throw InvalidInput("tears: the name '" + name + "_fall' is taken");
  }
}

// The head's root joint (the drops' joints go under it): its bind transform, then per frame.
struct RootFrames {
  int joint = -1;
  std::vector<Affine3> at;  // the bind, then one per frame
};

RootFrames rootFrames(const Scene& scene, const Animation* follow, const std::vector<double>& times) {
  RootFrames r;
  for (size_t j = 0; j < scene.skeleton.joints.size(); ++j)
    if (scene.skeleton.joints[j].parent < 0) r.joint = r.joint < 0 ? static_cast<int>(j) : -2;
  if (r.joint == -2) r.joint = -1;  // several roots already: the drops are roots too
  if (r.joint < 0) return r;
  const auto root = static_cast<size_t>(r.joint);
  r.at.push_back(scene.skeleton.globalBind()[root]);
  for (double t : times)
    r.at.push_back(follow ? globalPose(scene.skeleton, sampleClip(scene.skeleton, *follow, t))[root] : r.at.front());
  return r;
}

// A drop's fall as a joint: the drop's mesh bound to it, keyed at `place` per frame.
void addFallJoint(const std::string& name, const RootFrames& root, const Vec3& origin0, const std::vector<Vec3>& place,
                  const std::vector<double>& times, Scene& scene, MeshPart& first, Animation& clip) {
  // Under the head's root joint when it has one (glTF wants one root per skin), keyed so that the
  // drop's place in the world is `place` whatever the root does.
  Joint j;
  j.name = name;
  j.parent = root.joint;
  const Affine3 rootBind = root.joint >= 0 ? root.at.front() : Affine3::Identity();
  j.setLocal(rootBind.inverse() * Eigen::Translation3d(origin0));
  scene.skeleton.joints.push_back(j);
  const int index = static_cast<int>(scene.skeleton.joints.size()) - 1;
  first.skin.offsets.resize(static_cast<size_t>(first.vertexCount()) + 1);
  for (int v = 0; v <= first.vertexCount(); ++v) first.skin.offsets[static_cast<size_t>(v)] = v;
  first.skin.joints.assign(static_cast<size_t>(first.vertexCount()), index);
  first.skin.weights.assign(static_cast<size_t>(first.vertexCount()), 1.0f);
  JointChannel ch;
  ch.joint = index;
  ch.times = times;
  for (size_t f = 0; f < times.size(); ++f) {
    const Affine3 parent = root.joint >= 0 ? root.at[static_cast<size_t>(f + 1)] : Affine3::Identity();
    Vec3 tr, sc;
    Quat q;
    decomposeTransform(parent.inverse() * Eigen::Translation3d(place[f]), tr, q, sc);
    ch.translations.push_back(tr);
    ch.rotations.push_back(q);
    ch.scales.push_back(sc);
  }
  clip.jointChannels.push_back(std::move(ch));
}

}  // namespace

TearBakeResult bakeTears(const Scene& scene, const std::vector<TearSpec>& tears, const TearBakeSettings& o, Progress* progress) {
  if (tears.empty()) throw InvalidInput("tears: no tear to bake");
  if (o.mesh < 0 || o.mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("tears: mesh " + std::to_string(o.mesh) + " is not in the scene (" + std::to_string(scene.meshes.size()) +
                       " meshes)");
  if (!(o.fps > 0.0) || !std::isfinite(o.fps) || o.fps > 1000.0) throw InvalidInput("tears: the frame rate must be in (0, 1000]");
  const int followIndex = followedClip(scene, o);
  const Animation* follow = followIndex >= 0 ? &scene.animations[static_cast<size_t>(followIndex)] : nullptr;
  const int frames = o.frames > 0 ? o.frames : follow ? static_cast<int>(std::ceil(follow->duration() * o.fps - 1e-9)) + 1 : 0;
  if (frames < 1 || frames > 10000) throw InvalidInput("tears: 1 to 10000 frames");
  checkNames(scene, tears, o);
  const MeshPart& skin = scene.meshes[static_cast<size_t>(o.mesh)];
  // What the bake will hold, counted as far as it is known before the work: the tears' weight keys
  // (each tear one shape per frame) and the followed skin now, each tear's offsets once its first
  // frame gives its vertex count, before its other frames are made.
  limits::check("tears", "the tears", static_cast<long long>(tears.size()), limits::kTears);
  limits::check("tears",
                "the morph-weight keys of " + std::to_string(tears.size()) + " tears of " + std::to_string(frames) + " frames",
                static_cast<long long>(tears.size()) * frames * frames, limits::kWeightKeys);
  long long offsets = follow ? static_cast<long long>(frames) * skin.vertexCount() : 0;
  limits::check("tears", "the skin's vertex positions over " + std::to_string(frames) + " frames", offsets,
                limits::kBakedOffsets);

  TearBakeResult out;
  out.scene = scene;
  out.frames = frames;
  std::vector<double> times(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) times[static_cast<size_t>(f)] = f / o.fps;
  // The skin at every frame: its rest shape, or as the followed clip places it.
  std::vector<MatrixX3d> skinAt;
  if (follow) {
    skinAt.reserve(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      checkpoint(progress, 0.2 * f / frames, "the head's clip");
      skinAt.push_back(animatedPositions(scene, o.mesh, *follow, times[static_cast<size_t>(f)]));
    }
  }
  auto skinFrame = [&](int f) -> const MatrixX3d& { return follow ? skinAt[static_cast<size_t>(f)] : skin.positions; };

  const RootFrames root = rootFrames(scene, follow, times);
  Animation own;
  own.name = "tears";
  Animation& clip = follow ? out.scene.animations[static_cast<size_t>(followIndex)] : own;
  std::chrono::duration<double> frameTime{0.0};
  out.baseLift = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < tears.size(); ++k) {
    const TearSpec& spec = tears[k];
    const double base = 0.2 + 0.8 * static_cast<double>(k) / static_cast<double>(tears.size());
    checkpoint(progress, base, spec.meshName());
    const TearAnimator tear(skin, spec);
    out.buildSeconds += tear.buildSeconds();
    const bool jointFall = spec.kind == TearKind::Drip && o.dropMotion == DropMotion::Joint;
    const Vec3 origin0 = tear.origin(skinFrame(0));
    std::vector<MatrixX3d> shapes;
    std::vector<Vec3> place;  // the drop's joint, per frame
    MeshPart first;
    for (int f = 0; f < frames; ++f) {
      checkpoint(progress, base + 0.8 / static_cast<double>(tears.size()) * f / frames, spec.meshName());
      const auto t0 = Clock::now();
      MeshPart m = tear.at(times[static_cast<size_t>(f)], skinFrame(f), !jointFall);
      if (jointFall) {
        // The shape at the first frame's place; the joint carries it where the skin and its travel take it.
        m.positions.rowwise() -= (tear.origin(skinFrame(f)) - origin0).transpose();
        place.push_back(tear.dropPlace(times[static_cast<size_t>(f)], skinFrame(f)));
      }
      frameTime += Clock::now() - t0;
      if (f == 0) {
        offsets += static_cast<long long>(frames) * m.vertexCount();
        limits::check("tears",
                      "the vertex offsets of " + std::to_string(k + 1) + " tears over " + std::to_string(frames) + " frames",
                      offsets, limits::kBakedOffsets);
        shapes.reserve(static_cast<size_t>(frames));
      }
      shapes.push_back(m.positions);
      if (f == 0) first = std::move(m);
    }
    if (spec.kind == TearKind::Shed) {
      out.shedVertices += first.vertexCount();
      out.shedPathDrop = std::max(out.shedPathDrop, tear.shed()->pathDrop);
      out.baseLift = std::min(out.baseLift, tear.shed()->clearance);
    } else {
      out.dripVertices += first.vertexCount();
    }
    if (jointFall) addFallJoint(spec.meshName() + "_fall", root, origin0, place, times, out.scene, first, clip);
    addBaked(out.scene, std::move(first), shapes, times, clip);
  }
  if (!std::isfinite(out.baseLift)) out.baseLift = 0.0;
  out.frameSeconds = frameTime.count() / frames;
  if (!follow) out.scene.animations.push_back(std::move(own));
  validateScene(out.scene);
  checkpoint(progress, 1.0, "tears");
  return out;
}

std::vector<TearSpec> tearsAt(int startVertex, const TearBakeOptions& o) {
  if (!o.drip && !o.shed) throw InvalidInput("tears: neither a dripping nor a shedding tear asked for");
  std::vector<TearSpec> tears;
  for (const bool drip : {false, true}) {
    if (drip ? !o.drip : !o.shed) continue;
    TearSpec t = drip ? o.dripTear : o.shedTear;
    t.kind = drip ? TearKind::Drip : TearKind::Shed;
    t.start = startVertex;
    t.side = o.side;
    t.shedShape.up = o.shedTear.shedShape.up;
    tears.push_back(std::move(t));
  }
  return tears;
}

TearBakeResult bakeTears(const Scene& scene, int startVertex, const TearBakeOptions& o, Progress* progress) {
  return bakeTears(scene, tearsAt(startVertex, o), o.settings, progress);
}

}  // namespace mien
