// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Small text helpers shared by the layers' messages.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pinball {

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

// The one rule of "did you mean" for a name the user typed (a table, an agent): the entry of
// `names` nearest to `typed` by edit_distance (the first of equals), if it is near enough to
// be a typo of it: at most max(2, its length / 3) edits, and fewer than its length. "" if
// none is.
std::string nearest_name(std::string_view typed, const std::vector<std::string>& names);

// 16 lower-case hex digits, zero-padded: how fingerprints and hashes are written everywhere
// (replays, score files, run.txt).
std::string hex64(std::uint64_t v);

}  // namespace pinball
