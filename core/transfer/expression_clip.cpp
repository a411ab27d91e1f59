#include "core/transfer/expression_clip.h"

#include "core/base/errors.h"

#include <cmath>
#include <numeric>

namespace mien {

Animation expressionClip(const Scene& scene, int mesh, const std::vector<int>& morphs, const ClipOptions& options) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size()))
    throw InvalidInput("expression clip: mesh " + std::to_string(mesh) + " is not in the scene");
  const int count = static_cast<int>(scene.meshes[static_cast<size_t>(mesh)].morphTargets.size());
  if (count == 0) throw InvalidInput("expression clip: the mesh has no morph targets");
  if (!(options.rise > 0.0) || !(options.hold >= 0.0) || !std::isfinite(options.rise) || !std::isfinite(options.hold))
    throw InvalidInput("expression clip: the rise must be > 0 seconds and the hold >= 0");
  std::vector<int> order = morphs;
  if (order.empty()) {
    order.resize(static_cast<size_t>(count));
    std::iota(order.begin(), order.end(), 0);
  }
  for (int m : order)
    if (m < 0 || m >= count) throw InvalidInput("expression clip: morph target " + std::to_string(m) + " is out of range");
  // Keys: neutral at 0, then per expression its peak, the end of its hold (when held) and neutral again,
  // which is also where the next one starts.
  MorphChannel c;
  c.mesh = mesh;
  std::vector<std::pair<double, int>> keys{{0.0, -1}};  // (time, morph at weight 1 or -1 for neutral)
  double t = 0.0;
  for (int m : order) {
    keys.emplace_back(t + options.rise, m);
    if (options.hold > 0.0) keys.emplace_back(t + options.rise + options.hold, m);
    t += 2.0 * options.rise + options.hold;
    keys.emplace_back(t, -1);
  }
  c.weights = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(keys.size()), count);
  for (size_t k = 0; k < keys.size(); ++k) {
    c.times.push_back(keys[k].first);
    if (keys[k].second >= 0) c.weights(static_cast<Eigen::Index>(k), keys[k].second) = 1.0;
  }
  Animation clip;
  clip.name = options.name;
  clip.morphChannels.push_back(std::move(c));
  return clip;
}

void setAnimation(Scene& scene, Animation clip) {
  for (Animation& a : scene.animations)
    if (a.name == clip.name) {
      a = std::move(clip);
      return;
    }
  scene.animations.push_back(std::move(clip));
}

}  // namespace mien
