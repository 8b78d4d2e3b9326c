#include "pinball/game/game.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "../test_tables.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

// Fires the ball straight at obstacle `o` from just below it, so it hits once.
void fire_at(Game& g, const ObstacleSpec& o) {
  const double r = g.table().ball_radius;
  g.world().place_ball(o.centre - Vec2(0, o.radius + r + 0.005), Vec2(0, 1.0));
}

int count(const Game& g, EventKind k) {
  int n = 0;
  for (const Event& e : g.events()) n += e.kind == k;
  return n;
}

TEST(Game, HittingTheTargetScoresItsPointsAndEmitsAnEvent) {
  const TableSpec t = load_table(shipped("single"));
  Game g(t, 1, 3);
  g.launch();
  fire_at(g, t.obstacles[0]);
  for (int s = 0; s < 20; ++s) g.step();
  EXPECT_EQ(g.score(), 6);
  EXPECT_EQ(g.ball_score(), 6);
  EXPECT_EQ(count(g, EventKind::kHit), 1);
}

TEST(Game, AllThreeTargetsPayTheBonusOnceThenTheGroupResets) {
  const TableSpec t = load_table(shipped("composite"));
  Game g(t, 1, 1);
  g.launch();
  ASSERT_EQ(g.group_count(), 1);
  ASSERT_EQ(g.group_size(0), 3);
  for (int i = 0; i < 3; ++i) {
    fire_at(g, t.obstacles[static_cast<std::size_t>(i)]);
    for (int s = 0; s < 20; ++s) g.step();
    if (i < 2) {
      EXPECT_EQ(std::popcount(g.group_progress(0)), i + 1);
    }
  }
  EXPECT_EQ(g.group_progress(0), 0u) << "the group starts again after paying";
  EXPECT_EQ(count(g, EventKind::kBonus), 1);
  EXPECT_EQ(g.score(), 3 * 2 + 100);
  // Hitting the same target twice does not complete the group.
  fire_at(g, t.obstacles[0]);
  for (int s = 0; s < 20; ++s) g.step();
  fire_at(g, t.obstacles[0]);
  for (int s = 0; s < 20; ++s) g.step();
  EXPECT_EQ(g.score(), 3 * 2 + 100 + 4);
  EXPECT_EQ(count(g, EventKind::kBonus), 1);
}

TEST(Game, ThreeBallsThenGameOverAndBallScoresSumToScore) {
  const TableSpec t = load_table(shipped("single"));
  Game g(t, 7, 3);
  int launches = 0;
  Rng rng(3);
  while (!g.game_over()) {
    if (g.waiting_for_launch()) {
      g.launch();
      ++launches;
    }
    if (rng.uniform() < 0.05) g.press(kLeft, !g.world().flipper_up(kLeft));
    if (rng.uniform() < 0.05) g.press(kRight, !g.world().flipper_up(kRight));
    g.step();
  }
  EXPECT_EQ(launches, 3);
  ASSERT_EQ(g.ball_scores().size(), 3u);
  std::int64_t sum = 0;
  for (auto s : g.ball_scores()) sum += s;
  EXPECT_EQ(sum, g.score());
  EXPECT_EQ(count(g, EventKind::kBallEnd), 3);
  EXPECT_EQ(count(g, EventKind::kGameOver), 1);
  g.new_game(8);
  EXPECT_EQ(g.score(), 0);
  EXPECT_TRUE(g.waiting_for_launch());
}

TEST(Game, FlipperStrikeIsAnEvent) {
  const TableSpec t = load_table(shipped("single"));
  Game g(t, 1, 1);
  g.launch();
  const FlipperSpec& f = t.flippers[kLeft];
  const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
  g.world().place_ball(
      f.pivot + axis * (f.length * 0.5) + perp(axis) * (f.base_radius + t.ball_radius + 1e-4),
      Vec2(0, 0));
  g.press(kLeft, true);
  // The flipper strikes the ball, and may catch it again as it finishes its sweep (the tip
  // moves faster than the ball it struck near the middle): one or two strikes, going up.
  EXPECT_GE(count(g, EventKind::kFlipperStrike), 1);
  EXPECT_LE(count(g, EventKind::kFlipperStrike), 3);
  EXPECT_EQ(count(g, EventKind::kFlipper), 1);
  EXPECT_GT(g.world().ball_velocity().y(), 1.0);
}

}  // namespace
}  // namespace pinball
