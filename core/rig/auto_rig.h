#pragma once
/// \file
/// One-click rig of a static head: frame, head and neck bones, k-means facial bones, eye and jaw
/// bones, skin weights on every piece.
/// Seed: Lin 2011 §4.3 (automatic bones; §4.3.1 head and neck, §4.3.2 facial bones).
/// Method, choices and figures: docs/rig.md ("The method, step by step").

#include "core/base/progress.h"
#include "core/mesh/scene.h"
#include "core/mesh/transform_scene.h"
#include "core/rig/clustering.h"
#include "core/rig/skin_weights.h"

#include <limits>
#include <string>
#include <vector>

namespace mien {

enum class WeightMode { Rigid, Smooth };

struct AutoRigOptions {
  int bones = 32;             ///< facial bones (k-means groups)
  int headGroups = 3;         ///< depth groups of the head (seed: 3); the front one is the facial mask, the back one the back
  double eyeDensity = 2.0;    ///< weight of the eye regions in k-means (1: no preference)
  double mouthDensity = 2.0;  ///< weight of the mouth region
  WeightMode weights = WeightMode::Smooth;
  UpAxis up = UpAxis::Y;           ///< when the landmarks do not give the frame
  bool frameFromLandmarks = true;  ///< detect up and front from eye, mouth and nose landmarks
  KMeansOptions kmeans;            ///< restarts, seed (weights are set from the densities)
  HeatOptions heat;
};

/// A piece that is not skin, and how it was bound.
struct BoundPart {
  int mesh = 0;
  int vertices = 0;
  std::string binding;  ///< "eye_L", "eye_R", "skin" (copies the nearest skin vertex), "jaw", "head"
};

struct AutoRigResult {
  Scene scene;  ///< the input with the skeleton and skin weights on every mesh
  Vec3 up = Vec3::UnitY(), front = Vec3::UnitZ();
  bool frameFromLandmarks = false;
  Dendrogram depthGroups;        ///< the skin along its depth (cut at `headGroups`)
  Dendrogram middleGroups;       ///< the middle group along the height (cut at 2)
  std::vector<int> depthGroup;   ///< per skin-mesh vertex: 0 facial mask, 1 middle, 2 back, -1 not skin
  std::vector<int> facialGroup;  ///< per skin-mesh vertex: its k-means group, -1 outside the mask
  Vec3 upperMiddleMean = Vec3::Zero(), lowerMiddleMean = Vec3::Zero(), neckDirection = Vec3::UnitY();
  KMeansResult facial;  ///< the facial bones' grouping
  int headJoint = -1, neckJoint = -1, jawJoint = -1, eyeJoints[2] = {-1, -1};
  std::vector<int> facialJoints;                                ///< joint of each k-means group (the last joints of the skeleton)
  Eigen::MatrixXd facialPoints;                                 ///< the facial mask's vertices (rows), as k-means saw them
  std::vector<double> facialDensity;                            ///< their k-means weights (the region densities)
  std::vector<double> facialStartDensity;                       ///< their k-means start density (kmeansStartDensity)
  int facialStartNeighbours = 0;                                ///< the neighbours that density was measured over
  Vec3 heightOrigin = Vec3::Zero();                             ///< heights are (p - heightOrigin)·up
  double jawHeight = -std::numeric_limits<double>::infinity();  ///< facial bones below it hang on the jaw
  std::vector<BoundPart> parts;                                 ///< every piece that is not the skin
  std::vector<std::string> notes;                               ///< what could not be placed, and why
  /// The landmarks the rig was placed by (name, position on the skin), which name the facial joints.
  std::vector<std::pair<std::string, Vec3>> landmarkPoints;
  double seconds = 0.0;
};

/// The joints Auto-Rig adds to the face: every joint but root, neck, head, head_end, jaw, jaw_end,
/// eye_L and eye_R.
[[nodiscard]] int facialJointCount(const Skeleton& skeleton);

/// \param scene the head; the first mesh is the skin \param landmarks on the first mesh (may be empty)
/// \throws InvalidInput for a scene without faces, a bone count below 1 or above the mask's vertices,
///         densities <= 0; SolverFailure; Cancelled
[[nodiscard]] AutoRigResult autoRig(const Scene& scene, const std::vector<Landmark>& landmarks,
                                    const AutoRigOptions& options = {}, Progress* progress = nullptr);

/// The density slider's live step: the rig's skeleton with its facial bones placed anew for `bones`
/// groups of the same facial mask and densities (k-means, `kmeans` options; weights are the rig's),
/// parented as autoRig parents them. The meshes' weights still name the old joints: a preview only,
/// for the bone overlay while the slider moves; autoRig makes the rig.
/// \throws InvalidInput for a rig without a facial mask or a count outside 1..mask vertices; Cancelled
[[nodiscard]] Skeleton placeFacialBones(const AutoRigResult& rig, int bones, KMeansOptions kmeans = {},
                                        Progress* progress = nullptr);

}  // namespace mien
