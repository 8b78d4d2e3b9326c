#pragma once
// The human scores file: one CSV line per ball a person finished, `time,player,table,
// ball_score`, under a header line. Appends only (O_APPEND, one write() per line, fsync), so
// earlier lines are never rewritten; the reader skips damaged lines with a warning. Used by
// the front end (HUD high score) and by `compare` (human baseline); no X11 here.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace pinball {

inline constexpr const char* kScoresHeader = "time,player,table,ball_score";

struct ScoreRecord {
  std::string time;    // ISO-8601 UTC, e.g. 2026-12-12T15:04:05Z
  std::string player;  // the person's name
  std::string table;   // TableSpec::name
  std::int64_t ball_score = 0;
};

// $XDG_DATA_HOME/pinball/scores.csv when XDG_DATA_HOME is set and absolute, else
// $HOME/.local/share/pinball/scores.csv; empty if neither can be determined.
std::string default_scores_path();

// The login name of the user running the process (getlogin / passwd / $USER), or "player".
std::string default_player_name();

// The current time as ISO-8601 UTC with seconds ("YYYY-MM-DDTHH:MM:SSZ").
std::string iso8601_utc_now();

// One CSV line (without the newline) for `r`; fields with commas, quotes or line breaks are
// quoted (RFC 4180), control characters in them become spaces.
std::string format_score_line(const ScoreRecord& r);
// Parses one line written by format_score_line; nullopt if it is damaged (wrong field count,
// bad quoting, empty player or table, time not ISO-8601, score not an integer).
std::optional<ScoreRecord> parse_score_line(const std::string& line);

// Appends `r` to the file at `path`, creating missing directories and the file (with the
// header line) if needed; under an exclusive flock(), one write() of the whole line, then
// fsync. If the file does not
// end in a newline (a torn earlier write) the line starts with ",torn,,,\n", which ends the
// torn line so that it cannot parse. Throws std::runtime_error naming the path and the system
// error.
void append_score(const std::string& path, const ScoreRecord& r);

// Reads every valid record of the file at `path` (a missing file is no records). Damaged
// lines are skipped, and so is a last line without its newline (a torn write, even if it
// parses); `warn` (if set) is called with "path:line: why" for each one, and with
// "path: why" when the file exists but cannot be read (a directory, no permission).
std::vector<ScoreRecord> read_scores(const std::string& path,
                                     const std::function<void(const std::string&)>& warn = {});
// The same from a stream; `name` stands for the file in warnings.
std::vector<ScoreRecord> read_scores(std::istream& in, const std::string& name,
                                     const std::function<void(const std::string&)>& warn = {});

// The best ball score on `table` among `records`, and whose it is; nullopt if none.
struct HighScore {
  std::int64_t score = 0;
  std::string player;
};
std::optional<HighScore> high_score(const std::vector<ScoreRecord>& records,
                                    const std::string& table);

}  // namespace pinball
