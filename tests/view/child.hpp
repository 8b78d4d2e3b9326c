// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// A child process for the front-end tests: the real `pinball` binary, its stdout read line by
// line with timeouts, its exit status waited for with a timeout, killed if a test gives up.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pinball::testing_support {

class Child {
 public:
  // Runs PINBALL_BINARY with `args`; `env` entries "NAME=value" are set, "NAME" alone unset.
  explicit Child(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      dup2(err[1], 2);
      close(out[0]);
      close(out[1]);
      close(err[0]);
      close(err[1]);
      for (const std::string& e : env) {
        const auto eq = e.find('=');
        if (eq == std::string::npos) {
          unsetenv(e.c_str());
        } else {
          setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
        }
      }
      std::vector<char*> argv;
      std::string bin = PINBALL_BINARY;
      argv.push_back(bin.data());
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(bin.c_str(), argv.data());
      _exit(127);
    }
    close(out[1]);
    close(err[1]);
    out_ = out[0];
    err_ = err[0];
    fcntl(out_, F_SETFL, O_NONBLOCK);
    fcntl(err_, F_SETFL, O_NONBLOCK);
  }
  ~Child() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
    if (err_ >= 0) close(err_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }

  // The next stdout line (without '\n'), or nullopt after `timeout_s` seconds or at EOF.
  std::optional<std::string> line(double timeout_s) {
    const auto deadline = now() + timeout_s;
    for (;;) {
      const auto nl = buf_.find('\n');
      if (nl != std::string::npos) {
        std::string l = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return l;
      }
      const double left = deadline - now();
      if (left <= 0 || eof_) return std::nullopt;
      if (!fill(left)) return std::nullopt;
    }
  }

  // Reads lines until one satisfies `pred` (returned) or the timeout passes (nullopt).
  std::optional<std::string> wait_line(const std::function<bool(const std::string&)>& pred,
                                       double timeout_s) {
    const auto deadline = now() + timeout_s;
    for (;;) {
      const double left = deadline - now();
      if (left <= 0) return std::nullopt;
      auto l = line(left);
      if (!l) return std::nullopt;
      if (pred(*l)) return l;
    }
  }

  // The newest complete stdout line (waiting up to `timeout_s` for one); older ones are
  // dropped.
  std::optional<std::string> newest_line(double timeout_s) {
    drain();
    const auto nl = buf_.rfind('\n');
    if (nl == std::string::npos) return line(timeout_s);
    const std::string upto = buf_.substr(0, nl);
    buf_.erase(0, nl + 1);
    const auto prev = upto.rfind('\n');
    return prev == std::string::npos ? upto : upto.substr(prev + 1);
  }

  // Drains what stdout has now without waiting (keeps the child from blocking on a full pipe).
  void drain() {
    while (fill(0)) {
      if (buf_.size() > (1u << 20)) buf_.erase(0, buf_.size() - (1u << 16));
    }
  }

  // Waits for the exit; the exit code, or -1 if it did not exit in time (or died by signal).
  int wait_exit(double timeout_s) {
    const auto deadline = now() + timeout_s;
    while (now() < deadline) {
      drain();
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        read_stderr();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      usleep(5000);
    }
    return -1;
  }

  // Everything the child wrote to stderr so far.
  const std::string& stderr_text() {
    read_stderr();
    return err_text_;
  }

 private:
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool fill(double timeout_s) {
    pollfd p{out_, POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(timeout_s * 1000));
    if (r <= 0) return false;
    char b[4096];
    const ssize_t n = read(out_, b, sizeof b);
    if (n == 0) eof_ = true;
    if (n <= 0) return false;
    buf_.append(b, static_cast<std::size_t>(n));
    return true;
  }
  void read_stderr() {
    char b[4096];
    ssize_t n;
    while (err_ >= 0 && (n = read(err_, b, sizeof b)) > 0)
      err_text_.append(b, static_cast<std::size_t>(n));
  }

  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;
  bool eof_ = false, exited_ = false;
  std::string buf_, err_text_;
};

// The value of `key=` in a status line, or "" if absent.
inline std::string field(const std::string& status, const std::string& key) {
  const std::string k = " " + key + "=";
  auto a = status.find(k);
  if (a == std::string::npos) return "";
  a += k.size();
  const auto b = status.find(' ', a);
  return status.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

}  // namespace pinball::testing_support
