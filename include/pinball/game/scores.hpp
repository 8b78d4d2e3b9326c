// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The scores file: one CSV line per ball finished, under a header line:
//   time,player,kind,table,fingerprint,game,ball,balls,speed,ball_score,game_score,initials
// (docs/frontend.md, "Scores file"). The first format, `time,player,table,ball_score`, is
// still read: each line is read by its field count (4: the old format, 12: this one), so an
// old file keeps its old header and gets new lines appended. Appends only (O_APPEND, one
// write() per line, fsync), so earlier lines are never rewritten; the reader skips damaged
// lines with a warning. Used by the front end (HUD high scores) and by `compare`; no X11.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace pinball {

inline constexpr const char* kScoresHeader =
    "time,player,kind,table,fingerprint,game,ball,balls,speed,ball_score,game_score,initials";
// The first format's header (a file that starts with it is read; new lines are appended).
inline constexpr const char* kScoresHeaderV1 = "time,player,table,ball_score";

// Who played a ball: a person at the keyboard, or an agent (in `pinball versus`).
enum class PlayerKind : std::uint8_t { kPerson, kAgent };
const char* to_string(PlayerKind k);

// One line. Fields the old format does not have are "not recorded": empty in the file.
struct ScoreRecord {
  std::string time;    // ISO-8601 UTC, e.g. 2026-12-12T15:04:05Z
  std::string player;  // the person's name (--player, the login name) or the agent's
  std::string table;   // TableSpec::name
  std::int64_t ball_score = 0;
  PlayerKind kind = PlayerKind::kPerson;
  std::optional<std::uint64_t> fingerprint{};  // TableSpec::fingerprint(), 16 hex digits
  std::string game{};                          // the game (or versus match) the ball belongs to
  int ball = 0;                                // 1-based launch in its game; 0: not recorded
  int balls = 0;                               // balls per game (--balls); 0: not recorded
  double speed = 0;                            // simulation speed it was played at; 0: not recorded
  std::optional<std::int64_t> game_score{};    // the game's total after this ball
  std::string initials{};                      // up to 3 letters, A-Z, entered for a new high game
  bool old_format() const { return speed == 0; }
};

// $XDG_DATA_HOME/pinball/scores.csv when XDG_DATA_HOME is set and absolute, else
// $HOME/.local/share/pinball/scores.csv; empty if neither can be determined.
std::string default_scores_path();

// The login name of the user running the process (getlogin / passwd / $USER), or "player".
std::string default_player_name();

// The current time as ISO-8601 UTC with seconds ("YYYY-MM-DDTHH:MM:SSZ").
std::string iso8601_utc_now();

// One CSV line (without the newline) for `r`, always in the current 12-field format; fields
// with commas, quotes or line breaks are quoted (RFC 4180), control characters in them
// become spaces; fields not recorded are empty.
std::string format_score_line(const ScoreRecord& r);
// Parses one line of either format; nullopt if it is damaged (a field count other than 4 or
// 12, bad quoting, empty player or table, time not ISO-8601, a number that is not one, an
// unknown kind, a fingerprint that is not 16 hex digits, initials other than 0..3 of A-Z).
std::optional<ScoreRecord> parse_score_line(const std::string& line);

// Appends `r` to the file at `path`, creating missing directories and the file (with the
// header line) if needed; under an exclusive flock(), one write() of the whole line, then
// fsync. If the file does not
// end in a newline (a torn earlier write) the line starts with ",torn,,,\n", which ends the
// torn line so that it cannot parse. Throws std::runtime_error naming the path and the system
// error.
void append_score(const std::string& path, const ScoreRecord& r);

// The largest scores file read: 1 GiB, some ten million balls (read_small_file, core/file.hpp).
inline constexpr std::size_t kMaxScoresBytes = std::size_t{1} << 30;

// Reads every valid record of the file at `path` (a missing file is no records). Damaged
// lines are skipped, and so is a last line without its newline (a torn write, even if it
// parses); `warn` (if set) is called with "path:line: why" for each one, and with
// "path: why: no scores read" when the file exists but cannot be read (a directory, no
// permission, over kMaxScoresBytes).
std::vector<ScoreRecord> read_scores(const std::string& path,
                                     const std::function<void(const std::string&)>& warn = {});
// The same from a stream; `name` stands for the file in warnings.
std::vector<ScoreRecord> read_scores(std::istream& in, const std::string& name,
                                     const std::function<void(const std::string&)>& warn = {});

// How a line counts for people's figures on one table (compare, the HUD): only kCounts does.
enum class HumanUse : std::uint8_t {
  kCounts,        // a person's ball on this table, at 1x
  kOtherTable,    // another table's name
  kAgent,         // an agent's ball (versus)
  kOtherVersion,  // the same name, another fingerprint: the table was changed since
  kOtherSpeed,    // played at a speed other than 1x (slow motion makes it easier)
  kSpeedUnknown,  // the old format, which did not record the speed
};
HumanUse human_use(const ScoreRecord& r, const std::string& table, std::uint64_t fingerprint);

// A high score and whose it is; `initials` when entered, else empty (then show `player`).
struct HighScore {
  std::int64_t score = 0;
  std::string player;
  std::string initials;
  std::string game;
  const std::string& shown_name() const { return initials.empty() ? player : initials; }
};
// People's best game total and best single ball on a table, as the HUD shows them. A game is
// the lines of one `game` id and player; it counts for `game` when every one of its lines
// counts (human_use) and it has `balls` balls per game; its total is its largest game_score.
// A game or ball of 0 points is no best.
struct BestScores {
  std::optional<HighScore> game, ball;
};
BestScores best_scores(const std::vector<ScoreRecord>& records, const std::string& table,
                       std::uint64_t fingerprint, int balls);

// How many games a table's high-score table holds.
inline constexpr std::size_t kTopGames = 10;
// People's best games on a table (counted as best_scores counts them), best first, at most
// `n`; of equal totals the one first in (game id, player) order, so the first is
// best_scores().game.
std::vector<HighScore> top_games(const std::vector<ScoreRecord>& records, const std::string& table,
                                 std::uint64_t fingerprint, int balls, std::size_t n = kTopGames);
// The place (1-based) a game of `total` points takes among `top` (best first), below the
// games there with as many points; 0 if it is not among the first `n`, or scored nothing.
int rank_among(std::int64_t total, const std::vector<HighScore>& top, std::size_t n = kTopGames);

}  // namespace pinball
