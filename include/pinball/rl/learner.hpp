// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Agents with hyper-parameters and, for learners, a behaviour policy and an update rule.
// The training loop (train.hpp) drives them through the Environment only.
#include <cstdint>
#include <vector>

#include "pinball/core/rng.hpp"
#include "pinball/game/controller.hpp"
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

}  // namespace pinball
