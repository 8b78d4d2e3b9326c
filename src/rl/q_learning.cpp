// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/q_learning.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace pinball {

void QTable::save(BinaryWriter& w, double init) const {
  std::uint64_t init_bits, bits;
  std::memcpy(&init_bits, &init, 8);
  std::uint64_t n = 0;
  for (double v : q_) {
    std::memcpy(&bits, &v, 8);
    n += bits != init_bits;
  }
  w.u64(q_.size());
  w.u64(n);
  for (std::size_t i = 0; i < q_.size(); ++i) {
    std::memcpy(&bits, &q_[i], 8);
    if (bits == init_bits) continue;
    w.u64(i);
    w.f64(q_[i]);
  }
  w.u64(n_.size());
  for (std::size_t i = 0; i < n_.size(); ++i) {
    if (n_[i] == 0) continue;
    w.u64(i);
    w.u32(n_[i]);
  }
  w.u64(~std::uint64_t{0});  // end of the counts
}

void QTable::load(BinaryReader& r, double init) {
  const std::uint64_t size = r.u64();
  if (size != q_.size()) {
    r.fail("Q-table of " + std::to_string(size) + " entries where this discretisation has " +
           std::to_string(q_.size()));
  }
  const std::uint64_t n = r.u64();
  if (n > size || n * 16 > r.remaining()) r.fail("Q-table entry count " + std::to_string(n));
  std::fill(q_.begin(), q_.end(), init);
  std::uint64_t prev = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::uint64_t i = r.u64();
    if (i >= size || (k > 0 && i <= prev)) r.fail("Q-table index " + std::to_string(i));
    const double v = r.f64();
    if (!std::isfinite(v)) r.fail("non-finite Q-value");
    q_[i] = v;
    prev = i;
  }
  const std::uint64_t counts = r.u64();
  if (counts != n_.size()) r.fail("visit-count table of " + std::to_string(counts) + " entries");
  std::fill(n_.begin(), n_.end(), 0);
  for (std::uint64_t k = 0;; ++k) {
    const std::uint64_t i = r.u64();
    if (i == ~std::uint64_t{0}) break;
    if (i >= n_.size() || k >= n_.size()) r.fail("visit-count index " + std::to_string(i));
    n_[i] = r.u32();
  }
}

TabularAgent::TabularAgent(const TableSpec& table)
    : region_(table.control), composite_values_(composite_state_count(table)) {
  params_.declare("alpha", 0.1, 0, 1, "learning rate at the start (alpha_count = 0)");
  params_.declare("alpha_final", 0.01, 0, 1,
                  "learning rate after alpha_balls balls (linear); the floor of 1/n");
  params_.declare("alpha_balls", 0, 0, 1e9, "balls over which alpha goes to alpha_final", true);
  params_.declare("gamma", 0.99995, 0, 1,
                  "discount per physics tick (1 ms): gamma^k per step; half-life ln 2 / (1 - "
                  "gamma) ticks (0.99995: 14 s)");
  declare_epsilon(params_, 1.0, 0.05, 30000);
  params_.declare("nx", 50, 1, 1000, "cells across the control region (x)", true);
  params_.declare("ny", 25, 1, 1000, "cells up the control region (y)", true);
  params_.declare("nvx", 50, 1, 1000, "cells of vx over [-vmax, vmax]", true);
  params_.declare("nvy", 25, 1, 1000, "cells of vy over [-vmax, vmax]", true);
  params_.declare("vmax", 4.0, 0.1, 100, "velocity range of the grid (m/s)");
  params_.declare("q_init", 0.0, -1e6, 1e6, "initial Q-value");
  params_.declare("composite_state", 0, 0, 1, "1: the composite-task bits are part of the state",
                  true);
  params_.declare("alpha_count", 1, 0, 1,
                  "1: step size max(alpha_final, 1/n(s,a)), a sample average per state-action",
                  true);
}

void TabularAgent::configure() {
  DiscretiserConfig c;
  c.nx = params_.get_int("nx");
  c.ny = params_.get_int("ny");
  c.nvx = params_.get_int("nvx");
  c.nvy = params_.get_int("nvy");
  c.vmax = params_.get("vmax");
  gamma_ = params_.get("gamma");
  q_init_ = params_.get("q_init");
  use_composite_ = params_.get_int("composite_state") != 0;
  alpha_count_ = params_.get_int("alpha_count") != 0;
  disc_ = std::make_unique<Discretiser>(region_, c);
  eps_ = read_schedule(params_, "epsilon");
  alpha_ = read_schedule(params_, "alpha");
  if (states() > (std::size_t{1} << 28)) {
    throw UserError("discretisation too fine: " + std::to_string(states()) +
                    " states (at most 2^28)");
  }
}

std::size_t TabularAgent::states() const {
  return disc_->size() * static_cast<std::size_t>(use_composite_ ? composite_values_ : 1);
}

std::size_t TabularAgent::state(const Observation& o) const {
  const std::size_t s = disc_->index(o);
  if (!use_composite_) return s;
  if (o.composite >= static_cast<std::uint32_t>(composite_values_)) {  // in every build
    check_failed(__FILE__, __LINE__,
                 "composite state out of range: " + std::to_string(o.composite));
  }
  return s * static_cast<std::size_t>(composite_values_) + static_cast<std::size_t>(o.composite);
}

double TabularAgent::epsilon() const {
  return eps_.at(balls_trained_);
}

double TabularAgent::alpha() const {
  return alpha_.at(balls_trained_);
}

double TabularAgent::step_size(QTable& t, std::size_t s, int a) const {
  if (!alpha_count_) return alpha();
  std::uint32_t& n = t.count(s, a);
  if (n < 0xffffffffu) ++n;
  return std::max(alpha_.end, 1.0 / static_cast<double>(n));
}

void TabularAgent::fill_grid(const Observation& o, OverlayInfo& info) const {
  const auto& c = disc_->config();
  info.has_grid = true;
  info.region = disc_->region();
  info.cells_x = c.nx;
  info.cells_y = c.ny;
  info.cell_x = o.in_region ? disc_->cell_x(o.position.x()) : -1;
  info.cell_y = o.in_region ? disc_->cell_y(o.position.y()) : -1;
}

// The defaults each learner's tuning chose (docs/agents.md, "How the defaults were tuned";
// data/tuning/): q's is configuration 3 of Figure 5's arm (single table, 30,000 balls). On the
// composite table the tuning chose configuration 5 (within noise of the defaults); Figure 6
// gives it with --set. The base values above are configuration 0, still switched-q's.
QAgent::QAgent(const TableSpec& table) : TabularAgent(table) {
  params_.set("alpha_final", 0.00264);
  params_.set("epsilon_final", 0.0409);
  params_.set("gamma", 0.999808);
}

void QAgent::configure() {
  TabularAgent::configure();
  table_ = QTable(states(), q_init_);
  if (alpha_count_) table_.enable_counts();
}

int QAgent::exploratory_action(const Observation&) {
  return static_cast<int>(rng_.below(kNumActions));
}

int QAgent::explore(const Observation& obs) {
  if (rng_.uniform() < epsilon()) return exploratory_action(obs);
  return table_.greedy(state(obs));
}

void QAgent::learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
                   bool terminal) {
  double target = reward;
  if (!terminal) target += std::pow(gamma_, ticks) * table_.max(state(next));
  const std::size_t si = state(s);
  double& q = table_.q(si, a);
  q += step_size(table_, si, a) * (target - q);
  ++updates_;
}

void QAgent::fill_overlay(const Observation& obs, OverlayInfo& info) const {
  fill_grid(obs, info);
  const std::size_t s = state(obs);
  info.value_labels = {"Q(wait)", "Q(flip)"};
  info.values = {table_.q(s, kNoop), table_.q(s, kFlip)};
  // Greedy value over the x, y cells for the ball's current velocity cell.
  const auto& c = disc_->config();
  const int ivx = disc_->cell_vx(obs.velocity.x()), ivy = disc_->cell_vy(obs.velocity.y());
  info.heat.assign(static_cast<std::size_t>(c.nx * c.ny), 0.0);
  const std::size_t comp = use_composite_ ? static_cast<std::size_t>(obs.composite) %
                                                static_cast<std::size_t>(composite_values_)
                                          : 0;
  for (int ix = 0; ix < c.nx; ++ix) {
    for (int iy = 0; iy < c.ny; ++iy) {
      std::size_t si = disc_->index_of(ix, iy, ivx, ivy);
      if (use_composite_) si = si * static_cast<std::size_t>(composite_values_) + comp;
      info.heat[static_cast<std::size_t>(iy * c.nx + ix)] = table_.max(si);
    }
  }
}

DirectedQAgent::DirectedQAgent(const TableSpec& table) : QAgent(table), cheat_(table) {
  params_.declare("random_fraction", 0.146, 0, 1,
                  "share of exploratory steps that take a random action instead of Cheat's");
  // Tuned: configuration 1 of Figure 5's directed-q arm (docs/agents.md).
  params_.set("alpha_final", 0.087);
  params_.set("epsilon_final", 0.165);
  params_.set("gamma", 0.999768);
}

void DirectedQAgent::configure() {
  QAgent::configure();
  cheat_.configure();
  random_fraction_ = params_.get("random_fraction");
}

int DirectedQAgent::exploratory_action(const Observation& obs) {
  if (rng_.uniform() < random_fraction_) {
    return static_cast<int>(rng_.below(kNumActions));
  }
  return cheat_.act(obs);
}

}  // namespace pinball
