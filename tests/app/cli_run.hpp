// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Runs the real `pinball` binary as a user would, for the CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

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

// `pinball ARGS` through the shell (so ARGS may hold redirections and env).
inline Result run(const std::string& args) {
  return run_cmd(std::string(PINBALL_BINARY) + " " + args);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace pinball_test
