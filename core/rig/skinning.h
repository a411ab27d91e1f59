#pragma once
/// \file
/// Posing a skinned mesh: joint poses from local transforms or an animation clip, and the two
/// skinning methods riggers expect: linear blend skinning (LBS, what glTF and FBX viewers do) and
/// dual-quaternion skinning (Kavan et al. 2007: no candy-wrapper collapse under twist; rigid parts of
/// the transforms only, as in Maya's and Blender's implementations, so scale keys are ignored by it).

#include "core/mesh/scene.h"

#include <vector>

namespace mien {

enum class SkinningMethod { Linear, DualQuaternion };

/// Joint-to-scene transforms from local transforms (one per joint, parent before child).
/// \throws InvalidInput for a count that does not match the skeleton
[[nodiscard]] std::vector<Affine3> globalPose(const Skeleton& skeleton, const std::vector<Affine3>& local);

/// The bind pose's local transforms.
[[nodiscard]] std::vector<Affine3> bindLocals(const Skeleton& skeleton);

/// Local transforms of the clip at time t (seconds): keys interpolated linearly (rotations by slerp),
/// clamped at the ends; joints without a channel keep their bind transform.
[[nodiscard]] std::vector<Affine3> sampleClip(const Skeleton& skeleton, const Animation& clip, double t);

/// The mesh's positions in a pose (global joint transforms, as globalPose returns).
/// \throws InvalidInput for a mesh without skin weights, or joints out of range
[[nodiscard]] MatrixX3d skinPositions(const MeshPart& mesh, const Skeleton& skeleton, const std::vector<Affine3>& pose,
                                      SkinningMethod method = SkinningMethod::Linear);

/// Mesh `mesh` of the scene at time t (seconds) of `clip`, as a DCC tool plays it: the morph weights the
/// clip keys for the mesh (linear between keys, clamped at the ends) applied to its bind shape, then,
/// when the mesh has skin weights, skinned by the clip's pose. A clip that does not key the mesh leaves
/// it in its bind shape. \throws InvalidInput for a mesh out of range
[[nodiscard]] MatrixX3d animatedPositions(const Scene& scene, int mesh, const Animation& clip, double t,
                                          SkinningMethod method = SkinningMethod::Linear);

/// The morph weights (\#targets of the mesh) the clip keys for mesh `mesh` at time t, as
/// animatedPositions applies them. \throws InvalidInput for a mesh out of range
[[nodiscard]] Eigen::VectorXd morphWeightsAt(const Scene& scene, int mesh, const Animation& clip, double t);

/// Whether `clip` moves mesh `mesh`: keys its morph weights, or keys joints when the mesh is skinned.
[[nodiscard]] bool clipMovesMesh(const Scene& scene, int mesh, const Animation& clip);

}  // namespace mien
