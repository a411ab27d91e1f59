#pragma once
// Whether this test program is built with AddressSanitizer (the tree scripts/test builds). The tests
// whose subject is scale (a million vertices, writes long enough to be killed half-way) take a smaller
// size there and say so: the sanitizers make every step several times slower, and what they check
// (each memory access, each operation of Mien's code) does not depend on the size.

namespace mien::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace mien::test
