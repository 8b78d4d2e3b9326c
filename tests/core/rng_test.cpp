// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pinball {
namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(5), b(5), c(6);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    (void)c;
  }
  Rng d(5);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += d.next_u64() == c.next_u64();
  EXPECT_EQ(same, 0);
}

TEST(Rng, KnownFirstOutputsPinTheGenerator) {
  // xoshiro256** seeded by splitmix64(0): the reference implementation's first output.
  Rng r(0);
  EXPECT_EQ(r.next_u64(), 0x99ec5f36cb75f2b4ull);
}

TEST(Rng, UniformIsInRangeWithTheRightMean) {
  Rng r(1);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(Rng, BelowIsUnbiasedAcrossBuckets) {
  Rng r(2);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 300000; ++i) counts[r.below(3)]++;
  for (int c : counts) EXPECT_NEAR(c, 100000, 1500);
}

TEST(Rng, StateRoundTripContinuesTheStream) {
  Rng a(9);
  a.next_u64();
  Rng b(0);
  b.set_state(a.state());
  EXPECT_EQ(a.next_u64(), b.next_u64());
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
}

}  // namespace
}  // namespace pinball
