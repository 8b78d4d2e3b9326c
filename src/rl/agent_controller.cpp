// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/agent_controller.hpp"

#include <cmath>

#include "pinball/rl/learner.hpp"

namespace pinball {

AgentController::AgentController(std::unique_ptr<Agent> agent, const TableSpec& table)
    : agent_(std::move(agent)),
      table_(table),
      clock_(table),
      actions_(agent_->action_set()),
      state_(agent_->wants_state()),
      launch_decisions_(actions_ == ActionSet::kPlayer && Environment::has_plunger(table)) {}

double AgentController::launch_strength(const Game& game) {
  if (!launch_decisions_) return 1.0;
  // The environment's rule: a ball that rolled back (Game's kRearm, seen in after_step) gets at
  // most kMaxLaunchDecisions plunges in all, then a full one; any other launch is a new ball's.
  if (!rolled_back_) launches_this_ball_ = 0;
  rolled_back_ = false;
  if (launches_this_ball_ >= kMaxLaunchDecisions) return 1.0;
  ++launches_this_ball_;
  // The plunge is a decision as in the environment. While learning in the window it explores
  // but records no transition for it (the ball in the lane is not a semi-MDP step here).
  const Observation o = Environment::observe(game, state_, true);
  last_action_ = learning_ ? static_cast<LearningAgent&>(*agent_).explore(o) : agent_->act(o);
  last_launch_ = true;
  return Environment::launch_strength(last_action_);
}

std::string AgentController::name() const {
  return learning_ ? agent_->name() + " (learning)" : agent_->name();
}

void AgentController::set_learning(const std::string& save_path, TrainState state,
                                   std::int64_t save_every) {
  if (!dynamic_cast<LearningAgent*>(agent_.get())) {
    throw UserError("agent '" + agent_->name() + "' does not learn (--learn needs " +
                    learning_agent_list() + ")");
  }
  learning_ = true;
  save_path_ = save_path;
  train_ = state;
  save_every_ = std::max<std::int64_t>(1, save_every);
}

void AgentController::on_launch(Game& game) {
  clock_.restart();
  if (!last_launch_) last_action_ = -1;  // keep a plunge's label for the overlay
  pending_ = false;
  score_at_decision_ = game.score();
  in_ball_ = true;
  if (learning_) static_cast<LearningAgent&>(*agent_).begin_ball();
}

void AgentController::before_step(Game& game) {
  if (!game.ball_in_play()) return;
  const bool in_region = Environment::in_control_region(game);
  if (clock_.due(in_region)) {
    const Observation o = Environment::observe(game, state_);
    if (learning_) {
      auto& l = static_cast<LearningAgent&>(*agent_);
      if (pending_) {
        l.learn(prev_obs_, prev_action_, static_cast<double>(game.score() - score_at_decision_),
                ticks_in_transition_, o, false);
      }
      last_action_ = l.explore(o);
      prev_obs_ = o;
      prev_action_ = last_action_;
      pending_ = true;
      ticks_in_transition_ = 0;
    } else {
      last_action_ = agent_->act(o);
    }
    score_at_decision_ = game.score();
    last_launch_ = false;
    Environment::apply_action(game, actions_, last_action_);
    clock_.decided();
  }
  clock_.ticked();
}

void AgentController::after_step(Game& game) {
  for (const Event& e : game.events()) {
    if (e.kind == EventKind::kRearm) rolled_back_ = true;
  }
  if (!learning_ || !in_ball_) return;
  ++ticks_in_transition_;
  if (game.ball_in_play()) return;
  // The ball has ended: the last transition is terminal (or truncated by the time limit).
  auto& l = static_cast<LearningAgent&>(*agent_);
  if (pending_) {
    const bool truncated = game.last_ball_end() == BallEnd::kTimeout;
    l.learn(prev_obs_, prev_action_, static_cast<double>(game.score() - score_at_decision_),
            ticks_in_transition_, Environment::observe(game), !truncated);
    pending_ = false;
  }
  l.end_ball();
  in_ball_ = false;
  ++balls_learned_;
  ++train_.balls_done;
  if (balls_learned_ % save_every_ == 0) save();
}

void AgentController::save() {
  if (!learning_ || save_path_.empty()) return;
  save_agent(save_path_, static_cast<LearningAgent&>(*agent_), table_, train_);
}

void AgentController::on_exit() {
  save();
}

OverlayInfo AgentController::overlay(const Game& game) const {
  OverlayInfo info;
  info.region = game.table().control;
  info.last_decision = last_action_ < 0 ? "-" : action_name(actions_, last_action_, last_launch_);
  if (const auto* p = dynamic_cast<const ParamAgent*>(agent_.get())) {
    p->fill_overlay(Environment::observe(game, state_), info);
  }
  return info;
}

}  // namespace pinball
