#include "core/io/landmarks_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace mien {

TEST(LandmarksIo, RoundTripByVertexAndPosition) {
  test::TempDir dir;
  LandmarkSet set{"studio-markers", {{"nose_tip", 42, Vec3::Zero()}, {"custom", -1, Vec3(1, 2, 3)}}};
  saveLandmarks(dir.file("l.json"), set);
  const LandmarkSet r = loadLandmarks(dir.file("l.json"));
  EXPECT_EQ(r.schema, "studio-markers");
  ASSERT_EQ(r.landmarks.size(), 2u);
  EXPECT_EQ(r.landmarks[0].vertex, 42);
  EXPECT_EQ(r.landmarks[1].vertex, -1);
  EXPECT_EQ(r.landmarks[1].position, Vec3(1, 2, 3));
}

TEST(LandmarksIo, ConfidencesRoundTripAndALandmarkWithoutOneIsCertain) {
  test::TempDir dir;
  LandmarkSet set{"auto", {{"a", -1, Vec3(1, 2, 3)}, {"b", 7, Vec3::Zero()}}, {0.25, 0.9}};
  saveLandmarks(dir.file("l.json"), set);
  EXPECT_EQ(loadLandmarks(dir.file("l.json")), set);
  writeFileAtomic(dir.file("m.json"),
                  R"({"landmarks": [{"name": "a", "vertex": 1}, {"name": "b", "vertex": 2, "confidence": 0.5}]})");
  EXPECT_EQ(loadLandmarks(dir.file("m.json")).confidence, (std::vector<double>{1.0, 0.5}));
  for (const char* bad : {"1.5", "-0.1", "\"high\"", "null"}) {
    writeFileAtomic(dir.file("bad.json"),
                    std::string(R"({"landmarks": [{"name": "a", "vertex": 1, "confidence": )") + bad + "}]}");
    EXPECT_THROW((void)loadLandmarks(dir.file("bad.json")), IoError) << bad;
  }
}

TEST(LandmarksIo, MalformedFilesAreRefused) {
  test::TempDir dir;
  const char* cases[] = {
      "not json",
      "[]",
      "{\"landmarks\": 3}",
      "{\"landmarks\": [{\"vertex\": 1}]}",
      "{\"landmarks\": [{\"name\": \"a\"}]}",
      "{\"landmarks\": [{\"name\": \"a\", \"vertex\": -4}]}",
      "{\"landmarks\": [{\"name\": \"a\", \"vertex\": 1.5}]}",
      "{\"landmarks\": [{\"name\": \"a\", \"position\": [1, 2]}]}",
      "{\"landmarks\": [{\"name\": \"a\", \"vertex\": 1}, {\"name\": \"a\", \"vertex\": 2}]}",
      "{\"schema\": 5, \"landmarks\": []}",
  };
  for (const char* text : cases) {
    test::writeText(dir.file("bad.json"), text);
    EXPECT_THROW(loadLandmarks(dir.file("bad.json")), IoError) << text;
  }
  EXPECT_THROW(loadLandmarks(dir.file("missing.json")), IoError);
}

}  // namespace mien

namespace mien {

namespace {
LandmarkSet mixed() {
  return {"studio-markers",
          {{"nose_tip", 42, Vec3(0.5, 1.5, 2.5)}, {"custom", -1, Vec3(1, -2, 3.25)}, {"chin", 7, Vec3(0, -4, 1)}}};
}
}  // namespace

TEST(LandmarksIo, TheFormatFollowsTheExtension) {
  EXPECT_EQ(landmarkFormatOf("a/b.PP"), LandmarkFormat::MeshLabPp);
  EXPECT_EQ(landmarkFormatOf("marks.csv"), LandmarkFormat::Csv);
  EXPECT_EQ(landmarkFormatOf("vertex_indices.json"), LandmarkFormat::Mien);
  EXPECT_EQ(landmarkFormatOf("no_extension"), LandmarkFormat::Mien);
}

TEST(LandmarksIo, CsvRoundTripsVerticesAndPositions) {
  test::TempDir dir;
  saveLandmarks(dir.file("l.csv"), mixed());
  const LandmarkSet r = loadLandmarks(dir.file("l.csv"));
  ASSERT_EQ(r.landmarks.size(), 3u);
  EXPECT_EQ(r.landmarks[0].vertex, 42);
  EXPECT_EQ(r.landmarks[1].vertex, -1);
  EXPECT_EQ(r.landmarks[1].position, Vec3(1, -2, 3.25));
  EXPECT_EQ(r.landmarks[2].name, "chin");
  EXPECT_EQ(r.landmarks[2].position, Vec3(0, -4, 1));
}

TEST(LandmarksIo, CsvInTheFormsOthersWrite) {
  test::TempDir dir;
  // No header, name and position; a byte-order mark, comments, blank lines, CRLF.
  test::writeText(dir.file("a.csv"), "\xEF\xBB\xBFnose_tip, 1.5, 2, -3e-1\r\n# a comment\r\n\r\nchin,0,-4,1\r\n");
  LandmarkSet a = loadLandmarks(dir.file("a.csv"));
  ASSERT_EQ(a.landmarks.size(), 2u);
  EXPECT_EQ(a.landmarks[0].name, "nose_tip");
  EXPECT_EQ(a.landmarks[0].position, Vec3(1.5, 2, -0.3));
  // No header, name and vertex.
  test::writeText(dir.file("b.csv"), "nose_tip,42\nchin,7\n");
  LandmarkSet b = loadLandmarks(dir.file("b.csv"));
  ASSERT_EQ(b.landmarks.size(), 2u);
  EXPECT_EQ(b.landmarks[1].vertex, 7);
  // A header in another order, semicolons.
  test::writeText(dir.file("c.csv"), "X;Y;Z;Name\n1;2;3;brow_L\n");
  LandmarkSet c = loadLandmarks(dir.file("c.csv"));
  ASSERT_EQ(c.landmarks.size(), 1u);
  EXPECT_EQ(c.landmarks[0].name, "brow_L");
  EXPECT_EQ(c.landmarks[0].position, Vec3(1, 2, 3));
}

TEST(LandmarksIo, MeshLabPickedPointsRoundTrip) {
  test::TempDir dir;
  saveLandmarks(dir.file("l.pp"), mixed());
  const std::string text = readFile(dir.file("l.pp"));
  EXPECT_NE(text.find("<!DOCTYPE PickedPoints>"), std::string::npos);
  EXPECT_NE(text.find("name=\"nose_tip\""), std::string::npos);
  const LandmarkSet r = loadLandmarks(dir.file("l.pp"));
  EXPECT_EQ(r.schema, "studio-markers");
  ASSERT_EQ(r.landmarks.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r.landmarks[k].name, mixed().landmarks[k].name);
    EXPECT_EQ(r.landmarks[k].vertex, -1);  // the format holds positions
    EXPECT_EQ(r.landmarks[k].position, mixed().landmarks[k].position);
  }
  // As MeshLab writes it: a declaration-less document, inactive points skipped.
  test::writeText(dir.file("m.pp"), R"(<!DOCTYPE PickedPoints>
<PickedPoints>
 <DocumentData>
  <DateTime time="12:00:00" date="2026-01-01"/>
  <User name="rigger"/>
  <DataFileName name="head.ply"/>
  <templateName name=""/>
 </DocumentData>
 <point x="0.1" y="-0.25" z="3" active="1" name="1"/>
 <point x="0" y="0" z="0" active="0" name="2"/>
 <point x="1" y="2" z="3" active="1" name="nose"/>
</PickedPoints>
)");
  const LandmarkSet m = loadLandmarks(dir.file("m.pp"));
  ASSERT_EQ(m.landmarks.size(), 2u);
  EXPECT_EQ(m.landmarks[0].name, "1");
  EXPECT_EQ(m.landmarks[0].position, Vec3(0.1, -0.25, 3));
  EXPECT_EQ(m.landmarks[1].name, "nose");
}

TEST(LandmarksIo, IctVertexIndicesAreReadAndWritten) {
  test::TempDir dir;
  std::string ids;
  for (int k = 0; k < 68; ++k) ids += (k ? "," : "") + std::to_string(1000 + k);
  test::writeText(dir.file("vertex_indices.json"), "{\"idx_to_landmark_verts\": [" + ids + "], \"other\": 1}");
  const LandmarkSet r = loadLandmarks(dir.file("vertex_indices.json"));
  ASSERT_EQ(r.landmarks.size(), 68u);
  EXPECT_EQ(r.landmarks[36].name, "ict_36");
  EXPECT_EQ(r.landmarks[36].vertex, 1036);
  saveLandmarks(dir.file("out.json"), r, LandmarkFormat::IctIndices);
  const LandmarkSet back = loadLandmarks(dir.file("out.json"));
  EXPECT_EQ(back.landmarks, r.landmarks);
  // A set that is not the 68 numbered points by vertex cannot take that form, and nothing is written.
  EXPECT_THROW(saveLandmarks(dir.file("no.json"), mixed(), LandmarkFormat::IctIndices), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("no.json")));
}

TEST(LandmarksIo, MalformedFilesOfTheOtherFormsAreRefused) {
  test::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"a.pp", "not xml <"},
      {"a.pp", "<Other/>"},
      {"a.pp", "<PickedPoints></PickedPoints>"},
      {"a.pp", "<PickedPoints><point x=\"1\" y=\"2\" name=\"a\"/></PickedPoints>"},
      {"a.pp", "<PickedPoints><point x=\"1\" y=\"2\" z=\"nan\" name=\"a\"/></PickedPoints>"},
      {"a.pp", "<PickedPoints><point x=\"1\" y=\"2\" z=\"1e999\" name=\"a\"/></PickedPoints>"},
      {"a.pp",
       "<PickedPoints><point x=\"1\" y=\"2\" z=\"3\" name=\"a\"/><point x=\"1\" y=\"2\" z=\"3\" name=\"a\"/></PickedPoints>"},
      {"a.csv", ""},
      {"a.csv", "# only a comment\n"},
      {"a.csv", "a,1,2\n"},
      {"a.csv", "a,-3\n"},
      {"a.csv", "a,1.5\n"},
      {"a.csv", "a,1,2,x\n"},
      {"a.csv", "a,1,2,3\na,4,5,6\n"},
      {"a.csv", "name,u,v\na,1,2\n"},
      {"a.csv", "name,x,y,z\n,1,2,3\n"},
      {"a.csv", "a,1,2,inf\n"},
      {"a.json", "{\"idx_to_landmark_verts\": [1, 2, 3]}"},
      {"a.json", "{\"idx_to_landmark_verts\": \"text\"}"},
  };
  for (const auto& [name, text] : cases) {
    test::writeText(dir.file(name), text);
    EXPECT_THROW(loadLandmarks(dir.file(name)), IoError) << name << ": " << text;
  }
  // A name CSV cannot hold is refused on writing, and nothing is written.
  EXPECT_THROW(saveLandmarks(dir.file("comma.csv"), {"", {{"a,b", 1, Vec3::Zero()}}}), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("comma.csv")));
  EXPECT_THROW(saveLandmarks(dir.file("nan.pp"), {"", {{"a", -1, Vec3(0, std::nan(""), 0)}}}), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("nan.pp")));
}

}  // namespace mien
