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
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/learner.hpp"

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

// The --set options for run r: AGENT:key=value for that agent, all:key=value for learners.
std::string settings_for(const Run& r, const ExperimentOptions& o) {
  std::string out;
  for (const auto& s : o.settings) {
    const auto colon = s.find(':');
    const std::string who = s.substr(0, colon);
    if (who == r.agent || (who == "all" && r.learner))
      out += " --set " + quote(s.substr(colon + 1));
  }
  return out;
}

// What a run is made with, one line: what must agree for a folder to be resumed.
std::string run_description(const Run& r, const ExperimentOptions& o, const std::string& table) {
  std::string d = "agent " + r.agent + ", table " + table + ", seed " + std::to_string(r.seed);
  if (r.learner) {
    d += ", balls " + std::to_string(o.balls) + ", block " + std::to_string(o.block);
  }
  d += ", eval balls " + std::to_string(o.eval_balls) + ", settings:" + settings_for(r, o);
  return d + "\n";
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

// Mean and 95% CI across seeds of one value per seed.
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

void aggregate(const ExperimentOptions& o, const std::vector<Run>& runs, const TableSpec& table) {
  std::map<std::string, std::vector<const Run*>> by_agent;
  std::vector<std::string> order;
  for (const Run& r : runs) {
    if (!by_agent.count(r.agent)) order.push_back(r.agent);
    by_agent[r.agent].push_back(&r);
  }
  std::string agg_csv =
      "agent,seeds,eval_balls_per_seed,mean_score,ci95_low,ci95_high,sd_across_seeds,"
      "final_training_block_mean\n";
  std::string rows_json;
  LineChart curves;
  curves.title = "Learning curves on table '" + table.name + "' (mean of " +
                 std::to_string(by_agent.begin()->second.size()) + " seeds, 95% CI band)";
  curves.x_label = "balls played";
  curves.y_label = "mean score per ball (block of " + std::to_string(o.block) + ")";
  BarChart bars;
  bars.title = "Greedy mean score per ball on table '" + table.name + "'";
  bars.y_label = "mean score per ball (95% CI across seeds)";
  bars.note = std::to_string(o.eval_balls) + " evaluation balls per seed; seeds " + o.seeds;
  for (const std::string& agent : order) {
    const auto& rs = by_agent[agent];
    std::vector<double> finals;
    std::vector<std::vector<std::vector<double>>> curve_rows;
    for (const Run* r : rs) {
      const auto ev = read_numeric_csv((r->dir / "eval.csv").string(), kEvalCsvHeader, 2);
      if (ev.empty()) throw UserError((r->dir / "eval.csv").string() + ": no data row");
      finals.push_back(ev[0][1]);
      if (r->learner)
        curve_rows.push_back(
            read_numeric_csv((r->dir / "curve.csv").string(), "balls,mean_score", 2));
    }
    const Across f = across(finals);
    double final_block = 0;
    if (!curve_rows.empty()) {
      std::size_t n = curve_rows[0].size();
      for (const auto& c : curve_rows) n = std::min(n, c.size());
      std::string csv = "balls,mean_score,ci95_low,ci95_high\n";
      Series s;
      s.name = agent;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> v;
        for (const auto& c : curve_rows) v.push_back(c[i][1]);
        const Across a = across(v);
        csv += fmt17(curve_rows[0][i][0]) + "," + fmt17(a.mean) + "," + fmt17(a.lo) + "," +
               fmt17(a.hi) + "\n";
        s.x.push_back(curve_rows[0][i][0]);
        s.y.push_back(a.mean);
        s.lo.push_back(a.lo);
        s.hi.push_back(a.hi);
        final_block = a.mean;
      }
      write_file_atomic((fs::path(o.out) / agent / "curve_mean.csv").string(), csv);
      curves.series.push_back(std::move(s));
    }
    agg_csv += agent + "," + std::to_string(f.n) + "," + std::to_string(o.eval_balls) + "," +
               fmt17(f.mean) + "," + fmt17(f.lo) + "," + fmt17(f.hi) + "," + fmt17(f.sd) + "," +
               fmt17(final_block) + "\n";
    JsonObject j;
    std::string seeds_json = "[";
    for (std::size_t i = 0; i < finals.size(); ++i) {
      seeds_json += (i ? ", " : "") + json_number(finals[i]);
    }
    seeds_json += "]";
    j.add("agent", agent)
        .add("seeds", f.n)
        .add("eval_balls_per_seed", o.eval_balls)
        .add("mean_score", f.mean)
        .add_raw("ci95", "[" + json_number(f.lo) + ", " + json_number(f.hi) + "]")
        .add("sd_across_seeds", f.sd)
        .add_raw("per_seed_mean_scores", seeds_json);
    if (!curve_rows.empty()) j.add("final_training_block_mean", final_block);
    rows_json += (rows_json.empty() ? "" : ",\n  ") + j.str();
    bars.bars.push_back(Bar{agent, f.mean, f.lo, f.hi, f.n * o.eval_balls});
  }
  JsonObject top;
  top.add("table", table.name)
      .add("balls", o.balls)
      .add("block", o.block)
      .add("seeds", o.seeds)
      .add_raw("agents", "[\n  " + rows_json + "\n]");
  write_file_atomic((fs::path(o.out) / "aggregate.csv").string(), agg_csv);
  write_file_atomic((fs::path(o.out) / "aggregate.json").string(), top.str() + "\n");
  if (!curves.series.empty())
    write_line_chart_png(curves, (fs::path(o.out) / "curves.png").string());
  write_bar_chart_png(bars, (fs::path(o.out) / "final.png").string());
  std::printf("\n  %-12s %6s %10s %23s\n", "agent", "seeds", "mean", "95% CI across seeds");
  std::size_t pos = agg_csv.find('\n') + 1;
  while (pos < agg_csv.size()) {
    const auto end = agg_csv.find('\n', pos);
    std::string line = agg_csv.substr(pos, end - pos);
    std::vector<std::string> f;
    std::size_t a = 0;
    while (true) {
      const auto c = line.find(',', a);
      f.push_back(line.substr(a, c == std::string::npos ? std::string::npos : c - a));
      if (c == std::string::npos) break;
      a = c + 1;
    }
    std::printf("  %-12s %6s %10.3f %11.3f .. %-9.3f\n", f[0].c_str(), f[1].c_str(),
                std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
    pos = end + 1;
  }
  std::printf("  wrote %s/aggregate.{csv,json}, final.png%s\n", o.out.c_str(),
              curves.series.empty() ? "" : ", curves.png and <agent>/curve_mean.csv");
}

int run_experiment(ExperimentOptions o) {
  apply_figure(o);
  if (o.table.empty() || o.agents.empty() || o.seeds.empty()) {
    throw UserError("give --figure 4|5|6, or --table, --agents and --seeds");
  }
  if (o.out.empty()) throw UserError("--out DIR is required");
  const std::string table_path = fs::absolute(resolve_table(o.table)).string();
  const TableSpec table = load_table(table_path);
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
  const std::string exe = self_exe();
  if (o.dry_run) {
    // One line per run: feed it to GNU parallel, xargs -P or a Slurm array.
    for (const Run& r : runs) {
      std::printf("mkdir -p %s && %s\n", quote(r.dir.string()).c_str(),
                  run_command(r, o, table_path, exe).c_str());
    }
    return 0;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw UserError(o.out + ": cannot create the output folder: " + ec.message());

  // Each run's folder records what it was made with (run.txt): resuming or aggregating a
  // folder made with other settings would mix them silently, so that is refused.
  for (const Run& r : runs) {
    const fs::path made = r.dir / "run.txt";
    if (!fs::exists(made)) continue;
    std::ifstream in(made);
    std::string recorded((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string wanted = run_description(r, o, table.name);
    if (recorded != wanted) {
      throw UserError(made.string() + ": this run was made with other settings:\n  " +
                      recorded.substr(0, recorded.find('\n')) + "\nnot:\n  " +
                      wanted.substr(0, wanted.find('\n')) +
                      "\nUse another --out, or delete the folder to start it again.");
    }
  }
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
  std::fflush(stdout);

  // No restarting: an interrupt must wake waitpid() so the runs can be told to checkpoint.
  const StopSignals signals(StopSignals::Options{.restart_syscalls = false});
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::pair<const Run*, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0, failed = 0;
  bool forwarded = false;
  std::string timing = "{";
  while ((next < todo.size() && !signals.stop()) || !running.empty()) {
    while (!signals.stop() && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const Run* r = todo[next++];
      fs::create_directories(r->dir, ec);
      if (ec) throw UserError(r->dir.string() + ": cannot create: " + ec.message());
      write_file_atomic((r->dir / "run.txt").string(), run_description(*r, o, table.name));
      const std::string cmd = "(" + run_command(*r, o, table_path, exe) + ") > " +
                              quote((r->dir / "log.txt").string()) + " 2>&1";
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
    std::printf("  [%zu/%zu] %s seed %llu: %s (%.1f s)\n", done + failed, todo.size(),
                r->agent.c_str(), static_cast<unsigned long long>(r->seed),
                ok ? "done"
                   : (signals.stop() ? "interrupted (checkpoint kept)" : "FAILED, see its log.txt"),
                secs);
    std::fflush(stdout);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  aggregate(o, runs, table);
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<ExperimentOptions>();
  auto* c = app.add_subcommand(
      "experiment",
      "Run a whole figure: agents x seeds x balls in parallel processes, then the "
      "aggregate across seeds (mean curve with 95% band, final scores with CIs)");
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
  registry.push_back(Command{c, [o] { return run_experiment(*o); }});
}

}  // namespace pinball::app
