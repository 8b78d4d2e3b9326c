// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Seeded random numbers: xoshiro256** (Blackman & Vigna 2018), seeded through splitmix64.
// Our own generator and our own conversions, so a seed gives the same stream on every
// platform and library version (std:: distributions are not portable).
#include <array>
#include <cstdint>

namespace pinball {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) { reseed(seed); }
  void reseed(std::uint64_t seed);

  std::uint64_t next_u64();
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0: draws below 2^64 mod n are rejected, then x % n
  // (unbiased; one division per draw).
  std::uint64_t below(std::uint64_t n);

  using State = std::array<std::uint64_t, 4>;
  const State& state() const { return s_; }
  void set_state(const State& s) { s_ = s; }
  bool operator==(const Rng&) const = default;

 private:
  State s_{};
};

// Derive an independent seed from a base seed and a stream index (splitmix64 mixing).
std::uint64_t derive_seed(std::uint64_t base, std::uint64_t stream);

}  // namespace pinball
