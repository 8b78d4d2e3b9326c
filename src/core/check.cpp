// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/check.hpp"

namespace pinball {

void check_failed(const char* file, int line, const std::string& what) {
  std::ostringstream os;
  os << file << ":" << line << ": check failed: " << what;
  throw std::logic_error(os.str());
}

}  // namespace pinball
