// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// What the game tests share.
#include <cstdint>

#include "pinball/game/game.hpp"

namespace pinball::testing_support {

// A game on `t` (of `balls` balls, from `seed`) with its first ball launched.
inline Game launched(const TableSpec& t, std::uint64_t seed = 1, int balls = 1) {
  Game g(t, seed, balls);
  g.launch();
  return g;
}

}  // namespace pinball::testing_support
