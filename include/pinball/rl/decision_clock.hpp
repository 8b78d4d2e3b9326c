// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The decision clock: the one rule for when an agent decides, with a tick-level interface.
// Decisions are at least `period` physics ticks apart (the table's decision_interval /
// time_step, rounded, at least 1), and only while the ball is in the control region; the first
// decision of a ball (or of a relaunch) is at its first tick in the region. The environment
// (Environment::run_to_decision), the front end's agents (AgentController::before_step), Cheat's
// look-ahead (CheatAgent::ball_lost_if_waiting) and the planner's roll-outs all run it.
#include <algorithm>
#include <cmath>

#include "pinball/physics/table.hpp"

namespace pinball {

class DecisionClock {
 public:
  // decision_interval / time_step, rounded, at least 1.
  static int period_of(const TableSpec& t) {
    return std::max(1, static_cast<int>(std::lround(t.decision_interval / t.time_step)));
  }
  explicit DecisionClock(const TableSpec& t) : period_(period_of(t)) {}

  int period() const { return period_; }
  // A ball was put in play (launched or relaunched): the next tick in the region decides.
  void restart() {
    since_ = 0;
    first_ = true;
  }
  // A decision was taken now.
  void decided() {
    since_ = 0;
    first_ = false;
  }
  // One physics tick passed.
  void ticked() { ++since_; }
  // Whether a decision is due with the ball where it is (`in_region`: in the control region).
  bool due(bool in_region) const { return in_region && (first_ || since_ >= period_); }
  // Ticks since the last decision (or the restart).
  int since() const { return since_; }

 private:
  int period_;
  int since_ = 0;
  bool first_ = true;
};

}  // namespace pinball
