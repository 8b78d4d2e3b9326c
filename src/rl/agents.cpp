#include "pinball/core/check.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/cheat.hpp"
#include "pinball/rl/q_learning.hpp"
#include "pinball/rl/switched_q.hpp"
#include "pinball/rl/tile_q.hpp"

namespace pinball {

std::vector<std::string> agent_names() {
  return {"do-nothing", "flail", "cheat", "q", "directed-q", "switched-q", "tile-q"};
}

std::string agent_description(const std::string& name) {
  if (name == "do-nothing") return "never flips (calibration)";
  if (name == "flail") return "flips at every decision point near the flippers (calibration)";
  if (name == "cheat")
    return "knowledge engineering: strikes when the shot reaches a target, or to save the ball";
  if (name == "q")
    return "tabular one-step Q-learning, semi-MDP target, epsilon-greedy (Watkins 1989)";
  if (name == "directed-q")
    return "Q-learning whose exploration follows Cheat (some random exploration kept)";
  if (name == "switched-q")
    return "Singh-style Q-maps with a learning stochastic switch over the composite state";
  if (name == "tile-q") return "beyond 1996: Q-learning with tile coding (linear, generalising)";
  return "";
}

std::unique_ptr<Agent> make_agent(const std::string& name, const TableSpec& table,
                                  const std::vector<std::string>& settings) {
  std::unique_ptr<Agent> a;
  if (name == "do-nothing") a = std::make_unique<DoNothingAgent>();
  if (name == "flail") a = std::make_unique<FlailAgent>();
  if (name == "cheat") a = std::make_unique<CheatAgent>(table);
  if (name == "q") a = std::make_unique<QAgent>(table);
  if (name == "directed-q") a = std::make_unique<DirectedQAgent>(table);
  if (name == "switched-q") a = std::make_unique<SwitchedQAgent>(table);
  if (name == "tile-q") a = std::make_unique<TileQAgent>(table);
  if (!a) {
    std::string known;
    for (const auto& n : agent_names()) known += (known.empty() ? "" : ", ") + n;
    throw UserError("unknown agent '" + name + "' (known: " + known + ")");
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
