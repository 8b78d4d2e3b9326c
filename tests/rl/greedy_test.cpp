// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Greedy evaluation during training (train.hpp): it changes nothing in training and plays
// the held-out balls with the greedy policy.
#include <gtest/gtest.h>

#include <fstream>

#include "../test_tables.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/train.hpp"
#include "rl_support.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

using testing_support::composite;
using testing_support::single;

using testing_support::learner;

using testing_support::read_bytes;

struct GreedyRun {
  std::string agent_bytes;
  std::vector<double> curve;
  std::vector<std::pair<std::int64_t, double>> points;
};

GreedyRun run_with(const std::string& name, const TableSpec& t, std::int64_t every) {
  const std::vector<std::string> sets =
      name == "dqn"
          ? std::vector<std::string>{"hidden=16", "replay=3000", "learn_start=100", "batch=16"}
          : std::vector<std::string>{"nvx=5", "nvy=5"};
  auto a = learner(name, t, sets);
  TrainState st;
  start_training(*a, st, 7, 10);
  TrainHooks hooks;
  GreedyRun out;
  hooks.greedy.every = every;
  hooks.greedy.balls = 15;
  hooks.on_greedy = [&](const TrainState& s, const EvalResult& r) {
    out.points.emplace_back(s.balls_done, r.stats.mean());
  };
  train(*a, t, st, 45, hooks);
  const std::string p = ::testing::TempDir() + "/greedy_" + name + ".agent";
  save_agent(p, *a, t, st);
  out.agent_bytes = read_bytes(p);
  out.curve = st.curve;
  return out;
}

TEST(GreedyCurve, LeavesTrainingBitIdenticalForEveryLearner) {
  for (const std::string& name : learning_agent_names()) {
    const TableSpec& t = name == "switched-q" || name == "cq-l" ? composite() : single();
    const GreedyRun off = run_with(name, t, 0), on = run_with(name, t, 20);
    EXPECT_TRUE(off.points.empty());
    EXPECT_EQ(on.curve, off.curve) << name;
    EXPECT_EQ(on.agent_bytes, off.agent_bytes) << name;
    // Before the first ball and every 20 balls (45 is not a point).
    ASSERT_EQ(on.points.size(), 3u) << name;
    EXPECT_EQ(on.points[0].first, 0);
    EXPECT_EQ(on.points[1].first, 20);
    EXPECT_EQ(on.points[2].first, 40);
    EXPECT_EQ(run_with(name, t, 20).points, on.points) << name;  // deterministic
  }
}

TEST(GreedyCurve, PlaysTheHeldOutBallsWithTheGreedyPolicy) {
  // An untrained q breaks every tie toward "flip": it plays as Flail. So the first point is
  // Flail's score on the held-out balls, ball for ball.
  auto a = learner("q", single(), {"nvx=5", "nvy=5"});
  TrainState st;
  start_training(*a, st, 1, 10);
  TrainHooks hooks;
  hooks.greedy = {5, 40};
  std::vector<EvalResult> points;
  hooks.on_greedy = [&](const TrainState&, const EvalResult& r) { points.push_back(r); };
  train(*a, single(), st, 5, hooks);
  ASSERT_EQ(points.size(), 2u);
  FlailAgent flail;
  const EvalResult f = evaluate(flail, single(), 40, kHeldOutSeed);
  EXPECT_EQ(points[0].ball_scores, f.ball_scores);
  EXPECT_GT(f.stats.mean(), 0);
  // Not the training balls: ball i of seed 1 is another ball than held-out ball i.
  EXPECT_NE(evaluate(flail, single(), 40, 1).ball_scores, f.ball_scores);
  // A point already recorded (greedy_last) is not made again when training resumes there.
  hooks.greedy_last = 5;  // st.balls_done is 5, a point
  points.clear();
  train(*a, single(), st, 5, hooks);
  EXPECT_TRUE(points.empty());
}

}  // namespace
}  // namespace pinball
