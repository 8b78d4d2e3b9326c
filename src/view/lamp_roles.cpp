// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "lamp_roles.hpp"

namespace pinball::view {

// From the lamps' resolved `lit_by` (resolve_spec): no string is read here.
LampRoles lamp_roles(const TableSpec& t) {
  LampRoles out;
  out.skill_of_lamp.assign(t.lamps.size(), -1);
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const LampShows& by = t.lamps[i].lit_by;
    if (by.kind == LampShows::Kind::kSkill) {
      out.skill_lamps.push_back(static_cast<int>(i));
      out.skill_of_lamp[i] = by.rollover;
    }
    if (by.kind == LampShows::Kind::kBallSave) out.save_lamp = static_cast<int>(i);
    if (by.kind == LampShows::Kind::kMultiplier) {
      out.multipliers.emplace_back(static_cast<int>(i), by.multiplier);
    }
  }
  return out;
}

}  // namespace pinball::view
