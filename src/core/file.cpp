// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <utility>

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

// "1 MiB", "8 GiB", "4096 bytes".
std::string size_text(std::size_t bytes) {
  constexpr std::size_t kKiB = 1024, kMiB = kKiB * 1024, kGiB = kMiB * 1024;
  for (const auto& [unit, name] : {std::pair{kGiB, " GiB"}, {kMiB, " MiB"}, {kKiB, " KiB"}}) {
    if (bytes >= unit && bytes % unit == 0) return std::to_string(bytes / unit) + name;
  }
  return std::to_string(bytes) + " bytes";
}

// Reads `path` (at most `max_bytes`, or only `head_bytes` when `head_only`); nullopt for a
// file that does not exist when `missing_ok`.
std::optional<std::string> read_file(const std::string& path, std::size_t max_bytes,
                                     const std::string& what, std::size_t head_bytes,
                                     const std::function<void(std::string_view)>& check_head,
                                     bool missing_ok, bool head_only) {
  const std::string kind = what.empty() ? "" : " " + what;
  auto fail = [&](const std::string& why) { throw UserError(path + ": " + why); };
  struct stat st {};
  // stat before open: opening a FIFO would wait for a writer.
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT && missing_ok) return std::nullopt;
    fail("cannot open" + kind + ": " +
         (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
  }
  if (S_ISDIR(st.st_mode)) fail("is not a regular file (it is a directory)");
  if (!S_ISREG(st.st_mode)) fail("is not a regular file");
  const std::string too_large = (what.empty() ? "the file" : what) + " is too large";
  if (!head_only && static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    fail(too_large + " (" + std::to_string(st.st_size) + " bytes; the limit is " +
         size_text(max_bytes) + ")");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail("cannot open" + kind + ": " + std::strerror(errno));
  std::string text;
  if (!head_only)
    text.reserve(std::min<std::size_t>(static_cast<std::size_t>(st.st_size), max_bytes) + 1);
  // Reads until `text` holds `want` bytes or the file ends; false (errno set) on an error.
  auto read_up_to = [&](std::size_t want) {
    while (text.size() < want) {
      const std::size_t at = text.size();
      text.resize(std::min(want, at + (std::size_t{1} << 16)));
      const ssize_t n = ::read(fd, text.data() + at, text.size() - at);
      if (n < 0 && errno == EINTR) {
        text.resize(at);
        continue;
      }
      text.resize(at + static_cast<std::size_t>(std::max<ssize_t>(n, 0)));
      if (n < 0) return false;
      if (n == 0) break;
    }
    return true;
  };
  try {
    if (!read_up_to(head_only ? head_bytes : std::min(head_bytes, max_bytes + 1))) {
      fail("cannot read" + kind + ": " + std::strerror(errno));
    }
    if (check_head) check_head(std::string_view(text).substr(0, head_bytes));
    if (!head_only && !read_up_to(max_bytes + 1)) {
      fail("cannot read" + kind + ": " + std::strerror(errno));
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  if (!head_only && text.size() > max_bytes) {
    fail(too_large + " (it grew while it was read; the limit is " + size_text(max_bytes) + ")");
  }
  return text;
}

}  // namespace

std::string read_small_file(const std::string& path, std::size_t max_bytes, const std::string& what,
                            std::size_t head_bytes,
                            const std::function<void(std::string_view)>& check_head) {
  return *read_file(path, max_bytes, what, head_bytes, check_head, false, false);
}

std::optional<std::string> read_small_file_if_any(
    const std::string& path, std::size_t max_bytes, const std::string& what, std::size_t head_bytes,
    const std::function<void(std::string_view)>& check_head) {
  return read_file(path, max_bytes, what, head_bytes, check_head, true, false);
}

std::string read_file_head(const std::string& path, std::size_t n, const std::string& what) {
  return *read_file(path, n, what, n, {}, false, true);
}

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
