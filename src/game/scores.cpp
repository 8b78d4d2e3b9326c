// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/game/scores.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "pinball/core/check.hpp"
#include "pinball/core/file.hpp"
#include "pinball/core/text.hpp"

namespace pinball {

namespace {

// Ends a torn last line so that it can never parse (see append_score).
constexpr const char* kTornEnd = ",torn,,,\n";

std::string sys_error(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

bool needs_quotes(const std::string& s) {
  return s.find_first_of(",\"\r\n") != std::string::npos || (!s.empty() && (s.front() == ' '));
}

std::string csv_field(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  if (!needs_quotes(s)) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// Splits one CSV line (RFC 4180 quoting); nullopt on bad quoting.
std::optional<std::vector<std::string>> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  std::size_t i = 0;
  bool quoted_field = false;
  while (i < line.size()) {
    const char c = line[i];
    if (c == '"' && fields.back().empty() && !quoted_field) {
      quoted_field = true;
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        fields.back() += line[i++];
      }
      if (!closed) return std::nullopt;
      if (i < line.size() && line[i] != ',') return std::nullopt;
      continue;
    }
    if (c == ',') {
      fields.emplace_back();
      quoted_field = false;
    } else {
      if (quoted_field || c == '"') return std::nullopt;
      fields.back() += c;
    }
    ++i;
  }
  return fields;
}

bool is_iso8601_utc(const std::string& t) {
  // YYYY-MM-DDTHH:MM:SSZ: a 0 in the pattern stands for any digit, the rest for itself.
  constexpr std::string_view kPattern = "0000-00-00T00:00:00Z";
  if (t.size() != kPattern.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (kPattern[i] == '0' ? (c < '0' || c > '9') : c != kPattern[i]) return false;
  }
  return true;
}

// Writes all of [data, data + n) with one write() call where the kernel allows it (regular
// files take it whole); loops only on a short write.
void write_all(int fd, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(sys_error("cannot write", path));
    }
    done += static_cast<std::size_t>(w);
  }
}

// Creates `path` holding just the header line, atomically: the header goes into a private
// temporary file that link() then puts in place. A writer that opens the file therefore always
// finds the header already there (with O_CREAT | O_EXCL and a separate write, a second process
// could append its line between the creation and the header). If another process created the
// file first, link() fails with EEXIST and its file stands.
void create_with_header(const std::string& path) {
  static std::atomic<int> counter{0};
  const std::string tmp =
      path + ".new." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(sys_error("cannot create", path));
  try {
    write_all(fd, std::string(kScoresHeader) + "\n", path);
    if (::fsync(fd) != 0) throw std::runtime_error(sys_error("cannot fsync", path));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (::link(tmp.c_str(), path.c_str()) != 0 && errno != EEXIST) {
    // A file system without hard links: fall back to an exclusive create and one write.
    const int err = errno;
    ::unlink(tmp.c_str());
    const int fd2 = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd2 < 0) {
      if (errno == EEXIST) return;
      errno = err;
      throw std::runtime_error(sys_error("cannot create", path));
    }
    try {
      write_all(fd2, std::string(kScoresHeader) + "\n", path);
    } catch (...) {
      ::close(fd2);
      throw;
    }
    ::close(fd2);
    return;
  }
  ::unlink(tmp.c_str());
}

}  // namespace

std::string default_scores_path() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && xdg[0] == '/') return std::string(xdg) + "/pinball/scores.csv";
  const char* home = std::getenv("HOME");
  std::string h = home && home[0] ? home : "";
  if (h.empty()) {
    if (const passwd* pw = getpwuid(getuid()); pw && pw->pw_dir) h = pw->pw_dir;
  }
  if (h.empty()) return "";
  return h + "/.local/share/pinball/scores.csv";
}

std::string default_player_name() {
  if (const char* l = getlogin(); l && l[0]) return l;
  if (const passwd* pw = getpwuid(getuid()); pw && pw->pw_name && pw->pw_name[0]) {
    return pw->pw_name;
  }
  if (const char* u = std::getenv("USER"); u && u[0]) return u;
  return "player";
}

std::string iso8601_utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

const char* to_string(PlayerKind k) {
  return k == PlayerKind::kAgent ? "agent" : "person";
}

std::string format_score_line(const ScoreRecord& r) {
  const std::string fp = r.fingerprint ? hex64(*r.fingerprint) : std::string();
  std::string speed;
  if (r.speed > 0) {
    char b[32];
    const auto res = std::to_chars(b, b + sizeof b, r.speed);
    speed.assign(b, res.ptr);
  }
  const auto count = [](int n) { return n > 0 ? std::to_string(n) : std::string(); };
  std::string line = csv_field(r.time);
  for (const std::string& f :
       {csv_field(r.player), std::string(to_string(r.kind)), csv_field(r.table), fp,
        csv_field(r.game), count(r.ball), count(r.balls), speed, std::to_string(r.ball_score),
        r.game_score ? std::to_string(*r.game_score) : std::string(), csv_field(r.initials)}) {
    line += ',';
    line += f;
  }
  return line;
}

namespace {

// A non-negative integer, the whole field.
template <typename Int>
bool parse_int(const std::string& s, Int& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && ptr == s.data() + s.size() && out >= 0;
}

// The 12-field format's fields after time, player (index 2 on).
bool parse_new_fields(const std::vector<std::string>& f, ScoreRecord& r) {
  if (f[2] == "person") {
    r.kind = PlayerKind::kPerson;
  } else if (f[2] == "agent") {
    r.kind = PlayerKind::kAgent;
  } else {
    return false;
  }
  r.table = f[3];
  if (!f[4].empty()) {
    if (f[4].size() != 16) return false;
    std::uint64_t fp = 0;
    auto [ptr, ec] = std::from_chars(f[4].data(), f[4].data() + 16, fp, 16);
    if (ec != std::errc() || ptr != f[4].data() + 16) return false;
    r.fingerprint = fp;
  }
  r.game = f[5];
  if (!f[6].empty() && (!parse_int(f[6], r.ball) || r.ball < 1)) return false;
  if (!f[7].empty() && (!parse_int(f[7], r.balls) || r.balls < 1)) return false;
  if (!f[8].empty()) {
    const std::string& v = f[8];
    auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), r.speed);
    if (ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(r.speed) ||
        r.speed <= 0) {
      return false;
    }
  }
  if (!parse_int(f[9], r.ball_score)) return false;
  if (!f[10].empty()) {
    std::int64_t g = 0;
    if (!parse_int(f[10], g)) return false;
    r.game_score = g;
  }
  r.initials = f[11];
  if (r.initials.size() > 3) return false;
  for (char c : r.initials) {
    if (c < 'A' || c > 'Z') return false;
  }
  return true;
}

}  // namespace

std::optional<ScoreRecord> parse_score_line(const std::string& raw) {
  std::string line = raw;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  auto f = split_csv(line);
  if (!f || (f->size() != 4 && f->size() != 12)) return std::nullopt;
  ScoreRecord r;
  r.time = (*f)[0];
  r.player = (*f)[1];
  if (f->size() == 4) {
    r.table = (*f)[2];
    if (!parse_int((*f)[3], r.ball_score)) return std::nullopt;
  } else if (!parse_new_fields(*f, r)) {
    return std::nullopt;
  }
  if (!is_iso8601_utc(r.time) || r.player.empty() || r.table.empty()) return std::nullopt;
  return r;
}

void append_score(const std::string& path, const ScoreRecord& r) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec)
      throw std::runtime_error("cannot create " + p.parent_path().string() + ": " + ec.message());
  }
  std::string data = format_score_line(r) + "\n";
  int fd = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0 && errno == ENOENT) {
    create_with_header(path);
    fd = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  }
  if (fd < 0) throw std::runtime_error(sys_error("cannot open", path));
  // Writers take turns (an advisory lock, released by close or by the kernel if we die): the
  // look at the last byte below must not see another writer's line half copied (its size
  // grows page by page), which would be taken for a torn line.
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
  // After a torn write the file does not end in a newline. Ending that line with a bare
  // newline could complete it into a record that parses ("...,dan,single,1" torn from "12"),
  // so it is ended with four more fields, the first "torn": whatever was cut, the line has an
  // unclosed quote, or 5 to 11 fields, or 13 or more (neither format's count), or exactly 12
  // with "torn" as its speed, which is no number: it is always skipped as damaged.
  struct stat st {};
  if (::fstat(fd, &st) == 0 && st.st_size > 0) {
    char last = '\n';
    if (::pread(fd, &last, 1, st.st_size - 1) == 1 && last != '\n') data = kTornEnd + data;
  }
  try {
    write_all(fd, data, path);
    if (::fsync(fd) != 0) throw std::runtime_error(sys_error("cannot fsync", path));
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw std::runtime_error(sys_error("cannot close", path));
}

std::vector<ScoreRecord> read_scores(const std::string& path,
                                     const std::function<void(const std::string&)>& warn) {
  std::optional<std::string> text;
  try {
    text = read_small_file_if_any(path, kMaxScoresBytes, "scores file");
  } catch (const UserError& e) {
    if (warn) warn(std::string(e.what()) + ": no scores read");
    return {};
  }
  if (!text) return {};  // no file: no scores yet
  std::istringstream in(std::move(*text));
  return read_scores(in, path, warn);
}

std::vector<ScoreRecord> read_scores(std::istream& in, const std::string& name,
                                     const std::function<void(const std::string&)>& warn) {
  std::vector<ScoreRecord> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    // getline hit the end before a newline: the last write was cut short. Even a line that
    // parses may have lost digits of its score, so it is never counted.
    const bool torn = in.eof();
    if (n == 1) {
      std::string head = line;
      if (!head.empty() && head.back() == '\r') head.pop_back();
      if (head == kScoresHeader || head == kScoresHeaderV1) continue;
    }
    if (line.empty() || line == "\r") continue;
    if (torn) {
      if (warn) warn(name + ":" + std::to_string(n) + ": torn last line skipped (no newline)");
    } else if (auto r = parse_score_line(line)) {
      out.push_back(std::move(*r));
    } else if (warn) {
      warn(name + ":" + std::to_string(n) + ": damaged line skipped");
    }
  }
  return out;
}

HumanUse human_use(const ScoreRecord& r, const std::string& table, std::uint64_t fingerprint) {
  if (r.table != table) return HumanUse::kOtherTable;
  if (r.kind == PlayerKind::kAgent) return HumanUse::kAgent;
  if (r.fingerprint && *r.fingerprint != fingerprint) return HumanUse::kOtherVersion;
  if (r.old_format()) return HumanUse::kSpeedUnknown;
  if (r.speed != 1) return HumanUse::kOtherSpeed;
  return HumanUse::kCounts;
}

namespace {
// People's games on a table as best_scores counts them, in the order of their (game, player)
// keys; and the best single ball.
struct Counted {
  std::vector<HighScore> games;
  std::optional<HighScore> ball;
};
Counted counted_games(const std::vector<ScoreRecord>& records, const std::string& table,
                      std::uint64_t fingerprint, int balls) {
  Counted out;
  struct Game {
    bool counts = true;
    std::int64_t total = 0;
    const ScoreRecord* last = nullptr;
  };
  std::map<std::pair<std::string, std::string>, Game> games;  // (game, player)
  for (const ScoreRecord& r : records) {
    const bool counts = human_use(r, table, fingerprint) == HumanUse::kCounts;
    // A ball or a game of no points is nobody's best (the HUD said "HIGH GAME 0").
    if (counts && r.ball_score > 0 && (!out.ball || r.ball_score > out.ball->score)) {
      out.ball = HighScore{r.ball_score, r.player, "", r.game};
    }
    if (r.game.empty() || r.table != table || r.kind != PlayerKind::kPerson) continue;
    Game& g = games[{r.game, r.player}];
    g.counts = g.counts && counts && r.balls == balls && r.game_score.has_value();
    if (r.game_score && *r.game_score >= g.total) {
      g.total = *r.game_score;
      g.last = &r;
    }
  }
  for (const auto& [key, g] : games) {
    if (!g.counts || !g.last || g.total <= 0) continue;
    out.games.push_back(HighScore{g.total, g.last->player, g.last->initials, key.first});
  }
  return out;
}
}  // namespace

BestScores best_scores(const std::vector<ScoreRecord>& records, const std::string& table,
                       std::uint64_t fingerprint, int balls) {
  Counted c = counted_games(records, table, fingerprint, balls);
  BestScores best;
  best.ball = c.ball;
  for (const HighScore& g : c.games) {
    if (!best.game || g.score > best.game->score) best.game = g;
  }
  return best;
}

std::vector<HighScore> top_games(const std::vector<ScoreRecord>& records, const std::string& table,
                                 std::uint64_t fingerprint, int balls, std::size_t n) {
  std::vector<HighScore> games = counted_games(records, table, fingerprint, balls).games;
  // Best first; of equal totals the one first in (game, player) order, as the HUD's high game
  // always was.
  std::stable_sort(games.begin(), games.end(),
                   [](const HighScore& a, const HighScore& b) { return a.score > b.score; });
  if (games.size() > n) games.resize(n);
  return games;
}

int rank_among(std::int64_t total, const std::vector<HighScore>& top, std::size_t n) {
  if (total <= 0) return 0;
  std::size_t above = 0;
  for (const HighScore& h : top) above += h.score >= total ? 1 : 0;
  return above < n ? static_cast<int>(above) + 1 : 0;
}

}  // namespace pinball
