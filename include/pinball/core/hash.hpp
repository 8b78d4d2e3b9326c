// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// FNV-1a 64-bit hashing of raw bits, for golden-hash determinism tests and fingerprints.
#include <cstdint>
#include <cstring>
#include <string_view>

namespace pinball {

class Hasher {
 public:
  void add_bytes(const void* data, std::size_t n);
  void add(double x) { add_bytes(&x, sizeof x); }
  void add(std::uint64_t x) { add_bytes(&x, sizeof x); }
  void add(std::string_view s) { add_bytes(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace pinball
