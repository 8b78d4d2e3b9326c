// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball replay`: a ball a person played, played again exactly from its replay file (the
// table's fingerprint, the ball's seed, the inputs by tick): in the window, offscreen with
// --screenshot, or headless with --check (the same score and final state, or not). Without a
// file, a player's best (or latest) ball from the replays kept beside the scores file.
#include <cstdio>

#include "commands.hpp"
#include "front.hpp"
#include "pinball/core/check.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::app {

namespace {

struct ReplayOptions {
  FrontOptions front;
  std::string file;
  bool latest = false;
  bool list = false;
  bool check = false;
};

void print_list(const std::vector<ReplayEntry>& entries, const std::string& dir) {
  if (entries.empty()) {
    std::printf("pinball replay: no replays in %s\n", dir.c_str());
    return;
  }
  std::printf("  %-20s  %-12s %-10s %5s %8s  %s\n", "time", "player", "table", "ball", "score",
              "file");
  for (const ReplayEntry& e : entries) {
    const Replay& r = e.header;
    std::printf("  %-20s  %-12s %-10s %5d %8lld  %s\n", r.time.c_str(), r.player.c_str(),
                r.table.c_str(), r.ball, static_cast<long long>(r.score), e.path.c_str());
  }
}

int run_replay_command(ReplayOptions o) {
  const std::string scores = o.front.scores.empty() ? default_scores_path() : o.front.scores;
  const std::string dir = replay_dir_for(scores);
  std::string table_name;  // the table asked for: only its replays
  if (o.front.table_given) table_name = load_table(resolve_table(o.front.table)).name;
  if (o.list) {
    std::vector<ReplayEntry> shown;
    for (ReplayEntry& e : list_replays(dir, [](const std::string& w) {
           std::fprintf(stderr, "pinball replay: warning: %s\n", w.c_str());
         })) {
      if ((o.front.player.empty() || e.header.player == o.front.player) &&
          (table_name.empty() || e.header.table == table_name)) {
        shown.push_back(std::move(e));
      }
    }
    print_list(shown, dir);
    return 0;
  }
  std::string path = o.file;
  if (path.empty()) {
    const std::string player = o.front.player.empty() ? default_player_name() : o.front.player;
    const ReplayEntry e = find_replay(list_replays(dir), player, table_name, !o.latest);
    if (e.path.empty()) {
      throw UserError("no replay of " + player +
                      (table_name.empty() ? "" : " on '" + table_name + "'") + " in " + dir +
                      " (every ball a person finishes is kept there; --list shows them)");
    }
    path = e.path;
  }
  const Replay replay = load_replay(path);
  // Its table: --table, else the shipped table of that name.
  std::string table_path;
  if (o.front.table_given) {
    table_path = resolve_table(o.front.table);
  } else {
    try {
      table_path = resolve_table(replay.table);
    } catch (const UserError&) {
      throw UserError(path + ": played on table '" + replay.table +
                      "', which is no shipped table: give its file with --table FILE");
    }
  }
  const TableSpec table = load_table(table_path);
  check_replay_table(replay, table);  // a changed table: refused, saying why
  if (o.check) {
    const ReplayResult r = run_replay(replay, table);
    std::printf("pinball replay: %s: %lld points in %llu steps (played: %lld in %llu): %s\n",
                path.c_str(), static_cast<long long>(r.score),
                static_cast<unsigned long long>(r.ticks), static_cast<long long>(replay.score),
                static_cast<unsigned long long>(replay.ticks),
                r.same ? "the same ball" : "NOT the same ball");
    if (!r.same && replay.version < 2) {
      std::printf(
          "pinball replay: it was recorded before a tilted ball stopped scoring (replay format "
          "%d): if the ball tilted, that is why\n",
          replay.version);
    }
    return r.same ? 0 : 1;
  }
  o.front.player = replay.player;
  return run_front_end(o.front, FrontMode::kReplay, replay, table_path);
}

}  // namespace

void add_replay_command(CLI::App& app, Registry& registry) {
  const auto [r, o] = add_command<ReplayOptions>(
      app, registry, "replay",
      "Watch a recorded ball again, exactly: a replay file, or a player's best (or latest) "
      "ball; --check replays it headless, --list shows the replays kept",
      run_replay_command);
  r->add_option("file", o->file, "A replay file (default: the player's best ball)");
  r->add_flag("--latest", o->latest, "The player's latest ball instead of the best");
  r->add_flag("--list", o->list, "List the replays kept (of --player, on --table) and exit");
  r->add_flag("--check", o->check,
              "Replay headless and say whether it gives the same score and final state (exit 1 "
              "if not)");
  add_front_options(r, o->front, FrontMode::kReplay);
}

}  // namespace pinball::app
