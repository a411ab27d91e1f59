#include "core/rig/rig_clips.h"

#include "core/base/errors.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>

namespace mien {

namespace {
constexpr double kFps = 30.0;

double bump(double u) { return 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * u); }  // 0 -> 1 -> 0 over [0, 1]

Vec3 landmarkAt(const Scene& scene, const Landmark& l) {
  const MatrixX3d& V = scene.meshes.front().positions;
  return l.vertex >= 0 && l.vertex < V.rows() ? Vec3(V.row(l.vertex).transpose()) : l.position;
}
}  // namespace

Animation rigClip(const AutoRigResult& rig, const std::vector<Landmark>& landmarks, RigClip clip) {
  const Vec3 side = rig.up.cross(rig.front);
  Animation a;
  if (clip == RigClip::Chew) {
    if (rig.jawJoint < 0) throw InvalidInput("chew clip: the rig has no jaw bone");
    a.name = "chew";
    JointChannel c{rig.jawJoint, {}, {}, {}, {}};
    const int frames = static_cast<int>(3.0 * kFps) + 1;
    for (int f = 0; f < frames; ++f) {
      const double t = f / kFps, u = std::fmod(t, 1.0);
      const double open = bump(u) * 18.0 * std::numbers::pi / 180.0;
      const double grind = std::sin(2.0 * std::numbers::pi * u) * bump(u) * 4.0 * std::numbers::pi / 180.0;
      c.times.push_back(t);
      c.rotations.push_back(Quat(Eigen::AngleAxisd(grind, rig.up) * Eigen::AngleAxisd(open, side)));
    }
    a.jointChannels.push_back(std::move(c));
    return a;
  }
  if (clip == RigClip::HeadTurn) {
    a.name = "head_turn";
    JointChannel c{rig.headJoint, {}, {}, {}, {}};
    const int frames = static_cast<int>(3.0 * kFps) + 1;
    for (int f = 0; f < frames; ++f) {
      const double t = f / kFps;
      const double turn = std::sin(2.0 * std::numbers::pi * t / 3.0) * 30.0 * std::numbers::pi / 180.0;
      const double nod = std::sin(4.0 * std::numbers::pi * t / 3.0) * 10.0 * std::numbers::pi / 180.0;
      c.times.push_back(t);
      c.rotations.push_back(Quat(Eigen::AngleAxisd(turn, rig.up) * Eigen::AngleAxisd(nod, side)));
    }
    a.jointChannels.push_back(std::move(c));
    return a;
  }
  // Blink.
  a.name = "blink";
  const auto bind = rig.scene.skeleton.globalBind();
  int moved = 0;
  for (const char* s : {"_L", "_R"}) {
    const Landmark* upper = nullptr;
    const Landmark* lower = nullptr;
    for (const Landmark& l : landmarks) {
      if (l.name == std::string("eyelid_upper") + s) upper = &l;
      if (l.name == std::string("eyelid_lower") + s) lower = &l;
    }
    if (!upper || !lower)
      throw InvalidInput(std::string("blink clip: needs the eyelid_upper") + s + " and eyelid_lower" + s + " landmarks");
    const Vec3 top = landmarkAt(rig.scene, *upper), bottom = landmarkAt(rig.scene, *lower);
    const Vec3 eye = 0.5 * (top + bottom);
    const double gap = (top - bottom).norm();
    double eyeDistance = 4.0 * gap;
    if (rig.eyeJoints[0] >= 0 && rig.eyeJoints[1] >= 0)
      eyeDistance =
          (bind[static_cast<size_t>(rig.eyeJoints[0])].translation() - bind[static_cast<size_t>(rig.eyeJoints[1])].translation())
              .norm();
    // The facial bones over the upper lid: above the eye's middle and near it; at least the one nearest
    // the upper lid.
    std::vector<int> over;
    int nearest = -1;
    double nearestDistance = std::numeric_limits<double>::infinity();
    for (int j : rig.facialJoints) {
      const Vec3 at = bind[static_cast<size_t>(j)].translation();
      if ((at - eye).norm() < 0.5 * eyeDistance && (at - eye).dot(rig.up) > 0.0) over.push_back(j);
      const double d = (at - top).norm();
      if ((at - eye).dot(rig.up) > -0.25 * gap && d < nearestDistance) {
        nearestDistance = d;
        nearest = j;
      }
    }
    if (over.empty() && nearest >= 0 && nearestDistance < 0.5 * eyeDistance) over.push_back(nearest);
    for (int j : over) {
      const Vec3 at = bind[static_cast<size_t>(j)].translation();
      // Down by the lids' gap (along the down direction), fading with the distance from the upper lid.
      const double fade = std::exp(-std::pow((at - top).norm() / (0.25 * eyeDistance), 2));
      const Vec3 drop = -gap * fade * rig.up;
      const Joint& joint = rig.scene.skeleton.joints[static_cast<size_t>(j)];
      const Mat3 toParent = bind[static_cast<size_t>(joint.parent)].rotation().transpose();
      JointChannel c{j, {}, {}, {}, {}};
      const int frames = static_cast<int>(1.0 * kFps) + 1;
      for (int f = 0; f < frames; ++f) {
        const double t = f / kFps;
        c.times.push_back(t);
        c.translations.push_back(joint.translation + toParent * (bump(t) * drop));
      }
      a.jointChannels.push_back(std::move(c));
      ++moved;
    }
  }
  if (moved == 0)
    throw InvalidInput("blink clip: no facial bone lies over an upper eyelid (more bones, or a higher eye density)");
  return a;
}

}  // namespace mien
