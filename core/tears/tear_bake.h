#pragma once
/// \file Tears on a head, baked for export: a dripping tear (core/tears/drip.h) emitted at a start vertex
/// (an eye's lower lid or corner) that falls away from the skin, and a shedding tear
/// (core/tears/shed.h) that runs down from it, each its own mesh (`tear_drop_L`, `tear_shed_L`) with one
/// morph target per frame and a morph-weight clip `tears` that plays them (as engines and DCC tools
/// play baked shapes). Sizes are relative to the head: the drop's α and β are in `dropScale` × the
/// skin's bounding-box diagonal, its fall (λ) as well; the drop's time t runs from `dropT0` by
/// `dropRate` a second. The shedding tear's covered drop is h = s + c·t over the clip.
///
/// The rest shape of each tear mesh is its first frame; the tears follow the skin's rest shape (a head
/// animated in the same clip would need its frames baked first).

#include "core/base/progress.h"
#include "core/tears/drip.h"
#include "core/tears/shed.h"

#include <string>
#include <vector>

namespace mien {

struct TearBakeOptions {
  int mesh = 0;     ///< the skin: which mesh of the scene
  int frames = 48;  ///< baked frames
  double fps = 24.0;
  bool drip = true, shed = true;
  std::string side = "L";  ///< names the meshes: tear_drop_<side>, tear_shed_<side>
  DripOptions dripShape = [] {
    DripOptions d;
    d.lambda = 6.0;  // a drop leaves the face quickly
    return d;
  }();  ///< α, β, λ in dropScale units; rings and segments
  double dropScale = 0.006;
  double dropT0 = 0.8, dropRate = 1.0;
  ShedOptions shedShape;
};

struct TearBakeResult {
  Scene scene;  ///< the input with the tear meshes and the clip added
  int dripVertices = 0, shedVertices = 0;
  double shedPathDrop = 0.0;                      ///< world
  double baseLift = 0.0;                          ///< the shedding tear's base above the skin (its least clearance), world
  double buildSeconds = 0.0, frameSeconds = 0.0;  ///< building the shedding tear; making one frame of both
  std::vector<std::string> notes;
};

/// \throws InvalidInput for a bad mesh index, start vertex, frame count or rate, or tear parameters
/// \throws Cancelled
[[nodiscard]] TearBakeResult bakeTears(const Scene& scene, int startVertex, const TearBakeOptions& options = {},
                                       Progress* progress = nullptr);

}  // namespace mien
