// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Beyond 1996: a deep Q-network in the executable (docs/agents.md, "dqn"). Double DQN (van
// Hasselt, Guez & Silver 2016) with a target network, an experience replay (Mnih et al. 2015)
// and n-step returns (Sutton 1988; Hessel et al. 2018), on the semi-MDP of the environment:
// a transition spans k physics ticks and is discounted by gamma^k (gamma per tick, as the
// tabular learners). Its input is the game's state vector (Environment::state_names: the ball,
// the flippers and the rules), its actions the player's set by default (hold, release, nudge,
// plunge; ActionSet), or the paper's two with actions=0.
//
//   n-step target:  G = sum_{i<m} gamma^{K_i} r_i + gamma^{K_m} Q_target(s_m, argmax_b Q(s_m, b))
//                   K_i = k_0 + ... + k_{i-1}; m = n, or fewer at the end of a ball; no
//                   bootstrap after a drain (terminal), bootstrap after a timeout (truncated)
//   loss:           Huber(Q(s_0, a_0) - G) on rewards divided by reward_scale, Adam
//   behaviour:      epsilon-greedy, epsilon linear in balls; a random action nudges with
//                   probability explore_nudge, else it is one of the flipper actions
//
// Everything is single-threaded and seeded: the same seed gives the same file, bit for bit.
// The file holds both networks, Adam's moments and (save_replay=1) the replay, so --resume
// continues exactly; save_replay=0 makes a small file for eval and watch (the shipped agents).
#include <deque>
#include <vector>

#include "pinball/rl/learner.hpp"
#include "pinball/rl/mlp.hpp"

namespace pinball {

class DqnAgent : public LearningAgent {
 public:
  explicit DqnAgent(const TableSpec& table);
  std::string name() const override { return "dqn"; }
  void configure() override;
  ActionSet action_set() const override { return actions_; }
  bool wants_state() const override { return true; }
  int act(const Observation& obs) override;
  int explore(const Observation& obs) override;
  void learn(const Observation& s, int a, double reward, int ticks, const Observation& next,
             bool terminal) override;
  void begin_ball() override;
  void end_ball() override;
  void save_state(BinaryWriter& w) const override;
  void load_state(BinaryReader& r) override;
  void set_compact(bool small) override;
  void fill_overlay(const Observation& obs, OverlayInfo& info) const override;

  // Q(s, .) in points (the network's output times reward_scale), one per action.
  std::vector<double> q_values(const Observation& obs) const;
  double epsilon() const;
  const Mlp& network() const { return net_; }
  Mlp& network() { return net_; }  // for the torch import and tests
  // Replaces the online and target networks (torch import): sizes must match.
  void set_network(const Mlp& net);
  std::size_t replay_size() const { return size_; }
  // Replay entry i (in the order stored): its action, scaled n-step reward and bootstrap
  // discount (0: none), and the first entry of its s and s' (for tests).
  struct Entry {
    int action = 0;
    double reward = 0, discount = 0;
    float s0 = 0, next0 = 0;
  };
  Entry replay_entry(std::size_t i) const;
  std::uint64_t decisions() const { return decisions_; }
  std::uint64_t transitions() const { return transitions_; }

 private:
  struct Pending {
    std::vector<float> s;
    int a = 0;
    double r = 0;
    int ticks = 0;
  };
  const float* state_of(const Observation& o) const;
  int greedy(const float* state) const;
  void emit(const std::vector<float>* bootstrap);  // the oldest pending transition
  void flush(const std::vector<float>* bootstrap);
  void update();
  void ensure_replay();

  TableSpec table_;
  int dim_ = 0;
  ActionSet actions_ = ActionSet::kPlayer;
  int n_actions_ = kPlayerActions;
  // Parameters, read once in configure().
  double gamma_ = 1, reward_scale_ = 100, huber_ = 1;
  int n_step_ = 3, batch_ = 64, train_every_ = 4, target_every_ = 2000;
  std::size_t capacity_ = 0, learn_start_ = 0;
  Schedule eps_{1, 0.05, 1000};
  bool configured_save_replay_ =
      true;                    // save_replay as configured (set_compact(false) returns to it)
  Schedule lr_{2.5e-4, 0, 0};  // balls 0: constant
  double explore_nudge_ = 0.05;
  bool save_replay_ = true;

  Mlp net_, target_;
  Adam adam_;
  // The replay, a ring of capacity_ transitions: s and s' (dim_ floats each), a, the scaled
  // n-step reward and the bootstrap discount (0: none).
  std::vector<float> rs_, rs2_, rr_, rd_;
  std::vector<std::int32_t> ra_;
  std::size_t size_ = 0, next_ = 0;
  std::uint64_t transitions_ = 0, decisions_ = 0;
  std::deque<Pending> pending_;
  std::vector<float> last_next_;
  bool last_next_valid_ = false;

  // Scratch (not state).
  mutable Mlp::Workspace ws_act_;
  Mlp::Workspace ws_train_, ws_target_;
  Mlp::Gradients grads_;
  MatrixF xb_, x2b_, q2_online_, q2_target_, dout_;
  mutable std::vector<float> scratch_state_, q_out_;
};

}  // namespace pinball
