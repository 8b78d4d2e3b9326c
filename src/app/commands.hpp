#pragma once
// The pieces of the `pinball` command line. Each command lives in its own file and registers
// a CLI11 subcommand with the function that runs it; main.cpp parses and dispatches.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pinball/core/file.hpp"            // write_file_atomic, for every command
#include "pinball/physics/table_paths.hpp"  // resolve_table, shipped_table_paths
#include "pinball/view/chart.hpp"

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
void add_experiment_command(CLI::App& app, Registry& registry);
// Paired comparisons across experiment folders (cmd_experiment.cpp).
void add_paired_command(CLI::App& app, Registry& registry);
// The X11 front end (cmd_play.cpp): play at the keyboard, watch an agent, headless demo.
void add_play_command(CLI::App& app, Registry& registry);
void add_watch_command(CLI::App& app, Registry& registry);
void add_demo_command(CLI::App& app, Registry& registry);
// You against an agent on the same balls (cmd_play.cpp), and replays of a person's balls
// (cmd_replay.cpp).
void add_versus_command(CLI::App& app, Registry& registry);
void add_replay_command(CLI::App& app, Registry& registry);
// Long reliability run with per-step physics invariants and memory figures (cmd_soak.cpp).
void add_soak_command(CLI::App& app, Registry& registry);

// The command run when none is given (`pinball` alone): `pinball play` on the arcade table.
int run_default();
// The headless demo (`pinball demo`): Flail, 200 balls, single table, seed 1.
int run_demo();

// Reads a CSV of numbers whose first line starts with `header`; every data row must have at
// least `min_fields` finite numbers. Throws UserError("path:line: ...").
std::vector<std::vector<double>> read_numeric_csv(const std::string& path,
                                                  const std::string& header,
                                                  std::size_t min_fields);
// A learning-curve CSV (train --curve, or experiment's mean curve with its band) as a chart
// series named after the file's stem.
Series read_curve_csv(const std::string& path);
inline constexpr const char* kEvalCsvHeader = "balls,mean_score,std_score,ci95_low,ci95_high";

// Strict unsigned 64-bit seed; throws UserError naming the bad text.
std::uint64_t parse_seed(const std::string& text);

}  // namespace pinball::app
