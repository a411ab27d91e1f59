#pragma once
/// \file
/// Automatic landmarks: a target head's landmarks placed without clicking, by finding its pose and
/// fitting the template to it, each with a confidence and the reasons it may need a look.
/// Seed: Lin 2011 §5.4 (the feature points the fit starts from), placed here by registration.
/// Method, choices and figures: docs/landmarks.md ("Automatic landmarks").
#include "core/base/progress.h"
#include "core/mesh/polygons.h"
#include "core/mesh/scene.h"
#include "core/transfer/head_pose.h"
#include "core/transfer/nonrigid_register.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mien {

struct AutoLandmarkOptions {
  std::uint64_t seed = 1;    ///< the surface samples' generator: the same seed, the same landmarks
  int targetSamples = 4000;  ///< samples of the target for its mirror plane and pose
  int templateSamples = 1500;
  SymmetryOptions symmetry;
  PoseOptions pose;
  /// The coarse template's edge length, in face sizes (the RMS distance of the template's landmarks
  /// from their centroid; 0.075 is 4.5 mm on ICT-FaceKit's head) ...
  double coarseCell = 0.075;
  /// ... and the stiffer second fit's, whose disagreement is one of the confidence signals.
  double stiffCell = 0.135;
  NonrigidOptions nonrigid;
  /// The length a unit normal counts as in the registration's search, in face sizes (1 cm on ICT).
  double normalWeight = 0.17;
  bool agreement = true;  ///< run the stiffer second fit (its signal is left out otherwise)
  /// A pose scoring under this (0-1: how well template and target cover each other) means the target
  /// is not a head, or not one the template can be laid on: the landmarks are refused.
  double minPoseScore = 0.3;
  /// A fit that moves the landmarks further than this on average (RMS, face sizes) found a surface
  /// without the template's features (a sphere, a box): refused. Heads of other identities and
  /// scanners move them 0.04-0.12.
  double maxLandmarkMotion = 0.2;
};

/// The template, prepared once for any number of targets.
struct AutoLandmarkTemplate {
  std::vector<Landmark> landmarks;  ///< with positions (vertex ids kept)
  std::vector<int> mirror;          ///< per landmark: its mirror partner's index, -1 when none is present
  double faceSize = 0.0;            ///< RMS distance of the landmarks from their centroid (template units)
  MatrixX3d surfaceV;               ///< the registration surface: the landmarks' parts, less what looks into the head
  MatrixX3i surfaceT;
  HeadCloud cloud;
  SymmetryPlane plane;
  struct Coarse {
    MatrixX3d V;
    MatrixX3i T;
    std::vector<SurfacePoint> landmarks;  ///< each landmark embedded in the coarse mesh
  };
  Coarse coarse, stiff;
  /// Per landmark, on the template itself: how far its place in the coarse mesh is from it, and how
  /// far the registration surface's open boundary is (a landmark on an opening's rim is near one on
  /// every head: only a boundary much nearer on the target is doubtful).
  std::vector<double> restSnap, restBoundary;
  AutoLandmarkOptions options;
  double seconds = 0.0;
};

/// \param templateLandmarks at least 4, by vertex or position, with mirror partners by name for the
///        mirror signal (68-point or `_L`/`_R` names)
/// \throws InvalidInput for too few landmarks, ids out of range or a template without a surface;
///         Cancelled
std::shared_ptr<const AutoLandmarkTemplate> prepareAutoLandmarks(const MatrixX3d& templateV, const PolygonList& templateF,
                                                                 const std::vector<Landmark>& templateLandmarks,
                                                                 const AutoLandmarkOptions& options = {},
                                                                 Progress* progress = nullptr);

/// Why a landmark may be wrong: the signals, in face sizes unless said, and their verdict.
struct LandmarkConfidence {
  double confidence = 1.0;  ///< 0-1; under 0.5 the landmark is flagged
  bool flagged = false;
  std::vector<std::string> reasons;  ///< a sentence per signal past its limit
  double residual = 0.0;             ///< median distance of the fitted surface around it to the target
  double stretch = 0.0;              ///< 90th percentile of |log edge-length ratio| around it (dimensionless)
  double agreement = 0.0;            ///< distance to where the stiffer fit puts it (0 when not run)
  double mirror = 0.0;               ///< distance of its mirror partner's reflection to it (0 without a partner)
  double snap = 0.0;                 ///< how much further the fitted point moved to reach the target than on the template itself
  double boundary = 0.0;             ///< distance to the target's open boundary (infinity when closed)
  double templateBoundary = 0.0;     ///< the same on the template (infinity when closed)
};

/// What the placed landmarks say of the target's mouth. The template is fitted as it is, so a target
/// whose mouth is open gets the lips, chin and jaw line of a closed mouth laid on it: those landmarks
/// are flagged and the result warns. Posed closed lips (a pucker, a smile) are not told apart.
struct MouthCheck {
  /// The inner lips' mean gap in mouth widths (inner corner to corner), on the target and on the
  /// template; -1 when the landmarks have no 68-point inner lips (60-67).
  double gap = -1.0, templateGap = -1.0;
  bool open = false;  ///< the gap is wider than the template's by more than kMouthOpenGap
};
/// An open mouth: the inner lips further apart than the template's by this share of the mouth's width
/// (closed neutral heads of other identities and topologies differ by at most 0.02; a jaw 40 % open
/// by 0.2). Method and figures: docs/landmarks.md ("An open mouth").
inline constexpr double kMouthOpenGap = 0.1;

/// The mouth check of `placed` (names as `templateLandmarks`) against the template.
[[nodiscard]] MouthCheck checkMouth(const std::vector<Landmark>& templateLandmarks, const std::vector<Landmark>& placed);

struct AutoLandmarkTimes {
  double samples = 0, symmetry = 0, pose = 0, nonrigid = 0, confidence = 0, total = 0;  ///< seconds
};

struct AutoLandmarkResult {
  std::vector<Landmark> landmarks;             ///< the template's names, by position on the target (vertex -1)
  std::vector<LandmarkConfidence> confidence;  ///< per landmark
  Similarity pose;                             ///< template -> target
  double poseScore = 0.0;                      ///< 0-1
  double secondPoseScore = 0.0;                ///< the best distinct other pose's (0: none)
  /// RMS distance the non-rigid fit moved the landmarks from where the pose put them, in face sizes
  double landmarkMotion = 0.0;
  Plane symmetry;                     ///< the target's mirror plane (target units)
  MouthCheck mouth;                   ///< an open mouth, flagged and warned about
  std::vector<std::string> warnings;  ///< about the whole head
  AutoLandmarkTimes times;
  [[nodiscard]] int flaggedCount() const;
  /// Each landmark's confidence, in order (LandmarkSet::confidence).
  [[nodiscard]] std::vector<double> confidences() const;
};

/// Landmarks of `targetV`, `targetF` placed from the prepared template.
/// \throws InvalidInput for an empty, degenerate or non-finite target, and for a target the template
///         cannot be laid on (the best pose's score under options.minPoseScore: a plate, a hand);
///         SolverFailure; Cancelled
AutoLandmarkResult autoLandmarks(const AutoLandmarkTemplate& prepared, const MatrixX3d& targetV, const PolygonList& targetF,
                                 Progress* progress = nullptr);

}  // namespace mien
