// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The second people's table, tables/comet.toml (issue 29, item 6): its signature shot (the
// orbit round the top and back to the flippers), its skill shot (a soft plunge into the right
// orbit) and its rules (the right bank lights the lock on the right orbit; a two-ball
// multiball whose jackpots are the orbits), each through the game as a player meets it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace comet_table_test {

const TableSpec& comet() {
  static const TableSpec t = load_table(testing_support::shipped("comet"));
  return t;
}

int rollover(const std::string& name) {
  const auto& r = comet().rollovers;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no rollover " << name;
  return -1;
}

// The rollovers in the order the ball rolls over them, until the ball ends or `steps` pass.
std::vector<int> rollovers_met(Game& g, int steps, std::vector<EventKind>* kinds = nullptr) {
  std::vector<int> met;
  for (int i = 0; i < steps && g.ball_in_play(); ++i) {
    g.step();
    for (const Event& e : g.events()) {
      if (e.kind == EventKind::kRollover || e.kind == EventKind::kSpinner) met.push_back(e.index);
      if (kinds != nullptr) kinds->push_back(e.kind);
    }
    g.clear_events();
  }
  return met;
}

bool has(const std::vector<EventKind>& kinds, EventKind k) {
  for (EventKind e : kinds) {
    if (e == k) return true;
  }
  return false;
}

TEST(CometTable, ItIsShippedAndLoadsWithoutWarnings) {
  EXPECT_EQ(comet().name, "comet");
  EXPECT_TRUE(comet().warnings.empty());
  EXPECT_EQ(comet().rules.multiball_balls, 2);
}

TEST(CometTable, AFullPlungeRunsRoundTheArcAndDownTheLeftOrbitSoTheLitLeftOrbitIsASkillShot) {
  // The agents' fixed launcher (strength 1): round the arc and down the left orbit, its rollover
  // before the spinner, so a full plunge makes the skill shot when the left orbit is lit (the
  // flipper buttons move the light there while the ball waits) and not when the right one is.
  int down_left = 0, made_left = 0, made_right = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (int aim = 0; aim < 2; ++aim) {
      Game g(comet(), 300 + seed, 1);
      const int want = rollover(aim == 0 ? "orbit left" : "orbit right");
      if (g.skill_lane() != want) {
        g.press(aim, true);
        g.press(aim, false);
      }
      EXPECT_EQ(g.skill_lane(), want);
      g.launch(1.0);
      std::vector<EventKind> kinds;
      const std::vector<int> met = rollovers_met(g, 4000, &kinds);
      const bool left =
          met.size() >= 2 && met[0] == rollover("orbit left") && met[1] == rollover("spinner");
      down_left += left;
      (aim == 0 ? made_left : made_right) += has(kinds, EventKind::kSkillShot);
    }
  }
  EXPECT_GE(down_left, 36);
  EXPECT_GE(made_left, 18);
  EXPECT_EQ(made_right, 0);
}

TEST(CometTable, TheSkillShotIsASoftPlungeIntoTheLitRightOrbit) {
  int made = 0, paid_unlit = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Game g(comet(), 500 + seed, 1);
    // Aim: the right flipper button, while the ball waits, moves the light to the right orbit.
    if (g.skill_lane() != rollover("orbit right")) {
      g.press(1, true);
      g.press(1, false);
    }
    ASSERT_EQ(g.skill_lane(), rollover("orbit right"));
    g.launch(0.0);
    std::vector<EventKind> kinds;
    const std::vector<int> met = rollovers_met(g, 5000, &kinds);
    made += !met.empty() && met[0] == rollover("orbit right") && g.score() >= 3000 &&
            has(kinds, EventKind::kSkillShot);
  }
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Game g(comet(), 500 + seed, 1);
    if (g.skill_lane() != rollover("orbit left")) {
      g.press(0, true);
      g.press(0, false);
    }
    g.launch(0.0);
    std::vector<EventKind> kinds;
    rollovers_met(g, 5000, &kinds);
    paid_unlit += has(kinds, EventKind::kSkillShot);
  }
  EXPECT_GE(made, 18);
  EXPECT_EQ(paid_unlit, 0);
}

TEST(CometTable, AnOrbitShotGoesRoundTheTopAndComesBackToTheFlippers) {
  // A ball sent up the left orbit's mouth, as the right flipper sends it: past the spinner and
  // the orbit's rollover, round the arc, down the right orbit, and off its foot back down to the
  // flippers.
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    Game g(comet(), 40 + static_cast<std::uint64_t>(k), 1);
    g.launch();
    g.world().place_ball(Vec2(0.075, 0.46), Vec2(-0.55, 2.6 + 0.05 * k));
    std::vector<int> met;
    bool back = false;
    for (int i = 0; i < 6000 && g.ball_in_play() && !back; ++i) {
      g.step();
      for (const Event& e : g.events()) {
        if (e.kind == EventKind::kRollover || e.kind == EventKind::kSpinner) met.push_back(e.index);
      }
      g.clear_events();
      const bool round = std::find(met.begin(), met.end(), rollover("orbit right")) != met.end();
      back = round && comet().control.contains(g.world().ball_position());
    }
    ASSERT_GE(met.size(), 3u);
    EXPECT_EQ(met[0], rollover("spinner"));
    EXPECT_EQ(met[1], rollover("orbit left"));
    EXPECT_EQ(met[2], rollover("orbit right"));
    EXPECT_TRUE(back) << "the ball did not come back to the flippers after the orbit";
  }
}

TEST(CometTable, TheRightBankLightsTheLockOnTheRightOrbitAndTheNextLitShotStartsTwoBalls) {
  Game g(comet(), 7, 1);
  g.launch();
  std::vector<EventKind> kinds;
  rollovers_met(g, 200, &kinds);
  // The right bank, knocked down one target after another from the left.
  for (double y : {0.62, 0.664, 0.708}) {
    g.world().place_ball(Vec2(0.36, y), Vec2(1.5, 0.0));
    rollovers_met(g, 150, &kinds);
  }
  ASSERT_TRUE(has(kinds, EventKind::kLockLit));
  // Up the right orbit's mouth, as the left flipper sends it: a lock, then (lit again) two balls.
  auto orbit_right = [&] {
    g.world().place_ball(Vec2(0.40, 0.46), Vec2(0.55, 2.6));
    rollovers_met(g, 400, &kinds);
  };
  orbit_right();
  ASSERT_TRUE(has(kinds, EventKind::kLock));
  for (double y : {0.62, 0.664, 0.708}) {
    g.world().place_ball(Vec2(0.36, y), Vec2(1.5, 0.0));
    rollovers_met(g, 150, &kinds);
  }
  kinds.clear();
  orbit_right();
  ASSERT_TRUE(has(kinds, EventKind::kMultiball));
  EXPECT_TRUE(has(kinds, EventKind::kBallAdded) || g.world().ball_count() == 2);
}

TEST(CometTable, TheCentreBankLightsTheKickbackAndTheFootTurnsTheKickedBallIntoPlay) {
  int back_in_play = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    Game g(comet(), 60 + seed, 1);
    g.launch();
    std::vector<EventKind> kinds;
    rollovers_met(g, 200, &kinds);
    // The centre bank, each target struck from below, as from the flippers.
    for (double x : {0.195, 0.239, 0.283}) {
      g.world().place_ball(Vec2(x, 0.48), Vec2(0.0, 1.5));
      rollovers_met(g, 150, &kinds);
    }
    ASSERT_TRUE(has(kinds, EventKind::kKickbackLit));
    // Down the left outlane: kicked straight back up, off the left orbit's foot to the right.
    g.world().place_ball(Vec2(0.017, 0.33), Vec2(0.0, -0.8));
    kinds.clear();
    bool kicked = false, out = false, lost = false;
    for (int i = 0; i < 3000 && g.ball_in_play() && !out && !lost; ++i) {
      g.step();
      for (const Event& e : g.events()) {
        kinds.push_back(e.kind);
        kicked |= e.kind == EventKind::kKickback;
        lost |= e.kind == EventKind::kBallSaved || e.kind == EventKind::kBallEnd;
      }
      g.clear_events();
      const Vec2 p = g.world().ball_position();
      out = kicked && !lost && p.x() > 0.06 && p.x() < 0.45 && p.y() > 0.36;
    }
    EXPECT_TRUE(has(kinds, EventKind::kKickback));
    back_in_play += out;
  }
  EXPECT_GE(back_in_play, 4);
}

TEST(CometTable, AShotUpTheRampIsMadeAndLightsTheKickbackAndAWeakOneRollsBackOut) {
  ASSERT_EQ(comet().ramps.size(), 1u);
  EXPECT_EQ(comet().ramps[0].name, "comet ramp");
  // Up the ramp's entrance, as the right flipper sends it: up the lane, out at the top.
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    Game g(comet(), 80 + static_cast<std::uint64_t>(k), 1);
    g.launch();
    ASSERT_FALSE(g.kickback_lit());
    const std::int64_t before = g.score();
    g.world().place_ball(Vec2(0.154, 0.50), Vec2(-0.2, 2.4 + 0.05 * k));
    std::vector<Event> made;
    bool lit = false;
    for (int i = 0; i < 1500 && g.ball_in_play() && made.empty(); ++i) {
      g.step();
      for (const Event& e : g.events()) {
        if (e.kind == EventKind::kRampMade) made.push_back(e);
        lit |= e.kind == EventKind::kKickbackLit;
      }
      g.clear_events();
    }
    ASSERT_EQ(made.size(), 1u) << "the ramp was not made";
    EXPECT_EQ(made[0].index, 0);
    EXPECT_EQ(made[0].points, 2500);
    EXPECT_GE(g.score() - before, 2500);
    EXPECT_GT(made[0].at.y(), 0.8);
    EXPECT_TRUE(lit);
    EXPECT_TRUE(g.kickback_lit());
    EXPECT_EQ(g.ramp_made(0), 1);
  }
  // A weak shot climbs into the lane, fails and rolls back out of the entrance: not made.
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    Game g(comet(), 90 + static_cast<std::uint64_t>(k), 1);
    g.launch();
    g.world().place_ball(Vec2(0.152, 0.53), Vec2(-0.02, 0.7 + 0.02 * k));
    double top = 0;
    bool made = false, out = false;
    for (int i = 0; i < 4000 && g.ball_in_play() && !out; ++i) {
      g.step();
      g.clear_events();
      const Vec2 p = g.world().ball_position();
      top = std::max(top, p.y());
      out = top > 0.62 && p.y() < 0.54;
    }
    EXPECT_GT(top, 0.62) << "the weak shot did not climb into the lane";
    EXPECT_TRUE(out) << "the weak shot did not roll back out of the entrance";
    EXPECT_FALSE(made);
    EXPECT_FALSE(g.kickback_lit());
    EXPECT_EQ(g.ramp_made(0), 0);
  }
}

}  // namespace comet_table_test
}  // namespace pinball
