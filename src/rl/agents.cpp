// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/core/check.hpp"
#include "pinball/core/text.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/cheat.hpp"
#include "pinball/rl/dqn.hpp"
#include "pinball/rl/planner.hpp"
#include "pinball/rl/q_learning.hpp"
#include "pinball/rl/switched_q.hpp"
#include "pinball/rl/tile_q.hpp"

namespace pinball {

namespace {

// The one registry of built-in agents: every list, message and help text comes from it.
struct AgentKind {
  const char* name;
  const char* description;
  bool learns;  // a LearningAgent: train, --learn and --load apply
  std::unique_ptr<Agent> (*make)(const TableSpec&);
};

template <class A>
std::unique_ptr<Agent> make_plain(const TableSpec&) {
  return std::make_unique<A>();
}
template <class A>
std::unique_ptr<Agent> make_for_table(const TableSpec& t) {
  return std::make_unique<A>(t);
}

const AgentKind kAgents[] = {
    {"do-nothing", "never flips (calibration)", false, make_plain<DoNothingAgent>},
    {"flail", "flips at every decision point near the flippers (calibration)", false,
     make_plain<FlailAgent>},
    {"cheat", "knowledge engineering: strikes when the shot reaches a target, or to save the ball",
     false, make_for_table<CheatAgent>},
    {"planner",
     "the 'what is possible' line: tries each action in simulated futures from the exact "
     "snapshot, plays the best (slow)",
     false, make_for_table<PlannerAgent>},
    {"q", "tabular one-step Q-learning, semi-MDP target, epsilon-greedy (Watkins 1989)", true,
     make_for_table<QAgent>},
    {"directed-q", "Q-learning whose exploration follows Cheat (some random exploration kept)",
     true, make_for_table<DirectedQAgent>},
    {"switched-q", "Singh-style Q-maps with a learning stochastic switch over the composite state",
     true, make_for_table<SwitchedQAgent>},
    {"cq-l",
     "Singh's compositional Q-learning: Q-modules, a gate that learns which module predicts "
     "the composite values, and a bias module",
     true, make_for_table<CompositionalQAgent>},
    {"tile-q", "beyond 1996: Q-learning with tile coding (linear, generalising)", true,
     make_for_table<TileQAgent>},
    {"dqn",
     "beyond 1996: double DQN with n-step returns on the game's state vector, the player's "
     "actions (hold, release, nudge, plunge)",
     true, make_for_table<DqnAgent>},
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += names[k];
  }
  return out;
}

}  // namespace

std::vector<std::string> agent_names() {
  std::vector<std::string> out;
  for (const AgentKind& k : kAgents) out.emplace_back(k.name);
  return out;
}

std::vector<std::string> learning_agent_names() {
  std::vector<std::string> out;
  for (const AgentKind& k : kAgents) {
    if (k.learns) out.emplace_back(k.name);
  }
  return out;
}

std::string learning_agent_list() {
  return joined(learning_agent_names());
}

std::string agent_description(const std::string& name) {
  for (const AgentKind& k : kAgents) {
    if (name == k.name) return k.description;
  }
  return "";
}

std::unique_ptr<Agent> make_agent(const std::string& name, const TableSpec& table,
                                  const std::vector<std::string>& settings) {
  std::unique_ptr<Agent> a;
  for (const AgentKind& k : kAgents) {
    if (name == k.name) a = k.make(table);
  }
  if (!a) {
    // Every command that takes an agent's name comes here (eval, train, watch, versus,
    // compare, experiment, soak, the Python module): one message, with the tables' rule for
    // "did you mean" (nearest_name).
    const std::vector<std::string> names = agent_names();
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    const std::string near = nearest_name(name, names);
    throw UserError("unknown agent '" + name + "'" +
                    (near.empty() ? "" : "; did you mean " + near + "?") +
                    " (the agents: " + known + ")");
  }
  auto* p = dynamic_cast<ParamAgent*>(a.get());
  if (!p && !settings.empty()) throw UserError("agent '" + name + "' has no parameters to --set");
  if (p) {
    for (const auto& kv : settings) p->params().set_from_string(kv);
    p->configure();
  }
  return a;
}

}  // namespace pinball
