#pragma once
/// \file
/// A region's pattern layer and its animation (damping, motion sweep, valid vertices), and the bake of
/// the regions' patterns into morph targets with a clip.
/// Seed: Lin 2011 §2.3.1 (pattern layer, damping, motion) and §2.3.2 (valid vertices).
/// Method, choices and figures: docs/detail.md ("The method, step by step", steps 3-7).

#include "core/base/progress.h"
#include "core/detail/pattern.h"
#include "core/detail/region.h"
#include "core/detail/subdivide_region.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace mien {

struct PatternLayer {
  bool autoCentre = true;               ///< centre at the region's centroid
  Vec3 centre = Vec3::Zero();           ///< world, when not autoCentre
  Vec3 up = Vec3::UnitY();              ///< the layer's y axis is up projected on the tangent plane
  double rotation = 0.0;                ///< degrees about the normal (counter-clockwise seen from outside)
  double offsetX = 0.0, offsetY = 0.0;  ///< moves the layer, in layer units
  double sizeX = 0.0, sizeY = 0.0;      ///< world half-extents of the unit square; 0: fitted to the region
  double scale = 1.0;                   ///< scales the layer (its size) about its centre; > 0
};

enum class MotionKind { None, Linear, Radial };

struct PatternMotion {
  MotionKind kind = MotionKind::None;
  double direction = 90.0;              ///< Linear: sweep direction in the layer, degrees from +x (90: upward)
  double originX = 0.0, originY = 0.0;  ///< Radial: the start point, layer units
  double spread = 0.3;                  ///< how much of the sweep a vertex takes to fade in, > 0
};

struct DetailPattern {
  PatternKind kind = PatternKind::ForeheadWrinkles;
  PatternParams params = defaultParams(PatternKind::ForeheadWrinkles);
  std::string formula;        ///< for PatternKind::Formula
  double amplitude = 0.003;   ///< peak offset as a fraction of the mesh's bounding-box diagonal; < 0 sinks
  double t0 = 0.0, t1 = 1.0;  ///< the pattern's time t over the clip
  PatternMotion motion;
  bool enabled = true;
};

struct DetailOptions {
  double dampingWidth = 0.35;   ///< fraction of the largest border distance over which patterns fade in
  double validPercent = 100.0;  ///< 0 < p <= 100
  int repeats = 1;              ///< r of the systematic sampling (>= 1)
  double period = 0.1;          ///< seconds per animation period (valid vertices re-chosen each)
  std::uint64_t seed = 1;
};

struct DetailRegion {
  VertexRegion region;
  PatternLayer layer;
  std::vector<DetailPattern> patterns;
  DetailOptions options;
};

/// The seed's systematic sampling (§2.3.2; docs/detail.md, step 7): round(`count` × `percent` / 100) of
/// `count` list positions (within `repeats`), the same choice for the same (`seed`, `period`).
/// \returns sorted list positions \throws InvalidInput for `count` < 1, `percent` outside (0, 100],
/// `repeats` < 1
[[nodiscard]] std::vector<int> validVertices(int count, double percent, int repeats, std::uint64_t seed, std::int64_t period);

/// Where a region's layer lies: the layer's centre (before its offset), the unit axes of its x and y
/// in the region's tangent plane (after its rotation), the region's mean normal, and the world
/// half-extents of the layer's unit square (after its scale). The pattern's origin (x = y = 0) is at
/// centre + sizeX·offsetX·ex + sizeY·offsetY·ey.
struct LayerFrame {
  Vec3 centre = Vec3::Zero(), ex = Vec3::UnitX(), ey = Vec3::UnitY(), normal = Vec3::UnitZ();
  double sizeX = 1.0, sizeY = 1.0;
};

/// Points of a layer between its vertices (texels of a map): each point's layer coordinates, damping
/// and, per pattern, its delay along the pattern's sweep (interpolated from the region's vertices).
struct LayerSamples {
  std::vector<double> x, y, damping;
  std::vector<std::vector<double>> delay;  ///< per pattern, per point
};

/// Evaluates one region's layer; keeps what does not change over time (coordinates, normals, damping,
/// delays, compiled patterns).
class DetailEvaluator {
 public:
  /// \throws InvalidInput for a bad region or options, a pattern that does not compile
  DetailEvaluator(const MeshPart& mesh, const DetailRegion& spec);
  [[nodiscard]] const VertexRegion& region() const { return m_region; }
  /// Layer coordinates of the region's vertices (region order).
  [[nodiscard]] const std::vector<double>& x() const { return m_x; }
  [[nodiscard]] const std::vector<double>& y() const { return m_y; }
  [[nodiscard]] const std::vector<double>& damping() const { return m_damping; }
  [[nodiscard]] const LayerFrame& frame() const { return m_frame; }
  /// Pattern k's delay along its sweep, per region vertex (0 for a pattern without motion).
  [[nodiscard]] const std::vector<double>& delay(int pattern) const { return m_delay[static_cast<size_t>(pattern)]; }
  [[nodiscard]] int patternCount() const { return static_cast<int>(m_patterns.size()); }
  /// The offsets along the normal at arbitrary points (every point valid), as offsets() gives them at
  /// the vertices. \throws InvalidInput when the samples' arrays differ in length or miss a pattern's delays
  [[nodiscard]] std::vector<double> sampleOffsets(const LayerSamples& points, double seconds, double duration,
                                                  double intensity) const;
  /// The offset along the normal of every region vertex (region order) at clip time `seconds` of a clip
  /// `duration` long, the intensity (0..1) over time given by `intensity`. With fewer than 100 % valid
  /// vertices, those of this period are computed now and every other keeps the offset it had at the end
  /// of the last period it was valid in (the seed's null vertices are not computed), or its rest.
  /// \param recomputed if given, receives how many vertices were computed for this period
  [[nodiscard]] std::vector<double> offsets(double seconds, double duration, const std::function<double(double)>& intensity,
                                            int* recomputed = nullptr) const;
  /// The same at a constant intensity.
  [[nodiscard]] std::vector<double> offsets(double seconds, double duration, double intensity) const;
  /// The mesh's positions with offsets (from offsets()) applied (\#V by 3; vertices outside the region unchanged).
  [[nodiscard]] MatrixX3d displaced(const MatrixX3d& rest, const std::vector<double>& offsets) const;
  [[nodiscard]] MatrixX3d displaced(const MatrixX3d& rest, double seconds, double duration, double intensity) const;

 private:
  static constexpr std::int64_t kLookbackPeriods = 64;  // a vertex null for longer rests
  void patternsAt(const std::vector<int>& members, double seconds, double duration, double intensity,
                  std::vector<double>& out) const;
  // The patterns summed and damped at m points given by their arrays (delays: one array per pattern).
  void combine(const double* x, const double* y, const double* damping, const std::vector<const double*>& delays, size_t m,
               double seconds, double duration, double intensity, double* out) const;
  VertexRegion m_region;
  DetailOptions m_options;
  std::vector<DetailPattern> m_patterns;
  std::vector<PatternFunction> m_functions;
  std::vector<std::vector<double>> m_delay;  // per pattern, per region vertex
  std::vector<double> m_x, m_y, m_damping;
  MatrixX3d m_normals;  // per region vertex
  LayerFrame m_frame;
  double m_scale = 1.0;  // bbox diagonal
};

/// A sample head's intensity over a clip: 0 → 1 over the first 40 %, held, and back to 0 over the last
/// 40 % (the pattern appears and is erased).
[[nodiscard]] double rampIntensity(double seconds, double duration);

/// A mesh ready to animate: its regions subdivided (`levels`, 0 for none) and an evaluator per region
/// on the result (the live preview and the bake share it).
struct PreparedDetail {
  MeshPart mesh;
  std::vector<DetailEvaluator> evaluators;
  int addedVertices = 0;
  // What the subdivision was made of, so a later preparation can reuse it.
  std::shared_ptr<const RegionSubdivision> subdivision;
  std::vector<int> subdividedVertices;  ///< the union of the regions, sorted
  int levels = 0;
};
/// \param reuse a previous preparation of the same mesh: its subdivision is reused when the regions
///        cover the same vertices at the same levels (only the patterns or options changed), which is
///        what the panel's live edits do
/// \throws InvalidInput for no regions, bad regions or options, levels outside 0..4
[[nodiscard]] PreparedDetail prepareDetail(const MeshPart& mesh, const std::vector<DetailRegion>& regions, int levels,
                                           Progress* progress = nullptr, const PreparedDetail* reuse = nullptr);

struct DetailBakeOptions {
  int mesh = 0;     ///< which mesh of the scene
  int levels = 2;   ///< local subdivision of the regions before the patterns (0: none)
  int frames = 24;  ///< baked frames, one morph target each
  double fps = 24.0;
  /// What drives the intensity over the clip: a morph target of the mesh (its weight in the scene's
  /// first clip that keys it), "joint:NAME" (that joint's turn from its bind pose as a share of its
  /// largest turn in the first clip that turns it, like an engine's wrinkle map on a jaw), or empty
  /// (rampIntensity).
  std::string driver;
};

/// The intensity over a clip `duration` long for a driver (DetailBakeOptions::driver; empty:
/// rampIntensity). \throws InvalidInput for an unknown blend shape or joint, or one no clip animates
[[nodiscard]] std::function<double(double)> detailIntensity(const Scene& scene, int mesh, const std::string& driver,
                                                            double duration);

struct DetailBakeResult {
  Scene scene;                        ///< with the mesh subdivided, morph targets detail_000.. and a clip "detail"
  std::vector<VertexRegion> regions;  ///< the regions on the subdivided mesh
  int addedVertices = 0;
  std::vector<int> validPerFrame;  ///< how many region vertices moved in each frame
  double peakOffset = 0.0;         ///< the largest offset baked, mesh units
  std::vector<std::string> notes;
};

/// Bakes the regions' patterns of one mesh into morph targets with a morph-weight animation: frame f
/// at f / fps seconds is morph target detail_f at weight 1, the others 0 (linear keys, so frames blend).
/// The mesh's own morph targets, weights and clips are kept (through the subdivision's parents).
/// \throws InvalidInput for a bad mesh index, frames < 1, fps <= 0, an unknown driver, bad regions
[[nodiscard]] DetailBakeResult bakeDetail(const Scene& scene, const std::vector<DetailRegion>& regions,
                                          const DetailBakeOptions& options = {}, Progress* progress = nullptr);

}  // namespace mien
