// GoogleTest main with a QApplication, so widget tests can create windows and run event loops.
// Listing the tests (ctest's discovery at build time) needs no display, so no QApplication then.
#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define MIEN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MIEN_ASAN 1
#endif
#endif
#ifdef MIEN_ASAN
// In the sanitized test tree: the GL driver (Mesa) is unloaded at exit holding allocations LeakSanitizer
// cannot attribute to any library, so the widget tests do not check for leaks (AddressSanitizer's other
// checks and UndefinedBehaviorSanitizer stay on; the core and command-line tests check for leaks).
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // settings and recovery files go to a test location
  return RUN_ALL_TESTS();
}
