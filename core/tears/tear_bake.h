#pragma once
/// \file
/// Tears on a head: each tear a `TearSpec` (a dripping or a shedding tear from a skin vertex), animated
/// by a `TearAnimator` and baked by `bakeTears` into a mesh per tear with one morph target per frame.
/// Seed: Lin 2011 §3.3 (tears).
/// Method, choices and figures: docs/tears.md ("The method", "From the command line").

#include "core/base/progress.h"
#include "core/tears/drip.h"
#include "core/tears/shed.h"

#include <memory>
#include <string>
#include <vector>

namespace mien {

enum class TearKind { Drip, Shed };
enum class DropMotion { Joint, Baked };

/// One tear on the skin.
struct TearSpec {
  TearKind kind = TearKind::Shed;
  std::string name;          ///< the mesh's name; empty: tear_drop_<side> or tear_shed_<side>
  std::string side = "L";    ///< which eye (names the mesh)
  int start = -1;            ///< the skin vertex it starts at
  std::vector<int> painted;  ///< a shedding tear's painted path region (skin vertices); empty: traced down from `start`
  DripOptions dripShape = [] {
    DripOptions d;
    d.lambda = 30.0;  // quick: 0.18 of the head's diagonal a second
    return d;
  }();  ///< α, β, λ in dropScale units; rings and segments
  double dropScale = 0.006;
  double dropT0 = 0.8, dropRate = 1.0;
  ShedOptions shedShape;  ///< its `up` is the head's up axis for either kind
  /// The mesh's name as baked.
  [[nodiscard]] std::string meshName() const;
};

/// The water material the tears carry (transmission 1, ior 1.333, a glossy clear base).
[[nodiscard]] Material tearWater();

/// A tear ready to animate: a shedding tear built once (steps 1–4), or a drop placed on the skin.
class TearAnimator {
 public:
  /// \throws InvalidInput for a bad start vertex, painted region or parameters (the tear's own checks)
  TearAnimator(const MeshPart& skin, const TearSpec& spec);
  /// The tear at `seconds` on the skin as `skinPositions` place it (the rest shape or a deformed one;
  /// \#V of the skin by 3), named and with the water material. With `withTravel` false a drop is left
  /// where it was emitted (its travel is node motion: dropPlace()).
  [[nodiscard]] MeshPart at(double seconds, const MatrixX3d& skinPositions, bool withTravel = true) const;
  /// How far a drop has travelled at `seconds` (world; the printed λ·t); 0 for a shedding tear.
  [[nodiscard]] double travel(double seconds) const;
  /// Where a drop hangs from at `seconds` (world) on the skin as `skinPositions` place it: its travel
  /// below the start, and out in front of the skin below it; for a shedding tear its start.
  [[nodiscard]] Vec3 dropPlace(double seconds, const MatrixX3d& skinPositions) const;
  /// dropPlace() at the first frame.
  [[nodiscard]] Vec3 origin(const MatrixX3d& skinPositions) const;

  [[nodiscard]] const TearSpec& spec() const { return m_spec; }
  /// Takes the timing of `spec` (a shedding tear's s and c, a drop's rate) without building
  /// anew: what changes only how the tear plays.
  void setTiming(const TearSpec& spec);
  /// `spec` with its timing zeroed: two specs that differ only in timing give the same key.
  [[nodiscard]] static TearSpec withoutTiming(TearSpec spec);
  /// The shedding tear as built (null for a drop).
  [[nodiscard]] const ShedTear* shed() const { return m_shed.get(); }
  /// Seconds taken to build it.
  [[nodiscard]] double buildSeconds() const { return m_buildSeconds; }

 private:
  TearSpec m_spec;
  std::shared_ptr<const ShedTear> m_shed;
  Eigen::Matrix3d m_frame = Eigen::Matrix3d::Identity();  // a drop's axes: across, depth, down
  Vec3 m_out = Vec3::UnitZ();                             // a drop's way out from the skin (level)
  std::vector<std::pair<double, double>> m_envelope;      // depth below the start → most the skin stands out down to it
  double m_scale = 1.0, m_lift = 0.0, m_topZ = 0.0;
  double m_buildSeconds = 0.0;
};

struct TearBakeSettings {
  int mesh = 0;     ///< the skin: which mesh of the scene
  int frames = 48;  ///< baked frames (with `follow`: 0 takes the clip's length at `fps`)
  double fps = 24.0;
  DropMotion dropMotion = DropMotion::Joint;
  std::string follow;  ///< a clip of the scene that moves the skin: the tears follow it and join it
};

struct TearBakeResult {
  Scene scene;                                    ///< the input with the tear meshes (and drop joints) and their channels added
  int dripVertices = 0, shedVertices = 0;         ///< summed over the tears of each kind
  double shedPathDrop = 0.0;                      ///< the longest shedding tear's path drop, world
  double baseLift = 0.0;                          ///< the shedding tears' base above the skin (their least clearance), world
  double buildSeconds = 0.0, frameSeconds = 0.0;  ///< building the tears; making one frame of all of them
  int frames = 0;
  std::vector<std::string> notes;
};

/// Bakes `tears` on the skin. \throws InvalidInput for no tears, a bad mesh index, frame count, rate,
/// follow clip (absent, or not moving the skin), two tears of one name, or a tear's own bad input
/// \throws Cancelled
[[nodiscard]] TearBakeResult bakeTears(const Scene& scene, const std::vector<TearSpec>& tears,
                                       const TearBakeSettings& settings = {}, Progress* progress = nullptr);

/// The common case: a dripping and/or a shedding tear from one start vertex.
struct TearBakeOptions {
  TearBakeSettings settings;
  bool drip = true, shed = true;
  std::string side = "L";
  TearSpec dripTear = [] {
    TearSpec t;
    t.kind = TearKind::Drip;
    return t;
  }();  ///< its shape and timing (start and side are set from the call)
  TearSpec shedTear;
};
/// The shedding and/or dripping tear of `options` from `startVertex` (the shedding tear first).
/// \throws InvalidInput when neither is asked for
[[nodiscard]] std::vector<TearSpec> tearsAt(int startVertex, const TearBakeOptions& options);
[[nodiscard]] TearBakeResult bakeTears(const Scene& scene, int startVertex, const TearBakeOptions& options = {},
                                       Progress* progress = nullptr);

}  // namespace mien
