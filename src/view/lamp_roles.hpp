// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// What the table's lamps show, as the playfield art reads it from their `shows` strings
// ([[lamps]] shows = "skill:ROLLOVER", "ball_save", "multiplier:N"). Internal to src/view: the
// one place the art parses them (table_art*.cpp take the roles from here).
#include <utility>
#include <vector>

#include "pinball/physics/table.hpp"

namespace pinball::view {

struct LampRoles {
  std::vector<int> skill_lamps;    // lamps that show a skill-shot lane, in file order
  std::vector<int> skill_of_lamp;  // per lamp: the rollover it shows, or -1
  int save_lamp = -1;              // the lamp that shows the ball saver, or -1
  // (lamp, the bonus multiplier it shows) for each multiplier insert, in file order.
  std::vector<std::pair<int, int>> multipliers;
};

LampRoles lamp_roles(const TableSpec& t);

}  // namespace pinball::view
