// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Beyond 1996: Q-learning with tile coding (Sutton & Barto 2nd ed., sec. 9.5.4 and 10.1),
// a linear approximation that generalises between neighbouring ball states. T tilings of
// (x, y, vx, vy), each a grid of nx x ny x nvx x nvy tiles, each offset from the others by
// an asymmetric fraction of a tile; Q(s,a) = sum over tilings of w_a[tile_t(s)]. The
// semi-MDP, semi-gradient update with step size alpha / T:
//   delta = R + gamma^k max_b Q(s',b) - Q(s,a)   (terminal: R - Q(s,a))
//   w_a[tile_t(s)] <- w_a[tile_t(s)] + (alpha / T) delta   for every tiling t
// Behaviour: epsilon-greedy as in q; ties go to flip.
#include <array>
#include <vector>

#include "pinball/rl/learner.hpp"

namespace pinball {

class TileQAgent : public LearningAgent {
 public:
  explicit TileQAgent(const TableSpec& table);
  std::string name() const override { return "tile-q"; }
  void configure() override;
  int act(const Observation& obs) override;
  int explore(const Observation& obs) override;
  void learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
             bool terminal) override;
  void save_state(BinaryWriter& w) const override;
  void load_state(BinaryReader& r) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

  double q(const Observation& o, int a) const;
  double epsilon() const;

 private:
  // The tile of every tiling for observation o.
  void tiles(const Observation& o, std::vector<std::size_t>& out) const;

  Rect region_;
  int composite_values_ = 1;
  int tilings_ = 0;
  std::array<int, 4> n_{};
  double vmax_ = 4, alpha_ = 0.1, gamma_ = 1;
  Schedule eps_;
  bool use_composite_ = false;
  std::size_t tiles_per_tiling_ = 0;
  std::vector<double> w_;  // [action][tiling * tiles_per_tiling + tile]
  mutable std::vector<std::size_t> scratch_, scratch2_;
};

}  // namespace pinball
