// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball eval`: an agent plays N balls headless; mean score per ball with a 95% CI.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "commands.hpp"
#include "json.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"
#include "pinball/rl/learner.hpp"
#include "pinball/view/session.hpp"

namespace pinball::app {

namespace {

struct EvalOptions {
  std::string agent = "flail";
  std::string table = "single";
  std::int64_t balls = 1000;
  std::string seed = "1";
  bool json = false;
  bool feel = false;
  bool agent_given = false;
  bool untrained = false;
  std::string ball_time;  // empty: the table's max_ball_time; "person": a person's limit
  std::string load;
  std::vector<std::string> settings;
  std::string summary, summary_csv, balls_csv, replay_best;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// --feel: how long balls live and how long they are within a flipper's reach, per ball.
int run_feel(const EvalOptions& o, const TableSpec& table, std::unique_ptr<Agent> agent,
             std::uint64_t seed) {
  const std::string name = agent->name();
  const FeelResult f = measure_feel(std::move(agent), table, o.balls, seed);
  RunningStats life, reach, score;
  for (std::size_t i = 0; i < f.life.size(); ++i) {
    life.add(f.life[i]), reach.add(f.reach[i]), score.add(f.scores[i]);
  }
  std::size_t never = 0;
  for (double x : f.reach) never += x == 0;
  JsonObject j;
  j.add("agent", name)
      .add("table", table.name)
      .add("seed", seed)
      .add("balls", o.balls)
      .add("median_ball_seconds", median(f.life))
      .add("mean_ball_seconds", life.mean())
      .add("median_reach_seconds", median(f.reach))
      .add("mean_reach_seconds", reach.mean())
      .add("balls_never_in_reach", static_cast<std::int64_t>(never))
      .add("mean_score", score.mean());
  if (o.json) {
    std::cout << j.str() << std::endl;
    return 0;
  }
  std::printf("pinball eval --feel: agent %s on table '%s', seed %llu, %lld balls\n", name.c_str(),
              table.name.c_str(), static_cast<unsigned long long>(seed),
              static_cast<long long>(o.balls));
  std::printf("  ball life              median %.3f s, mean %.3f s\n", median(f.life), life.mean());
  std::printf("  within a flipper's reach median %.3f s, mean %.3f s per ball (%zu balls never)\n",
              median(f.reach), reach.mean(), never);
  std::printf("  mean score per ball    %.3f\n", score.mean());
  return 0;
}

// The agent to evaluate: --load's file, else the agent by name (a learner as shipped trained
// unless --untrained or --set), saying on stderr which it is.
std::unique_ptr<Agent> eval_agent(const EvalOptions& o, const TableSpec& table) {
  if (!o.load.empty()) {
    if (!o.settings.empty()) throw UserError("--set cannot change a loaded agent's parameters");
    return load_agent(o.load, table, o.agent_given ? o.agent : "").agent;
  }
  std::string shipped;
  std::unique_ptr<Agent> agent = agent_by_name(o.agent, table, o.settings, o.untrained, &shipped);
  if (!shipped.empty()) {
    std::fprintf(
        stderr,
        "pinball eval: %s is the shipped trained agent for '%s' (%s; --untrained: a fresh one)\n",
        o.agent.c_str(), table.name.c_str(), shipped.c_str());
  } else if (dynamic_cast<LearningAgent*>(agent.get()) && !o.settings.empty() && !o.untrained &&
             !shipped_agent_path(o.agent, table).empty()) {
    std::fprintf(stderr,
                 "pinball eval: %s is untrained (--set makes a fresh agent; the shipped one "
                 "keeps its own parameters)\n",
                 o.agent.c_str());
  } else if (dynamic_cast<LearningAgent*>(agent.get()) && o.untrained) {
    std::fprintf(stderr, "pinball eval: %s is untrained (--untrained)\n", o.agent.c_str());
  } else if (dynamic_cast<LearningAgent*>(agent.get())) {
    std::fprintf(stderr, "pinball eval: %s is untrained (no --load, and none ships for '%s')\n",
                 o.agent.c_str(), table.name.c_str());
  }
  return agent;
}

// The ball-time limit the balls are played under: the table's (an agent's, 90 s on the
// shipped tables) unless --ball-time says otherwise ("person": the 30 minutes a person's
// ball has in the window), so agents and people can be compared on the same ball.
TableSpec played_table(const EvalOptions& o, const TableSpec& table) {
  TableSpec played = table;
  if (o.ball_time.empty()) return played;
  if (o.ball_time == "person") {
    played.max_ball_time = view::kPersonBallTime;
  } else {
    char* end = nullptr;
    const double s = std::strtod(o.ball_time.c_str(), &end);
    if (end == o.ball_time.c_str() || *end != 0 || !(s >= 0.1 && s <= 86400)) {
      throw UserError("--ball-time must be seconds in [0.1, 86400] or 'person', not '" +
                      o.ball_time + "'");
    }
    played.max_ball_time = s;
  }
  return played;
}

// The balls played, with a progress line on a terminal for long runs; `wall` is set to the
// seconds they took.
EvalResult evaluate_shown(Agent& agent, const TableSpec& played, const EvalOptions& o,
                          std::uint64_t seed, double& wall) {
  const bool show_progress = !o.json && isatty(STDERR_FILENO) && o.balls >= 2000;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  EvalResult r = evaluate(agent, played, o.balls, seed, [&](std::int64_t done) {
    if (!show_progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(200) && done != o.balls) return;
    last = now;
    const double el = std::chrono::duration<double>(now - t0).count();
    std::fprintf(stderr, "\r  %lld/%lld balls, %.0f balls/s   ", static_cast<long long>(done),
                 static_cast<long long>(o.balls), el > 0 ? static_cast<double>(done) / el : 0.0);
    if (done == o.balls) std::fprintf(stderr, "\n");
  });
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

double score_per_minute(const EvalResult& r, const EvalOptions& o) {
  return r.sim_seconds > 0 ? r.stats.mean() * static_cast<double>(o.balls) / (r.sim_seconds / 60)
                           : 0.0;
}

// The summary's counts of ball ends and of game events, in its order: key, what it counts.
constexpr std::pair<const char*, BallEnd> kEndCounts[] = {{"drained", BallEnd::kDrained},
                                                          {"timeouts", BallEnd::kTimeout},
                                                          {"stuck", BallEnd::kStuck},
                                                          {"escaped", BallEnd::kEscaped}};
constexpr std::pair<const char*, EventKind> kEventCounts[] = {
    {"flipper_moves", EventKind::kFlipper},     {"nudges", EventKind::kNudge},
    {"tilt_warnings", EventKind::kTiltWarning}, {"tilts", EventKind::kTilt},
    {"skill_shots", EventKind::kSkillShot},     {"bonuses", EventKind::kBonus},
    {"drop_targets", EventKind::kDropTarget},   {"extra_balls", EventKind::kExtraBall},
    {"balls_saved", EventKind::kBallSaved}};

// The `events` object: the rule events of the run (issue 29), by name; the kinds' own names
// (to_string(EventKind)) with '_' for '-'.
constexpr EventKind kRuleEvents[] = {
    EventKind::kMultiball, EventKind::kModeStarted,  EventKind::kModeCompleted,
    EventKind::kModeEnded, EventKind::kJackpot,      EventKind::kSkillShot,
    EventKind::kExtraBall, EventKind::kExtraBallLit, EventKind::kBallSaved,
    EventKind::kTilt,      EventKind::kTiltWarning,  EventKind::kLock,
    EventKind::kLockLit,   EventKind::kKickback,     EventKind::kSpinner,
    EventKind::kReplay,    EventKind::kBonus,        EventKind::kBallAdded};

// Ramps and orbits made ("ramp", "orbit") come last, and only for a table that has them (the
// summaries of the tables without stay as they were, byte for byte).
std::string rule_events_json(const EvalResult& r, const TableSpec& t) {
  JsonObject ev;
  for (EventKind k : kRuleEvents) {
    std::string name = to_string(k);
    std::replace(name.begin(), name.end(), '-', '_');
    ev.add(name, r.events[static_cast<int>(k)]);
  }
  if (!t.ramps.empty()) ev.add("ramp", r.events[static_cast<int>(EventKind::kRampMade)]);
  if (!t.orbits.empty()) ev.add("orbit", r.events[static_cast<int>(EventKind::kOrbitMade)]);
  return ev.str();
}

// Everything but the wall clock: the same seed gives the same summary, byte for byte.
JsonObject eval_summary(const EvalResult& r, const std::string& agent, const TableSpec& table,
                        const TableSpec& played, const EvalOptions& o, std::uint64_t seed) {
  const double mean = r.stats.mean(), half = r.stats.ci95_half_width();
  JsonObject j;
  j.add("agent", agent)
      .add("table", table.name)
      .add("table_file", table.source_path)
      .add("seed", seed)
      .add("balls", o.balls)
      .add("mean_score", mean)
      .add("std_score", r.stats.stddev())
      .add_raw("ci95", "[" + json_number(mean - half) + ", " + json_number(mean + half) + "]")
      .add("sim_seconds", r.sim_seconds)
      .add("steps", r.steps)
      .add("decisions", r.decisions);
  for (const auto& [key, end] : kEndCounts) j.add(key, r.ends[static_cast<int>(end)]);
  j.add("ball_time_limit", played.max_ball_time).add("cradled_decisions", r.cradled);
  for (const auto& [key, kind] : kEventCounts) j.add(key, r.events[static_cast<int>(kind)]);
  j.add_raw("events", rule_events_json(r, played));
  j.add("score_per_minute", score_per_minute(r, o));
  return j;
}

// --balls-csv, --replay-best and --summary-csv.
void write_eval_files(const EvalResult& r, Agent& agent, const TableSpec& table,
                      const TableSpec& played, const EvalOptions& o, std::uint64_t seed) {
  const double mean = r.stats.mean(), half = r.stats.ci95_half_width();
  if (!o.balls_csv.empty()) {
    // One row per ball, for paired comparisons across agents (ball i: seed derive_seed(S, i)).
    std::string out = "ball,score,seconds\n";
    char row[96];
    for (std::size_t i = 0; i < r.ball_scores.size(); ++i) {
      std::snprintf(row, sizeof row, "%zu,%.17g,%.17g\n", i, r.ball_scores[i], r.ball_seconds[i]);
      out += row;
    }
    write_file_atomic(o.balls_csv, out);
  }
  if (!o.replay_best.empty() && !r.ball_scores.empty()) {
    const auto best = static_cast<std::int64_t>(
        std::max_element(r.ball_scores.begin(), r.ball_scores.end()) - r.ball_scores.begin());
    Replay rep = record_ball(agent, played, seed, best, agent.name());
    rep.time = iso8601_utc_now();
    // The replay is of the table as shipped (its fingerprint) under this ball-time limit
    // (time_limit, which the replay player applies): --ball-time does not make another table.
    rep.fingerprint = table.fingerprint();
    save_replay(o.replay_best, rep);
    if (!o.json) {
      std::printf("  best ball            %lld (%lld points): replay in %s (pinball replay FILE)\n",
                  static_cast<long long>(best), static_cast<long long>(rep.score),
                  o.replay_best.c_str());
    }
  }
  if (!o.summary_csv.empty()) {
    char row[160];
    std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(o.balls), mean, r.stats.stddev(), mean - half,
                  mean + half);
    write_file_atomic(o.summary_csv, std::string(kEvalCsvHeader) + "\n" + row);
  }
}

// The text report.
void print_eval(const EvalResult& r, const std::string& agent, const TableSpec& table,
                const TableSpec& played, const EvalOptions& o, std::uint64_t seed, double wall) {
  const double mean = r.stats.mean(), half = r.stats.ci95_half_width();
  const double rtf = wall > 0 ? r.sim_seconds / wall : 0.0;
  std::printf("pinball eval: agent %s on table '%s' (%s), seed %llu, %lld balls\n", agent.c_str(),
              table.name.c_str(), table.source_path.c_str(), static_cast<unsigned long long>(seed),
              static_cast<long long>(o.balls));
  std::printf("  mean score per ball  %.3f (95%% CI %.3f .. %.3f), std %.3f\n", mean, mean - half,
              mean + half, r.stats.stddev());
  std::printf("  ball ends            drain %llu, timeout %llu, stuck %llu, escaped %llu\n",
              static_cast<unsigned long long>(r.ends[static_cast<int>(BallEnd::kDrained)]),
              static_cast<unsigned long long>(r.ends[static_cast<int>(BallEnd::kTimeout)]),
              static_cast<unsigned long long>(r.ends[static_cast<int>(BallEnd::kStuck)]),
              static_cast<unsigned long long>(r.ends[static_cast<int>(BallEnd::kEscaped)]));
  std::printf("  per minute of play   %.1f points; balls limited to %.0f s%s\n",
              score_per_minute(r, o), played.max_ball_time,
              o.ball_time == "person" ? " (a person's limit)" : "");
  const auto ev = [&](EventKind k) {
    return static_cast<unsigned long long>(r.events[static_cast<int>(k)]);
  };
  std::printf(
      "  what it did          %llu skill shots, %llu bonuses, %llu drop targets, %llu nudges, "
      "%llu tilts, %llu balls saved, %llu of %llu decisions cradling\n",
      ev(EventKind::kSkillShot), ev(EventKind::kBonus), ev(EventKind::kDropTarget),
      ev(EventKind::kNudge), ev(EventKind::kTilt), ev(EventKind::kBallSaved),
      static_cast<unsigned long long>(r.cradled), static_cast<unsigned long long>(r.decisions));
  std::printf(
      "  simulated %.1f s in %.3f s of wall time: %.0fx real time (%llu steps, %llu "
      "decisions)\n",
      r.sim_seconds, wall, rtf, static_cast<unsigned long long>(r.steps),
      static_cast<unsigned long long>(r.decisions));
}

int run_eval(const EvalOptions& o) {
  const std::uint64_t seed = parse_seed(o.seed);
  const TableSpec table = load_table(resolve_table(o.table));
  std::unique_ptr<Agent> agent = eval_agent(o, table);
  if (o.feel && !o.ball_time.empty()) {
    throw UserError("--feel measures the table as it is: it takes no --ball-time");
  }
  if (o.feel) return run_feel(o, table, std::move(agent), seed);
  const TableSpec played = played_table(o, table);
  double wall = 0;
  const EvalResult r = evaluate_shown(*agent, played, o, seed, wall);
  JsonObject j = eval_summary(r, agent->name(), table, played, o, seed);
  if (!o.summary.empty()) write_file_atomic(o.summary, j.str() + "\n");
  write_eval_files(r, *agent, table, played, o, seed);
  if (o.json) {
    j.add("wall_seconds", wall).add("realtime_factor", wall > 0 ? r.sim_seconds / wall : 0.0);
    std::cout << j.str() << std::endl;
  } else {
    print_eval(r, agent->name(), table, played, o, seed, wall);
  }
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, Registry& registry) {
  const auto cmd = add_command<EvalOptions>(app, registry, "eval",
                                            "Play N balls headless with an agent and report the "
                                            "mean score per ball",
                                            run_eval);
  CLI::App* eval = cmd.sub;
  EvalOptions* o = cmd.options;
  eval->add_option(
          "--agent", o->agent,
          "Agent: " +
              [] {
                std::string s;
                for (const auto& n : agent_names()) s += (s.empty() ? "" : ", ") + n;
                return s;
              }())
      ->capture_default_str()
      ->each([o](const std::string&) { o->agent_given = true; });
  eval->add_option("--table", o->table,
                   "Table file, or the name of a shipped table (arcade, comet, single, composite)")
      ->capture_default_str();
  eval->add_option("--balls", o->balls, "Number of balls (trials) to play")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}))
      ->capture_default_str();
  eval->add_option("--seed", o->seed, "Random seed (unsigned 64-bit); same seed, same result")
      ->capture_default_str();
  eval->add_flag("--json", o->json, "Print one JSON object (on the last line) instead of text");
  eval->add_flag("--feel", o->feel,
                 "Measure the table's feel instead: per ball, how long it lives and how long it is "
                 "within a flipper's reach (medians)");
  add_text_options(
      eval,
      {{"--summary", &o->summary,
        "Also write the JSON summary, without wall-clock fields, to this file"},
       {"--replay-best", &o->replay_best,
        "Also play the best ball again and save it as a replay to this file (pinball replay "
        "FILE plays it)"},
       {"--balls-csv", &o->balls_csv,
        "Also write ball,score,seconds for every ball to this CSV file (for paired "
        "comparisons: ball i is the same ball for every agent)"},
       {"--summary-csv", &o->summary_csv,
        "Also write balls,mean_score,std_score,ci95_low,ci95_high to this CSV file"},
       {"--load", &o->load, "Agent file from pinball train (plays greedily, no learning)"},
       {"--ball-time", &o->ball_time,
        "Ball-time limit in seconds, or 'person' for a person's (1800 s; default: the table's "
        "max_ball_time, an agent's limit)"}});
  eval->add_flag("--untrained", o->untrained,
                 "A learner given by name starts fresh instead of from its shipped trained file");
  eval->add_option("--set", o->settings,
                   "Hyper-parameter key=value (repeatable; see pinball agents)");
}

int run_demo() {
  EvalOptions demo;
  demo.balls = 200;
  std::printf(
      "Headless demo: pinball eval --agent flail --table single --balls 200 --seed 1 (pinball "
      "with no command opens the game window). See pinball --help.\n");
  return run_eval(demo);
}

}  // namespace pinball::app
