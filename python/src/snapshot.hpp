// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Environment::State (rl/environment.hpp: the game's snapshot, the observation, the tick count)
// as bytes, for pickling a Python environment. Every field, in declaration order; encode()
// checks that decode() gives the state back (==), so a field added to a State and not here is
// an error when pickling, not a silently different game after unpickling.
#include <string>

#include "pinball/rl/environment.hpp"

namespace pinball::python {

// Throws std::logic_error if the bytes would not decode to `s` (a field this file misses).
std::string encode_state(const Environment::State& s);
// Throws UserError for bytes that are not an encoded state of this format.
Environment::State decode_state(const std::string& bytes);

}  // namespace pinball::python
