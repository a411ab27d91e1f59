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
