// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/planner.hpp"

namespace pinball {

PlannerAgent::PlannerAgent(const TableSpec& table) : model_(table, 0, 1), clock_(table) {
  params_.declare("rollouts", 4, 1, 256, "simulated futures per candidate action", true);
  params_.declare("horizon", 1.5, 0.05, 30, "seconds each future is followed for");
  params_.declare("drain_penalty", 5000, 0, 1e9, "points a future loses if the ball drains");
  params_.declare("seed", 1, 0, 1e15, "seed of the futures' jitter streams", true);
}

void PlannerAgent::configure() {
  rollouts_ = params_.get_int("rollouts");
  horizon_ticks_ = std::max(1, static_cast<int>(params_.get("horizon") / model_.table().time_step));
  drain_penalty_ = params_.get("drain_penalty");
  seed_ = static_cast<std::uint64_t>(params_.get("seed"));
}

double PlannerAgent::rollout(bool launch, int action, std::uint64_t seed) {
  model_.restore(now_);
  model_.world().rng().reseed(seed);
  const std::int64_t before = model_.score();
  if (launch) {
    model_.launch(Environment::launch_strength(action));
  } else {
    Environment::apply_action(model_, ActionSet::kPlayer, action);
  }
  clock_.decided();  // the action above
  bool drained = false;
  for (int t = 0; t < horizon_ticks_; ++t) {
    if (!model_.ball_in_play()) {
      if (model_.waiting_for_launch() && model_.ball_scores().empty()) {
        model_.launch();  // rolled back: on with a full plunge
        continue;
      }
      drained = model_.last_ball_end() == BallEnd::kDrained;
      break;
    }
    // (The roll-out counts a tick before it steps, so its decision points fall one tick
    // before the environment's: a model's choice, kept as the planner was measured.)
    clock_.ticked();
    if (clock_.due(Environment::in_control_region(model_))) {
      Environment::apply_action(model_, kFlip);  // Flail after the first action
      clock_.decided();
    }
    if (model_.ball_in_play()) model_.step();
    model_.clear_events();
  }
  if (!drained && !model_.ball_in_play() && !model_.waiting_for_launch()) {
    drained = model_.last_ball_end() == BallEnd::kDrained;
  }
  return static_cast<double>(model_.score() - before) - (drained ? drain_penalty_ : 0.0);
}

int PlannerAgent::act(const Observation& obs) {
  if (obs.game == nullptr) {
    throw UserError("planner plans from the live game's snapshot (Observation::game)");
  }
  obs.game->save(now_);
  // The futures' seeds come from the situation itself, so the planner is a function of what
  // it sees (a ball played again alone, as a replay records it, plays the same).
  const std::uint64_t situation = obs.game->world().state_hash() ^ obs.game->ticks();
  if (obs.launch) {
    candidates_ = {0, 3, 6, 9};
  } else {
    candidates_ = {0, kFirstTap, kFirstTap + 1, kFirstTap + 2};
  }
  values_.assign(candidates_.size(), 0.0);
  const std::uint64_t base = seed_;
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    double sum = 0;
    for (int i = 0; i < rollouts_; ++i) {
      // The same futures for every candidate (common random numbers): differences are the
      // actions', not the jitter's.
      sum += rollout(obs.launch, candidates_[c],
                     derive_seed(derive_seed(base, situation), static_cast<std::uint64_t>(i)));
    }
    values_[c] = sum / rollouts_;
  }
  std::size_t best = 0;
  for (std::size_t c = 1; c < values_.size(); ++c) {
    if (values_[c] > values_[best]) best = c;
  }
  return candidates_[best];
}

void PlannerAgent::fill_overlay(const Observation& obs, OverlayInfo& info) const {
  info.region = model_.table().control;
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    info.value_labels.push_back(action_name(ActionSet::kPlayer, candidates_[c], obs.launch));
  }
  info.values = values_;
}

}  // namespace pinball
