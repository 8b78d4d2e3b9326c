// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/cheat.hpp"

#include <cmath>

namespace pinball {

namespace {
TableSpec without_jitter(TableSpec t) {
  t.jitter = 0;  // the model predicts the nominal bounce
  return t;
}
}  // namespace

CheatAgent::CheatAgent(const TableSpec& table)
    : model_(without_jitter(table), 0, 1), probe_(model_.table(), 0, 1), clock_(table) {
  params_.declare("horizon", 1.2, 0.1, 10, "seconds of flight a strike is followed for");
  params_.declare("composite_state", 1, 0, 1,
                  "1: aims at the bonus group's unstruck members; 0: at any scoring obstacle",
                  true);
  configure();
}

void CheatAgent::configure() {
  horizon_steps_ = static_cast<int>(params_.get("horizon") / model_.table().time_step);
  composite_ = params_.get_int("composite_state") != 0;
}

// A strike of `body` is wanted if it is in no group, if Cheat is blind to the composite state,
// or if the game's bonus rule says it would advance its group (an unstruck member; in an
// ordered group, the next one).
bool CheatAgent::wanted(const Game& g, int body, std::uint32_t composite) const {
  return g.composite_bit(body) < 0 || !composite_ || g.advances_bonus(body, composite);
}

void CheatAgent::take_situation(const Observation& obs) {
  if (obs.game != nullptr) {
    // The exact situation: ball, flippers' pose, ball clock, drop targets, rules' state.
    obs.game->save(now_);
    return;
  }
  // An observation built by hand has only the ball: a fresh game with the ball placed.
  model_.new_game(0);
  model_.world().place_ball(obs.position, obs.velocity);
  model_.save(now_);
}

bool CheatAgent::strike_touches(const Game::State& from) {
  model_.restore(from);
  model_.press(kLeft, true);
  model_.press(kRight, true);
  for (const Event& e : model_.events()) {
    if (e.kind == EventKind::kFlipperStrike) return true;
  }
  return false;
}

CheatAgent::Outcome CheatAgent::strike_outcome(std::uint32_t composite) {
  model_.restore(now_);
  Environment::apply_action(model_, kFlip);
  const int steps = horizon_steps_;
  Outcome best = Outcome::kMiss;
  for (int s = 0; s < steps && model_.ball_in_play(); ++s) {
    for (const Event& e : model_.events()) {
      if (e.kind != EventKind::kHit) continue;
      if (wanted(model_, e.body, composite)) return Outcome::kWanted;
      best = Outcome::kOther;
    }
    model_.clear_events();
    model_.step();
  }
  for (const Event& e : model_.events()) {
    if (e.kind == EventKind::kHit) {
      if (wanted(model_, e.body, composite)) return Outcome::kWanted;
      best = Outcome::kOther;
    }
  }
  return best;
}

bool CheatAgent::ball_lost_if_waiting() {
  // Follow the ball without flipping, decision point by decision point: it is lost if it
  // drains before any later decision point offers a strike.
  // In multiball a ball is lost too when it drains while others play on (the world holds one
  // ball fewer: balls are only added by the rules, never by a ball leaving).
  probe_.restore(now_);
  const Rect& region = model_.table().control;
  const World& w = probe_.world();
  clock_.decided();  // now is a decision point
  for (int decisions = 0; decisions < 8;) {
    const int balls = w.ball_count();
    probe_.step();
    clock_.ticked();
    if (!probe_.ball_in_play() || w.ball_count() < balls) return true;
    if (!clock_.due(Environment::in_control_region(probe_))) {
      bool up = true;  // every ball up the table again: not lost
      for (int i = 0; i < w.ball_count(); ++i) up = up && w.ball_position(i).y() > region.y1;
      if (up) return false;
      continue;
    }
    probe_.save(later_);
    if (strike_touches(later_)) return false;
    clock_.decided();
    ++decisions;
  }
  return false;
}

int CheatAgent::act(const Observation& obs) {
  if (!obs.in_region) {
    last_reason_ = "out of reach";
    return kNoop;
  }
  take_situation(obs);
  if (!strike_touches(now_)) {
    last_reason_ = "out of reach";
    return kNoop;
  }
  const Outcome o = strike_outcome(obs.composite);
  if (o == Outcome::kWanted) {
    last_reason_ = "aim: target";
    return kFlip;
  }
  if (ball_lost_if_waiting()) {
    last_reason_ = o == Outcome::kOther ? "save (hits a struck target)" : "save";
    return kFlip;
  }
  last_reason_ = "wait for a better shot";
  return kNoop;
}

void CheatAgent::fill_overlay(const Observation&, OverlayInfo& info) const {
  info.value_labels = {std::string("reason: ") + last_reason_};
}

}  // namespace pinball
