// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Agents with hyper-parameters and, for learners, a behaviour policy and an update rule.
// The training loop (train.hpp) drives them through the Environment only.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "pinball/core/check.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/game/controller.hpp"
#include "pinball/physics/table.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/binary_io.hpp"
#include "pinball/rl/params.hpp"

namespace pinball {

class ParamAgent : public Agent {
 public:
  Params& params() { return params_; }
  const Params& params() const { return params_; }
  // Called once parameters are final (after --set / loading), before any act().
  virtual void configure() {}
  // Adds what the front end's overlay can show for this observation.
  virtual void fill_overlay(const Observation&, OverlayInfo&) const {}

 protected:
  Params params_;
};

class LearningAgent : public ParamAgent {
 public:
  // The behaviour policy while training (explores with the agent's own RNG).
  virtual int explore(const Observation& obs) = 0;
  // One semi-MDP transition: from decision s with action a, reward R over k ticks, to the
  // next decision s' (ignored when terminal). Truncated balls (timeout) are not terminal.
  virtual void learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
                     bool terminal) = 0;
  // Called at the start of every training ball (before its first explore()).
  virtual void begin_ball() {}
  // Called after every training ball: schedules advance.
  virtual void end_ball() { ++balls_trained_; }
  std::int64_t balls_trained() const { return balls_trained_; }

  void seed(std::uint64_t s) { rng_.reseed(s); }
  Rng& rng() { return rng_; }
  const Rng& rng() const { return rng_; }

  // Learned state (tables, switch), bit-exact.
  virtual void save_state(BinaryWriter& w) const = 0;
  virtual void load_state(BinaryReader& r) = 0;
  void set_balls_trained(std::int64_t n) { balls_trained_ = n; }
  // From now on save without what only training needs (a small file for eval and watch; the
  // tabular learners have nothing to drop). Its parameters say so, so the file loads back.
  void compact() { set_compact(true); }
  // set_compact(false) undoes compact(): the file holds what the agent was configured to keep.
  virtual void set_compact(bool /*small*/) {}
  // Number of Q-value updates so far (for throughput figures).
  std::uint64_t updates() const { return updates_; }

 protected:
  Rng rng_{0};
  std::int64_t balls_trained_ = 0;
  std::uint64_t updates_ = 0;
};

// A linear schedule from `start` to `end` over `balls` balls (constant when balls == 0).
inline double linear_schedule(double start, double end, double balls, std::int64_t done) {
  if (balls <= 0) return start;
  const double f = std::min(1.0, static_cast<double>(done) / balls);
  return start + (end - start) * f;
}

// A hyper-parameter that follows linear_schedule over the balls trained.
struct Schedule {
  double start = 0, end = 0, balls = 0;
  double at(std::int64_t done) const { return linear_schedule(start, end, balls, done); }
};
// The schedule of the parameters `name`, `name`_final and `name`_balls (epsilon, alpha, lr).
inline Schedule read_schedule(const Params& p, const std::string& name) {
  return {p.get(name), p.get(name + "_final"), p.get(name + "_balls")};
}
// Declares the epsilon-greedy behaviour's schedule, epsilon, epsilon_final and epsilon_balls,
// with these defaults.
inline void declare_epsilon(Params& p, double start, double end, double balls) {
  p.declare("epsilon", start, 0, 1, "exploration probability at the start");
  p.declare("epsilon_final", end, 0, 1, "exploration after epsilon_balls balls (linear)");
  p.declare("epsilon_balls", balls, 0, 1e9, "balls over which epsilon decays", true);
}

// How many composite-task states a learner's tables span for `table`: 2^(bonus-group
// members). Throws UserError past kMaxCompositeMembers (the loader keeps a table within it).
inline int composite_state_count(const TableSpec& table) {
  const int members = composite_members(table);
  if (members > kMaxCompositeMembers) throw UserError("too many bonus-group members for agents");
  return 1 << members;
}

}  // namespace pinball
