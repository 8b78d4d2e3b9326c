#pragma once
// Small text helpers shared by the layers' messages.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace pinball {

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

// 16 lower-case hex digits, zero-padded: how fingerprints and hashes are written everywhere
// (replays, score files, run.txt).
std::string hex64(std::uint64_t v);

}  // namespace pinball
