#include "pinball/rl/environment.hpp"

#include <gtest/gtest.h>

#include "../test_tables.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/evaluate.hpp"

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
