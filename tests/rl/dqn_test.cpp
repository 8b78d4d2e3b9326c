// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// dqn: determinism, exact resume, small files, and that it learns.
#include "pinball/rl/dqn.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_tables.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/train.hpp"
#include "rl_support.hpp"

namespace pinball {
namespace {

using testing_support::learner;
using testing_support::read_bytes;
using testing_support::shipped;

const std::vector<std::string> kSmall = {"hidden=16", "replay=3000",     "learn_start=300",
                                         "batch=16",  "target_every=50", "epsilon_balls=40"};

// A dqn with `sets`, trained `balls` balls from `seed` (in blocks of 10), and its training
// state: as a file loaded back would give them.
LoadedAgent trained(const TableSpec& t, std::uint64_t seed, std::int64_t balls,
                    const std::vector<std::string>& sets = kSmall) {
  LoadedAgent d{learner("dqn", t, sets), TrainState{}};
  start_training(*d.agent, d.train, seed, 10);
  train(*d.agent, t, d.train, balls, TrainHooks{});
  return d;
}

// An agent's state as bytes (save_state).
std::string state_bytes(const LearningAgent& a) {
  BinaryWriter w;
  a.save_state(w);
  return w.bytes();
}

std::string trained_bytes(const TableSpec& t, std::uint64_t seed, std::int64_t balls,
                          const std::vector<std::string>& sets = kSmall) {
  return state_bytes(*trained(t, seed, balls, sets).agent);
}

TEST(Dqn, UsesThePlayersSetAndTheStateVector) {
  const TableSpec t = load_table(shipped("arcade"));
  auto a = learner("dqn", t);
  EXPECT_EQ(a->action_set(), ActionSet::kPlayer);
  EXPECT_TRUE(a->wants_state());
  auto paper = learner("dqn", t, {"actions=0"});
  EXPECT_EQ(paper->action_set(), ActionSet::kPaper);
  const auto& net = static_cast<DqnAgent&>(*a).network();
  EXPECT_EQ(net.inputs(), Environment::state_size(t));
  EXPECT_EQ(net.outputs(), kPlayerActions);
}

TEST(Dqn, SameSeedSameAgentBitForBit) {
  const TableSpec t = load_table(shipped("arcade"));
  const std::string a = trained_bytes(t, 3, 60), b = trained_bytes(t, 3, 60);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, trained_bytes(t, 4, 60));
}

TEST(Dqn, LearnsAndUpdates) {
  const TableSpec t = load_table(shipped("arcade"));
  const LoadedAgent a = trained(t, 1, 60);
  const auto& d = static_cast<const DqnAgent&>(*a.agent);
  EXPECT_GT(d.updates(), 100u);
  EXPECT_EQ(d.replay_size(), std::min<std::size_t>(3000, d.transitions()));
  // n-step returns never lose a transition: one per decision.
  EXPECT_GT(d.transitions(), 1000u);
}

// The step-size schedule: falling to 0 after the first ball freezes the network from then on,
// while the same run without the schedule goes on changing; lr_final = lr is no schedule.
TEST(Dqn, TheStepSizeFallsAsScheduled) {
  const TableSpec t = load_table(shipped("arcade"));
  auto network_after = [&](std::int64_t balls, std::vector<std::string> sets) {
    sets.insert(sets.end(), kSmall.begin(), kSmall.end());
    sets.push_back("learn_start=16");
    const LoadedAgent a = trained(t, 5, balls, sets);
    BinaryWriter w;
    static_cast<const DqnAgent&>(*a.agent).network().save(w);
    return w.bytes();
  };
  const std::vector<std::string> frozen = {"lr_final=0", "lr_balls=1"};
  EXPECT_EQ(network_after(3, frozen), network_after(8, frozen));
  EXPECT_NE(network_after(3, {}), network_after(8, {}));
  EXPECT_EQ(network_after(8, {"lr_final=0.00025", "lr_balls=4"}), network_after(8, {}));
}

TEST(Dqn, ResumeContinuesExactly) {
  const TableSpec t = load_table(shipped("arcade"));
  const std::string path = ::testing::TempDir() + "/dqn_resume.agent";
  {
    const LoadedAgent a = trained(t, 7, 30);
    save_agent(path, *a.agent, t, a.train);
  }
  LoadedAgent l = load_agent(path, t, "dqn");
  train(*l.agent, t, l.train, 60, TrainHooks{});
  EXPECT_EQ(state_bytes(*l.agent), trained_bytes(t, 7, 60));
}

TEST(Dqn, ASmallFileWithoutTheReplayPlaysTheSame) {
  const TableSpec t = load_table(shipped("arcade"));
  const std::string full = ::testing::TempDir() + "/dqn_full.agent";
  const std::string small = ::testing::TempDir() + "/dqn_small.agent";
  LoadedAgent a = trained(t, 2, 40);
  save_agent(full, *a.agent, t, a.train);
  a.agent->compact();  // what `pinball train --small` writes
  save_agent(small, *a.agent, t, a.train);
  EXPECT_LT(read_bytes(small).size() * 5, read_bytes(full).size());
  LoadedAgent f = load_agent(full, t, "dqn"), sm = load_agent(small, t, "dqn");
  EXPECT_EQ(sm.agent->params().get("save_replay"), 0);
  EXPECT_EQ(static_cast<DqnAgent&>(*sm.agent).replay_size(), 0u);
  EXPECT_EQ(evaluate(*sm.agent, t, 20, 5).ball_scores, evaluate(*f.agent, t, 20, 5).ball_scores);
}

TEST(Dqn, DamagedPayloadIsRefused) {
  const TableSpec t = load_table(shipped("arcade"));
  auto a = learner("dqn", t, kSmall);
  std::string bytes = state_bytes(*a);
  bytes.resize(bytes.size() / 2);
  BinaryReader r(bytes, "test");
  EXPECT_THROW(a->load_state(r), UserError);
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

TEST(Dqn, NStepReturnsDiscountAndBootstrapAsWritten) {
  // The semi-MDP n-step target (dqn.hpp): G = sum_i gamma^{K_i} r_i, discount gamma^{K_m};
  // a drain flushes the rest with no bootstrap, a timeout (end_ball after a non-terminal
  // transition) bootstraps from the last state.
  const TableSpec t = load_table(testing_support::shipped("arcade"));
  auto a = testing_support::learner(
      "dqn", t, {"n_step=3", "gamma=0.999", "reward_scale=1", "learn_start=1000000", "replay=100"});
  auto& d = static_cast<DqnAgent&>(*a);
  const auto dim = static_cast<std::size_t>(Environment::state_size(t));
  auto obs = [&](float marker) {
    Observation o;
    o.state.assign(dim, 0.f);
    o.state[0] = marker;
    return o;
  };
  const double g = 0.999;
  a->begin_ball();
  a->learn(obs(0), 1, 1, 10, obs(1), false);
  a->learn(obs(1), 2, 2, 20, obs(2), false);
  EXPECT_EQ(d.replay_size(), 0u);  // fewer than n pending
  a->learn(obs(2), 3, 4, 30, obs(3), false);
  ASSERT_EQ(d.replay_size(), 1u);
  a->learn(obs(3), 0, 8, 40, obs(4), true);  // drained
  a->end_ball();
  ASSERT_EQ(d.replay_size(), 4u);
  const DqnAgent::Entry e0 = d.replay_entry(0), e1 = d.replay_entry(1), e2 = d.replay_entry(2),
                        e3 = d.replay_entry(3);
  EXPECT_EQ(e0.action, 1);
  EXPECT_FLOAT_EQ(e0.reward, static_cast<float>(1 + std::pow(g, 10) * 2 + std::pow(g, 30) * 4));
  EXPECT_FLOAT_EQ(e0.discount, static_cast<float>(std::pow(g, 60)));
  EXPECT_EQ(e0.s0, 0.f);
  EXPECT_EQ(e0.next0, 3.f);  // bootstraps from s_3
  EXPECT_FLOAT_EQ(e1.reward, static_cast<float>(2 + std::pow(g, 20) * 4 + std::pow(g, 50) * 8));
  EXPECT_EQ(e1.discount, 0.f);
  EXPECT_FLOAT_EQ(e2.reward, static_cast<float>(4 + std::pow(g, 30) * 8));
  EXPECT_EQ(e2.discount, 0.f);
  EXPECT_FLOAT_EQ(e3.reward, 8.f);
  EXPECT_EQ(e3.discount, 0.f);
  EXPECT_EQ(e3.s0, 3.f);
  // A ball cut by the time limit: its last transitions bootstrap from the last state.
  a->begin_ball();
  a->learn(obs(5), 4, 1, 5, obs(6), false);
  a->learn(obs(6), 5, 3, 7, obs(7), false);
  a->end_ball();
  ASSERT_EQ(d.replay_size(), 6u);
  EXPECT_FLOAT_EQ(d.replay_entry(4).reward, static_cast<float>(1 + std::pow(g, 5) * 3));
  EXPECT_FLOAT_EQ(d.replay_entry(4).discount, static_cast<float>(std::pow(g, 12)));
  EXPECT_EQ(d.replay_entry(4).next0, 7.f);
  EXPECT_FLOAT_EQ(d.replay_entry(5).discount, static_cast<float>(std::pow(g, 7)));
  EXPECT_EQ(d.transitions(), d.decisions());  // one transition per decision, none lost
}

TEST(Dqn, TheReplayRingWrapsAndResumesExactly) {
  // A ring smaller than the run: it wraps, and a resume from a wrapped file is still exact.
  const TableSpec t = load_table(testing_support::shipped("arcade"));
  const std::vector<std::string> sets = {"hidden=16", "replay=500",      "learn_start=100",
                                         "batch=16",  "target_every=50", "epsilon_balls=40"};
  const std::string path = ::testing::TempDir() + "/dqn_ring.agent";
  {
    const LoadedAgent a = trained(t, 9, 20, sets);
    ASSERT_GT(static_cast<const DqnAgent&>(*a.agent).transitions(), 500u);  // wrapped
    save_agent(path, *a.agent, t, a.train);
  }
  LoadedAgent l = load_agent(path, t, "dqn");
  train(*l.agent, t, l.train, 40, TrainHooks{});
  EXPECT_EQ(state_bytes(*l.agent), trained_bytes(t, 9, 40, sets));
}

}  // namespace
}  // namespace pinball
