// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball agents`: every agent with its description and hyper-parameters.
#include <cstdio>

#include "commands.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/learner.hpp"

namespace pinball::app {

namespace {
int run_agents(const std::string& table_arg) {
  const TableSpec table = load_table(resolve_table(table_arg));
  for (const auto& name : agent_names()) {
    std::printf("%-11s %s\n", name.c_str(), agent_description(name).c_str());
    auto a = make_agent(name, table);
    if (auto* p = dynamic_cast<ParamAgent*>(a.get())) {
      for (const Param& q : p->params().all()) {
        std::printf("    %-16s = %-10g %s [%g, %g]%s\n", q.name.c_str(), q.value, q.help.c_str(),
                    q.lo, q.hi, q.integer ? ", integer" : "");
      }
    }
  }
  std::printf(
      "\nChange a parameter with --set key=value (train, eval); a trained agent keeps "
      "its own (see docs/agents.md).\n");
  return 0;
}
}  // namespace

void add_agents_command(CLI::App& app, Registry& registry) {
  auto table = std::make_shared<std::string>("single");
  auto* c = app.add_subcommand("agents", "List the agents and their hyper-parameters");
  c->add_option("--table", *table, "Table the defaults are shown for")->capture_default_str();
  registry.push_back(Command{c, [table] { return run_agents(*table); }});
}

}  // namespace pinball::app
