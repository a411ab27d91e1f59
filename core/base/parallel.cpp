#include "core/base/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace mien {

namespace {

// One loop: chunks are claimed through `next`; `done` counts finished ones.
struct Job {
  const std::function<void(int, int)>* body = nullptr;
  int n = 0, grain = 1, chunks = 0;
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;  // the first one, under the pool's mutex
};

thread_local bool tInsideLoop = false;

class Pool {
 public:
  Pool() {
    int threads = static_cast<int>(std::thread::hardware_concurrency());
    if (const char* env = std::getenv("MIEN_THREADS")) threads = std::atoi(env);
    threads = std::clamp(threads, 1, 64);
    for (int i = 1; i < threads; ++i) {
      try {
        m_helpers.emplace_back([this] { helperLoop(); });
      } catch (const std::system_error&) {
        break;  // no more threads to be had (a process limit): the loops use those there are
      }
    }
    m_threads = 1 + static_cast<int>(m_helpers.size());
  }
  ~Pool() = delete;  // never destroyed (pool())
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  [[nodiscard]] int threads() const { return m_threads; }

  void run(const std::shared_ptr<Job>& job) {
    {
      const std::lock_guard lock(m_mutex);
      m_job = job;
      ++m_generation;
    }
    m_wake.notify_all();
    work(*job);
    // Every chunk is claimed: wait only for those a helper is still running.
    std::unique_lock lock(m_mutex);
    m_finished.wait(lock, [&] { return job->done.load() == job->chunks; });
    m_job.reset();
  }

  // One loop at a time: a second caller (another thread's loop) runs its loop alone.
  std::mutex& busy() { return m_busy; }

 private:
  void work(Job& job) {
    const bool outer = tInsideLoop;
    tInsideLoop = true;
    for (;;) {
      const int k = job.next.fetch_add(1);
      if (k >= job.chunks) break;
      if (!job.failed.load()) {
        try {
          const std::int64_t begin = static_cast<std::int64_t>(k) * job.grain;
          (*job.body)(static_cast<int>(begin), static_cast<int>(std::min<std::int64_t>(job.n, begin + job.grain)));
        } catch (...) {
          const std::lock_guard lock(m_mutex);
          if (!job.failed.exchange(true)) job.error = std::current_exception();
        }
      }
      if (job.done.fetch_add(1) + 1 == job.chunks) {
        const std::lock_guard lock(m_mutex);  // the caller checks `done` under it
        m_finished.notify_all();
      }
    }
    tInsideLoop = outer;
  }

  void helperLoop() {
    long long seen = 0;
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lock(m_mutex);
        m_wake.wait(lock, [&] { return m_generation != seen; });
        seen = m_generation;
        job = m_job;
      }
      if (job) work(*job);
    }
  }

  int m_threads = 1;
  std::vector<std::thread> m_helpers;
  std::mutex m_mutex, m_busy;
  std::condition_variable m_wake, m_finished;
  std::shared_ptr<Job> m_job;
  long long m_generation = 0;
};

// Made once and never destroyed: a loop run from another static's destructor, or from a thread
// still working when main returns, finds it whole (its helpers sleep until the process ends).
Pool& pool() {
  static Pool* const p = new Pool;
  return *p;
}

void runAlone(int n, int grain, const std::function<void(int, int)>& body) {
  for (std::int64_t begin = 0; begin < n; begin += grain)
    body(static_cast<int>(begin), static_cast<int>(std::min<std::int64_t>(n, begin + grain)));
}

}  // namespace

int parallelThreads() { return pool().threads(); }

void parallelFor(int n, int grain, const std::function<void(int begin, int end)>& body) {
  if (n <= 0) return;
  grain = std::max(1, grain);
  if (n <= grain || tInsideLoop || pool().threads() == 1) {
    runAlone(n, grain, body);
    return;
  }
  std::unique_lock busy(pool().busy(), std::try_to_lock);
  if (!busy.owns_lock()) {
    runAlone(n, grain, body);
    return;
  }
  auto job = std::make_shared<Job>();
  job->body = &body;
  job->n = n;
  job->grain = grain;
  job->chunks = static_cast<int>((static_cast<std::int64_t>(n) + grain - 1) / grain);
  pool().run(job);
  if (job->error) std::rethrow_exception(job->error);
}

}  // namespace mien
