// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/text.hpp"

#include <gtest/gtest.h>

namespace pinball {
namespace {

TEST(Hex64, SixteenLowerCaseDigitsZeroPadded) {
  EXPECT_EQ(hex64(0), "0000000000000000");
  EXPECT_EQ(hex64(0xabcULL), "0000000000000abc");
  EXPECT_EQ(hex64(0xFEDCBA9876543210ULL), "fedcba9876543210");
  EXPECT_EQ(hex64(~0ULL), "ffffffffffffffff");
}

TEST(EditDistance, KnownValues) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("flail", ""), 5u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("cheat", "chaet"), 2u);
}

}  // namespace
}  // namespace pinball
