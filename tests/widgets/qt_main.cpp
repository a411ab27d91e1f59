// GoogleTest main with a QApplication, so widget tests can create windows and run event loops.
// Listing the tests (ctest's discovery at build time) needs no display, so no QApplication then.
#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // settings and recovery files go to a test location
  return RUN_ALL_TESTS();
}
