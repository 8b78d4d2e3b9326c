// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Replays: one ball a person played, recorded so that it can be played again exactly. A ball
// starts from its own world seed (the front end reseeds the world at every person's launch),
// so a replay needs only the table (checked by its fingerprint), that seed, the settings
// that matter (the ball's time limit, the flippers held at the launch) and every input by
// tick: flipper presses and releases, the launch with its plunger strength, nudges. The
// simulation is deterministic, so the inputs applied at the same ticks give the same ball,
// bit for bit. Text files (docs/frontend.md, "Replays"), kept beside the scores file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pinball/game/game.hpp"

namespace pinball {

// 2 since 2026-12-20: a tilted ball scores nothing more (Game). Version 1 files are read too;
// a version-1 ball that tilted and then scored plays differently now, which `replay --check`
// says.
// 3 since 2026-12-25: the ball's carry-over from the balls before it (Game::carry: the lit
// skill lane, modes, lock, ...), on a `carry` line.
inline constexpr int kReplayVersion = 3;
// A ball with more inputs than this is not saved (a 30-minute ball of 10 presses a second
// has 36,000); a file is then at most about 1 MB.
inline constexpr std::size_t kMaxReplayInputs = 50000;
// Replays kept per player and table: the best and the latest (store_replay removes the rest).
inline constexpr int kKeepBestReplays = 10;
inline constexpr int kKeepLatestReplays = 20;

struct Replay {
  std::string table;                // TableSpec::name
  std::uint64_t fingerprint = 0;    // TableSpec::fingerprint() of the table it was played on
  std::string player;               // who played it
  std::string time;                 // when the ball ended, ISO-8601 UTC
  std::string game;                 // the game id, as in the scores file
  int ball = 1;                     // its launch number in that game
  int balls_per_game = 3;           // the game's setting
  std::uint64_t seed = 0;           // the world's seed at the launch
  double time_limit = 0;            // World::time_limit() during the ball, s
  double speed = 1;                 // the simulation speed it was played at (for the record)
  bool held[2] = {false, false};    // flippers held when it was launched
  std::vector<std::int64_t> carry;  // Game::carry() at the launch (empty in files before 3)
  std::vector<Input> inputs;        // ticks counted from the launch (0: the launch itself)
  std::int64_t score = 0;           // the ball's score
  std::uint64_t ticks = 0;          // physics steps from the launch to the end
  std::uint64_t final_hash = 0;     // World::state_hash() when the ball ended
  int version = kReplayVersion;     // of the file it was read from
};

// The replay as text, and back. parse_replay throws UserError("NAME:LINE: why") for anything
// but a well-formed file of this version; with `header_only` it stops before the inputs.
std::string format_replay(const Replay& r);
Replay parse_replay(const std::string& text, const std::string& name, bool header_only = false);
// Writes atomically (write_file_atomic); throws UserError.
void save_replay(const std::string& path, const Replay& r);
// Reads and parses; throws UserError naming the file.
Replay load_replay(const std::string& path, bool header_only = false);

// Throws UserError, saying why, unless `table` is the table `r` was recorded on: another
// name, or the same name with another fingerprint (the table file was changed since).
void check_replay_table(const Replay& r, const TableSpec& table);

// Records the balls a person plays on `game`: attaches the game's input log (the recorder
// must outlive its use of the game; the destructor detaches it).
class BallRecorder {
 public:
  explicit BallRecorder(Game& game);
  ~BallRecorder();
  BallRecorder(const BallRecorder&) = delete;
  BallRecorder& operator=(const BallRecorder&) = delete;
  // Call right before Game::launch: reseeds the world with `seed` and notes the tick, the
  // held flippers and the time limit.
  void begin(std::uint64_t seed);
  bool recording() const { return recording_; }
  // The simulation speed changed (or is) `speed` during the ball: the replay records the one
  // furthest from 1x (by ratio), so a ball played partly in slow motion says so.
  void note_speed(double speed);
  double speed() const { return speed_; }
  // Call when the ball ended: its replay (inputs since begin, ticks from it). Stops recording.
  Replay finish(const std::string& player, const std::string& time, const std::string& game_id,
                int ball);
  // Stops without a replay (the ball was taken over, or the game reset).
  void cancel();
  // Inputs of the ball so far (more than kMaxReplayInputs: the replay will not be saved).
  std::size_t inputs() const { return log_.size() - start_; }

 private:
  Game& game_;
  std::vector<Input> log_;
  bool recording_ = false;
  std::size_t start_ = 0;
  std::uint64_t tick0_ = 0, seed_ = 0;
  bool held_[2] = {false, false};
  std::vector<std::int64_t> carry_;
  double time_limit_ = 0, speed_ = 1;
};

// Plays a replay on a game of its table: start() sets the game up as it was at the launch,
// then each step() applies the inputs of the current tick and runs one physics step, until
// done(). The front end steps it at its clock; run_replay runs it at once.
class ReplayPlayer {
 public:
  // Throws UserError if `game` is not on the replay's table (check_replay_table).
  ReplayPlayer(const Replay& r, Game& game);
  void start();
  void step();
  bool done() const { return done_; }
  std::uint64_t tick() const { return game_.ticks(); }
  const Replay& replay() const { return r_; }

 private:
  void apply_inputs();

  Replay r_;
  Game& game_;
  std::size_t next_ = 0;
  bool launched_ = false, done_ = false;
};

struct ReplayResult {
  std::int64_t score = 0;
  std::uint64_t ticks = 0;
  std::uint64_t final_hash = 0;
  bool same = false;  // score, ticks and final state hash all as recorded
};
// Replays `r` headless on `table` (checked first, throws UserError).
ReplayResult run_replay(const Replay& r, const TableSpec& table);

// Where replays are kept: the folder "replays" beside the scores file.
std::string replay_dir_for(const std::string& scores_path);
// A replay file on disk with its header (no inputs).
struct ReplayEntry {
  std::string path;
  Replay header;
};
// Every *.replay in `dir` (a missing folder: none), oldest first; unreadable ones are
// skipped with `warn`.
std::vector<ReplayEntry> list_replays(const std::string& dir,
                                      const std::function<void(const std::string&)>& warn = {});
// Saves `r` in `dir` (created if missing) and then removes that player's replays on that
// table beyond the kKeepBestReplays best and the kKeepLatestReplays latest. Returns the path;
// throws UserError if it cannot be written, or if `r` has more than kMaxReplayInputs inputs.
std::string store_replay(const std::string& dir, const Replay& r);
// The best (highest score; the latest of equals) or the latest replay of `player` on the
// table named `table` (either may be empty: any); nullopt-like empty path if none.
ReplayEntry find_replay(const std::vector<ReplayEntry>& entries, const std::string& player,
                        const std::string& table, bool best);

}  // namespace pinball
