// Captured performances: both CSV layouts read, and malformed files refused with the file's name, the
// line and what is wrong.
#include "core/io/performance_io.h"

#include "core/base/errors.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {

TEST(PerformanceIo, ReadsWeightsWithATimeColumn) {
  const PerformanceFile f =
      parsePerformance("time_s,browInnerUp,jawOpen\r\n0.0475,0.12,0\r\n0.08083,0.13,0.5\r\n\r\n0.11417,0.2,1\r\n", "take.csv");
  EXPECT_EQ(f.layout, "weights");
  ASSERT_EQ(f.take.channels, (std::vector<std::string>{"browInnerUp", "jawOpen"}));
  ASSERT_EQ(f.take.frames(), 3);
  EXPECT_DOUBLE_EQ(f.take.times[1], 0.08083);
  EXPECT_DOUBLE_EQ(f.take.weights(2, 1), 1.0);
  EXPECT_DOUBLE_EQ(f.take.weights(1, 0), 0.13);
  // Frame numbers at a given rate.
  PerformanceReadOptions o;
  o.frameRate = 24.0;
  const PerformanceFile g = parsePerformance("frame,jawOpen\n0,0\n1,0.5\n2,1\n", "take.csv", o);
  EXPECT_DOUBLE_EQ(g.take.times[2], 2.0 / 24.0);
}

TEST(PerformanceIo, ReadsLiveLinkFaceTimecodes) {
  const std::string text =
      "Timecode,BlendshapeCount,EyeBlinkLeft,JawOpen,HeadYaw\n"
      "10:26:15:14.200,61,0.1,0.2,0.03\n"
      "10:26:15:15.201,61,0.2,0.3,0.04\n"
      "10:26:15:15.201,61,0.2,0.3,0.04\n"  // a stalled frame: dropped
      "10:26:16:00.000,61,0.3,0.4,0.05\n";
  const PerformanceFile f = parsePerformance(text, "livelink.csv");
  EXPECT_EQ(f.layout, "live-link");
  EXPECT_EQ(f.take.channels, (std::vector<std::string>{"EyeBlinkLeft", "JawOpen", "HeadYaw"}));
  ASSERT_EQ(f.take.frames(), 3);
  EXPECT_EQ(f.droppedRows, 1);
  EXPECT_NEAR(f.take.times[0], 10 * 3600 + 26 * 60 + 15 + 14.2 / 60.0, 1e-9);
  EXPECT_NEAR(f.take.times[2] - f.take.times[0], 1.0 - 14.2 / 60.0, 1e-9);
  PerformanceReadOptions o;
  o.timecodeRate = 30.0;
  EXPECT_NEAR(parsePerformance(text, "x", o).take.times[1] - parsePerformance(text, "x", o).take.times[0], 1.001 / 30.0, 1e-9);
}

TEST(PerformanceIo, EveryMalformedFileIsRefusedNamingIt) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::testData("bad/performance"))) {
    const std::string path = e.path().string();
    if (e.path().filename() == "names_no_shape.csv") {
      EXPECT_NO_THROW((void)loadPerformance(path));  // well-formed; refused when it drives nothing
      continue;
    }
    ++files;
    try {
      (void)loadPerformance(path);
      ADD_FAILURE() << path << " was read";
    } catch (const IoError& err) {
      EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos) << err.what();
    }
  }
  EXPECT_GE(files, 14);
  EXPECT_THROW((void)loadPerformance(test::testData("bad/performance/missing.csv")), IoError);
  PerformanceReadOptions o;
  o.frameRate = 0.0;
  EXPECT_THROW((void)parsePerformance("frame,jawOpen\n0,0\n", "x", o), InvalidInput);
}

}  // namespace mien
