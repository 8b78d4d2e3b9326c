#pragma once
// Switched composite Q-learning, after Singh (1992, "Transfer of learning by composing
// solutions of elemental sequential tasks"; 1994 thesis) as the paper uses it: M Q-maps over
// the ball state and a learning stochastic switch that, for each composite-task state c
// (which bonus-group members were struck so far), chooses the map to follow:
//   pi(m | c) = exp(H[c][m] / tau) / sum_j exp(H[c][j] / tau).
// A map is drawn when a ball starts and whenever c changes, and followed until c changes
// again (a segment). Only the map in control learns (the maps compete for the sub-tasks):
//   Q_m(s,a) <- Q_m(s,a) + alpha [ R + gamma^k max_b Q_m'(s',b) - Q_m(s,a) ]
// with m' the map in control at s' (terminal: target R). At the end of a segment with return
// G (the score it gained), the switch takes a gradient-bandit step (Sutton & Barto 2nd ed.,
// sec. 2.8) with a per-state baseline:
//   H[c][j] <- H[c][j] + beta (G - b[c]) (1[j = m] - pi(j | c)),   b[c] <- b[c] + beta_b (G -
//   b[c]).
// No bias module (the paper drops it too).
#include <vector>

#include "pinball/rl/q_learning.hpp"

namespace pinball {

class SwitchedQAgent : public TabularAgent {
 public:
  explicit SwitchedQAgent(const TableSpec& table);
  std::string name() const override { return "switched-q"; }
  void configure() override;
  int act(const Observation& obs) override;
  int explore(const Observation& obs) override;
  void learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
             bool terminal) override;
  void begin_ball() override;
  void save_state(BinaryWriter& w) const override;
  void load_state(BinaryReader& r) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

  int maps() const { return static_cast<int>(maps_.size()); }
  int current_map() const { return map_; }
  // The switch's probabilities for composite state c.
  std::vector<double> switch_probabilities(std::uint32_t c) const;
  const QTable& map(int m) const { return maps_[static_cast<std::size_t>(m)]; }
  QTable& map(int m) { return maps_[static_cast<std::size_t>(m)]; }

 private:
  std::size_t comp(std::uint32_t c) const;
  int sample_map(std::uint32_t c);
  void end_segment();

  std::vector<QTable> maps_;
  std::vector<double> prefs_;     // composite_values_ x M
  std::vector<double> baseline_;  // composite_values_
  double beta_ = 0, beta_b_ = 0, tau_ = 1;
  int map_ = 0;
  std::uint32_t seg_c_ = 0;
  double seg_return_ = 0;
  bool in_segment_ = false;
};

}  // namespace pinball
