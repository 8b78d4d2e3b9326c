// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Singh's CQ-L (cq-l) on toy problems.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../test_tables.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/switched_q.hpp"
#include "pinball/rl/train.hpp"
#include "rl_support.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

using testing_support::composite;
using testing_support::single;

Observation composite_obs(double x, double y, std::uint32_t c) {
  Observation o;
  o.position = Vec2(x, y);
  o.velocity = Vec2(0, -1);
  o.composite = c;
  o.in_region = true;
  return o;
}

using testing_support::learner;

std::unique_ptr<CompositionalQAgent> cql(const std::vector<std::string>& sets) {
  auto a = learner("cq-l", composite(), sets);
  return std::unique_ptr<CompositionalQAgent>(dynamic_cast<CompositionalQAgent*>(a.release()));
}

using testing_support::read_bytes;

// Elemental modules as Singh trains them first: module 0 knows the task "flip here" (flip
// is worth 6, waiting 0), module 1 the task "wait here". The composite task is "flip" in
// composite state 0 and "wait" in state 1: the gate must give state 0 to module 0 and state 1
// to module 1, because those are the modules whose values predict the composite task's.
void pretrain(CompositionalQAgent& a, const Observation& s) {
  const std::size_t si = a.state(s);
  a.module(0).q(si, kFlip) = 6;
  a.module(0).q(si, kNoop) = 0;
  a.module(1).q(si, kFlip) = 0;
  a.module(1).q(si, kNoop) = 6;
}

double composite_reward(std::uint32_t c, int action) {
  return (c == 0) == (action == kFlip) ? 6.0 : 0.0;
}

TEST(CqL, ResponsibilitiesAreTheGaussianPosteriorOfTheModules) {
  auto a =
      cql({"nx=2", "ny=2", "nvx=1", "nvy=1", "modules=2", "sigma=10", "bias=0", "init_spread=0"});
  const Observation s = composite_obs(0.2, 0.15, 0);
  a->module(1).q(a->state(s), kFlip) = 10;
  // Equal priors: h_1 = 1 / (1 + exp(-(10^2 - 0^2) / (2 * 10^2))) = 1 / (1 + exp(-0.5)).
  const std::vector<double> h = a->responsibilities(s, kFlip, 10.0);
  EXPECT_NEAR(h[1], 1.0 / (1.0 + std::exp(-0.5)), 1e-12);
  EXPECT_NEAR(h[0] + h[1], 1.0, 1e-12);
  EXPECT_NEAR(a->gate_probabilities(0)[0], 0.5, 1e-12);
}

TEST(CqL, GateComesToPreferTheModuleThatPredictsTheCompositeValues) {
  auto a = cql({"nx=2", "ny=2", "nvx=1", "nvy=1", "modules=2", "gate_lr=0.1", "sigma=2", "bias=0",
                "init_spread=0"});
  a->seed(4);
  const Observation s0 = composite_obs(0.2, 0.15, 0), s1 = composite_obs(0.2, 0.15, 1);
  pretrain(*a, s0);
  ASSERT_EQ(a->state(s0), a->state(s1));  // the modules see the ball, not the composite state
  for (int ball = 0; ball < 300; ++ball) {
    const Observation& s = ball % 2 ? s1 : s0;
    a->begin_ball();
    const int action = a->explore(s);
    a->learn(s, action, composite_reward(s.composite, action), 40, s, true);
    a->end_ball();
  }
  EXPECT_GT(a->gate_probabilities(0)[0], 0.9);
  EXPECT_GT(a->gate_probabilities(1)[1], 0.9);
  // Greedy play follows the preferred module in each composite state.
  EXPECT_EQ(a->act(s0), kFlip);
  EXPECT_EQ(a->act(s1), kNoop);
  // The modules that predicted well kept their values (their errors were small).
  EXPECT_NEAR(a->module(0).q(a->state(s0), kFlip), 6.0, 0.5);
  EXPECT_NEAR(a->module(1).q(a->state(s1), kNoop), 6.0, 0.5);
}

TEST(CqL, TheBiasModuleAbsorbsAnOffsetCommonToBothActions) {
  // Frozen elemental modules (alpha 0) and a composite task worth 20 more than module 0's
  // elemental task whatever the action: only K(s, c) can learn the 20. Once it has, module 0
  // predicts the composite values exactly and module 1 is 6 off, so the gate picks module 0.
  auto a = cql({"nx=2", "ny=2", "nvx=1", "nvy=1", "modules=2", "alpha_count=0", "alpha=0",
                "alpha_final=0", "bias_lr=0.05", "sigma=3", "init_spread=0"});
  a->seed(6);
  const Observation s0 = composite_obs(0.2, 0.15, 0);
  pretrain(*a, s0);
  for (int ball = 0; ball < 600; ++ball) {
    a->begin_ball();
    const int action = a->explore(s0);
    a->learn(s0, action, composite_reward(0, action) + 20, 40, s0, true);
    a->end_ball();
  }
  EXPECT_NEAR(a->bias(s0), 20.0, 1.0);
  EXPECT_NEAR(a->bias(composite_obs(0.2, 0.15, 3)), 0.0, 1e-12);  // another composite state
  EXPECT_GT(a->gate_probabilities(0)[0], 0.9);
  EXPECT_NEAR(a->composite_q(0, s0, kFlip), 26.0, 1.0);
  EXPECT_EQ(a->act(s0), kFlip);
}

TEST(CqL, ModulesSpecialiseWithoutPretrainingOnlyWhenTheirSymmetryIsBroken) {
  // Learned from scratch, in one ball cell: in composite state 0 flipping is worth 10 and
  // waiting 6, in state 1 flipping 0 and waiting 4. The modules start apart by their fixed
  // initial offsets; the competition gives one composite state to each module, and greedy
  // play is right in both. (Had the two states shared a value, say 6 and 0 in one and 0 and 6
  // in the other, a mixture could as well split by value, one module for the 6s and one for
  // the 0s, which no gate over the composite state can use: the modules specialise on what
  // predicts, not on what the designer meant.) With init_spread = 0 the modules start equal
  // and stay equal (every responsibility is the prior), so the gate never moves.
  for (const char* spread : {"init_spread=1", "init_spread=0"}) {
    auto a = cql({"nx=2", "ny=2", "nvx=1", "nvy=1", "modules=2", "gate_lr=0.1", "sigma=2", "bias=0",
                  spread});
    a->seed(9);
    const Observation s0 = composite_obs(0.2, 0.15, 0), s1 = composite_obs(0.2, 0.15, 1);
    for (int ball = 0; ball < 2000; ++ball) {
      const Observation& s = ball % 2 ? s1 : s0;
      a->begin_ball();
      const int action = a->explore(s);
      const double reward =
          s.composite == 0 ? (action == kFlip ? 10 : 6) : (action == kFlip ? 0 : 4);
      a->learn(s, action, reward, 40, s, true);
      a->end_ball();
    }
    const std::vector<double> g0 = a->gate_probabilities(0), g1 = a->gate_probabilities(1);
    if (std::string(spread) == "init_spread=0") {
      EXPECT_NEAR(g0[0], 0.5, 1e-12);
      EXPECT_NEAR(g1[0], 0.5, 1e-12);
      EXPECT_EQ(a->module(0).q(a->state(s0), kFlip), a->module(1).q(a->state(s0), kFlip));
      continue;
    }
    const int m0 = g0[0] > g0[1] ? 0 : 1, m1 = g1[0] > g1[1] ? 0 : 1;
    EXPECT_NE(m0, m1) << "one module for both composite states";
    EXPECT_GT(g0[static_cast<std::size_t>(m0)], 0.9);
    EXPECT_GT(g1[static_cast<std::size_t>(m1)], 0.9);
    EXPECT_EQ(a->act(s0), kFlip);
    EXPECT_EQ(a->act(s1), kNoop);
  }
}

TEST(CqL, RoundTripIsBitExactAndPlaysTheSame) {
  for (const TableSpec* t : {&composite(), &single()}) {
    auto a = learner("cq-l", *t, {"nvx=5", "nvy=5"});
    TrainState st;
    start_training(*a, st, 3, 20);
    train(*a, *t, st, 60, TrainHooks{});
    const std::string p1 = ::testing::TempDir() + "/cql_1.agent";
    const std::string p2 = ::testing::TempDir() + "/cql_2.agent";
    save_agent(p1, *a, *t, st);
    LoadedAgent back = load_agent(p1, *t, "cq-l");
    EXPECT_EQ(back.agent->name(), "cq-l");
    EXPECT_EQ(back.agent->rng().state(), a->rng().state());
    save_agent(p2, *back.agent, *t, back.train);
    EXPECT_EQ(read_bytes(p1), read_bytes(p2));
    EXPECT_EQ(evaluate(*a, *t, 20, 9).ball_scores, evaluate(*back.agent, *t, 20, 9).ball_scores);
    // It learned something: the file holds more than the empty tables of a fresh agent.
    auto fresh = learner("cq-l", *t, {"nvx=5", "nvy=5"});
    TrainState fs;
    start_training(*fresh, fs, 3, 20);
    save_agent(p2, *fresh, *t, fs);
    EXPECT_GT(read_bytes(p1).size(), read_bytes(p2).size() + 1000);
  }
}

TEST(CqL, ResumedTrainingEqualsTheUninterruptedRun) {
  const std::vector<std::string> sets = {"nvx=5", "nvy=5"};
  auto whole = learner("cq-l", composite(), sets);
  TrainState ws;
  start_training(*whole, ws, 5, 25);
  train(*whole, composite(), ws, 100, TrainHooks{});
  auto part = learner("cq-l", composite(), sets);
  TrainState ps;
  start_training(*part, ps, 5, 25);
  train(*part, composite(), ps, 45, TrainHooks{});
  const std::string p = ::testing::TempDir() + "/cql_part.agent";
  save_agent(p, *part, composite(), ps);
  LoadedAgent back = load_agent(p, composite(), "cq-l");
  train(*back.agent, composite(), back.train, 100, TrainHooks{});
  const std::string a1 = ::testing::TempDir() + "/cql_w.agent";
  const std::string a2 = ::testing::TempDir() + "/cql_r.agent";
  save_agent(a1, *whole, composite(), ws);
  save_agent(a2, *back.agent, composite(), back.train);
  EXPECT_EQ(read_bytes(a1), read_bytes(a2));
  EXPECT_EQ(back.train.curve, ws.curve);
}

}  // namespace
}  // namespace pinball
