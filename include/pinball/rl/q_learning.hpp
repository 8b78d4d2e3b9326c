// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Tabular one-step Q-learning (Watkins 1989; the pseudo-code the paper takes from Whitehead
// et al.), in its semi-MDP form for intermittent control (Sutton & Barto 2nd ed., sec. 17.2;
// Bradtke & Duff 1995):
//   Q(s,a) <- Q(s,a) + alpha [ R + gamma^k max_b Q(s',b) - Q(s,a) ]   (terminal: target R)
// where R is the score gained between the decisions and k the physics ticks between them.
// Behaviour: epsilon-greedy; greedy ties go to "flip". docs/agents.md has the details.
#include <memory>

#include "pinball/rl/cheat.hpp"
#include "pinball/rl/discretiser.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball {

// Q-values for two actions over a discretised state space.
class QTable {
 public:
  QTable() = default;
  QTable(std::size_t states, double init) : q_(states * kNumActions, init) {}
  double q(std::size_t s, int a) const { return q_[s * kNumActions + static_cast<std::size_t>(a)]; }
  double& q(std::size_t s, int a) { return q_[s * kNumActions + static_cast<std::size_t>(a)]; }
  int greedy(std::size_t s) const { return q(s, kFlip) >= q(s, kNoop) ? kFlip : kNoop; }
  double max(std::size_t s) const { return std::max(q(s, kFlip), q(s, kNoop)); }
  std::size_t states() const { return q_.size() / kNumActions; }
  // Visit counts n(s,a), kept only when counting is enabled (sample-average step sizes).
  void enable_counts() { n_.assign(q_.size(), 0); }
  bool counting() const { return !n_.empty(); }
  std::uint32_t& count(std::size_t s, int a) {
    return n_[s * kNumActions + static_cast<std::size_t>(a)];
  }
  // Sparse and bit-exact: the entries whose bits differ from `init` (and the counts).
  void save(BinaryWriter& w, double init) const;
  void load(BinaryReader& r, double init);

 private:
  std::vector<double> q_;
  std::vector<std::uint32_t> n_;
};

// Shared machinery of the tabular learners: parameters, discretiser, schedules.
class TabularAgent : public LearningAgent {
 public:
  explicit TabularAgent(const TableSpec& table);
  void configure() override;
  double epsilon() const;
  double alpha() const;
  // The step size for one update of (s, a) in `t`: the scheduled alpha, or with
  // alpha_count = 1 the sample average max(alpha_final, 1 / n(s,a)).
  double step_size(QTable& t, std::size_t s, int a) const;
  const Discretiser& discretiser() const { return *disc_; }
  // State index: the ball cell, times the composite state when composite_state = 1.
  std::size_t state(const Observation& o) const;
  std::size_t states() const;

 protected:
  void fill_grid(const Observation& o, OverlayInfo& info) const;
  Rect region_;
  Schedule eps_, alpha_;      // cached from params
  int composite_values_ = 1;  // 2^(bonus-group members)
  std::unique_ptr<Discretiser> disc_;
  double gamma_ = 0, q_init_ = 0;
  bool use_composite_ = false;
  bool alpha_count_ = false;
};

class QAgent : public TabularAgent {
 public:
  explicit QAgent(const TableSpec& table);
  std::string name() const override { return "q"; }
  void configure() override;
  int act(const Observation& obs) override { return table_.greedy(state(obs)); }
  int explore(const Observation& obs) override;
  void learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
             bool terminal) override;
  void save_state(BinaryWriter& w) const override { table_.save(w, q_init_); }
  void load_state(BinaryReader& r) override { table_.load(r, q_init_); }
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;
  const QTable& table() const { return table_; }
  QTable& table() { return table_; }

 protected:
  // The action taken when exploring (random here; Cheat's choice in directed-q).
  virtual int exploratory_action(const Observation& obs);
  QTable table_;
};

// Q-learning whose exploration is directed by Cheat: an exploratory step takes Cheat's
// action, except with probability random_fraction a uniformly random one, so that every
// action is still tried in every state.
class DirectedQAgent : public QAgent {
 public:
  explicit DirectedQAgent(const TableSpec& table);
  std::string name() const override { return "directed-q"; }
  void configure() override;

 protected:
  int exploratory_action(const Observation& obs) override;

 private:
  CheatAgent cheat_;
  double random_fraction_ = 0;  // params: random_fraction
};

}  // namespace pinball
