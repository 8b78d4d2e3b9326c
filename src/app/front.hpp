// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The front-end commands' shared pieces (cmd_play.cpp: play, watch, versus; cmd_replay.cpp):
// their options, and the one function that builds a session and runs it in the window, or
// offscreen for --screenshot and --wav.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "pinball/game/replay.hpp"

namespace pinball::app {

enum class FrontMode { kPlay, kWatch, kVersus, kReplay };

struct FrontOptions {
  std::string table = "arcade";
  int balls = 3;
  std::string player;  // empty: the login name
  std::string scores;  // empty: the default path
  std::string seed;    // empty: play and versus pick one from the clock and print it; watch: 1
  double speed = 1;
  std::string agent;  // watch: the agent to start with; versus: the opponent
  std::string screenshot;
  int frames = 1;
  std::string size;  // "WxH"
  bool stats = false;
  bool status = false;
  bool overlay = false;
  std::string load;           // watch, versus: the agent's file
  bool learn = false;         // watch: learn while playing, save to --load on exit
  bool untrained = false;     // watch, versus: a learner by name starts fresh, not shipped
  bool mute = false;          // start with the sound off
  int volume = 70;            // 0..100
  int music_volume = 50;      // 0..100 (view::kMusicVolume)
  double attract_after = 20;  // s without a key before the attract mode (view::kAttractSeconds)
  bool no_attract = false;    // --no-attract
  std::string wav;            // render the sound offscreen to this WAV file
  bool table_given = false;   // --table was on the command line (replay: else the replay's)
};

// The options every front-end command shares (table, seed, speed, scores, size, screenshot,
// sound, status); `mode` words the help.
void add_front_options(CLI::App* sub, FrontOptions& o, FrontMode mode);
// Builds the session for `mode` and runs it: in the window (the banner is printed once the
// window exists), or offscreen for --screenshot / --wav. `replay` is the replay mode's ball
// and `table_path` its table file. Returns the exit code; UserError for bad input.
int run_front_end(const FrontOptions& o, FrontMode mode, const std::optional<Replay>& replay = {},
                  const std::string& table_path = "");

}  // namespace pinball::app
