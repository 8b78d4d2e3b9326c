// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Agents choose an action at each decision point from the environment's observation only.
#include <memory>
#include <string>
#include <vector>

#include "pinball/rl/environment.hpp"

namespace pinball {

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string name() const = 0;
  // The action to take at a decision point (greedy: no exploration, no learning).
  virtual int act(const Observation& obs) = 0;
  // The actions it chooses among (the paper's two unless it says otherwise), and whether it
  // reads Observation::state: every loop that runs an agent (Environment users, the front
  // end's AgentController) builds its observations and applies its actions accordingly.
  virtual ActionSet action_set() const { return ActionSet::kPaper; }
  virtual bool wants_state() const { return false; }
};

// Never flips: the calibration agent that should score (almost) nothing.
class DoNothingAgent : public Agent {
 public:
  std::string name() const override { return "do-nothing"; }
  int act(const Observation&) override { return kNoop; }
};

// The paper's Flail: flips both flippers at every decision point, that is, over and over
// whenever the ball is near the flippers.
class FlailAgent : public Agent {
 public:
  std::string name() const override { return "flail"; }
  int act(const Observation& obs) override { return obs.in_region ? kFlip : kNoop; }
};

// Names accepted by make_agent(), and a one-line description of each.
std::vector<std::string> agent_names();
std::string agent_description(const std::string& name);
// The names of the agents that learn (LearningAgent), in the same order, and as a list for
// messages ("q, directed-q, switched-q or tile-q").
std::vector<std::string> learning_agent_names();
std::string learning_agent_list();
// Builds an agent by name for the given table, applies "key=value" parameter settings and
// configures it. Throws UserError for an unknown name, key or value.
std::unique_ptr<Agent> make_agent(const std::string& name, const TableSpec& table,
                                  const std::vector<std::string>& settings = {});

}  // namespace pinball
