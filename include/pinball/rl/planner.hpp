// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Planner: the "what is possible" reference beside Cheat (docs/agents.md, "planner"). At each
// decision it starts a private model of the game from the exact snapshot of the live one
// (Observation::game, as Cheat does) and tries each candidate action in `rollouts` simulated
// futures of `horizon` seconds, each with its own jitter stream (the live jitter stays unknown
// to it), playing Flail after the first action. A future is worth the points it scores, less
// `drain_penalty` if the ball drains within it; the candidate with the best mean is played
// (ties: the first). Candidates, with the player's actions: release, tap left, tap right, tap
// both; at a launch decision the plunges 0, 3, 6 and 9 of 9. It does not learn. Its cost is
// candidates x rollouts x horizon of simulation per decision.
#include <vector>

#include "pinball/game/game.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball {

class PlannerAgent : public ParamAgent {
 public:
  explicit PlannerAgent(const TableSpec& table);
  std::string name() const override { return "planner"; }
  ActionSet action_set() const override { return ActionSet::kPlayer; }
  void configure() override;
  int act(const Observation& obs) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

  // The mean value of each candidate at the last decision (for the overlay and tests).
  const std::vector<double>& last_values() const { return values_; }
  const std::vector<int>& last_candidates() const { return candidates_; }

 private:
  double rollout(bool launch, int action, std::uint64_t seed);

  Game model_;
  Game::State now_;
  DecisionClock clock_;  // the roll-outs' decision points
  int rollouts_ = 4, horizon_ticks_ = 1500;
  double drain_penalty_ = 5000;
  std::uint64_t seed_ = 1;  // params: seed
  std::vector<int> candidates_;
  std::vector<double> values_;
};

}  // namespace pinball
