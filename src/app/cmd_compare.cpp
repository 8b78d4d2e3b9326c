// `pinball compare`: mean score per ball, std, 95% CI and n for agents and for Human (from the
// scores file the front end writes); a table, JSON, and a bar chart (the paper's Figure 4).
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "json.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/view/chart.hpp"

namespace pinball::app {

namespace {

struct CompareOptions {
  std::string table = "single";
  std::int64_t balls = 2000;
  std::string seed = "1";
  std::vector<std::string> agents = {"do-nothing", "flail", "cheat"};
  std::vector<std::string> loads;  // NAME=FILE
  std::string scores;
  std::string plot;
  bool json = false;
  bool no_human = false;
};

struct Row {
  std::string name;
  RunningStats stats;
  std::string source;
};

int run_compare(const CompareOptions& o) {
  const std::uint64_t seed = parse_seed(o.seed);
  const TableSpec table = load_table(resolve_table(o.table));
  std::map<std::string, std::string> files;
  for (const auto& kv : o.loads) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
      throw UserError("--load '" + kv + "': expected NAME=FILE (e.g. q=q.agent)");
    }
    files[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  std::vector<std::string> names = o.agents;
  for (const auto& [name, file] : files) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::vector<Row> rows;
  if (!o.no_human) {
    const std::string path = o.scores.empty() ? default_scores_path() : o.scores;
    // A missing file is no games yet; one that exists but cannot be read is bad input.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      if (!S_ISREG(st.st_mode)) throw UserError(path + ": the scores file is not a regular file");
      if (!std::ifstream(path)) {
        throw UserError(path + ": cannot read the scores file: " + std::strerror(errno));
      }
    }
    Row h;
    h.name = "human";
    int skipped = 0;
    for (const ScoreRecord& r : read_scores(path, [&](const std::string& w) {
           ++skipped;
           std::fprintf(stderr, "pinball compare: warning: %s\n", w.c_str());
         })) {
      if (r.table == table.name) h.stats.add(static_cast<double>(r.ball_score));
    }
    h.source = path;
    rows.push_back(h);
  }
  for (const std::string& name : names) {
    std::unique_ptr<Agent> agent;
    Row row;
    row.name = name;
    if (auto it = files.find(name); it != files.end()) {
      // NAME may be an agent kind (q) or any label (q-30k) for a file of any learner.
      const bool is_kind =
          std::find(agent_names().begin(), agent_names().end(), name) != agent_names().end();
      agent = load_agent(it->second, table, is_kind ? name : "").agent;
      row.source = it->second;
    } else {
      agent = make_agent(name, table);
      if (dynamic_cast<LearningAgent*>(agent.get())) {
        throw UserError("agent '" + name + "' learns: give its trained file with --load " + name +
                        "=FILE");
      }
      row.source = "built in";
    }
    const EvalResult r = evaluate(*agent, table, o.balls, seed);
    row.stats = r.stats;
    rows.push_back(row);
  }

  if (o.json) {
    std::string arr = "[";
    for (const Row& r : rows) {
      const double m = r.stats.mean(), h = r.stats.ci95_half_width();
      JsonObject j;
      j.add("name", r.name)
          .add("n", r.stats.count())
          .add("mean_score", m)
          .add("std_score", r.stats.stddev())
          .add_raw("ci95", "[" + json_number(m - h) + ", " + json_number(m + h) + "]")
          .add("source", r.source);
      arr += (arr.size() > 1 ? ", " : "") + j.str();
    }
    arr += "]";
    JsonObject top;
    top.add("table", table.name).add("seed", seed).add("balls", o.balls).add_raw("rows", arr);
    std::cout << top.str() << std::endl;
  } else {
    std::printf("pinball compare: table '%s', %lld balls per agent, seed %llu\n",
                table.name.c_str(), static_cast<long long>(o.balls),
                static_cast<unsigned long long>(seed));
    std::printf("  %-14s %8s %10s %8s %21s  %s\n", "player", "n", "mean", "std", "95% CI",
                "source");
    for (const Row& r : rows) {
      if (r.stats.count() == 0) {
        std::printf("  %-14s %8d %10s %8s %21s  %s (no balls recorded on this table)\n",
                    r.name.c_str(), 0, "-", "-", "-", r.source.c_str());
        continue;
      }
      const double m = r.stats.mean(), h = r.stats.ci95_half_width();
      char ci[64];
      std::snprintf(ci, sizeof ci, "%.3f .. %.3f", m - h, m + h);
      std::printf("  %-14s %8lld %10.3f %8.3f %21s  %s\n", r.name.c_str(),
                  static_cast<long long>(r.stats.count()), m, r.stats.stddev(), ci,
                  r.source.c_str());
    }
  }
  if (!o.plot.empty()) {
    BarChart c;
    c.title = "Mean score per ball on table '" + table.name + "'";
    c.y_label = "mean score per ball (95% CI)";
    for (const Row& r : rows) {
      const double m = r.stats.mean(), h = r.stats.ci95_half_width();
      c.bars.push_back(Bar{r.name, m, m - h, m + h, static_cast<long long>(r.stats.count())});
    }
    c.note = "agents: " + std::to_string(o.balls) + " balls each, seed " + std::to_string(seed) +
             (o.no_human ? "" : "; human: balls recorded in the scores file");
    write_bar_chart_png(c, o.plot);
    if (!o.json) std::printf("  chart: %s\n", o.plot.c_str());
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<CompareOptions>();
  auto* c = app.add_subcommand("compare",
                               "Mean score per ball of agents and of people (the "
                               "scores file), with 95% CIs and a bar chart");
  c->add_option("--table", o->table, "Table file or shipped table name")->capture_default_str();
  c->add_option("--balls", o->balls, "Balls per agent")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  c->add_option("--seed", o->seed, "Random seed for the agents' balls")->capture_default_str();
  c->add_option("--agents", o->agents, "Built-in agents to include (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--load", o->loads, "NAME=FILE: a trained agent file (repeatable)");
  c->add_option("--scores", o->scores,
                "Human scores file (default: $XDG_DATA_HOME/pinball/scores.csv)");
  c->add_flag("--no-human", o->no_human, "Leave Human out");
  c->add_option("--plot", o->plot, "Write a bar chart PNG here");
  c->add_flag("--json", o->json, "Print one JSON object on the last line");
  registry.push_back(Command{c, [o] { return run_compare(*o); }});
}

}  // namespace pinball::app
