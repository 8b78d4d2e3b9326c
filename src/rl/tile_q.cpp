// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/tile_q.hpp"

#include <cmath>

#include "pinball/rl/agent.hpp"

namespace pinball {

TileQAgent::TileQAgent(const TableSpec& table)
    : region_(table.control), composite_values_(composite_state_count(table)) {
  params_.declare("alpha", 0.1, 0, 1, "step size (divided by the number of tilings)");
  params_.declare("gamma", 0.99995, 0, 1, "discount per physics tick (1 ms)");
  declare_epsilon(params_, 1.0, 0.05, 30000);
  params_.declare("tilings", 16, 1, 64, "number of offset tilings", true);
  params_.declare("nx", 12, 1, 200, "tiles across the control region per tiling", true);
  params_.declare("ny", 8, 1, 200, "tiles up the control region per tiling", true);
  params_.declare("nvx", 6, 1, 200, "tiles of vx over [-vmax, vmax] per tiling", true);
  params_.declare("nvy", 6, 1, 200, "tiles of vy over [-vmax, vmax] per tiling", true);
  params_.declare("vmax", 4.0, 0.1, 100, "velocity range (m/s)");
  params_.declare("composite_state", 0, 0, 1, "1: separate weights per composite-task state", true);
}

void TileQAgent::configure() {
  alpha_ = params_.get("alpha");
  gamma_ = params_.get("gamma");
  eps_ = read_schedule(params_, "epsilon");
  tilings_ = params_.get_int("tilings");
  // One extra tile per dimension so that offset tilings still cover the whole range.
  n_ = {params_.get_int("nx"), params_.get_int("ny"), params_.get_int("nvx"),
        params_.get_int("nvy")};
  vmax_ = params_.get("vmax");
  use_composite_ = params_.get_int("composite_state") != 0;
  tiles_per_tiling_ = 1;
  for (int d : n_) tiles_per_tiling_ *= static_cast<std::size_t>(d + 1);
  if (use_composite_) tiles_per_tiling_ *= static_cast<std::size_t>(composite_values_);
  const std::size_t total = tiles_per_tiling_ * static_cast<std::size_t>(tilings_) * kNumActions;
  if (total > (std::size_t{1} << 28))
    throw UserError("tile coding too large: " + std::to_string(total) + " weights");
  w_.assign(total, 0.0);
}

double TileQAgent::epsilon() const {
  return eps_.at(balls_trained_);
}

void TileQAgent::tiles(const Observation& o, std::vector<std::size_t>& out) const {
  const double u[4] = {(o.position.x() - region_.x0) / (region_.x1 - region_.x0),
                       (o.position.y() - region_.y0) / (region_.y1 - region_.y0),
                       (o.velocity.x() + vmax_) / (2 * vmax_),
                       (o.velocity.y() + vmax_) / (2 * vmax_)};
  // Asymmetric offsets (1, 3, 5, 7) / T of a tile, as Sutton & Barto recommend.
  static constexpr int kOffset[4] = {1, 3, 5, 7};
  out.resize(static_cast<std::size_t>(tilings_));
  if (use_composite_ && o.composite >= static_cast<std::uint32_t>(composite_values_)) {
    check_failed(__FILE__, __LINE__,
                 "composite state out of range: " + std::to_string(o.composite));
  }
  const std::size_t comp = use_composite_ ? static_cast<std::size_t>(o.composite) : 0;
  for (int t = 0; t < tilings_; ++t) {
    std::size_t idx = 0;
    for (int d = 0; d < 4; ++d) {
      const double shift = static_cast<double>((kOffset[d] * t) % tilings_) / tilings_;
      double f = std::clamp(u[d], 0.0, 1.0) * n_[d] + shift;
      if (!(f >= 0)) f = 0;
      const int c = std::min(static_cast<int>(f), n_[d]);
      idx = idx * static_cast<std::size_t>(n_[d] + 1) + static_cast<std::size_t>(c);
    }
    if (use_composite_) idx = idx * static_cast<std::size_t>(composite_values_) + comp;
    out[static_cast<std::size_t>(t)] = static_cast<std::size_t>(t) * tiles_per_tiling_ + idx;
  }
}

double TileQAgent::q(const Observation& o, int a) const {
  tiles(o, scratch_);
  const std::size_t base =
      static_cast<std::size_t>(a) * tiles_per_tiling_ * static_cast<std::size_t>(tilings_);
  double sum = 0;
  for (std::size_t i : scratch_) sum += w_[base + i];
  return sum;
}

int TileQAgent::act(const Observation& obs) {
  return q(obs, kFlip) >= q(obs, kNoop) ? kFlip : kNoop;
}

int TileQAgent::explore(const Observation& obs) {
  if (rng_.uniform() < epsilon()) return static_cast<int>(rng_.below(kNumActions));
  return act(obs);
}

void TileQAgent::learn(const Observation& s, int a, double reward, int ticks,
                       const Observation& next, bool terminal) {
  double target = reward;
  if (!terminal) target += std::pow(gamma_, ticks) * std::max(q(next, kFlip), q(next, kNoop));
  const double delta = target - q(s, a);
  tiles(s, scratch2_);
  const std::size_t base =
      static_cast<std::size_t>(a) * tiles_per_tiling_ * static_cast<std::size_t>(tilings_);
  const double step = alpha_ / tilings_ * delta;
  for (std::size_t i : scratch2_) w_[base + i] += step;
  ++updates_;
}

void TileQAgent::save_state(BinaryWriter& w) const {
  w.f64s(w_);
}

void TileQAgent::load_state(BinaryReader& r) {
  std::vector<double> w = r.f64s(w_.size());
  if (w.size() != w_.size()) r.fail("weight count " + std::to_string(w.size()));
  for (double x : w) {
    if (!std::isfinite(x)) r.fail("non-finite weight");
  }
  w_ = std::move(w);
}

void TileQAgent::fill_overlay(const Observation& obs, OverlayInfo& info) const {
  info.has_grid = true;
  info.region = region_;
  info.cells_x = n_[0];
  info.cells_y = n_[1];
  info.value_labels = {"Q(wait)", "Q(flip)"};
  info.values = {q(obs, kNoop), q(obs, kFlip)};
  info.heat.assign(static_cast<std::size_t>(n_[0] * n_[1]), 0.0);
  for (int ix = 0; ix < n_[0]; ++ix) {
    for (int iy = 0; iy < n_[1]; ++iy) {
      Observation o = obs;
      o.position = Vec2(region_.x0 + (ix + 0.5) * (region_.x1 - region_.x0) / n_[0],
                        region_.y0 + (iy + 0.5) * (region_.y1 - region_.y0) / n_[1]);
      info.heat[static_cast<std::size_t>(iy * n_[0] + ix)] = std::max(q(o, kFlip), q(o, kNoop));
    }
  }
}

}  // namespace pinball
