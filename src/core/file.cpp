// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "pinball/core/check.hpp"

namespace pinball {

namespace {

// Removes PATH.tmp.PID files left by a writer that was killed (SIGKILL, power loss) before
// its rename. Only what is surely such a file: PID written as this process writes it (no
// leading zero, at most the system's pid_max), no process with that PID here, a regular file
// of this user, untouched for a minute (a writer on another machine sharing the folder over
// NFS has a PID this machine cannot see, but its file is fresh: it is being written).
void remove_stale_temporaries(const std::string& path) {
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp.";
  long pid_max = 4194304;  // the kernel's upper bound (PID_MAX_LIMIT on 64-bit)
  if (std::FILE* f = std::fopen("/proc/sys/kernel/pid_max", "r")) {
    if (std::fscanf(f, "%ld", &pid_max) != 1) pid_max = 4194304;
    std::fclose(f);
  }
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  const std::time_t now = std::time(nullptr);
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 7 || digits[0] == '0' ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::atol(digits.c_str());
    if (pid <= 0 || pid > pid_max || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
      continue;  // alive, or not ours to know
    const std::string full = slash == std::string::npos ? name : dir + name;
    struct stat st {};
    if (::lstat(full.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid() ||
        now - st.st_mtime < 60)
      continue;
    ::unlink(full.c_str());
  }
  ::closedir(d);
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view content, const std::string& what) {
  const std::string kind = what.empty() ? "" : " " + what;
  auto fail = [&](const char* verb, int err) {
    throw UserError(path + ": cannot " + (what.empty() ? "write" : verb) + kind + ": " +
                    std::strerror(err));
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw UserError(path + ": is not a regular file (" +
                    (what.empty() ? std::string("it") : "the" + kind) +
                    " is written to a new file, then renamed over the old one)");
  }
  remove_stale_temporaries(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", errno);
  auto abandon = [&](const char* verb) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(verb, err);
  };
  std::size_t off = 0;
  while (off < content.size()) {
    const ssize_t n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) abandon("write");
    off += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("flush");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("write", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("replace", err);
  }
  // Make the rename itself durable.
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace pinball
