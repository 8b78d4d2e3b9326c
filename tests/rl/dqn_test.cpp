// dqn: determinism, exact resume, small files, and that it learns.
#include "pinball/rl/dqn.hpp"

#include <gtest/gtest.h>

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

std::string trained_bytes(const TableSpec& t, std::uint64_t seed, std::int64_t balls,
                          const std::vector<std::string>& sets = kSmall) {
  auto a = learner("dqn", t, sets);
  TrainState st;
  start_training(*a, st, seed, 10);
  train(*a, t, st, balls, TrainHooks{});
  BinaryWriter w;
  a->save_state(w);
  return w.bytes();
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
  auto a = learner("dqn", t, kSmall);
  TrainState st;
  start_training(*a, st, 1, 10);
  train(*a, t, st, 60, TrainHooks{});
  const auto& d = static_cast<const DqnAgent&>(*a);
  EXPECT_GT(d.updates(), 100u);
  EXPECT_EQ(d.replay_size(), std::min<std::size_t>(3000, d.transitions()));
  // n-step returns never lose a transition: one per decision.
  EXPECT_GT(d.transitions(), 1000u);
}

TEST(Dqn, ResumeContinuesExactly) {
  const TableSpec t = load_table(shipped("arcade"));
  const std::string path = ::testing::TempDir() + "/dqn_resume.agent";
  {
    auto a = learner("dqn", t, kSmall);
    TrainState st;
    start_training(*a, st, 7, 10);
    train(*a, t, st, 30, TrainHooks{});
    save_agent(path, *a, t, st);
  }
  LoadedAgent l = load_agent(path, t, "dqn");
  train(*l.agent, t, l.train, 60, TrainHooks{});
  BinaryWriter w;
  l.agent->save_state(w);
  EXPECT_EQ(w.bytes(), trained_bytes(t, 7, 60));
}

TEST(Dqn, ASmallFileWithoutTheReplayPlaysTheSame) {
  const TableSpec t = load_table(shipped("arcade"));
  const std::string full = ::testing::TempDir() + "/dqn_full.agent";
  const std::string small = ::testing::TempDir() + "/dqn_small.agent";
  auto a = learner("dqn", t, kSmall);
  TrainState st;
  start_training(*a, st, 2, 10);
  train(*a, t, st, 40, TrainHooks{});
  save_agent(full, *a, t, st);
  a->compact();  // what `pinball train --small` writes
  save_agent(small, *a, t, st);
  EXPECT_LT(read_bytes(small).size() * 5, read_bytes(full).size());
  LoadedAgent f = load_agent(full, t, "dqn"), sm = load_agent(small, t, "dqn");
  EXPECT_EQ(sm.agent->params().get("save_replay"), 0);
  EXPECT_EQ(static_cast<DqnAgent&>(*sm.agent).replay_size(), 0u);
  EXPECT_EQ(evaluate(*sm.agent, t, 20, 5).ball_scores, evaluate(*f.agent, t, 20, 5).ball_scores);
}

TEST(Dqn, DamagedPayloadIsRefused) {
  const TableSpec t = load_table(shipped("arcade"));
  auto a = learner("dqn", t, kSmall);
  BinaryWriter w;
  a->save_state(w);
  std::string bytes = w.bytes();
  bytes.resize(bytes.size() / 2);
  BinaryReader r(bytes, "test");
  EXPECT_THROW(a->load_state(r), UserError);
}

}  // namespace
}  // namespace pinball
