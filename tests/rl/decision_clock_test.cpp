// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The shapes of issue 27: the one decision clock (used by the environment and the front end's
// agents alike), World as a shared scene plus a State value, and the always-on checks at the
// entry points.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "../test_tables.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/rl/decision_clock.hpp"
#include "pinball/rl/environment.hpp"

namespace pinball {
namespace decision_clock_test {

const TableSpec& arcade() {
  static const TableSpec t = load_table(testing_support::shipped("arcade"));
  return t;
}

TEST(DecisionClock, FirstTickInTheRegionThenEveryPeriod) {
  TableSpec t = testing_support::single();
  t.time_step = 0.001;
  t.decision_interval = 0.004;
  DecisionClock c(t);
  EXPECT_EQ(c.period(), 4);
  c.restart();
  EXPECT_FALSE(c.due(false));  // out of the region: never
  EXPECT_TRUE(c.due(true));    // a new ball: its first tick in the region
  c.decided();
  for (int i = 1; i < 4; ++i) {
    c.ticked();
    EXPECT_FALSE(c.due(true)) << i << " ticks after a decision";
  }
  c.ticked();
  EXPECT_TRUE(c.due(true));
  EXPECT_FALSE(c.due(false));
  t.decision_interval = 0.0001;  // shorter than a tick: every tick
  EXPECT_EQ(DecisionClock::period_of(t), 1);
}

// The environment and the front end's controller run the same clock: an agent driven through
// each, on the same ball, decides at the same ticks and so plays the same ball, bit for bit.
TEST(DecisionClock, TheEnvironmentAndTheFrontEndsControllerDecideAtTheSameTicks) {
  const TableSpec& t = testing_support::single();
  for (std::uint64_t seed : {3u, 17u, 101u}) {
    Environment env(t);
    auto flail = make_agent("flail", t);
    TimeStep ts = env.reset(seed);
    while (!env.done()) ts = env.step(flail->act(ts.observation));
    const std::uint64_t env_hash = env.game().world().state_hash();
    const std::int64_t env_score = env.game().score();

    AgentController c(make_agent("flail", t), t);
    Game g(t, seed, 1);
    g.new_game(seed);
    g.launch(c.launch_strength(g));
    c.on_launch(g);
    while (g.ball_in_play()) {
      c.before_step(g);
      if (g.ball_in_play()) g.step();
      c.after_step(g);
      if (g.waiting_for_launch() && g.ball_scores().empty()) {
        g.launch(c.launch_strength(g));
        c.on_launch(g);
      }
    }
    EXPECT_EQ(g.world().state_hash(), env_hash) << "seed " << seed;
    EXPECT_EQ(g.score(), env_score) << "seed " << seed;
  }
}

TEST(WorldState, ACopySharesTheSceneAndContinuesAsTheOriginal) {
  World a(arcade(), 5);
  a.launch();
  for (int i = 0; i < 500; ++i) a.step();
  World b = a;  // the scene shared, the state copied
  EXPECT_EQ(&b.table(), &a.table());
  EXPECT_EQ(&b.static_shapes(), &a.static_shapes());
  for (int i = 0; i < 3000 && a.ball_in_play(); ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.snapshot(), b.snapshot());
  // save and restore are the state's assignment: a restored World equals the saved one.
  World c(arcade(), 99);
  c.restore(a.snapshot());
  EXPECT_EQ(c.snapshot(), a.snapshot());
  World other(testing_support::single(), 1);
  EXPECT_THROW(other.restore(a.snapshot()), UserError);  // other drop targets and rollovers
}

TEST(EntryChecks, AreOnInReleaseBuildsToo) {
  World w(testing_support::single(), 1);
  EXPECT_THROW(w.set_flipper(2, true), std::logic_error);
  EXPECT_THROW(w.set_flipper(-1, true), std::logic_error);
  Environment env(testing_support::single());
  TimeStep ts = env.reset(1);
  while (!env.done()) ts = env.step(kNoop);
  EXPECT_THROW(env.step(kNoop), StepAfterEnd);
}

}  // namespace decision_clock_test
}  // namespace pinball
