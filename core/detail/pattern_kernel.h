#pragma once
/// \file
/// The built-in patterns over many points at once, in float, with Eigen's vectorised sin, cos,
/// exp, log and sqrt and a vectorisable arctangent (odd minimax polynomial on [0, 1], |error| < 1e-5
/// rad, with atan(z) = π/2 − atan(1/z) above 1 and the printed form's limits at x = 0). Compiled three
/// times: for the baseline instruction set, AVX2 + FMA and AVX-512, chosen at run time (patternKernel).

#include "core/detail/pattern.h"

#include <cmath>
#include <numbers>

namespace mien::detail_kernel {

/// f(u·e, v·e, t) as printed, for a built-in kind, into out (n values).
void patternKernel(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t, double* out);

void patternKernelBaseline(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t,
                           double* out);
void patternKernelAvx2(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t, double* out);
void patternKernelAvx512(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t,
                         double* out);
/// The kernels' arctangent of z (any float; ±inf gives ±π/2), branch-free so loops vectorise.
inline float fastAtan(float z) {
  constexpr float kC1 = 0.99997726f, kC3 = -0.33262347f, kC5 = 0.19354346f, kC7 = -0.11643287f, kC9 = 0.05265332f,
                  kC11 = -0.01172120f;
  const float a = std::fabs(z);
  const bool big = a > 1.0f;
  const float w = big ? 1.0f / a : a, w2 = w * w;
  const float q = w * (kC1 + w2 * (kC3 + w2 * (kC5 + w2 * (kC7 + w2 * (kC9 + w2 * kC11)))));
  const float r = big ? std::numbers::pi_v<float> / 2 - q : q;
  return z < 0.0f ? -r : r;
}

}  // namespace mien::detail_kernel
