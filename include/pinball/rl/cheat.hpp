#pragma once
// Cheat: the paper's knowledge-engineered agent. It knows the table (the description handed
// to it, never the live simulation) and plays with a private, jitter-free model of it:
//  1. if flipping now would not touch the ball, wait;
//  2. if the ball, struck now, would reach a wanted scoring obstacle within `horizon`
//     seconds (one not yet struck in the current bonus group, else any scoring one; with
//     composite_state = 0, any scoring one), flip;
//  3. if waiting would lose the ball (it drains, or is out of the flippers' reach, by the
//     next decision point), flip to save it;
//  4. otherwise wait for a better moment.
#include "pinball/game/game.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball {

class CheatAgent : public ParamAgent {
 public:
  explicit CheatAgent(const TableSpec& table);
  std::string name() const override { return "cheat"; }
  int act(const Observation& obs) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

 private:
  enum class Outcome { kMiss, kWanted, kOther };
  bool strike_touches(const Observation& obs);
  Outcome strike_outcome(const Observation& obs);
  bool ball_lost_if_waiting(const Observation& obs);
  bool wanted(const Game& g, int body, std::uint32_t composite) const;

  Game model_;  // strikes are tried here
  Game probe_;  // and the ball followed without a strike here
  int ticks_per_decision_;
  const char* last_reason_ = "-";
};

}  // namespace pinball
