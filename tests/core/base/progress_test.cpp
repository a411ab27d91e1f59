#include "core/base/progress.h"
#include "core/base/errors.h"
#include "core/base/rng.h"

#include <gtest/gtest.h>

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

TEST(Errors, IoErrorNamesFileAndProblem) {
  const IoError e("/x/y.obj", "file is empty");
  EXPECT_STREQ(e.what(), "/x/y.obj: file is empty");
  EXPECT_EQ(e.path(), "/x/y.obj");
}

}  // namespace mien
