// Export presets: what each one sets, checked in the written file itself (the glTF JSON, the FBX
// records), and read back by Mien.
#include "core/io/export_preset.h"
#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/fbx_nodes.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <set>

namespace mien {

namespace {

using nlohmann::json;

json glbJson(const std::string& file) {
  const std::string glb = readFile(file);
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return json::parse(glb.substr(20, length));
}

const json& accessorOf(const json& j, const json& attributes, const char* name) {
  return j["accessors"][attributes[name].get<int>()];
}

// The sample head without its rig: unskinned meshes with blend shapes.
Scene unriggedHead() {
  Scene s = test::unriggedSample(SampleTessellation::Template).scene;
  s.animations.clear();
  return s;
}

using detail::fbx::Node;
const Node* record(const std::list<Node>& nodes, const std::string& name) {
  for (const Node& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}
double globalSetting(const std::list<Node>& top, const std::string& name) {
  for (const Node& p : record(record(top, "GlobalSettings")->children, "Properties70")->children)
    if (p.text(0) == name) return p.number(4);
  return -1;
}
std::list<Node> parsedFbx(const std::string& file) {
  int version = 0;
  return detail::fbx::parseBinary(file, readFile(file), version);
}

}  // namespace

TEST(ExportPreset, UnknownNamesAndAnotherFormatAreRefusedSayingWhatToUse) {
  EXPECT_EQ(exportPresetNames(), "web, unreal, unity, godot, blender");
  try {
    (void)exportPreset("webgl");
    ADD_FAILURE() << "an unknown preset was taken";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("webgl"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("web, unreal, unity, godot, blender"), std::string::npos);
  }
  try {
    (void)presetOptionsFor("unreal", "out/head.glb");
    ADD_FAILURE() << "the unreal preset took a .glb";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'out/head.fbx'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)presetOptionsFor("web", "HEAD.GLB"));
  for (const ExportPreset& p : exportPresets()) EXPECT_NO_THROW((void)presetOptionsFor(p.name, "head." + p.format)) << p.name;
}

// web: metres, 16-bit positions under the node's scale, 8-bit normals, sparse offsets with normals,
// no Mien vertex ids; about a third of the default file, and the shapes read back within a step.
TEST(ExportPreset, WebIsQuantizedSparseInMetresWithShapeNormals) {
  test::TempDir dir;
  const Scene s = unriggedHead();
  const ExportOptions web = presetOptionsFor("web", "head.glb");
  const ExportResult plain = exportScene(s, dir.file("plain.glb"));
  const ExportResult written = exportScene(s, dir.file("web.glb"), web);
  EXPECT_LT(static_cast<double>(written.bytes), 0.7 * static_cast<double>(plain.bytes))
      << written.bytes << " against " << plain.bytes;
  const json j = glbJson(dir.file("web.glb"));
  EXPECT_EQ(j["extensionsRequired"], json::array({"KHR_mesh_quantization"}));
  const json& prim = j["meshes"][0]["primitives"][0];
  EXPECT_EQ(accessorOf(j, prim["attributes"], "POSITION")["componentType"], 5122);  // SHORT
  EXPECT_EQ(accessorOf(j, prim["attributes"], "NORMAL")["componentType"], 5120);    // BYTE
  EXPECT_TRUE(accessorOf(j, prim["attributes"], "NORMAL")["normalized"].get<bool>());
  EXPECT_FALSE(prim["attributes"].contains("_MIEN_VERTEX"));
  ASSERT_EQ(prim["targets"].size(), s.meshes[0].morphTargets.size());
  for (const json& t : prim["targets"]) {
    EXPECT_TRUE(t.contains("NORMAL"));
    EXPECT_TRUE(j["accessors"][t["POSITION"].get<int>()].contains("sparse"));
  }
  // The node turns the integers back into metres: a step of 1/65,534 of the widest extent.
  const MeshPart& head = s.meshes[0];
  const Vec3 extent = head.positions.colwise().maxCoeff() - head.positions.colwise().minCoeff();
  const double step = j["nodes"][j["scenes"][0]["nodes"][0].get<int>()]["scale"][0];
  EXPECT_NEAR(step, 0.01 * extent.maxCoeff() / 65534.0, 0.01 * extent.maxCoeff() / 65534.0 * 0.5);
  EXPECT_TRUE(checkExport(s, dir.file("web.glb"), web).ok) << checkExport(s, dir.file("web.glb"), web).summary;
  const Scene back = importScene(dir.file("web.glb")).scene;
  ASSERT_EQ(back.meshes[0].morphTargets.size(), head.morphTargets.size());
  for (size_t k = 0; k < head.morphTargets.size(); ++k)
    EXPECT_NEAR(back.meshes[0].morphTargets[k].deltas.cwiseAbs().maxCoeff(),
                0.01 * head.morphTargets[k].deltas.cwiseAbs().maxCoeff(), step)
        << head.morphTargets[k].name;
  EXPECT_EQ(back.meshes[0].morphTargets[0].name, head.morphTargets[0].name);  // ARKit-style names stay
}

// Skinned meshes keep float positions (glTF ignores their node's transform); their weights are
// 16-bit fractions summing to exactly one.
TEST(ExportPreset, WebKeepsSkinnedPositionsFloatAndWeightsSumToOne) {
  test::TempDir dir;
  const Scene s = test::riggedColumn();
  exportScene(s, dir.file("rig.glb"), presetOptionsFor("web", "rig.glb"));
  const json j = glbJson(dir.file("rig.glb"));
  const json& attributes = j["meshes"][0]["primitives"][0]["attributes"];
  EXPECT_EQ(accessorOf(j, attributes, "POSITION")["componentType"], 5126);   // FLOAT
  EXPECT_EQ(accessorOf(j, attributes, "WEIGHTS_0")["componentType"], 5123);  // UNSIGNED_SHORT
  EXPECT_EQ(accessorOf(j, attributes, "JOINTS_0")["componentType"], 5121);   // UNSIGNED_BYTE
  const Scene back = importScene(dir.file("rig.glb")).scene;
  const SkinWeights& w = back.meshes[0].skin;
  for (int v = 0; v < back.meshes[0].vertexCount(); ++v) {
    double sum = 0;
    for (int k = w.offsets[static_cast<size_t>(v)]; k < w.offsets[static_cast<size_t>(v) + 1]; ++k)
      sum += w.weights[static_cast<size_t>(k)];
    EXPECT_NEAR(sum, 1.0, 1e-6) << v;
  }
  EXPECT_NEAR(back.bounds().diagonal(), 0.01 * s.bounds().diagonal(), 1e-6 * s.bounds().diagonal());
}

// unreal and blender keep 8 influences (glTF: a second JOINTS/WEIGHTS set), unity, godot and web 4.
TEST(ExportPreset, InfluencesPerVertexAreThePresets) {
  test::TempDir dir;
  const Scene s = test::riggedColumnWithSevenInfluences();
  for (const ExportPreset& p : exportPresets()) {
    const std::string file = dir.file(p.name + "." + p.format);
    exportScene(s, file, p.options);
    const Scene back = importScene(file).scene;
    const SkinWeights& w = back.meshes[0].skin;
    const int expected = p.options.maxInfluences == 8 ? 7 : 4;
    for (int v = 0; v < s.meshes[0].vertexCount(); ++v) {
      ASSERT_EQ(w.offsets[static_cast<size_t>(v) + 1] - w.offsets[static_cast<size_t>(v)], expected) << p.name;
      // The strongest are kept (joints 6, 5, 4 and 3 at four), by name: a reader may order joints its own way.
      for (int k = w.offsets[static_cast<size_t>(v)]; k < w.offsets[static_cast<size_t>(v) + 1]; ++k)
        EXPECT_GE(s.skeleton.find(back.skeleton.joints[static_cast<size_t>(w.joints[static_cast<size_t>(k)])].name), 7 - expected)
            << p.name;
    }
    if (p.format == "glb") {
      EXPECT_EQ(glbJson(file)["meshes"][0]["primitives"][0]["attributes"].contains("JOINTS_1"), expected == 7) << p.name;
    }
  }
}

// Engine names: ASCII letters, digits, _ and -, unique among nodes; corrective rules follow the
// renamed shapes; ARKit names pass unchanged; the report says what was renamed.
TEST(ExportPreset, EngineNamesAreAsciiAndNoMeshIsNamedLikeABone) {
  test::TempDir dir;
  Scene s = test::riggedColumn();
  s.skeleton.joints[1].name = "jaw.L";
  s.meshes[0].name = "root";  // like the root bone
  MeshPart& m = s.meshes[0];
  m.morphTargets[0].name = "eyeBlinkLeft";
  m.morphTargets.push_back({"smile:wide", m.morphTargets[0].deltas});
  m.morphTargets.push_back({"smile wide", m.morphTargets[0].deltas});
  m.combinations.push_back({"smile wide", {"eyeBlinkLeft", "smile:wide"}});
  s.animations[0].name = "bend/1";
  for (MorphChannel& c : s.animations[0].morphChannels) c.weights.conservativeResize(Eigen::NoChange, 3);
  for (MorphChannel& c : s.animations[0].morphChannels) c.weights.rightCols(2).setZero();
  const ExportResult r = exportScene(s, dir.file("names.glb"), presetOptionsFor("godot", "names.glb"));
  const json j = glbJson(dir.file("names.glb"));
  std::set<std::string> nodes;
  for (const json& n : j["nodes"]) {
    const std::string name = n.value("name", "");
    EXPECT_TRUE(nodes.insert(name).second) << "two nodes are called " << name;
    for (const char c : name) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') << name;
  }
  EXPECT_TRUE(nodes.count("jaw_L"));
  EXPECT_TRUE(nodes.count("root_mesh"));
  const json& extras = j["meshes"][0]["extras"];
  EXPECT_EQ(extras["targetNames"], json::array({"eyeBlinkLeft", "smile_wide", "smile_wide_"}));
  EXPECT_EQ(extras["mienCombinations"][0]["target"], "smile_wide_");
  EXPECT_EQ(extras["mienCombinations"][0]["drivers"], json::array({"eyeBlinkLeft", "smile_wide"}));
  EXPECT_EQ(j["animations"][0]["name"], "bend_1");
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.front().find("'jaw.L' -> 'jaw_L'"), std::string::npos) << r.warnings.front();
  // Without the rule, names are written as they are.
  exportScene(s, dir.file("kept.glb"));
  EXPECT_EQ(glbJson(dir.file("kept.glb"))["meshes"][0]["extras"]["targetNames"][1], "smile:wide");
}

// unreal and unity: FBX in centimetres with Maya's axes declared, Mien's triangles, and each shape's
// normal offsets; read back with every vertex in place.
TEST(ExportPreset, UnrealAndUnityAreTrianglesWithShapeNormalsInCentimetres) {
  test::TempDir dir;
  const Scene s = unriggedHead();
  ASSERT_GT(s.meshes[0].faces.corners(), 3 * s.meshes[0].faces.size());  // quads
  for (const char* name : {"unreal", "unity"}) {
    const std::string file = dir.file(std::string(name) + ".fbx");
    const ExportOptions o = presetOptionsFor(name, file);
    exportScene(s, file, o);
    const std::list<Node> top = parsedFbx(file);
    EXPECT_EQ(globalSetting(top, "UpAxis"), 1) << name;
    EXPECT_EQ(globalSetting(top, "FrontAxis"), 2) << name;
    EXPECT_EQ(globalSetting(top, "UnitScaleFactor"), 1) << name;
    bool sawShapeNormals = false;
    for (const Node& o2 : record(top, "Objects")->children) {
      if (o2.name != "Geometry") continue;
      if (o2.text(2) == "Mesh") {
        const auto pvi = o2.integers("PolygonVertexIndex");
        for (size_t k = 0; k < pvi.size(); ++k) ASSERT_EQ(pvi[k] < 0, k % 3 == 2) << name << ": not triangles";
        // Smoothing groups, one per polygon (Unreal warns about a file without them).
        const Node* smoothing = record(o2.children, "LayerElementSmoothing");
        ASSERT_NE(smoothing, nullptr) << name;
        EXPECT_EQ(smoothing->integers("Smoothing").size(), pvi.size() / 3) << name;
      } else if (o2.text(2) == "Shape") {
        for (double n : o2.doubles("Normals")) sawShapeNormals |= n != 0.0;
      }
    }
    EXPECT_TRUE(sawShapeNormals) << name;
    const Scene back = importScene(file).scene;
    ASSERT_EQ(back.meshes.size(), s.meshes.size());
    EXPECT_EQ(back.meshes[0].vertexCount(), s.meshes[0].vertexCount());
    EXPECT_EQ(back.meshes[0].faces.corners(), 3 * back.meshes[0].faces.size());
    EXPECT_TRUE(checkExport(s, file, o).ok) << name << ": " << checkExport(s, file, o).summary;
  }
}

// The engine presets' FBX read by Assimp (what many engine pipelines and converters use): every mesh
// with its vertices, its blend shapes by name with their normals, its bones and the clips.
TEST(ExportPreset, AssimpReadsTheEnginePresetsFbx) {
  test::TempDir dir;
  Scene s = test::riggedColumn();
  s.meshes[0].morphTargets[0].name = "jawOpen";
  for (const char* name : {"unreal", "unity"}) {
    const std::string file = dir.file(std::string(name) + ".fbx");
    exportScene(s, file, presetOptionsFor(name, file));
    Assimp::Importer importer;
    const aiScene* read = importer.ReadFile(file, aiProcess_ValidateDataStructure);
    ASSERT_NE(read, nullptr) << name << ": " << importer.GetErrorString();
    ASSERT_EQ(read->mNumMeshes, 1u) << name;
    const aiMesh* mesh = read->mMeshes[0];
    EXPECT_EQ(mesh->mNumFaces, static_cast<unsigned>(s.meshes[0].faces.triangulate().rows())) << name;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) ASSERT_EQ(mesh->mFaces[f].mNumIndices, 3u) << name;
    ASSERT_EQ(mesh->mNumAnimMeshes, 1u) << name;
    EXPECT_STREQ(mesh->mAnimMeshes[0]->mName.C_Str(), "jawOpen") << name;
    EXPECT_NE(mesh->mAnimMeshes[0]->mNormals, nullptr) << name;
    EXPECT_EQ(mesh->mNumBones, 3u) << name;
    EXPECT_GE(read->mNumAnimations, 1u) << name;
  }
}

// A Z-up FBX says so (3ds Max's axes: Z up, -Y front), and reads back upright.
TEST(ExportPreset, ZUpFbxDeclaresItsAxes) {
  test::TempDir dir;
  const Scene s = unriggedHead();
  ExportOptions z;
  z.upAxis = UpAxis::Z;
  exportScene(s, dir.file("z.fbx"), z);
  const std::list<Node> top = parsedFbx(dir.file("z.fbx"));
  EXPECT_EQ(globalSetting(top, "UpAxis"), 2);
  EXPECT_EQ(globalSetting(top, "FrontAxis"), 1);
  EXPECT_EQ(globalSetting(top, "FrontAxisSign"), -1);
  const Box3 back = importScene(dir.file("z.fbx")).scene.bounds(), orig = s.bounds();
  EXPECT_LT((back.min - orig.min).norm(), 1e-6 * orig.diagonal());
  EXPECT_LT((back.max - orig.max).norm(), 1e-6 * orig.diagonal());
}

// More blend shapes than the client shows at once (three.js: 256) are written, with a warning.
TEST(ExportPreset, MoreShapesThanTheClientTakesAreWarnedAbout) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(test::gridQuads(4, "face"));
  for (int k = 0; k < 257; ++k) {
    MorphTarget t{"shape" + std::to_string(k), MatrixX3d::Zero(s.meshes[0].vertexCount(), 3)};
    t.deltas(k % s.meshes[0].vertexCount(), 2) = 0.1;
    s.meshes[0].morphTargets.push_back(t);
  }
  const ExportResult r = exportScene(s, dir.file("many.glb"), presetOptionsFor("web", "many.glb"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("257 blend shapes, more than the 256"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(importScene(dir.file("many.glb")).scene.meshes[0].morphTargets.size(), 257u);
  s.meshes[0].morphTargets.pop_back();
  EXPECT_TRUE(exportScene(s, dir.file("enough.glb"), presetOptionsFor("web", "enough.glb")).warnings.empty());
}

}  // namespace mien
