// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// SIGINT and SIGTERM for the life of a long command (train, soak, experiment, the window):
// the one place they are handled. While a StopSignals lives, either signal only records
// itself (signal(), stop()) and writes a byte to a pipe a poll() loop can wait on (wake_fd()),
// so a signal that lands between a loop's check and its wait still wakes it. The destructor
// (also on an exception) puts back the handlers that were there before. A signal that was
// ignored when it was created (`pinball watch &` from a script) stays ignored. One at a time.
#include <atomic>
#include <csignal>

namespace pinball {

class StopSignals {
 public:
  struct Options {
    // Interrupted system calls restart (writes of a save finish); off, a signal wakes a
    // blocking waitpid() or poll() with EINTR.
    bool restart_syscalls = true;
    // A second signal takes the default action (Ctrl-C again ends a stuck save at once).
    bool second_one_kills = false;
  };
  StopSignals();
  explicit StopSignals(Options o);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal received (SIGINT or SIGTERM), 0 if none yet.
  int signal() const;
  // True once one was received; for loops and hooks that take a flag.
  const std::atomic<bool>& stop() const;
  // Readable once a signal was received.
  int wake_fd() const { return fds_[0]; }

 private:
  static constexpr int kSignals[2] = {SIGINT, SIGTERM};
  int fds_[2] = {-1, -1};
  struct sigaction old_[2]{};
  bool installed_[2] = {false, false};
};

}  // namespace pinball
