// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Tests that repeat one check over many random cases (balls, flipper poses, kill moments) run
// a third of their cases under AddressSanitizer + UBSan (the asan preset, where each case
// costs 5 to 20 times more); the optimised suite runs them all. The sanitizers look for
// memory errors and undefined behaviour in the code a case runs, which a third of the
// cases still run; the counts that matter statistically stay whole in the optimised suite.
// docs/reliability.md says which tests these are.

namespace pinball_test {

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

// The figures of a seeded run (steps played, bounces, balls that drained...) are exact in the
// optimised build (g++); the sanitized build (clang++, other code generation) rounds some last
// bits differently, so its seeded balls go other ways. Tests check such figures exactly only
// where kExactFigures, and what they stand for (an invariant, a bound) in every build.
inline constexpr bool kExactFigures = !kSanitized;

// n cases, or a third of them (rounded up) under the sanitizers.
constexpr int cases(int n) {
  return kSanitized ? (n + 2) / 3 : n;
}

}  // namespace pinball_test
