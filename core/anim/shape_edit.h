#pragma once
/// \file
/// Blend-shape editing as riggers do it: split a shape into left and right halves, mirror it, take
/// shapes from files or bone poses, build corrective (combination) shapes, and evaluate morph weights.
/// Method, choices and figures: docs/expressions.md ("Authoring expressions": shape edits).

#include "core/anim/mirror_map.h"
#include "core/mesh/scene.h"

#include <limits>
#include <string>
#include <vector>

namespace mien {

struct SplitOptions {
  /// The middle: x of the mirror plane; NaN: the middle of the mesh's x extent.
  double planeX = std::numeric_limits<double>::quiet_NaN();
  /// Width of the blend across the middle, as a fraction of the mesh's width (x extent): within it the
  /// left half fades smoothly (C¹, a smoothstep) into the right; 0 cuts hard at the plane.
  double falloff = 0.1;
};

struct SplitResult {
  MorphTarget left, right;  ///< `<name>_L` (x > plane) and `<name>_R`; left + right = the shape
};

/// Splits a shape into its left and right halves. The halves sum exactly to the shape (the right half
/// is the shape less the left), so weights 1/1 give the original back.
/// \param V \#V by 3 base positions
/// \throws InvalidInput for a shape of the wrong vertex count, a negative or non-finite falloff
[[nodiscard]] SplitResult splitShape(const MatrixX3d& V, const MorphTarget& shape, const SplitOptions& options = {});

/// The weight of the left half at each vertex (\#V, 0 .. 1), as splitShape uses it.
[[nodiscard]] Eigen::VectorXd leftWeights(const MatrixX3d& V, const SplitOptions& options = {});

/// The shapes a file gives a head: the blend shapes of the file's first mesh (of the head's vertex
/// count), and its pose, where it differs from `head`, as the shape `name` (docs/expressions.md).
/// \throws InvalidInput for a file without a mesh, another vertex count, non-finite offsets, offsets
///         larger than half the head's size (another head, or other units), or nothing that moves
[[nodiscard]] std::vector<MorphTarget> shapesFromFile(const MeshPart& head, const Scene& file, const std::string& name);

/// The name of a shape's mirror: `_L` <-> `_R`, `Left` <-> `Right` at the end of the name (ARKit and
/// Live Link spellings); a name with no side gets `_mirror`.
[[nodiscard]] std::string mirroredName(const std::string& name);

/// A shape moved to the other side of the face: the offset at each vertex is the mirrored offset read
/// at the vertex's mirror image (closest point of the surface, interpolated), so it works on meshes
/// whose halves do not match vertex for vertex.
/// \throws InvalidInput for a shape of another vertex count than the map
[[nodiscard]] MorphTarget mirrorShape(const MirrorMap& map, const MorphTarget& shape);

/// The mesh's offsets in a bone pose (local transforms, one per joint of the scene's skeleton): the
/// posed skin less its bind shape, as a shape named `name`.
/// \throws InvalidInput for a mesh out of range or without skin weights, or a pose of the wrong size
[[nodiscard]] MorphTarget shapeFromPose(const Scene& scene, int mesh, const std::vector<Affine3>& localPose,
                                        const std::string& name);

/// A corrective shape: the offsets that, added to its drivers at weight 1, give the sculpted positions.
/// Registers the combination and adds (or replaces) the morph target; clips that key the mesh key it at
/// the product of the drivers' weights.
/// \param sculpted \#V by 3: the face as it should look with every driver at 1
/// \throws InvalidInput for fewer than two drivers, a driver that is not a shape of the mesh (or is the
///         corrective itself), sculpted positions of the wrong size or not finite
void addCorrectiveShape(Scene& scene, int mesh, const std::string& name, const std::vector<std::string>& drivers,
                        const MatrixX3d& sculpted);

/// Fills the weights of a mesh's combination targets with the products of their drivers' weights.
/// \param weights one per morph target of the mesh (\#targets), changed in place
void applyCombinations(const MeshPart& mesh, Eigen::Ref<Eigen::VectorXd> weights);
/// The same for every row of a weight table (\#keys by \#targets).
void applyCombinations(const MeshPart& mesh, Eigen::MatrixXd& weights);

/// Base positions plus weighted offsets, with the combinations' weights applied first.
/// \throws InvalidInput for a weight count other than the mesh's morph target count
[[nodiscard]] MatrixX3d shapePositions(const MeshPart& mesh, const Eigen::VectorXd& weights);

/// Removes morph target `index` of a mesh: its column leaves every clip of the mesh, and combination
/// rules that name it (as target or driver) go with it.
/// \throws InvalidInput for a mesh or index out of range
void removeMorphTarget(Scene& scene, int mesh, int index);

/// Moves morph target `from` to position `to` (the others keep their order); clips follow.
/// \throws InvalidInput for a mesh or index out of range
void moveMorphTarget(Scene& scene, int mesh, int from, int to);

/// Renames a morph target, and its combination rules with it.
/// \throws InvalidInput for a mesh or index out of range, an empty name or one another shape has
void renameMorphTarget(Scene& scene, int mesh, int index, const std::string& name);

/// Index of the morph target of that name, or -1.
[[nodiscard]] int findMorphTarget(const MeshPart& mesh, const std::string& name);

}  // namespace mien
