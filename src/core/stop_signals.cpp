// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/stop_signals.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace pinball {

namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_stop{false};
std::atomic<int> g_wake_fd{-1};
std::atomic<bool> g_active{false};

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop = true;
  const int fd = g_wake_fd;
  if (fd >= 0) {
    const char b = 1;
    [[maybe_unused]] const ssize_t n = ::write(fd, &b, 1);
  }
}

}  // namespace

StopSignals::StopSignals() : StopSignals(Options{}) {}

StopSignals::StopSignals(Options o) {
  if (g_active.exchange(true)) throw std::logic_error("StopSignals: one at a time");
  g_signal = 0;
  g_stop = false;
  if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0) {
    g_active = false;
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  g_wake_fd = fds_[1];
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = (o.restart_syscalls ? SA_RESTART : 0) | (o.second_one_kills ? SA_RESETHAND : 0);
  for (int k = 0; k < 2; ++k) {
    sigaction(kSignals[k], nullptr, &old_[k]);
    if (old_[k].sa_handler != SIG_IGN) installed_[k] = sigaction(kSignals[k], &sa, nullptr) == 0;
  }
}

StopSignals::~StopSignals() {
  for (int k = 0; k < 2; ++k) {
    if (installed_[k]) sigaction(kSignals[k], &old_[k], nullptr);
  }
  g_wake_fd = -1;
  ::close(fds_[0]);
  ::close(fds_[1]);
  g_active = false;
}

int StopSignals::signal() const {
  return g_signal;
}

const std::atomic<bool>& StopSignals::stop() const {
  return g_stop;
}

}  // namespace pinball
