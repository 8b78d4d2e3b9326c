// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The bodies of the libFuzzer harnesses, shared by the fuzz targets (fuzz_*.cpp, built with
// -DPINBALL_FUZZ=ON and clang) and by the regression test (regress_test.cpp, in the normal
// suite), which replays every saved crashing input and the seed corpora through them.
//
// Each function feeds one input to a loader. An expected rejection (TableError / UserError with
// a message naming the input) returns 0. Anything else escapes: a crash, a sanitizer report, an
// unexpected exception, or a FuzzFailure when a property of an accepted input does not hold.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pinball::fuzz {

// A broken property of an input the loader accepted (never caught by the harnesses).
class FuzzFailure : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// parse_table on the bytes as TOML text; an accepted table is then built into a World and a
// short ball is played with flipper presses (finite state throughout).
int table_one(const std::uint8_t* data, std::size_t size);
// load_agent_bytes on the bytes for each shipped table, as given and with the checksum fixed
// up (so mutations reach the structure behind it); an accepted agent acts, and its learned
// state saves and reloads to the same bytes.
int agent_one(const std::uint8_t* data, std::size_t size);
// read_scores on the bytes as a scores file and parse_score_line on each line; every record
// is well formed and survives format_score_line -> parse_score_line unchanged.
int scores_one(const std::uint8_t* data, std::size_t size);

}  // namespace pinball::fuzz
