// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The player's action set (hold, release, nudge, plunge) and the state vector, through the
// Environment and the front end's AgentController, as agents and the Python module use them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_tables.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/rl/environment.hpp"
#include "pinball/rl/evaluate.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

// An agent that plays a fixed player's action at every decision (and a fixed plunge).
class FixedPlayer : public Agent {
 public:
  FixedPlayer(int action, int plunge) : action_(action), plunge_(plunge) {}
  std::string name() const override { return "fixed"; }
  ActionSet action_set() const override { return ActionSet::kPlayer; }
  bool wants_state() const override { return true; }
  int act(const Observation& o) override { return o.launch ? plunge_ : action_; }

 private:
  int action_, plunge_;
};

TEST(PlayerActions, NamesCountsAndParsing) {
  EXPECT_EQ(action_count(ActionSet::kPaper), 2);
  EXPECT_EQ(action_count(ActionSet::kPlayer), 10);
  EXPECT_EQ(parse_action_set("player"), ActionSet::kPlayer);
  EXPECT_EQ(parse_action_set("paper"), ActionSet::kPaper);
  EXPECT_THROW(parse_action_set("full"), UserError);
  EXPECT_EQ(action_name(ActionSet::kPlayer, 3), "hold both");
  EXPECT_EQ(action_name(ActionSet::kPlayer, 9, true), "plunge 9/9");
  EXPECT_EQ(action_name(ActionSet::kPlayer, 6), "tap both");
  EXPECT_EQ(action_name(ActionSet::kPaper, 1), "flip");
}

TEST(PlayerActions, ArcadeStartsWithAPlungeAndItsStrengthMatters) {
  const TableSpec t = load_table(shipped("arcade"));
  Environment env(t, ActionSet::kPlayer, true);
  ASSERT_TRUE(env.launch_decisions());
  TimeStep ts = env.reset(5);
  EXPECT_TRUE(ts.observation.launch);
  EXPECT_FALSE(env.game().ball_in_play());
  EXPECT_EQ(ts.observation.state[state_index::kAtLaunch], 1.f);  // at_launch
  const Environment::State at_launch = env.snapshot();
  const TimeStep soft = env.step(0);
  const double soft_time = env.game().world().ball_time();
  env.restore(at_launch);
  const TimeStep full = env.step(9);
  EXPECT_FALSE(full.observation.launch);
  // A soft plunge and a full one take the ball different ways (it reaches the flippers at
  // another time, or another place).
  EXPECT_TRUE(soft_time != env.game().world().ball_time() ||
              soft.observation.position != full.observation.position);
}

TEST(PlayerActions, PaperTablesHaveNoPlungeAndThePaperSetIsUnchanged) {
  const TableSpec t = load_table(shipped("single"));
  Environment player(t, ActionSet::kPlayer, true);
  EXPECT_FALSE(player.launch_decisions());
  const TimeStep ts = player.reset(3);
  EXPECT_FALSE(ts.observation.launch);
  // The paper's set: release-and-flip, as before (evaluate() with Flail is what the paper's
  // figures stand on; environment_test checks its numbers).
  Environment paper(t);
  EXPECT_EQ(paper.action_count(), 2);
  EXPECT_TRUE(paper.reset(3).observation.state.empty());
  EXPECT_THROW(paper.step(2), UserError);
  EXPECT_THROW(player.step(10), UserError);
  EXPECT_THROW(player.step(-1), UserError);
}

TEST(PlayerActions, AHeldFlipperStaysUpUntilReleased) {
  const TableSpec t = load_table(shipped("single"));
  Environment env(t, ActionSet::kPlayer, true);
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 40 && checked < 5; ++seed) {
    TimeStep ts = env.reset(derive_seed(11, seed));
    if (env.done()) continue;
    ts = env.step(1);  // hold left
    if (env.done()) continue;
    EXPECT_TRUE(env.game().world().flipper_up(kLeft));
    EXPECT_FALSE(env.game().world().flipper_up(kRight));
    EXPECT_EQ(ts.observation.state[state_index::kLeftPressed], 1.f);
    EXPECT_EQ(ts.observation.state[state_index::kRightPressed], 0.f);
    EXPECT_NEAR(ts.observation.state[state_index::kLeftAngle], 1.f, 1e-6);  // up
    ts = env.step(2);  // hold right: left released
    if (env.done()) continue;
    EXPECT_FALSE(env.game().world().flipper_up(kLeft));
    EXPECT_TRUE(env.game().world().flipper_up(kRight));
    ++checked;
  }
  EXPECT_EQ(checked, 5);  // the case was played, not skipped
}

TEST(PlayerActions, HeldFlippersCradleAndAReleaseIsAnAction) {
  // Holding both flippers, balls that come down the inlanes come to rest by a raised flipper:
  // decisions keep coming while it rests there, longer than the stuck rule's time (a held
  // flipper is not a stuck ball), and a release is an action that drops the flippers.
  // (On arcade the ball then rests in the notch between the inlane guide's end and the
  // flipper's base circle, which a release does not free: issue 28, item 1.)
  const TableSpec t = load_table(shipped("arcade"));
  Environment env(t, ActionSet::kPlayer, true);
  const int long_rest = static_cast<int>(t.stuck_time / t.decision_interval) + 5;
  int cradled = 0;
  for (std::uint64_t ball = 0; ball < 60 && cradled < 5; ++ball) {
    TimeStep ts = env.reset(derive_seed(21, ball));
    int still = 0;
    while (!env.done()) {
      const bool launch = ts.observation.launch;
      const bool resting = !launch && ts.observation.in_region &&
                           ts.observation.velocity.norm() < 0.02 &&
                           env.game().world().flipper_up(kLeft);
      still = resting ? still + 1 : 0;
      if (still >= long_rest) {
        ++cradled;
        ts = env.step(0);  // release
        EXPECT_FALSE(env.game().world().flipper_up(kLeft));
        EXPECT_FALSE(env.game().world().flipper_up(kRight));
        if (!env.done()) {
          EXPECT_EQ(ts.observation.state[state_index::kLeftPressed], 0.f);
          EXPECT_EQ(ts.observation.state[state_index::kRightPressed], 0.f);
        }
        break;
      }
      ts = env.step(launch ? 9 : 3);
    }
  }
  EXPECT_GE(cradled, 5);
}

TEST(PlayerActions, NudgesPushTheBallAndTooManyTilt) {
  const TableSpec t = load_table(shipped("arcade"));
  ASSERT_GT(t.nudge.speed, 0);
  Environment env(t, ActionSet::kPlayer, true);
  TimeStep ts = env.reset(8);
  ts = env.step(9);  // a full plunge
  ASSERT_FALSE(env.done());
  const Environment::State s = env.snapshot();
  Game& g = const_cast<Game&>(env.game());
  const Vec2 v0 = g.world().ball_velocity();
  Environment::apply_action(g, ActionSet::kPlayer,
                            kFirstNudge);  // direction 0: the ball goes right
  EXPECT_NEAR(g.world().ball_velocity().x() - v0.x(), t.nudge.speed, 1e-12);
  env.restore(s);
  int tilts = 0;
  while (!env.done()) {
    ts = env.step(kFirstNudge + static_cast<int>(env.total_ticks() % 3));
    tilts += env.game().tilted();
  }
  EXPECT_GT(tilts, 0);
  EXPECT_EQ(ts.observation.state[state_index::kTilted], 1.f);  // tilted
}

TEST(PlayerActions, StateVectorLayoutAndRanges) {
  for (const char* name : testing_support::kShippedTables) {
    const TableSpec t = load_table(shipped(name));
    const auto names = Environment::state_names(t);
    ASSERT_EQ(static_cast<int>(names.size()), Environment::state_size(t)) << name;
    EXPECT_EQ(names[0], "x");
    EXPECT_EQ(names[state_index::kAtLaunch], "at_launch");
    EXPECT_EQ(names.size(), state_index::kFixed + t.rollovers.size() +
                                static_cast<std::size_t>(composite_members(t)) +
                                t.drop_targets.size());
    Environment env(t, ActionSet::kPlayer, true);
    Rng rng(4);
    for (std::uint64_t ball = 0; ball < 30; ++ball) {
      TimeStep ts = env.reset(derive_seed(2, ball));
      while (true) {
        const auto& st = ts.observation.state;
        ASSERT_EQ(st.size(), names.size());
        for (std::size_t i = 0; i < st.size(); ++i) {
          ASSERT_TRUE(std::isfinite(st[i])) << names[i];
          if (i == state_index::kVx || i == state_index::kVy) continue;  // not bounded
          const bool frame = i >= state_index::kLeftU && i <= state_index::kRightV;
          const float lo = i < 2 ? -1.1f : (frame ? -4.f : 0.f);
          const float hi = i < 2 ? 1.1f : (frame ? 4.f : 1.f);
          ASSERT_GE(st[i], lo) << name << " " << names[i];
          ASSERT_LE(st[i], hi) << name << " " << names[i];
        }
        if (!ts.observation.launch && !env.done()) {
          EXPECT_FLOAT_EQ(st[0], static_cast<float>(2 * ts.observation.position.x() / t.width - 1));
          EXPECT_EQ(st[state_index::kInRegion], 1.f);  // decisions are in the control region
        }
        if (env.done()) break;
        ts = env.step(static_cast<int>(rng.below(kFirstNudge)));
      }
    }
  }
}

TEST(PlayerActions, StateVectorFollowsTheRules) {
  // Lanes lit and drop targets down show in the member and drop entries as they change.
  const TableSpec t = load_table(shipped("arcade"));
  Game g(t, 3, 1);
  std::vector<float> st(static_cast<std::size_t>(Environment::state_size(t)));
  const auto names = Environment::state_names(t);
  const std::size_t first_drop =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "drop_up_0") - names.begin());
  ASSERT_LT(first_drop, names.size());
  g.launch();
  Environment::write_state(g, false, st.data());
  for (std::size_t i = first_drop; i < first_drop + t.drop_targets.size(); ++i) {
    EXPECT_EQ(st[i], 1.f) << names[i];
  }
  EXPECT_GT(st[state_index::kBallSave], 0.99f);  // the ball saver has (almost) all its time
  g.world().set_drop_target(0, false);
  Environment::write_state(g, false, st.data());
  EXPECT_EQ(st[first_drop], 0.f);
  // Skill shot: exactly one rollover entry is lit after a launch on arcade.
  float lit = 0;
  for (std::size_t i = state_index::kFixed; i < state_index::kFixed + t.rollovers.size(); ++i) {
    lit += st[i];
  }
  EXPECT_EQ(lit, 1.f);
}

TEST(PlayerActions, TheFrontEndPlaysThePlayersSetAsTheEnvironmentDoes) {
  // AgentController (the window's path: launch_strength, before_step) and the Environment
  // make the same plunges and holds at the same ticks: the same scores, ball for ball.
  const TableSpec t = load_table(shipped("arcade"));
  for (int action : {1, 3, 2}) {
    FixedPlayer headless(action, 2);
    AgentController ctl(std::make_unique<FixedPlayer>(action, 2), t);
    Game g(t, 0, 1);
    for (std::uint64_t ball = 0; ball < 15; ++ball) {
      const std::uint64_t seed = derive_seed(31, ball);
      const EvalResult r = evaluate(headless, t, 1, seed);
      g.new_game(derive_seed(seed, 0));
      g.launch(ctl.launch_strength(g));
      ctl.on_launch(g);
      while (g.ball_in_play()) {
        ctl.before_step(g);
        g.step();
        ctl.after_step(g);
        g.clear_events();
        if (g.waiting_for_launch() && g.ball_scores().empty()) {  // rolled back
          g.launch(ctl.launch_strength(g));
          ctl.on_launch(g);
        }
      }
      EXPECT_EQ(static_cast<double>(g.score()), r.ball_scores[0]) << action << " ball " << ball;
    }
  }
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

TEST(PlayerActions, TapBothIsThePapersFlip) {
  // Flail with the player's "tap both" plays exactly Flail's balls with the paper's flip.
  for (const char* name : testing_support::kShippedTables) {
    const TableSpec t = load_table(testing_support::shipped(name));
    class TapFlail : public Agent {
     public:
      std::string name() const override { return "tap-flail"; }
      ActionSet action_set() const override { return ActionSet::kPlayer; }
      int act(const Observation& o) override { return o.in_region ? 6 : 0; }
    } tap;
    FlailAgent flail;
    const EvalResult a = evaluate(tap, t, 100, 9), b = evaluate(flail, t, 100, 9);
    EXPECT_EQ(a.ball_scores, b.ball_scores) << name;
    EXPECT_EQ(a.steps, b.steps) << name;
  }
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

// A player that cycles through every action of the player's set, plunging softly.
class CyclePlayer : public Agent {
 public:
  explicit CyclePlayer(int period) : period_(period) {}
  std::string name() const override { return "cycle"; }
  ActionSet action_set() const override { return ActionSet::kPlayer; }
  int act(const Observation& o) override {
    if (o.launch) return 3;
    if (period_ == 0) return 0;  // never flips: drains, and the ball saver relaunches
    const auto t = static_cast<int>(o.game->ticks() / 40);
    return (t / period_) % kPlayerActions;
  }

 private:
  int period_;
};

TEST(PlayerActions, AnAgentsBallReplaysExactly) {
  // eval --replay-best: the ball played again alone and recorded replays bit for bit, also a
  // ball the ball saver relaunched, whose clock restarts (it outlasts max_ball_time: the
  // replay's length cap once cut it there).
  TableSpec t = load_table(testing_support::shipped("arcade"));
  t.max_ball_time = 6;
  int longer = 0;
  for (int period : {0, 1, 3, 7}) {
    CyclePlayer p(period);
    const EvalResult r = evaluate(p, t, 8, 41);
    for (std::int64_t i = 0; i < 8; ++i) {
      const Replay rep = record_ball(p, t, 41, i, "cycle");
      EXPECT_EQ(static_cast<double>(rep.score), r.ball_scores[static_cast<std::size_t>(i)]);
      const ReplayResult back = run_replay(rep, t);
      EXPECT_TRUE(back.same) << "period " << period << " ball " << i << ": " << back.score << " in "
                             << back.ticks << ", recorded " << rep.score << " in " << rep.ticks;
      longer += static_cast<double>(rep.ticks) * t.time_step > t.max_ball_time + 1.5;
    }
  }
  EXPECT_GT(longer, 0);  // the case that once failed was played
}

}  // namespace
}  // namespace pinball
