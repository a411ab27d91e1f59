#pragma once
/// \file
/// One-click rig of a static head (Lin 2011 §4.3), with what the seed leaves to the rigger.
///
/// Frame: width x, height y (up), depth z (front). Up and front come from the landmarks when the eyes
/// and the mouth are marked (up: mouth -> eyes; front: head centre -> nose tip, made orthogonal), else
/// from the scene's up axis (+Y up looks along +Z; +Z up looks along -Y, as Blender's files do).
///
/// Head and neck (§4.3.1, Fig. 4.2-4.3): the skin's vertices are grouped along the depth axis by
/// average linkage into three groups: facial mask (front), middle, back (or into `headGroups` groups,
/// read off the dendrogram: the front one is the mask, the back one the back, those between the
/// middle). The middle group is grouped
/// again, along the height axis, into two. The head bone runs from where the two meet up through the
/// mean of the upper middle group to the top of the head; the neck bone runs through the mean of the
/// lower middle group along the neck's direction (its principal axis, turned up; `up` when the part is
/// not elongated, as on a head without a neck), from the bottom of that group to where the head bone
/// starts, so the two connect.
/// The seed's facial mask "excludes the neck vertices": here the front group above the chin (the
/// `chin` landmark, else the lower middle group's mean).
///
/// Facial bones (§4.3.2, Fig. 4.6-4.8): k-means on the facial mask with `bones` groups, bones at the
/// centroids. Density: the eye and mouth regions (from the landmarks: within 0.35 of the eye distance
/// of an eye's centre, or within 0.3 of it of the segment between the mouth corners) weigh `eyeDensity` / `mouthDensity`
/// times as much, so they get more, smaller groups. Facial bones are children of the head bone, or of
/// the jaw when they lie below the mouth, so turning the head turns the face (Fig. 4.8) and opening the
/// jaw carries the chin.
///
/// Eyes and jaw (beyond the seed's text): a bone at the centre of each eyeball (separate parts near
/// each eye's landmarks that a least-squares sphere fits within 5 % of its radius and that are balls,
/// at least 1.2 radii wide every way, unlike lashes: eyeball and cornea; the bone at the centre of the
/// largest); the jaw pivot between the ear and the jaw angle (70 % from the
/// jaw angles toward the earlobes, on the midline), the jaw bone from there to the chin. Without the
/// landmarks, there are no eye or jaw bones, and the result says so.
///
/// Weights: the skin (the largest connected piece of the first mesh) gets rigid weights (each facial
/// mask vertex to its group's bone, every other vertex to the nearest of neck, head and jaw) or smooth
/// bone-heat weights over the neck, head, jaw and facial bones (skin_weights.h). Every other piece is
/// bound explicitly and listed: eyeballs to their eye bone, pieces near the skin (lashes, brows) copy
/// the weights of their nearest skin vertex, the rest rigidly to the jaw (below the mouth: lower teeth)
/// or the head.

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
