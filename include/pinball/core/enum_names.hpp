// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The names of an enumeration's values, one table indexed by the value, in place of a switch
// that returns a string per case. For an enumeration that runs from 0 without gaps (no
// enumerator given a value of its own); the table must name every enumerator, which the
// compiler checks against the last one:
//   constexpr auto kNames = enum_names<Colour::kBlue>({"red", "green", "blue"});
//   const char* to_string(Colour c) { return kNames[c]; }  // "?" for a value out of range
//   kNames.parse("green")  // Colour::kGreen; std::nullopt for a name not in the table
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace pinball {

template <class E, std::size_t N>
class EnumNames {
  static_assert(std::is_enum_v<E>);

 public:
  constexpr explicit EnumNames(const std::array<const char*, N>& names) : names_(names) {}
  // The name of e, or "?" for a value outside the enumeration (a cast from a bad number).
  constexpr const char* operator[](E e) const {
    const auto i = static_cast<std::size_t>(e);
    return i < N ? names_[i] : "?";
  }
  // The value named `name`, or nullopt.
  constexpr std::optional<E> parse(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (name == names_[i]) return static_cast<E>(i);
    }
    return std::nullopt;
  }
  // The names, joined by ", " (for a message that lists the known ones).
  std::string joined() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + std::string(names_[i]);
    return out;
  }

 private:
  std::array<const char*, N> names_;
};

// The names of the values 0 .. Last of Last's enumeration, in order.
template <auto Last, std::size_t N>
constexpr EnumNames<decltype(Last), N> enum_names(const char* const (&names)[N]) {
  static_assert(static_cast<std::size_t>(Last) + 1 == N, "one name for each enumerator");
  std::array<const char*, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = names[i];
  return EnumNames<decltype(Last), N>(a);
}

}  // namespace pinball
