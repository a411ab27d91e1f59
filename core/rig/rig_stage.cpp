#include "core/rig/rig_stage.h"

#include "core/base/errors.h"
#include "core/rig/fit_bones.h"

#include <algorithm>

namespace mien {

const std::vector<std::string>& rigLandmarkNames() {
  static const std::vector<std::string> names = {
      "eye_inner_L",    "eye_inner_R",    "eye_outer_L",    "eye_outer_R", "eyelid_upper_L", "eyelid_upper_R", "eyelid_lower_L",
      "eyelid_lower_R", "mouth_corner_L", "mouth_corner_R", "lip_upper",   "lip_lower",      "nose_tip",       "chin"};
  return names;
}

bool namesRigLandmarks(const std::vector<Landmark>& landmarks) {
  const auto& used = rigLandmarkNames();
  return std::any_of(landmarks.begin(), landmarks.end(),
                     [&](const Landmark& l) { return std::find(used.begin(), used.end(), l.name) != used.end(); });
}

Animation shapeFitClip(const AutoRigResult& rig, std::vector<ShapeFit>& fits, Progress* progress) {
  const MeshPart& skin = rig.scene.meshes.front();
  if (skin.morphTargets.empty()) throw InvalidInput("the head's first mesh has no blend shapes to fit bones to");
  const auto& joints = rig.scene.skeleton.joints;
  std::vector<JointChannel> channels(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) channels[j].joint = static_cast<int>(j);
  auto key = [&](double t, const std::vector<Affine3>& local) {
    for (size_t j = 0; j < joints.size(); ++j) {
      Vec3 tr, sc;
      Quat q;
      decomposeTransform(local[j], tr, q, sc);
      channels[j].times.push_back(t);
      channels[j].translations.push_back(tr);
      channels[j].rotations.push_back(q);
    }
  };
  std::vector<Affine3> bind;
  bind.reserve(joints.size());
  for (const Joint& j : joints) bind.push_back(j.local());
  double t = 0.0;
  key(t, bind);
  const size_t shapes = skin.morphTargets.size();
  for (size_t s = 0; s < shapes; ++s) {
    checkpoint(progress, static_cast<double>(s) / static_cast<double>(shapes), "fitting bones to shapes");
    const MorphTarget& shape = skin.morphTargets[s];
    const BoneFitResult f = fitBonesToShape(skin, rig.scene.skeleton, shape.deltas);
    fits.push_back({shape.name, f.rms, f.motionRms, f.maxError});
    key(t + 0.5, f.local);
    t += 1.0;
    key(t, bind);
  }
  Animation clip;
  clip.name = "shapes";
  for (JointChannel& c : channels) clip.jointChannels.push_back(std::move(c));
  return clip;
}

std::vector<const Animation*> RigStageResult::rigClips() const {
  const auto& all = rig.scene.animations;
  const std::size_t end = all.size() - (shapeFit.empty() ? 0 : 1);
  std::vector<const Animation*> out;
  for (std::size_t i = firstClip; i < end; ++i) out.push_back(&all[i]);
  return out;
}

RigStageResult runRigStage(const Scene& head, const std::vector<Landmark>& landmarks, const RigStageOptions& options,
                           Progress* progress) {
  RigStageResult out;
  SubProgress rigProgress(progress, 0.0, 0.8);
  out.rig = autoRig(head, landmarks, options.rig, rigProgress.get());
  out.firstClip = out.rig.scene.animations.size();
  for (RigClip c : options.clips) {
    try {
      out.rig.scene.animations.push_back(rigClip(out.rig, landmarks, c));
    } catch (const InvalidInput& e) {
      if (!options.skipImpossibleClips) throw;
      out.rig.notes.push_back(std::string("clip left out: ") + e.what());
    }
  }
  if (options.fitShapes) {
    SubProgress fitProgress(progress, 0.8, 0.85);
    Animation clip = shapeFitClip(out.rig, out.shapeFit, fitProgress.get());
    out.rig.scene.animations.push_back(std::move(clip));
  }
  checkpoint(progress, 0.85, "rigged");
  return out;
}

}  // namespace mien
