// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "../test_tables.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/cheat.hpp"
#include "pinball/rl/discretiser.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/q_learning.hpp"
#include "pinball/rl/switched_q.hpp"
#include "pinball/rl/train.hpp"
#include "rl_support.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

using testing_support::composite;
using testing_support::single;

Observation obs_at(double x, double y, double vx = 0, double vy = 0, std::uint32_t c = 0) {
  Observation o;
  o.position = Vec2(x, y);
  o.velocity = Vec2(vx, vy);
  o.composite = c;
  o.in_region = true;
  return o;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

using testing_support::learner;
using testing_support::read_bytes;

TEST(Discretiser, CellBoundariesAreHalfOpenAndClampAtTheEdges) {
  // [0, 1) in 4 cells: 0.25 belongs to cell 1, just below it to cell 0.
  EXPECT_EQ(Discretiser::cell(0.0, 0, 1, 4), 0);
  EXPECT_EQ(Discretiser::cell(std::nextafter(0.25, 0.0), 0, 1, 4), 0);
  EXPECT_EQ(Discretiser::cell(0.25, 0, 1, 4), 1);
  EXPECT_EQ(Discretiser::cell(0.75, 0, 1, 4), 3);
  EXPECT_EQ(Discretiser::cell(std::nextafter(1.0, 0.0), 0, 1, 4), 3);
  EXPECT_EQ(Discretiser::cell(1.0, 0, 1, 4), 3);    // clamps
  EXPECT_EQ(Discretiser::cell(-5.0, 0, 1, 4), 0);   // clamps
  EXPECT_EQ(Discretiser::cell(1e300, 0, 1, 4), 3);  // clamps
  EXPECT_EQ(Discretiser::cell(NAN, 0, 1, 4), 0);
}

TEST(Discretiser, PaperGridOverTheSingleTablesControlRegion) {
  const Rect& r = single().control;  // [0.05, 0.43] x [0.06, 0.30]
  Discretiser d(r, DiscretiserConfig{});
  EXPECT_EQ(d.size(), 50u * 25u * 50u * 25u);
  const double w = (r.x1 - r.x0) / 50, h = (r.y1 - r.y0) / 25;
  EXPECT_EQ(d.cell_x(r.x0 + 10 * w + 1e-9), 10);
  EXPECT_EQ(d.cell_x(r.x0 + 10 * w - 1e-9), 9);
  EXPECT_EQ(d.cell_y(r.y0 + 3 * h + 1e-9), 3);
  EXPECT_EQ(d.cell_y(r.y1 + 1.0), 24);
  EXPECT_EQ(d.cell_vx(-4.0), 0);
  EXPECT_EQ(d.cell_vx(0.0), 25);  // 0 starts the upper half of [-4, 4) in 50 cells
  EXPECT_EQ(d.cell_vx(-0.16 + 1e-9), 24);
  EXPECT_EQ(d.cell_vy(3.99), 24);
  EXPECT_EQ(d.cell_vy(-10.0), 0);
  // Distinct cells give distinct indices, in range.
  EXPECT_EQ(d.index_of(0, 0, 0, 0), 0u);
  EXPECT_EQ(d.index_of(49, 24, 49, 24), d.size() - 1);
  EXPECT_EQ(d.index_of(0, 0, 0, 1), 1u);
  EXPECT_EQ(d.index_of(0, 0, 1, 0), 25u);
}

TEST(QLearning, SemiMdpUpdateMatchesAHandComputedExample) {
  auto a = learner("q", single(),
                   {"alpha_count=0", "alpha=0.5", "alpha_final=0.5", "gamma=0.9", "nx=2", "ny=2",
                    "nvx=1", "nvy=1"});
  auto* q = dynamic_cast<QAgent*>(a.get());
  const Observation s = obs_at(0.1, 0.1), s2 = obs_at(0.4, 0.25);
  const std::size_t is = q->state(s), is2 = q->state(s2);
  ASSERT_NE(is, is2);
  q->table().q(is2, kNoop) = 4.0;
  q->table().q(is2, kFlip) = 10.0;
  // R = 6 over k = 3 ticks: target 6 + 0.9^3 * max(4, 10) = 13.29; Q = 0 + 0.5 * 13.29.
  q->learn(s, kFlip, 6.0, 3, s2, false);
  EXPECT_NEAR(q->table().q(is, kFlip), 0.5 * (6 + 0.729 * 10), 1e-12);
  // Again: Q = 6.645 + 0.5 * (13.29 - 6.645).
  q->learn(s, kFlip, 6.0, 3, s2, false);
  EXPECT_NEAR(q->table().q(is, kFlip), 6.645 + 0.5 * (13.29 - 6.645), 1e-12);
  // Terminal: the target is R alone, whatever Q(s') holds.
  q->learn(s, kNoop, 2.0, 500, s2, true);
  EXPECT_NEAR(q->table().q(is, kNoop), 1.0, 1e-12);
  EXPECT_EQ(q->table().q(is2, kFlip), 10.0);  // untouched
}

TEST(QLearning, SampleAverageStepSizeAveragesTargets) {
  auto a =
      learner("q", single(), {"alpha_count=1", "alpha_final=0", "nx=2", "ny=2", "nvx=1", "nvy=1"});
  auto* q = dynamic_cast<QAgent*>(a.get());
  const Observation s = obs_at(0.1, 0.1);
  for (double r : {3.0, 6.0, 0.0, 7.0}) q->learn(s, kFlip, r, 1, s, true);
  EXPECT_NEAR(q->table().q(q->state(s), kFlip), 4.0, 1e-12);
}

TEST(QLearning, EpsilonGreedyExploresAtTheScheduledRate) {
  auto a = learner("q", single(), {"epsilon=0.2", "epsilon_final=0.2"});
  auto* q = dynamic_cast<QAgent*>(a.get());
  q->seed(5);
  const Observation s = obs_at(0.2, 0.15, 0.1, -1.0);
  q->table().q(q->state(s), kFlip) = 1.0;  // greedy: flip
  const int n = 100000;
  int noop = 0;
  for (int i = 0; i < n; ++i) noop += q->explore(s) == kNoop;
  // A random action is noop half the time: expected share epsilon / 2 = 0.1.
  EXPECT_NEAR(static_cast<double>(noop) / n, 0.1, 0.005);
  EXPECT_EQ(q->act(s), kFlip);  // greedy evaluation never explores
}

TEST(QLearning, EpsilonScheduleIsLinearOverBalls) {
  auto a = learner("q", single(), {"epsilon=0.5", "epsilon_final=0.1", "epsilon_balls=100"});
  auto* q = dynamic_cast<TabularAgent*>(a.get());
  EXPECT_DOUBLE_EQ(q->epsilon(), 0.5);
  for (int i = 0; i < 50; ++i) a->end_ball();
  EXPECT_NEAR(q->epsilon(), 0.3, 1e-12);
  for (int i = 0; i < 100; ++i) a->end_ball();
  EXPECT_NEAR(q->epsilon(), 0.1, 1e-12);
}

TEST(Params, SetRejectsUnknownKeysAndOutOfRangeValues) {
  EXPECT_THROW(make_agent("q", single(), {"alpah=0.1"}), UserError);
  EXPECT_THROW(make_agent("q", single(), {"alpha=2"}), UserError);
  EXPECT_THROW(make_agent("q", single(), {"alpha"}), UserError);
  EXPECT_THROW(make_agent("q", single(), {"alpha=x"}), UserError);
  EXPECT_THROW(make_agent("q", single(), {"nx=2.5"}), UserError);
  EXPECT_THROW(make_agent("flail", single(), {"alpha=0.1"}), UserError);
  try {
    make_agent("q", single(), {"alpah=0.1"});
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'alpah'"), std::string::npos);
  }
}

// Trains `name` for `balls` balls with seed 3 and returns the agent and its state.
std::pair<std::unique_ptr<LearningAgent>, TrainState> trained(
    const std::string& name, const TableSpec& t, std::int64_t balls,
    const std::vector<std::string>& sets = {}) {
  auto a = learner(name, t, sets);
  TrainState st;
  start_training(*a, st, 3, 50);
  train(*a, t, st, balls, TrainHooks{});
  return {std::move(a), st};
}

TEST(AgentFile, RoundTripIsBitExactForEveryLearner) {
  for (const char* name : {"q", "directed-q", "switched-q", "tile-q"}) {
    const TableSpec& t = std::string(name) == "switched-q" ? composite() : single();
    auto [a, st] = trained(name, t, 60, {"nvx=5", "nvy=5"});
    const std::string p1 = temp_path(std::string(name) + "_1.agent");
    const std::string p2 = temp_path(std::string(name) + "_2.agent");
    save_agent(p1, *a, t, st);
    LoadedAgent back = load_agent(p1, t, name);
    EXPECT_EQ(back.agent->name(), name);
    EXPECT_EQ(back.agent->balls_trained(), 60);
    EXPECT_EQ(back.train.balls_done, 60);
    EXPECT_EQ(back.train.curve, st.curve);
    EXPECT_EQ(back.agent->rng().state(), a->rng().state());
    save_agent(p2, *back.agent, t, back.train);
    EXPECT_EQ(read_bytes(p1), read_bytes(p2)) << name;
    // Same greedy play.
    EXPECT_EQ(evaluate(*a, t, 20, 9).ball_scores, evaluate(*back.agent, t, 20, 9).ball_scores);
  }
}

TEST(AgentFile, DamagedWrongKindAndWrongTableAreClearErrors) {
  auto [a, st] = trained("q", single(), 20, {"nvx=3", "nvy=3"});
  const std::string good = temp_path("good.agent");
  save_agent(good, *a, single(), st);
  const std::string bytes = read_bytes(good);
  auto expect_error = [&](const std::string& path, const TableSpec& t, const std::string& kind,
                          const std::string& words) {
    try {
      load_agent(path, t, kind);
      ADD_FAILURE() << "no error for " << path << " (" << words << ")";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  const std::string bad = temp_path("bad.agent");
  write_file(bad, bytes.substr(0, bytes.size() / 2));
  expect_error(bad, single(), "", "checksum");
  write_file(bad, bytes.substr(0, 10));
  expect_error(bad, single(), "", "not a pinball agent file");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  write_file(bad, flipped);
  expect_error(bad, single(), "", "corrupted");
  write_file(bad, "");
  expect_error(bad, single(), "", "not a pinball agent file");
  write_file(bad, std::string(4096, '\0'));
  expect_error(bad, single(), "", "not a pinball agent file");
  expect_error(good, single(), "switched-q", "holds a 'q' agent, not 'switched-q'");
  expect_error(good, composite(), "", "was trained on table 'single'");
  expect_error(temp_path("missing.agent"), single(), "", "no such file");
  expect_error(::testing::TempDir(), single(), "", "not a regular file");
}

TEST(AgentFile, SaveReplacesAtomicallyAndLeavesNoTemporaryFile) {
  auto [a, st] = trained("q", single(), 10, {"nvx=3", "nvy=3"});
  const std::string p = temp_path("atomic.agent");
  save_agent(p, *a, single(), st);
  save_agent(p, *a, single(), st);
  std::ifstream tmp(p + ".tmp." + std::to_string(::getpid()));
  EXPECT_FALSE(tmp.good());
  EXPECT_THROW(save_agent("/nonexistent-dir/x.agent", *a, single(), st), UserError);
}

TEST(Training, ResumeEqualsAnUninterruptedRun) {
  for (const char* name : {"q", "switched-q"}) {
    const TableSpec& t = std::string(name) == "switched-q" ? composite() : single();
    const std::vector<std::string> sets = {"nvx=5", "nvy=5"};
    auto [whole, whole_st] = trained(name, t, 120, sets);
    // Interrupted after 70 balls: saved, loaded, continued.
    auto part = learner(name, t, sets);
    TrainState st;
    start_training(*part, st, 3, 50);
    train(*part, t, st, 70, TrainHooks{});
    const std::string p = temp_path(std::string("resume_") + name + ".agent");
    save_agent(p, *part, t, st);
    LoadedAgent back = load_agent(p, t, name);
    train(*back.agent, t, back.train, 120, TrainHooks{});
    EXPECT_EQ(back.train.curve, whole_st.curve) << name;
    EXPECT_EQ(back.train.block_sum, whole_st.block_sum);
    const std::string a1 = temp_path("w.agent"), a2 = temp_path("r.agent");
    save_agent(a1, *whole, t, whole_st);
    save_agent(a2, *back.agent, t, back.train);
    EXPECT_EQ(read_bytes(a1), read_bytes(a2)) << name;
  }
}

TEST(Training, StopFlagCheckpointsAndReturnsEarly) {
  auto a = learner("q", single(), {"nvx=3", "nvy=3"});
  TrainState st;
  start_training(*a, st, 1, 10);
  std::atomic<bool> stop{false};
  int checkpoints = 0;
  TrainHooks hooks;
  hooks.stop = &stop;
  hooks.on_ball = [&](const TrainState& s, double) {
    if (s.balls_done == 25) stop = true;
  };
  hooks.on_checkpoint = [&](const TrainState&) { ++checkpoints; };
  EXPECT_FALSE(train(*a, single(), st, 1000, hooks));
  EXPECT_EQ(st.balls_done, 25);
  EXPECT_EQ(checkpoints, 1);
}

TEST(Agents, DoNothingBelowFlailBelowCheatOnTheSingleTable) {
  auto none = make_agent("do-nothing", single());
  auto flail = make_agent("flail", single());
  auto cheat = make_agent("cheat", single());
  const EvalResult n = evaluate(*none, single(), 400, 11);
  const EvalResult f = evaluate(*flail, single(), 400, 11);
  const EvalResult c = evaluate(*cheat, single(), 400, 11);
  EXPECT_LT(n.stats.mean() + n.stats.ci95_half_width(), f.stats.mean() - f.stats.ci95_half_width());
  EXPECT_LT(f.stats.mean() + f.stats.ci95_half_width(), c.stats.mean() - c.stats.ci95_half_width());
  // docs/agents.md: "single table 19.4 against 6.3" (400 balls, seed 11), to the last bit.
  EXPECT_DOUBLE_EQ(n.stats.mean(), 0.0);
  EXPECT_DOUBLE_EQ(f.stats.mean(), 6.2849999999999966);
  EXPECT_DOUBLE_EQ(c.stats.mean(), 19.409999999999989);
}

TEST(Agents, CheatBeatsFlailOnTheCompositeTable) {
  auto flail = make_agent("flail", composite());
  auto cheat = make_agent("cheat", composite());
  const EvalResult f = evaluate(*flail, composite(), 400, 11);
  const EvalResult c = evaluate(*cheat, composite(), 400, 11);
  EXPECT_GT(c.stats.mean(), f.stats.mean());
  // docs/agents.md: "composite 64.8 against 28.7" (400 balls, seed 11), to the last bit.
  EXPECT_DOUBLE_EQ(f.stats.mean(), 28.71999999999997);
  EXPECT_DOUBLE_EQ(c.stats.mean(), 64.830000000000055);
}

TEST(Agents, CheatAimsAtUnstruckTargetsOnlyWhenItUsesTheCompositeState) {
  // Over a grid of ball states in the control region: with composite_state = 1 some shot at
  // a struck target is declined (the action depends on which targets are struck); with 0
  // the action never depends on it, and equals the first agent's when nothing is struck.
  auto aware = make_agent("cheat", composite());
  auto blind = make_agent("cheat", composite(), {"composite_state=0"});
  int depends = 0, decisions = 0;
  for (double x = 0.08; x < 0.42; x += 0.04) {
    for (double y = 0.08; y < 0.28; y += 0.05) {
      for (double vx : {-1.5, 0.0, 1.5}) {
        for (double vy : {-2.0, -0.5}) {
          const int fresh = aware->act(obs_at(x, y, vx, vy, 0));
          ASSERT_EQ(blind->act(obs_at(x, y, vx, vy, 0)), fresh);
          for (std::uint32_t c = 1; c < 7; ++c) {
            ++decisions;
            ASSERT_EQ(blind->act(obs_at(x, y, vx, vy, c)), fresh) << x << " " << y << " " << c;
            depends += aware->act(obs_at(x, y, vx, vy, c)) != fresh;
          }
        }
      }
    }
  }
  // docs/agents.md: "Over a grid of 1,620 ball states and struck-target combinations the aware
  // Cheat acts differently from the blind one in 20".
  EXPECT_EQ(decisions, 1620);
  EXPECT_EQ(depends, 20);
}

TEST(SwitchedQ, SwitchMovesTowardTheMapThatEarnsTheBonus) {
  // A small composite case driven through the learner's own interface: in composite state
  // 0, segments led by map 1 end with the bonus (100), those led by any other map with
  // nothing. The switch must come to prefer map 1.
  auto a = learner("switched-q", composite(), {"nx=2", "ny=2", "nvx=1", "nvy=1", "switch_lr=0.05"});
  auto* sq = dynamic_cast<SwitchedQAgent*>(a.get());
  sq->seed(8);
  const Observation s = obs_at(0.2, 0.15, 0, -1, 0);
  const double before = sq->switch_probabilities(0)[1];
  for (int ball = 0; ball < 400; ++ball) {
    sq->begin_ball();
    const int action = sq->explore(s);
    const double reward = sq->current_map() == 1 ? 100.0 : 0.0;
    sq->learn(s, action, reward, 40, s, true);
    sq->end_ball();
  }
  const std::vector<double> p = sq->switch_probabilities(0);
  EXPECT_NEAR(before, 1.0 / 3.0, 1e-12);
  EXPECT_GT(p[1], 0.9);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-12);
  // Other composite states are untouched.
  EXPECT_NEAR(sq->switch_probabilities(5)[1], 1.0 / 3.0, 1e-12);
  // Greedy play follows the preferred map.
  for (int m = 0; m < sq->maps(); ++m) {
    sq->map(m).q(sq->state(s), kNoop) = m == 1 ? 5 : 0;
    sq->map(m).q(sq->state(s), kFlip) = m == 1 ? 0 : 5;
  }
  EXPECT_EQ(sq->act(s), kNoop);
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

TEST(QLearning, TrainingBeatsItsUntrainedSelfOnTheSingleTable) {
  // Untrained, greedy Q breaks its all-zero ties towards flipping: it plays like Flail.
  // 10,000 balls on a 40 x 20 position grid (vy split by sign) must beat that clearly.
  const TableSpec t = load_table(testing_support::shipped("single"));
  const std::vector<std::string> sets = {"nx=40", "ny=20", "nvx=1", "nvy=2", "epsilon_balls=10000"};
  auto untrained = make_agent("q", t, sets);
  auto a = make_agent("q", t, sets);
  auto* q = dynamic_cast<LearningAgent*>(a.get());
  TrainState st;
  start_training(*q, st, 2, 1000);
  train(*q, t, st, 10000, TrainHooks{});
  const EvalResult before = evaluate(*untrained, t, 2000, 5);
  const EvalResult after = evaluate(*q, t, 2000, 5);
  // Seeded training and evaluation: both means exactly.
  EXPECT_DOUBLE_EQ(before.stats.mean(), 6.5729999999999986);
  EXPECT_DOUBLE_EQ(after.stats.mean(), 10.055999999999996);
  EXPECT_GT(after.stats.mean() - after.stats.ci95_half_width(),
            before.stats.mean() + before.stats.ci95_half_width());
}

// One composite-state rule (kMaxCompositeMembers, table.hpp): the tabular agents count every
// member of every group (arcade's are 3 drop targets and 3 rollovers, no obstacles) and give
// each of the 2^6 composite states its own cells. They used to count obstacles only and fold
// the state with `%`: on arcade every composite state was one.
TEST(CompositeState, TabularAgentsGiveEveryCompositeStateItsOwnCells) {
  const TableSpec arcade = load_table(shipped("arcade"));
  ASSERT_EQ(composite_members(arcade), 6);
  auto agent = make_agent("q", arcade, {"composite_state=1", "nx=2", "ny=2", "nvx=2", "nvy=2"});
  const auto* q = dynamic_cast<const TabularAgent*>(agent.get());
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->states(), 16u * 64u);
  Observation o;
  o.position = Vec2((arcade.control.x0 + arcade.control.x1) / 2, arcade.control.y0 + 0.01);
  o.in_region = true;
  std::vector<std::size_t> seen;
  for (std::uint32_t c = 0; c < 64; ++c) {
    o.composite = c;
    seen.push_back(q->state(o));
    EXPECT_LT(seen.back(), q->states());
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "two composite states alias";
  // A state the table cannot have is refused in every build (it used to be folded with `%`).
  o.composite = 64;
  EXPECT_THROW(q->state(o), std::logic_error);
}

}  // namespace
}  // namespace pinball
