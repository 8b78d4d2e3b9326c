// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// An enum's value from the name the Python API spells it by ("paper", "same-step"), through
// the one name table (pinball/core/enum_names.hpp) that also gives the names.
#include <string>

#include "pinball/core/check.hpp"
#include "pinball/core/enum_names.hpp"

namespace pinball::python {

// The value named `name`; anything else throws UserError naming the known ones ("unknown
// observation 'x' (known: paper, state)").
template <class E, std::size_t N>
E parse_name(const EnumNames<E, N>& names, const char* what, const std::string& name) {
  if (const auto e = names.parse(name)) return *e;
  throw UserError("unknown " + std::string(what) + " '" + name + "' (known: " + names.joined() +
                  ")");
}

}  // namespace pinball::python
