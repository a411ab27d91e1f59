#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

namespace mien {

TEST(AssimpImport, PlyKeepsQuadsAndVertexCount) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(test::cubeQuads());
  exportScene(s, dir.file("c.ply"));
  const ImportResult r = importScene(dir.file("c.ply"));
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  EXPECT_EQ(r.scene.meshes[0].vertexCount(), 8);
  EXPECT_EQ(r.scene.meshes[0].faces.size(), 6);
  EXPECT_EQ(r.scene.meshes[0].faces.faceSize(0), 4);
  EXPECT_LE((r.scene.meshes[0].positions - s.meshes[0].positions).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(AssimpImport, StlTriangleSoupIsWelded) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(test::uvSphere(8, 12));
  exportScene(s, dir.file("s.stl"));
  const ImportResult r = importScene(dir.file("s.stl"));
  EXPECT_EQ(r.scene.meshes[0].faces.size(), s.meshes[0].faces.triangulate().rows());
  EXPECT_EQ(r.scene.meshes[0].vertexCount(), s.meshes[0].vertexCount());
}

TEST(AssimpImport, OffAndDaeAreRead) {
  test::TempDir dir;
  test::writeText(dir.file("t.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  const ImportResult off = importScene(dir.file("t.off"));
  EXPECT_EQ(off.scene.meshes[0].faces.size(), 2);
  Scene s;
  s.meshes.push_back(test::gridQuads(2));
  exportScene(s, dir.file("g.dae"));
  const ImportResult dae = importScene(dir.file("g.dae"));
  EXPECT_EQ(dae.scene.meshes[0].faces.size(), 4);
}

TEST(AssimpImport, GarbageIsAnIoError) {
  test::TempDir dir;
  for (const char* name : {"x.fbx", "x.dae", "x.ply", "x.stl", "x.off"}) {
    test::writeText(dir.file(name), "\x01\x02garbage that is no mesh at all\n");
    EXPECT_THROW(importScene(dir.file(name)), IoError) << name;
  }
}

}  // namespace mien
