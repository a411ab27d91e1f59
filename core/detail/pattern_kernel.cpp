// Compiled once per instruction set: MIEN_KERNEL_NAME names this copy's entry point.
#include "core/detail/pattern_kernel.h"

#include "core/base/parallel.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

#ifndef MIEN_KERNEL_NAME
#error "define MIEN_KERNEL_NAME"
#endif

namespace mien::detail_kernel {

namespace {
constexpr int kBlock = 512;
using Block = Eigen::Array<float, kBlock, 1>;

// atan(y/x) with the printed form's limits (±π/2 at x = 0, 0 at the origin), branch-free.
inline void atanRatio(const float* y, const float* x, float* out, int n) {
  for (int i = 0; i < n; ++i) {
    const float r = fastAtan(y[i] / x[i]);
    out[i] = (x[i] == 0.0f && y[i] == 0.0f) ? 0.0f : r;
  }
}

// Blocks [first, last) of the points: each is kBlock points in float.
void evaluateBlocks(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t, double* out,
                    int first, int last) {
  const auto a = static_cast<float>(p.alpha), b = static_cast<float>(p.beta), g = static_cast<float>(p.gamma);
  const auto e = static_cast<float>(p.extent), tf = static_cast<float>(t);
  for (int k = first; k < last; ++k) {
    const int begin = k * kBlock, m = std::min(kBlock, n - begin);
    Block x = Block::Zero(), y = Block::Zero(), f;
    for (int i = 0; i < m; ++i) {
      x[i] = static_cast<float>(u[begin + i]) * e;
      y[i] = static_cast<float>(v[begin + i]) * e;
    }
    const Block r2 = x * x + y * y;
    switch (kind) {
      case PatternKind::ForeheadWrinkles: {
        Block th;
        atanRatio(y.data(), x.data(), th.data(), kBlock);
        const Block inner = tf * th.sin() - (b * th).sin();
        f = (a * (r2 - inner * inner).sin().abs()).exp();
        break;
      }
      case PatternKind::EyeCornerWrinkles: {
        Block th;
        atanRatio(y.data(), x.data(), th.data(), kBlock);
        f = a * (b * (r2.sqrt() - tf * (g * th).sin()).abs()).exp();
        break;
      }
      case PatternKind::CheekWrinkles:
        f = a * (b * r2.sqrt() + tf).sin();
        break;
      case PatternKind::Frown: {
        float d = b + tf;
        if (std::fabs(d) < 1e-9f) d = d < 0.0f ? -1e-9f : 1e-9f;
        f = a * (x * y / d).sin();
        break;
      }
      case PatternKind::Dimple:
        f = (r2 + tf).max(1e-9f).log();
        break;
      case PatternKind::EyePouch:
        f = ((x + a * tf).cos() + (y + b * tf).cos()).abs().pow(g) / std::max(tf, 1e-3f);
        break;
      case PatternKind::Formula:
        f.setZero();
        break;
    }
    for (int i = 0; i < m; ++i) out[begin + i] = static_cast<double>(f[i]);
  }
}

}  // namespace

void MIEN_KERNEL_NAME(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t, double* out) {
  const int blocks = (n + kBlock - 1) / kBlock;
  // Above 20,000 points on every core in chunks of 8 blocks (4,096 points, about 20 µs): a core another
  // process holds then takes fewer of them instead of holding the others up (core/base/parallel.h).
  if (n <= 20000) {
    evaluateBlocks(kind, p, u, v, n, t, out, 0, blocks);
    return;
  }
  parallelFor(blocks, 8, [&](int first, int last) { evaluateBlocks(kind, p, u, v, n, t, out, first, last); });
}

}  // namespace mien::detail_kernel
