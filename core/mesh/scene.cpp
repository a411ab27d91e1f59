#include "core/mesh/scene.h"

#include "core/base/errors.h"

#include <algorithm>
#include <cmath>

namespace mien {

Affine3 Joint::local() const {
  Affine3 a = Affine3::Identity();
  a.translate(translation);
  a.rotate(rotation.normalized());
  a.scale(scale);
  return a;
}

void decomposeTransform(const Affine3& a, Vec3& translation, Quat& rotation, Vec3& scale) {
  translation = a.translation();
  Mat3 rot, scl;
  a.computeRotationScaling(&rot, &scl);
  rotation = Quat(rot).normalized();
  scale = scl.diagonal();
}

void Joint::setLocal(const Affine3& transform) { decomposeTransform(transform, translation, rotation, scale); }

int Skeleton::find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Affine3> Skeleton::globalBind() const {
  std::vector<Affine3> g(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    const int p = joints[i].parent;
    g[i] = p >= 0 ? g[static_cast<size_t>(p)] * joints[i].local() : joints[i].local();
  }
  return g;
}

double Animation::duration() const {
  double d = 0.0;
  for (const auto& c : jointChannels)
    if (!c.times.empty()) d = std::max(d, c.times.back());
  for (const auto& c : morphChannels)
    if (!c.times.empty()) d = std::max(d, c.times.back());
  return d;
}

Box3 Scene::bounds() const {
  Box3 b;
  for (const auto& m : meshes)
    for (Eigen::Index i = 0; i < m.positions.rows(); ++i) b.extend(m.positions.row(i).transpose());
  return b;
}

int Scene::totalVertices() const {
  int n = 0;
  for (const auto& m : meshes) n += m.vertexCount();
  return n;
}

namespace {
// The message is built only on failure: validation runs over every index of large meshes.
template <typename Message>
void require(bool ok, Message&& what) {
  if (!ok) throw InvalidInput("scene: " + std::string(what()));
}
bool increasing(const std::vector<double>& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) return false;
    if (i > 0 && !(t[i] > t[i - 1])) return false;
  }
  return true;
}
}  // namespace

void validateScene(const Scene& scene) {
  const int nj = static_cast<int>(scene.skeleton.joints.size());
  for (int j = 0; j < nj; ++j) {
    const int p = scene.skeleton.joints[static_cast<size_t>(j)].parent;
    require(p < j, [&] { return "joint '" + scene.skeleton.joints[static_cast<size_t>(j)].name + "' comes before its parent"; });
  }
  for (const auto& m : scene.meshes) {
    const std::string where = "mesh '" + m.name + "'";
    const int nv = m.vertexCount();
    require(m.faces.offsets.size() >= 1 && m.faces.offsets.front() == 0 && m.faces.offsets.back() == m.faces.corners(),
            [&] { return where + " has a broken face list"; });
    for (int f = 0; f < m.faces.size(); ++f)
      require(m.faces.faceSize(f) >= 3, [&] { return where + " has a face with fewer than 3 corners"; });
    for (int v : m.faces.indices) require(v >= 0 && v < nv, [&] { return where + " has a face index out of range"; });
    require(m.cornerUVs.rows() == 0 || m.cornerUVs.rows() == m.faces.corners(),
            [&] { return where + " has UVs for the wrong number of corners"; });
    require(m.cornerNormals.rows() == 0 || m.cornerNormals.rows() == m.faces.corners(),
            [&] { return where + " has normals for the wrong number of corners"; });
    for (const auto& t : m.morphTargets)
      require(t.deltas.rows() == nv, [&] { return where + " morph target '" + t.name + "' has the wrong vertex count"; });
    for (const auto& c : m.combinations) {
      auto has = [&](const std::string& name) {
        return std::any_of(m.morphTargets.begin(), m.morphTargets.end(), [&](const MorphTarget& t) { return t.name == name; });
      };
      require(has(c.target), [&] { return where + " has a combination for a missing morph target '" + c.target + "'"; });
      require(c.drivers.size() >= 2, [&] { return where + " combination '" + c.target + "' has fewer than two drivers"; });
      for (const auto& d : c.drivers)
        require(d != c.target && has(d), [&] { return where + " combination '" + c.target + "' has a bad driver '" + d + "'"; });
    }
    if (!m.skin.empty()) {
      require(static_cast<int>(m.skin.offsets.size()) == nv + 1,
              [&] { return where + " has skin weights for the wrong vertex count"; });
      require(m.skin.joints.size() == m.skin.weights.size() && m.skin.offsets.back() == static_cast<int>(m.skin.joints.size()),
              [&] { return where + " has a broken skin weight list"; });
      for (int j : m.skin.joints) require(j >= 0 && j < nj, [&] { return where + " has a skin weight on a missing joint"; });
      for (float w : m.skin.weights)
        require(std::isfinite(w) && w >= 0.0f, [&] { return where + " has a negative or non-finite skin weight"; });
    }
  }
  for (const auto& a : scene.animations) {
    const std::string where = "animation '" + a.name + "'";
    for (const auto& c : a.jointChannels) {
      require(c.joint >= 0 && c.joint < nj, [&] { return where + " animates a missing joint"; });
      require(increasing(c.times), [&] { return where + " has key times that are not increasing"; });
      const size_t n = c.times.size();
      require((c.translations.empty() || c.translations.size() == n) && (c.rotations.empty() || c.rotations.size() == n) &&
                  (c.scales.empty() || c.scales.size() == n),
              [&] { return where + " has key arrays of the wrong length"; });
    }
    for (const auto& c : a.morphChannels) {
      require(c.mesh >= 0 && c.mesh < static_cast<int>(scene.meshes.size()), [&] { return where + " animates a missing mesh"; });
      require(increasing(c.times), [&] { return where + " has key times that are not increasing"; });
      const auto& mesh = scene.meshes[static_cast<size_t>(c.mesh)];
      require(c.weights.rows() == static_cast<Eigen::Index>(c.times.size()) &&
                  c.weights.cols() == static_cast<Eigen::Index>(mesh.morphTargets.size()),
              [&] { return where + " has a morph weight table of the wrong size"; });
      require(c.weights.allFinite(), [&] { return where + " has non-finite morph weights"; });
    }
  }
}

void setMorphTargets(Scene& scene, int mesh, std::vector<MorphTarget> targets) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("morph targets: mesh " + std::to_string(mesh) + " is not in the scene");
  MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  for (const MorphTarget& t : targets)
    if (t.deltas.rows() != m.vertexCount())
      throw InvalidInput("morph target '" + t.name + "' has " + std::to_string(t.deltas.rows()) + " offsets for " +
                         std::to_string(m.vertexCount()) + " vertices");
  const size_t before = m.morphTargets.size();
  for (MorphTarget& t : targets) {
    auto same =
        std::find_if(m.morphTargets.begin(), m.morphTargets.end(), [&](const MorphTarget& o) { return o.name == t.name; });
    if (same != m.morphTargets.end())
      *same = std::move(t);
    else
      m.morphTargets.push_back(std::move(t));
  }
  // Replaced targets keep their column; new ones are appended at weight 0.
  const auto count = static_cast<Eigen::Index>(m.morphTargets.size());
  for (Animation& a : scene.animations)
    for (MorphChannel& c : a.morphChannels) {
      if (c.mesh != mesh || c.weights.cols() == count) continue;
      Eigen::MatrixXd w = Eigen::MatrixXd::Zero(c.weights.rows(), count);
      w.leftCols(std::min<Eigen::Index>(static_cast<Eigen::Index>(before), c.weights.cols())) =
          c.weights.leftCols(std::min<Eigen::Index>(static_cast<Eigen::Index>(before), c.weights.cols()));
      c.weights = std::move(w);
    }
}

}  // namespace mien
