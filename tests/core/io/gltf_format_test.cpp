#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/tears/tear_bake.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

namespace mien {

namespace {
double tolerance(const Scene& s) { return 1e-6 * s.bounds().diagonal(); }

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  const double tol = tolerance(a);
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const MeshPart& x = a.meshes[i];
    const MeshPart& y = b.meshes[i];
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.vertexCount(), y.vertexCount()) << x.name;
    EXPECT_LE((x.positions - y.positions).cwiseAbs().maxCoeff(), tol);
    EXPECT_EQ(x.faces.triangulate(), y.faces.triangulate());
    ASSERT_EQ(x.morphTargets.size(), y.morphTargets.size());
    for (size_t t = 0; t < x.morphTargets.size(); ++t) {
      EXPECT_EQ(x.morphTargets[t].name, y.morphTargets[t].name);
      EXPECT_LE((x.morphTargets[t].deltas - y.morphTargets[t].deltas).cwiseAbs().maxCoeff(), tol);
    }
    if (x.cornerUVs.rows() > 0) {
      ASSERT_EQ(y.cornerUVs.rows(), y.faces.corners());
      // Corners are renumbered by triangulation; compare per triangle corner.
      MatrixX3i cx, cy;
      (void)x.faces.triangulate(nullptr, &cx);
      (void)y.faces.triangulate(nullptr, &cy);
      for (Eigen::Index t = 0; t < cx.rows(); ++t)
        for (int k = 0; k < 3; ++k) EXPECT_LE((x.cornerUVs.row(cx(t, k)) - y.cornerUVs.row(cy(t, k))).norm(), 1e-6);
    }
  }
}
}  // namespace

TEST(GltfFormat, SampleHeadRoundTripKeepsVerticesNamesAndUVs) {
  test::TempDir dir;
  const SampleHead head = makeSampleHead();
  for (const char* ext : {"glb", "gltf"}) {
    const std::string p = dir.file(std::string("head.") + ext);
    exportScene(head.scene, p);
    const ImportResult r = importScene(p);
    EXPECT_EQ(r.format, ext);
    expectSameScene(head.scene, r.scene);
  }
}

TEST(GltfFormat, MaterialsWithTransmissionAndIorRoundTrip) {
  Scene s;
  s.meshes.push_back(test::gridQuads(3, "water"));
  s.meshes.push_back(test::gridQuads(2, "plain"));
  const Material& w = s.meshes[0].material = tearWater();  // clear, glossy, refracting
  test::TempDir dir;
  exportScene(s, dir.file("m.gltf"));
  // The extensions are declared as glTF requires, and only the water has a material.
  const std::string text = readFile(dir.file("m.gltf"));
  EXPECT_NE(text.find("\"KHR_materials_transmission\""), std::string::npos);
  EXPECT_NE(text.find("\"KHR_materials_ior\""), std::string::npos);
  EXPECT_NE(text.find("\"extensionsUsed\""), std::string::npos);
  const Scene back = importScene(dir.file("m.gltf")).scene;
  ASSERT_EQ(back.meshes.size(), 2u);
  const Material& m = back.meshes[0].material;
  EXPECT_EQ(m.name, "tear_water");
  EXPECT_NEAR((m.baseColor - w.baseColor).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_NEAR(m.roughness, 0.04, 1e-9);
  EXPECT_NEAR(m.metallic, 0.0, 1e-9);
  EXPECT_NEAR(m.transmission, 1.0, 1e-9);
  EXPECT_NEAR(m.ior, 1.333, 1e-9);
  EXPECT_TRUE(back.meshes[1].material.empty());
}

TEST(GltfFormat, CorrectiveShapeRulesRoundTripAndBrokenOnesAreDropped) {
  Scene s;
  s.meshes.push_back(test::gridQuads(3, "face"));
  const auto n = s.meshes[0].vertexCount();
  for (const char* name : {"jawOpen", "mouthSmile_L", "fix"})
    s.meshes[0].morphTargets.push_back({name, MatrixX3d::Constant(n, 3, 0.01)});
  s.meshes[0].combinations.push_back({"fix", {"jawOpen", "mouthSmile_L"}});
  test::TempDir dir;
  exportScene(s, dir.file("c.glb"));
  const ImportResult back = importScene(dir.file("c.glb"));
  ASSERT_EQ(back.scene.meshes[0].combinations.size(), 1u);
  EXPECT_EQ(back.scene.meshes[0].combinations[0], s.meshes[0].combinations[0]);
  // A file whose rule names a shape that is not there loads without the rule, and says so.
  exportScene(s, dir.file("c.gltf"));
  std::string text = readFile(dir.file("c.gltf"));
  const auto at = text.find("\"mouthSmile_L\"", text.find("\"drivers\""));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"ghost\"");
  writeFileAtomic(dir.file("c.gltf"), text);
  const ImportResult broken = importScene(dir.file("c.gltf"));
  EXPECT_TRUE(broken.scene.meshes[0].combinations.empty());
  ASSERT_FALSE(broken.warnings.empty());
  EXPECT_NE(broken.warnings.back().find("corrective"), std::string::npos);
}

TEST(GltfFormat, SkinAndAnimationsRoundTrip) {
  test::TempDir dir;
  const Scene s = test::riggedColumn();
  exportScene(s, dir.file("c.glb"));
  const Scene r = importScene(dir.file("c.glb")).scene;
  expectSameScene(s, r);
  ASSERT_EQ(r.skeleton.joints.size(), 3u);
  EXPECT_EQ(r.skeleton.joints[2].name, "tip");
  EXPECT_EQ(r.skeleton.joints[2].parent, 1);
  const auto g = r.skeleton.globalBind();
  EXPECT_TRUE(g[2].translation().isApprox(Vec3(0, 4, 0), 1e-6));
  const auto& skin = r.meshes[0].skin;
  ASSERT_FALSE(skin.empty());
  for (int v = 0; v < r.meshes[0].vertexCount(); ++v) {
    float sum = 0;
    for (int k = skin.offsets[static_cast<size_t>(v)]; k < skin.offsets[static_cast<size_t>(v) + 1]; ++k)
      sum += skin.weights[static_cast<size_t>(k)];
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
  ASSERT_EQ(r.animations.size(), 1u);
  const Animation& a = r.animations[0];
  EXPECT_EQ(a.name, "bend");
  EXPECT_NEAR(a.duration(), 1.0, 1e-6);
  ASSERT_EQ(a.jointChannels.size(), 1u);
  EXPECT_EQ(a.jointChannels[0].joint, 1);
  EXPECT_EQ(a.jointChannels[0].rotations.size(), 25u);
  EXPECT_TRUE(a.jointChannels[0].rotations[12].isApprox(s.animations[0].jointChannels[0].rotations[12], 1e-6));
  ASSERT_EQ(a.morphChannels.size(), 1u);
  EXPECT_NEAR(a.morphChannels[0].weights(1, 0), 1.0, 1e-6);
}

TEST(GltfFormat, MoreThanFourInfluencesAreCutToTheStrongestAndNormalised) {
  test::TempDir dir;
  const Scene s = test::riggedColumnWithSevenInfluences();
  exportScene(s, dir.file("w.glb"));
  const auto r = importScene(dir.file("w.glb")).scene.meshes[0].skin;
  EXPECT_EQ(r.offsets[1] - r.offsets[0], 4);
  float sum = 0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(r.joints[static_cast<size_t>(k)], 3);
    sum += r.weights[static_cast<size_t>(k)];
  }
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
}

TEST(GltfFormat, CorruptFilesGiveClearErrors) {
  test::TempDir dir;
  exportScene(makeSampleHead().scene, dir.file("ok.glb"));
  const std::string good = readFile(dir.file("ok.glb"));
  const std::string p = dir.file("bad.glb");
  writeFileAtomic(p, good.substr(0, good.size() / 2));  // truncated
  EXPECT_THROW(importScene(p), IoError);
  std::string magic = good;
  magic[0] = 'X';
  writeFileAtomic(p, magic);
  EXPECT_THROW(importScene(p), IoError);
  writeFileAtomic(dir.file("bad.gltf"),
                  "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 7}}]}], "
                  "\"nodes\": [{\"mesh\": 0}]}");
  EXPECT_THROW(importScene(dir.file("bad.gltf")), IoError);
  writeFileAtomic(dir.file("empty.gltf"), "{\"asset\": {\"version\": \"2.0\"}}");
  EXPECT_THROW(importScene(dir.file("empty.gltf")), IoError);
  writeFileAtomic(dir.file("junk.gltf"), "this is not json");
  EXPECT_THROW(importScene(dir.file("junk.gltf")), IoError);
}

}  // namespace mien

namespace mien {

namespace {
// A one-triangle .gltf whose positions are in an external buffer file `uri`.
std::string triangleGltf(const std::string& uri) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"uri": ")" +
         uri + R"(", "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})";
}
}  // namespace

// A .gltf with its buffer in a .bin beside it (as Blender and most tools write "glTF Separate") is
// read; a buffer outside the glTF's folder, or missing, is refused naming it.
TEST(GltfFormat, BuffersInFilesBesideTheGltfAreRead) {
  test::TempDir dir;
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::filesystem::create_directories(dir.file("scene"));
  writeFileAtomic(dir.file("scene/tri.bin"), std::string(reinterpret_cast<const char*>(tri), sizeof tri));
  writeFileAtomic(dir.file("scene/tri.gltf"), triangleGltf("tri.bin"));
  const Scene s = importScene(dir.file("scene/tri.gltf")).scene;
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].vertexCount(), 3);
  EXPECT_EQ(s.meshes[0].positions.row(1), Eigen::RowVector3d(1, 0, 0));
  writeFileAtomic(dir.file("outside.bin"), std::string(reinterpret_cast<const char*>(tri), sizeof tri));
  for (const std::string& uri : {std::string("../outside.bin"), std::string("missing.bin")}) {
    writeFileAtomic(dir.file("scene/bad.gltf"), triangleGltf(uri));
    try {
      (void)importScene(dir.file("scene/bad.gltf"));
      ADD_FAILURE() << "read a buffer at " << uri;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.gltf"), std::string::npos) << e.what();
    }
  }
}

}  // namespace mien

namespace mien {

namespace {
// A .gltf of one triangle drawn by `nodes` nodes, with `shapes` blend shapes that all share the
// triangle's own accessor: a few hundred bytes however large it reads.
std::string instancedGltf(int nodes, int shapes) {
  std::string targets, nodeList, children;
  for (int t = 0; t < shapes; ++t) targets += std::string(t ? "," : "") + R"({"POSITION": 0})";
  for (int n = 0; n < nodes; ++n) {
    nodeList += std::string(n ? "," : "") + R"({"mesh": 0})";
    children += std::string(n ? "," : "") + std::to_string(n);
  }
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [)" + children + R"(]}], "nodes": [)" + nodeList +
         R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "targets": [)" + targets +
         R"(]}]}], "buffers": [{"uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA",
    "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})";
}
}  // namespace

// What a file will take is counted before it is read: a mesh used by many nodes counts once per
// node against the vertex limit, and shapes sharing one accessor count in full against the shape
// limit; one step past either is refused naming it, at the limit it is read.
TEST(GltfFormat, InstancesAndSharedShapeAccessorsCountAgainstTheLimits) {
  test::TempDir dir;
  ImportOptions o;
  o.maxVertices = 30;
  o.maxShapeOffsets = 300;
  writeFileAtomic(dir.file("ten.gltf"), instancedGltf(10, 10));  // 30 vertices, 300 offsets: at the limits
  const Scene atLimit = importScene(dir.file("ten.gltf"), o).scene;
  EXPECT_EQ(atLimit.totalVertices(), 30);
  const auto expectRefused = [&](const std::string& file, const std::string& says) {
    try {
      (void)importScene(dir.file(file), o);
      ADD_FAILURE() << file << " was read past the limit";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  writeFileAtomic(dir.file("eleven.gltf"), instancedGltf(11, 1));  // 33 instanced vertices
  expectRefused("eleven.gltf", "limit of 30 vertices");
  writeFileAtomic(dir.file("shapes.gltf"), instancedGltf(1, 101));  // 303 shape offsets
  expectRefused("shapes.gltf", "limit of 300 vertex offsets");
}

}  // namespace mien

namespace mien {

namespace {
// A .gltf of one triangle with `accessorExtra` merged into its position accessor, `viewExtra` into
// its buffer view, and indices given by `indices` (an accessor, or empty for none).
std::string layoutGltf(const std::string& viewExtra, const std::string& accessorExtra, const std::string& indices = "") {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0})" +
         std::string(indices.empty() ? "" : R"(, "indices": 1)") + R"(}]}],
    "buffers": [{"uri": "tri.bin", "byteLength": 96}],
    "bufferViews": [{"buffer": 0, "byteLength": 84)" +
         viewExtra + R"(}, {"buffer": 0, "byteOffset": 84, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0])" +
         accessorExtra + "}" + (indices.empty() ? "" : ", " + indices) + "]}";
}
}  // namespace

// A buffer layout the Khronos validator refuses is refused with the accessor and the reason, not
// read as garbage: a stride shorter than an element, not a multiple of 4 or past 252, a stride on
// indices, a misaligned offset, indices or key times of a type glTF does not allow for them.
TEST(GltfFormat, LayoutsAreCheckedAsStrictlyAsTheKhronosValidator) {
  test::TempDir dir;
  std::string bin(96, '\0');
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bin.data(), tri, sizeof tri);
  const std::uint32_t idx[3] = {0, 1, 2};
  std::memcpy(bin.data() + 84, idx, sizeof idx);
  writeFileAtomic(dir.file("tri.bin"), bin);
  const std::string uintIndices = R"({"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"})";
  writeFileAtomic(dir.file("good.gltf"), layoutGltf(R"(, "byteStride": 12)", "", uintIndices));
  EXPECT_EQ(importScene(dir.file("good.gltf")).scene.meshes.at(0).faces.size(), 1);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {layoutGltf(R"(, "byteStride": 8)", ""), "shorter than its 12-byte elements"},
      {layoutGltf(R"(, "byteStride": 14)", ""), "tride"},  // tinygltf's own check ("byteStride") or Mien's
      {layoutGltf(R"(, "byteStride": 256)", ""), "tride"},
      {layoutGltf("", R"(, "byteOffset": 2)"), "not a multiple of its 4-byte components"},
      {layoutGltf("", "", R"({"bufferView": 1, "componentType": 5126, "count": 3, "type": "SCALAR"})"), "component type 5126"},
      {layoutGltf("", "", R"({"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR", "normalized": true})"),
       "normalized"},
      {layoutGltf("", R"(, "normalized": true)"), "normalized"},
  };
  for (const auto& [text, says] : bad) {
    writeFileAtomic(dir.file("bad.gltf"), text);
    try {
      (void)importScene(dir.file("bad.gltf"));
      ADD_FAILURE() << "read a layout that should say '" << says << "':\n" << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  // An index buffer view with a stride.
  std::string strided = layoutGltf("", "", uintIndices);
  strided.replace(strided.find(R"("byteOffset": 84, "byteLength": 12)"), 34,
                  R"("byteOffset": 84, "byteLength": 12, "byteStride": 4)");
  writeFileAtomic(dir.file("strided.gltf"), strided);
  EXPECT_THROW((void)importScene(dir.file("strided.gltf")), IoError);
}

namespace {
// A two-joint skinned triangle whose child joint's node sits at (0, 1, 0) while its inverse bind
// matrix puts its bind at (0, 2, 0): a file saved in a pose.
std::string posedGltf() {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
    "nodes": [{"name": "root", "children": [1]}, {"name": "child", "translation": [0, 1, 0]}, {"mesh": 0, "skin": 0}],
    "skins": [{"joints": [0, 1], "inverseBindMatrices": 3}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
    "buffers": [{"uri": "posed.bin", "byteLength": 236}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 48}, {"buffer": 0, "byteOffset": 108, "byteLength": 128}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 2, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "VEC4"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
                  {"bufferView": 3, "componentType": 5126, "count": 2, "type": "MAT4"}]})";
}
std::string posedBin() {
  std::string bin(236, '\0');
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 2, 0};
  const std::uint16_t joints[12] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  const float weights[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  float ibm[32] = {};
  for (int m = 0; m < 2; ++m)
    for (int d = 0; d < 4; ++d) ibm[16 * m + 5 * d] = 1;
  ibm[16 + 13] = -2;  // the child's bind at y = 2 (column-major: the translation is elements 12..14)
  std::memcpy(bin.data(), pos, sizeof pos);
  std::memcpy(bin.data() + 36, joints, sizeof joints);
  std::memcpy(bin.data() + 60, weights, sizeof weights);
  std::memcpy(bin.data() + 108, ibm, sizeof ibm);
  return bin;
}
}  // namespace

// A file whose joints are posed away from their inverse bind matrices keeps its binds: the rest
// pose is the bind, the file's pose comes back as the one-key clip "pose", and an export writes
// the same inverse bind matrices.
TEST(GltfFormat, InverseBindMatricesAreKeptAndThePoseIsAClip) {
  test::TempDir dir;
  writeFileAtomic(dir.file("posed.bin"), posedBin());
  writeFileAtomic(dir.file("posed.gltf"), posedGltf());
  const ImportResult r = importScene(dir.file("posed.gltf"));
  const int child = r.scene.skeleton.find("child");
  ASSERT_GE(child, 0);
  EXPECT_TRUE(r.scene.skeleton.globalBind()[static_cast<size_t>(child)].translation().isApprox(Vec3(0, 2, 0), 1e-6));
  ASSERT_EQ(r.scene.animations.size(), 1u);
  EXPECT_EQ(r.scene.animations[0].name, "pose");
  bool warned = false;
  for (const auto& w : r.warnings) warned |= w.find("posed away from their bind") != std::string::npos;
  EXPECT_TRUE(warned);
  const JointChannel* c = nullptr;
  for (const auto& ch : r.scene.animations[0].jointChannels)
    if (ch.joint == child) c = &ch;
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->translations.at(0).isApprox(Vec3(0, 1, 0), 1e-6));
  for (const char* ext : {"glb", "fbx"}) {
    const std::string out = dir.file(std::string("again.") + ext);
    exportScene(r.scene, out);
    const Scene back = importScene(out).scene;
    EXPECT_TRUE(
        back.skeleton.globalBind()[static_cast<size_t>(back.skeleton.find("child"))].translation().isApprox(Vec3(0, 2, 0), 1e-6))
        << ext;
    ASSERT_FALSE(back.animations.empty()) << ext;
    EXPECT_EQ(back.animations[0].name, "pose") << ext;
  }
  // A bind matrix that cannot be inverted is refused naming the joint.
  std::string singular = posedBin();
  std::memset(singular.data() + 108 + 64, 0, 64);
  writeFileAtomic(dir.file("posed.bin"), singular);
  try {
    (void)importScene(dir.file("posed.gltf"));
    ADD_FAILURE() << "read a singular inverse bind matrix";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("'child'"), std::string::npos) << e.what();
  }
}

}  // namespace mien

namespace mien {

// glTF wants one common root for a skin's joints: a skeleton of several roots is written under a
// plain node, the skin's skeleton, which reading leaves out.
TEST(GltfFormat, SeveralRootJointsGetACommonRoot) {
  test::TempDir dir;
  Scene s = test::riggedColumn();
  s.skeleton.joints.push_back({"prop", -1, Vec3(1, 0, 0)});
  exportScene(s, dir.file("roots.glb"));
  const std::string glb = readFile(dir.file("roots.glb"));
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  const nlohmann::json j = nlohmann::json::parse(glb.substr(20, length));
  const int skeleton = j["skins"][0]["skeleton"];
  EXPECT_EQ(j["nodes"][skeleton]["name"], "skeleton");
  EXPECT_EQ(j["nodes"][skeleton]["children"], (nlohmann::json{0, 3}));
  EXPECT_EQ(j["scenes"][0]["nodes"][0], skeleton);
  const Scene back = importScene(dir.file("roots.glb")).scene;
  ASSERT_EQ(back.skeleton.joints.size(), 4u);
  EXPECT_EQ(back.skeleton.joints[3].name, "prop");
  EXPECT_EQ(back.skeleton.joints[3].parent, -1);
  EXPECT_TRUE(back.skeleton.globalBind()[3].translation().isApprox(Vec3(1, 0, 0), 1e-6));
}

}  // namespace mien

namespace mien {

// Morph targets that leave most vertices still are written sparse (the moved vertices' indices and
// offsets), read back as they were, and take less room; a target moving every vertex stays dense, and
// one moving none is written dense too (a sparse accessor needs at least one element).
TEST(GltfFormat, MorphTargetsAreSparseWhereThatIsSmallerAndReadBackTheSame) {
  test::TempDir dir;
  Scene scene = makeSampleHead().scene;
  scene.animations.clear();  // its morph-weight keys are for the sample's own targets
  MeshPart& head = scene.meshes[0];
  ASSERT_GE(head.morphTargets.size(), 2u);
  const double diagonal = scene.bounds().diagonal();
  MorphTarget everywhere{"everywhere", MatrixX3d::Constant(head.vertexCount(), 3, 0.01 * diagonal)};
  MorphTarget nowhere{"nowhere", MatrixX3d::Zero(head.vertexCount(), 3)};
  MorphTarget faint{"faint", MatrixX3d::Zero(head.vertexCount(), 3)};
  faint.deltas.row(0) = Vec3(0.1, 0, 0).transpose() * diagonal;
  faint.deltas.row(1) = Vec3(0.1, 0, 0).transpose() * (0.5e-6 * diagonal);  // under the tolerance: written as 0
  head.morphTargets.push_back(everywhere);
  head.morphTargets.push_back(nowhere);
  head.morphTargets.push_back(faint);
  ExportOptions dense;
  dense.sparseMorphs = false;
  const ExportResult s = exportScene(scene, dir.file("sparse.glb"));
  const ExportResult d = exportScene(scene, dir.file("dense.glb"), dense);
  EXPECT_EQ(s.bytes, static_cast<long long>(std::filesystem::file_size(dir.file("sparse.glb"))));
  EXPECT_LT(s.bytes, d.bytes);
  ASSERT_EQ(s.shapes.size(), head.morphTargets.size());
  ASSERT_EQ(d.shapes.size(), head.morphTargets.size());
  long long shapeBytes = 0;
  for (size_t k = 0; k < s.shapes.size(); ++k) {
    const ShapeBytes& b = s.shapes[k];
    EXPECT_EQ(b.name, head.morphTargets[k].name);
    EXPECT_EQ(b.mesh, head.name);
    EXPECT_FALSE(d.shapes[k].sparse);
    EXPECT_EQ(d.shapes[k].bytes, 12LL * d.shapes[k].vertices);
    EXPECT_LE(b.bytes, d.shapes[k].bytes) << b.name;
    shapeBytes += b.bytes;
  }
  EXPECT_LT(shapeBytes, s.bytes);
  const auto shape = [&](const std::string& name) {
    for (const ShapeBytes& b : s.shapes)
      if (b.name == name) return b;
    return ShapeBytes{};
  };
  EXPECT_FALSE(shape("everywhere").sparse);
  EXPECT_FALSE(shape("nowhere").sparse);
  EXPECT_TRUE(shape("faint").sparse);
  // Vertex 0 and its copies at UV seams (a pole: one per corner): a 2-byte index and 12 bytes each.
  EXPECT_GE(shape("faint").moved, 1);
  EXPECT_LT(shape("faint").moved, shape("faint").vertices / 20);
  EXPECT_EQ(shape("faint").bytes, 14LL * shape("faint").moved);
  EXPECT_TRUE(shape(head.morphTargets[0].name).sparse);  // the sample's own expressions move part of the head
  // Read back: Mien's reader and the same offsets as the dense file's.
  const Scene a = importScene(dir.file("sparse.glb")).scene, b = importScene(dir.file("dense.glb")).scene;
  ASSERT_EQ(a.meshes[0].morphTargets.size(), head.morphTargets.size());
  for (size_t k = 0; k < head.morphTargets.size(); ++k) {
    const MatrixX3d& back = a.meshes[0].morphTargets[k].deltas;
    EXPECT_LE((back - b.meshes[0].morphTargets[k].deltas).cwiseAbs().maxCoeff(), 1e-6 * diagonal) << k;
    EXPECT_LE((back - head.morphTargets[k].deltas).cwiseAbs().maxCoeff(), 1e-6 * diagonal) << k;
  }
  EXPECT_EQ(a.meshes[0].morphTargets.back().deltas.row(1).norm(), 0.0);  // the faint vertex stayed still
}

}  // namespace mien
