#include "pinball/core/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "pinball/core/check.hpp"

namespace pinball {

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
