#pragma once
/// \file
/// The in-memory content of a scene file, as plain data: meshes with their morph targets and skin
/// weights, one skeleton, and animations; `core/io` reads and writes it, the method modules use it.
/// Conventions (axes, units) and formats: docs/formats.md ("Conventions").

#include "core/base/types.h"
#include "core/mesh/polygons.h"

#include <optional>
#include <string>
#include <vector>

namespace mien {

/// A blend shape: per-vertex offsets from the base positions.
struct MorphTarget {
  std::string name;
  MatrixX3d deltas;  ///< \#V by 3, added to the base positions at weight 1
};

/// A corrective (combination) shape: morph target `target` is on by the product of the weights of its
/// `drivers` (e.g. jawOpen × mouthSmile_L), as riggers build them with drivers or combination nodes.
/// glTF and FBX have no drivers, so every clip Mien writes keys the target's weight as that product;
/// the rule itself travels in glTF as `mesh.extras.mienCombinations` and in project files.
struct MorphCombination {
  std::string target;                ///< the corrective morph target's name
  std::vector<std::string> drivers;  ///< two or more other morph targets of the same mesh
  friend bool operator==(const MorphCombination&, const MorphCombination&) = default;
};

/// Per-vertex joint influences, compressed: vertex v has `joints/weights[offsets[v] .. offsets[v+1])`.
struct SkinWeights {
  std::vector<int> offsets;    ///< \#V+1, empty when the mesh is not skinned
  std::vector<int> joints;     ///< joint index into Scene::skeleton
  std::vector<float> weights;  ///< influence weights; normalised to sum 1 per vertex on export
  [[nodiscard]] bool empty() const { return offsets.empty(); }
};

/// A mesh part's surface, metallic-roughness PBR as glTF has it, with transmission and index of
/// refraction (KHR_materials_transmission, KHR_materials_ior) for water. A part without a material
/// (empty name) gets the DCC tool's default.
struct Material {
  std::string name;
  Eigen::Vector4d baseColor = Eigen::Vector4d::Ones();  ///< linear RGBA
  double metallic = 0.0, roughness = 0.5;
  double transmission = 0.0;  ///< 0 opaque .. 1 fully transmissive (refraction through the surface)
  double ior = 1.5;
  [[nodiscard]] bool empty() const { return name.empty(); }
};

/// One mesh of a scene. Vertex i is the file's i-th vertex where the format defines one (OBJ `v`
/// lines, binary FBX control points, PLY/OFF vertex records, glTF written by Mien); attributes that may differ per face corner
/// (UVs, split normals) are stored per corner of `faces`.
struct MeshPart {
  std::string name;
  MatrixX3d positions;      ///< \#V by 3 in bind pose
  PolygonList faces;        ///< polygons over `positions`
  MatrixX2d cornerUVs;      ///< \#corners by 2, or empty
  MatrixX3d cornerNormals;  ///< \#corners by 3 unit normals, or empty (then computed on export)
  std::vector<MorphTarget> morphTargets;
  std::vector<MorphCombination> combinations;  ///< corrective shapes among `morphTargets`
  SkinWeights skin;
  Material material;

  [[nodiscard]] int vertexCount() const { return static_cast<int>(positions.rows()); }
};

/// A joint of the skeleton, with its bind pose relative to its parent.
struct Joint {
  std::string name;
  int parent = -1;                   ///< index of the parent joint (always smaller), -1 for a root
  Vec3 translation = Vec3::Zero();   ///< local bind translation
  Quat rotation = Quat::Identity();  ///< local bind rotation
  Vec3 scale = Vec3::Ones();         ///< local bind scale
  [[nodiscard]] Affine3 local() const;
  /// Sets translation, rotation and scale from a transform (shear is dropped).
  void setLocal(const Affine3& transform);
};

/// Splits a transform into translation, rotation and (axis-aligned) scale.
void decomposeTransform(const Affine3& a, Vec3& translation, Quat& rotation, Vec3& scale);

/// Joints in parent-before-child order.
struct Skeleton {
  std::vector<Joint> joints;
  [[nodiscard]] bool empty() const { return joints.empty(); }
  [[nodiscard]] int find(const std::string& name) const;
  /// Bind-pose joint-to-scene transforms, one per joint.
  [[nodiscard]] std::vector<Affine3> globalBind() const;
};

/// Keyframed TRS of one joint; each key array is empty or as long as `times`.
struct JointChannel {
  int joint = -1;
  std::vector<double> times;  ///< seconds, increasing
  std::vector<Vec3> translations;
  std::vector<Quat> rotations;
  std::vector<Vec3> scales;
};

/// Keyframed morph weights of one mesh.
struct MorphChannel {
  int mesh = -1;
  std::vector<double> times;  ///< seconds, increasing
  Eigen::MatrixXd weights;    ///< \#times by \#morph targets of the mesh
};

struct Animation {
  std::string name;
  std::vector<JointChannel> jointChannels;
  std::vector<MorphChannel> morphChannels;
  /// Last key time over all channels (seconds).
  [[nodiscard]] double duration() const;
  [[nodiscard]] int channelCount() const { return static_cast<int>(jointChannels.size() + morphChannels.size()); }
};

/// A named point on a mesh, by vertex or by position.
struct Landmark {
  std::string name;
  int vertex = -1;  ///< vertex id, or -1 when given by position only
  Vec3 position = Vec3::Zero();
  friend bool operator==(const Landmark& a, const Landmark& b) {
    return a.name == b.name && a.vertex == b.vertex && a.position == b.position;
  }
};

struct Scene {
  std::vector<MeshPart> meshes;
  Skeleton skeleton;
  std::vector<Animation> animations;

  [[nodiscard]] Box3 bounds() const;
  [[nodiscard]] int totalVertices() const;
};

/// Checks that every array of the scene has the size it claims (face indices in range, attribute
/// counts, morph sizes, skin joint ids, finite values in channels).
/// \throws InvalidInput naming the first inconsistency
void validateScene(const Scene& scene);

/// Puts morph targets on a mesh of the scene: one of the same name is replaced in place, a new name is
/// appended. The scene's morph-weight channels of that mesh keep their meaning: columns follow the
/// names, and added targets get weight 0.
/// \throws InvalidInput for a mesh index out of range or a target of the wrong vertex count
void setMorphTargets(Scene& scene, int mesh, std::vector<MorphTarget> targets);

}  // namespace mien
