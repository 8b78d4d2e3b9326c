// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball experiment`: a whole figure, agents x seeds x balls, as plain child processes
// (`pinball train` then `pinball eval`), several at a time; then one aggregate across seeds.
// A half-finished folder resumes; a finished one is only re-aggregated.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>

#include "commands.hpp"
#include "json.hpp"
#include "pinball/core/stats.hpp"
#include "pinball/core/stop_signals.hpp"
#include "pinball/core/text.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/learner.hpp"
#include "pinball/rl/train.hpp"

namespace pinball::app {

namespace {

namespace fs = std::filesystem;

struct ExperimentOptions {
  std::string figure;
  std::string table;
  std::vector<std::string> agents;
  std::string seeds;
  std::int64_t balls = 0;
  std::int64_t block = 0;
  std::int64_t eval_balls = 2000;
  std::string out;
  int jobs = 0;
  std::vector<std::string> settings;  // AGENT:key=value
  bool dry_run = false;
  bool aggregate_only = false;
  std::int64_t greedy_every = 0;  // 0: no greedy curves
  std::int64_t greedy_balls = 1000;
  int bootstrap = 10000;         // resamples for every bootstrap interval
  std::uint64_t stats_seed = 1;  // their seed
  double progress_every = 60;    // seconds between progress lines when stderr is no terminal
};

struct Run {
  std::string agent;
  std::uint64_t seed = 0;
  fs::path dir;
  bool learner = false;
};

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto dash = part.find('-');
    if (dash != std::string::npos && dash > 0) {
      const std::uint64_t a = parse_seed(part.substr(0, dash)),
                          b = parse_seed(part.substr(dash + 1));
      if (b < a || b - a > 10000)
        throw UserError("--seeds '" + part + "': expected a range like 1-5");
      for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    } else {
      seeds.push_back(parse_seed(part));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(seeds.begin(), seeds.end());
  if (std::adjacent_find(seeds.begin(), seeds.end()) != seeds.end()) {
    throw UserError("--seeds '" + text + "' repeats a seed");
  }
  return seeds;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("pinball") : p.string();
}

// The key=value settings for run r: AGENT:key=value for that agent, all:key=value for
// learners.
std::vector<std::string> settings_list(const Run& r, const ExperimentOptions& o) {
  std::vector<std::string> out;
  for (const auto& s : o.settings) {
    const auto colon = s.find(':');
    const std::string who = s.substr(0, colon);
    if (who == r.agent || (who == "all" && r.learner)) out.push_back(s.substr(colon + 1));
  }
  return out;
}

// The same as --set options.
std::string settings_for(const Run& r, const ExperimentOptions& o) {
  std::string out;
  for (const auto& s : settings_list(r, o)) out += " --set " + quote(s);
  return out;
}

// Every parameter of the agent made with these settings ("none" for an agent without any), for
// the table of fingerprint `fp` (as run.txt writes it).
// Made once per agent and settings: some agents take seconds to build (their tables).
std::string parameters_text(const std::string& name, const TableSpec& table, const std::string& fp,
                            const std::vector<std::string>& settings) {
  static std::map<std::string, std::string> made;
  std::string key = name + "\n" + fp;
  for (const std::string& s : settings) key += "\n" + s;
  auto it = made.find(key);
  if (it == made.end()) {
    const auto agent = make_agent(name, table, settings);
    const auto* p = dynamic_cast<const ParamAgent*>(agent.get());
    it =
        made.emplace(key, p && !p->params().all().empty() ? p->params().serialize() : "none").first;
  }
  return it->second;
}

// What a run is made with. The first line, what must agree for a folder to be resumed or
// paired: the options. The second: the table's fingerprint and every parameter of the agent
// as the build resolves it (defaults included), so that a table edited under the same name or
// a build with other defaults is refused too. (Folders made before the second line existed
// have only the first; check_recorded then compares that alone.)
std::string run_description(const Run& r, const ExperimentOptions& o, const TableSpec& table) {
  std::string d = "agent " + r.agent + ", table " + table.name + ", seed " + std::to_string(r.seed);
  if (r.learner) {
    d += ", balls " + std::to_string(o.balls) + ", block " + std::to_string(o.block);
  }
  d += ", eval balls " + std::to_string(o.eval_balls) + ", settings:" + settings_for(r, o);
  // Only when on, so that a folder made before greedy curves existed still matches.
  if (r.learner && o.greedy_every > 0) {
    d += ", greedy every " + std::to_string(o.greedy_every) + " balls over " +
         std::to_string(o.greedy_balls) + " held-out balls";
  }
  const std::string fp = hex64(table.fingerprint());
  return d + "\ntable fingerprint " + fp +
         ", parameters: " + parameters_text(r.agent, table, fp, settings_list(r, o)) + "\n";
}

// The shell command that performs one run: train (learners) then eval, every output into
// the run's folder. Evaluation uses seed 1,000,000 + S: balls the agent never trained on.
std::string run_command(const Run& r, const ExperimentOptions& o, const std::string& table,
                        const std::string& exe) {
  const std::string d = r.dir.string();
  std::string cmd;
  if (r.learner) {
    cmd += quote(exe) + " train --agent " + r.agent + " --table " + quote(table) + " --balls " +
           std::to_string(o.balls) + " --seed " + std::to_string(r.seed) + " --block " +
           std::to_string(o.block) + " --save " + quote(d + "/agent.agent") + " --curve " +
           quote(d + "/curve.csv");
    cmd += settings_for(r, o);
    if (o.greedy_every > 0) {
      cmd += " --greedy-every " + std::to_string(o.greedy_every) + " --greedy-balls " +
             std::to_string(o.greedy_balls) + " --greedy-curve " + quote(d + "/greedy.csv");
    }
    if (fs::exists(r.dir / "agent.agent")) cmd += " --resume";
    cmd += " && ";
    cmd += quote(exe) + " eval --load " + quote(d + "/agent.agent");
  } else {
    cmd += quote(exe) + " eval --agent " + r.agent + settings_for(r, o);
  }
  cmd += " --table " + quote(table) + " --balls " + std::to_string(o.eval_balls) + " --seed " +
         std::to_string(1000000 + r.seed) + " --summary " + quote(d + "/summary.json") +
         " --summary-csv " + quote(d + "/eval.csv");
  return cmd;
}

// run_command with its output into the run's log.txt, as every run is started (run_all and
// each --dry-run line).
std::string logged_command(const Run& r, const ExperimentOptions& o, const std::string& table,
                           const std::string& exe) {
  return "(" + run_command(r, o, table, exe) + ") > " + quote((r.dir / "log.txt").string()) +
         " 2>&1";
}

void apply_figure(ExperimentOptions& o) {
  auto set = [](auto& field, const auto& value, bool given) {
    if (!given) field = value;
  };
  if (o.figure.empty()) return;
  if (o.figure == "4") {
    set(o.table, std::string("single"), !o.table.empty());
    set(o.agents, std::vector<std::string>{"do-nothing", "flail", "cheat"}, !o.agents.empty());
    set(o.balls, std::int64_t{0}, o.balls > 0);
  } else if (o.figure == "5") {
    set(o.table, std::string("single"), !o.table.empty());
    set(o.agents, std::vector<std::string>{"q", "directed-q"}, !o.agents.empty());
    set(o.balls, std::int64_t{30000}, o.balls > 0);
  } else if (o.figure == "6") {
    set(o.table, std::string("composite"), !o.table.empty());
    set(o.agents, std::vector<std::string>{"q", "switched-q"}, !o.agents.empty());
    set(o.balls, std::int64_t{100000}, o.balls > 0);
  } else {
    throw UserError("--figure " + o.figure + ": the paper's figures are 4, 5 and 6");
  }
  if (o.seeds.empty()) o.seeds = "1-5";
}

// Mean and 95% t interval across seeds of one value per seed (curve_mean.csv and the
// aggregate's t columns, as before the bootstrap).
struct Across {
  double mean = 0, lo = 0, hi = 0, sd = 0;
  std::int64_t n = 0;
};
Across across(const std::vector<double>& v) {
  RunningStats s;
  for (double x : v) s.add(x);
  const double h = s.ci95_half_width();
  return Across{s.mean(), s.mean() - h, s.mean() + h, s.stddev(), s.count()};
}

std::string fmt17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

// Two decimals, for the Markdown tables (final.md, comparisons.md) the docs take verbatim.
std::string fmt2(double x, bool sign = false) {
  char buf[40];
  std::snprintf(buf, sizeof buf, sign ? "%+.2f" : "%.2f", x);
  return buf;
}
std::string fmt_ci(const Interval& i, bool sign = false) {
  return fmt2(i.point, sign) + " [" + fmt2(i.lo) + ", " + fmt2(i.hi) + "]";
}

// Across seeds, one task: the mean and the IQM with their stratified bootstrap intervals.
struct Robust {
  Interval mean, iqm;
  Across t;
};
Robust robust(const std::vector<double>& per_seed, const BootstrapOptions& b) {
  return Robust{bootstrap_mean({per_seed}, b), bootstrap_iqm({per_seed}, b), across(per_seed)};
}

using Rows = std::vector<std::vector<double>>;

// What one agent's runs left in their folders.
struct AgentRuns {
  std::string agent;
  bool learner = false;
  std::vector<std::uint64_t> seeds;
  std::vector<double> finals;  // greedy mean over the eval balls, per seed
  std::vector<Rows> curves;    // behaviour curve per seed: balls, mean_score
  std::vector<Rows> greedy;    // greedy curve per seed: balls, greedy mean, held-out balls
};

std::vector<AgentRuns> read_runs(const std::vector<Run>& runs, bool greedy) {
  std::vector<AgentRuns> out;
  for (const Run& r : runs) {
    if (out.empty() || out.back().agent != r.agent) {
      out.emplace_back();
      out.back().agent = r.agent;
      out.back().learner = r.learner;
    }
    AgentRuns& a = out.back();
    const auto ev = read_numeric_csv((r.dir / "eval.csv").string(), kEvalCsvHeader, 2);
    if (ev.empty()) throw UserError((r.dir / "eval.csv").string() + ": no data row");
    a.seeds.push_back(r.seed);
    a.finals.push_back(ev[0][1]);
    if (!r.learner) continue;
    a.curves.push_back(read_numeric_csv((r.dir / "curve.csv").string(), "balls,mean_score", 2));
    if (greedy) {
      a.greedy.push_back(read_numeric_csv((r.dir / "greedy.csv").string(),
                                          "balls,greedy_mean_score,held_out_balls", 3));
    }
  }
  return out;
}

// A curve across seeds: the points all seeds reached, with bootstrap bands; appended to the
// chart and to the CSV beside it.
void add_band(const std::string& agent, const std::vector<Rows>& per_seed,
              const BootstrapOptions& b, LineChart& chart, std::string& csv) {
  if (per_seed.empty()) return;
  std::size_t n = per_seed[0].size();
  for (const auto& c : per_seed) n = std::min(n, c.size());
  Series s;
  s.name = agent;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> v;
    for (const auto& c : per_seed) v.push_back(c[i][1]);
    const Robust r = robust(v, b);
    const double x = per_seed[0][i][0];
    csv += agent + "," + fmt17(x) + "," + std::to_string(v.size()) + "," + fmt17(r.mean.point) +
           "," + fmt17(r.mean.lo) + "," + fmt17(r.mean.hi) + "," + fmt17(r.iqm.point) + "," +
           fmt17(r.iqm.lo) + "," + fmt17(r.iqm.hi) + "\n";
    s.x.push_back(x);
    s.y.push_back(r.mean.point);
    s.lo.push_back(r.mean.lo);
    s.hi.push_back(r.mean.hi);
  }
  chart.series.push_back(std::move(s));
}

constexpr const char* kBandHeader =
    "agent,balls,seeds,mean,mean_ci95_low,mean_ci95_high,iqm,iqm_ci95_low,iqm_ci95_high\n";

// The behaviour curves (and each agent's curve_mean.csv, with its t band as before), and the
// greedy curves when there are some: PNGs with their data beside them.
void write_curves(const ExperimentOptions& o, const std::vector<AgentRuns>& agents,
                  const TableSpec& table, const BootstrapOptions& b) {
  const fs::path out(o.out);
  LineChart curves, greedy;
  curves.title = "Behaviour curves on table '" + table.name + "' (mean of " +
                 std::to_string(agents.front().finals.size()) + " seeds, 95% bootstrap band)";
  curves.x_label = greedy.x_label = "balls played";
  curves.y_label = "mean score per ball (block of " + std::to_string(o.block) + ")";
  greedy.title = "Greedy policy on the held-out balls, table '" + table.name + "' (mean of " +
                 std::to_string(agents.front().finals.size()) + " seeds, 95% bootstrap band)";
  greedy.y_label =
      "greedy mean score per ball (" + std::to_string(o.greedy_balls) + " held-out balls)";
  std::string curves_csv = kBandHeader, greedy_csv = kBandHeader;
  for (const AgentRuns& a : agents) {
    if (a.curves.empty()) continue;
    add_band(a.agent, a.curves, b, curves, curves_csv);
    add_band(a.agent, a.greedy, b, greedy, greedy_csv);
    std::size_t n = a.curves[0].size();
    for (const auto& c : a.curves) n = std::min(n, c.size());
    std::string csv = "balls,mean_score,ci95_low,ci95_high\n";
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> v;
      for (const auto& c : a.curves) v.push_back(c[i][1]);
      const Across t = across(v);
      csv += fmt17(a.curves[0][i][0]) + "," + fmt17(t.mean) + "," + fmt17(t.lo) + "," +
             fmt17(t.hi) + "\n";
    }
    write_file_atomic((out / a.agent / "curve_mean.csv").string(), csv);
  }
  if (!curves.series.empty()) {
    write_line_chart_png(curves, (out / "curves.png").string());
    write_file_atomic((out / "curves.csv").string(), curves_csv);
  }
  if (!greedy.series.empty()) {
    write_line_chart_png(greedy, (out / "greedy.png").string());
    write_file_atomic((out / "greedy.csv").string(), greedy_csv);
  }
}

// The final greedy scores per agent: aggregate.{csv,json} and final.png with final.csv.
std::string write_finals(const ExperimentOptions& o, const std::vector<AgentRuns>& agents,
                         const TableSpec& table, const BootstrapOptions& b) {
  std::string agg_csv =
      "agent,seeds,eval_balls_per_seed,mean_score,ci95_low,ci95_high,sd_across_seeds,"
      "final_training_block_mean,boot_ci95_low,boot_ci95_high,iqm,iqm_ci95_low,iqm_ci95_high\n";
  std::string final_csv =
      "agent,seeds,eval_balls_per_seed,mean,mean_ci95_low,mean_ci95_high,"
      "iqm,iqm_ci95_low,iqm_ci95_high\n";
  std::string rows_json;
  std::string md =
      "| agent | seeds | mean [95% bootstrap CI] | IQM [95% bootstrap CI] | per seed |\n"
      "|---|---|---|---|---|\n";
  BarChart bars;
  bars.title = "Greedy mean score per ball on table '" + table.name + "'";
  bars.y_label = "mean score per ball (95% bootstrap CI across seeds)";
  bars.note = std::to_string(o.eval_balls) + " evaluation balls per seed; seeds " + o.seeds;
  std::printf("\n  %-12s %5s %9s %21s %9s %21s\n", "agent", "seeds", "mean", "95% bootstrap CI",
              "IQM", "95% bootstrap CI");
  for (const AgentRuns& a : agents) {
    const Robust f = robust(a.finals, b);
    double final_block = 0;
    if (!a.curves.empty()) {
      std::size_t n = a.curves[0].size();
      for (const auto& c : a.curves) n = std::min(n, c.size());
      std::vector<double> v;
      for (const auto& c : a.curves) v.push_back(n > 0 ? c[n - 1][1] : 0.0);
      if (n > 0) final_block = across(v).mean;
    }
    const std::string n_seeds = std::to_string(f.t.n), eb = std::to_string(o.eval_balls);
    agg_csv += a.agent + "," + n_seeds + "," + eb + "," + fmt17(f.t.mean) + "," + fmt17(f.t.lo) +
               "," + fmt17(f.t.hi) + "," + fmt17(f.t.sd) + "," + fmt17(final_block) + "," +
               fmt17(f.mean.lo) + "," + fmt17(f.mean.hi) + "," + fmt17(f.iqm.point) + "," +
               fmt17(f.iqm.lo) + "," + fmt17(f.iqm.hi) + "\n";
    final_csv += a.agent + "," + n_seeds + "," + eb + "," + fmt17(f.mean.point) + "," +
                 fmt17(f.mean.lo) + "," + fmt17(f.mean.hi) + "," + fmt17(f.iqm.point) + "," +
                 fmt17(f.iqm.lo) + "," + fmt17(f.iqm.hi) + "\n";
    std::string seeds_json = "[";
    for (std::size_t i = 0; i < a.finals.size(); ++i)
      seeds_json += (i ? ", " : "") + json_number(a.finals[i]);
    seeds_json += "]";
    auto pair = [](double lo, double hi) {
      return "[" + json_number(lo) + ", " + json_number(hi) + "]";
    };
    JsonObject j;
    j.add("agent", a.agent)
        .add("seeds", f.t.n)
        .add("eval_balls_per_seed", o.eval_balls)
        .add("mean_score", f.t.mean)
        .add_raw("ci95", pair(f.t.lo, f.t.hi))
        .add_raw("ci95_bootstrap", pair(f.mean.lo, f.mean.hi))
        .add("iqm", f.iqm.point)
        .add_raw("iqm_ci95_bootstrap", pair(f.iqm.lo, f.iqm.hi))
        .add("sd_across_seeds", f.t.sd)
        .add_raw("per_seed_mean_scores", seeds_json);
    if (!a.curves.empty()) j.add("final_training_block_mean", final_block);
    rows_json += (rows_json.empty() ? "" : ",\n  ") + j.str();
    std::string per_seed;
    for (double x : a.finals) per_seed += (per_seed.empty() ? "" : " ") + fmt2(x);
    md += "| " + a.agent + " | " + n_seeds + " | " + fmt_ci(f.mean) + " | " + fmt_ci(f.iqm) +
          " | " + per_seed + " |\n";
    bars.bars.push_back(Bar{a.agent, f.mean.point, f.mean.lo, f.mean.hi, f.t.n * o.eval_balls});
    std::printf("  %-12s %5lld %9.3f %9.3f .. %-9.3f %9.3f %9.3f .. %-9.3f\n", a.agent.c_str(),
                static_cast<long long>(f.t.n), f.mean.point, f.mean.lo, f.mean.hi, f.iqm.point,
                f.iqm.lo, f.iqm.hi);
  }
  write_file_atomic((fs::path(o.out) / "aggregate.csv").string(), agg_csv);
  write_file_atomic((fs::path(o.out) / "final.csv").string(), final_csv);
  write_file_atomic((fs::path(o.out) / "final.md").string(), md);
  write_bar_chart_png(bars, (fs::path(o.out) / "final.png").string());
  return rows_json;
}

// The final greedy point of each seed's greedy curve (the held-out balls after the last ball).
std::vector<double> final_greedy(const AgentRuns& a) {
  std::vector<double> v;
  for (const Rows& g : a.greedy) v.push_back(g.empty() ? 0.0 : g.back()[1]);
  return v;
}

constexpr const char* kComparisonsCsvHeader =
    "a,b,scores,pairs,mean_a,mean_b,diff,diff_ci95_low,diff_ci95_high,p_a_better,"
    "p_ci95_low,p_ci95_high\n";
constexpr const char* kComparisonsMdHeader =
    "| a - b | scores | pairs | paired difference [95% bootstrap CI] | P(a > b) [95% CI] |\n"
    "|---|---|---|---|---|\n";

// What a set of paired comparisons writes: comparisons.csv, .md and the JSON entries.
struct ComparisonRows {
  std::string csv = kComparisonsCsvHeader, md = kComparisonsMdHeader, json;
};

// One pair of agents, seed by seed (a.seeds == c.seeds), named `name_a` - `name_c`: the
// paired difference of the final greedy scores with its bootstrap interval and the
// probability of improvement, on the eval balls and, when both have greedy curves, on the
// held-out balls. The one rule for `experiment`'s comparisons and `pinball paired`.
void compare_pair(const std::string& name_a, const AgentRuns& a, const std::string& name_c,
                  const AgentRuns& c, const BootstrapOptions& b, ComparisonRows& out) {
  std::vector<std::pair<std::string, std::pair<std::vector<double>, std::vector<double>>>> sets;
  sets.push_back({"eval", {a.finals, c.finals}});
  if (!a.greedy.empty() && !c.greedy.empty())
    sets.push_back({"held-out", {final_greedy(a), final_greedy(c)}});
  for (const auto& [what, v] : sets) {
    const Interval d = paired_bootstrap_difference({v.first}, {v.second}, b);
    const Interval p = probability_of_improvement_ci({v.first}, {v.second}, b);
    out.csv += name_a + "," + name_c + "," + what + "," + std::to_string(v.first.size()) + "," +
               fmt17(mean_of(v.first)) + "," + fmt17(mean_of(v.second)) + "," + fmt17(d.point) +
               "," + fmt17(d.lo) + "," + fmt17(d.hi) + "," + fmt17(p.point) + "," + fmt17(p.lo) +
               "," + fmt17(p.hi) + "\n";
    JsonObject e;
    e.add("a", name_a)
        .add("b", name_c)
        .add("scores", what)
        .add("pairs", static_cast<std::int64_t>(v.first.size()))
        .add("diff", d.point)
        .add_raw("diff_ci95", "[" + json_number(d.lo) + ", " + json_number(d.hi) + "]")
        .add("p_a_better", p.point)
        .add_raw("p_ci95", "[" + json_number(p.lo) + ", " + json_number(p.hi) + "]");
    out.json += (out.json.empty() ? "" : ",\n  ") + e.str();
    out.md += "| " + name_a + " - " + name_c + " | " + what + " | " +
              std::to_string(v.first.size()) + " | " + fmt_ci(d, true) + " | " + fmt_ci(p) + " |\n";
    std::printf(
        "  %s - %s (%s balls): %+.3f per ball, 95%% CI %.3f .. %.3f; "
        "P(%s > %s) = %.2f [%.2f, %.2f]\n",
        name_a.c_str(), name_c.c_str(), what.c_str(), d.point, d.lo, d.hi, name_a.c_str(),
        name_c.c_str(), p.point, p.lo, p.hi);
  }
}

// Paired comparisons of every later agent with every earlier one, on the final greedy scores.
std::string write_comparisons(const ExperimentOptions& o, const std::vector<AgentRuns>& agents,
                              const BootstrapOptions& b) {
  ComparisonRows rows;
  if (agents.size() > 1) std::printf("\n  paired by seed (a - b), and P(a > b):\n");
  for (std::size_t j = 1; j < agents.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const AgentRuns &a = agents[j], &c = agents[i];
      if (a.seeds != c.seeds) continue;  // every agent runs every seed: never skipped
      compare_pair(a.agent, a, c.agent, c, b, rows);
    }
  }
  write_file_atomic((fs::path(o.out) / "comparisons.csv").string(), rows.csv);
  write_file_atomic((fs::path(o.out) / "comparisons.md").string(), rows.md);
  return rows.json;
}

void aggregate(const ExperimentOptions& o, const std::vector<Run>& runs, const TableSpec& table) {
  BootstrapOptions b;
  b.resamples = o.bootstrap;
  b.seed = o.stats_seed;
  const std::vector<AgentRuns> agents = read_runs(runs, o.greedy_every > 0);
  std::printf("\n  statistics across seeds: stratified bootstrap, %d resamples, seed %llu\n",
              b.resamples, static_cast<unsigned long long>(b.seed));
  write_curves(o, agents, table, b);
  const std::string rows_json = write_finals(o, agents, table, b);
  const std::string comparisons_json = write_comparisons(o, agents, b);
  JsonObject top;
  top.add("table", table.name)
      .add("balls", o.balls)
      .add("block", o.block)
      .add("seeds", o.seeds)
      .add("bootstrap_resamples", static_cast<std::int64_t>(b.resamples))
      .add("bootstrap_seed", b.seed);
  if (o.greedy_every > 0) {
    top.add("greedy_every", o.greedy_every)
        .add("greedy_balls", o.greedy_balls)
        .add("held_out_seed", kHeldOutSeed);
  }
  top.add_raw("agents", "[\n  " + rows_json + "\n]")
      .add_raw("comparisons", "[\n  " + comparisons_json + "\n]");
  write_file_atomic((fs::path(o.out) / "aggregate.json").string(), top.str() + "\n");
  std::printf("  wrote %s/aggregate.{csv,json}, final.{png,csv,md}, comparisons.{csv,md}%s%s\n",
              o.out.c_str(), agents.front().curves.empty() ? "" : ", curves.{png,csv}",
              o.greedy_every > 0 ? ", greedy.{png,csv}" : "");
}

// Checks the options and lists the runs (agents x seeds), each with its folder.
std::vector<Run> plan_runs(ExperimentOptions& o, const TableSpec& table) {
  const std::vector<std::uint64_t> seeds = parse_seeds(o.seeds);
  if (o.block <= 0) o.block = std::max<std::int64_t>(1, o.balls / 30);
  for (const std::string& s : o.settings) {
    const auto colon = s.find(':');
    if (colon == std::string::npos)
      throw UserError("--set '" + s + "': expected AGENT:key=value (or all:key=value)");
    const std::string who = s.substr(0, colon);
    if (who != "all" && std::find(o.agents.begin(), o.agents.end(), who) == o.agents.end())
      throw UserError("--set '" + s + "': '" + who + "' is not one of --agents");
  }
  if (o.greedy_every > 0 && o.balls % o.greedy_every != 0) {
    throw UserError("--greedy-every " + std::to_string(o.greedy_every) +
                    " does not divide --balls " + std::to_string(o.balls) +
                    " (the last greedy point must be the end of training)");
  }
  std::vector<Run> runs;
  for (const std::string& a : o.agents) {
    auto agent = make_agent(a, table);  // validates the name
    const bool learner = dynamic_cast<LearningAgent*>(agent.get()) != nullptr;
    if (learner && o.balls <= 0) throw UserError("--balls is required to train " + a);
    for (const std::string& s : o.settings) {
      const auto colon = s.find(':');  // present: checked above
      const std::string who = s.substr(0, colon);
      if (who == a || (who == "all" && learner))
        make_agent(a, table, {s.substr(colon + 1)});  // validates key and value
    }
    for (std::uint64_t seed : seeds) {
      runs.push_back(Run{a, seed, fs::path(o.out) / a / ("seed-" + std::to_string(seed)), learner});
    }
  }
  return runs;
}

// Each run's folder records what it was made with (run.txt): resuming or aggregating a
// folder made with other settings would mix them silently, so that is refused.
void check_recorded(const std::vector<Run>& runs, const ExperimentOptions& o,
                    const TableSpec& table) {
  for (const Run& r : runs) {
    const fs::path made = r.dir / "run.txt";
    if (!fs::exists(made)) continue;
    std::ifstream in(made);
    std::string recorded((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string wanted = run_description(r, o, table);
    const std::string first = wanted.substr(0, wanted.find('\n') + 1);
    // A folder from before the second line: its first line alone.
    const bool one_line = recorded.find('\n') + 1 == recorded.size();
    if (recorded == wanted || (one_line && recorded == first)) continue;
    const bool same_options = recorded.rfind(first, 0) == 0;
    auto line = [](const std::string& text, bool second) {
      std::size_t from = second ? text.find('\n') + 1 : 0;
      if (second && from == 0) return std::string("(none)");
      return text.substr(from, text.find('\n', from) - from);
    };
    throw UserError(made.string() + ": this run was made " +
                    (same_options ? "with another table of that name, or a build with other "
                                    "agent defaults:\n  "
                                  : "with other settings:\n  ") +
                    line(recorded, same_options) + "\nnot:\n  " + line(wanted, same_options) +
                    "\nUse another --out, or delete the folder to start it again.");
  }
}

// How far a running run is, 0..1, from the last progress line its `train` wrote to log.txt
// ("train: 1200/30000 balls, ...", every 10 s when not on a terminal), its evaluation counted
// as eval-balls more balls. 0 when there is none yet (eval alone writes none to a file).
double run_fraction(const Run& r, const ExperimentOptions& o) {
  if (!r.learner || o.balls <= 0) return 0;
  std::ifstream in(r.dir / "log.txt", std::ios::binary);
  if (!in) return 0;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const auto at = tail.rfind("train: ");
  if (at == std::string::npos) return 0;
  long long done = 0, total = 0;
  if (std::sscanf(tail.c_str() + at, "train: %lld/%lld balls", &done, &total) != 2 || total <= 0)
    return 0;
  const double train_share = static_cast<double>(total) /
                             static_cast<double>(total + std::max<std::int64_t>(0, o.eval_balls));
  return std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0) * train_share;
}

// Runs `todo`, `jobs` at a time, each as `sh -c` in its own process group, with progress on
// stderr (ProgressReport: a bar on a terminal, a line every --progress-every seconds when
// piped). Returns the exit code: 0, 1 (a run failed) or 128 + signal (interrupted; the runs
// keep their checkpoints).
int run_all(const std::vector<const Run*>& todo, const ExperimentOptions& o,
            const std::string& table_path, const TableSpec& table, int jobs) {
  const std::string exe = self_exe();
  // No restarting: an interrupt must wake waitpid() so the runs can be told to checkpoint.
  const StopSignals signals(StopSignals::Options{.restart_syscalls = false});
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::pair<const Run*, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0, failed = 0;
  bool forwarded = false;
  std::string timing = "{";
  std::error_code ec;
  ProgressReport progress("experiment", "runs", static_cast<double>(todo.size()), o.progress_every);
  auto progress_now = [&] {
    double d = static_cast<double>(done + failed);
    for (const auto& [p, info] : running) d += run_fraction(*info.first, o);
    return d;
  };
  auto progress_note = [&] { return std::to_string(running.size()) + " running"; };
  while ((next < todo.size() && !signals.stop()) || !running.empty()) {
    while (!signals.stop() && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const Run* r = todo[next++];
      fs::create_directories(r->dir, ec);
      if (ec) throw UserError(r->dir.string() + ": cannot create: " + ec.message());
      write_file_atomic((r->dir / "run.txt").string(), run_description(*r, o, table));
      const std::string cmd = logged_command(*r, o, table_path, exe);
      const pid_t pid = fork();
      if (pid < 0) throw UserError("cannot start a run: fork failed");
      if (pid == 0) {
        setpgid(0, 0);  // its own group, so an interrupt reaches train and eval alike
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      setpgid(pid, pid);
      running[pid] = {r, std::chrono::steady_clock::now()};
    }
    if (signals.stop() && !forwarded) {
      // Each run has its own process group (a terminal's Ctrl-C reaches only this process):
      // tell every running one to checkpoint and stop.
      for (const auto& [p, info] : running) kill(-p, SIGINT);
      forwarded = true;
    }
    if (progress.due()) progress.report(progress_now(), progress_note());
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      // Nothing ended: wait a little. Polling (not a blocking waitpid) means a signal that
      // arrives just after the check above is still forwarded within 50 ms.
      ::poll(nullptr, 0, 50);
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Run* r = it->second.first;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    const bool ok =
        WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(r->dir / "eval.csv");
    if (ok) {
      ++done;
      timing += std::string(timing.size() > 1 ? ", " : "") +
                json_quote(r->agent + "/seed-" + std::to_string(r->seed)) + ": " +
                json_number(secs);
    } else if (!signals.stop()) {
      ++failed;
    }
    progress.clear();  // the run's line goes where the bar was; the bar comes back under it
    std::printf("  [%zu/%zu] %s seed %llu: %s (%.1f s)\n", done + failed, todo.size(),
                r->agent.c_str(), static_cast<unsigned long long>(r->seed),
                ok ? "done"
                   : (signals.stop() ? "interrupted (checkpoint kept)" : "FAILED, see its log.txt"),
                secs);
    std::fflush(stdout);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!todo.empty()) {
    if (signals.stop()) {
      progress.clear();
    } else {
      progress.finish(static_cast<double>(done + failed),
                      failed > 0 ? std::to_string(failed) + " failed" : "");
    }
  }
  if (signals.stop()) {
    std::fprintf(stderr,
                 "pinball experiment: interrupted by signal %d; %zu runs finished. Run the same "
                 "command again to resume.\n",
                 signals.signal(), done);
    return 128 + signals.signal();  // as train does
  }
  if (failed > 0) {
    std::fprintf(stderr, "pinball experiment: %zu runs failed (see their log.txt)\n", failed);
    return 1;
  }
  if (!todo.empty()) {
    timing += std::string(timing.size() > 1 ? ", " : "") +
              "\"total_wall_seconds\": " + json_number(wall) +
              ", \"jobs\": " + std::to_string(jobs) + "}";
    write_file_atomic((fs::path(o.out) / "timing.json").string(), timing + "\n");
    std::printf("  %zu runs in %.1f s of wall time\n", todo.size(), wall);
  }
  return 0;
}

int run_experiment(ExperimentOptions o) {
  apply_figure(o);
  if (o.table.empty() || o.agents.empty() || o.seeds.empty()) {
    throw UserError("give --figure 4|5|6, or --table, --agents and --seeds");
  }
  if (o.out.empty()) throw UserError("--out DIR is required");
  const std::string table_path = fs::absolute(resolve_table(o.table)).string();
  const TableSpec table = load_table(table_path);
  const std::vector<Run> runs = plan_runs(o, table);
  if (o.dry_run) {
    // One line per run: feed it to GNU parallel, xargs -P or a Slurm array. Each line makes
    // its folder as run_all does (run.txt first, the output into log.txt), so the folders
    // aggregate, resume and refuse other settings exactly like a plain run's.
    const std::string exe = self_exe();
    for (const Run& r : runs) {
      // Its two lines as two arguments (printf '%s\n' writes each with its newline), so that
      // the command stays on one line.
      const std::string desc = run_description(r, o, table);
      const std::size_t nl = desc.find('\n');
      const std::string one = desc.substr(0, nl), two = desc.substr(nl + 1, desc.size() - nl - 2);
      std::printf("mkdir -p %s && printf '%%s\\n' %s %s > %s && %s\n",
                  quote(r.dir.string()).c_str(), quote(one).c_str(), quote(two).c_str(),
                  quote((r.dir / "run.txt").string()).c_str(),
                  logged_command(r, o, table_path, exe).c_str());
    }
    return 0;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw UserError(o.out + ": cannot create the output folder: " + ec.message());
  check_recorded(runs, o, table);
  std::vector<const Run*> todo;
  for (const Run& r : runs) {
    if (!fs::exists(r.dir / "eval.csv")) todo.push_back(&r);
  }
  if (o.aggregate_only && !todo.empty()) {
    throw UserError(std::to_string(todo.size()) + " of " + std::to_string(runs.size()) +
                    " runs are not finished in " + o.out + " (first: " + todo[0]->dir.string() +
                    ")");
  }
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("pinball experiment: table '%s', agents", table.name.c_str());
  for (const auto& a : o.agents) std::printf(" %s", a.c_str());
  std::printf(", seeds %s, %lld balls, %zu runs (%zu to do), %d at a time, into %s\n",
              o.seeds.c_str(), static_cast<long long>(o.balls), runs.size(), todo.size(), jobs,
              o.out.c_str());
  if (o.greedy_every > 0) {
    std::printf("  greedy curves: every %lld balls, %lld held-out balls (seed %llu)\n",
                static_cast<long long>(o.greedy_every), static_cast<long long>(o.greedy_balls),
                static_cast<unsigned long long>(kHeldOutSeed));
  }
  std::fflush(stdout);
  const int code = run_all(todo, o, table_path, table, jobs);
  if (code != 0) return code;
  aggregate(o, runs, table);
  return 0;
}

// ---------------------------------------------------------------------------------------------
// `pinball paired`: the comparisons of runs made in different experiment folders (an
// experiment runs each agent name once, so "q with the composite state" against "q" are two
// folders). Pairs are valid when seed S trained and was evaluated on the same balls in both:
// the same table, the same seeds, the same eval balls (and held-out balls), which it checks.

struct PairedOptions {
  std::vector<std::string> folders;  // A1 B1 A2 B2 ...: agent folders, DIR/AGENT
  std::vector<std::string> names;    // a label per folder (default: its last two components)
  std::string csv, md;
  int bootstrap = 10000;
  std::uint64_t stats_seed = 1;
};

// One run's run.txt, the fields a pairing must agree on.
struct Recorded {
  std::string agent, table, seed, eval_balls;
  std::string balls, greedy;  // "" for a non-learner; "" without greedy curves
  std::string fingerprint;    // the table's, from the second line ("" in older folders)
};

std::string field_of(const std::string& line, const std::string& key, const fs::path& file) {
  const std::string k = key + " ";
  std::size_t at = line.rfind(k, 0) == 0 ? 0 : line.find(", " + k);
  if (at == std::string::npos) throw UserError(file.string() + ": no '" + key + "' in it");
  at += (at == 0 ? 0 : 2) + k.size();
  return line.substr(at, line.find(',', at) - at);
}

Recorded read_recorded(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line))
    throw UserError(file.string() + ": missing or empty (not a run of pinball experiment)");
  Recorded r{field_of(line, "agent", file),
             field_of(line, "table", file),
             field_of(line, "seed", file),
             field_of(line, "eval balls", file),
             "",
             "",
             ""};
  if (line.find(", balls ") != std::string::npos) r.balls = field_of(line, "balls", file);
  // The greedy curves' field is the line's last (run_description): "greedy every N balls over
  // M held-out balls".
  const auto g = line.rfind(", greedy every ");
  if (g != std::string::npos) r.greedy = line.substr(g + 2);
  std::string second;
  if (std::getline(in, second) && second.rfind("table fingerprint ", 0) == 0)
    r.fingerprint = field_of(second, "table fingerprint", file);
  return r;
}

// The finished runs in an agent folder (DIR/AGENT/seed-N/eval.csv), in seed order.
std::pair<AgentRuns, std::vector<Recorded>> read_agent_folder(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw UserError(dir.string() + ": not a folder (give an experiment's agent folder, DIR/AGENT)");
  std::vector<Run> runs;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (!e.is_directory() || n.rfind("seed-", 0) != 0) continue;
    // Only experiment's own names, seed-S with S as it writes it: a copy such as seed-1.old
    // or seed-01 is not a run of this folder.
    const std::string digits = n.substr(5);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        (digits.size() > 1 && digits[0] == '0') || digits.size() > 20) {
      std::printf("  (skipped %s: not a run folder's name)\n", e.path().string().c_str());
      continue;
    }
    Run r;
    r.agent = dir.filename().string();
    r.seed = parse_seed(digits);
    r.dir = e.path();
    r.learner = fs::exists(e.path() / "curve.csv");
    if (!fs::exists(r.dir / "eval.csv"))
      throw UserError(r.dir.string() + ": this run is not finished (no eval.csv)");
    runs.push_back(r);
  }
  if (runs.empty()) throw UserError(dir.string() + ": no seed-N runs in it");
  std::sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) { return x.seed < y.seed; });
  std::vector<Recorded> rec;
  bool greedy = true;
  for (const Run& r : runs) {
    rec.push_back(read_recorded(r.dir / "run.txt"));
    if (rec.back().seed != std::to_string(r.seed) || rec.back().agent != r.agent) {
      throw UserError((r.dir / "run.txt").string() + ": it records agent " + rec.back().agent +
                      ", seed " + rec.back().seed + ", not the folder's " + r.agent + ", seed " +
                      std::to_string(r.seed) + " (a moved or copied run?)");
    }
    greedy = greedy && !rec.back().greedy.empty() && fs::exists(r.dir / "greedy.csv");
  }
  auto agents = read_runs(runs, greedy);
  return {agents.front(), rec};
}

std::string seeds_text(const std::vector<std::uint64_t>& s) {
  std::string out;
  for (auto x : s) out += (out.empty() ? "" : ",") + std::to_string(x);
  return out;
}

std::string default_label(const fs::path& dir) {
  const fs::path d = dir.filename().empty() ? dir.parent_path() : dir;
  const std::string parent = d.parent_path().filename().string();
  return parent.empty() ? d.filename().string() : parent + "/" + d.filename().string();
}

int run_paired(const PairedOptions& o) {
  if (o.folders.size() % 2 != 0)
    throw UserError("give the agent folders in pairs: A1 B1 [A2 B2 ...] (each pair is A - B)");
  if (!o.names.empty() && o.names.size() != o.folders.size())
    throw UserError("--names: give one label per folder (" + std::to_string(o.folders.size()) +
                    "), comma-separated");
  BootstrapOptions b;
  b.resamples = o.bootstrap;
  b.seed = o.stats_seed;
  std::printf(
      "pinball paired: paired by seed (a - b), and P(a > b); stratified bootstrap, %d "
      "resamples, seed %llu\n",
      b.resamples, static_cast<unsigned long long>(b.seed));
  ComparisonRows rows;
  for (std::size_t i = 0; i < o.folders.size(); i += 2) {
    const fs::path pa = fs::path(o.folders[i]).lexically_normal(),
                   pb = fs::path(o.folders[i + 1]).lexically_normal();
    auto [a, ra] = read_agent_folder(pa);
    auto [c, rc] = read_agent_folder(pb);
    if (a.seeds != c.seeds) {
      throw UserError("cannot pair " + pa.string() + " (seeds " + seeds_text(a.seeds) + ") with " +
                      pb.string() + " (seeds " + seeds_text(c.seeds) + "): the seeds differ");
    }
    for (std::size_t k = 0; k < ra.size(); ++k) {
      const std::string where =
          "seed " + std::to_string(a.seeds[k]) + " of " + pa.string() + " and of " + pb.string();
      if (ra[k].table != rc[k].table)
        throw UserError("cannot pair " + where + ": tables '" + ra[k].table + "' and '" +
                        rc[k].table + "'");
      if (!ra[k].fingerprint.empty() && !rc[k].fingerprint.empty() &&
          ra[k].fingerprint != rc[k].fingerprint)
        throw UserError("cannot pair " + where + ": two tables named '" + ra[k].table +
                        "' that differ (fingerprints " + ra[k].fingerprint + " and " +
                        rc[k].fingerprint + ")");
      if (ra[k].eval_balls != rc[k].eval_balls)
        throw UserError("cannot pair " + where + ": " + ra[k].eval_balls + " and " +
                        rc[k].eval_balls + " eval balls");
    }
    // The held-out row pairs the greedy curves' last points: only when every seed's were made
    // alike. Different training budgets pair validly (the same eval balls) but are said.
    bool held_out_alike = !a.greedy.empty() && !c.greedy.empty();
    for (std::size_t k = 0; k < ra.size(); ++k) {
      held_out_alike = held_out_alike && ra[k].greedy == rc[k].greedy;
      if (ra[k].balls != rc[k].balls && (k == 0 || ra[k - 1].balls == rc[k - 1].balls)) {
        std::printf("  (note: seed %llu was trained on %s balls in %s, %s in %s)\n",
                    static_cast<unsigned long long>(a.seeds[k]),
                    ra[k].balls.empty() ? "no" : ra[k].balls.c_str(), pa.string().c_str(),
                    rc[k].balls.empty() ? "no" : rc[k].balls.c_str(), pb.string().c_str());
      }
    }
    if (!a.greedy.empty() && !c.greedy.empty() && !held_out_alike) {
      std::printf("  (no held-out row for %s - %s: their greedy curves were made differently)\n",
                  pa.string().c_str(), pb.string().c_str());
    }
    if (!held_out_alike) a.greedy.clear();
    const std::string na = o.names.empty() ? default_label(pa) : o.names[i],
                      nb = o.names.empty() ? default_label(pb) : o.names[i + 1];
    compare_pair(na, a, nb, c, b, rows);
  }
  if (!o.csv.empty()) write_file_atomic(o.csv, rows.csv);
  if (!o.md.empty()) write_file_atomic(o.md, rows.md);
  return 0;
}

// --bootstrap and --stats-seed, the same for experiment and paired.
void add_bootstrap_options(CLI::App* c, int& resamples, std::uint64_t& seed) {
  c->add_option("--bootstrap", resamples, "Resamples of every bootstrap interval")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  c->add_option("--stats-seed", seed, "Seed of the bootstrap resampling")->capture_default_str();
}

}  // namespace

void add_paired_command(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<PairedOptions>();
  auto* c = app.add_subcommand(
      "paired",
      "Paired comparisons (bootstrap CI of the per-seed difference, probability of "
      "improvement) of agents run in different experiment folders, as experiment's own");
  c->add_option("folders", o->folders,
                "Agent folders in pairs, A1 B1 [A2 B2 ...]: each is an experiment's DIR/AGENT; "
                "each pair gives A - B")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--names", o->names,
                "A label per folder, comma-separated (default: DIR/AGENT's "
                "last two parts)")
      ->delimiter(',');
  c->add_option("--csv", o->csv, "Write the rows as CSV (experiment's comparisons.csv columns)");
  c->add_option("--md", o->md, "Write the rows as a Markdown table (as comparisons.md)");
  add_bootstrap_options(c, o->bootstrap, o->stats_seed);
  registry.push_back(Command{c, [o] { return run_paired(*o); }});
}

void add_experiment_command(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<ExperimentOptions>();
  auto* c = app.add_subcommand(
      "experiment",
      "Run a whole figure: agents x seeds x balls in parallel processes, then the "
      "aggregate across seeds (behaviour and greedy curves with bootstrap bands, final scores "
      "with mean and IQM, paired comparisons)");
  c->add_option("--figure", o->figure,
                "Preset for the paper's figure 4, 5 or 6 (flags override it)");
  c->add_option("--table", o->table, "Table file or shipped table name");
  c->add_option("--agents", o->agents, "Agents (comma-separated)")->delimiter(',');
  c->add_option("--seeds", o->seeds, "Seeds, e.g. 1-5 or 1,2,7 (presets: 1-5)");
  c->add_option("--balls", o->balls, "Training balls per run (learning agents)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
  c->add_option("--block", o->block, "Balls per learning-curve point (default: balls / 30)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  c->add_option("--eval-balls", o->eval_balls, "Greedy evaluation balls per run")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  c->add_option("--out", o->out, "Output folder (resumed if it holds a half-finished experiment)")
      ->required();
  c->add_option("--jobs", o->jobs, "Runs at a time (default: all cores)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--set", o->settings,
                "AGENT:key=value or all:key=value for the learners (repeatable)");
  c->add_flag("--dry-run", o->dry_run,
              "Print one shell command per run (for GNU parallel or a Slurm array)");
  c->add_flag("--aggregate-only", o->aggregate_only, "Only aggregate a finished folder");
  c->add_option("--greedy-every", o->greedy_every,
                "Greedy curves: every N training balls the frozen greedy policy plays the "
                "held-out balls (0: none)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}));
  c->add_option("--greedy-balls", o->greedy_balls, "Held-out balls per greedy point")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  c->add_option("--progress-every", o->progress_every,
                "Seconds between progress lines on stderr when it is not a terminal (a "
                "terminal gets a bar)")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  add_bootstrap_options(c, o->bootstrap, o->stats_seed);
  registry.push_back(Command{c, [o] { return run_experiment(*o); }});
}

}  // namespace pinball::app
