// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Reading a small input file whole, with one set of clear errors; and writing an output file so
// that a crash, a full disk or Ctrl-C never leaves it half written: the bytes go to PATH.tmp.PID in
// the same folder, are fsync'ed, renamed over PATH, and the folder is fsync'ed. The old file stays
// whole until the new one is complete. A PATH.tmp.PID left by a writer that was killed before its
// rename (its process gone, the file a minute old, this user's) is removed.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace pinball {

// Reads the whole of `path`, which must be a regular file of at most `max_bytes` bytes. `what`
// names the file in errors, each "PATH: ..." ("table file" gives "PATH: cannot open table
// file: no such file"; empty gives "PATH: cannot open: no such file"):
//   cannot open WHAT: no such file       cannot open WHAT: <why> (Permission denied, ...)
//   is not a regular file (it is a directory)      is not a regular file (a FIFO, a device)
//   WHAT is too large (N bytes; the limit is 1 MiB)          cannot read WHAT: <why>
// `check_head`, if given, sees the first `head_bytes` bytes (all of a shorter file) before the
// rest is read, and may throw to refuse the file unread (a large file of something else).
// Throws UserError.
std::string read_small_file(const std::string& path, std::size_t max_bytes, const std::string& what,
                            std::size_t head_bytes = 0,
                            const std::function<void(std::string_view)>& check_head = {});
// The same, but a file that does not exist is std::nullopt, not an error.
std::optional<std::string> read_small_file_if_any(
    const std::string& path, std::size_t max_bytes, const std::string& what,
    std::size_t head_bytes = 0, const std::function<void(std::string_view)>& check_head = {});
// The first `n` bytes of the regular file `path` (all of a shorter one), whatever its size;
// the same errors. Throws UserError.
std::string read_file_head(const std::string& path, std::size_t n, const std::string& what);

// `what` names the file in errors ("agent file" gives "PATH: cannot create agent file: why");
// empty gives "PATH: cannot write: why". A PATH that exists and is no regular file (a
// device, a FIFO, a folder) is refused: the rename would replace it. Throws UserError.
void write_file_atomic(const std::string& path, std::string_view content,
                       const std::string& what = "");

}  // namespace pinball
