// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The names of an enum's values as the Python API spells them ("paper", "same-step"), one
// table serving both ways: name(value) and parse(name). The enum's values must be 0, 1, ...,
// N - 1 in the order of the names; each table's definition static_asserts its size against
// the enum's last value.
#include <array>
#include <cstddef>
#include <string>

#include "pinball/core/check.hpp"

namespace pinball::python {

template <class E, std::size_t N>
struct EnumNames {
  const char* what;  // what the names are of, for parse()'s message: "observation"
  std::array<const char*, N> names;

  const char* name(E e) const {
    const auto i = static_cast<std::size_t>(e);
    return i < N ? names[i] : "?";
  }
  // Throws UserError naming the known ones for anything else.
  E parse(const std::string& name) const {
    std::string known;
    for (std::size_t i = 0; i < N; ++i) {
      if (name == names[i]) return static_cast<E>(i);
      known += (i ? ", " : "") + std::string(names[i]);
    }
    throw UserError("unknown " + std::string(what) + " '" + name + "' (known: " + known + ")");
  }
};

}  // namespace pinball::python
