#include "pinball/rl/agent.hpp"

#include "pinball/core/check.hpp"

namespace pinball {

std::vector<std::string> agent_names() {
  return {"do-nothing", "flail"};
}

std::unique_ptr<Agent> make_agent(const std::string& name, const TableSpec&) {
  if (name == "do-nothing") return std::make_unique<DoNothingAgent>();
  if (name == "flail") return std::make_unique<FlailAgent>();
  std::string known;
  for (const auto& n : agent_names()) known += (known.empty() ? "" : ", ") + n;
  throw UserError("unknown agent '" + name + "' (known: " + known + ")");
}

}  // namespace pinball
