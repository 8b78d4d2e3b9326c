// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Runs an Agent in the live game with exactly the environment's decision timing: a decision
// at the first tick the ball is in the control region, then at the first in-region tick at
// least decision_interval later. Actions go through Game::press, as a person's keys do.
// With learning on (a LearningAgent and set_learning), it explores and learns from the same
// semi-MDP transitions as `pinball train`, and saves its file when the front end closes.
#include <functional>
#include <memory>

#include "pinball/game/controller.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_file.hpp"

namespace pinball {

class AgentController : public Controller {
 public:
  AgentController(std::unique_ptr<Agent> agent, const TableSpec& table);
  std::string name() const override;
  double launch_strength(const Game& game) override;
  void on_launch(Game& game) override;
  void before_step(Game& game) override;
  void after_step(Game& game) override;
  void on_exit() override;
  OverlayInfo overlay(const Game& game) const override;
  Agent& agent() { return *agent_; }

  // Learn while playing, saving to `save_path` on exit (and every `save_every` balls).
  // Throws UserError if the agent does not learn.
  void set_learning(const std::string& save_path, TrainState state, std::int64_t save_every = 50);
  bool learning() const { return learning_; }
  std::int64_t balls_learned() const { return balls_learned_; }

 private:
  void save();

  std::unique_ptr<Agent> agent_;
  TableSpec table_;
  DecisionClock clock_;
  ActionSet actions_;
  bool state_;
  bool launch_decisions_;
  bool last_launch_ = false;  // the last decision was a launch decision
  int launches_this_ball_ = 0;
  bool rolled_back_ = false;  // the last step's plunge rolled back (Game's kRearm)
  int last_action_ = -1;
  // Learning state: the transition in progress.
  bool learning_ = false;
  std::string save_path_;
  TrainState train_;
  std::int64_t save_every_ = 50;
  std::int64_t balls_learned_ = 0;
  bool pending_ = false;
  Observation prev_obs_;
  int prev_action_ = 0;
  std::int64_t score_at_decision_ = 0;
  int ticks_in_transition_ = 0;
  bool in_ball_ = false;
};

}  // namespace pinball
