// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Ramps and orbits (docs/tables.md, [[ramp]] and [[orbit]]) through the user's path: the test
// table tests/tables/shots.toml loaded by the loader, balls put on the table and played by the
// Game, and every loader error of the two sections at its file position.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "game_support.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace shots_test {

const std::string kPath =
    "[[0.08, 0.38], [0.08, 0.66], [0.10, 0.76], [0.15, 0.82], [0.21, 0.83], [0.26, 0.80]]";
const std::string kShots = std::string(PINBALL_TEST_TABLES_DIR) + "/shots.toml";

std::string shots_text() {
  return testing_support::read_text(kShots);
}

int count(const Game& g, EventKind k) {
  return static_cast<int>(std::count_if(g.events().begin(), g.events().end(),
                                        [&](const Event& e) { return e.kind == k; }));
}

// Runs the game until event `k` or `seconds` of simulation, the events kept.
bool run_until(Game& g, EventKind k, double seconds) {
  const auto steps = static_cast<int>(seconds / g.table().time_step);
  for (int i = 0; i < steps && g.ball_in_play(); ++i) {
    g.step();
    if (count(g, k) > 0) return true;
  }
  return false;
}

// The text with `from` (the first after `anchor`) replaced by `to`, and the line:column of the
// replacement (where the loader must blame it).
struct Edit {
  std::string text, where;
};
Edit edited(const std::string& anchor, const std::string& from, const std::string& to) {
  std::string t = shots_text();
  const std::size_t a = t.find("\n" + anchor + "\n");  // a section header, not a comment
  const std::size_t i = a == std::string::npos ? a : t.find(from, a);
  if (i == std::string::npos) throw std::logic_error("test setup: '" + from + "' not found");
  t.replace(i, from.size(), to);
  const std::size_t line_start = t.rfind('\n', i) + 1;
  const auto line = std::count(t.begin(), t.begin() + static_cast<long>(i), '\n') + 1;
  // The value's position: after "key = " when the edit is of a whole line.
  const std::size_t eq = to.find("= ");
  const std::size_t col = (eq != std::string::npos ? i + eq + 2 : i) - line_start + 1;
  return {t, "bad.toml:" + std::to_string(line) + ":" + std::to_string(col) + ": "};
}

std::string error_of(const std::string& text) {
  try {
    parse_table(text, "bad.toml");
  } catch (const TableError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_error(const Edit& e, const std::string& says) {
  const std::string m = error_of(e.text);
  EXPECT_EQ(m.rfind(e.where, 0), 0u) << m << "\n(expected at " << e.where << ")";
  EXPECT_NE(m.find(says), std::string::npos) << m;
}

TEST(Shots, TheTestTableLoadsWithItsRampMadeIntoRailsAGateAndTwoHiddenSensors) {
  const TableSpec t = load_table(kShots);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
  ASSERT_EQ(t.ramps.size(), 1u);
  ASSERT_EQ(t.orbits.size(), 1u);
  const RampSpec& r = t.ramps[0];
  ASSERT_GE(r.left_rail, 0);
  ASSERT_GE(r.exit_gate, 0);
  EXPECT_EQ(t.walls[static_cast<std::size_t>(r.left_rail)].ramp, 0);
  EXPECT_TRUE(t.walls[static_cast<std::size_t>(r.exit_gate)].one_way);
  // The rails' faces are `width` apart: their centrelines width + thickness.
  const Vec2 l0 = t.walls[static_cast<std::size_t>(r.left_rail)].points[0];
  const Vec2 r0 = t.walls[static_cast<std::size_t>(r.right_rail)].points[0];
  EXPECT_NEAR((l0 - r0).norm(), r.width + r.rail_thickness, 1e-12);
  EXPECT_EQ(t.rollovers[static_cast<std::size_t>(r.entrance)].ramp, 0);
  EXPECT_EQ(t.rollovers[static_cast<std::size_t>(r.exit)].ramp, 0);
  EXPECT_EQ(r.lit.kind, ShotLights::Kind::kLock);
  EXPECT_EQ(t.orbits[0].entry_rollover, 0);
  EXPECT_EQ(t.orbits[0].exit_rollover, 1);
  // Named shots: the mode and the jackpot name the ramp and the orbit.
  EXPECT_EQ(t.modes[0].targets[0], (ShotRef{ShotRef::Kind::kRamp, 0}));
  EXPECT_EQ(t.modes[0].targets[1], (ShotRef{ShotRef::Kind::kOrbit, 0}));
  EXPECT_EQ(t.rules.jackpot_at[0], (ShotRef{ShotRef::Kind::kRamp, 0}));
}

TEST(Shots, ABallShotUpTheRampMakesItScoresAndLightsTheLock) {
  const TableSpec t = load_table(kShots);
  Game g = testing_support::launched(t);
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 2.5));
  g.clear_events();
  EXPECT_FALSE(g.lock_lit());
  EXPECT_TRUE(g.shot_lit({ShotRef::Kind::kRamp, 0}));  // it lights the lock, still unlit
  const std::int64_t before = g.score();
  ASSERT_TRUE(run_until(g, EventKind::kRampMade, 2.0));
  const auto made = std::find_if(g.events().begin(), g.events().end(),
                                 [](const Event& e) { return e.kind == EventKind::kRampMade; });
  EXPECT_EQ(made->index, 0);
  EXPECT_EQ(made->points, 3000);
  EXPECT_GE(g.score() - before, 3000);
  EXPECT_EQ(count(g, EventKind::kLockLit), 1);
  EXPECT_TRUE(g.lock_lit());
  EXPECT_FALSE(g.shot_lit({ShotRef::Kind::kRamp, 0}));  // nothing left to light
  EXPECT_EQ(g.ramp_made(0), 1);
  EXPECT_EQ(count(g, EventKind::kRollover), 0);  // its sensors are hidden: no lane events
}

TEST(Shots, ABallThatFailsToClimbRollsBackOutOfTheEntranceUnmade) {
  const TableSpec t = load_table(kShots);
  const RampSpec& r = t.ramps[0];
  Game g = testing_support::launched(t);
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 0.75));
  g.clear_events();
  double highest = 0;
  bool back_out = false;
  for (int i = 0; i < 3000 && g.ball_in_play(); ++i) {
    g.step();
    const Vec2 p = g.world().ball_position();
    highest = std::max(highest, p.y());
    if (highest > r.path[0].y() + r.width && p.y() < r.path[0].y() - 0.02) back_out = true;
  }
  EXPECT_GT(highest, r.path[0].y() + r.width);  // it was in the lane, past the entrance sensor
  EXPECT_TRUE(back_out);                        // and came back out of its entrance
  EXPECT_EQ(count(g, EventKind::kRampMade), 0);
  EXPECT_NE(g.world().ball_end(), BallEnd::kStuck);
}

TEST(Shots, NothingEntersTheRampByItsExit) {
  const TableSpec t = load_table(kShots);
  const RampSpec& r = t.ramps[0];
  const Vec2 exit = r.path.back();
  const Vec2 out = (r.path.back() - r.path[r.path.size() - 2]).normalized();
  Game g = testing_support::launched(t);
  g.world().place_ball(exit + out * 0.05, -out * 1.5);  // straight at the exit from outside
  g.clear_events();
  double deepest = 1;
  for (int i = 0; i < 500 && g.ball_in_play(); ++i) {
    g.step();
    const Vec2 p = g.world().ball_position() - exit;
    const double lateral = std::abs(p.x() * out.y() - p.y() * out.x());
    if (lateral < r.width / 2) deepest = std::min(deepest, p.dot(out));
  }
  EXPECT_GT(deepest, t.ball_radius * 0.99);  // stopped by the gate, a ball radius out
  EXPECT_EQ(count(g, EventKind::kRampMade), 0);
}

TEST(Shots, TheOrbitIsMadeBothWaysWithEitherWayAndOneWayWithout) {
  TableSpec t = load_table(kShots);
  for (const bool either : {true, false}) {
    t.orbits[0].either_way = either;
    for (const double x : {0.03, 0.455}) {  // up the left lane (entry first), up the right
      Game g = testing_support::launched(t);
      g.world().place_ball(Vec2(x, 0.45), Vec2(0, 3.0));
      g.clear_events();
      const bool made = run_until(g, EventKind::kOrbitMade, 2.0);
      EXPECT_EQ(made, either || x < 0.1) << "either_way " << either << ", from x = " << x;
      if (made) {
        EXPECT_EQ(g.orbit_made(0), 1);
        EXPECT_EQ(count(g, EventKind::kRollover), 2);  // the orbit's rollovers score as lanes
      }
    }
  }
}

TEST(Shots, ARunningModeCountsTheRampAndLightsItsArrow) {
  const TableSpec t = load_table(kShots);
  Game g = testing_support::launched(t);
  g.world().place_ball(Vec2(0.238, 0.50), Vec2(0, 1.0));  // up into the target: the mode start
  ASSERT_TRUE(run_until(g, EventKind::kModeStarted, 1.0));
  EXPECT_TRUE(g.shot_lit({ShotRef::Kind::kOrbit, 0}));  // a goal of the running mode
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 2.5));
  g.clear_events();
  ASSERT_TRUE(run_until(g, EventKind::kRampMade, 2.0));
  EXPECT_EQ(g.mode_hits(), 1);
}

TEST(Shots, TheLoaderBlamesEachBadRampOrOrbitAtItsPlace) {
  expect_error(
      edited("[[orbit]]", "\"orbit left\"", "\"orbit lefft\""),
      "orbit[0].entry: no [[rollover]] is named 'orbit lefft'; did you mean 'orbit left'?");
  expect_error(edited("[[ramp]]", "0.034", "0.027"),
               "ramp[0].width = 0.027 must be above the ball's diameter");
  expect_error(edited("[[ramp]]", kPath, "[[0.08, 0.38]]"),
               "ramp[0].path needs at least two points");
  expect_error(edited("[[ramp]]", "time = 3.0", "time = 0"), "ramp[0].time must be above 0 s");
  expect_error(edited("[[orbit]]", "time = 2.0", "time = 0.0"), "orbit[0].time must be above 0 s");
  expect_error(edited("[[ramp]]", "\"lock\"", "\"lokc\""),
               "ramp[0].lights: 'lokc' is not something a shot can light");
  // A path that falls and climbs again would trap a failed ball in its dip: blamed at the
  // point where it climbs again (the seventh).
  {
    Edit e = edited("[[ramp]]", "[0.26, 0.80]]", "[0.26, 0.80], [0.30, 0.82]]");
    const std::size_t at = e.text.find("[0.30, 0.82]");
    const std::size_t line_start = e.text.rfind('\n', at) + 1;
    const auto line = std::count(e.text.begin(), e.text.begin() + static_cast<long>(at), '\n') + 1;
    e.where = "bad.toml:" + std::to_string(line) + ":" + std::to_string(at - line_start + 1) + ": ";
    expect_error(e, "ramp[0].path[6] climbs again after the path fell");
  }
}

TEST(Shots, ARampWhoseRailsCrossAnotherSolidIsRefused) {
  // Moved right, the ramp's rails run through the guard arc round the scoring obstacle.
  const Edit e = edited("[[ramp]]", kPath, "[[0.20, 0.45], [0.20, 0.70]]");
  const std::string m = error_of(e.text);
  // Blamed on the [[ramp]] table, with the element it crosses.
  const std::size_t at = e.text.find("\n[[ramp]]\n");
  const auto line = std::count(e.text.begin(), e.text.begin() + static_cast<long>(at), '\n') + 2;
  EXPECT_EQ(m.rfind("bad.toml:" + std::to_string(line) + ":", 0), 0u) << m;
  EXPECT_NE(m.find("ramp[0] 'centre ramp': its left rail crosses arc[1]"), std::string::npos) << m;
}

}  // namespace shots_test
}  // namespace pinball

namespace pinball {
namespace shots_test {

// A snapshot restores the shots' state (a ramp half made goes on to be made); one without it
// (as the Python module's bytes are) restores with no sensor passed.
TEST(Shots, ASnapshotCarriesAShotHalfMadeAndOneWithoutItRestores) {
  const TableSpec t = load_table(kShots);
  Game g = testing_support::launched(t);
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 2.5));
  for (int i = 0; i < 150; ++i) g.step();  // past the entrance sensor, not yet at the exit
  const Game::State half = g.snapshot();
  Game h(t, 2, 1);
  h.restore(half);
  EXPECT_TRUE(run_until(h, EventKind::kRampMade, 2.0));
  Game::State bare = half;
  bare.ramp_from.clear();
  bare.orbit_from.clear();
  bare.orbit_end.clear();
  bare.ramps_made.clear();
  bare.orbits_made.clear();
  Game k(t, 2, 1);
  k.restore(bare);
  EXPECT_FALSE(run_until(k, EventKind::kRampMade, 2.0));  // its entrance pass was not kept
  EXPECT_EQ(k.ramp_made(0), 0);
}

}  // namespace shots_test
}  // namespace pinball
