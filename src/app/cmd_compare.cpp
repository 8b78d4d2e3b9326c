// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball compare`: mean score per ball, std, 95% CI and n for agents and for each person
// (from the scores file the front end writes; --player picks people), the balls left out of
// the people's figures and why, and the paired person - agent differences of versus matches;
// a table, JSON, and a bar chart (the paper's Figure 4).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "json.hpp"
#include "pinball/core/enum_names.hpp"
#include "pinball/core/file.hpp"
#include "pinball/core/stats.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/view/chart.hpp"

namespace pinball::app {

namespace {

struct CompareOptions {
  std::string table;  // empty: the table of the last person's ball recorded (single if none)
  std::int64_t balls = 2000;
  std::string seed = "1";
  std::vector<std::string> agents = {"do-nothing", "flail", "cheat"};
  std::vector<std::string> loads;  // NAME=FILE
  std::string scores;
  std::string plot;
  bool json = false;
  bool no_human = false;
  std::vector<std::string> players;  // --player: only these people (default: everyone)
  bool old_lines = false;            // count old-format lines (speed not recorded) too
};

struct Row {
  std::string name;
  RunningStats stats;
  std::string source;
  std::string kind = "agent";  // "person" for a row from the scores file
};

// What the scores file gives for one table: a row per person, what was left out and why,
// and the paired differences of each person against each agent they played in versus.
struct HumanFigures {
  std::vector<Row> rows;
  std::map<HumanUse, std::int64_t> left_out;  // by reason, for the selected people
  struct Paired {
    std::string person, agent;
    PairedDifference d;
  };
  std::vector<Paired> paired;
};

HumanFigures human_figures(const std::vector<ScoreRecord>& records, const TableSpec& table,
                           const CompareOptions& o) {
  HumanFigures h;
  const auto wanted = [&](const std::string& p) {
    return o.players.empty() || std::find(o.players.begin(), o.players.end(), p) != o.players.end();
  };
  std::map<std::string, RunningStats> per_player;
  // Versus: (game, ball) -> the person's and the agent's score of that ball.
  struct Pair {
    std::string person, agent;
    std::optional<std::int64_t> a, b;
  };
  std::map<std::pair<std::string, int>, Pair> balls;
  for (const ScoreRecord& r : records) {
    if (r.table != table.name) continue;
    HumanUse use = human_use(r, table.name, table.fingerprint());
    if (use == HumanUse::kSpeedUnknown && o.old_lines) use = HumanUse::kCounts;
    if (r.kind == PlayerKind::kAgent) {
      if (!r.game.empty() && r.ball > 0 && use != HumanUse::kOtherVersion) {
        Pair& p = balls[{r.game, r.ball}];
        p.agent = r.player;
        p.b = r.ball_score;
      }
      continue;
    }
    if (!wanted(r.player)) continue;
    if (use != HumanUse::kCounts) {
      ++h.left_out[use];
      continue;
    }
    per_player[r.player].add(static_cast<double>(r.ball_score));
    if (!r.game.empty() && r.ball > 0) {
      Pair& p = balls[{r.game, r.ball}];
      p.person = r.player;
      p.a = r.ball_score;
    }
  }
  for (const auto& [name, stats] : per_player) {
    Row row;
    row.name = name;
    row.stats = stats;
    row.kind = "person";
    h.rows.push_back(row);
  }
  std::map<std::pair<std::string, std::string>, std::pair<std::vector<double>, std::vector<double>>>
      pairs;
  for (const auto& [key, p] : balls) {
    if (!p.a || !p.b) continue;
    auto& v = pairs[{p.person, p.agent}];
    v.first.push_back(static_cast<double>(*p.a));
    v.second.push_back(static_cast<double>(*p.b));
  }
  for (const auto& [who, v] : pairs) {
    h.paired.push_back({who.first, who.second, paired_difference(v.first, v.second)});
  }
  return h;
}

const char* reason(HumanUse u) {
  // (A line of another table or an agent's is not "left out": it is not the people's here.)
  static constexpr auto kReasons = enum_names<HumanUse::kSpeedUnknown>(
      {"other", "other", "other",
       "played on another version of the table (its fingerprint differs)",
       "played at a speed other than 1x",
       "from old-format lines, whose speed was not recorded (--old-lines counts them)"});
  return kReasons[u];
}

// One JSON object: the rows, the people's balls left out by reason, the versus pairs.
void print_json(const std::vector<Row>& rows, const HumanFigures& human, const TableSpec& table,
                std::uint64_t seed, const CompareOptions& o) {
  std::string arr = "[";
  for (const Row& r : rows) {
    const double m = r.stats.mean(), h = r.stats.ci95_half_width();
    JsonObject j;
    j.add("name", r.name)
        .add("n", r.stats.count())
        .add("mean_score", m)
        .add("std_score", r.stats.stddev())
        .add_raw("ci95", "[" + json_number(m - h) + ", " + json_number(m + h) + "]")
        .add("source", r.source)
        .add("kind", r.kind);
    arr += (arr.size() > 1 ? ", " : "") + j.str();
  }
  arr += "]";
  std::string left = "{";
  for (const auto& [use, n] : human.left_out) {
    const char* key = use == HumanUse::kOtherSpeed     ? "other_speed"
                      : use == HumanUse::kSpeedUnknown ? "speed_not_recorded"
                                                       : "other_table_version";
    left += std::string(left.size() > 1 ? ", " : "") + "\"" + key + "\": " + std::to_string(n);
  }
  left += "}";
  std::string paired = "[";
  for (const auto& p : human.paired) {
    JsonObject j;
    j.add("person", p.person).add("agent", p.agent).add("n", p.d.n).add("mean_diff", p.d.mean_diff);
    if (p.d.has_ci) {
      j.add_raw("ci95", "[" + json_number(p.d.low()) + ", " + json_number(p.d.high()) + "]");
    }
    paired += (paired.size() > 1 ? ", " : "") + j.str();
  }
  paired += "]";
  JsonObject top;
  top.add("table", table.name)
      .add("seed", seed)
      .add("balls", o.balls)
      .add_raw("rows", arr)
      .add_raw("human_left_out", left)
      .add_raw("versus", paired);
  std::cout << top.str() << std::endl;
}

// The table of rows, then what was left out of the people's figures and the versus pairs.
void print_text(const std::vector<Row>& rows, const HumanFigures& human, const TableSpec& table,
                std::uint64_t seed, const CompareOptions& o) {
  std::printf("pinball compare: table '%s', %lld balls per agent, seed %llu\n", table.name.c_str(),
              static_cast<long long>(o.balls), static_cast<unsigned long long>(seed));
  std::printf("  %-14s %8s %10s %8s %21s  %s\n", "player", "n", "mean", "std", "95% CI", "source");
  for (const Row& r : rows) {
    if (r.stats.count() == 0) {
      std::printf("  %-14s %8d %10s %8s %21s  %s (no balls recorded on this table)\n",
                  r.name.c_str(), 0, "-", "-", "-", r.source.c_str());
      continue;
    }
    const double m = r.stats.mean(), h = r.stats.ci95_half_width();
    char ci[64];
    std::snprintf(ci, sizeof ci, "%.3f .. %.3f", m - h, m + h);
    std::printf("  %-14s %8lld %10.3f %8.3f %21s  %s%s\n", r.name.c_str(),
                static_cast<long long>(r.stats.count()), m, r.stats.stddev(), ci, r.source.c_str(),
                r.stats.count() < 10 ? " (few balls: a wide CI)" : "");
  }
  if (!o.no_human) {
    for (const auto& [use, n] : human.left_out) {
      std::printf("  left out of the people's figures: %lld ball%s %s\n", static_cast<long long>(n),
                  n == 1 ? "" : "s", reason(use));
    }
    for (const auto& p : human.paired) {
      if (p.d.has_ci) {
        std::printf(
            "  versus, on the same balls: %s - %s = %.3f per ball, 95%% CI %.3f .. %.3f "
            "(%lld balls%s)\n",
            p.person.c_str(), p.agent.c_str(), p.d.mean_diff, p.d.low(), p.d.high(),
            static_cast<long long>(p.d.n), p.d.n < 10 ? ": few balls, a wide CI" : "");
      } else {
        std::printf("  versus, on the same balls: %s - %s = %.3f on one ball (no CI)\n",
                    p.person.c_str(), p.agent.c_str(), p.d.mean_diff);
      }
    }
  }
}

// No --table: the table of the last ball a person (one of --player, if given) recorded, so
// that the first compare after `pinball play` finds its balls (issue 29, bug 2); single, the
// paper's Figure 4 table, when there is none.
std::optional<std::string> last_person_table(const std::vector<ScoreRecord>& records,
                                             const CompareOptions& o) {
  for (auto r = records.rbegin(); r != records.rend(); ++r) {
    if (r->kind != PlayerKind::kPerson || r->table.empty()) continue;
    if (!o.players.empty() &&
        std::find(o.players.begin(), o.players.end(), r->player) == o.players.end()) {
      continue;
    }
    return r->table;
  }
  return std::nullopt;
}

// --load NAME=FILE, by name.
std::map<std::string, std::string> load_files(const CompareOptions& o) {
  std::map<std::string, std::string> files;
  for (const auto& kv : o.loads) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
      throw UserError("--load '" + kv + "': expected NAME=FILE (e.g. q=q.agent)");
    }
    files[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return files;
}

// The people's rows (one named after --player, or "human", when none played the table).
std::vector<Row> person_rows(const HumanFigures& human, const std::string& path,
                             const CompareOptions& o) {
  std::vector<Row> rows;
  for (Row r : human.rows) {
    r.source = path;
    rows.push_back(r);
  }
  if (human.rows.empty()) {
    Row none;
    none.name = o.players.size() == 1 ? o.players[0] : "human";
    none.kind = "person";
    none.source = path;
    rows.push_back(none);
  }
  return rows;
}

// An agent's row: its --load file, else the agent by name (a learner only as shipped trained).
Row agent_row(const std::string& name, const std::map<std::string, std::string>& files,
              const TableSpec& table, const CompareOptions& o, std::uint64_t seed) {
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
    std::string shipped;
    agent = agent_by_name(name, table, {}, false, &shipped);
    if (shipped.empty() && dynamic_cast<LearningAgent*>(agent.get())) {
      throw UserError("agent '" + name + "' learns and none ships trained for '" + table.name +
                      "': give its trained file with --load " + name + "=FILE");
    }
    row.source = shipped.empty() ? "built in" : shipped;
  }
  const EvalResult r = evaluate(*agent, table, o.balls, seed);
  row.stats = r.stats;
  return row;
}

// --plot: the rows as a bar chart.
void write_compare_chart(const std::vector<Row>& rows, const TableSpec& table, std::uint64_t seed,
                         const CompareOptions& o) {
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

int run_compare(const CompareOptions& o) {
  const std::uint64_t seed = parse_seed(o.seed);
  std::vector<ScoreRecord> records;
  std::string path;
  if (!o.no_human) {
    path = o.scores.empty() ? default_scores_path() : o.scores;
    // A missing file is no games yet; one that exists but cannot be read is bad input.
    if (auto text = read_small_file_if_any(path, kMaxScoresBytes, "scores file")) {
      std::istringstream in(std::move(*text));
      records = read_scores(in, path, [&](const std::string& w) {
        std::fprintf(stderr, "pinball compare: warning: %s\n", w.c_str());
      });
    }
  }
  const std::optional<std::string> last = last_person_table(records, o);
  const TableSpec table = load_table(resolve_table(!o.table.empty() ? o.table
                                                   : last           ? *last
                                                                    : "single"));
  if (o.table.empty() && !o.json) {
    std::printf("pinball compare: no --table given: '%s', %s\n", table.name.c_str(),
                last ? "the table of the last person's ball recorded"
                     : "the paper's table (no person's ball is recorded)");
  }
  const std::map<std::string, std::string> files = load_files(o);
  std::vector<std::string> names = o.agents;
  for (const auto& [name, file] : files) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::vector<Row> rows;
  HumanFigures human;
  if (!o.no_human) {
    human = human_figures(records, table, o);
    rows = person_rows(human, path, o);
  }
  for (const std::string& name : names) rows.push_back(agent_row(name, files, table, o, seed));

  if (o.json) {
    print_json(rows, human, table, seed, o);
  } else {
    print_text(rows, human, table, seed, o);
  }
  if (!o.plot.empty()) write_compare_chart(rows, table, seed, o);
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Registry& registry) {
  const auto [c, o] =
      add_command<CompareOptions>(app, registry, "compare",
                                  "Mean score per ball of agents and of people (the "
                                  "scores file), with 95% CIs and a bar chart",
                                  run_compare);
  c->add_option("--table", o->table,
                "Table file or shipped table name (default: the table of the last person's ball "
                "in the scores file, else single)");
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
  c->add_flag("--no-human", o->no_human, "Leave the people out");
  c->add_option("--player", o->players,
                "Only this person's balls (repeatable); each person gets a line");
  c->add_flag("--old-lines", o->old_lines,
              "Count old-format lines of the scores file, whose speed was not recorded");
  c->add_option("--plot", o->plot, "Write a bar chart PNG here");
  c->add_flag("--json", o->json, "Print one JSON object on the last line");
}

}  // namespace pinball::app
