// Real head meshes from ../shared/data (registered only when the folder exists).
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/mesh/cleanup.h"
#include "core/mesh/face_mesh.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mien {

namespace {
// The i-th `v` line of an OBJ, parsed independently of Mien's reader.
Vec3 objVertexLine(const std::string& path, int index) {
  std::istringstream in(readFile(path));
  std::string line;
  int seen = 0;
  while (std::getline(in, line))
    if (line.rfind("v ", 0) == 0 && seen++ == index) {
      std::istringstream l(line.substr(2));
      Vec3 v;
      l >> v.x() >> v.y() >> v.z();
      return v;
    }
  return Vec3::Constant(std::nan(""));
}
}  // namespace

TEST(RealMesh, IctNeutralKeepsVertexIdentityAndQuads) {
  const std::string p = test::sharedData("ict-facekit/generic_neutral_mesh.obj");
  const ImportResult r = importScene(p);
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const MeshPart& m = r.scene.meshes[0];
  EXPECT_EQ(m.vertexCount(), 26719);
  EXPECT_EQ(m.faces.size(), 26384);
  int quads = 0, tris = 0;
  for (int f = 0; f < m.faces.size(); ++f) (m.faces.faceSize(f) == 4 ? quads : tris) += 1;
  EXPECT_EQ(quads, 25836);
  EXPECT_EQ(tris, 548);
  for (int i : {0, 9408, 11247, 21451, 26718}) EXPECT_EQ(Vec3(m.positions.row(i)), objVertexLine(p, i)) << i;
  EXPECT_EQ(m.cornerUVs.rows(), m.faces.corners());
  const FaceMesh fm(m.positions, m.faces);
  EXPECT_GT(fm.meanEdgeLength(), 0.0);
}

TEST(RealMesh, IctHasDanglingPartsTheCleanupFinds) {
  const ImportResult r = importScene(test::sharedData("ict-facekit/generic_neutral_mesh.obj"));
  const MeshPart& m = r.scene.meshes[0];
  const CleanupReport rep = inspectMesh(m.positions, m.faces);
  EXPECT_GT(rep.components, 10);  // eyeballs, teeth, lashes, ... are separate pieces
  EXPECT_GT(rep.danglingComponents, 0);
  const CleanupResult c = cleanMesh(m.positions, m.faces);
  EXPECT_LT(c.positions.rows(), m.vertexCount());
  EXPECT_GT(c.positions.rows(), 9409);  // the face (0-9408) stays
  for (int v = 0; v < 9409; v += 97) EXPECT_GE(c.oldToNew[static_cast<size_t>(v)], 0);
}

TEST(RealMesh, IctExpressionsShareTopology) {
  const ImportResult n = importScene(test::sharedData("ict-facekit/generic_neutral_mesh.obj"));
  const ImportResult j = importScene(test::sharedData("ict-facekit/jawOpen.obj"));
  EXPECT_EQ(n.scene.meshes[0].faces, j.scene.meshes[0].faces);
  EXPECT_GT((n.scene.meshes[0].positions - j.scene.meshes[0].positions).rowwise().norm().maxCoeff(), 0.5);
}

TEST(RealMesh, OtherHeadsLoad) {
  const std::pair<const char*, int> files[] = {{"facecap/facecap_head_neutral.obj", 2694},
                                               {"leeperrysmith/LeePerrySmith.obj", 8838},
                                               {"mediapipe-canonical/canonical_face_model.obj", 468}};
  for (const auto& [f, n] : files) {
    const ImportResult r = importScene(test::sharedData(f));
    EXPECT_EQ(r.scene.meshes[0].vertexCount(), n) << f;
  }
}

TEST(RealMesh, IctRoundTripsThroughGlbWithIdentity) {
  test::TempDir dir;
  const ImportResult r = importScene(test::sharedData("ict-facekit/generic_neutral_mesh.obj"));
  exportScene(r.scene, dir.file("ict.glb"));
  const ImportResult back = importScene(dir.file("ict.glb"));
  const MeshPart& a = r.scene.meshes[0];
  const MeshPart& b = back.scene.meshes[0];
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  EXPECT_LE((a.positions - b.positions).cwiseAbs().maxCoeff(), 1e-6 * r.scene.bounds().diagonal());
  EXPECT_EQ(a.faces.triangulate(), b.faces.triangulate());
}

}  // namespace mien
