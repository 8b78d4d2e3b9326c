// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// A pool of shell commands run as child processes, a few at a time (`pinball experiment`'s
// runs). Each command is `sh -c` in its own process group, so that a terminal's Ctrl-C reaches
// only this process, which forwards it: once `signals` says stop, every running command's
// group gets SIGINT (train checkpoints and stops) and no more start. Progress goes to stderr
// through a ProgressReport (a fraction of a running command counts).
#include <cstddef>
#include <functional>
#include <string>

#include "commands.hpp"
#include "pinball/core/stop_signals.hpp"

namespace pinball::app {

// How a command of the pool ended.
struct PoolEnd {
  std::size_t index = 0;
  bool ok = false;        // exited 0 and `succeeded` said so
  bool stopping = false;  // a stop signal had been received
  double seconds = 0;     // from its start
  std::size_t ended = 0;  // commands ended so far, this one included (done and failed)
};

struct PoolTasks {
  std::size_t count = 0;
  int jobs = 1;  // commands at a time
  // Prepares command i just before it starts and returns its shell command.
  std::function<std::string(std::size_t)> start;
  // How far running command i is, 0..1, for the progress report.
  std::function<double(std::size_t)> fraction;
  // Whether command i, which exited 0, did its work.
  std::function<bool(std::size_t)> succeeded;
  // Called as each command ends, after the progress bar is wiped off its line.
  std::function<void(const PoolEnd&)> ended;
};

struct PoolResult {
  std::size_t done = 0;
  std::size_t failed = 0;  // ended without success before a stop signal
};

// Runs the commands until every one has ended, or after a stop signal until the running ones
// have ended. The last progress report is drawn (or the bar wiped, after a stop) when there
// were any.
PoolResult run_process_pool(const PoolTasks& tasks, const StopSignals& signals,
                            ProgressReport& progress);

}  // namespace pinball::app
