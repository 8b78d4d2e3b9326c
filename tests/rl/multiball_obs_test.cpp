// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Agents see every ball and the rules (issue 29): the most urgent ball first, the further balls
// of a multiball table, the rules' progress, Cheat's look-ahead over all balls, and a clear word
// for an agent file of another state vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/core/check.hpp"
#include "pinball/rl/binary_io.hpp"
#include "pinball/rl/cheat.hpp"
#include "pinball/rl/dqn.hpp"
#include "pinball/rl/environment.hpp"

namespace pinball {
namespace multiball_obs_test {

using testing_support::shipped;

const TableSpec& arcade() {
  static const TableSpec t = load_table(shipped("arcade"));
  return t;
}

int index_of(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  EXPECT_NE(it, names.end()) << n;
  return static_cast<int>(it - names.begin());
}

// The state entries of ball `i` of the world: x, y, vx, vy as write_state makes them.
std::array<float, 4> entries(const World& w, int i) {
  const TableSpec& t = w.table();
  const Vec2& p = w.ball_position(i);
  const Vec2& v = w.ball_velocity(i);
  return {static_cast<float>(2 * p.x() / t.width - 1), static_cast<float>(2 * p.y() / t.height - 1),
          static_cast<float>(v.x() / 4), static_cast<float>(v.y() / 4)};
}

TEST(MultiballObs, PaperTablesKeepTheirStateVector) {
  std::vector<std::string> tables = {shipped("single"), shipped("composite")};
  for (const char* f : {"gen-1", "gen-2", "gen-3", "gen-4", "harder", "sequential"}) {
    tables.push_back(shipped(std::string("composite-test/") + f));
  }
  for (const std::string& f : tables) {
    const TableSpec t = load_table(f);
    EXPECT_EQ(Environment::state_balls(t), 1) << f;
    const auto names = Environment::state_names(t);
    EXPECT_EQ(names.size(), state_index::kFixed + t.rollovers.size() +
                                static_cast<std::size_t>(composite_members(t)) +
                                t.drop_targets.size())
        << f;
    EXPECT_EQ(names.back(),
              t.drop_targets.empty()
                  ? (composite_members(t) > 0 ? "member_" + std::to_string(composite_members(t) - 1)
                                              : names.back())
                  : "drop_up_" + std::to_string(t.drop_targets.size() - 1))
        << f;
  }
  EXPECT_EQ(Environment::state_size(load_table(shipped("single"))), 20);
}

TEST(MultiballObs, ArcadeHasItsBallsAndRules) {
  const TableSpec& t = arcade();
  EXPECT_EQ(Environment::state_balls(t), 3);
  const auto names = Environment::state_names(t);
  ASSERT_EQ(static_cast<int>(names.size()), Environment::state_size(t));
  const std::size_t old = state_index::kFixed + t.rollovers.size() +
                          static_cast<std::size_t>(composite_members(t)) + t.drop_targets.size();
  const std::vector<std::string> tail = {
      "ball1_x",  "ball1_y",      "ball1_vx",  "ball1_vy",     "ball1_present",
      "ball2_x",  "ball2_y",      "ball2_vx",  "ball2_vy",     "ball2_present",
      "mode_0",   "mode_1",       "mode_2",    "mode_3",       "mode_time",
      "lock_lit", "balls_locked", "multiball", "kickback_lit", "extra_ball_lit"};
  ASSERT_EQ(names.size(), old + tail.size());
  EXPECT_EQ(std::vector<std::string>(names.begin() + static_cast<long>(old), names.end()), tail);
}

// A multiball game whose ball 1 falls at the flippers while ball 0 lies high on the table:
// ball 1 is the most urgent, so it is slot 0 of the state vector and the observation's ball.
TEST(MultiballObs, TheMostUrgentBallIsSlotZero) {
  const TableSpec& t = arcade();
  Game g(t, 0, 1);
  g.new_game(3);
  g.world().place_ball(Vec2(0.25, 0.70), Vec2(0.0, 0.3));    // high, rising
  g.world().add_ball_at(Vec2(0.20, 0.25), Vec2(0.1, -0.8));  // near the flippers, falling
  const World& w = g.world();
  ASSERT_EQ(w.ball_count(), 2);
  EXPECT_LT(Environment::ball_urgency(w, 1), Environment::ball_urgency(w, 0));
  std::array<int, kMaxBalls> order{};
  ASSERT_EQ(Environment::balls_by_urgency(w, order), 2);
  EXPECT_EQ(order[0], 1);
  EXPECT_EQ(order[1], 0);
  const Observation o = Environment::observe(g, true);
  EXPECT_EQ(o.position, w.ball_position(1));
  EXPECT_EQ(o.velocity, w.ball_velocity(1));
  const auto names = Environment::state_names(t);
  const auto first = entries(w, 1), second = entries(w, 0);
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(o.state[static_cast<std::size_t>(e)], first[static_cast<std::size_t>(e)]);
  }
  const int b1 = index_of(names, "ball1_x");
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(o.state[static_cast<std::size_t>(b1 + e)], second[static_cast<std::size_t>(e)]);
  }
  EXPECT_EQ(o.state[static_cast<std::size_t>(index_of(names, "ball1_present"))], 1.f);
  const int b2 = index_of(names, "ball2_x");
  for (int e = 0; e < 5; ++e) EXPECT_EQ(o.state[static_cast<std::size_t>(b2 + e)], 0.f);
  EXPECT_TRUE(Environment::in_control_region(g));  // ball 1 is in it, ball 0 not
}

// A ball in the shooter lane and a held one rank after a ball on the playfield.
TEST(MultiballObs, LaneAndHeldBallsAreLeastUrgent) {
  const TableSpec& t = arcade();
  Game g(t, 0, 1);
  g.new_game(3);
  g.world().place_ball(Vec2(t.launcher.position.x(), 0.10), Vec2(0, -0.2));  // in the lane
  g.world().add_ball_at(Vec2(0.25, 0.75), Vec2(0, 0.5));  // high on the playfield, rising
  const World& w = g.world();
  EXPECT_GE(Environment::ball_urgency(w, 0), Environment::kLaneUrgency);
  EXPECT_LT(Environment::ball_urgency(w, 1), Environment::kLaneUrgency);
  std::array<int, kMaxBalls> order{};
  Environment::balls_by_urgency(w, order);
  EXPECT_EQ(order[0], 1);
}

// Plays arcade with Cheat through the Environment (the user's path) and checks every decision's
// state vector against the game: the balls by urgency and the rules' progress. Returns how many
// decisions had several balls.
int play_and_check(int balls, std::uint64_t seed, int* urgent_not_zero, int* modes, int* locks) {
  const TableSpec& t = arcade();
  const auto names = Environment::state_names(t);
  const int mode0 = index_of(names, "mode_0"), mode_time = index_of(names, "mode_time");
  const int lock = index_of(names, "lock_lit"), multi = index_of(names, "multiball");
  const int kick = index_of(names, "kickback_lit"), b1 = index_of(names, "ball1_x");
  Environment env(t, ActionSet::kPaper, true);
  CheatAgent cheat(t);
  int several = 0;
  for (int b = 0; b < balls; ++b) {
    TimeStep ts = env.reset(derive_seed(seed, static_cast<std::uint64_t>(b)));
    while (!env.done()) {
      const Game& g = env.game();
      const World& w = g.world();
      const auto& st = ts.observation.state;
      std::array<int, kMaxBalls> order{};
      const int n = Environment::balls_by_urgency(w, order);
      const auto first = entries(w, order[0]);
      for (int e = 0; e < 4; ++e) {
        EXPECT_EQ(st[static_cast<std::size_t>(e)], first[static_cast<std::size_t>(e)]);
      }
      for (int s = 1; s < 3; ++s) {
        const std::size_t at = static_cast<std::size_t>(b1 + 5 * (s - 1));
        EXPECT_EQ(st[at + 4], s < n ? 1.f : 0.f);
        if (s < n) {
          EXPECT_EQ(st[at], entries(w, order[static_cast<std::size_t>(s)])[0]);
        }
      }
      if (n > 1) ++several;
      if (n > 1 && order[0] != 0) ++*urgent_not_zero;
      for (int m = 0; m < 4; ++m) {
        EXPECT_EQ(st[static_cast<std::size_t>(mode0 + m)], g.mode() == m ? 1.f : 0.f);
      }
      if (g.mode() >= 0) {
        ++*modes;
        EXPECT_GT(st[static_cast<std::size_t>(mode_time)], 0.f);
        EXPECT_LE(st[static_cast<std::size_t>(mode_time)], 1.f);
      }
      if (g.lock_lit()) ++*locks;
      EXPECT_EQ(st[static_cast<std::size_t>(lock)], g.lock_lit() ? 1.f : 0.f);
      EXPECT_EQ(st[static_cast<std::size_t>(multi)], g.multiball() ? 1.f : 0.f);
      EXPECT_EQ(st[static_cast<std::size_t>(kick)], g.kickback_lit() ? 1.f : 0.f);
      ts = env.step(cheat.act(ts.observation));
    }
  }
  return several;
}

TEST(MultiballObs, CheatsGameShowsEveryBallAndTheRules) {
  int urgent_not_zero = 0, modes = 0, locks = 0;
  const int several = play_and_check(60, 2, &urgent_not_zero, &modes, &locks);
  EXPECT_GT(several, 0);          // multiball happened
  EXPECT_GT(urgent_not_zero, 0);  // and a ball other than ball 0 was played first
  EXPECT_GT(modes, 0);
  EXPECT_GT(locks, 0);
}

// Cheat's model starts from the game's snapshot (Game::State): in multiball it holds every
// ball, so a look-ahead from it predicts the live steps exactly (the same jitter stream too).
TEST(MultiballObs, ALookAheadInMultiballPredictsTheRealSteps) {
  const TableSpec& t = arcade();
  Environment env(t, ActionSet::kPaper, false);
  CheatAgent cheat(t);
  Game model(t, 0, 1);
  int checked = 0;
  for (int b = 0; b < 80 && checked < 20; ++b) {
    TimeStep ts = env.reset(derive_seed(2, static_cast<std::uint64_t>(b)));
    while (!env.done() && checked < 20) {
      const int a = cheat.act(ts.observation);
      if (env.game().world().ball_count() > 1) {
        Game::State s;
        env.game().save(s);
        model.restore(s);
        Environment::apply_action(model, a);
        ts = env.step(a);
        for (int k = 0; k < ts.ticks; ++k) model.step();
        const World& live = env.game().world();
        ASSERT_EQ(model.world().ball_count(), live.ball_count());
        for (int i = 0; i < live.ball_count(); ++i) {
          EXPECT_EQ(model.world().ball_position(i), live.ball_position(i));
          EXPECT_EQ(model.world().ball_velocity(i), live.ball_velocity(i));
        }
        EXPECT_EQ(model.score(), env.game().score());
        ++checked;
        continue;
      }
      ts = env.step(a);
    }
  }
  EXPECT_EQ(checked, 20);
}

// An agent file whose network was made for another state vector of the same table (the shipped
// arcade dqn of the 37-entry vector) is refused with a word that says so, not as damaged.
TEST(MultiballObs, ADqnOfAnotherStateSizeIsRefusedClearly) {
  const TableSpec& single = testing_support::single();
  DqnAgent small(single);
  small.configure();
  BinaryWriter w;
  small.save_state(w);
  DqnAgent agent(arcade());
  agent.configure();
  BinaryReader r(w.bytes(), "old.agent");
  try {
    agent.load_state(r);
    FAIL() << "loaded";
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("old.agent: the dqn network takes a state vector of 20 entries, but table "
                     "'arcade' has 57"),
              std::string::npos)
        << m;
    EXPECT_EQ(m.find("damaged"), std::string::npos) << m;
  }
}

}  // namespace multiball_obs_test
}  // namespace pinball
