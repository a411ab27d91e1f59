// Every file in tests/data/bad through the importer: a clear IoError naming the file, never a
// crash, a hang or another exception type.
#include "core/base/errors.h"
#include "core/io/scene_io.h"
#include "tests/support/fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mien {

TEST(BadInput, EveryCorpusFileIsRefusedCleanly) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::testData("bad"))) {
    const std::string p = e.path().string();
    if (e.path().extension() == ".md") continue;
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
