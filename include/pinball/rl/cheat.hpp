// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Cheat: the paper's knowledge-engineered agent. It knows the table (the description handed
// to it) and plays with a private, jitter-free model of it, which it starts from an exact
// snapshot of the live game at each decision (Observation::game: the ball, the flippers'
// pose, the ball clock, the drop targets and the rules' state; the live jitter stays unknown
// to it):
//  1. if flipping now would not touch the ball, wait;
//  2. if the ball, struck now, would reach a wanted scoring obstacle within `horizon`
//     seconds (a member whose strike would advance its bonus group by the game's rule,
//     Game::advances_bonus: one not yet struck, and in an ordered group the next in the
//     order; or a scoring one in no group; with composite_state = 0, any scoring one), flip;
//  3. if waiting would lose the ball (it drains, or is out of the flippers' reach, by the
//     next decision point), flip to save it; in multiball, if any ball would drain so (the
//     snapshot and the model hold every ball: it plays the most urgent one);
//  4. otherwise wait for a better moment.
#include "pinball/game/game.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball {

class CheatAgent : public ParamAgent {
 public:
  explicit CheatAgent(const TableSpec& table);
  std::string name() const override { return "cheat"; }
  // Reads the parameters (horizon, composite_state) once; a CheatAgent made without it plays
  // with their defaults.
  void configure() override;
  int act(const Observation& obs) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

 private:
  enum class Outcome { kMiss, kWanted, kOther };
  // Puts the situation to plan from into now_.
  void take_situation(const Observation& obs);
  bool strike_touches(const Game::State& from);
  Outcome strike_outcome(std::uint32_t composite);
  bool ball_lost_if_waiting();
  bool wanted(const Game& g, int body, std::uint32_t composite) const;

  Game model_;               // strikes are tried here
  Game probe_;               // and the ball followed without a strike here
  Game::State now_, later_;  // the situation now, and at a later decision point of the probe
  DecisionClock clock_;      // the look-ahead's decision points
  int horizon_steps_;        // params: horizon / time_step
  bool composite_ = true;    // params: composite_state
  const char* last_reason_ = "-";
};

}  // namespace pinball
