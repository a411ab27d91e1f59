#pragma once
/// \file
/// Driving blend shapes with a captured performance: per-frame weights of named channels mapped by name
/// onto a mesh's morph targets, optionally smoothed and scaled, as a morph-weight clip.
/// Seed: Lin 2011 ch. 6 (future work: driving the transferred faces with motion-capture data).
/// Method, choices and figures: docs/expressions.md ("Driving the shapes with a captured performance").

#include "core/mesh/scene.h"

#include <map>
#include <string>
#include <vector>

namespace mien {

/// A captured take: weights of named channels per frame.
struct Performance {
  std::vector<std::string> channels;  ///< channel names, as in the file
  std::vector<double> times;          ///< seconds, increasing, one per frame
  Eigen::MatrixXd weights;            ///< \#frames by \#channels
  [[nodiscard]] int frames() const { return static_cast<int>(times.size()); }
  [[nodiscard]] double duration() const { return times.empty() ? 0.0 : times.back() - times.front(); }
};

struct DriveOptions {
  int mesh = -1;                        ///< the mesh to drive; -1: every mesh with morph targets
  double smooth = 0.0;                  ///< Gaussian smoothing of every channel, sigma in seconds (0: none)
  double fps = 0.0;                     ///< resample the keys at this rate; 0: one key per captured frame
  std::map<std::string, double> gains;  ///< per channel (or shape) name, matched as names are; default 1
  std::string clipName = "performance";
};

/// What the mapping did, for the rigger to check.
struct DriveReport {
  struct Match {
    std::string channel;
    std::vector<std::string> shapes;  ///< the shapes it drives (two for a split pair)
  };
  std::vector<Match> matched;
  std::vector<std::string> unmatchedChannels;     ///< drive nothing
  std::map<std::string, std::string> nearMisses;  ///< unmatched channel -> the shape name it nearly spells
  std::vector<std::string> undrivenShapes;        ///< shapes no channel drives (they stay at 0)
  std::vector<std::string> combinationShapes;     ///< set from their drivers
  std::vector<std::string> unusedGains;           ///< gains naming no channel or shape
  int frames = 0;                                 ///< keys written
  double duration = 0.0;                          ///< seconds
  double startTime = 0.0;                         ///< the take's first time, moved to 0 in the clip
};

struct DriveResult {
  Animation clip;  ///< morph-weight channels, starting at t = 0
  DriveReport report;
};

/// Maps a take onto the scene's shapes.
/// \throws InvalidInput for a take without frames or channels, weights of the wrong size or not finite,
///         times not increasing, a mesh out of range or without morph targets, no channel matching any
///         shape, bad smoothing/fps/gain values
[[nodiscard]] DriveResult drivePerformance(const Scene& scene, const Performance& take, const DriveOptions& options = {});

/// Apple ARKit's 52 blend shapes, in the spelling of glTF captures and ICT-FaceKit (`eyeBlink_L`), in
/// ARKit's order (eyes, jaw, mouth, brows, cheeks, nose, tongue).
[[nodiscard]] const std::vector<std::string>& arkitShapeNames();

/// The normalised form names are compared in: no namespace prefix, `_`, `-` or spaces, lower case,
/// the side (`_L`/`_R`/`Left`/`Right`) kept apart as `_l` or `_r` (docs/expressions.md).
[[nodiscard]] std::string normalisedShapeName(const std::string& name);

}  // namespace mien
