#include "core/rig/skinning.h"

#include "core/base/errors.h"

#include <algorithm>

namespace mien {

std::vector<Affine3> globalPose(const Skeleton& skeleton, const std::vector<Affine3>& local) {
  if (local.size() != skeleton.joints.size()) throw InvalidInput("pose: one transform per joint is needed");
  std::vector<Affine3> g(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    const int p = skeleton.joints[i].parent;
    g[i] = p >= 0 ? g[static_cast<size_t>(p)] * local[i] : local[i];
  }
  return g;
}

std::vector<Affine3> bindLocals(const Skeleton& skeleton) {
  std::vector<Affine3> out;
  out.reserve(skeleton.joints.size());
  for (const Joint& j : skeleton.joints) out.push_back(j.local());
  return out;
}

std::vector<Affine3> sampleClip(const Skeleton& skeleton, const Animation& clip, double t) {
  std::vector<Vec3> translation, scale;
  std::vector<Quat> rotation;
  for (const Joint& j : skeleton.joints) {
    translation.push_back(j.translation);
    rotation.push_back(j.rotation);
    scale.push_back(j.scale);
  }
  for (const JointChannel& c : clip.jointChannels) {
    if (c.joint < 0 || c.joint >= static_cast<int>(skeleton.joints.size()) || c.times.empty()) continue;
    const auto j = static_cast<size_t>(c.joint);
    // The key interval holding t.
    size_t k = 0;
    double u = 0.0;
    if (t <= c.times.front()) {
      k = 0;
    } else if (t >= c.times.back()) {
      k = c.times.size() - 1;
    } else {
      k = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
      u = (t - c.times[k]) / (c.times[k + 1] - c.times[k]);
    }
    const size_t k1 = std::min(k + 1, c.times.size() - 1);
    if (!c.translations.empty()) translation[j] = (1 - u) * c.translations[k] + u * c.translations[k1];
    if (!c.rotations.empty()) rotation[j] = c.rotations[k].slerp(u, c.rotations[k1]);
    if (!c.scales.empty()) scale[j] = (1 - u) * c.scales[k] + u * c.scales[k1];
  }
  std::vector<Affine3> out;
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    Affine3 a = Affine3::Identity();
    a.translate(translation[j]);
    a.rotate(rotation[j].normalized());
    a.scale(scale[j]);
    out.push_back(a);
  }
  return out;
}

MatrixX3d skinPositions(const MeshPart& mesh, const Skeleton& skeleton, const std::vector<Affine3>& pose, SkinningMethod method) {
  const SkinWeights& w = mesh.skin;
  if (w.empty() || static_cast<int>(w.offsets.size()) != mesh.vertexCount() + 1)
    throw InvalidInput("skinning: mesh '" + mesh.name + "' has no skin weights");
  if (pose.size() != skeleton.joints.size()) throw InvalidInput("skinning: one pose transform per joint is needed");
  const std::vector<Affine3> bind = skeleton.globalBind();
  std::vector<Affine3> skinning(pose.size());
  for (size_t j = 0; j < pose.size(); ++j) skinning[j] = pose[j] * bind[j].inverse();
  // Dual quaternions of the rigid parts, signs aligned with the first influence's.
  std::vector<Quat> real(pose.size()), dual(pose.size());
  if (method == SkinningMethod::DualQuaternion)
    for (size_t j = 0; j < pose.size(); ++j) {
      const Quat q(skinning[j].rotation());
      const Vec3 tr = skinning[j].translation();
      const Quat tq(0.0, tr.x(), tr.y(), tr.z());
      Quat d = tq * q;
      d.coeffs() *= 0.5;
      real[j] = q;
      dual[j] = d;
    }
  MatrixX3d out(mesh.vertexCount(), 3);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const Vec3 p = mesh.positions.row(v).transpose();
    const int begin = w.offsets[static_cast<size_t>(v)], end = w.offsets[static_cast<size_t>(v) + 1];
    double total = 0.0;
    for (int k = begin; k < end; ++k) total += w.weights[static_cast<size_t>(k)];
    if (end == begin || !(total > 0.0)) {
      out.row(v) = p.transpose();
      continue;
    }
    for (int k = begin; k < end; ++k)
      if (w.joints[static_cast<size_t>(k)] < 0 || w.joints[static_cast<size_t>(k)] >= static_cast<int>(pose.size()))
        throw InvalidInput("skinning: a weight names a joint out of range");
    if (method == SkinningMethod::Linear) {
      Vec3 q = Vec3::Zero();
      for (int k = begin; k < end; ++k)
        q += (w.weights[static_cast<size_t>(k)] / total) * (skinning[static_cast<size_t>(w.joints[static_cast<size_t>(k)])] * p);
      out.row(v) = q.transpose();
      continue;
    }
    Eigen::Vector4d r = Eigen::Vector4d::Zero(), d = Eigen::Vector4d::Zero();
    const Quat& pivot = real[static_cast<size_t>(w.joints[static_cast<size_t>(begin)])];
    for (int k = begin; k < end; ++k) {
      const auto j = static_cast<size_t>(w.joints[static_cast<size_t>(k)]);
      const double s = (w.weights[static_cast<size_t>(k)] / total) * (real[j].dot(pivot) < 0.0 ? -1.0 : 1.0);
      r += s * real[j].coeffs();
      d += s * dual[j].coeffs();
    }
    const double norm = r.norm();
    Quat qr(r(3), r(0), r(1), r(2)), qd(d(3), d(0), d(1), d(2));
    qr.coeffs() /= norm;
    qd.coeffs() /= norm;
    // Translation 2 qd qr*, then rotate.
    Quat t = qd * qr.conjugate();
    const Vec3 translation = 2.0 * Vec3(t.x(), t.y(), t.z());
    out.row(v) = (qr * p + translation).transpose();
  }
  return out;
}

bool clipMovesMesh(const Scene& scene, int mesh, const Animation& clip) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size())) return false;
  const MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  for (const MorphChannel& c : clip.morphChannels)
    if (c.mesh == mesh && !c.times.empty() && c.weights.cols() > 0 && !m.morphTargets.empty()) return true;
  return !m.skin.empty() && !scene.skeleton.joints.empty() && !clip.jointChannels.empty();
}

Eigen::VectorXd morphWeightsAt(const Scene& scene, int mesh, const Animation& clip, double t) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("animation: mesh " + std::to_string(mesh) + " is not in the scene");
  const MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.morphTargets.size()));
  for (const MorphChannel& c : clip.morphChannels) {
    if (c.mesh != mesh || c.times.empty() || c.weights.rows() != static_cast<Eigen::Index>(c.times.size())) continue;
    size_t k = 0;
    double u = 0.0;
    if (t >= c.times.back()) {
      k = c.times.size() - 1;
    } else if (t > c.times.front()) {
      k = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
      u = (t - c.times[k]) / (c.times[k + 1] - c.times[k]);
    }
    const size_t k1 = std::min(k + 1, c.times.size() - 1);
    const Eigen::Index targets = std::min<Eigen::Index>(c.weights.cols(), w.size());
    for (Eigen::Index i = 0; i < targets; ++i)
      w(i) += (1.0 - u) * c.weights(static_cast<Eigen::Index>(k), i) + u * c.weights(static_cast<Eigen::Index>(k1), i);
  }
  return w;
}

MatrixX3d animatedPositions(const Scene& scene, int mesh, const Animation& clip, double t, SkinningMethod method) {
  const Eigen::VectorXd w = morphWeightsAt(scene, mesh, clip, t);
  const MeshPart& m = scene.meshes[static_cast<size_t>(mesh)];
  MatrixX3d out = m.positions;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const MatrixX3d& d = m.morphTargets[static_cast<size_t>(i)].deltas;
    if (w(i) != 0.0 && d.rows() == out.rows()) out += w(i) * d;
  }
  if (m.skin.empty() || scene.skeleton.joints.empty() || clip.jointChannels.empty()) return out;
  MeshPart shaped = m;
  shaped.positions = std::move(out);
  return skinPositions(shaped, scene.skeleton, globalPose(scene.skeleton, sampleClip(scene.skeleton, clip, t)), method);
}

}  // namespace mien
