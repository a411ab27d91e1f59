// GoogleTest main with a QApplication, so widget tests can create windows and run event loops.
// Listing the tests (ctest's discovery at build time) needs no display, so no QApplication then.
#include <QApplication>
#include <QStandardPaths>

#include "tests/support/sanitizers.h"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#ifdef MIEN_TEST_ASAN
// In the sanitized test tree: the GL driver (Mesa) is unloaded at exit holding allocations LeakSanitizer
// cannot attribute to any library, so the widget tests do not check for leaks (AddressSanitizer's other
// checks and UndefinedBehaviorSanitizer stay on; the core and command-line tests check for leaks).
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif

namespace {

// Under xvfb-run one X server serves every GL test, two at a time. Once, in a sanitized run, a test
// program could not connect to it and QApplication aborted. Wait (up to 10 s) until the server's
// socket takes a connection, so a moment's refusal there is not a failed test.
void waitForXServer() {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const char* display = std::getenv("DISPLAY");
  if (!platform || std::strcmp(platform, "xcb") != 0 || !display || display[0] != ':') return;
  const std::string number(display + 1);
  const std::string path = "/tmp/.X11-unix/X" + number.substr(0, number.find('.'));
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof(address.sun_path)) return;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  for (int attempt = 0; attempt < 40; ++attempt) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0) return;
    const bool connected = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
    ::close(fd);
    if (connected) {
      if (attempt > 0) std::fprintf(stderr, "qt_main: the X server took a connection after %d refusals\n", attempt);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  waitForXServer();
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // settings and recovery files go to a test location
  return RUN_ALL_TESTS();
}
