#include "core/io/atomic_file.h"

#include "core/base/errors.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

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

TEST(AtomicFile, ReadFileErrors) {
  test::TempDir dir;
  EXPECT_THROW(readFile(dir.file("nope")), IoError);
  EXPECT_THROW(readFile(dir.path()), IoError);
  test::writeText(dir.file("big"), std::string(100, 'x'));
  EXPECT_THROW(readFile(dir.file("big"), 10), IoError);
  EXPECT_EQ(readFile(dir.file("big"), 100).size(), 100u);
}

}  // namespace mien
