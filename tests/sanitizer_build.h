#pragma once
// Whether this test program was built with ThreadSanitizer or AddressSanitizer (the `tsan` and
// `asan-ubsan` presets). Under TSan Leme runs 5-15x slower, under ASan about 2-3x, and both
// presets share two cores with the rest of the suite: a test whose goal is a wall-clock figure
// in milliseconds (the GUI's worst timer lateness, a step that must not wait for a device)
// cannot meet it there, and its figure says nothing about the ordinary build. Such a test still
// runs all it drives under the sanitizer, and prints its figure, but asserts the timing goal
// only when this is false; the ordinary build keeps every goal as it is.
// GCC defines __SANITIZE_THREAD__ / __SANITIZE_ADDRESS__; clang has __has_feature.

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define LEME_SANITIZER_BUILD 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer)
#define LEME_SANITIZER_BUILD 1
#endif
#endif
#ifndef LEME_SANITIZER_BUILD
#define LEME_SANITIZER_BUILD 0
#endif

namespace leme {
inline constexpr bool kSanitizerBuild = LEME_SANITIZER_BUILD != 0;
}  // namespace leme
