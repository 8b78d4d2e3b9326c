#pragma once
// The pieces of the `pinball` command line. Each command lives in its own file and registers
// a CLI11 subcommand with the function that runs it; main.cpp parses and dispatches.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pinball::app {

inline constexpr int kExitUsage = 2;  // bad input: arguments, files

struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};
using Registry = std::vector<Command>;

void add_eval_command(CLI::App& app, Registry& registry);
void add_check_table_command(CLI::App& app, Registry& registry);
void add_train_command(CLI::App& app, Registry& registry);
void add_agents_command(CLI::App& app, Registry& registry);
void add_plot_command(CLI::App& app, Registry& registry);
void add_compare_command(CLI::App& app, Registry& registry);
// The X11 front end (cmd_play.cpp): play at the keyboard, watch an agent, headless demo.
void add_play_command(CLI::App& app, Registry& registry);
void add_watch_command(CLI::App& app, Registry& registry);
void add_demo_command(CLI::App& app, Registry& registry);

// The command run when none is given (`pinball` alone): `pinball play` on the single table.
int run_default();
// The headless demo (`pinball demo`): Flail, 200 balls, single table, seed 1.
int run_demo();

// A table argument is a path, or the name of a shipped table ("single", "composite").
std::string resolve_table(const std::string& arg);
// Strict unsigned 64-bit seed; throws UserError naming the bad text.
std::uint64_t parse_seed(const std::string& text);

}  // namespace pinball::app
