#include "core/io/landmarks_io.h"

#include "core/base/errors.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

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
