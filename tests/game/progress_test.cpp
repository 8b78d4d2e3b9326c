// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The rules of progress through a game (issue 29; src/game/game_progress.cpp), through Game's
// public calls on the arcade table's layout with progress rules added as table text: modes at a
// lane with a goal and a timer, kept across balls; the lock and multiball's start; the jackpot;
// the extra ball lit by modes; the kickback; a spinner; the replay score; the match; the
// aimable skill shot; and the next ball waiting with nothing of the last one lit (bug 5).
#include <gtest/gtest.h>

#include <string>

#include "../test_tables.hpp"
#include "game_support.hpp"
#include "pinball/core/file.hpp"
#include "pinball/game/game.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace progress_test {
namespace {

using testing_support::shipped;

// The shipped arcade table's text with each `from` replaced by its `to`.
TableSpec arcade_with(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = read_small_file(shipped("arcade"), 1 << 20, "table");
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return parse_table(text, "progress.toml");
}

// The shipped table's rules: the scoop starts the modes and locks; the bank lights the lock;
// the lanes light the kickback; two modes light the extra ball. Here the replay is at 3,000.
const TableSpec& modes_table() {
  static const TableSpec t = arcade_with({{"replay_score = 60000", "replay_score = 3000"}});
  return t;
}

const TableSpec& lock_table() {
  return modes_table();
}

int rollover(const TableSpec& t, const std::string& name) {
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    if (t.rollovers[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int count(const std::vector<Event>& events, EventKind k) {
  int n = 0;
  for (const Event& e : events) n += e.kind == k;
  return n;
}

std::vector<Event> steps(Game& g, int n) {
  std::vector<Event> all;
  for (int i = 0; i < n && g.ball_in_play(); ++i) {
    g.step();
    all.insert(all.end(), g.events().begin(), g.events().end());
    g.clear_events();
  }
  return all;
}

std::vector<Event> roll_through(Game& g, const std::string& name) {
  const RolloverSpec& r = g.table().rollovers[static_cast<std::size_t>(rollover(g.table(), name))];
  g.world().place_ball(r.centre + Vec2(0, r.radius + 0.01), Vec2(0, -0.3));
  return steps(g, 120);
}

// Drops the ball slowly into the scoop (the shipped table's saucer), and waits a moment.
std::vector<Event> into_scoop(Game& g) {
  const SaucerSpec& k = g.table().saucers[0];
  g.world().place_ball(k.centre + Vec2(0, k.radius + 0.004), Vec2(0, -0.3));
  return steps(g, 60);
}

// Knocks the whole drop bank down (it pays its bonus).
std::vector<Event> drop_bank(Game& g) {
  std::vector<Event> ev;
  for (const DropTargetSpec& d : g.table().drop_targets) {
    g.world().place_ball((d.a + d.b) / 2 + Vec2(0.03, 0), Vec2(-1.2, 0));
    const auto e = steps(g, 80);
    ev.insert(ev.end(), e.begin(), e.end());
  }
  return ev;
}

// Sends the ball into obstacle `name` from just below it, fast enough to score.
std::vector<Event> strike(Game& g, const std::string& name) {
  for (const ObstacleSpec& o : g.table().obstacles) {
    if (o.name != name) continue;
    g.world().place_ball(o.centre - Vec2(0, o.radius + g.table().ball_radius + 0.01), Vec2(0, 1));
    return steps(g, 60);
  }
  ADD_FAILURE() << "no obstacle " << name;
  return {};
}

Game in_play(const TableSpec& t, int balls = 3) {
  Game g(t, 7, balls);
  g.launch();
  steps(g, 1);
  g.clear_events();
  return g;
}

// Drains the ball: twice if the ball saver gives it back the first time.
void drain(Game& g) {
  const int ball = g.ball_number();
  for (int k = 0; k < 2 && g.ball_in_play() && g.ball_number() == ball; ++k) {
    g.world().place_ball(Vec2(0.238, g.table().drain_y + 0.001), Vec2(0, -1));
    for (int i = 0; i < 3 && g.ball_in_play(); ++i) g.step();
    if (g.ball_in_play()) steps(g, 1);
  }
}

// Completes the running mode 0 (Bumper Blitz: 10 bumper hits) by striking bumper 3.
std::vector<Event> complete_bumper_blitz(Game& g) {
  std::vector<Event> ev;
  for (int i = 0; i < 40 && g.mode() == 0; ++i) {
    const auto e = strike(g, "bumper 3");
    ev.insert(ev.end(), e.begin(), e.end());
  }
  return ev;
}

TEST(Progress, AModeStartsAtTheScoopCountsItsGoalAndPaysOnCompletion) {
  Game g = in_play(modes_table());
  EXPECT_EQ(g.mode(), -1);
  auto ev = into_scoop(g);
  ASSERT_EQ(count(ev, EventKind::kModeStarted), 1);
  EXPECT_EQ(g.mode(), 0);
  EXPECT_NEAR(g.mode_time_left(), 25, 0.2);
  const std::int64_t before = g.score();
  ev = strike(g, "bumper 3");
  EXPECT_GE(g.mode_hits(), 1);
  EXPECT_EQ(count(ev, EventKind::kModeCompleted), 0);
  ev = complete_bumper_blitz(g);
  ASSERT_EQ(count(ev, EventKind::kModeCompleted), 1);
  EXPECT_EQ(g.mode(), -1);
  EXPECT_EQ(g.modes_completed(), 1);
  // Ten bumper hits (10 each) with their shot points (50 each) and the award (5,000).
  EXPECT_GE(g.score() - before, 5000 + 10 * 60);
  EXPECT_FALSE(g.extra_ball_lit()) << "two modes light it";
  // The next mode (Drop Frenzy: the three drop targets) at the scoop; completing it lights the
  // extra ball (extra_ball_modes = 2) ...
  ev = into_scoop(g);
  ASSERT_EQ(g.mode(), 1);
  ev = drop_bank(g);
  ASSERT_EQ(count(ev, EventKind::kModeCompleted), 1);
  EXPECT_TRUE(g.extra_ball_lit());
  EXPECT_EQ(count(ev, EventKind::kExtraBallLit), 1);
  // ... which the next shot into the scoop collects, and starts the next mode.
  ev = into_scoop(g);
  EXPECT_EQ(count(ev, EventKind::kExtraBall), 1);
  EXPECT_FALSE(g.extra_ball_lit());
  EXPECT_EQ(g.extra_balls_pending(), 1);
  EXPECT_EQ(g.mode(), 2);
}

TEST(Progress, TheScoopHoldsTheBallAndKicksItOut) {
  Game g = in_play(modes_table());
  into_scoop(g);
  ASSERT_TRUE(g.world().ball_held(0));
  steps(g, static_cast<int>(g.table().rules.saucer_hold / g.table().time_step) + 10);
  EXPECT_FALSE(g.world().ball_held(0)) << "kicked out after saucer_hold";
  EXPECT_TRUE(g.ball_in_play());
  EXPECT_LT(g.world().ball_velocity().y(), 0) << "down towards the flippers";
}

TEST(Progress, AModeThatRunsOutOfTimeEndsUnfinishedAndTheNextStartsWhereItLeftOff) {
  Game g = in_play(modes_table());
  into_scoop(g);  // mode 0
  ASSERT_EQ(g.mode(), 0);
  // The ball stays clear of the bumpers for 25 s: the mode runs out.
  std::vector<Event> ev;
  for (int i = 0; i < 40 && g.mode() >= 0; ++i) {
    g.world().place_ball(Vec2(0.238, 0.30), Vec2(0, 0.5));
    const auto e = steps(g, 1000);
    ev.insert(ev.end(), e.begin(), e.end());
  }
  EXPECT_EQ(count(ev, EventKind::kModeEnded), 1);
  EXPECT_EQ(g.mode(), -1);
  EXPECT_EQ(g.modes_completed(), 0);
  // The modes go on across balls: the next start, on the next ball, is mode 1.
  drain(g);
  ASSERT_TRUE(g.waiting_for_launch());
  EXPECT_EQ(g.ball_number(), 2);
  g.launch();
  steps(g, 1);
  into_scoop(g);
  EXPECT_EQ(g.mode(), 1);
}

TEST(Progress, ABallThatEndsEndsItsModeButKeepsTheGamesProgress) {
  Game g = in_play(modes_table());
  into_scoop(g);
  complete_bumper_blitz(g);
  ASSERT_EQ(g.modes_completed(), 1);
  into_scoop(g);  // starts mode 1
  ASSERT_EQ(g.mode(), 1);
  g.clear_events();
  drain(g);
  EXPECT_EQ(count(g.events(), EventKind::kModeEnded), 1);
  EXPECT_EQ(g.mode(), -1);
  EXPECT_EQ(g.modes_completed(), 1);  // kept
}

TEST(Progress, TheBankLightsTheLockTheScoopLocksAndTheNextLockStartsAThreeBallMultiball) {
  Game g = in_play(lock_table(), 1);
  EXPECT_FALSE(g.lock_lit());
  into_scoop(g);  // not lit: a mode, no lock
  EXPECT_EQ(g.balls_locked(), 0);
  auto ev = drop_bank(g);
  ASSERT_EQ(count(ev, EventKind::kLockLit), 1);
  EXPECT_TRUE(g.lock_lit());
  ev = into_scoop(g);
  EXPECT_EQ(count(ev, EventKind::kLock), 1);
  EXPECT_EQ(g.balls_locked(), 1);
  EXPECT_FALSE(g.lock_lit());
  EXPECT_FALSE(g.multiball());
  drop_bank(g);
  ASSERT_TRUE(g.lock_lit());
  ev = into_scoop(g);
  ASSERT_EQ(count(ev, EventKind::kMultiball), 1);
  EXPECT_TRUE(g.multiball());
  EXPECT_EQ(g.mode(), -1) << "no mode runs on into multiball";
  // The two other balls come from the launcher, one after the other.
  int most = 0;
  for (int i = 0; i < 3000 && g.ball_in_play(); ++i) {
    g.step();
    ev.insert(ev.end(), g.events().begin(), g.events().end());
    g.clear_events();
    most = std::max(most, g.world().ball_count());
  }
  EXPECT_EQ(most, 3);
  // Two served, and more if a ball drained in multiball's first seconds (its ball saver).
  EXPECT_EQ(count(ev, EventKind::kBallAdded), 2 + count(ev, EventKind::kBallSaved));
}

TEST(Progress, TheJackpotScoresAtTheScoopOnlyInMultiballAndGrows) {
  Game g = in_play(lock_table(), 1);
  EXPECT_EQ(g.jackpot_value(), 5000);
  auto ev = into_scoop(g);
  EXPECT_EQ(count(ev, EventKind::kJackpot), 0) << "not in multiball";
  for (int k = 0; k < 2; ++k) {
    drop_bank(g);
    into_scoop(g);
  }
  ASSERT_TRUE(g.multiball());
  // Wait for the scoop to kick its ball out and the next ball to be served.
  steps(g, 1500);
  ASSERT_TRUE(g.multiball());
  ASSERT_GE(g.world().ball_count(), 2);
  ASSERT_FALSE(g.world().saucer_holding(0));
  const SaucerSpec& k = g.table().saucers[0];
  g.world().add_ball_at(k.centre + Vec2(0, k.radius + 0.004), Vec2(0, -0.3));
  const std::int64_t before = g.score();
  ev = steps(g, 30);
  ASSERT_EQ(count(ev, EventKind::kJackpot), 1);
  EXPECT_GE(g.score() - before, 5000);
  EXPECT_EQ(g.jackpots(), 1);
  EXPECT_EQ(g.jackpot_value(), 6000) << "jackpot_step more";
}

TEST(Progress, TheKickbackIsLitByTheLanesAndKicksTheBallBackUpOnce) {
  Game g = in_play(modes_table());
  std::vector<Event> ev;
  for (const char* lane : {"lane A", "lane C"}) {
    const auto e = roll_through(g, lane);
    ev.insert(ev.end(), e.begin(), e.end());
  }
  EXPECT_FALSE(g.kickback_lit());
  ev = roll_through(g, "lane B");  // the third lane: the group pays, the kickback lights
  ASSERT_EQ(count(ev, EventKind::kKickbackLit), 1);
  ASSERT_TRUE(g.kickback_lit());
  ev = roll_through(g, "left outlane");
  EXPECT_EQ(count(ev, EventKind::kKickback), 1);
  EXPECT_FALSE(g.kickback_lit());
  EXPECT_TRUE(g.ball_in_play()) << "kicked back up, not drained";
  ev = roll_through(g, "left outlane");
  EXPECT_EQ(count(ev, EventKind::kKickback), 0);
}

TEST(Progress, ASpinnerScoresPerTurnAndTurnsMoreForAFasterBall) {
  const TableSpec& t = modes_table();
  const RolloverSpec& r = t.rollovers[static_cast<std::size_t>(rollover(t, "spinner"))];
  ASSERT_TRUE(r.spinner);
  int turns[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    Game g = in_play(t);
    const double speed = k == 0 ? 0.3 : 2.0;
    g.world().place_ball(r.centre + Vec2(0, r.radius + 0.002), Vec2(0, -speed));
    const auto ev = steps(g, 10);
    for (const Event& e : ev) {
      if (e.kind != EventKind::kSpinner) continue;
      turns[k] = static_cast<int>(e.value);
      EXPECT_EQ(e.points, r.points * turns[k]);
    }
  }
  EXPECT_GE(turns[0], 1);
  EXPECT_GT(turns[1], turns[0]);
}

TEST(Progress, TheReplayScoreAwardsOneFreeGameAndTheMatchIsDrawnAtGameOver) {
  Game g = in_play(modes_table(), 1);
  std::vector<Event> ev;
  for (int i = 0; i < 40 && g.score() < 3000; ++i) {
    const auto e = strike(g, "bumper 1");
    ev.insert(ev.end(), e.begin(), e.end());
    const auto f = roll_through(g, "lane A");
    ev.insert(ev.end(), f.begin(), f.end());
  }
  ASSERT_GE(g.score(), 3000);
  EXPECT_EQ(count(ev, EventKind::kReplay), 1);
  EXPECT_EQ(g.replays(), 1);
  EXPECT_EQ(g.match_number(), -1);
  g.clear_events();
  drain(g);
  ASSERT_TRUE(g.game_over());
  EXPECT_GE(g.match_number(), 0);
  EXPECT_LE(g.match_number(), 90);
  EXPECT_EQ(g.match_number() % 10, 0);
  bool matched = false, seen = false;
  for (const Event& e : g.events()) {
    if (e.kind != EventKind::kMatch) continue;
    seen = true;
    matched = e.on;
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(matched, g.score() % 100 == g.match_number());
}

TEST(Progress, TheSkillShotLaneIsLitWhileTheBallWaitsAndTheFlipperButtonsAimIt) {
  const TableSpec t = load_table(shipped("arcade"));
  Game g(t, 3, 3);
  ASSERT_TRUE(g.waiting_for_launch());
  const int lit = g.skill_lane();
  ASSERT_GE(lit, 0) << "lit before the plunge";
  // The lamp of that lane shows it.
  bool lamp = false;
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    if (t.lamps[i].lit_by.kind == LampShows::Kind::kSkill && t.lamps[i].lit_by.rollover == lit) {
      lamp = g.lamp_lit(static_cast<int>(i));
    }
  }
  EXPECT_TRUE(lamp);
  const int a = rollover(t, "lane A"), b = rollover(t, "lane B"), c = rollover(t, "lane C");
  const auto next = [&](int l) { return l == a ? b : l == b ? c : a; };
  g.press(kRight, true);
  g.press(kRight, false);
  EXPECT_EQ(g.skill_lane(), next(lit));
  g.press(kLeft, true);
  g.press(kLeft, false);
  EXPECT_EQ(g.skill_lane(), lit);
  // Aim at lane B; the plunge keeps it.
  while (g.skill_lane() != b) {
    g.press(kRight, true);
    g.press(kRight, false);
  }
  g.launch();
  EXPECT_EQ(g.skill_lane(), b) << "what the player saw at the plunge is what counts";
  // A ball rolled straight through lane B is the skill shot.
  const RolloverSpec& r = t.rollovers[static_cast<std::size_t>(b)];
  g.world().place_ball(r.centre + Vec2(0, r.radius + 0.01), Vec2(0, -0.3));
  const auto ev = steps(g, 120);
  EXPECT_EQ(count(ev, EventKind::kSkillShot), 1);
}

TEST(Progress, WhileTheNextBallWaitsNothingOfTheLastBallIsLit) {
  // Bug 5: the last ball's lit lanes, multiplier insert and dropped targets showed while the
  // next ball waited.
  const TableSpec t = load_table(shipped("arcade"));
  Game g(t, 7, 3);
  g.launch();
  steps(g, 1);
  for (const char* lane : {"lane A", "lane B", "lane C"}) roll_through(g, lane);
  roll_through(g, "lane A");
  ASSERT_EQ(g.multiplier(), 2);
  const DropTargetSpec& d = t.drop_targets[0];
  g.world().place_ball((d.a + d.b) / 2 + Vec2(0.03, 0), Vec2(-1.2, 0));
  steps(g, 80);
  ASSERT_FALSE(g.world().drop_target_up(0));
  drain(g);
  ASSERT_TRUE(g.waiting_for_launch());
  EXPECT_EQ(g.multiplier(), 1);
  EXPECT_EQ(g.end_bonus(), 0);
  for (int i = 0; i < g.group_count(); ++i) EXPECT_EQ(g.group_progress(i), 0u) << i;
  for (int i = 0; i < g.world().drop_target_count(); ++i) EXPECT_TRUE(g.world().drop_target_up(i));
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    using K = LampShows::Kind;
    const K k = t.lamps[i].lit_by.kind;
    if (k == K::kSkill) continue;  // aiming: one is lit
    // The game's progress carries across balls, and so do its lamps (the kickback the lanes lit).
    if (k == K::kLock || k == K::kKickback || k == K::kExtraLit || k == K::kMode) continue;
    EXPECT_FALSE(g.lamp_lit(static_cast<int>(i))) << t.lamps[i].name;
  }
}

TEST(Progress, AMidGameBallReplaysExactlyWithWhatItTookOverFromTheBallsBefore) {
  // A ball that starts with a mode completed, the extra ball lit and its skill lane aimed
  // replays to the same score and final state: the replay carries that over (Game::carry).
  Game g(modes_table(), 5, 3);
  g.launch();
  steps(g, 1);
  into_scoop(g);
  complete_bumper_blitz(g);
  into_scoop(g);
  drop_bank(g);
  ASSERT_TRUE(g.extra_ball_lit());
  drain(g);
  ASSERT_TRUE(g.waiting_for_launch());
  g.press(kRight, true);  // aims the skill shot
  g.press(kRight, false);
  BallRecorder rec(g);
  rec.begin(12345);
  const std::vector<std::int64_t> carried = g.carry();
  g.launch();
  for (int i = 0; i < 200 && g.ball_in_play(); ++i) steps(g, 500);
  const Replay r = rec.finish("tester", "2026-12-25T08:00:00Z", "g", 2);
  EXPECT_EQ(r.carry, carried);
  EXPECT_EQ(r.carry[1], 2) << "the next mode";
  EXPECT_EQ(r.carry[2], 2) << "modes completed";
  EXPECT_EQ(r.carry[4], 1) << "the extra ball lit";
  const ReplayResult back = run_replay(r, modes_table());
  EXPECT_TRUE(back.same) << back.score << " vs " << r.score;
  // What a carry sets is what carry() reads back.
  Game h(modes_table(), 9, 3);
  h.set_carry(carried);
  EXPECT_EQ(h.carry(), carried);
  EXPECT_TRUE(h.extra_ball_lit());
  EXPECT_EQ(h.modes_completed(), 2);
}

}  // namespace
}  // namespace progress_test
}  // namespace pinball
