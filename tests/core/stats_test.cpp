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

// Student's sleep data (Cushny and Peebles, the paired example of R's t.test): extra hours
// of sleep with two drugs in the same 10 patients. R: t.test(extra ~ group, paired = TRUE)
// gives a mean difference of -1.58 with the 95% CI [-2.4598858, -0.7001142].
TEST(PairedDifference, MatchesRsPairedTTestOnTheSleepData) {
  const std::vector<double> drug1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> drug2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  const PairedDifference p = paired_difference(drug1, drug2);
  EXPECT_EQ(p.n, 10);
  EXPECT_NEAR(p.mean_a, 0.75, 1e-12);
  EXPECT_NEAR(p.mean_b, 2.33, 1e-12);
  EXPECT_NEAR(p.mean_diff, -1.58, 1e-12);
  EXPECT_NEAR(p.sd_diff, 1.229995, 1e-6);
  EXPECT_NEAR(p.low(), -2.4598858, 2e-4);  // t(0.975, 9) is tabled to 3 decimals
  EXPECT_NEAR(p.high(), -0.7001142, 2e-4);
  EXPECT_TRUE(p.has_ci);
  EXPECT_TRUE(p.excludes_zero());
}

TEST(PairedDifference, PairingRemovesTheSharedBallToBallNoise) {
  // Both players score the ball's luck plus their own skill: the luck is large, the skill
  // difference small. Unpaired, the luck would swamp it; paired, it cancels exactly.
  std::vector<double> a, b;
  for (int i = 0; i < 8; ++i) {
    const double luck = 100.0 * ((i * 37) % 11);
    a.push_back(luck + 5 + (i % 2));
    b.push_back(luck + (i % 2));
  }
  const PairedDifference p = paired_difference(a, b);
  EXPECT_DOUBLE_EQ(p.mean_diff, 5.0);
  EXPECT_NEAR(p.sd_diff, 0.0, 1e-9);
  EXPECT_NEAR(p.ci95_half_width, 0.0, 1e-9);
}

TEST(PairedDifference, OnePairHasNoIntervalAndExtraBallsAreIgnored) {
  const PairedDifference p = paired_difference({10, 20, 30}, {4});
  EXPECT_EQ(p.n, 1);
  EXPECT_DOUBLE_EQ(p.mean_diff, 6.0);
  EXPECT_FALSE(p.has_ci);
  EXPECT_FALSE(p.excludes_zero());
  EXPECT_EQ(paired_difference({}, {}).n, 0);
}

}  // namespace
}  // namespace pinball
