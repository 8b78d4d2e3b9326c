// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The people's rules on the shipped arcade table (tables/arcade.toml), through Game's public
// calls, as the front end and the agents drive it: rollovers and lanes, the multiplier, the
// lane change, drop targets and their bank, the extra ball, the ball saver, the end-of-ball
// bonus, the skill shot, the plunger, nudges and tilt, lamps, and a plunge that rolls back.
#include <gtest/gtest.h>

#include "../test_tables.hpp"
#include "game_support.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

const TableSpec& arcade() {
  static const TableSpec t = load_table(shipped("arcade"));
  return t;
}

int index_of_rollover(const std::string& name) {
  for (std::size_t i = 0; i < arcade().rollovers.size(); ++i) {
    if (arcade().rollovers[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int index_of_lamp(const std::string& name) {
  for (std::size_t i = 0; i < arcade().lamps.size(); ++i) {
    if (arcade().lamps[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int count(const std::vector<Event>& events, EventKind k) {
  int n = 0;
  for (const Event& e : events) n += e.kind == k;
  return n;
}

// Steps until `done` or `max` steps; collects the events.
template <typename F>
std::vector<Event> run(Game& g, int max, F done) {
  std::vector<Event> all;
  for (int i = 0; i < max && g.ball_in_play() && !done(); ++i) {
    g.step();
    all.insert(all.end(), g.events().begin(), g.events().end());
    g.clear_events();
  }
  return all;
}

std::vector<Event> steps(Game& g, int n) {
  return run(g, n, [] { return false; });
}

// Drops the ball into the drain at once; returns the events.
std::vector<Event> drain(Game& g) {
  g.world().place_ball(Vec2(0.238, g.table().drain_y + 0.001), Vec2(0, -1));
  return steps(g, 3);
}

// A game whose ball is in play, with no skill shot pending (it would pay on a lane).
Game in_play(int balls = 3, const TableSpec& t = arcade()) {
  Game g(t, 7, balls);
  g.launch();
  steps(g, 1);
  return g;
}

// Drops the ball onto rollover `name` from just above it.
std::vector<Event> roll_through(Game& g, const std::string& name) {
  const RolloverSpec& r = arcade().rollovers[static_cast<std::size_t>(index_of_rollover(name))];
  g.world().place_ball(r.centre + Vec2(0, r.radius + 0.01), Vec2(0, -0.3));
  return steps(g, 120);
}

TEST(Rules, ARolloverScoresAddsToTheBonusAndLightsItsLane) {
  Game g = in_play();
  const std::int64_t before = g.score();
  const auto ev = roll_through(g, "lane B");
  EXPECT_EQ(count(ev, EventKind::kRollover), 1);
  EXPECT_TRUE(g.rollover_lit(index_of_rollover("lane B")));
  EXPECT_FALSE(g.rollover_lit(index_of_rollover("lane A")));
  EXPECT_GE(g.score() - before, 50);
  EXPECT_GE(g.end_bonus(), 100);
}

TEST(Rules, AllThreeLanesPayAndRaiseTheMultiplierWhichLightsItsLamp) {
  Game g = in_play();
  EXPECT_EQ(g.multiplier(), 1);
  EXPECT_FALSE(g.lamp_lit(index_of_lamp("2x")));
  std::vector<Event> ev;
  for (const char* lane : {"lane A", "lane B", "lane C"}) {
    const auto e = roll_through(g, lane);
    ev.insert(ev.end(), e.begin(), e.end());
  }
  EXPECT_EQ(count(ev, EventKind::kBonus), 1);
  EXPECT_EQ(count(ev, EventKind::kMultiplier), 1);
  EXPECT_EQ(g.multiplier(), 2);
  EXPECT_TRUE(g.lamp_lit(index_of_lamp("2x")));
  EXPECT_FALSE(g.lamp_lit(index_of_lamp("3x")));
  // The lanes start again, unlit.
  EXPECT_FALSE(g.rollover_lit(index_of_rollover("lane A")));
}

TEST(Rules, TheFlipperButtonsShiftTheLitLanes) {
  Game g = in_play();
  roll_through(g, "lane B");
  const int a = index_of_rollover("lane A"), b = index_of_rollover("lane B"),
            c = index_of_rollover("lane C");
  g.press(kLeft, true);  // left: B -> A
  g.press(kLeft, false);
  EXPECT_TRUE(g.rollover_lit(a));
  EXPECT_FALSE(g.rollover_lit(b));
  g.press(kLeft, true);  // A wraps round to C
  g.press(kLeft, false);
  EXPECT_TRUE(g.rollover_lit(c));
  g.press(kRight, true);  // right: C -> A
  g.press(kRight, false);
  EXPECT_TRUE(g.rollover_lit(a));
}

// Fires the ball at drop target i from the playfield side.
std::vector<Event> hit_drop(Game& g, int i) {
  const DropTargetSpec& d = arcade().drop_targets[static_cast<std::size_t>(i)];
  const Vec2 mid = 0.5 * (d.a + d.b);
  g.world().place_ball(mid + Vec2(0.04, 0), Vec2(-1.5, 0));
  return steps(g, 80);
}

// The arcade with the bank paying an extra ball at once (as it did before issue 29, when the
// shipped table's extra ball came to be lit by modes instead): the rule [[bonus]].extra_ball.
const TableSpec& bank_extra_ball() {
  static const TableSpec t = [] {
    std::string text = testing_support::shipped_text("arcade");
    const std::string anchor = "group = \"drops\"\npoints = 1000\n";
    text.insert(text.find(anchor) + anchor.size(), "extra_ball = true\n");
    return parse_table(text, "bank.toml");
  }();
  return t;
}

TEST(Rules, ADropTargetFallsWhenStruckAndTheBankPaysAnExtraBallAndStandsUp) {
  Game g = in_play(3, bank_extra_ball());
  auto ev = hit_drop(g, 1);
  EXPECT_EQ(count(ev, EventKind::kDropTarget), 1);
  EXPECT_FALSE(g.world().drop_target_up(1));
  EXPECT_TRUE(g.world().drop_target_up(0));
  // A ball at the fallen target's place goes through where it stood.
  ev = hit_drop(g, 0);
  ev = hit_drop(g, 2);
  std::vector<Event> all = ev;
  EXPECT_EQ(count(ev, EventKind::kBonus), 1);
  EXPECT_EQ(count(ev, EventKind::kExtraBall), 1);
  EXPECT_EQ(g.extra_balls_pending(), 1);
  EXPECT_TRUE(g.lamp_lit(index_of_lamp("shoot again")));
  // The bank stands up again once the ball is clear of it.
  g.world().place_ball(Vec2(0.25, 0.6), Vec2(0, 0));
  ev = steps(g, 5);
  all.insert(all.end(), ev.begin(), ev.end());
  EXPECT_EQ(count(all, EventKind::kBankReset), 1);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(g.world().drop_target_up(i)) << i;
}

TEST(Rules, AnExtraBallIsTheSameBallNumberOnceMore) {
  Game g = in_play(1, bank_extra_ball());
  hit_drop(g, 0), hit_drop(g, 1), hit_drop(g, 2);
  ASSERT_EQ(g.extra_balls_pending(), 1);
  // The ball drains twice (the first is given back by the ball saver): shoot again.
  for (int k = 0; k < 2 && g.ball_in_play(); ++k) drain(g);
  EXPECT_FALSE(g.game_over());
  EXPECT_TRUE(g.waiting_for_launch());
  EXPECT_EQ(g.ball_number(), 1);
  EXPECT_EQ(g.extra_balls_pending(), 0);
}

// Issue 29, bug 1: the buttons are still held when the ball saver gives the ball back, so the
// flippers stay up (before, they dropped and stayed down while the keys were held).
TEST(Rules, TheBallSaverKeepsHeldFlippersUp) {
  Game g = in_play();
  g.press(kLeft, true);
  g.press(kRight, true);
  ASSERT_EQ(count(drain(g), EventKind::kBallSaved), 1);
  ASSERT_TRUE(g.ball_in_play());
  for (int s : {kLeft, kRight}) {
    EXPECT_TRUE(g.world().flipper_up(s)) << s;
    EXPECT_EQ(g.world().flipper_angle(s), g.table().flippers[static_cast<std::size_t>(s)].up_angle)
        << s;
  }
  g.press(kLeft, false);
  EXPECT_FALSE(g.world().flipper_up(kLeft));
  EXPECT_TRUE(g.world().flipper_up(kRight));
  // A ball that is lost (not saved) still takes the flippers down with it.
  ASSERT_EQ(count(drain(g), EventKind::kBallEnd), 1);
  EXPECT_FALSE(g.world().flipper_up(kRight));
}

TEST(Rules, TheBallSaverGivesBackAnEarlyDrainOnceAndItsLampShowsIt) {
  Game g = in_play();
  EXPECT_TRUE(g.ball_save_on());
  EXPECT_TRUE(g.lamp_lit(index_of_lamp("ball save")));
  auto ev = drain(g);  // place_ball restarts the ball clock: within the saver
  EXPECT_EQ(count(ev, EventKind::kBallSaved), 1);
  EXPECT_EQ(count(ev, EventKind::kBallEnd), 0);
  EXPECT_TRUE(g.ball_in_play());
  EXPECT_EQ(g.ball_number(), 1);
  EXPECT_FALSE(g.ball_save_on());
  // A second early drain is a lost ball.
  ev = drain(g);
  EXPECT_EQ(count(ev, EventKind::kBallEnd), 1);
  EXPECT_EQ(g.ball_number(), 2);
}

TEST(Rules, TheEndOfBallBonusIsPaidTimesTheMultiplier) {
  Game g = in_play();
  for (const char* lane : {"lane A", "lane B", "lane C"}) roll_through(g, lane);
  ASSERT_EQ(g.multiplier(), 2);
  const std::int64_t bonus = g.end_bonus();
  ASSERT_GT(bonus, 0);
  // An early drain is given back by the ball saver (once); the next one ends the ball.
  ASSERT_EQ(count(drain(g), EventKind::kBallSaved), 1);
  g.clear_events();
  const std::int64_t before = g.score();
  const auto ev = drain(g);
  ASSERT_EQ(count(ev, EventKind::kEndBonus), 1);
  for (const Event& e : ev) {
    if (e.kind == EventKind::kEndBonus) {
      EXPECT_EQ(e.points, bonus * 2);
      EXPECT_EQ(e.index, 2);
    }
  }
  EXPECT_EQ(g.score() - before, bonus * 2);
}

// Issue 29, bug 6: a tilt on the last ball does not leave TILT lit on the GAME OVER screen.
TEST(Rules, GameOverAfterATiltShowsNoTilt) {
  Game g = in_play(1);
  g.world().place_ball(Vec2(0.25, 0.6), Vec2(0, 0));
  for (int d : {0, 1, 2, 0}) g.nudge(d);  // as in the test below: two warnings, then tilt
  ASSERT_TRUE(g.tilted());
  ASSERT_TRUE(g.lamp_lit(index_of_lamp("tilt")));
  drain(g);
  ASSERT_TRUE(g.game_over());
  EXPECT_FALSE(g.lamp_lit(index_of_lamp("tilt")));
}

TEST(Rules, NudgesPushTheBallWarnAndTiltWhichKillsTheFlippersTheBonusAndTheScoring) {
  Game g = in_play();
  roll_through(g, "lane A");  // a bonus to lose
  const std::int64_t bonus = g.end_bonus();
  ASSERT_GT(bonus, 0);
  g.world().place_ball(Vec2(0.25, 0.6), Vec2(0, 0));
  g.clear_events();
  g.nudge(0);  // the left key: the ball goes right
  EXPECT_GT(g.world().ball_velocity().x(), 0.3);
  g.nudge(1);  // the right key, at once: a warning
  EXPECT_LT(g.world().ball_velocity().x(), 0.05);
  EXPECT_EQ(g.tilt_warnings(), 1);
  g.nudge(2);  // up: a second warning
  EXPECT_GT(g.world().ball_velocity().y(), 0.3);
  EXPECT_EQ(g.tilt_warnings(), 2);
  EXPECT_FALSE(g.tilted());
  g.nudge(0);  // the third in a row: tilt
  EXPECT_TRUE(g.tilted());
  EXPECT_TRUE(g.lamp_lit(index_of_lamp("tilt")));
  EXPECT_EQ(count(g.events(), EventKind::kTiltWarning), 2);
  EXPECT_EQ(count(g.events(), EventKind::kTilt), 1);
  g.press(kLeft, true);  // dead
  EXPECT_FALSE(g.world().flipper_up(kLeft));
  // Nothing scores for the rest of the ball: no lane, no drop target (it stays up).
  const std::int64_t score = g.score();
  g.clear_events();
  const auto lane = roll_through(g, "lane B");
  EXPECT_EQ(count(lane, EventKind::kRollover), 0);
  const auto drop = hit_drop(g, 0);
  EXPECT_EQ(count(drop, EventKind::kDropTarget), 0);
  EXPECT_GT(count(drop, EventKind::kContact), 0) << "the ball still meets the target";
  EXPECT_TRUE(g.world().drop_target_up(0));
  EXPECT_EQ(g.score(), score);
  EXPECT_EQ(g.end_bonus(), bonus);
  // The bonus is lost to the tilt.
  const auto ev = drain(g);
  EXPECT_EQ(count(ev, EventKind::kEndBonus), 0);
  EXPECT_EQ(count(ev, EventKind::kBallEnd), 1);  // and no ball saver for a tilted ball
  // The next ball is clean.
  g.launch();
  EXPECT_FALSE(g.tilted());
  EXPECT_EQ(g.tilt_warnings(), 0);
}

TEST(Rules, NudgesSpacedOutNeverWarn) {
  Game g = in_play();
  for (int k = 0; k < 5; ++k) {
    g.world().place_ball(Vec2(0.25, 0.6), Vec2(0, 0));
    for (int i = 0; i < 1600; ++i) g.step();  // 1.6 s, past the 1.5 s window
    g.nudge(k % 3);
  }
  EXPECT_EQ(g.tilt_warnings(), 0);
  EXPECT_FALSE(g.tilted());
}

TEST(Rules, TablesWithoutNudgeIgnoreIt) {
  Game g = testing_support::launched(testing_support::single());
  const Vec2 v = g.world().ball_velocity();
  g.nudge(0);
  EXPECT_EQ(g.world().ball_velocity(), v);
  EXPECT_TRUE(g.events().size() == 1);  // the launch only
}

TEST(Rules, ThePlungeStrengthSetsTheLaunchSpeed) {
  for (double s : {0.0, 0.5, 1.0}) {
    Game g(arcade(), 3, 1);
    g.launch(s);
    const LauncherSpec& l = arcade().launcher;
    const double want = l.min_speed + (l.speed - l.min_speed) * s;
    EXPECT_NEAR(g.world().ball_velocity().norm(), want, want * l.random + 1e-12) << s;
  }
}

TEST(Rules, ThePlungeChoosesTheLaneSoftToTheRightHardToTheLeft) {
  // The skill shot is a matter of strength: a soft plunge drops into lane C, a harder one B,
  // harder still A, and a full one goes round the arc past them all.
  auto first_lane = [&](double s, std::uint64_t seed) {
    Game g(arcade(), seed, 1);
    g.launch(s);
    int first = -1;
    for (int i = 0; i < 4000 && g.ball_in_play() && first < 0; ++i) {
      g.step();
      for (const Event& e : g.events()) {
        if (e.kind == EventKind::kRollover && first < 0) first = e.index;
      }
      g.clear_events();
    }
    return first;
  };
  auto share = [&](double s, const std::string& lane) {
    int n = 0;
    for (std::uint64_t k = 0; k < 30; ++k) n += first_lane(s, 100 + k) == index_of_rollover(lane);
    return n;
  };
  EXPECT_GE(share(0.18, "lane C"), 25);
  EXPECT_GE(share(0.31, "lane B"), 25);
  EXPECT_GE(share(0.45, "lane A"), 25);
  EXPECT_LE(share(1.0, "lane A") + share(1.0, "lane B") + share(1.0, "lane C"), 10);
}

TEST(Rules, TheSkillShotPaysOnlyIfTheLaunchsFirstLaneIsTheLitOne) {
  int made = 0, missed = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Game g(arcade(), seed, 1);
    g.launch(0.31);  // lane B
    const int lit = g.skill_lane();
    ASSERT_GE(lit, 0);
    EXPECT_TRUE(g.lamp_lit(index_of_lamp(std::string("skill ") +
                                         arcade().rollovers[static_cast<std::size_t>(lit)].label)));
    int first = -1;
    bool paid = false;
    for (int i = 0; i < 5000 && g.ball_in_play(); ++i) {
      g.step();
      for (const Event& e : g.events()) {
        if (e.kind == EventKind::kRollover && first < 0) first = e.index;
        paid |= e.kind == EventKind::kSkillShot;
      }
      g.clear_events();
    }
    const bool in_window = first >= 0;
    if (in_window && first == lit) {
      EXPECT_TRUE(paid) << seed;
      ++made;
    } else {
      EXPECT_FALSE(paid && first != lit) << seed;
      ++missed;
    }
  }
  EXPECT_GT(made, 3);
  EXPECT_GT(missed, 3);
}

TEST(Rules, APlungeTooSoftToLeaveTheLaneRollsBackAndWaitsForAnother) {
  Game g(arcade(), 1, 3);
  // Too soft: a tenth of the weakest plunge's speed cannot climb the lane.
  TableSpec soft = arcade();
  soft.launcher.min_speed = 0.3;
  Game s(soft, 1, 3);
  s.launch(0.0);
  std::vector<Event> ev;
  for (int i = 0; i < 5000 && s.ball_in_play(); ++i) {
    s.step();
    ev.insert(ev.end(), s.events().begin(), s.events().end());
    s.clear_events();
  }
  EXPECT_EQ(count(ev, EventKind::kRearm), 1);
  EXPECT_EQ(count(ev, EventKind::kBallEnd), 0);
  EXPECT_TRUE(s.waiting_for_launch());
  EXPECT_EQ(s.ball_number(), 1);
  s.launch(1.0);
  EXPECT_TRUE(s.ball_in_play());
}

// Issue 28, item 3: a plunger that can never get the ball out of the lane (a table tilted to
// 60 degrees, made in code past the loader's check) does not relaunch for ever: the plunges'
// rolled-back time counts against the ball's time limit, and the ball then ends as a timeout.
TEST(Rules, PlungesThatAlwaysRollBackEndTheBallWhenItsTimeRunsOut) {
  TableSpec steep = arcade();
  steep.gravity = 9.81 * std::sin(deg_to_rad(60.0));
  Game g(steep, 1, 1);
  const double limit = g.world().time_limit();
  std::int64_t ticks = 0, rearms = 0;
  const std::int64_t cap = static_cast<std::int64_t>(3 * limit / steep.time_step);
  for (; ticks < cap && !g.game_over(); ++ticks) {
    if (g.waiting_for_launch()) g.launch(1.0);
    g.step();
    rearms += count(g.events(), EventKind::kRearm);
    g.clear_events();
  }
  ASSERT_TRUE(g.game_over()) << "still playing after " << ticks << " ticks";
  EXPECT_GT(rearms, 3);
  EXPECT_EQ(g.last_ball_end(), BallEnd::kTimeout);
  // Ended within its limit (each plunge's roll-back counted), not long after.
  EXPECT_LE(static_cast<double>(ticks) * steep.time_step, limit * 1.01 + 1.0);
}

TEST(Rules, TheInputLogRecordsEveryInputByTick) {
  Game g(arcade(), 1, 1);
  std::vector<Input> log;
  g.set_input_log(&log);
  g.launch(0.4);
  for (int i = 0; i < 10; ++i) g.step();
  g.press(kLeft, true);
  g.step();
  g.press(kLeft, false);
  g.nudge(2);
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[0].kind, Input::Kind::kLaunch);
  EXPECT_DOUBLE_EQ(log[0].strength, 0.4);
  EXPECT_EQ(log[0].tick, 0u);
  EXPECT_EQ(log[1].kind, Input::Kind::kFlipper);
  EXPECT_EQ(log[1].tick, 10u);
  EXPECT_TRUE(log[1].on);
  EXPECT_EQ(log[2].tick, 11u);
  EXPECT_EQ(log[3].kind, Input::Kind::kNudge);
  EXPECT_EQ(log[3].arg, 2);
}

TEST(Rules, ReplayingTheInputsByTickGivesTheSameGameBitForBit) {
  // A person-like ball: a plunge, flips at odd moments, a nudge.
  auto play = [](std::vector<Input>* record, const std::vector<Input>* replay) {
    Game g(arcade(), 99, 1);
    g.set_input_log(record);
    std::size_t next = 0;
    if (!replay) g.launch(0.31);
    for (int i = 0; i < 20000 && !g.game_over(); ++i) {
      if (replay) {
        while (next < replay->size() && (*replay)[next].tick == g.ticks())
          g.apply((*replay)[next++]);
      } else if (g.ball_in_play()) {
        if (i % 211 == 13) g.press(kLeft, true);
        if (i % 211 == 40) g.press(kLeft, false);
        if (i % 157 == 7) g.press(kRight, true);
        if (i % 157 == 90) g.press(kRight, false);
        if (i == 3000) g.nudge(1);
      }
      if (g.waiting_for_launch() && !replay) g.launch(0.9);
      g.step();
    }
    return std::pair(g.score(), g.world().state_hash());
  };
  std::vector<Input> log;
  const auto a = play(&log, nullptr);
  ASSERT_GT(log.size(), 10u);
  const auto b = play(nullptr, &log);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

TEST(Rules, PaperTablesKeepTheirRulesAndFingerprints) {
  // Nothing of the people's rules touches the paper's tables: no plunger, no lamps, no rules.
  for (const char* name : {"single", "composite"}) {
    const TableSpec t = load_table(shipped(name));
    EXPECT_EQ(t.launcher.min_speed, t.launcher.speed) << name;
    EXPECT_TRUE(t.lamps.empty() && t.rollovers.empty() && t.drop_targets.empty()) << name;
    EXPECT_EQ(t.rules.ball_save, 0) << name;
    EXPECT_EQ(t.nudge.speed, 0) << name;
  }
  EXPECT_EQ(load_table(shipped("single")).fingerprint(), 0xf90249938f52fe41ull);
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

// A TableSpec made in code, its typed fields never set, plays as the loaded one: World
// resolves the copy it keeps (resolve_spec), and Game reads only that.
TEST(ResolvedRules, AGameOfASpecMadeInCodePlaysAsTheLoadedOne) {
  TableSpec made = arcade();
  for (auto& d : made.drop_targets) d.member = {};
  for (auto& r : made.rollovers) r.member = {};
  for (auto& l : made.lamps) l.lit_by = {};
  made.rules.skill_group = made.rules.lane_group = -1;
  Game a(arcade(), 5), b(made, 5);
  ASSERT_EQ(b.group_count(), a.group_count());
  for (int g = 0; g < a.group_count(); ++g) EXPECT_EQ(b.group_size(g), a.group_size(g));
  for (int tick = 0; tick < 40000 && !a.game_over(); ++tick) {
    if (a.waiting_for_launch()) a.launch(), b.launch();
    if (tick % 97 == 0) a.press(tick % 2, true), b.press(tick % 2, true);
    if (tick % 97 == 20) a.press(tick % 2, false), b.press(tick % 2, false);
    a.step(), b.step();
  }
  EXPECT_GT(a.score(), 0);
  EXPECT_TRUE(a.snapshot() == b.snapshot());
}

TEST(ResolvedRules, ASpecMadeInCodeWithABadLampIsStillRefused) {
  TableSpec t = arcade();
  t.lamps[0].shows = "jackpot";
  EXPECT_THROW(Game(t, 1), UserError);
  t.lamps[0].shows = "member:nobody";
  EXPECT_THROW(Game(t, 1), UserError);
}

}  // namespace
}  // namespace pinball
