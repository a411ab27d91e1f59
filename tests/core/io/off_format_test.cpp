// OFF read by Mien: vertex i is the i-th vertex line, and a face that names no vertex of the file, or
// has too few corners, is refused with its line (Assimp clamped and padded them in silence).
#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

namespace mien {

TEST(OffFormat, TheFormsOtherToolsWriteAreRead) {
  test::TempDir dir;
  const std::string p = dir.file("quad.off");
  // A comment, the counts on the magic's line, a quad and a triangle, a face colour.
  test::writeText(p, "# made by hand\nOFF 5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2 255 0 0\n");
  MeshPart m = importScene(p).scene.meshes.at(0);
  EXPECT_EQ(m.vertexCount(), 5);
  ASSERT_EQ(m.faces.size(), 2);
  EXPECT_EQ(m.faces.faceSize(0), 4);
  EXPECT_EQ(m.faces.face(1)[1], 4);
  EXPECT_EQ(m.positions.row(4), Eigen::RowVector3d(2, 0, 0));
  // COFF (vertex colours), NOFF (normals) and STOFF (texture coordinates), a byte-order mark, CRLF.
  test::writeText(p,
                  "\xEF\xBB\xBF"
                  "COFF\r\n3 1 3\r\n0 0 0 1 0 0 1\r\n1 0 0 0 1 0 1\r\n0 1 0 0 0 1 1\r\n3 0 1 2\r\n");
  EXPECT_EQ(importScene(p).scene.meshes.at(0).vertexCount(), 3);
  test::writeText(p, "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(importScene(p).scene.meshes.at(0).positions.row(1), Eigen::RowVector3d(1, 0, 0));
  test::writeText(p, "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n");
  m = importScene(p).scene.meshes.at(0);
  ASSERT_EQ(m.cornerUVs.rows(), 3);
  EXPECT_EQ(m.cornerUVs.row(2), Eigen::RowVector2d(0, 1));
}

TEST(OffFormat, DamagedFilesAreRefusedWithTheirLine) {
  test::TempDir dir;
  const std::string p = dir.file("bad.off");
  const std::pair<const char*, const char*> cases[] = {
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "line 6: a face corner is vertex 7, not one of the file's 3"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "vertex -1"},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 2\n", "the face has 3 of its 4 corners"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "a face has 2 corners"},
      {"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends after 1 of its 2 faces"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: a vertex needs three numbers"},
      {"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "not a finite number"},
      {"OFF\n3 1 0\n0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n", "not a finite number"},
      {"OFF\n900000000 1 0\n0 0 0\n", "more than the limit"},
      {"OFF\n9000 1 0\n0 0 0\n", "more than the file holds"},
      {"4OFF\n3 1 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n", "only three-dimensional"},
      {"nOFF 2\n3 1 0\n0 0\n1 0\n0 1\n3 0 1 2\n", "dimension 3"},
      {"PLY\n3 1 0\n", "no 'OFF' magic"},
      {"OFF\n", "no vertex and face counts"},
  };
  for (const auto& [text, says] : cases) {
    test::writeText(p, text);
    try {
      (void)importScene(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.off"), std::string::npos) << e.what();
    }
  }
}

}  // namespace mien
