// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Checks for the hot loop: they print both operands. Fatal in debug builds (NDEBUG unset),
// compiled out in release builds. Errors at the edges (files, CLI) are exceptions instead.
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

#ifndef NDEBUG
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
#else
#define PINBALL_CHECK_OP_(a, b, op) \
  do {                              \
  } while (0)
#define PINBALL_CHECK(cond) \
  do {                      \
  } while (0)
#endif

#define PINBALL_CHECK_LT(a, b) PINBALL_CHECK_OP_(a, b, <)
#define PINBALL_CHECK_LE(a, b) PINBALL_CHECK_OP_(a, b, <=)
#define PINBALL_CHECK_GT(a, b) PINBALL_CHECK_OP_(a, b, >)
#define PINBALL_CHECK_GE(a, b) PINBALL_CHECK_OP_(a, b, >=)
#define PINBALL_CHECK_EQ(a, b) PINBALL_CHECK_OP_(a, b, ==)
