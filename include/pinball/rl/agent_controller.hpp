#pragma once
// Runs an Agent in the live game with exactly the environment's decision timing: a decision
// at the first tick the ball is in the control region, then at the first in-region tick at
// least decision_interval later. Actions go through Game::press, as a person's keys do.
#include <memory>

#include "pinball/game/controller.hpp"
#include "pinball/rl/agent.hpp"

namespace pinball {

class AgentController : public Controller {
 public:
  AgentController(std::unique_ptr<Agent> agent, const TableSpec& table);
  std::string name() const override { return agent_->name(); }
  void on_launch(Game& game) override;
  void before_step(Game& game) override;
  OverlayInfo overlay(const Game& game) const override;
  Agent& agent() { return *agent_; }
  int last_action() const { return last_action_; }

 private:
  std::unique_ptr<Agent> agent_;
  int ticks_per_decision_;
  int ticks_since_ = 0;
  bool decided_once_ = false;
  int last_action_ = -1;
};

}  // namespace pinball
