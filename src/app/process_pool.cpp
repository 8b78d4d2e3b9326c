// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The process pool of `pinball experiment` (process_pool.hpp): fork, `sh -c` in its own
// process group, a polling waitpid, stop signals forwarded to the running groups.
#include "process_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <map>

#include "pinball/core/check.hpp"

namespace pinball::app {

namespace {

using PoolClock = std::chrono::steady_clock;

// Starts `cmd` as `sh -c` in a process group of its own; returns its pid.
pid_t start_in_own_group(const std::string& cmd) {
  const pid_t pid = fork();
  if (pid < 0) throw UserError("cannot start a run: fork failed");
  if (pid == 0) {
    setpgid(0, 0);  // its own group, so an interrupt reaches train and eval alike
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

class Pool {
 public:
  Pool(const PoolTasks& t, const StopSignals& s, ProgressReport& p)
      : tasks_(t), signals_(s), progress_(p) {}

  PoolResult run() {
    while ((next_ < tasks_.count && !signals_.stop()) || !running_.empty()) {
      start_due();
      if (signals_.stop() && !forwarded_) {
        // Each command has its own process group (a terminal's Ctrl-C reaches only this
        // process): tell every running one to checkpoint and stop.
        for (const auto& [p, info] : running_) kill(-p, SIGINT);
        forwarded_ = true;
      }
      if (progress_.due()) {
        progress_.report(progress_now(), std::to_string(running_.size()) + " running");
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid == 0) {
        // Nothing ended: wait a little. Polling (not a blocking waitpid) means a signal that
        // arrives just after the check above is still forwarded within 50 ms.
        ::poll(nullptr, 0, 50);
        continue;
      }
      if (pid < 0) {
        if (errno == EINTR) continue;
        break;
      }
      reap(pid, status);
    }
    if (tasks_.count > 0) {
      if (signals_.stop()) {
        progress_.clear();
      } else {
        progress_.finish(static_cast<double>(result_.done + result_.failed),
                         result_.failed > 0 ? std::to_string(result_.failed) + " failed" : "");
      }
    }
    return result_;
  }

 private:
  // Starts commands while there is room and no stop signal.
  void start_due() {
    while (!signals_.stop() && next_ < tasks_.count &&
           static_cast<int>(running_.size()) < tasks_.jobs) {
      const std::size_t i = next_++;
      const std::string cmd = tasks_.start(i);
      const pid_t pid = start_in_own_group(cmd);
      running_[pid] = {i, PoolClock::now()};
    }
  }

  double progress_now() const {
    double d = static_cast<double>(result_.done + result_.failed);
    for (const auto& [p, info] : running_) d += tasks_.fraction(info.first);
    return d;
  }

  // A child ended: counted, and said.
  void reap(pid_t pid, int status) {
    auto it = running_.find(pid);
    if (it == running_.end()) return;
    PoolEnd e;
    e.index = it->second.first;
    e.seconds = std::chrono::duration<double>(PoolClock::now() - it->second.second).count();
    running_.erase(it);
    e.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && tasks_.succeeded(e.index);
    e.stopping = signals_.stop();
    if (e.ok) {
      ++result_.done;
    } else if (!e.stopping) {
      ++result_.failed;
    }
    e.ended = result_.done + result_.failed;
    progress_.clear();  // the command's line goes where the bar was; the bar comes back under it
    tasks_.ended(e);
  }

  const PoolTasks& tasks_;
  const StopSignals& signals_;
  ProgressReport& progress_;
  std::map<pid_t, std::pair<std::size_t, PoolClock::time_point>> running_;
  std::size_t next_ = 0;
  bool forwarded_ = false;
  PoolResult result_;
};

}  // namespace

PoolResult run_process_pool(const PoolTasks& tasks, const StopSignals& signals,
                            ProgressReport& progress) {
  return Pool(tasks, signals, progress).run();
}

}  // namespace pinball::app
