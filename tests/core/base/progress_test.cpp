#include "core/base/progress.h"
#include "core/base/errors.h"
#include "core/base/rng.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>

namespace mien {

TEST(Progress, NullProgressIsAllowed) { EXPECT_NO_THROW(checkpoint(nullptr, 0.5, "x")); }

TEST(Progress, ReportsClampedFractionAndThrowsWhenCancelled) {
  double last = -1;
  Progress p([&](double f, const std::string&) { last = f; });
  checkpoint(&p, 1.5, "stage");
  EXPECT_DOUBLE_EQ(last, 1.0);
  p.cancel();
  EXPECT_THROW(checkpoint(&p, 0.2), Cancelled);
}

TEST(Progress, SubProgressMapsRangeAndForwardsCancel) {
  double last = -1;
  Progress parent([&](double f, const std::string&) { last = f; });
  SubProgress sub(&parent, 0.5, 1.0);
  checkpoint(sub.get(), 0.5);
  EXPECT_DOUBLE_EQ(last, 0.75);
  parent.cancel();
  EXPECT_THROW(checkpoint(sub.get(), 0.6), Cancelled);
  SubProgress none(nullptr, 0, 1);
  EXPECT_EQ(none.get(), nullptr);
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(Rng(42).uniform(), c.uniform());
}

// runCancellable: the result or the work's own exception comes back; a cancel returns at once while
// the work, which owns its data, ends on its own thread; without a progress the work runs in place.
TEST(Progress, RunCancellableReturnsTheResultOrStopsWaitingOnCancel) {
  Progress p;
  EXPECT_EQ(runCancellable(&p, 0.5, "x", [] { return 42; }), 42);
  EXPECT_THROW((void)runCancellable(&p, 0.5, "x", []() -> int { throw InvalidInput("bad"); }), InvalidInput);
  const auto here = std::this_thread::get_id();
  EXPECT_EQ(runCancellable(nullptr, 0.5, "x", [] { return std::this_thread::get_id(); }), here);

  auto release = std::make_shared<std::atomic<bool>>(false);
  auto finished = std::make_shared<std::atomic<bool>>(false);
  std::thread canceller([&p] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    p.cancel();
  });
  // The work cannot end before it is released, so only the cancel can end the wait.
  EXPECT_THROW((void)runCancellable(&p, 0.5, "x",
                                    [release, finished] {
                                      while (!release->load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
                                      finished->store(true);
                                      return 1;
                                    }),
               Cancelled);
  canceller.join();
  EXPECT_FALSE(finished->load());
  release->store(true);
  for (int i = 0; i < 1000 && !finished->load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(finished->load());  // it ended on its own, its result dropped
}

TEST(Errors, IoErrorNamesFileAndProblem) {
  const IoError e("/x/y.obj", "file is empty");
  EXPECT_STREQ(e.what(), "/x/y.obj: file is empty");
  EXPECT_EQ(e.path(), "/x/y.obj");
}

}  // namespace mien
