#include "core/mesh/transform_scene.h"

#include "core/base/errors.h"

#include <cmath>

namespace mien {

Mat3 upAxisRotation(UpAxis from, UpAxis to) {
  if (from == to) return Mat3::Identity();
  // Z-up (x right, -y front, z up) to Y-up (x right, z front, y up): a -90° turn about X.
  Mat3 zToY;
  zToY << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return from == UpAxis::Z ? zToY : Mat3(zToY.transpose());
}

void transformScene(Scene& scene, double scale, const Mat3& rotation) {
  if (!std::isfinite(scale) || scale <= 0.0) throw InvalidInput("transform: scale must be a finite number above zero");
  if (!rotation.allFinite() || !(rotation * rotation.transpose()).isIdentity(1e-9) || rotation.determinant() < 0.0)
    throw InvalidInput("transform: the matrix is not a rotation");
  const Mat3 linear = scale * rotation;
  const Quat q(rotation);
  for (MeshPart& m : scene.meshes) {
    m.positions = m.positions * linear.transpose();
    for (MorphTarget& t : m.morphTargets) t.deltas = t.deltas * linear.transpose();
    if (m.cornerNormals.rows() > 0) m.cornerNormals = m.cornerNormals * rotation.transpose();
  }
  // Conjugation: a local transform T,R,S becomes s·Rot·T, Rot·R·Rotᵀ, S (uniform scale commutes).
  for (Joint& j : scene.skeleton.joints) {
    j.translation = linear * j.translation;
    j.rotation = (q * j.rotation * q.conjugate()).normalized();
  }
  for (Animation& a : scene.animations)
    for (JointChannel& c : a.jointChannels) {
      for (Vec3& t : c.translations) t = linear * t;
      for (Quat& r : c.rotations) r = (q * r * q.conjugate()).normalized();
    }
}

}  // namespace mien
