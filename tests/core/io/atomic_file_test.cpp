#include "core/io/atomic_file.h"

#include "core/base/errors.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace mien {

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaries) {
  test::TempDir dir;
  const std::string p = dir.file("a.txt");
  writeFileAtomic(p, "first");
  EXPECT_EQ(readFile(p), "first");
  writeFileAtomic(p, "second, longer");
  EXPECT_EQ(readFile(p), "second, longer");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, FailureKeepsPreviousFile) {
  test::TempDir dir;
  EXPECT_THROW(writeFileAtomic(dir.file("missing/x.txt"), "x"), IoError);
  EXPECT_THROW(writeFileAtomic(dir.path(), "x"), IoError);  // a folder
  EXPECT_TRUE(dir.entries().empty());
}

// A cancel during a write (here: before its first chunk, and after part of a large one) leaves the
// previous file and no temporary; progress sees the bytes go out.
TEST(AtomicFile, ACancelledWriteKeepsThePreviousFileAndLeavesNoTemporary) {
  test::TempDir dir;
  const std::string p = dir.file("a.bin");
  writeFileAtomic(p, "previous");
  Progress cancelled;
  cancelled.cancel();
  EXPECT_THROW(writeFileAtomic(p, std::string(1000, 'x'), &cancelled), Cancelled);
  EXPECT_EQ(readFile(p), "previous");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.bin"});
  // Cancelled once 20 MiB of 40 are written.
  Progress* self = nullptr;
  double seen = 0.0;
  Progress halfway([&](double f, const std::string&) {
    seen = std::max(seen, f);
    if (f >= 0.5) self->cancel();
  });
  self = &halfway;
  EXPECT_THROW(writeFileAtomic(p, std::string(std::size_t{40} << 20, 'y'), &halfway), Cancelled);
  EXPECT_GE(seen, 0.5);
  EXPECT_LT(seen, 1.0);
  EXPECT_EQ(readFile(p), "previous");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.bin"});
  // Not cancelled: written whole, progress up to 1.
  seen = 0.0;
  Progress watch([&](double f, const std::string&) { seen = std::max(seen, f); });
  writeFileAtomic(p, std::string(std::size_t{20} << 20, 'z'), &watch);
  EXPECT_EQ(seen, 1.0);
  EXPECT_EQ(readFile(p).size(), std::size_t{20} << 20);
}

TEST(AtomicFile, ReadFileErrors) {
  test::TempDir dir;
  EXPECT_THROW(readFile(dir.file("nope")), IoError);
  EXPECT_THROW(readFile(dir.path()), IoError);
  test::writeText(dir.file("big"), std::string(100, 'x'));
  EXPECT_THROW(readFile(dir.file("big"), 10), IoError);
  EXPECT_EQ(readFile(dir.file("big"), 100).size(), 100u);
}

// The outputs of a command appear together or not at all: a failure between two outputs leaves
// every previous file as it was and no temporary file; a commit puts all in place.
TEST(AtomicFile, AGroupWritesEveryOutputOrNone) {
  test::TempDir dir;
  writeFileAtomic(dir.file("scene.glb"), "old scene");
  try {
    AtomicWriteGroup outputs;
    writeFileAtomic(dir.file("scene.glb"), "new scene");
    writeFileAtomic(dir.file("report.json"), "report");
    EXPECT_EQ(readFile(dir.file("scene.glb")), "old scene");  // nothing in place before the commit
    writeFileAtomic(dir.file("missing/map.png"), "map");      // the third output fails
    outputs.commit();
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const IoError&) {
  }
  EXPECT_EQ(readFile(dir.file("scene.glb")), "old scene");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.glb"});
  {
    AtomicWriteGroup outputs;
    writeFileAtomic(dir.file("scene.glb"), "first");
    writeFileAtomic(dir.file("scene.glb"), "new scene");  // written twice: the last bytes, once
    writeFileAtomic(dir.file("report.json"), "report");
    outputs.commit();
  }
  EXPECT_EQ(readFile(dir.file("scene.glb")), "new scene");
  EXPECT_EQ(readFile(dir.file("report.json")), "report");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"report.json", "scene.glb"}));
  writeFileAtomic(dir.file("after.txt"), "outside any group");  // written at once again
  EXPECT_EQ(readFile(dir.file("after.txt")), "outside any group");
}

}  // namespace mien
