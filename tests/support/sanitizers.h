#pragma once
// Whether this test program is built with AddressSanitizer (the tree scripts/test builds). The tests
// whose subject is scale (a million vertices, writes long enough to be killed half-way) take a smaller
// size there and say so: the sanitizers make every step several times slower, and what they check
// (each memory access, each operation of Mien's code) does not depend on the size.

#if defined(__SANITIZE_ADDRESS__)
#define MIEN_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MIEN_TEST_ASAN 1
#endif
#endif

namespace mien::test {

#ifdef MIEN_TEST_ASAN
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace mien::test
