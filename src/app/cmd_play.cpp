// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball play`, `pinball watch`, `pinball versus` and `pinball demo`: the X11 front end
// (pinball_view) with the agents (pinball_rl) plugged in through a controller factory, so the
// view never depends on the agents. `pinball` with no command is `pinball play` on
// tables/arcade.toml, the table made for people. `pinball replay` (cmd_replay.cpp) runs here too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "front.hpp"
#include "pinball/core/check.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/learner.hpp"
#include "pinball/rl/train.hpp"
#include "pinball/view/front_end.hpp"

namespace pinball::app {

namespace {

// Every shipped table (T cycles through them), with `chosen` among them.
std::vector<std::string> table_cycle(const std::string& chosen, int& index) {
  namespace fs = std::filesystem;
  std::vector<std::string> tables;
  try {
    tables = shipped_table_paths();
  } catch (const UserError&) {
    // No shipped tables found: T cycles through the one given.
  }
  const std::string path = resolve_table(chosen);
  const auto same = [&](const std::string& t) {
    std::error_code e2;
    return fs::equivalent(t, path, e2);
  };
  auto it = std::find_if(tables.begin(), tables.end(), same);
  if (it == tables.end()) it = tables.insert(tables.begin(), path);
  index = static_cast<int>(it - tables.begin());
  return tables;
}

void parse_size(const std::string& s, int& w, int& h) {
  if (s.empty()) return;
  unsigned a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%u%c%u%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') ||
      a < 100 || b < 100 || a > 8192 || b > 8192) {
    throw UserError("--size '" + s + "' must be WIDTHxHEIGHT, each 100..8192 pixels");
  }
  w = static_cast<int>(a);
  h = static_cast<int>(b);
}

// An agent under another name: a trained file's agent is "q (file)" in the window and the
// scores file, so two files of one learner are two players.
class Renamed : public Controller {
 public:
  Renamed(std::unique_ptr<Controller> c, std::string name)
      : c_(std::move(c)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  void before_step(Game& g) override { c_->before_step(g); }
  double launch_strength(const Game& g) override { return c_->launch_strength(g); }
  void on_launch(Game& g) override { c_->on_launch(g); }
  void after_step(Game& g) override { c_->after_step(g); }
  void on_exit() override { c_->on_exit(); }
  OverlayInfo overlay(const Game& g) const override { return c_->overlay(g); }

 private:
  std::unique_ptr<Controller> c_;
  std::string name_;
};

// The one place that turns an agent name into a controller. The watched agent may come from
// a file (--load) and learn live (--learn: the file is written every 50 balls and on exit;
// a missing file starts a fresh agent seeded like `pinball train --seed`).
view::ControllerFactory agent_factory(const FrontOptions& o) {
  return [o](const std::string& name, const TableSpec& table) -> std::unique_ptr<Controller> {
    if (name != o.agent || (o.load.empty() && !o.learn)) {
      // A learner by name plays its shipped trained file for this table, when there is one.
      std::string shipped;
      auto agent = agent_by_name(name, table, {}, o.untrained && name == o.agent, &shipped);
      auto ctl = std::make_unique<AgentController>(std::move(agent), table);
      if (shipped.empty()) return ctl;
      return std::make_unique<Renamed>(std::move(ctl), name + " (trained)");
    }
    std::unique_ptr<Agent> agent;
    TrainState state;
    if (std::filesystem::exists(o.load) || !o.learn) {
      LoadedAgent loaded = load_agent(o.load, table, name);
      state = loaded.train;
      agent = std::move(loaded.agent);
    } else {
      agent = make_agent(name, table);
      auto* l = dynamic_cast<LearningAgent*>(agent.get());
      if (!l)
        throw UserError("agent '" + name + "' does not learn (--learn needs a learning agent)");
      start_training(*l, state, parse_seed(o.seed.empty() ? "1" : o.seed), 1000);
    }
    auto ctl = std::make_unique<AgentController>(std::move(agent), table);
    if (o.learn) ctl->set_learning(o.load, state);
    if (o.learn || o.load.empty()) return ctl;
    const std::string named =
        ctl->name() + "(" + std::filesystem::path(o.load).stem().string() + ")";
    return std::make_unique<Renamed>(std::move(ctl), named);
  };
}

}  // namespace

namespace {

const char* front_command_name(FrontMode mode) {
  return mode == FrontMode::kPlay     ? "play"
         : mode == FrontMode::kWatch  ? "watch"
         : mode == FrontMode::kVersus ? "versus"
                                      : "replay";
}

// The session's and the front end's options for `mode` from the command line's.
view::FrontEndOptions front_end_options(const FrontOptions& o, FrontMode mode,
                                        const std::optional<Replay>& replay,
                                        const std::string& table_path) {
  const bool watch = mode == FrontMode::kWatch;
  view::FrontEndOptions fe;
  view::SessionOptions& so = fe.session;
  if (replay) {
    so.tables = {table_path};
    so.replay = replay;
  } else {
    so.tables = table_cycle(o.table, so.table_index);
  }
  so.balls = o.balls;
  so.player = o.player.empty() ? default_player_name() : o.player;
  so.scores_path = o.scores.empty() ? default_scores_path() : o.scores;
  if (!so.scores_path.empty() && !replay) so.replays_dir = replay_dir_for(so.scores_path);
  if (replay) so.scores_path.clear();  // a replay records nothing
  if (o.seed.empty() && !watch) {
    so.seed =
        static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  } else {
    so.seed = parse_seed(o.seed.empty() ? "1" : o.seed);
  }
  so.speed = o.speed;
  so.agents = agent_names();
  so.first_agent = watch ? o.agent : "";
  if (mode == FrontMode::kVersus) so.versus = o.agent;
  so.make_controller = agent_factory(o);
  so.overlay = o.overlay;
  // The attract mode in play (watch, versus and replay have none: nobody waits to play).
  so.attract_after = mode == FrontMode::kPlay && !o.no_attract && !replay ? o.attract_after : 0;
  so.warn = [](const std::string& w) { std::fprintf(stderr, "pinball: warning: %s\n", w.c_str()); };
  parse_size(o.size, fe.width, fe.height);
  fe.screenshot = o.screenshot;
  fe.frames = o.frames;
  fe.stats = o.stats;
  fe.status = o.status;
  so.muted = o.mute;
  fe.volume = o.volume;
  fe.music_volume = o.music_volume;
  fe.wav = o.wav;
  if (!fe.wav.empty() && !fe.screenshot.empty()) {
    throw UserError(
        "--wav and --screenshot are two runs: give one at a time (the same seed "
        "gives the same game)");
  }
  return fe;
}

// The banner once the window is open: what is played, and F1 for the keys.
void print_banner(const FrontOptions& o, FrontMode mode, const std::optional<Replay>& replay,
                  const view::Session& session, const view::SessionOptions& so) {
  if (replay) {
    std::printf(
        "pinball replay: %s's ball %d on '%s' (%lld points, %s). Space replays it, "
        "F1 for the keys.\n",
        replay->player.c_str(), replay->ball, replay->table.c_str(),
        static_cast<long long>(replay->score), replay->time.c_str());
  } else if (mode == FrontMode::kVersus) {
    std::printf(
        "pinball versus: you against %s on '%s', %d balls, seed %llu, scores %s. "
        "F1 for the keys.\n",
        session.match() ? session.match()->agent.c_str() : o.agent.c_str(),
        session.table().name.c_str(), so.balls, static_cast<unsigned long long>(so.seed),
        so.scores_path.c_str());
  } else {
    std::printf("pinball %s: table '%s', seed %llu, scores %s. F1 for the keys.\n",
                front_command_name(mode), session.table().name.c_str(),
                static_cast<unsigned long long>(so.seed), so.scores_path.c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int run_front_end(const FrontOptions& o, FrontMode mode, const std::optional<Replay>& replay,
                  const std::string& table_path) {
  const bool watch = mode == FrontMode::kWatch;
  const char* command = front_command_name(mode);
  view::FrontEndOptions fe = front_end_options(o, mode, replay, table_path);
  const view::SessionOptions& so = fe.session;
  view::Session session(so);
  if (!fe.screenshot.empty()) {
    const int rc = view::run_screenshot(session, fe);
    std::printf("pinball: wrote %s (%d frame%s, seed %llu)\n", fe.screenshot.c_str(), fe.frames,
                fe.frames == 1 ? "" : "s", static_cast<unsigned long long>(so.seed));
    return rc;
  }
  if (!fe.wav.empty()) {
    const int rc = view::run_wav(session, fe);
    std::printf("pinball: wrote %s (%d frame%s, %.3f s of sound, seed %llu)\n", fe.wav.c_str(),
                fe.frames, fe.frames == 1 ? "" : "s", fe.frames / view::kFrameRate,
                static_cast<unsigned long long>(so.seed));
    return rc;
  }
  // The banner once the window is open: without a display, only the error is printed.
  fe.on_open = [&] {
    if (!fe.status) print_banner(o, mode, replay, session, so);
  };
  try {
    const int rc = view::run_window(session, fe);
    if (rc > 128) {
      std::fprintf(stderr, "pinball %s: stopped by signal %d%s\n", command, rc - 128,
                   watch && o.learn ? ("; the learning agent was saved to " + o.load).c_str()
                                    : "; every ball a person finished is in the scores file");
    }
    return rc;
  } catch (const view::NoDisplayError& e) {
    std::fprintf(stderr,
                 "pinball: %s; the window needs an X display. Headless commands work without "
                 "one: eval, check-table, demo, and play/watch --screenshot FILE.png\n",
                 e.what());
    return kExitUsage;
  }
}

void add_front_options(CLI::App* sub, FrontOptions& o, FrontMode mode) {
  const bool watch = mode == FrontMode::kWatch;
  if (mode == FrontMode::kReplay) {
    sub->add_option("--table", o.table,
                    "The replay's table file (default: the shipped table the replay names)")
        ->each([&o](const std::string&) { o.table_given = true; });
  } else {
    sub->add_option(
           "--table", o.table,
           "Table file, or the name of a shipped table (arcade, comet, single, composite); T "
           "cycles through the shipped ones")
        ->capture_default_str();
    sub->add_option("--balls", o.balls,
                    mode == FrontMode::kVersus ? "Balls in the match (each side plays each one)"
                                               : "Balls per game")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    sub->add_option("--seed", o.seed,
                    watch ? "Random seed (unsigned 64-bit), default 1"
                          : "Random seed (unsigned 64-bit), default from the clock (printed)");
  }
  sub->add_option("--speed", o.speed, "Simulation speed, 0.25 .. 64 (+ and - change it)")
      ->check(CLI::Range(view::kMinSpeed, view::kMaxSpeed))
      ->capture_default_str();
  sub->add_option("--player", o.player,
                  mode == FrontMode::kReplay
                      ? "Whose replay: the best (or --latest) of this player (default: you)"
                      : "Your name in the scores file (default: login name)");
  sub->add_option("--scores", o.scores,
                  "Scores file (default $XDG_DATA_HOME/pinball/scores.csv, else "
                  "~/.local/share/pinball/scores.csv)");
  sub->add_option("--screenshot", o.screenshot,
                  "Render offscreen (no display needed), write this PNG after --frames frames, "
                  "exit");
  sub->add_option("--frames", o.frames,
                  "Frames (1/60 s apart) before the screenshot, or of sound with --wav")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sub->add_option("--wav", o.wav,
                  "Render the sound offscreen (no display or sound card needed), write this WAV "
                  "(48 kHz stereo) of --frames frames, exit");
  sub->add_flag("--mute", o.mute, "Start with the sound off (M turns it on and off)");
  sub->add_option("--volume", o.volume, "Sound volume, 0 .. 100")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  sub->add_option("--music-volume", o.music_volume,
                  "Music volume, 0 .. 100 (0: no music; M mutes it with the sound)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  if (mode == FrontMode::kPlay) {
    sub->add_option("--attract-after", o.attract_after,
                    "Seconds with no key, at the start or after GAME OVER, before the attract "
                    "mode (a demo game and the high scores; any key plays)")
        ->check(CLI::Range(1.0, 86400.0))
        ->capture_default_str();
    sub->add_flag("--no-attract", o.no_attract, "No attract mode");
  }
  sub->add_option("--size", o.size, "Window or screenshot size WIDTHxHEIGHT in pixels");
  sub->add_flag("--overlay", o.overlay,
                "Start with the overlay (H) shown: control region, grid, the agent's decision");
  sub->add_flag("--stats", o.stats, "On exit, print frame-time statistics (draw + blit) to stderr");
  sub->add_flag("--status", o.status,
                "Print the window id once mapped and one status line per frame to stdout "
                "(tests, tools)");
}

namespace {

// versus: a learner needs a trained file (--load, or one shipped for the table).
int run_versus(const FrontOptions& o) {
  if (o.load.empty()) {
    const auto a = agent_by_name(o.agent, load_table(resolve_table(o.table)), {}, o.untrained);
    if (dynamic_cast<LearningAgent*>(a.get()) &&
        shipped_agent_path(o.agent, load_table(resolve_table(o.table))).empty()) {
      throw UserError("agent '" + o.agent +
                      "' learns: give its trained file with --load "
                      "FILE (an untrained one only waits)");
    }
  }
  return run_front_end(o, FrontMode::kVersus);
}

int run_watch(const FrontOptions& o) {
  if (o.learn && o.load.empty())
    throw UserError("--learn needs --load FILE (the file to learn into)");
  return run_front_end(o, FrontMode::kWatch);
}

}  // namespace

void add_play_command(CLI::App& app, Registry& registry) {
  const auto [play, o] = add_command<FrontOptions>(
      app, registry, "play",
      "Play at the keyboard in an X11 window (the default command); F1 shows the keys",
      [](const FrontOptions& p) { return run_front_end(p, FrontMode::kPlay); });
  add_front_options(play, *o, FrontMode::kPlay);
}

void add_versus_command(CLI::App& app, Registry& registry) {
  const auto [vs, o] = add_command<FrontOptions>(
      app, registry, "versus",
      "You against an agent on the same balls, in turns, in the window: each ball's two "
      "scores, then the means, the paired difference with its 95% CI and who won",
      run_versus);
  o->balls = 5;
  std::string names;
  for (const auto& n : agent_names()) names += (names.empty() ? "" : ", ") + n;
  vs->add_option("--agent", o->agent, "The opponent: " + names)->required();
  vs->add_option("--load", o->load,
                 "The opponent's file from pinball train (a learner needs one unless it ships "
                 "trained for the table)");
  vs->add_flag("--untrained", o->untrained, "A learner given by name starts fresh, not shipped");
  add_front_options(vs, *o, FrontMode::kVersus);
}

void add_watch_command(CLI::App& app, Registry& registry) {
  const auto [watch, o] = add_command<FrontOptions>(
      app, registry, "watch",
      "Watch an agent play in an X11 window (A cycles players, + and - change the speed)",
      run_watch);
  std::string names;
  for (const auto& n : agent_names()) names += (names.empty() ? "" : ", ") + n;
  watch->add_option("--agent", o->agent, "Agent: " + names)->required();
  watch->add_option("--load", o->load,
                    "The agent's file from pinball train (with --learn: created if missing)");
  watch->add_flag("--untrained", o->untrained,
                  "A learner given by name starts fresh instead of from its shipped trained file");
  watch->add_flag("--learn", o->learn,
                  "Learn while playing; the --load file is saved every 50 balls and on exit");
  add_front_options(watch, *o, FrontMode::kWatch);
}

void add_demo_command(CLI::App& app, Registry& registry) {
  auto* demo = app.add_subcommand(
      "demo", "Headless demo: Flail plays 200 balls on the single table (no display needed)");
  registry.push_back(Command{demo, [] { return run_demo(); }});
}

int run_default() {
  return run_front_end(FrontOptions{}, FrontMode::kPlay);
}

}  // namespace pinball::app
