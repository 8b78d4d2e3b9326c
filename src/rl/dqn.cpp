// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/dqn.hpp"

#include <algorithm>
#include <cmath>

namespace pinball {

DqnAgent::DqnAgent(const TableSpec& table) : table_(table), dim_(Environment::state_size(table)) {
  params_.declare("actions", 1, 0, 1,
                  "action set: 0 the paper's two, 1 the player's (hold, tap, nudge, plunge)", true);
  params_.declare("hidden", 128, 8, 1024, "units in each hidden layer", true);
  params_.declare("layers", 2, 1, 4, "hidden layers (ReLU)", true);
  params_.declare("lr", 2.5e-4, 1e-7, 1, "Adam step size");
  params_.declare(
      "lr_final", 0, 0, 1,
      "Adam step size reached after lr_balls balls (linear; lr_balls 0: lr throughout)");
  params_.declare("lr_balls", 0, 0, 1e9, "balls over which the step size falls to lr_final");
  params_.declare("grad_clip", 10, 0, 1e6, "global gradient-norm clip (0: off)");
  params_.declare("gamma", 0.99999, 0, 1,
                  "discount per physics tick (1 ms): a horizon of about 100 s");
  params_.declare("n_step", 3, 1, 20, "decisions in an n-step return", true);
  params_.declare("reward_scale", 1000, 1e-6, 1e9, "points per unit of the network's output");
  params_.declare("huber", 1, 1e-6, 1e9, "Huber loss threshold (scaled units)");
  params_.declare("batch", 64, 1, 4096, "transitions per update", true);
  params_.declare("replay", 100000, 100, 1e7, "replay capacity (transitions)", true);
  params_.declare("learn_start", 5000, 0, 1e9, "transitions before the first update", true);
  params_.declare("train_every", 4, 1, 1000, "decisions per update", true);
  params_.declare("target_every", 2000, 1, 1e9, "updates between target-network copies", true);
  declare_epsilon(params_, 1.0, 0.02, 5000);
  params_.declare("explore_nudge", 0.05, 0, 1,
                  "player's set: the share of random actions that nudge");
  params_.declare("save_replay", 1, 0, 1,
                  "1: the file keeps the replay (--resume exact); 0: networks only (small)", true);
  params_.declare("init_seed", 1, 0, 1e15, "seed of the networks' initial weights", true);
}

void DqnAgent::configure() {
  actions_ = params_.get_int("actions") == 1 ? ActionSet::kPlayer : ActionSet::kPaper;
  n_actions_ = action_count(actions_);
  gamma_ = params_.get("gamma");
  reward_scale_ = params_.get("reward_scale");
  huber_ = params_.get("huber");
  n_step_ = params_.get_int("n_step");
  batch_ = params_.get_int("batch");
  train_every_ = params_.get_int("train_every");
  target_every_ = params_.get_int("target_every");
  capacity_ = static_cast<std::size_t>(params_.get_int("replay"));
  learn_start_ = static_cast<std::size_t>(params_.get_int("learn_start"));
  lr_ = read_schedule(params_, "lr");
  eps_ = read_schedule(params_, "epsilon");
  explore_nudge_ = params_.get("explore_nudge");
  save_replay_ = configured_save_replay_ = params_.get_int("save_replay") != 0;
  std::vector<int> sizes{dim_};
  for (int l = 0; l < params_.get_int("layers"); ++l) sizes.push_back(params_.get_int("hidden"));
  sizes.push_back(n_actions_);
  Rng init(static_cast<std::uint64_t>(params_.get("init_seed")));
  net_ = Mlp(sizes, init);
  target_ = net_;
  AdamConfig ac;
  ac.lr = params_.get("lr");
  ac.max_grad_norm = params_.get("grad_clip");
  adam_ = Adam(net_, ac);
  grads_ = Mlp::Gradients(net_);
  const std::size_t d = static_cast<std::size_t>(dim_);  // for the scratch state below
  // The replay is allocated when the first transition arrives (ensure_replay): an agent that
  // only plays (eval, watch, a shipped file) needs none of its memory.
  rs_.clear();
  rs2_.clear();
  rr_.clear();
  rd_.clear();
  ra_.clear();
  size_ = next_ = 0;
  transitions_ = decisions_ = 0;
  pending_.clear();
  last_next_valid_ = false;
  scratch_state_.resize(d);
  q_out_.resize(static_cast<std::size_t>(n_actions_));
}

double DqnAgent::epsilon() const {
  return eps_.at(balls_trained_);
}

const float* DqnAgent::state_of(const Observation& o) const {
  if (static_cast<int>(o.state.size()) == dim_) return o.state.data();
  if (o.game) {
    Environment::write_state(*o.game, o.launch, scratch_state_.data());
    return scratch_state_.data();
  }
  throw UserError("dqn: the observation has no state vector (" + std::to_string(o.state.size()) +
                  " values, the table's has " + std::to_string(dim_) + ")");
}

int DqnAgent::greedy(const float* state) const {
  net_.forward(state, q_out_.data(), ws_act_);
  int best = 0;
  for (int a = 1; a < n_actions_; ++a) {
    if (q_out_[static_cast<std::size_t>(a)] > q_out_[static_cast<std::size_t>(best)]) best = a;
  }
  return best;
}

std::vector<double> DqnAgent::q_values(const Observation& obs) const {
  net_.forward(state_of(obs), q_out_.data(), ws_act_);
  std::vector<double> out(q_out_.begin(), q_out_.end());
  for (double& v : out) v *= reward_scale_;
  return out;
}

int DqnAgent::act(const Observation& obs) {
  return greedy(state_of(obs));
}

int DqnAgent::explore(const Observation& obs) {
  if (rng_.uniform() < epsilon()) {
    if (actions_ == ActionSet::kPaper || obs.launch) {
      return static_cast<int>(rng_.below(static_cast<std::uint64_t>(n_actions_)));
    }
    if (rng_.uniform() < explore_nudge_) return kFirstNudge + static_cast<int>(rng_.below(3));
    return static_cast<int>(rng_.below(kFirstNudge));
  }
  return act(obs);
}

void DqnAgent::begin_ball() {
  pending_.clear();
  last_next_valid_ = false;
}

void DqnAgent::ensure_replay() {
  if (ra_.size() == capacity_) return;
  const std::size_t d = static_cast<std::size_t>(dim_);
  rs_.assign(capacity_ * d, 0.f);
  rs2_.assign(capacity_ * d, 0.f);
  rr_.assign(capacity_, 0.f);
  rd_.assign(capacity_, 0.f);
  ra_.assign(capacity_, 0);
}

void DqnAgent::emit(const std::vector<float>* bootstrap) {
  ensure_replay();
  double g = 0, disc = 1;
  for (const Pending& p : pending_) {
    g += disc * p.r;
    disc *= std::pow(gamma_, p.ticks);
  }
  const Pending& first = pending_.front();
  const std::size_t d = static_cast<std::size_t>(dim_);
  std::copy(first.s.begin(), first.s.end(), rs_.begin() + static_cast<std::ptrdiff_t>(next_ * d));
  if (bootstrap) {
    std::copy(bootstrap->begin(), bootstrap->end(),
              rs2_.begin() + static_cast<std::ptrdiff_t>(next_ * d));
  } else {
    std::fill_n(rs2_.begin() + static_cast<std::ptrdiff_t>(next_ * d), d, 0.f);
  }
  ra_[next_] = first.a;
  rr_[next_] = static_cast<float>(g / reward_scale_);
  rd_[next_] = bootstrap ? static_cast<float>(disc) : 0.f;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++transitions_;
  pending_.pop_front();
}

void DqnAgent::flush(const std::vector<float>* bootstrap) {
  while (!pending_.empty()) emit(bootstrap);
}

void DqnAgent::learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
                     bool terminal) {
  Pending p;
  const float* sv = state_of(s);
  p.s.assign(sv, sv + dim_);
  p.a = a;
  p.r = reward;
  p.ticks = ticks;
  pending_.push_back(std::move(p));
  const float* nv = state_of(next);
  last_next_.assign(nv, nv + dim_);
  last_next_valid_ = !terminal;
  if (terminal) {
    flush(nullptr);
  } else if (static_cast<int>(pending_.size()) >= n_step_) {
    emit(&last_next_);
  }
  ++decisions_;
  if (size_ >= std::max<std::size_t>(learn_start_, static_cast<std::size_t>(batch_)) &&
      decisions_ % static_cast<std::uint64_t>(train_every_) == 0) {
    update();
  }
}

void DqnAgent::end_ball() {
  // A ball cut by the time limit bootstraps from its last observation (not terminal).
  flush(last_next_valid_ ? &last_next_ : nullptr);
  last_next_valid_ = false;
  LearningAgent::end_ball();
}

void DqnAgent::update() {
  const std::size_t d = static_cast<std::size_t>(dim_);
  const int b = batch_;
  xb_.resize(dim_, b);
  x2b_.resize(dim_, b);
  std::vector<std::size_t> idx(static_cast<std::size_t>(b));
  for (int j = 0; j < b; ++j) {
    const std::size_t i = static_cast<std::size_t>(rng_.below(size_));
    idx[static_cast<std::size_t>(j)] = i;
    std::copy_n(rs_.begin() + static_cast<std::ptrdiff_t>(i * d), d, xb_.col(j).data());
    std::copy_n(rs2_.begin() + static_cast<std::ptrdiff_t>(i * d), d, x2b_.col(j).data());
  }
  // Double DQN: the online network picks the next action, the target network values it.
  net_.forward(x2b_, q2_online_, ws_target_);
  target_.forward(x2b_, q2_target_, ws_target_);
  net_.forward_train(xb_, ws_train_);
  const auto pred = ws_train_.output();
  dout_.setZero(n_actions_, b);
  for (int j = 0; j < b; ++j) {
    const std::size_t i = idx[static_cast<std::size_t>(j)];
    double y = rr_[i];
    if (rd_[i] > 0) {
      int best = 0;
      for (int a = 1; a < n_actions_; ++a) {
        if (q2_online_(a, j) > q2_online_(best, j)) best = a;
      }
      y += static_cast<double>(rd_[i]) * q2_target_(best, j);
    }
    const int a = ra_[i];
    const double err = static_cast<double>(pred(a, j)) - y;
    const double grad = std::clamp(err, -huber_, huber_);  // d Huber / d pred
    dout_(a, j) = static_cast<float>(grad / b);
  }
  grads_.set_zero();
  net_.backward(dout_, ws_train_, grads_);
  if (lr_.balls > 0) adam_.set_lr(lr_.at(balls_trained_));
  adam_.step(net_, grads_);
  ++updates_;
  if (updates_ % static_cast<std::uint64_t>(target_every_) == 0) target_ = net_;
}

void DqnAgent::set_compact(bool small) {
  save_replay_ = !small && configured_save_replay_;
  params_.set("save_replay", save_replay_ ? 1 : 0);
}

DqnAgent::Entry DqnAgent::replay_entry(std::size_t i) const {
  const std::size_t d = static_cast<std::size_t>(dim_);
  if (i >= size_)
    throw UserError("dqn: replay entry " + std::to_string(i) + " of " + std::to_string(size_));
  return Entry{ra_[i], rr_[i], rd_[i], rs_[i * d], rs2_[i * d]};
}

void DqnAgent::set_network(const Mlp& net) {
  if (net.sizes() != net_.sizes()) throw UserError("dqn: the network's layer sizes do not match");
  net_ = net;
  target_ = net;
}

// Payload: u8 form (1: full, 0: the online network only), the online network; then, full: the
// target network, Adam, the counters and the replay.
void DqnAgent::save_state(BinaryWriter& w) const {
  w.u8(save_replay_ ? 1 : 0);
  net_.save(w);
  if (!save_replay_) return;
  target_.save(w);
  adam_.save(w);
  w.u64(transitions_);
  w.u64(decisions_);
  w.u64(updates_);
  w.u64(size_);
  w.u64(next_);
  const std::size_t d = static_cast<std::size_t>(dim_);
  if (size_ > 0) {
    w.raw(rs_.data(), size_ * d * sizeof(float));
    w.raw(rs2_.data(), size_ * d * sizeof(float));
    w.raw(rr_.data(), size_ * sizeof(float));
    w.raw(rd_.data(), size_ * sizeof(float));
    w.raw(ra_.data(), size_ * sizeof(std::int32_t));
  }
}

void DqnAgent::load_state(BinaryReader& r) {
  const std::uint8_t form = r.u8();
  if (form > 1) r.fail("unknown dqn payload form " + std::to_string(form));
  Mlp net = Mlp::load(r);
  if (!net.sizes().empty() && net.sizes().front() != dim_) {
    // A sound file of an older state vector of this table (its rules' entries grew): a clear
    // word, not "damaged".
    throw UserError(r.name() + ": the dqn network takes a state vector of " +
                    std::to_string(net.sizes().front()) + " entries, but table '" + table_.name +
                    "' has " + std::to_string(dim_) +
                    " (Environment::state_names; the state vector changed since it was trained): "
                    "train the agent again");
  }
  if (net.sizes() != net_.sizes()) r.fail("network sizes do not match the parameters");
  if (form == 0) {
    // A small file: the network to play with; learning from it starts with an empty replay.
    set_network(net);
    adam_ = Adam(net_, adam_.config());
    size_ = next_ = 0;
    transitions_ = decisions_ = updates_ = 0;
    return;
  }
  Mlp target = Mlp::load(r);
  if (target.sizes() != net_.sizes()) r.fail("target network sizes do not match");
  Adam adam(net, adam_.config());
  adam.load(r, net);
  const std::uint64_t transitions = r.u64(), decisions = r.u64(), updates = r.u64();
  const std::uint64_t n = r.u64(), next = r.u64();
  if (n > capacity_ || (n < capacity_ ? next != n : next >= capacity_)) {
    r.fail("replay size " + std::to_string(n));
  }
  const std::size_t d = static_cast<std::size_t>(dim_);
  if (n > 0) {
    ensure_replay();
    r.raw(rs_.data(), n * d * sizeof(float));
    r.raw(rs2_.data(), n * d * sizeof(float));
    r.raw(rr_.data(), n * sizeof(float));
    r.raw(rd_.data(), n * sizeof(float));
    r.raw(ra_.data(), n * sizeof(std::int32_t));
    for (std::size_t i = 0; i < n; ++i) {
      if (ra_[i] < 0 || ra_[i] >= n_actions_) r.fail("replay action out of range");
    }
  }
  net_ = std::move(net);
  target_ = std::move(target);
  adam_ = std::move(adam);
  grads_ = Mlp::Gradients(net_);
  transitions_ = transitions;
  decisions_ = decisions;
  updates_ = updates;
  size_ = n;
  next_ = next;
}

void DqnAgent::fill_overlay(const Observation& obs, OverlayInfo& info) const {
  info.region = table_.control;
  info.has_grid = false;
  for (int a = 0; a < n_actions_; ++a)
    info.value_labels.push_back(action_name(actions_, a, obs.launch));
  info.values = q_values(obs);
}

}  // namespace pinball
