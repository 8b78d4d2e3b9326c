// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Writing an output file so that a crash, a full disk or Ctrl-C never leaves it half written:
// the bytes go to PATH.tmp.PID in the same folder, are fsync'ed, renamed over PATH, and the
// folder is fsync'ed. The old file stays whole until the new one is complete. A PATH.tmp.PID
// left by a writer that was killed before its rename (its process gone, the file a minute
// old, this user's) is removed.
#include <string>
#include <string_view>

namespace pinball {

// `what` names the file in errors ("agent file" gives "PATH: cannot create agent file: why");
// empty gives "PATH: cannot write: why". A PATH that exists and is no regular file (a
// device, a FIFO, a folder) is refused: the rename would replace it. Throws UserError.
void write_file_atomic(const std::string& path, std::string_view content,
                       const std::string& what = "");

}  // namespace pinball
