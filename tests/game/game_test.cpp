// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/game/game.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "../test_tables.hpp"
#include "game_support.hpp"

namespace pinball {
namespace {

using testing_support::launched;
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
  Game g = launched(t);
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

TableSpec sequential(const std::string& order = "[\"left\", \"middle\", \"right\"]") {
  return testing_support::sequential_composite(order);
}

// Strikes obstacle `o` once and lets the ball fly for 20 ms.
void strike(Game& g, int o) {
  fire_at(g, g.table().obstacles[static_cast<std::size_t>(o)]);
  for (int s = 0; s < 20; ++s) g.step();
}

TEST(Game, ASequentialGroupPaysForStrikesInItsOrder) {
  const TableSpec t = sequential("[\"right\", \"left\", \"middle\"]");
  Game g = launched(t);
  strike(g, 2);  // right
  EXPECT_EQ(g.group_progress(0), 0b100u);
  strike(g, 0);  // left
  EXPECT_EQ(g.group_progress(0), 0b101u);
  strike(g, 1);  // middle: complete
  EXPECT_EQ(count(g, EventKind::kBonus), 1);
  EXPECT_EQ(g.group_progress(0), 0u) << "the group starts again after paying";
  EXPECT_EQ(g.score(), 3 * 2 + 100);
}

TEST(Game, AStrikeOutOfOrderScoresItsPointsButLeavesTheProgressAsItIs) {
  const TableSpec t = sequential();  // left, middle, right
  Game g = launched(t);
  strike(g, 2);  // right first: out of order
  EXPECT_EQ(g.score(), 2) << "it still scores its own points";
  EXPECT_EQ(count(g, EventKind::kHit), 1);
  EXPECT_EQ(g.group_progress(0), 0u);
  strike(g, 0);  // left: in order
  EXPECT_EQ(g.group_progress(0), 0b001u);
  strike(g, 2);  // right again: out of order, and no reset either
  EXPECT_EQ(g.group_progress(0), 0b001u);
  strike(g, 0);  // left twice: nothing more
  EXPECT_EQ(g.group_progress(0), 0b001u);
  strike(g, 1);  // middle
  EXPECT_EQ(g.group_progress(0), 0b011u);
  EXPECT_EQ(count(g, EventKind::kBonus), 0) << "all three struck, but not in order";
  strike(g, 2);  // right: complete
  EXPECT_EQ(count(g, EventKind::kBonus), 1);
  EXPECT_EQ(g.score(), 6 * 2 + 100);  // six strikes, one bonus
  // The same strikes on the shipped, unordered table pay at the second strike of left.
  Game u(load_table(shipped("composite")), 1, 1);
  u.launch();
  for (int o : {2, 0}) strike(u, o);
  EXPECT_EQ(u.group_progress(0), 0b101u);
  strike(u, 1);
  EXPECT_EQ(count(u, EventKind::kBonus), 1);
}

// The rule Cheat aims by is the one the game scores by: for every member and every progress,
// advances_bonus says whether the strike marks it.
TEST(Game, AdvancesBonusIsWhatAStrikeDoesToTheProgress) {
  for (const TableSpec& t : {sequential(), sequential("[\"middle\", \"right\", \"left\"]"),
                             load_table(shipped("composite"))}) {
    for (std::uint32_t progress = 0; progress < 8; ++progress) {
      for (int o = 0; o < 3; ++o) {
        Game g = launched(t);
        Game::State s = g.snapshot();
        s.progress[0] = progress;
        g.restore(s);
        const int body = [&] {
          for (std::size_t b = 0; b < g.world().bodies().size(); ++b) {
            const Body& x = g.world().bodies()[b];
            if (x.kind == Body::Kind::kObstacle && x.index == o) return static_cast<int>(b);
          }
          return -1;
        }();
        ASSERT_GE(body, 0);
        const bool says = g.advances_bonus(body, g.composite_state());
        EXPECT_EQ(says, g.advances_group(0, o, progress));
        strike(g, o);
        const bool did = count(g, EventKind::kBonus) == 1 || g.group_progress(0) != progress;
        EXPECT_EQ(says, did) << "order " << t.bonuses[0].order.size() << ", progress " << progress
                             << ", obstacle " << o;
      }
    }
  }
  // A body in no group advances nothing.
  Game g(sequential(), 1, 1);
  int walls = 0;
  for (std::size_t b = 0; b < g.world().bodies().size(); ++b) {
    if (g.composite_bit(static_cast<int>(b)) >= 0) continue;
    EXPECT_FALSE(g.advances_bonus(static_cast<int>(b), 0));
    ++walls;
  }
  EXPECT_GT(walls, 0);
}

// A snapshot taken part way through a sequence restores exactly: the order is the table's, the
// progress is the state's.
TEST(Game, ASnapshotPartWayThroughASequenceRestoresExactly) {
  const TableSpec t = sequential();
  Game g(t, 5, 1);
  g.launch();
  strike(g, 0);
  strike(g, 2);  // out of order
  const Game::State s = g.snapshot();
  Game h(t, 99, 1);
  h.restore(s);
  EXPECT_TRUE(h.snapshot() == s);
  for (Game* x : {&g, &h}) {
    strike(*x, 1);
    strike(*x, 2);
  }
  EXPECT_TRUE(g.snapshot() == h.snapshot());
  EXPECT_EQ(g.score(), 4 * 2 + 100);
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
  Game g = launched(t);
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
