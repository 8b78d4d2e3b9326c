// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "lamp_roles.hpp"

#include <cstdlib>

namespace pinball::view {

LampRoles lamp_roles(const TableSpec& t) {
  LampRoles out;
  out.skill_of_lamp.assign(t.lamps.size(), -1);
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const LampSpec& lp = t.lamps[i];
    if (lp.shows.rfind("skill:", 0) == 0) {
      out.skill_lamps.push_back(static_cast<int>(i));
      for (std::size_t k = 0; k < t.rollovers.size(); ++k) {
        if (t.rollovers[k].name == lp.shows.substr(6)) out.skill_of_lamp[i] = static_cast<int>(k);
      }
    }
    if (lp.shows == "ball_save") out.save_lamp = static_cast<int>(i);
    if (lp.shows.rfind("multiplier:", 0) == 0) {
      out.multipliers.emplace_back(static_cast<int>(i), std::atoi(lp.shows.c_str() + 11));
    }
  }
  return out;
}

}  // namespace pinball::view
