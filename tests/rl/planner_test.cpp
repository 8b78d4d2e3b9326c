// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// planner: plans from the exact snapshot, plays the best candidate, deterministically.
#include "pinball/rl/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "../test_tables.hpp"
#include "pinball/rl/evaluate.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

TEST(Planner, PlaysTheBestCandidateAndTheSameSeedGivesTheSameBalls) {
  const TableSpec t = load_table(shipped("arcade"));
  auto a = make_agent("planner", t, {"rollouts=2", "horizon=0.5"});
  auto b = make_agent("planner", t, {"rollouts=2", "horizon=0.5"});
  EXPECT_EQ(a->action_set(), ActionSet::kPlayer);
  const EvalResult ra = evaluate(*a, t, 6, 3), rb = evaluate(*b, t, 6, 3);
  EXPECT_EQ(ra.ball_scores, rb.ball_scores);
  EXPECT_EQ(ra.steps, rb.steps);

  // At a decision the played action is a candidate of the highest mean value.
  Environment env(t, ActionSet::kPlayer, false);
  auto& p = static_cast<PlannerAgent&>(*a);
  TimeStep ts = env.reset(9);
  int decisions = 0, launches = 0;
  while (!env.done() && decisions < 200) {
    const int action = p.act(ts.observation);
    const auto& v = p.last_values();
    const auto& c = p.last_candidates();
    ASSERT_EQ(v.size(), c.size());
    const auto best = std::max_element(v.begin(), v.end()) - v.begin();
    EXPECT_EQ(action, c[static_cast<std::size_t>(best)]);
    launches += ts.observation.launch;
    ts = env.step(action);
    ++decisions;
  }
  EXPECT_EQ(launches, 1);
  EXPECT_GT(decisions, 5);
}

TEST(Planner, NeedsTheLiveGame) {
  const TableSpec t = load_table(shipped("arcade"));
  auto a = make_agent("planner", t);
  Observation by_hand;
  EXPECT_THROW(a->act(by_hand), UserError);
}

}  // namespace
}  // namespace pinball
