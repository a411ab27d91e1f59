#include "core/detail/pattern_kernel.h"

namespace mien::detail_kernel {

void patternKernel(PatternKind kind, const PatternParams& p, const double* u, const double* v, int n, double t, double* out) {
#if defined(__x86_64__) && defined(MIEN_HAVE_X86_KERNELS)
  static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx512) return patternKernelAvx512(kind, p, u, v, n, t, out);
  if (avx2) return patternKernelAvx2(kind, p, u, v, n, t, out);
#endif
  patternKernelBaseline(kind, p, u, v, n, t, out);
}

}  // namespace mien::detail_kernel
