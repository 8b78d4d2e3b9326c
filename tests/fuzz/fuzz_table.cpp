// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// libFuzzer entry point for the table harness (harness.hpp); built only with -DPINBALL_FUZZ=ON.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pinball::fuzz::table_one(data, size);
}
