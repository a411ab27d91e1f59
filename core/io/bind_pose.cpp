#include "core/base/errors.h"
#include "core/io/formats.h"

#include <cmath>

namespace mien::detail {

namespace {
bool finite(const Affine3& a) { return a.matrix().allFinite(); }
}  // namespace

void restFromBind(const std::string& path, ImportResult& result, const std::vector<Affine3>& poseGlobal,
                  const std::vector<std::optional<Affine3>>& bindGlobal) {
  auto& joints = result.scene.skeleton.joints;
  const size_t n = joints.size();
  if (poseGlobal.size() != n || bindGlobal.size() != n) throw std::logic_error("restFromBind: one transform per joint");
  std::vector<Affine3> bind(n), poseLocal(n);
  double extent = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const int p = joints[i].parent;
    if (!finite(poseGlobal[i])) throw IoError(path, "joint '" + joints[i].name + "' has a transform that is not finite");
    poseLocal[i] = p >= 0 ? Affine3(poseGlobal[static_cast<size_t>(p)].inverse() * poseGlobal[i]) : poseGlobal[i];
    if (bindGlobal[i]) {
      const Affine3& b = *bindGlobal[i];
      const double det = b.linear().determinant();
      if (!finite(b) || !(std::abs(det) > 1e-18))
        throw IoError(path, "joint '" + joints[i].name + "' has an inverse bind matrix that is not finite or not invertible");
      bind[i] = b;
    } else {
      bind[i] = p >= 0 ? Affine3(bind[static_cast<size_t>(p)] * poseLocal[i]) : poseGlobal[i];
    }
    joints[i].setLocal(p >= 0 ? Affine3(bind[static_cast<size_t>(p)].inverse() * bind[i]) : bind[i]);
    extent = std::max({extent, bind[i].translation().norm(), poseGlobal[i].translation().norm()});
  }
  // The file's pose, where it is away from the bind, is kept as a clip of one key. Within 1e-4 (of the
  // skeleton's extent for translations) it is the bind: 32-bit matrices inverted and composed along a
  // deep chain differ from the nodes' values by far less, a pose a rigger saved by far more.
  const double tol = 1e-4 * std::max(extent, 1e-9);
  Animation pose;
  pose.name = "pose";
  int away = 0;
  for (size_t i = 0; i < n; ++i) {
    const Affine3 rest = joints[i].local();
    const bool moved = (rest.linear() - poseLocal[i].linear()).cwiseAbs().maxCoeff() > 1e-4 ||
                       (rest.translation() - poseLocal[i].translation()).norm() > tol;
    away += moved ? 1 : 0;
    JointChannel c;
    c.joint = static_cast<int>(i);
    c.times = {0.0};
    Vec3 t, s;
    Quat r;
    decomposeTransform(poseLocal[i], t, r, s);
    c.translations = {t};
    c.rotations = {r};
    c.scales = {s};
    pose.jointChannels.push_back(std::move(c));
  }
  if (away == 0) return;
  for (size_t i = 0; i < n; ++i)
    if (!finite(poseLocal[i])) {  // a joint scaled to nothing in the pose: no key can say where its children are
      result.warnings.push_back("the file's pose was not kept: joint '" + joints[i].name +
                                "' is scaled to nothing in it; the bind is the rest pose");
      return;
    }
  result.scene.animations.push_back(std::move(pose));
  result.warnings.push_back(std::to_string(away) + " of " + std::to_string(n) +
                            " joints are posed away from their bind: the bind (the file's bind matrices) is the rest "
                            "pose, and the file's pose is kept as the one-key clip 'pose'");
}

}  // namespace mien::detail
