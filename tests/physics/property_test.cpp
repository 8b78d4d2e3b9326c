// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Property tests over every shipped table: thousands of launches with random flipper play
// (presses, holds and releases at random moments). No NaN, the ball never leaves the
// playfield, and every ball ends.
#include <gtest/gtest.h>

#include <cmath>

#include "../sanitized.hpp"
#include "../test_tables.hpp"
#include "pinball/game/game.hpp"

namespace pinball {
namespace {

// A shipped table and a game of one ball on it.
class EveryShippedTable : public ::testing::TestWithParam<const char*> {
 protected:
  const TableSpec t = load_table(testing_support::shipped(GetParam()));
  Game g{t, 1, 1};
};

TEST_P(EveryShippedTable, RandomLaunchesStayInsideAndEnd) {
  Rng input(99);
  // Sliding along a concave wall of radius R, a step's straight chord overlaps it by
  // v^2 dt^2 / 2R (70 um at 6 m/s on the top arc) until the next step pushes the ball back;
  // allow 0.2 mm. Tunnelling through a wall is tested separately, and would exceed this.
  const double r = t.ball_radius - 2e-4;
  const std::int64_t max_steps = static_cast<std::int64_t>(t.max_ball_time / t.time_step) + 2;
  int ends[5] = {0, 0, 0, 0, 0};
  const int kBalls = pinball_test::cases(2000);
  for (int ball = 0; ball < kBalls; ++ball) {
    g.new_game(derive_seed(12345, static_cast<std::uint64_t>(ball)));
    g.launch();
    std::int64_t steps = 0;
    while (g.ball_in_play()) {
      if (input.uniform() < 0.01) g.press(kLeft, !g.world().flipper_up(kLeft));
      if (input.uniform() < 0.01) g.press(kRight, !g.world().flipper_up(kRight));
      g.step();
      ++steps;
      const Vec2& p = g.world().ball_position();
      const Vec2& v = g.world().ball_velocity();
      ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(v.x()) &&
                  std::isfinite(v.y()))
          << "ball " << ball << " step " << steps;
      if (g.ball_in_play()) {
        ASSERT_GE(p.x(), r) << "ball " << ball << " step " << steps;
        ASSERT_LE(p.x(), t.width - r) << "ball " << ball << " step " << steps;
        ASSERT_LE(p.y(), t.height - r) << "ball " << ball << " step " << steps;
      }
      ASSERT_LE(steps, max_steps) << "ball " << ball << " never ended";
    }
    ends[static_cast<int>(g.last_ball_end())]++;
  }
  EXPECT_EQ(ends[static_cast<int>(BallEnd::kEscaped)], 0);
  EXPECT_GE(ends[static_cast<int>(BallEnd::kDrained)], kBalls * 95 / 100);
  // Seeded: in the optimised build's 2,000 balls every one drains (the sanitized suite plays
  // a third of them).
  if (pinball_test::kExactFigures) {
    EXPECT_EQ(ends[static_cast<int>(BallEnd::kDrained)], kBalls);
  }
}

TEST_P(EveryShippedTable, NoBallScoresWithoutAFlip) {
  // Balls dropped at rest anywhere in the upper table (as a ball arrives there from the
  // launch lane, or falls after a bounce), flippers never pressed: the guards must keep
  // every one of them off the scoring obstacles, however they bounce on the way down. (A ball
  // given an upward speed below an opening is a struck ball, not an accident.)
  Rng rng(2024);
  int guarded = 0;  // balls that bounced off an arc (a guard or the top arc) on the way down
  for (int ball = 0; ball < 2000; ++ball) {
    g.new_game(static_cast<std::uint64_t>(ball));
    g.launch();
    Vec2 p;
    bool free = false;
    while (!free) {
      p = Vec2(rng.uniform(0.03, t.width - 0.06), rng.uniform(0.45, t.height - 0.05));
      free = true;
      for (const Shape& s : g.world().static_shapes()) {
        free = free && signed_distance(p, s) > t.ball_radius + 0.002;
      }
      // Outside every guard's circle, so the ball does not start inside a guard cup.
      for (const ArcSpec& a : t.arcs)
        free = free && ((p - a.centre).norm() > a.radius + 0.03 || a.radius > 0.2);
    }
    g.world().place_ball(p, Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.0)));
    bool met_guard = false;
    while (g.ball_in_play()) {
      g.clear_events();
      g.step();
      for (const Event& e : g.events()) {  // every bounce is an event (contact, hit)
        if (e.body < 0) continue;
        const Body& b = g.world().bodies()[static_cast<std::size_t>(e.body)];
        met_guard = met_guard || b.kind == Body::Kind::kArc;
      }
    }
    ASSERT_EQ(g.score(), 0) << "ball " << ball << " from (" << p.x() << ", " << p.y() << ")";
    guarded += met_guard;
  }
  // Not a vacuous pass: many of the balls were turned away by a guard (an arc) on the way.
  EXPECT_GT(guarded, 200);
  // Seeded balls: exactly this many of the 2,000 met a guard.
  if (pinball_test::kExactFigures) {
    EXPECT_EQ(guarded, std::string(GetParam()) == "single" ? 479 : 781) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Tables, EveryShippedTable,
                         ::testing::ValuesIn(testing_support::kShippedTables));

}  // namespace
}  // namespace pinball
