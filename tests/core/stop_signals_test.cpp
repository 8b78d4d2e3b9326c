// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The one stop-signal guard: a signal is recorded and wakes a poll(), the handlers that were
// there before come back when the guard goes, an ignored signal stays ignored.
#include "pinball/core/stop_signals.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <csignal>

namespace pinball {
namespace {

volatile std::sig_atomic_t g_custom = 0;
extern "C" void custom_handler(int sig) {
  g_custom = sig;
}

// `handler` for `sig` while it lives (the handler there before it, back after).
class HandlerWhile {
 public:
  HandlerWhile(int sig, void (*handler)(int)) : sig_(sig) {
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    installed_ = sigaction(sig_, &sa, &old_) == 0;
  }
  ~HandlerWhile() {
    if (installed_) sigaction(sig_, &old_, nullptr);
  }
  HandlerWhile(const HandlerWhile&) = delete;
  HandlerWhile& operator=(const HandlerWhile&) = delete;
  bool installed() const { return installed_; }

 private:
  int sig_;
  struct sigaction old_ {};
  bool installed_ = false;
};

TEST(StopSignals, RecordsTheSignalWakesAPollAndRestoresTheHandlerBefore) {
  const HandlerWhile custom(SIGTERM, custom_handler);
  ASSERT_TRUE(custom.installed());
  g_custom = 0;
  {
    const StopSignals guard;
    EXPECT_EQ(guard.signal(), 0);
    EXPECT_FALSE(guard.stop());
    pollfd p{guard.wake_fd(), POLLIN, 0};
    EXPECT_EQ(::poll(&p, 1, 0), 0) << "nothing to read before a signal";
    std::raise(SIGTERM);
    EXPECT_EQ(guard.signal(), SIGTERM);
    EXPECT_TRUE(guard.stop());
    EXPECT_EQ(::poll(&p, 1, 0), 1) << "the pipe wakes a poll loop";
    EXPECT_EQ(g_custom, 0) << "the guard's handler ran, not the one before";
  }
  std::raise(SIGTERM);
  EXPECT_EQ(g_custom, SIGTERM) << "the handler from before the guard is back";
}

TEST(StopSignals, AnIgnoredSignalStaysIgnoredAndANewGuardStartsClean) {
  const HandlerWhile ignored(SIGINT, SIG_IGN);
  ASSERT_TRUE(ignored.installed());
  {
    const StopSignals guard;
    std::raise(SIGINT);  // ignored: no stop
    EXPECT_FALSE(guard.stop());
    std::raise(SIGTERM);
    EXPECT_EQ(guard.signal(), SIGTERM);
  }
  {
    const StopSignals again;
    EXPECT_EQ(again.signal(), 0) << "a new guard forgets the last one's signal";
    EXPECT_THROW(StopSignals second, std::logic_error) << "one at a time";
  }
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
}

}  // namespace
}  // namespace pinball
