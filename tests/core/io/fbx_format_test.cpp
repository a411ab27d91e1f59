#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/fbx_nodes.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/spatial/point_index.h"
#include "core/tears/tear_bake.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>

namespace mien {

namespace {
// Walks the node records of an FBX 7.x binary file, checking that every end offset lies inside
// its parent and that nested lists close with the 13-byte terminator. Returns the top-level names.
struct FbxWalker {
  const std::string& bytes;
  std::uint32_t u32(size_t at) const {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  }
  // Reads the records in [at, end); returns their names.
  std::vector<std::string> records(size_t at, size_t end, int depth) const {
    std::vector<std::string> names;
    while (at + 13 <= end) {
      const std::uint32_t recordEnd = u32(at), props = u32(at + 4), propLen = u32(at + 8);
      if (recordEnd == 0) {  // terminator
        EXPECT_EQ(bytes.compare(at, 13, std::string(13, '\0')), 0);
        return names;
      }
      EXPECT_LE(recordEnd, end) << "record at " << at << " overruns its parent";
      EXPECT_GT(recordEnd, at);
      const auto nameLen = static_cast<unsigned char>(bytes[at + 12]);
      names.emplace_back(bytes.substr(at + 13, nameLen));
      const size_t childStart = at + 13 + nameLen + propLen;
      EXPECT_LE(childStart, recordEnd);
      (void)props;
      if (childStart < recordEnd && depth < 64) records(childStart, recordEnd, depth + 1);
      at = recordEnd;
    }
    return names;
  }
};
}  // namespace

TEST(FbxFormat, BinaryContainerIsWellFormed) {
  test::TempDir dir;
  exportScene(makeSampleHead().scene, dir.file("h.fbx"));
  const std::string bytes = readFile(dir.file("h.fbx"));
  ASSERT_GT(bytes.size(), 27u + 160u);
  EXPECT_EQ(bytes.compare(0, 23, std::string("Kaydara FBX Binary  \0\x1a\0", 23)), 0);
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 23, 4);
  EXPECT_EQ(version, 7400u);
  const FbxWalker w{bytes};
  const auto top = w.records(27, bytes.size(), 0);
  for (const char* n : {"FBXHeaderExtension", "FileId", "GlobalSettings", "Documents", "Definitions", "Objects", "Connections"})
    EXPECT_NE(std::find(top.begin(), top.end(), n), top.end()) << n;
  // The footer ends with the fixed 16-byte magic.
  const unsigned char magic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                   0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
  EXPECT_EQ(std::memcmp(bytes.data() + bytes.size() - 16, magic, 16), 0);
  // Writing the same scene twice gives the same bytes.
  exportScene(makeSampleHead().scene, dir.file("h2.fbx"));
  EXPECT_EQ(readFile(dir.file("h2.fbx")), bytes);
}

TEST(FbxFormat, RoundTripKeepsVerticesPolygonsMorphsSkinAndAnimation) {
  test::TempDir dir;
  const SampleHead head = makeSampleHead();
  exportScene(head.scene, dir.file("h.fbx"));
  const ImportResult r = importScene(dir.file("h.fbx"));
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(r.scene.meshes.size(), head.scene.meshes.size());
  const double tol = 1e-6 * head.scene.bounds().diagonal();
  for (size_t i = 0; i < head.scene.meshes.size(); ++i) {
    const MeshPart& a = head.scene.meshes[i];
    const MeshPart& b = r.scene.meshes[i];
    EXPECT_EQ(b.name, a.name);
    ASSERT_EQ(b.vertexCount(), a.vertexCount()) << a.name;  // control point i = vertex i
    EXPECT_LE((a.positions - b.positions).cwiseAbs().maxCoeff(), tol);
    EXPECT_EQ(b.faces, a.faces);  // quads stay quads, in order
    if (a.cornerUVs.rows() > 0) {
      EXPECT_LE((a.cornerUVs - b.cornerUVs).cwiseAbs().maxCoeff(), 1e-12);
    }
    ASSERT_EQ(b.morphTargets.size(), a.morphTargets.size());
    for (size_t t = 0; t < a.morphTargets.size(); ++t) {
      EXPECT_EQ(b.morphTargets[t].name, a.morphTargets[t].name);
      EXPECT_LE((a.morphTargets[t].deltas - b.morphTargets[t].deltas).cwiseAbs().maxCoeff(), tol);
    }
    ASSERT_FALSE(b.skin.empty());
    for (int v = 0; v < a.vertexCount(); v += 7) {
      std::map<int, double> wa, wb;
      double sa = 0;
      for (int k = a.skin.offsets[static_cast<size_t>(v)]; k < a.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
        sa += a.skin.weights[static_cast<size_t>(k)];
      for (int k = a.skin.offsets[static_cast<size_t>(v)]; k < a.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
        wa[a.skin.joints[static_cast<size_t>(k)]] += a.skin.weights[static_cast<size_t>(k)] / sa;
      for (int k = b.skin.offsets[static_cast<size_t>(v)]; k < b.skin.offsets[static_cast<size_t>(v) + 1]; ++k)
        wb[b.skin.joints[static_cast<size_t>(k)]] += b.skin.weights[static_cast<size_t>(k)];
      ASSERT_EQ(wa.size(), wb.size()) << v;
      for (const auto& [j, w] : wa) EXPECT_NEAR(wb[j], w, 1e-6);
    }
  }
  ASSERT_EQ(r.scene.skeleton.joints.size(), head.scene.skeleton.joints.size());
  const auto ga = head.scene.skeleton.globalBind(), gb = r.scene.skeleton.globalBind();
  for (size_t j = 0; j < ga.size(); ++j) {
    EXPECT_EQ(r.scene.skeleton.joints[j].name, head.scene.skeleton.joints[j].name);
    EXPECT_TRUE(gb[j].matrix().isApprox(ga[j].matrix(), 1e-9)) << j;
  }
  ASSERT_EQ(r.scene.animations.size(), 1u);
  const Animation& a = head.scene.animations[0];
  const Animation& b = r.scene.animations[0];
  EXPECT_EQ(b.name, a.name);
  EXPECT_NEAR(b.duration(), a.duration(), 1e-9);
  ASSERT_EQ(b.jointChannels.size(), a.jointChannels.size());
  for (size_t c = 0; c < a.jointChannels.size(); ++c) {
    const auto& ca = a.jointChannels[c];
    const auto& cb = b.jointChannels[c];
    EXPECT_EQ(cb.joint, ca.joint);
    ASSERT_EQ(cb.times.size(), ca.times.size());
    for (size_t k = 0; k < ca.times.size(); ++k)
      EXPECT_LT(cb.rotations[k].angularDistance(ca.rotations[k]), 1e-5) << c << " key " << k;  // float keys
  }
  ASSERT_EQ(b.morphChannels.size(), 1u);
  EXPECT_LE((b.morphChannels[0].weights - a.morphChannels[0].weights).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(FbxFormat, MaterialsComeBackAsTheirPhongFallback) {
  Scene s;
  s.meshes.push_back(test::gridQuads(3, "water"));
  s.meshes.push_back(test::gridQuads(2, "plain"));
  s.meshes.push_back(test::gridQuads(2, "skin"));
  const Material& w = s.meshes[0].material = tearWater();  // clear, glossy, refracting
  Material& k = s.meshes[2].material;
  k.name = "skin";
  k.baseColor = Eigen::Vector4d(0.8, 0.6, 0.5, 1.0);
  k.roughness = 0.7;
  test::TempDir dir;
  exportScene(s, dir.file("m.fbx"));
  const Scene back = importScene(dir.file("m.fbx")).scene;
  ASSERT_EQ(back.meshes.size(), 3u);
  std::map<std::string, Material> by;
  for (const MeshPart& m : back.meshes) by[m.name] = m.material;
  // The water: its colour and gloss; FBX holds no transmission, so it comes back see-through by alpha.
  EXPECT_EQ(by["water"].name, "tear_water");
  EXPECT_NEAR((by["water"].baseColor.head<3>() - w.baseColor.head<3>()).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_NEAR(by["water"].baseColor[3], 0.3, 1e-6);
  EXPECT_NEAR(by["water"].roughness, 0.04, 1e-6);
  EXPECT_EQ(by["water"].transmission, 0.0);
  // An opaque material stays opaque, with its roughness; a part without one stays without.
  EXPECT_EQ(by["skin"].name, "skin");
  EXPECT_NEAR(by["skin"].baseColor[3], 1.0, 1e-9);
  EXPECT_NEAR(by["skin"].roughness, 0.7, 1e-6);
  EXPECT_TRUE(by["plain"].empty());
}

TEST(FbxFormat, RiggedColumnBindPoseSurvives) {
  test::TempDir dir;
  const Scene s = test::riggedColumn();
  exportScene(s, dir.file("c.fbx"));
  const Scene r = importScene(dir.file("c.fbx")).scene;
  const int tip = r.skeleton.find("tip");
  ASSERT_GE(tip, 0);
  EXPECT_TRUE(r.skeleton.globalBind()[static_cast<size_t>(tip)].translation().isApprox(Vec3(0, 4, 0), 1e-6));
}

}  // namespace mien

namespace mien {

namespace {
using detail::fbx::Node;

Node* findRecord(std::list<Node>& nodes, const std::string& name) {
  for (Node& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}
// The first object record of `kind` whose name starts with `name`.
Node* findObject(std::list<Node>& top, const std::string& kind, const std::string& name = "") {
  for (Node& o : findRecord(top, "Objects")->children)
    if (o.name == kind && o.text(1).rfind(name, 0) == 0) return &o;
  return nullptr;
}
std::list<Node> parsed(const std::string& file) {
  int version = 0;
  return detail::fbx::parseBinary(file, readFile(file), version);
}
void expectRefused(const std::string& file, const std::string& says, const ImportOptions& o = {}) {
  try {
    (void)importScene(file, o);
    ADD_FAILURE() << file << " was read; it should say '" << says << "'";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}
}  // namespace

// A connection repeated counts once; a geometry used by many models counts once for each against
// the vertex limit, before anything is read.
TEST(FbxFormat, RepeatedConnectionsAndSharedGeometriesAreCountedBeforeReading) {
  test::TempDir dir;
  exportScene(test::riggedColumn(), dir.file("c.fbx"));
  std::list<Node> top = parsed(dir.file("c.fbx"));
  Node& connections = *findRecord(top, "Connections");
  const std::int64_t geometry = findObject(top, "Geometry")->id(0);
  const std::int64_t model = findObject(top, "Model", "column")->id(0);
  for (int k = 0; k < 5000; ++k) connections.add("C", std::string("OO"), geometry, model);
  writeFileAtomic(dir.file("repeated.fbx"), detail::fbx::encodeBinary(top));
  const Scene s = importScene(dir.file("repeated.fbx")).scene;
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].morphTargets.size(), 1u);
  // Ten more models share the geometry: 11 × 14 vertices, over a limit of 150.
  Node& objects = *findRecord(top, "Objects");
  for (std::int64_t k = 0; k < 10; ++k) {
    objects.add("Model", std::int64_t{900000 + k}, std::string("copy\x00\x01Model", 12), std::string("Mesh"));
    connections.add("C", std::string("OO"), geometry, std::int64_t{900000 + k});
  }
  writeFileAtomic(dir.file("shared.fbx"), detail::fbx::encodeBinary(top));
  ImportOptions o;
  o.maxVertices = 150;
  expectRefused(dir.file("shared.fbx"), "limit of 150 vertices", o);
  o.maxVertices = 154;  // at the limit it is read
  EXPECT_EQ(importScene(dir.file("shared.fbx"), o).scene.meshes.size(), 11u);
  o.maxShapeOffsets = 153;  // 154 offsets of the one shape
  expectRefused(dir.file("shared.fbx"), "limit of 153 vertex offsets", o);
}

// What a reader used to drop in silence is refused with the reason: a UV index past the end of the
// UVs, and two objects sharing one id.
TEST(FbxFormat, UvIndicesPastTheEndAndSharedIdsAreRefused) {
  test::TempDir dir;
  Scene s = test::riggedColumn();
  s.meshes[0].cornerUVs = Eigen::MatrixX2d::Constant(s.meshes[0].faces.corners(), 2, 0.5);
  exportScene(s, dir.file("c.fbx"));
  {
    std::list<Node> top = parsed(dir.file("c.fbx"));
    Node* uv = nullptr;
    for (Node& c : findObject(top, "Geometry")->children)
      if (c.name == "LayerElementUV") uv = &c;
    ASSERT_NE(uv, nullptr);
    for (Node& c : uv->children)
      if (c.name == "UVIndex") std::get<std::vector<std::int32_t>>(std::get<Node::Array>(c.props[0]))[3] = 100000;
    writeFileAtomic(dir.file("uv.fbx"), detail::fbx::encodeBinary(top));
    expectRefused(dir.file("uv.fbx"), "past the end");
  }
  {
    std::list<Node> top = parsed(dir.file("c.fbx"));
    findObject(top, "Model", "column")->props[0] = findObject(top, "Geometry")->id(0);
    writeFileAtomic(dir.file("ids.fbx"), detail::fbx::encodeBinary(top));
    expectRefused(dir.file("ids.fbx"), "share the id");
  }
}

// A skin bound in one pose and saved in another keeps its bind (the clusters' TransformLink): the
// rest pose is the bind and the saved pose comes back as the one-key clip "pose".
TEST(FbxFormat, TheBindOfTheClustersIsKeptAndTheSavedPoseIsAClip) {
  test::TempDir dir;
  Scene s = test::riggedColumn();
  s.animations.clear();
  exportScene(s, dir.file("c.fbx"));
  std::list<Node> top = parsed(dir.file("c.fbx"));
  Node* tip = findObject(top, "Model", "tip");
  ASSERT_NE(tip, nullptr);
  bool moved = false;
  for (Node& p70 : tip->children)
    if (p70.name == "Properties70")
      for (Node& p : p70.children)
        if (p.text(0) == "Lcl Translation") {
          p.props[5] = 3.0;  // y: saved 3 above its parent instead of 2
          moved = true;
        }
  ASSERT_TRUE(moved);
  writeFileAtomic(dir.file("posed.fbx"), detail::fbx::encodeBinary(top));
  const ImportResult r = importScene(dir.file("posed.fbx"));
  const int t = r.scene.skeleton.find("tip");
  ASSERT_GE(t, 0);
  EXPECT_TRUE(r.scene.skeleton.globalBind()[static_cast<size_t>(t)].translation().isApprox(Vec3(0, 4, 0), 1e-6));
  ASSERT_EQ(r.scene.animations.size(), 1u);
  EXPECT_EQ(r.scene.animations[0].name, "pose");
  EXPECT_TRUE(r.scene.animations[0].jointChannels.at(static_cast<size_t>(t)).translations.at(0).isApprox(Vec3(0, 3, 0), 1e-6));
}

}  // namespace mien
