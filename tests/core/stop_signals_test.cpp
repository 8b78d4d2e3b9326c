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

TEST(StopSignals, RecordsTheSignalWakesAPollAndRestoresTheHandlerBefore) {
  struct sigaction sa {
  }, old{};
  sa.sa_handler = custom_handler;
  sigemptyset(&sa.sa_mask);
  ASSERT_EQ(sigaction(SIGTERM, &sa, &old), 0);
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
  sigaction(SIGTERM, &old, nullptr);
}

TEST(StopSignals, AnIgnoredSignalStaysIgnoredAndANewGuardStartsClean) {
  struct sigaction ign {
  }, old{};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  ASSERT_EQ(sigaction(SIGINT, &ign, &old), 0);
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
  sigaction(SIGINT, &old, nullptr);
}

}  // namespace
}  // namespace pinball
