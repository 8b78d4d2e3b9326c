// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/environment.hpp"

#include <gtest/gtest.h>

#include "../test_tables.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/learner.hpp"
#include "pinball/rl/train.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

TEST(Environment, DecisionsOnlyInRegionAtTheIntervalAndRewardsSumToScore) {
  const TableSpec t = load_table(shipped("single"));
  Environment env(t);
  FlailAgent flail;
  int decisions = 0;
  for (int ball = 0; ball < 50; ++ball) {
    TimeStep ts = env.reset(derive_seed(3, static_cast<std::uint64_t>(ball)));
    double total = ts.reward;
    while (!env.done()) {
      ASSERT_TRUE(ts.observation.in_region);
      ASSERT_TRUE(t.control.contains(ts.observation.position));
      ts = env.step(flail.act(ts.observation));
      ++decisions;
      if (!env.done()) {
        ASSERT_GE(ts.ticks, env.ticks_per_decision());
      }
      total += ts.reward;
    }
    EXPECT_TRUE(ts.terminal || ts.truncated);
    EXPECT_EQ(total, static_cast<double>(env.game().score()));
  }
  EXPECT_GT(decisions, 100);
}

TEST(Environment, SameSeedSameEpisode) {
  const TableSpec t = load_table(shipped("composite"));
  FlailAgent flail;
  auto run = [&](std::uint64_t seed) {
    const EvalResult r = evaluate(flail, t, 30, seed);
    return std::make_pair(r.ball_scores, r.steps);
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5).second, run(6).second);
}

TEST(Agents, DoNothingScoresNothingAndFlailScores) {
  for (const char* name : testing_support::kShippedTables) {
    const TableSpec t = load_table(shipped(name));
    DoNothingAgent none;
    FlailAgent flail;
    const EvalResult a = evaluate(none, t, 300, 1);
    const EvalResult b = evaluate(flail, t, 300, 1);
    EXPECT_EQ(a.stats.mean(), 0.0) << name;
    EXPECT_GT(b.stats.mean(), a.stats.mean() + 2 * b.stats.ci95_half_width()) << name;
  }
}

TEST(Agents, FactoryKnowsTheNamesAndRejectsOthers) {
  const TableSpec t = load_table(shipped("single"));
  for (const auto& n : agent_names()) EXPECT_EQ(make_agent(n, t)->name(), n);
  EXPECT_THROW(make_agent("bogus", t), UserError);
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

TEST(AgentController, LiveGameMatchesTheEnvironmentBallForBall) {
  // The front end's path (controller pressing flippers before each step) and the headless
  // environment make the same decisions at the same ticks, so the scores agree exactly.
  const TableSpec t = load_table(testing_support::shipped("composite"));
  AgentController ctl(std::make_unique<FlailAgent>(), t);
  FlailAgent flail;
  Game g(t, 0, 1);
  for (std::uint64_t ball = 0; ball < 40; ++ball) {
    const std::uint64_t seed = derive_seed(77, ball);
    const EvalResult r = evaluate(flail, t, 1, seed);
    g.new_game(derive_seed(seed, 0));  // evaluate() plays its ball i with derive_seed(seed, i)
    g.launch();
    ctl.on_launch(g);
    while (g.ball_in_play()) {
      ctl.before_step(g);
      g.step();
    }
    EXPECT_EQ(static_cast<double>(g.score()), r.ball_scores[0]) << "ball " << ball;
  }
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

TEST(AgentController, LearningLiveMatchesHeadlessTrainingExactly) {
  // --learn in the window and `pinball train` see the same transitions: the same seeds
  // give bit-identical agents.
  const TableSpec t = load_table(testing_support::shipped("single"));
  const std::vector<std::string> sets = {"nvx=5", "nvy=5"};
  auto headless = make_agent("q", t, sets);
  auto* hl = dynamic_cast<LearningAgent*>(headless.get());
  TrainState st;
  start_training(*hl, st, 4, 10);
  train(*hl, t, st, 30, TrainHooks{});

  auto live_agent = make_agent("q", t, sets);
  auto* ll = dynamic_cast<LearningAgent*>(live_agent.get());
  TrainState st2;
  start_training(*ll, st2, 4, 10);
  AgentController ctl(std::move(live_agent), t);
  const std::string path = ::testing::TempDir() + "/live.agent";
  ctl.set_learning(path, st2, 1000);
  Game g(t, 0, 1);
  for (std::uint64_t ball = 0; ball < 30; ++ball) {
    g.new_game(derive_seed(4, ball));
    g.launch();
    ctl.on_launch(g);
    while (g.ball_in_play()) {
      ctl.before_step(g);
      g.step();
      ctl.after_step(g);
    }
    ctl.after_step(g);  // extra calls after the end change nothing
  }
  EXPECT_EQ(ctl.balls_learned(), 30);
  ctl.on_exit();
  LoadedAgent saved = load_agent(path, t, "q");
  EXPECT_EQ(saved.agent->balls_trained(), 30);
  EXPECT_EQ(saved.agent->rng().state(), hl->rng().state());
  BinaryWriter a, b;
  hl->save_state(a);
  saved.agent->save_state(b);
  EXPECT_EQ(a.bytes(), b.bytes());
  EXPECT_THROW(AgentController(make_agent("flail", t), t).set_learning(path, st2), UserError);
}

}  // namespace
}  // namespace pinball
