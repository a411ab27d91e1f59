#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "core/spatial/point_index.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstring>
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
  const unsigned char magic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e, 0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
  EXPECT_EQ(std::memcmp(bytes.data() + bytes.size() - 16, magic, 16), 0);
  // Writing the same scene twice gives the same bytes.
  exportScene(makeSampleHead().scene, dir.file("h2.fbx"));
  EXPECT_EQ(readFile(dir.file("h2.fbx")), bytes);
}

TEST(FbxFormat, ReadsBackWithMeshesMorphsSkeletonAndAnimation) {
  test::TempDir dir;
  const SampleHead head = makeSampleHead();
  exportScene(head.scene, dir.file("h.fbx"));
  const ImportResult r = importScene(dir.file("h.fbx"));
  ASSERT_EQ(r.scene.meshes.size(), 3u);
  const MeshPart& a = head.scene.meshes[0];
  const MeshPart* b = nullptr;
  for (const auto& m : r.scene.meshes)
    if (m.name == "head") b = &m;
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->faces.size(), a.faces.size());  // quads stay quads
  std::vector<std::string> names;
  for (const auto& t : b->morphTargets) names.push_back(t.name);
  std::vector<std::string> want;
  for (const auto& t : a.morphTargets) want.push_back(t.name);
  EXPECT_EQ(names, want);
  // The reader splits vertices at UV seams; every position it has must be one of ours and back.
  const double tol = 1e-6 * head.scene.bounds().diagonal();
  std::vector<double> d;
  (void)PointIndex(a.positions).nearest(b->positions, &d);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), tol);
  (void)PointIndex(b->positions).nearest(a.positions, &d);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), tol);
  std::set<std::string> bones;
  for (const auto& j : r.scene.skeleton.joints) bones.insert(j.name);
  for (const auto& j : head.scene.skeleton.joints) EXPECT_TRUE(bones.count(j.name)) << j.name;
  ASSERT_FALSE(r.scene.animations.empty());
  EXPECT_NEAR(r.scene.animations[0].duration(), 2.0, 1e-3);
  EXPECT_FALSE(b->skin.empty());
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
