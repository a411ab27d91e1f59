#pragma once
/// \file A busy loop on another thread for as long as it lives: the machine where another program
/// holds a core. A multi-threaded kernel measured beside it must not be slower than its one-thread
/// run (MIEN_THREADS=1, or the kernel's own one-thread option) beside the same loop.

#include <atomic>
#include <thread>

namespace mien::bench {

class BusyCore {
 public:
  BusyCore()
      : m_loop([this] {
          volatile double sink = 0.0;
          while (!m_stop.load(std::memory_order_relaxed)) sink = sink + 1.0;
        }) {}
  ~BusyCore() {
    m_stop = true;
    m_loop.join();
  }
  BusyCore(const BusyCore&) = delete;
  BusyCore& operator=(const BusyCore&) = delete;

 private:
  std::atomic<bool> m_stop{false};
  std::thread m_loop;
};

}  // namespace mien::bench
