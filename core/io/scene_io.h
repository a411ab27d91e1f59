#pragma once
/// \file
/// Reading and writing scene files, the format chosen by the file's extension (case-insensitive); every
/// write is atomic.
/// Readers, writers and what each format keeps: docs/formats.md ("Scene files").

#include "core/base/progress.h"
#include "core/mesh/scene.h"
#include "core/mesh/transform_scene.h"

#include <string>
#include <vector>

namespace mien {

struct ImportOptions {
  /// Largest file accepted, in bytes (a clear error beyond it).
  std::size_t maxFileBytes = std::size_t{2} << 30;
  /// Largest total vertex count accepted (every instance of a mesh counted).
  int maxVertices = 20'000'000;
  /// Largest total of blend-shape offsets accepted (vertices times shapes, over every mesh): 250
  /// million, 6 GB as read. A file whose shapes share one accessor is small on disk and huge read.
  long long maxShapeOffsets = 250'000'000;
  /// Uniform scale applied after reading (100 reads a file in metres as centimetres).
  double scale = 1.0;
  /// The file's up axis; Z-up files are turned to Mien's +Y up.
  UpAxis upAxis = UpAxis::Y;
};

struct ImportResult {
  Scene scene;
  std::string format;                 ///< "obj", "gltf", "glb", "fbx", ...
  std::vector<std::string> warnings;  ///< what was read but could not be kept (unsupported parts)
};

/// The first number of `scene` that is not finite, or with `floatRange` also beyond the range of a
/// 32-bit float (what glTF and FBX hold), or a joint bind that cannot be inverted, described with
/// its place ("mesh 'head' UVs, corner 12: nan is not a finite number"); empty when there is none.
/// Every reader's scene is checked (finite) and every writer's (float range) before it writes.
[[nodiscard]] std::string firstBadNumber(const Scene& scene, bool floatRange = false);

/// Reads a scene file.
/// \throws IoError for a missing, unreadable, empty or malformed file, an unknown extension, or a
///         file with no mesh; Cancelled when `progress` was cancelled
ImportResult importScene(const std::string& path, const ImportOptions& options = {}, Progress* progress = nullptr);

struct ExportOptions {
  bool normals = true;          ///< write normals (computed smooth when the mesh has none)
  bool uvs = true;              ///< write UVs when the mesh has them
  bool sourceVertexIds = true;  ///< glTF: the `_MIEN_VERTEX` attribute that lets Mien weld seams back
  double scale = 1.0;           ///< uniform scale applied before writing (0.01 writes centimetres as metres)
  UpAxis upAxis = UpAxis::Y;    ///< the up axis the file gets (Z for tools that expect Z-up)
  /// FBX: the skin deformer asks for dual-quaternion skinning (Maya, MotionBuilder and Blender honour
  /// it); glTF defines linear skinning only, so a glTF file gets a warning instead.
  bool dualQuaternionSkinning = false;
  /// glTF: each morph target as a sparse accessor (glTF 2.0 `accessor.sparse`: the moved vertices'
  /// indices and offsets only) whenever that is smaller than the dense one; false writes every offset.
  bool sparseMorphs = true;
  /// glTF, sparse morph targets: a vertex counts as moved when its offset is longer than this share
  /// of the mesh's bounding-box diagonal; the others are written as 0. 1e-6 is 0.3 µm on a 30 cm
  /// head, far under what a render or a rig shows, and leaves out the fit's numerical dust (a
  /// transferred shape moves nearly every vertex by something: lossless, 0, makes ICT's transfer
  /// 1.2 times smaller instead of 1.8, docs/formats.md).
  double morphTolerance = 1e-6;
  /// Joints kept per vertex, the largest, renormalised: 4 (glTF's JOINTS_0 alone; what Unity, Godot
  /// and three.js skin with) or 8 (a second JOINTS_1/WEIGHTS_1 set in glTF; Unreal, Blender). 0 keeps
  /// each format's own: 4 in glTF, every influence in FBX.
  int maxInfluences = 0;
  /// Each morph target's normal offsets too (glTF target NORMAL, FBX shape Normals): blend shapes
  /// shade as they move instead of with the neutral's normals.
  bool morphNormals = false;
  /// glTF: KHR_mesh_quantization. Positions and shape offsets of unskinned meshes as 16-bit integers
  /// under the node's scale and offset, normals as 8-bit, UVs in [0, 1] and skin weights as 16-bit and
  /// 8-bit fractions. Skinned meshes keep float positions (docs/formats.md, "Presets").
  bool quantize = false;
  /// FBX: polygons written as Mien's triangles, so an engine shades and deforms the triangles Mien
  /// showed (glTF is always triangles).
  bool triangulate = false;
  /// Names an engine takes as they are: only ASCII letters, digits, `_` and `-`, and no mesh named
  /// like a bone (engines rename clashing nodes). ARKit's names pass unchanged.
  bool engineNames = false;
  /// A mesh with more morph targets than this gets a warning (0: no limit).
  int maxMorphTargets = 0;
};

/// What one morph target takes in a written file.
struct ShapeBytes {
  std::string mesh, name;
  long long bytes = 0;  ///< its offsets (and, when sparse, their indices), in bytes
  int moved = 0;        ///< vertices written (the file's own vertices: split at UV seams)
  int vertices = 0;     ///< the file's vertices of its mesh
  bool sparse = false;
};

struct ExportResult {
  std::vector<std::string> warnings;  ///< what the format could not hold (e.g. morph targets in OBJ)
  long long bytes = 0;                ///< the file's size
  std::vector<ShapeBytes> shapes;     ///< glTF: every morph target's share of it
};

/// Writes a scene file atomically.
/// \throws IoError for an unknown extension or an unwritable path; InvalidInput for an inconsistent
///         scene (see validateScene) or one with no vertices; Cancelled (nothing is written)
ExportResult exportScene(const Scene& scene, const std::string& path, const ExportOptions& options = {},
                         Progress* progress = nullptr);

/// The result of reading an exported file back.
struct ExportCheck {
  bool ok = false;      ///< every mesh came back with its vertices (within 1e-5 of the diagonal) and morph targets
  std::string summary;  ///< one line for the user: what was read back, or what differs
};

/// Reads `path` back and compares it with the scene that was written to it: mesh count, vertex
/// count and positions per mesh (for formats that keep vertex identity), morph target names, bones.
/// Formats without vertex identity (STL, DAE) are compared by vertex count and bounds.
/// Never throws for a mismatch; an unreadable file is a failed check. `options` are those the file was
/// written with: its scale and up axis are undone on reading back.
ExportCheck checkExport(const Scene& written, const std::string& path, const ExportOptions& options = {});

/// Reads a scene from bytes in memory (a project's embedded mesh, a network buffer).
/// \param format lower-case extension naming the format ("glb") \param name used in error messages
/// \throws IoError as importScene
ImportResult decodeScene(const std::string& bytes, const std::string& format, const std::string& name,
                         const ImportOptions& options = {}, Progress* progress = nullptr);

/// Encodes a scene in memory; `exportScene` is this plus an atomic write.
/// \throws IoError for a format Mien cannot write; InvalidInput as exportScene
std::string encodeScene(const Scene& scene, const std::string& format, ExportResult& result, const ExportOptions& options = {},
                        Progress* progress = nullptr);

/// Lower-case extension without the dot ("glb"); empty when there is none.
std::string fileExtension(const std::string& path);

/// Extensions importScene reads and exportScene writes.
const std::vector<std::string>& importFormats();
const std::vector<std::string>& exportFormats();

}  // namespace mien
