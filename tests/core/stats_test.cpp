#include "pinball/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pinball {
namespace {

TEST(RunningStats, MeanStdAndCiOfAKnownSample) {
  RunningStats s;
  for (double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) s.add(x);
  EXPECT_EQ(s.count(), 8);
  EXPECT_DOUBLE_EQ(s.mean(), 5.0);
  EXPECT_NEAR(s.stddev(), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(s.ci95_half_width(), 2.365 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-9);
}

TEST(RunningStats, EmptyAndSingleHaveNoSpread) {
  RunningStats s;
  EXPECT_EQ(s.mean(), 0.0);
  s.add(3);
  EXPECT_EQ(s.stddev(), 0.0);
  EXPECT_EQ(s.ci95_half_width(), 0.0);
}

TEST(StudentT, TableAndLargeSampleLimit) {
  EXPECT_NEAR(student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t975(30), 2.042, 1e-3);
  EXPECT_NEAR(student_t975(60), 2.000, 1e-3);
  EXPECT_NEAR(student_t975(120), 1.980, 1e-3);
  EXPECT_NEAR(student_t975(1000000), 1.960, 1e-3);
}

}  // namespace
}  // namespace pinball
