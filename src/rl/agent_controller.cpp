#include "pinball/rl/agent_controller.hpp"

#include <cmath>

namespace pinball {

AgentController::AgentController(std::unique_ptr<Agent> agent, const TableSpec& table)
    : agent_(std::move(agent)),
      ticks_per_decision_(
          std::max(1, static_cast<int>(std::lround(table.decision_interval / table.time_step)))) {}

void AgentController::on_launch(Game&) {
  ticks_since_ = 0;
  decided_once_ = false;
  last_action_ = -1;
}

void AgentController::before_step(Game& game) {
  if (!game.ball_in_play()) return;
  const World& w = game.world();
  const bool in_region = game.table().control.contains(w.ball_position());
  if (in_region && (!decided_once_ || ticks_since_ >= ticks_per_decision_)) {
    Observation o;
    o.position = w.ball_position();
    o.velocity = w.ball_velocity();
    o.composite = game.composite_state();
    o.in_region = true;
    last_action_ = agent_->act(o);
    Environment::apply_action(game, last_action_);
    decided_once_ = true;
    ticks_since_ = 0;
  }
  ++ticks_since_;
}

OverlayInfo AgentController::overlay(const Game& game) const {
  OverlayInfo info;
  info.region = game.table().control;
  info.last_decision = last_action_ < 0 ? "-" : (last_action_ == kFlip ? "flip" : "wait");
  return info;
}

}  // namespace pinball
