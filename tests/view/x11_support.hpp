// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The X11 tests' fixture base: a connection to the display DISPLAY names (Xvfb in CI), and the
// `pinball` child a test starts; a test is skipped only when there is no DISPLAY at all.
// clang-format off
#include <gtest/gtest.h>
#include "child.hpp"
#include <X11/Xlib.h>
// clang-format on

#include <chrono>
#include <cstdlib>
#include <memory>
#include <thread>

namespace pinball::view::x11_testing {

// Seconds on the steady clock.
inline double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class X11Test : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* d = std::getenv("DISPLAY");
    if (!d || !d[0]) GTEST_SKIP() << "no DISPLAY: the X11 tests need one (CI starts Xvfb)";
    // An X server without -noreset resets when its last client leaves (the previous test's)
    // and refuses connections meanwhile: retry for a moment.
    const double deadline = seconds_now() + 3;
    while (!(dpy_ = XOpenDisplay(nullptr)) && seconds_now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_NE(dpy_, nullptr) << "DISPLAY=" << d << " is set but cannot be opened";
  }
  void TearDown() override {
    child_.reset();
    if (dpy_) XCloseDisplay(dpy_);
  }
  // Whether SetUp went through (the derived fixture's SetUp goes on only then).
  bool set_up() const { return !IsSkipped() && !HasFatalFailure(); }

  Display* dpy_ = nullptr;
  std::unique_ptr<testing_support::Child> child_;
};

}  // namespace pinball::view::x11_testing
