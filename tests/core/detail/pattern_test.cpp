// The seed's six pattern functions (Lin 2011 §2.3.1) against their printed formulas, the domain
// guards, user formulas through muparser, and the normalisation.
#include "core/detail/pattern.h"
#include "core/base/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace mien {

namespace {
const double kPoints[][3] = {{0.3, 0.4, 0.5}, {-0.7, 0.2, 1.0}, {0.5, -0.5, 2.0}, {-0.2, -0.9, 0.25}, {0.9, 0.1, 0.75}};
}

TEST(Pattern, EachBuiltInIsItsPrintedFormula) {
  const PatternParams p{1.3, 2.2, 3.1, 1.0, {}};
  const double a = p.alpha, b = p.beta, g = p.gamma;
  for (const auto& q : kPoints) {
    const double x = q[0], y = q[1], t = q[2];
    const double th = std::atan(y / x);
    EXPECT_NEAR(patternValue(PatternKind::ForeheadWrinkles, p, x, y, t),
                std::exp(a * std::abs(std::sin((x * x + y * y) - std::pow(t * std::sin(th) - std::sin(b * th), 2)))), 1e-12);
    EXPECT_NEAR(patternValue(PatternKind::EyeCornerWrinkles, p, x, y, t),
                a * std::exp(b * std::abs(std::sqrt(x * x + y * y) - t * std::sin(g * th))), 1e-12);
    EXPECT_NEAR(patternValue(PatternKind::CheekWrinkles, p, x, y, t), a * std::sin(b * std::sqrt(x * x + y * y) + t), 1e-12);
    EXPECT_NEAR(patternValue(PatternKind::Frown, p, x, y, t), a * std::sin(x * y / (b + t)), 1e-12);
    EXPECT_NEAR(patternValue(PatternKind::Dimple, p, x, y, t), std::log(x * x + y * y + t), 1e-12);
    EXPECT_NEAR(patternValue(PatternKind::EyePouch, p, x, y, t),
                std::pow(std::abs(std::cos(x + a * t) + std::cos(y + b * t)), g) / t, 1e-12);
  }
  EXPECT_THROW((void)patternValue(PatternKind::Formula, p, 0, 0, 0), InvalidInput);
}

TEST(Pattern, DomainGuardsGiveFiniteValuesWhereThePrintedFormIsUndefined) {
  const PatternParams p = defaultParams(PatternKind::ForeheadWrinkles);
  // arctan(y/x) at x = 0: the limit ±π/2, and 0 at the origin.
  const double atX0 = patternValue(PatternKind::EyeCornerWrinkles, PatternParams{1, 1, 1, 1, {}}, 0.0, 0.5, 1.0);
  EXPECT_NEAR(atX0, std::exp(std::abs(0.5 - std::sin(std::numbers::pi / 2))), 1e-12);
  for (PatternKind k : {PatternKind::ForeheadWrinkles, PatternKind::EyeCornerWrinkles, PatternKind::CheekWrinkles,
                        PatternKind::Frown, PatternKind::Dimple, PatternKind::EyePouch}) {
    for (double t : {0.0, 1e-12, 0.5, 1.0, 10.0})
      for (double x : {0.0, -0.0, 0.5})
        for (double y : {0.0, 0.5, -0.5})
          EXPECT_TRUE(std::isfinite(patternValue(k, defaultParams(k), x, y, t))) << patternName(k);
  }
  // The dimple's log at its centre at t = 0, the frown with β + t = 0.
  EXPECT_NEAR(patternValue(PatternKind::Dimple, p, 0, 0, 0), std::log(1e-9), 1e-9);
  EXPECT_TRUE(std::isfinite(patternValue(PatternKind::Frown, PatternParams{1, -1, 1, 1, {}}, 0.5, 0.5, 1.0)));
}

TEST(Pattern, NamesRoundTripAndUnknownNamesAreRefused) {
  for (PatternKind k : {PatternKind::ForeheadWrinkles, PatternKind::EyeCornerWrinkles, PatternKind::CheekWrinkles,
                        PatternKind::Frown, PatternKind::Dimple, PatternKind::EyePouch, PatternKind::Formula})
    EXPECT_EQ(patternKind(patternName(k)), k);
  try {
    (void)patternKind("wrinkle");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("forehead"), std::string::npos);
  }
}

TEST(Pattern, AFormulaTypedAsPrintedGivesTheBuiltInValues) {
  PatternParams p = defaultParams(PatternKind::ForeheadWrinkles);
  const PatternFunction typed(PatternKind::Formula, p,
                              "exp(alpha * abs(sin((x^2 + y^2) - (t * sin(atan(y/x)) - sin(beta * atan(y/x)))^2))) - 1");
  const PatternFunction built(PatternKind::ForeheadWrinkles, p);
  for (const auto& q : kPoints) EXPECT_NEAR(typed.value(q[0], q[1], q[2]), built.value(q[0], q[1], q[2]) - 1.0, 1e-12);
  // The guards hold in formulas too: atan(0/0) is 0, log of 0 is log(1e-9).
  EXPECT_NEAR(typed.value(0.0, 0.0, 1.0), built.value(0.0, 0.0, 1.0) - 1.0, 1e-12);
  const PatternFunction dimple(PatternKind::Formula, {}, "log(x^2 + y^2 + t)");
  EXPECT_NEAR(dimple.value(0, 0, 0), std::log(1e-9), 1e-9);
  // Named parameters.
  p.named["k"] = 3.0;
  const PatternFunction named(PatternKind::Formula, p, "k * x + y");
  EXPECT_NEAR(named.value(2.0, 1.0, 0.0), 7.0, 1e-12);
}

TEST(Pattern, BadFormulasAreRefusedWithTheReason) {
  auto message = [](const std::string& f) {
    try {
      PatternFunction fn(PatternKind::Formula, {}, f);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("sin(x").find("parenthesis"), std::string::npos) << message("sin(x");
  EXPECT_NE(message("q + x").find("\"q\""), std::string::npos) << message("q + x");
  EXPECT_NE(message("   ").find("empty"), std::string::npos);
  EXPECT_NE(message("1/0").find("not finite"), std::string::npos) << message("1/0");
  EXPECT_THROW(PatternFunction(PatternKind::Dimple, {}, "x"), InvalidInput);  // built-ins take no formula
}

TEST(Pattern, NormalisedPeakIsOneOverTheUnitDiskAtTimeOne) {
  for (PatternKind k : {PatternKind::ForeheadWrinkles, PatternKind::EyeCornerWrinkles, PatternKind::CheekWrinkles,
                        PatternKind::Frown, PatternKind::Dimple, PatternKind::EyePouch}) {
    const PatternFunction f(k, defaultParams(k));
    double peak = 0.0;
    for (int i = 0; i <= 64; ++i)
      for (int j = 0; j <= 64; ++j) {
        const double x = -1.0 + i / 32.0, y = -1.0 + j / 32.0;
        if (x * x + y * y <= 1.0) peak = std::max(peak, std::abs(f.normalised(x, y, 1.0)));
      }
    EXPECT_NEAR(peak, 1.0, 1e-12) << patternName(k);
    // Bulk evaluation agrees with the single one.
    const double xs[3] = {0.1, -0.4, 0.0}, ys[3] = {0.2, 0.3, 0.0};
    double out[3];
    f.evaluate(xs, ys, 3, 0.7, out);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i], f.normalised(xs[i], ys[i], 0.7), 1e-4);  // bulk runs in float
  }
  // The flat skin is the rest level: the dimple's rim (the unit circle) and the forehead's e^0 give 0.
  const PatternFunction dimple(PatternKind::Dimple, {});
  EXPECT_NEAR(dimple.normalised(1.0, 0.0, 0.5), 0.0, 1e-12);
  EXPECT_LT(dimple.normalised(0.0, 0.0, 0.5), -0.5);  // a dent at the centre
}

}  // namespace mien

#include "core/detail/pattern_kernel.h"

namespace mien {

// Every compiled copy of the bulk kernel the machine can run gives the printed values, within float.
TEST(PatternKernel, EachInstructionSetAgreesWithThePrintedFormulas) {
  for (float z : {-1e6f, -3.0f, -1.0f, -0.3f, 0.0f, 1e-4f, 0.5f, 1.0f, 2.0f, 40.0f})
    EXPECT_NEAR(detail_kernel::fastAtan(z), std::atan(z), 1e-5) << z;
  EXPECT_NEAR(detail_kernel::fastAtan(std::numeric_limits<float>::infinity()), std::numbers::pi / 2, 1e-6);
  std::vector<double> u, v;
  for (int i = 0; i < 1500; ++i) {  // more than one block, and the axes (x = 0, the origin)
    u.push_back(i % 50 == 0 ? 0.0 : std::sin(0.37 * i));
    v.push_back(i == 0 ? 0.0 : std::cos(0.23 * i));
  }
  using Kernel = void (*)(PatternKind, const PatternParams&, const double*, const double*, int, double, double*);
  std::vector<std::pair<const char*, Kernel>> kernels{{"baseline", detail_kernel::patternKernelBaseline}};
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    kernels.emplace_back("avx2", detail_kernel::patternKernelAvx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"))
    kernels.emplace_back("avx512", detail_kernel::patternKernelAvx512);
#endif
  for (PatternKind k : {PatternKind::ForeheadWrinkles, PatternKind::EyeCornerWrinkles, PatternKind::CheekWrinkles,
                        PatternKind::Frown, PatternKind::Dimple, PatternKind::EyePouch}) {
    const PatternParams p = defaultParams(k);
    for (const auto& [name, kernel] : kernels) {
      std::vector<double> out(u.size());
      kernel(k, p, u.data(), v.data(), static_cast<int>(u.size()), 0.6, out.data());
      for (size_t i = 0; i < u.size(); ++i) {
        const double want = patternValue(k, p, u[i] * p.extent, v[i] * p.extent, 0.6);
        EXPECT_NEAR(out[i], want, 2e-4 * std::max(1.0, std::abs(want))) << patternName(k) << " " << name << " at " << i;
      }
    }
  }
}

}  // namespace mien
