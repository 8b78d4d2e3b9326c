// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// ZeroedVector: tables that start as zeros without being written (core/zeroed.hpp).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "pinball/core/zeroed.hpp"

namespace pinball {
namespace {

TEST(ZeroedVector, StartsAsPositiveZerosEveryTimeItIsMadeAnew) {
  for (int round = 0; round < 3; ++round) {
    ZeroedVector v(1 << 20);  // large enough for calloc to hand over fresh pages
    ASSERT_EQ(v.size(), std::size_t{1} << 20);
    std::uint64_t bits = 0;
    for (double x : v) bits |= std::bit_cast<std::uint64_t>(x);
    EXPECT_EQ(bits, 0u) << "round " << round;
    for (std::size_t i = 0; i < v.size(); i += 4093) v[i] = 1.5 + static_cast<double>(i);
    v = ZeroedVector(v.size());  // as the agents remake their tables
    bits = 0;
    for (double x : v) bits |= std::bit_cast<std::uint64_t>(x);
    EXPECT_EQ(bits, 0u) << "round " << round << ", remade";
  }
  ZeroedVector small(3);
  small.push_back(2.0);  // growth keeps the values and the zeros
  EXPECT_EQ(small, ZeroedVector({0.0, 0.0, 0.0, 2.0}));
}

}  // namespace
}  // namespace pinball
