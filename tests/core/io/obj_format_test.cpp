#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

namespace mien {

TEST(ObjFormat, VertexIdentityPolygonsAndCornerUVs) {
  test::TempDir dir;
  const std::string p = dir.file("q.obj");
  test::writeText(p,
                  "# comment\nmtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl skin\ns 1\n"
                  "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/2 5/1 -3/3\n");
  const ImportResult r = importScene(p);
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const MeshPart& m = r.scene.meshes[0];
  EXPECT_EQ(m.vertexCount(), 5);
  EXPECT_EQ(m.faces.size(), 2);
  EXPECT_EQ(m.faces.faceSize(0), 4);
  EXPECT_EQ(m.faces.face(1)[0], 1);  // -4 of 5 = vertex 2 (1-based) = index 1
  EXPECT_EQ(m.faces.face(1)[2], 2);
  ASSERT_EQ(m.cornerUVs.rows(), 7);
  EXPECT_EQ(m.cornerUVs.row(2), Eigen::RowVector2d(1, 1));
  EXPECT_EQ(m.cornerUVs.row(4), Eigen::RowVector2d(1, 0));
  ASSERT_EQ(m.cornerNormals.rows(), 7);
  EXPECT_TRUE(m.cornerNormals.row(0).isApprox(Eigen::RowVector3d(0, 0, 1)));
}

TEST(ObjFormat, MalformedLinesNameTheLine) {
  test::TempDir dir;
  const std::string p = dir.file("bad.obj");
  const std::pair<const char*, const char*> cases[] = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "line 4"},
      {"v 0 0 0\nv 1 0\n", "line 2"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "fewer than 3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "line 4"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/5 2/1 3/1\n", "texture"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"},
      {"# only a comment\n", "no vertices"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "does not exist"},
  };
  for (const auto& [text, expect] : cases) {
    test::writeText(p, text);
    try {
      (void)importScene(p);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos);
    }
  }
}

TEST(ObjFormat, NanCoordinatesAreRefused) {
  test::TempDir dir;
  test::writeText(dir.file("n.obj"), "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THROW(importScene(dir.file("n.obj")), IoError);
}

TEST(ObjFormat, WriteReadRoundTripKeepsEverythingObjHolds) {
  test::TempDir dir;
  Scene s;
  s.meshes.push_back(test::gridQuads(3));
  s.meshes[0].positions(5, 2) = 0.123456789012345;
  const ExportResult w = exportScene(s, dir.file("g.obj"));
  EXPECT_TRUE(w.warnings.empty());
  const ImportResult r = importScene(dir.file("g.obj"));
  const MeshPart& m = r.scene.meshes[0];
  EXPECT_EQ(m.positions, s.meshes[0].positions);  // shortest round-trip number form: exact
  EXPECT_EQ(m.faces, s.meshes[0].faces);
  EXPECT_EQ(m.cornerUVs, s.meshes[0].cornerUVs);
}

TEST(ObjFormat, WarnsAboutWhatItCannotHold) {
  test::TempDir dir;
  const ExportResult w = exportScene(test::riggedColumn(), dir.file("c.obj"));
  EXPECT_GE(w.warnings.size(), 3u);  // morph targets, skin, animation
}

}  // namespace mien

namespace mien {

// Valid OBJ the way other tools write it: a UTF-8 byte-order mark, lines continued with a backslash,
// numbers too small for a normal double (denormals, and below) read as their nearest value.
TEST(ObjFormat, ByteOrderMarkContinuationsAndDenormalsAreRead) {
  test::TempDir dir;
  const std::string p = dir.file("unusual.obj");
  test::writeText(p,
                  "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 \\\n 0\nv 0 1 4.9e-324\nv 1 1 1e-400\n"
                  "f 1 2 \\\r\n  3 \\\n 4\n");
  const ImportResult r = importScene(p);
  const MeshPart& m = r.scene.meshes.at(0);
  ASSERT_EQ(m.vertexCount(), 4);  // the first vertex is not lost to the mark
  EXPECT_EQ(m.positions.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_GT(m.positions(2, 2), 0.0);  // the smallest denormal, as written
  EXPECT_LT(m.positions(2, 2), 1e-300);
  EXPECT_EQ(m.positions(3, 2), 0.0);
  ASSERT_EQ(m.faces.size(), 1);
  EXPECT_EQ(m.faces.faceSize(0), 4);  // one face over three lines
  EXPECT_EQ(m.faces.face(0)[3], 3);
}

// A number past the range of a double, or NaN anywhere (positions, texture coordinates, normals), is
// refused with its line.
TEST(ObjFormat, NumbersThatAreNotFiniteNameTheirLine) {
  test::TempDir dir;
  const std::string p = dir.file("inf.obj");
  const std::pair<const char*, const char*> cases[] = {
      {"v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex coordinate is not a finite number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt nan 0\nf 1/1 2/1 3/1\n", "line 4: texture coordinate is not a finite number"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 -inf 0\nf 1//1 2//1 3//1\n", "line 4: normal is not a finite number"},
  };
  for (const auto& [text, message] : cases) {
    test::writeText(p, text);
    try {
      (void)importScene(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace mien
