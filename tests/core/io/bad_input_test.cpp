// Every file in tests/data/bad through the importer: a clear IoError naming the file, never a
// crash, a hang or another exception type.
#include "core/base/errors.h"
#include "core/base/rng.h"
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/sample/sample_head.h"
#include "tests/support/fixtures.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <typeinfo>

namespace mien {

TEST(BadInput, EveryCorpusFileIsRefusedCleanly) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::testData("bad"))) {
    const std::string p = e.path().string();
    if (e.is_directory() || e.path().extension() == ".md") continue;  // the subfolders hold other kinds of files
    ++count;
    try {
      (void)importScene(p);
      ADD_FAILURE() << "accepted: " << p;
    } catch (const IoError& err) {
      EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos) << err.what();
    } catch (const std::exception& err) {
      ADD_FAILURE() << p << ": wrong error type: " << err.what();
    }
  }
  EXPECT_GE(count, 15);
}

}  // namespace mien

namespace mien {

// Damaged copies of good files: every one is read or refused with an IoError, nothing else.
class Corruption : public ::testing::TestWithParam<std::string> {};

TEST_P(Corruption, FlippedAndTruncatedBytesGiveIoErrorsOnly) {
  test::TempDir dir;
  SampleHeadOptions o;
  o.vertices = 2000;
  exportScene(makeSampleHead(o).scene, dir.file("good." + GetParam()));
  const std::string good = readFile(dir.file("good." + GetParam()));
  Rng rng(7);
  const std::string bad = dir.file("bad." + GetParam());
  int refused = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::string bytes = good;
    if (trial % 3 == 0) {
      bytes.resize(static_cast<size_t>(rng.index(bytes.size())));
    } else {
      for (int k = 0; k < 1 + trial % 7; ++k) bytes[rng.index(bytes.size())] ^= static_cast<char>(1 + rng.index(255));
    }
    writeFileAtomic(bad, bytes);
    try {
      (void)importScene(bad);
    } catch (const IoError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(refused, 30);
}

INSTANTIATE_TEST_SUITE_P(Formats, Corruption, ::testing::Values("fbx", "glb", "obj", "ply"));

}  // namespace mien

namespace mien {

namespace {
// Expects `fn` to throw an IoError whose message names a limit.
template <typename F>
void expectLimitError(F&& fn, const std::string& what) {
  try {
    fn();
    ADD_FAILURE() << what << ": read although it is past the limit";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << what << ": " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << typeid(e).name() << ": " << e.what();
  }
}
}  // namespace

// The import limits (ImportOptions: file size and vertex count) hold for every format, with an
// error that names the limit; the same file reads with the default limits.
TEST(Limits, EveryFormatRefusesFilesPastTheVertexAndSizeLimits) {
  test::TempDir dir;
  SampleHeadOptions o;
  o.vertices = 2000;
  const Scene head = makeSampleHead(o).scene;
  for (const std::string& ext : exportFormats()) {
    const std::string path = dir.file("head." + ext);
    exportScene(head, path);
    ASSERT_GT(importScene(path).scene.totalVertices(), 1000) << ext;
    ImportOptions few;
    few.maxVertices = 500;
    expectLimitError([&] { (void)importScene(path, few); }, ext + " vertices");
    ImportOptions small;
    small.maxFileBytes = 1000;
    expectLimitError([&] { (void)importScene(path, small); }, ext + " bytes");
  }
}

// PLY, OFF and binary STL declare their counts up front: a count past the vertex limit is refused
// from the header, before anything is allocated for it.
TEST(Limits, DeclaredCountsPastTheVertexLimitAreRefusedFromTheHeader) {
  test::TempDir dir;
  ImportOptions o;
  o.maxVertices = 100;
  // Headers only: the body is missing, so without the header check the error would be a truncation.
  writeFileAtomic(dir.file("many.ply"),
                  "ply\nformat ascii 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\n"
                  "end_header\n0 0 0\n");
  expectLimitError([&] { (void)importScene(dir.file("many.ply"), o); }, "ply");
  std::string off = "OFF\n1000 1 0\n";
  off.append(8000, ' ');  // (not operator+: GCC 12 warns wrongly about the temporaries' bounds)
  writeFileAtomic(dir.file("many.off"), off);
  expectLimitError([&] { (void)importScene(dir.file("many.off"), o); }, "off");
  std::string stl(84 + 50 * 40, '\0');  // 40 triangles, 120 corners
  stl[80] = 40;
  writeFileAtomic(dir.file("many.stl"), stl);
  expectLimitError([&] { (void)importScene(dir.file("many.stl"), o); }, "stl");
}

// OFF headers are read the way Assimp reads them: comment lines first, the magic's prefixes, nOFF's
// coordinate count. A magic inside a comment is no magic (Assimp took the next numbers for counts).
TEST(Limits, OffHeadersAreReadTheWayAssimpReadsThem) {
  test::TempDir dir;
  for (const std::string& header : {std::string("# made by hand\nOFF # counts next\n# a comment\n3 1 0\n"),
                                    std::string("  NOFF\n3 1 0\n"), std::string("nOFF 3\n3 1 0\n")}) {
    const std::string normals = header.find("NOFF") != std::string::npos ? " 0 0 1" : "";
    std::string text = header;
    for (const char* v : {"0 0 0", "1 0 0", "0 1 0"}) text += std::string(v) + normals + "\n";
    text += "3 0 1 2\n";
    writeFileAtomic(dir.file("ok.off"), text);
    const ImportResult r = importScene(dir.file("ok.off"));
    ASSERT_EQ(r.scene.meshes.size(), 1u) << header;
    EXPECT_EQ(r.scene.meshes[0].vertexCount(), 3) << header;
  }
  writeFileAtomic(dir.file("comment.off"), "#OFF 3 1 0\n3000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  try {
    (void)importScene(dir.file("comment.off"));
    ADD_FAILURE() << "an OFF magic in a comment was taken";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'OFF' magic"), std::string::npos) << e.what();
  }
}

// COLLADA counts are read the way Assimp reads them (pugixml: leading spaces, a sign, hex): a data
// array's " 27" is a count (the file loads), a polygon list's " 4 " still needs four corner counts.
TEST(Limits, ColladaCountsAreReadTheWayAssimpReadsThem) {
  test::TempDir dir;
  std::string text = readFile(test::testData("bad/dae_array_count_zero.dae"));
  const std::string zero = "id=\"grid-normals-array\" count=\"0\"";
  ASSERT_NE(text.find(zero), std::string::npos);
  text.replace(text.find(zero), zero.size(), "id=\"grid-normals-array\" count=\" 27\"");
  writeFileAtomic(dir.file("spaced.dae"), text);
  EXPECT_EQ(importScene(dir.file("spaced.dae")).scene.meshes.at(0).vertexCount(), 9);
  try {
    (void)importScene(test::testData("bad/dae_polylist_count_with_spaces.dae"));
    ADD_FAILURE() << "a polygon list without corner counts was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("of 4 polygons has no <vcount>"), std::string::npos) << e.what();
  }
}

}  // namespace mien
