#pragma once
/// \file
/// The rig stage, from a head and its landmarks to the exported rig: `autoRig`, the clips
/// that show it (`rigClip`), and optionally bone poses fitted to the head's blend shapes, played by
/// a clip "shapes". The one pipeline of `mien-cli rig`, the batch's rig task and the Bones panel
/// (docs/rig.md; docs/architecture.md, "How to add a stage").

#include "core/base/progress.h"
#include "core/mesh/scene.h"
#include "core/rig/auto_rig.h"
#include "core/rig/rig_clips.h"

#include <string>
#include <vector>

namespace mien {

struct RigStageOptions {
  AutoRigOptions rig;
  /// The clips to make, in this order.
  std::vector<RigClip> clips = {RigClip::Chew, RigClip::Blink, RigClip::HeadTurn};
  /// A clip the rig cannot play (no jaw, no eyelid landmarks) is left out with a note; false
  /// makes it an error instead (a rigger who asked for exactly that clip).
  bool skipImpossibleClips = true;
  /// Fit bone poses to each blend shape of the head's first mesh (seed §4.3 in reverse: what the
  /// bones can reproduce of each shape), played in turn by the clip "shapes".
  bool fitShapes = false;
};

/// How well the bones reproduce one blend shape (lengths in the head's units).
struct ShapeFit {
  std::string name;
  double rms = 0.0;        ///< RMS distance of the fitted pose from the shape
  double motionRms = 0.0;  ///< RMS length of the shape's offsets (the error of not moving)
  double maxError = 0.0;
  [[nodiscard]] double relative() const { return motionRms > 0 ? rms / motionRms : 0.0; }
};

struct RigStageResult {
  AutoRigResult rig;  ///< its scene holds the clips; its notes say which clips were left out
  std::vector<ShapeFit> shapeFit;
  /// The stage's clips are `rig.scene.animations[firstClip..]` (the head's own come before them),
  /// with the clip "shapes" last when the shapes were fitted.
  std::size_t firstClip = 0;
  /// The clips made from the rig (chew, blink, head turn), without "shapes".
  [[nodiscard]] std::vector<const Animation*> rigClips() const;
};

/// The landmarks the rig places bones by (mien-face-25 names; a 68-point set is named by
/// `withFaceLandmarks` first).
[[nodiscard]] const std::vector<std::string>& rigLandmarkNames();
/// True when `landmarks` names at least one of `rigLandmarkNames()`.
[[nodiscard]] bool namesRigLandmarks(const std::vector<Landmark>& landmarks);

/// Rigs `head`: progress runs 0..0.85 over the rig and 0.85..1 over the shape fit.
/// \throws InvalidInput for a head `autoRig` refuses, a clip that cannot be made when
///         `skipImpossibleClips` is false, or `fitShapes` on a head with no blend shapes;
///         Cancelled when `progress` was cancelled
[[nodiscard]] RigStageResult runRigStage(const Scene& head, const std::vector<Landmark>& landmarks,
                                         const RigStageOptions& options, Progress* progress = nullptr);

/// The clip "shapes" of a rig: rest at every whole second, the bone pose fitted to shape i at
/// i + 0.5 s. Appends one `ShapeFit` per shape to `fits`.
/// \throws InvalidInput when the rig's first mesh has no blend shapes; Cancelled
[[nodiscard]] Animation shapeFitClip(const AutoRigResult& rig, std::vector<ShapeFit>& fits, Progress* progress = nullptr);

}  // namespace mien
