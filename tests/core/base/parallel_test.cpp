// parallelFor: every index once whatever the sizes, nested and concurrent loops, errors passed on,
// and a loop that runs on while another thread keeps a core busy.
#include "core/base/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mien {

namespace {
// Runs a loop of n indices in chunks of `grain` and counts the visits of each index.
std::vector<int> visits(int n, int grain) {
  std::vector<std::atomic<int>> seen(static_cast<size_t>(std::max(n, 0)));
  parallelFor(n, grain, [&](int begin, int end) {
    EXPECT_LE(end - begin, std::max(grain, 1));
    for (int i = begin; i < end; ++i) seen[static_cast<size_t>(i)].fetch_add(1);
  });
  std::vector<int> out;
  for (const auto& s : seen) out.push_back(s.load());
  return out;
}
}  // namespace

TEST(ParallelFor, VisitsEveryIndexOnceForAnySizeAndGrain) {
  EXPECT_GE(parallelThreads(), 1);
  for (int n : {0, 1, 2, 7, 64, 1000, 100003})
    for (int grain : {-3, 0, 1, 5, 64, 4096, 1000000}) {
      const std::vector<int> v = visits(n, grain);
      for (int i = 0; i < n; ++i) ASSERT_EQ(v[static_cast<size_t>(i)], 1) << "n " << n << " grain " << grain << " index " << i;
    }
}

TEST(ParallelFor, ALoopInsideALoopAndLoopsOfTwoThreadsAtOnceAllFinish) {
  std::atomic<long long> total{0};
  parallelFor(40, 1, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) parallelFor(1000, 10, [&](int b, int e) { total.fetch_add(e - b); });
  });
  EXPECT_EQ(total.load(), 40000);
  std::atomic<long long> a{0}, b{0};
  std::thread other([&] {
    for (int r = 0; r < 50; ++r) parallelFor(10000, 100, [&](int s, int e) { a.fetch_add(e - s); });
  });
  for (int r = 0; r < 50; ++r) parallelFor(10000, 100, [&](int s, int e) { b.fetch_add(e - s); });
  other.join();
  EXPECT_EQ(a.load(), 500000);
  EXPECT_EQ(b.load(), 500000);
}

TEST(ParallelFor, TheFirstErrorIsRethrownAndTheLoopCanRunAgain) {
  std::atomic<int> ran{0};
  try {
    parallelFor(1000, 1, [&](int begin, int) {
      ran.fetch_add(1);
      if (begin == 10) throw std::runtime_error("chunk 10 failed");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chunk 10 failed");
  }
  EXPECT_GE(ran.load(), 1);
  // Every chunk throws, the helpers' too: one error comes back, whoever threw it.
  for (int r = 0; r < 20; ++r)
    EXPECT_THROW(parallelFor(64, 1, [](int, int) { throw std::invalid_argument("every chunk"); }), std::invalid_argument);
  const std::vector<int> v = visits(5000, 7);
  for (int x : v) ASSERT_EQ(x, 1);
}

TEST(ParallelFor, FinishesBesideABusyCore) {
  std::atomic<bool> stop{false};
  std::thread busy([&] {
    volatile double sink = 0.0;
    while (!stop.load(std::memory_order_relaxed)) sink = sink + 1.0;
  });
  for (int r = 0; r < 200; ++r) {
    const std::vector<int> v = visits(20000, 256);
    for (int x : v) ASSERT_EQ(x, 1);
  }
  stop = true;
  busy.join();
}

}  // namespace mien
