// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Runs the real `pinball` binary as a user would, for the CLI tests.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "../test_files.hpp"
#include "pinball/rl/agent_file.hpp"

namespace pinball_test {

struct Result {
  int code = -1;    // exit code, -1 if killed by a signal
  std::string out;  // stdout and stderr together
};

// Runs a shell command; its stderr joins stdout unless `merge_stderr` is false (for a `cmd`
// that redirects them itself).
inline Result run_cmd(const std::string& cmd, bool merge_stderr = true) {
  Result r;
  FILE* p = popen((merge_stderr ? cmd + " 2>&1" : cmd).c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Whether `r` exited with `code` and its output says each of `words`; what was not so, and the
// output, otherwise.
inline ::testing::AssertionResult exits_saying(const Result& r, int code,
                                               const std::vector<std::string>& words) {
  std::string wrong;
  if (r.code != code) wrong += "exit " + std::to_string(r.code) + ", not " + std::to_string(code);
  for (const std::string& w : words) {
    if (r.out.find(w) == std::string::npos)
      wrong += (wrong.empty() ? "" : "; ") + ("no '" + w + "'");
  }
  if (wrong.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << wrong << " in:\n" << r.out;
}

// `pinball ARGS` through the shell (so ARGS may hold redirections and env).
inline Result run(const std::string& args) {
  return run_cmd(std::string(PINBALL_BINARY) + " " + args);
}

// A fresh folder `base`_XXXXXX under `parent` (the test's temporary folder by default).
inline std::string make_temp_dir(const std::string& base, const std::string& parent = "") {
  std::string t = (parent.empty() ? ::testing::TempDir() : parent) + "/" + base + "_XXXXXX";
  return std::string(mkdtemp(t.data()));
}

// A folder of this test process's own for the files of the CLI tests, made at its first use
// (a test that writes there names its files apart from the others').
inline const std::string& scratch_dir() {
  static const std::string d = make_temp_dir("pinball_cli");
  return d;
}

// Polls `reached` (every millisecond) until it is true or `seconds` have passed; returns
// whether it became true. For waiting on what a child process writes, not on time.
template <class Pred>
bool wait_until(Pred reached, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!reached()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Whether the agent file at `path` holds a checkpoint at ball `balls` or later (false while
// it is missing or being replaced).
inline bool checkpoint_at(const std::string& path, const pinball::TableSpec& table,
                          std::int64_t balls) {
  try {
    return pinball::load_agent(path, table).train.balls_done >= balls;
  } catch (const std::exception&) {
    return false;
  }
}

// Sends `sig` to the child `pid` where the test has seen it get to, with no timing guess: the
// child is stopped (SIGSTOP), known to be stopped (waitpid with WUNTRACED), sent the signal,
// then continued (SIGCONT), so it handles the signal as it runs on from that point. False if
// it could not be stopped (it had ended: `status` then holds its exit status, reaped).
inline bool signal_at_stop(pid_t pid, int sig, int* status) {
  *status = 0;
  if (kill(pid, SIGSTOP) != 0) return false;
  if (waitpid(pid, status, WUNTRACED) != pid || !WIFSTOPPED(*status)) return false;
  kill(pid, sig);
  kill(pid, SIGCONT);
  return true;
}

}  // namespace pinball_test
