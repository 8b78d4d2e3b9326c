// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Checks that print both operands, at two levels (below). Errors a user causes at the edges
// (files, CLI arguments) are UserError instead.
#include <sstream>
#include <stdexcept>
#include <string>

namespace pinball {

// An error a user caused (bad file, bad argument). The CLI maps it to exit code 2.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void check_failed(const char* file, int line, const std::string& what);

}  // namespace pinball

// Two levels, as OpenSpiel's SPIEL_CHECK and SPIEL_DCHECK:
// - PINBALL_CHECK*: always on, release builds too. For the entry points that Python and the
//   tools reach (a wrong size, an out-of-range side): a misuse is an error, never silence.
// - PINBALL_DCHECK*: debug builds only (NDEBUG unset), compiled out in release. For the hot
//   loop (the physics step, the network's inner loops, the RNG).
// Both throw std::logic_error (check_failed) naming the file, the line and both operands.
#define PINBALL_CHECK_OP_(a, b, op)                                                       \
  do {                                                                                    \
    const auto& pinball_a_ = (a);                                                         \
    const auto& pinball_b_ = (b);                                                         \
    if (!(pinball_a_ op pinball_b_)) {                                                    \
      std::ostringstream pinball_os_;                                                     \
      pinball_os_ << #a " " #op " " #b " (" << pinball_a_ << " vs " << pinball_b_ << ")"; \
      ::pinball::check_failed(__FILE__, __LINE__, pinball_os_.str());                     \
    }                                                                                     \
  } while (0)
#define PINBALL_CHECK(cond)                                          \
  do {                                                               \
    if (!(cond)) ::pinball::check_failed(__FILE__, __LINE__, #cond); \
  } while (0)

#define PINBALL_CHECK_LT(a, b) PINBALL_CHECK_OP_(a, b, <)
#define PINBALL_CHECK_LE(a, b) PINBALL_CHECK_OP_(a, b, <=)
#define PINBALL_CHECK_GT(a, b) PINBALL_CHECK_OP_(a, b, >)
#define PINBALL_CHECK_GE(a, b) PINBALL_CHECK_OP_(a, b, >=)
#define PINBALL_CHECK_EQ(a, b) PINBALL_CHECK_OP_(a, b, ==)

#ifndef NDEBUG
#define PINBALL_DCHECK(cond) PINBALL_CHECK(cond)
#define PINBALL_DCHECK_OP_(a, b, op) PINBALL_CHECK_OP_(a, b, op)
#else
#define PINBALL_DCHECK(cond) \
  do {                       \
  } while (0)
#define PINBALL_DCHECK_OP_(a, b, op) \
  do {                               \
  } while (0)
#endif
#define PINBALL_DCHECK_LT(a, b) PINBALL_DCHECK_OP_(a, b, <)
#define PINBALL_DCHECK_LE(a, b) PINBALL_DCHECK_OP_(a, b, <=)
#define PINBALL_DCHECK_GT(a, b) PINBALL_DCHECK_OP_(a, b, >)
#define PINBALL_DCHECK_GE(a, b) PINBALL_DCHECK_OP_(a, b, >=)
#define PINBALL_DCHECK_EQ(a, b) PINBALL_DCHECK_OP_(a, b, ==)
