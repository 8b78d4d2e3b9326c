// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball soak`: a long run over every shipped table and a mix of agents (do-nothing, flail,
// cheat, and q and dqn learning as they go: dqn plays the player's actions, holds, taps and
// nudges), checking physics invariants after every step and reporting memory (VmHWM / VmRSS) at the
// start and the end; then a multiball part (2 and 3 balls at once on each table with a saucer
// added, flippers flailing, the saucer kicking out). Exit 1 on any violation, with its details; a
// soak is a reliability check, not a benchmark.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "json.hpp"
#include "pinball/core/stats.hpp"
#include "pinball/core/stop_signals.hpp"
#include "pinball/physics/invariants.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/rl/learner.hpp"
#include "pinball/rl/train.hpp"

namespace pinball::app {

namespace {

struct SoakOptions {
  std::int64_t balls = 20000;
  std::vector<std::string> tables;  // empty: every shipped table
  std::vector<std::string> agents = {"do-nothing", "flail", "cheat", "q", "dqn"};
  std::string seed = "1";
  bool json = false;
  int max_reports = 10;
  std::int64_t multiball = 200;  // rounds of the multiball part, spread over the tables
};

struct Memory {
  long hwm_kb = -1;  // VmHWM: peak resident set so far
  long rss_kb = -1;  // VmRSS: resident set now
};

Memory read_memory() {
  Memory m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) m.hwm_kb = std::atol(line.c_str() + 6);
    if (line.rfind("VmRSS:", 0) == 0) m.rss_kb = std::atol(line.c_str() + 6);
  }
  return m;
}

// One table played by one agent; the agent (and a learner's table) lives for the whole soak.
struct Lane {
  TableSpec table;
  std::string agent_name;
  std::unique_ptr<Game> game;
  std::unique_ptr<AgentController> controller;
  // The physics library's checker: the whole path of the ball against every shape, energy.
  std::unique_ptr<InvariantChecker> checker;
  std::int64_t max_steps = 0;
  std::int64_t balls = 0;
  RunningStats score;
  std::uint64_t ends[5] = {0, 0, 0, 0, 0};
};

struct Soak {
  std::vector<Lane> lanes;
  std::uint64_t steps = 0;
  std::int64_t balls = 0;
  std::int64_t failures = 0;
  std::vector<std::string> reports;
  int max_reports = 10;

  void fail(const Lane& lane, std::int64_t ball, std::uint64_t seed, std::int64_t step,
            const std::string& what) {
    ++failures;
    if (static_cast<int>(reports.size()) >= max_reports) return;
    const World& w = lane.game->world();
    std::ostringstream os;
    os.precision(17);
    os << "ball " << ball << " (table '" << lane.table.name << "', agent " << lane.agent_name
       << ", ball seed " << seed << ") step " << step << ": " << what << "; position ("
       << w.ball_position().x() << ", " << w.ball_position().y() << "), velocity ("
       << w.ball_velocity().x() << ", " << w.ball_velocity().y() << ")";
    reports.push_back(os.str());
    // At once as well: a long soak stopped early (or killed) still says what it found.
    std::fprintf(stderr, "soak: violation: %s\n", reports.back().c_str());
  }

  // The invariants after one step (or flipper move). Returns false if the ball must stop.
  bool check(const Lane& lane, std::int64_t ball, std::uint64_t seed, std::int64_t step) {
    if (auto bad = lane.checker->check()) {
      fail(lane, ball, seed, step, *bad);
      return false;
    }
    if (step > lane.max_steps) {
      fail(lane, ball, seed, step, "the ball never ended (past max_ball_time)");
      return false;
    }
    return true;
  }

  void play_ball(Lane& lane, std::int64_t ball, std::uint64_t seed) {
    Game& g = *lane.game;
    AgentController& c = *lane.controller;
    g.new_game(seed);
    g.launch();
    c.on_launch(g);
    lane.checker->restart();
    std::int64_t step = 0;
    bool ok = true;
    // The front end's order (Session): the controller may flip, the game steps (a no-op if a
    // strike ended the ball), the controller sees the result.
    while (ok && g.ball_in_play()) {
      c.before_step(g);
      if (!(ok = check(lane, ball, seed, step))) break;
      if (g.ball_in_play()) {
        g.step();
        ++step;
      }
      c.after_step(g);
      ok = check(lane, ball, seed, step);
    }
    // After a violation take the ball off so the next one starts clean.
    if (g.ball_in_play()) g.world().remove_ball();
    steps += static_cast<std::uint64_t>(step);
    ++lane.balls;
    lane.score.add(static_cast<double>(g.ball_score()));
    lane.ends[static_cast<int>(g.last_ball_end())]++;
  }
};

// The multiball part: on each table, with a saucer added where a held ball is clear of every
// shape and flipper, rounds of 2 or 3 balls (fed from the launcher as the lane clears) played
// by a seeded flail straight on the World (the game's rules are not the point: the physics of
// several balls is), the checker after every step and every flipper move.
struct Multiball {
  std::int64_t rounds = 0, ball_contacts = 0, captures = 0, lost = 0, steps = 0;
};

// A free spot for a saucer: the first point of a coarse scan of the upper two thirds of the
// table (from the middle out) clear of every shape by two ball radii and out of the flippers'
// reach. nullopt if there is none (the table then has no multiball part's saucer).
std::optional<Vec2> saucer_spot(const TableSpec& t) {
  const World w(t, 0);
  const double r = t.ball_radius;
  for (int row = 0; row < 20; ++row) {
    for (int col = 0; col < 9; ++col) {
      const int side = (col + 1) / 2 * (col % 2 == 0 ? 1 : -1);  // 0, -1, 1, -2, 2, ...
      const Vec2 p(t.width * (0.5 + 0.1 * side), t.height * (0.8 - 0.025 * row));
      bool clear = true;
      for (const Shape& sh : w.static_shapes()) clear = clear && signed_distance(p, sh) > 3 * r;
      for (const Shape& sh : w.drop_shapes()) clear = clear && signed_distance(p, sh) > 3 * r;
      for (const FlipperSpec& f : t.flippers) {
        clear = clear && (p - f.pivot).norm() > f.length + f.base_radius + f.tip_radius + 3 * r;
      }
      if (clear) return p;
    }
  }
  return std::nullopt;
}

// One round: a launch, then balls added until `balls` are on the table; returns false at the
// first violation (reported).
bool multiball_round(World& w, InvariantChecker& c, int balls, std::uint64_t seed, Multiball& m,
                     std::string& bad) {
  Rng rng(seed);
  w.reset(seed);
  w.set_time_limit(20);
  w.launch();
  c.restart();
  double held_for = 0;
  for (std::int64_t step = 0; w.ball_in_play(); ++step) {
    if (step % 20 == 0) {  // a decision every 20 ms: each flipper up or down, now and then a feed
      for (int side = 0; side < 2; ++side) w.set_flipper(side, rng.uniform() < 0.4);
      if (w.ball_count() < balls && step > 300) w.add_ball();
      if (rng.uniform() < 0.02) w.nudge(Vec2(rng.uniform(-0.3, 0.3), rng.uniform(0, 0.3)));
    }
    if (auto e = c.check()) {
      bad = "step " + std::to_string(step) + " (flippers): " + *e;
      return false;
    }
    w.step();
    ++m.steps;
    held_for = w.saucer_holding(0) ? held_for + w.table().time_step : 0;
    if (held_for >= 0.5) w.eject(0);
    m.ball_contacts += static_cast<std::int64_t>(w.ball_contacts().size());
    m.captures += static_cast<std::int64_t>(w.saucers_entered().size());
    m.lost += w.balls_lost();
    w.clear_contacts();
    if (auto e = c.check()) {
      bad = "step " + std::to_string(step) + ": " + *e;
      return false;
    }
  }
  return true;
}

Multiball soak_multiball(Soak& soak, const std::vector<TableSpec>& tables, std::int64_t rounds,
                         std::uint64_t seed, const StopSignals& signals) {
  Multiball m;
  std::vector<std::unique_ptr<World>> worlds;
  for (const TableSpec& t : tables) {
    TableSpec s = t;
    if (const auto spot = saucer_spot(t)) {
      SaucerSpec k;
      k.name = "soak";
      k.centre = *spot;
      k.eject_angle = -kPi / 2;
      k.eject_speed = 1.0;
      s.saucers.push_back(k);
    }
    worlds.push_back(std::make_unique<World>(s, seed));
  }
  for (std::int64_t i = 0; i < rounds && !signals.stop() && !worlds.empty(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % worlds.size();
    World& w = *worlds[k];
    InvariantChecker c(w);
    const int balls = 2 + static_cast<int>((i / static_cast<std::int64_t>(worlds.size())) % 2);
    const std::uint64_t round_seed = derive_seed(seed, 0x6d62 + static_cast<std::uint64_t>(i));
    std::string bad;
    ++m.rounds;
    if (!multiball_round(w, c, balls, round_seed, m, bad)) {
      ++soak.failures;
      if (static_cast<int>(soak.reports.size()) < soak.max_reports) {
        soak.reports.push_back("multiball round " + std::to_string(i) + " (table '" +
                               w.table().name + "', " + std::to_string(balls) + " balls, seed " +
                               std::to_string(round_seed) + ") " + bad);
        std::fprintf(stderr, "soak: violation: %s\n", soak.reports.back().c_str());
      }
      if (w.ball_in_play()) w.remove_ball();
    }
  }
  return m;
}

std::string fmt_mb(long kb) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(kb) / 1024.0);
  return buf;
}

// One lane per (table, agent): its game, its agent (a learner learns as it goes, never saves)
// and its invariant checker. Fills `table_names` for the banner.
void build_lanes(Soak& soak, const SoakOptions& o, const std::vector<std::string>& paths,
                 std::uint64_t seed, std::string& table_names) {
  for (const auto& path : paths) {
    const TableSpec table = load_table(path);
    table_names += (table_names.empty() ? "" : ", ") + table.name;
    for (const std::string& name : o.agents) {
      Lane lane;
      lane.table = table;
      lane.agent_name = name;
      // A ball saver may put a drained ball back once, with a fresh time limit: the longest a
      // ball can last is the save window plus max_ball_time.
      lane.max_steps = static_cast<std::int64_t>(std::ceil(
                           (table.max_ball_time + table.rules.ball_save) / table.time_step)) +
                       3;
      std::unique_ptr<Agent> agent = make_agent(name, table);
      auto* learner = dynamic_cast<LearningAgent*>(agent.get());
      TrainState state;
      if (learner) {
        start_training(*learner, state, derive_seed(seed, 0x50a6 + soak.lanes.size()), 1000);
      }
      lane.game = std::make_unique<Game>(table, seed, 1);
      lane.controller = std::make_unique<AgentController>(std::move(agent), table);
      if (learner) lane.controller->set_learning("", state);  // learns, never saves
      lane.checker = std::make_unique<InvariantChecker>(lane.game->world());
      soak.lanes.push_back(std::move(lane));
    }
  }
}

// Plays the balls (ball i on lane i mod lanes) until done or stopped by a signal, printing
// progress to stderr every 10 s. Returns the wall time and the largest RSS sampled.
double play_balls(Soak& soak, const SoakOptions& o, std::uint64_t seed, const StopSignals& signals,
                  long& rss_max_kb) {
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  for (std::int64_t i = 0; i < o.balls && !signals.stop(); ++i) {
    Lane& lane = soak.lanes[static_cast<std::size_t>(i) % soak.lanes.size()];
    soak.play_ball(lane, i, derive_seed(seed, static_cast<std::uint64_t>(i)));
    ++soak.balls;
    if ((i & 1023) != 0) continue;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print < std::chrono::seconds(10)) continue;
    last_print = now;
    const Memory m = read_memory();
    rss_max_kb = std::max(rss_max_kb, m.rss_kb);
    const double el = std::chrono::duration<double>(now - t0).count();
    std::fprintf(stderr, "soak: %lld/%lld balls, %.0f balls/s, RSS %s, failures %lld\n",
                 static_cast<long long>(soak.balls), static_cast<long long>(o.balls),
                 static_cast<double>(soak.balls) / el, fmt_mb(m.rss_kb).c_str(),
                 static_cast<long long>(soak.failures));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The summary on stdout (and the JSON line with --json).
void report(const Soak& soak, const SoakOptions& o, std::uint64_t seed, double wall,
            const Memory& m0, const Memory& m1, long rss_max_kb, const Multiball& mb) {
  const double rate = wall > 0 ? static_cast<double>(soak.balls) / wall : 0;
  std::uint64_t ends[5] = {0, 0, 0, 0, 0};
  for (const Lane& l : soak.lanes) {
    for (int k = 0; k < 5; ++k) ends[k] += l.ends[k];
  }
  std::printf("  played %lld balls, %llu steps in %.1f s: %.0f balls/s\n",
              static_cast<long long>(soak.balls), static_cast<unsigned long long>(soak.steps), wall,
              rate);
  std::uint64_t pushes = 0;
  double longest = 0;
  for (const Lane& l : soak.lanes) {
    pushes += l.game->world().push_outs();
    longest = std::max(longest, l.game->world().longest_push_out());
  }
  std::printf(
      "  push-outs (a ball found inside a solid after a flipper's move): %llu, longest %.6f mm\n",
      static_cast<unsigned long long>(pushes), longest * 1e3);
  std::printf("  ball ends: drain %llu, timeout %llu, stuck %llu, escaped %llu\n",
              static_cast<unsigned long long>(ends[1]), static_cast<unsigned long long>(ends[2]),
              static_cast<unsigned long long>(ends[3]), static_cast<unsigned long long>(ends[4]));
  for (const Lane& l : soak.lanes) {
    std::printf("    %-10s on %-10s %9lld balls, mean score %.3f\n", l.agent_name.c_str(),
                l.table.name.c_str(), static_cast<long long>(l.balls), l.score.mean());
  }
  std::printf("  memory at the end: peak RSS %s, RSS %s (largest RSS sampled %s)\n",
              fmt_mb(m1.hwm_kb).c_str(), fmt_mb(m1.rss_kb).c_str(), fmt_mb(rss_max_kb).c_str());
  if (!o.json) return;
  JsonObject j;
  j.add("balls", soak.balls)
      .add("steps", soak.steps)
      .add("seed", seed)
      .add("lanes", static_cast<std::int64_t>(soak.lanes.size()))
      .add("wall_seconds", wall)
      .add("balls_per_second", rate)
      .add("drained", ends[1])
      .add("timeouts", ends[2])
      .add("stuck", ends[3])
      .add("escaped", ends[4])
      .add("push_outs", pushes)
      .add("longest_push_out_m", longest)
      .add("peak_rss_kb_start", static_cast<std::int64_t>(m0.hwm_kb))
      .add("rss_kb_start", static_cast<std::int64_t>(m0.rss_kb))
      .add("peak_rss_kb_end", static_cast<std::int64_t>(m1.hwm_kb))
      .add("rss_kb_end", static_cast<std::int64_t>(m1.rss_kb))
      .add("multiball_rounds", mb.rounds)
      .add("multiball_ball_contacts", mb.ball_contacts)
      .add("multiball_captures", mb.captures)
      .add("multiball_lost", mb.lost)
      .add("failures", soak.failures);
  std::cout << j.str() << std::endl;
}

int run_soak(const SoakOptions& o) {
  const std::uint64_t seed = parse_seed(o.seed);
  std::vector<std::string> paths;
  for (const auto& t : o.tables) paths.push_back(resolve_table(t));
  if (paths.empty()) paths = shipped_table_paths();
  if (o.agents.empty()) throw UserError("--agents needs at least one agent");

  Soak soak;
  soak.max_reports = o.max_reports;
  std::string table_names, agent_list;
  build_lanes(soak, o, paths, seed, table_names);
  for (const auto& a : o.agents) agent_list += (agent_list.empty() ? "" : ", ") + a;

  // SIGINT / SIGTERM: stop after the ball in play, report. Handled from before the first
  // line, so that a signal sent once the line is out is always a clean stop.
  const StopSignals signals;
  const Memory m0 = read_memory();
  std::printf(
      "pinball soak: %lld balls over tables %s, agents %s (%zu lanes, ball i plays lane i mod "
      "%zu), seed %llu\n  memory at the start: peak RSS %s, RSS %s\n",
      static_cast<long long>(o.balls), table_names.c_str(), agent_list.c_str(), soak.lanes.size(),
      soak.lanes.size(), static_cast<unsigned long long>(seed), fmt_mb(m0.hwm_kb).c_str(),
      fmt_mb(m0.rss_kb).c_str());
  std::fflush(stdout);

  long rss_max_kb = m0.rss_kb;
  const double wall = play_balls(soak, o, seed, signals, rss_max_kb);
  std::vector<TableSpec> tables;
  for (const auto& path : paths) tables.push_back(load_table(path));
  const Multiball mb = soak_multiball(soak, tables, o.multiball, seed, signals);
  std::printf(
      "  multiball: %lld rounds of 2 and 3 balls (a saucer added), %lld steps, %lld ball-ball "
      "contacts, %lld saucer captures, %lld balls lost while others played on\n",
      static_cast<long long>(mb.rounds), static_cast<long long>(mb.steps),
      static_cast<long long>(mb.ball_contacts), static_cast<long long>(mb.captures),
      static_cast<long long>(mb.lost));
  const Memory m1 = read_memory();
  rss_max_kb = std::max(rss_max_kb, m1.rss_kb);
  report(soak, o, seed, wall, m0, m1, rss_max_kb, mb);
  if (signals.stop()) {
    std::fprintf(stderr, "pinball soak: interrupted by signal %d after %lld of %lld balls\n",
                 signals.signal(), static_cast<long long>(soak.balls),
                 static_cast<long long>(o.balls));
  }
  if (soak.failures > 0) {
    std::fprintf(
        stderr, "pinball soak: FAILED: %lld invariant violation(s)%s\n",
        static_cast<long long>(soak.failures),
        soak.failures > static_cast<std::int64_t>(soak.reports.size()) ? " (first ones)" : "");
    for (const auto& r : soak.reports) std::fprintf(stderr, "  %s\n", r.c_str());
    return 1;
  }
  if (signals.stop()) return 128 + signals.signal();
  std::printf(
      "  ok: no NaN, no escape, no path through a wall, obstacle, flipper or ball, no ball inside "
      "one, no energy from nothing, every ball ended\n");
  return 0;
}

}  // namespace

void add_soak_command(CLI::App& app, Registry& registry) {
  const auto [c, o] =
      add_command<SoakOptions>(app, registry, "soak",
                               "Long reliability run: every shipped table, a mix of "
                               "agents, physics invariants checked every step, "
                               "memory reported",
                               run_soak);
  c->add_option("--balls", o->balls, "Balls in all (spread over tables x agents)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000000}))
      ->capture_default_str();
  c->add_option("--table", o->tables,
                "Table file or shipped table name (repeatable; default: every shipped table)");
  c->add_option("--agents", o->agents, "Agents, comma-separated (learners learn as they go)")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--seed", o->seed, "Random seed (unsigned 64-bit)")->capture_default_str();
  c->add_option("--max-reports", o->max_reports, "Violations printed in detail")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  c->add_option("--multiball", o->multiball,
                "Rounds of the multiball part (2 and 3 balls, a saucer added; 0: none)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}))
      ->capture_default_str();
  c->add_flag("--json", o->json, "Also print one JSON object on the last line");
}

}  // namespace pinball::app
