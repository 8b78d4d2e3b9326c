// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/game/replay.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pinball/core/check.hpp"
#include "pinball/core/file.hpp"
#include "pinball/core/text.hpp"

namespace pinball {

namespace {

constexpr const char* kMagic = "pinball replay";

// Exact text of a double (hexadecimal floating point, read back bit for bit by strtod).
std::string exact(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return s;
}

// Reads "key value" lines with their numbers, throwing "name:line: why".
class Reader {
 public:
  Reader(const std::string& text, const std::string& name) : in_(text), name_(name) {}
  [[noreturn]] void fail(const std::string& why) const {
    throw UserError(name_ + ":" + std::to_string(line_) + ": " + why);
  }
  std::string next() {
    std::string l;
    if (!std::getline(in_, l)) {
      ++line_;
      fail("the file ends early (a replay ends with 'end')");
    }
    ++line_;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }
  // The value of the next line, which must start with `key` and a space.
  std::string value(const std::string& key) {
    const std::string l = next();
    if (l.rfind(key + " ", 0) != 0 && l != key) fail("expected '" + key + " ...', got '" + l + "'");
    return l.size() > key.size() ? l.substr(key.size() + 1) : "";
  }
  std::uint64_t u64(const std::string& key, int base = 10) {
    const std::string v = value(key);
    return to_u64(v, key, base);
  }
  std::uint64_t to_u64(const std::string& v, const std::string& what, int base = 10) const {
    char* end = nullptr;
    errno = 0;
    const unsigned long long x = std::strtoull(v.c_str(), &end, base);
    if (v.empty() || v[0] == '-' || v[0] == '+' || v[0] == ' ' || errno != 0 ||
        end != v.c_str() + v.size()) {
      fail(what + ": '" + v + "' is not an unsigned integer");
    }
    return x;
  }
  double real(const std::string& key) {
    const std::string v = value(key);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x)) {
      fail(key + ": '" + v + "' is not a number");
    }
    return x;
  }

 private:
  std::istringstream in_;
  std::string name_;
  int line_ = 0;
};

Input parse_input(Reader& rd, const std::string& l) {
  std::istringstream ls(l);
  std::string tick, kind, a, b, extra;
  ls >> tick >> kind >> a >> b >> extra;
  Input in;
  in.tick = rd.to_u64(tick, "input tick");
  if (kind == "launch" && !a.empty() && b.empty()) {
    in.kind = Input::Kind::kLaunch;
    char* end = nullptr;
    in.strength = std::strtod(a.c_str(), &end);
    if (end != a.c_str() + a.size() || !(in.strength >= 0 && in.strength <= 1)) {
      rd.fail("launch strength '" + a + "' is not a number in [0, 1]");
    }
  } else if (kind == "flip" && (a == "0" || a == "1") && (b == "0" || b == "1") && extra.empty()) {
    in.kind = Input::Kind::kFlipper;
    in.arg = a == "1" ? 1 : 0;
    in.on = b == "1";
  } else if (kind == "nudge" && (a == "0" || a == "1" || a == "2") && b.empty()) {
    in.kind = Input::Kind::kNudge;
    in.arg = a[0] - '0';
  } else {
    rd.fail("not an input ('TICK launch STRENGTH', 'TICK flip SIDE 0|1', 'TICK nudge DIR'): '" + l +
            "'");
  }
  return in;
}

std::string sanitise(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out.substr(0, 40);
}

// "N v1 ... vN": the carry line's numbers.
std::vector<std::int64_t> parse_carry(Reader& rd, const std::string& line) {
  std::istringstream in(line);
  std::size_t n = 0;
  std::vector<std::int64_t> out;
  if (!(in >> n) || n > 64) rd.fail("carry: expected a count (at most 64) and its numbers");
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t v = 0;
    if (!(in >> v)) rd.fail("carry: " + std::to_string(n) + " numbers expected");
    out.push_back(v);
  }
  std::string rest;
  if (in >> rest) rd.fail("carry: more than " + std::to_string(n) + " numbers");
  return out;
}

}  // namespace

std::string format_replay(const Replay& r) {
  std::ostringstream o;
  o << kMagic << " " << kReplayVersion << "\n"
    << "table " << one_line(r.table) << "\n"
    << "fingerprint " << hex64(r.fingerprint) << "\n"
    << "player " << one_line(r.player) << "\n"
    << "time " << one_line(r.time) << "\n"
    << "game " << one_line(r.game) << "\n"
    << "ball " << r.ball << "\n"
    << "balls " << r.balls_per_game << "\n"
    << "seed " << r.seed << "\n"
    << "time_limit " << exact(r.time_limit) << "\n"
    << "speed " << exact(r.speed) << "\n"
    << "held " << (r.held[0] ? 1 : 0) << " " << (r.held[1] ? 1 : 0) << "\n"
    << "carry " << r.carry.size();
  for (std::int64_t v : r.carry) o << " " << v;
  o << "\n"
    << "score " << r.score << "\n"
    << "ticks " << r.ticks << "\n"
    << "hash " << hex64(r.final_hash) << "\n"
    << "inputs " << r.inputs.size() << "\n";
  for (const Input& in : r.inputs) {
    o << in.tick << " ";
    switch (in.kind) {
      case Input::Kind::kLaunch:
        o << "launch " << exact(in.strength);
        break;
      case Input::Kind::kFlipper:
        o << "flip " << in.arg << " " << (in.on ? 1 : 0);
        break;
      case Input::Kind::kNudge:
        o << "nudge " << in.arg;
        break;
    }
    o << "\n";
  }
  o << "end\n";
  return o.str();
}

Replay parse_replay(const std::string& text, const std::string& name, bool header_only) {
  Reader rd(text, name);
  const std::string magic = rd.next();
  if (magic.rfind(kMagic, 0) != 0)
    rd.fail("not a pinball replay (no '" + std::string(kMagic) + "' line)");
  int version = 0;
  for (int v = 1; v <= kReplayVersion; ++v) {
    if (magic == std::string(kMagic) + " " + std::to_string(v)) version = v;
  }
  if (version == 0) {
    rd.fail("replay format '" + magic.substr(std::strlen(kMagic)) +
            "' is not one this pinball reads (1 to " + std::to_string(kReplayVersion) + ")");
  }
  Replay r;
  r.version = version;
  r.table = rd.value("table");
  r.fingerprint = rd.u64("fingerprint", 16);
  r.player = rd.value("player");
  r.time = rd.value("time");
  r.game = rd.value("game");
  r.ball = static_cast<int>(std::min<std::uint64_t>(rd.u64("ball"), 1000000));
  r.balls_per_game = static_cast<int>(std::min<std::uint64_t>(rd.u64("balls"), 1000000));
  if (r.table.empty() || r.ball < 1 || r.balls_per_game < 1)
    rd.fail("table, ball or balls missing");
  r.seed = rd.u64("seed");
  r.time_limit = rd.real("time_limit");
  r.speed = rd.real("speed");
  if (!(r.time_limit > 0) || !(r.speed > 0)) rd.fail("time_limit and speed must be positive");
  const std::string held = rd.value("held");
  if (held.size() != 3 || held[1] != ' ' || (held[0] != '0' && held[0] != '1') ||
      (held[2] != '0' && held[2] != '1')) {
    rd.fail("held: expected two 0/1 flags, got '" + held + "'");
  }
  r.held[0] = held[0] == '1';
  r.held[1] = held[2] == '1';
  if (version >= 3) r.carry = parse_carry(rd, rd.value("carry"));
  r.score = static_cast<std::int64_t>(rd.u64("score"));
  r.ticks = rd.u64("ticks");
  r.final_hash = rd.u64("hash", 16);
  const std::uint64_t n = rd.u64("inputs");
  if (n > kMaxReplayInputs) rd.fail("more than " + std::to_string(kMaxReplayInputs) + " inputs");
  if (header_only) return r;
  r.inputs.reserve(static_cast<std::size_t>(n));
  for (std::uint64_t i = 0; i < n; ++i) {
    Input in = parse_input(rd, rd.next());
    if (!r.inputs.empty() && in.tick < r.inputs.back().tick) rd.fail("inputs out of tick order");
    r.inputs.push_back(in);
  }
  if (rd.next() != "end") rd.fail("expected 'end' after the inputs");
  return r;
}

void save_replay(const std::string& path, const Replay& r) {
  write_file_atomic(path, format_replay(r), "replay");
}

Replay load_replay(const std::string& path, bool header_only) {
  return parse_replay(read_small_file(path, std::size_t{4} << 20, "replay"), path, header_only);
}

void check_replay_table(const Replay& r, const TableSpec& table) {
  if (r.table != table.name) {
    throw UserError("this replay was played on table '" + r.table + "', not on '" + table.name +
                    "' (give --table " + r.table + ")");
  }
  if (r.fingerprint != table.fingerprint()) {
    throw UserError("this replay was played on table '" + r.table +
                    "' as it was then (fingerprint " + hex64(r.fingerprint) +
                    "); the table has changed since (fingerprint " + hex64(table.fingerprint()) +
                    "), so the same inputs would not give the same ball: refused");
  }
}

BallRecorder::BallRecorder(Game& game) : game_(game) {
  game_.set_input_log(&log_);
}

BallRecorder::~BallRecorder() {
  game_.set_input_log(nullptr);
}

void BallRecorder::begin(std::uint64_t seed) {
  log_.clear();
  start_ = 0;
  tick0_ = game_.ticks();
  seed_ = seed;
  game_.world().rng().reseed(seed);
  for (int s = 0; s < 2; ++s) held_[s] = game_.world().flipper_up(s);
  carry_ = game_.carry();
  time_limit_ = game_.world().time_limit();
  speed_ = 1;
  recording_ = true;
}

void BallRecorder::note_speed(double speed) {
  if (!recording_ || !(speed > 0)) return;
  const auto ratio = [](double s) { return std::max(s, 1 / s); };
  if (ratio(speed) > ratio(speed_)) speed_ = speed;
}

Replay BallRecorder::finish(const std::string& player, const std::string& time,
                            const std::string& game_id, int ball) {
  Replay r;
  r.table = game_.table().name;
  r.fingerprint = game_.table().fingerprint();
  r.player = player;
  r.time = time;
  r.game = game_id;
  r.ball = ball;
  r.balls_per_game = game_.balls_per_game();
  r.seed = seed_;
  r.time_limit = time_limit_;
  r.speed = speed_;
  r.held[0] = held_[0];
  r.held[1] = held_[1];
  r.carry = carry_;
  for (std::size_t i = start_; i < log_.size(); ++i) {
    Input in = log_[i];
    in.tick -= tick0_;
    r.inputs.push_back(in);
  }
  r.score = game_.ball_scores().empty() ? game_.ball_score() : game_.ball_scores().back();
  r.ticks = game_.ticks() - tick0_;
  r.final_hash = game_.world().state_hash();
  cancel();
  return r;
}

void BallRecorder::cancel() {
  recording_ = false;
  log_.clear();
  start_ = 0;
}

ReplayPlayer::ReplayPlayer(const Replay& r, Game& game) : r_(r), game_(game) {
  check_replay_table(r_, game_.table());
}

void ReplayPlayer::start() {
  game_.set_input_log(nullptr);
  game_.new_game(r_.seed);
  game_.world().set_time_limit(r_.time_limit);
  for (int s = 0; s < 2; ++s) {
    if (r_.held[s]) game_.press(s, true);
  }
  game_.set_carry(r_.carry);
  game_.world().rng().reseed(r_.seed);
  game_.clear_events();
  next_ = 0;
  launched_ = done_ = false;
  apply_inputs();
}

void ReplayPlayer::apply_inputs() {
  const std::uint64_t now = game_.ticks();
  while (next_ < r_.inputs.size() && r_.inputs[next_].tick <= now && !done_) {
    const Input& in = r_.inputs[next_++];
    game_.apply(in);
    if (in.kind == Input::Kind::kLaunch) launched_ = true;
    if (launched_ && !game_.ball_in_play()) done_ = true;  // a strike ended the ball
  }
  // Nothing left to do: a replay with no launch, or inputs that ran out before a launch.
  if (!launched_ && next_ >= r_.inputs.size()) done_ = true;
}

void ReplayPlayer::step() {
  if (done_) return;
  game_.step();
  if (!game_.ball_in_play()) {
    done_ = true;
    return;
  }
  apply_inputs();
}

ReplayResult run_replay(const Replay& r, const TableSpec& table) {
  Game game(table, r.seed, r.balls_per_game);
  ReplayPlayer p(r, game);
  p.start();
  // A ball cannot outlast its time limit, counted again from a ball saver's relaunch (within
  // ball_save of the launch); the cap only guards against a damaged file.
  const auto cap =
      static_cast<std::uint64_t>((r.time_limit + table.rules.ball_save) / table.time_step) + 1000;
  while (!p.done() && game.ticks() <= cap) p.step();
  ReplayResult out;
  out.score = game.ball_scores().empty() ? game.ball_score() : game.ball_scores().back();
  out.ticks = game.ticks();
  out.final_hash = game.world().state_hash();
  out.same = out.score == r.score && out.ticks == r.ticks && out.final_hash == r.final_hash;
  return out;
}

std::string replay_dir_for(const std::string& scores_path) {
  const std::filesystem::path p(scores_path);
  return (p.has_parent_path() ? p.parent_path() / "replays" : std::filesystem::path("replays"))
      .string();
}

std::vector<ReplayEntry> list_replays(const std::string& dir,
                                      const std::function<void(const std::string&)>& warn) {
  namespace fs = std::filesystem;
  std::vector<ReplayEntry> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".replay") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());  // names start with the time: oldest first
  for (const std::string& p : paths) {
    try {
      out.push_back(ReplayEntry{p, load_replay(p, true)});
    } catch (const std::exception& e) {
      if (warn) warn(std::string(e.what()) + " (skipped)");
    }
  }
  return out;
}

std::string store_replay(const std::string& dir, const Replay& r) {
  if (r.inputs.size() > kMaxReplayInputs) {
    throw UserError("the ball had " + std::to_string(r.inputs.size()) +
                    " inputs, more than a replay keeps (" + std::to_string(kMaxReplayInputs) + ")");
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError("cannot create " + dir + ": " + ec.message());
  std::string stamp;
  for (char c : r.time) {
    if (c != '-' && c != ':') stamp += c;
  }
  const std::string name = sanitise(stamp) + "-" + sanitise(r.table) + "-" + sanitise(r.player) +
                           "-" + hex64(r.final_hash ^ r.seed).substr(0, 8) + "-b" +
                           std::to_string(r.ball) + ".replay";
  const std::string path = dir + "/" + name;
  save_replay(path, r);
  // Bounded: of this player's replays on this table, keep the best and the latest.
  std::vector<ReplayEntry> mine;
  for (ReplayEntry& e : list_replays(dir)) {
    if (e.header.player == r.player && e.header.table == r.table) mine.push_back(std::move(e));
  }
  std::set<std::string> keep;
  for (int i = 0; i < kKeepLatestReplays && i < static_cast<int>(mine.size()); ++i) {
    keep.insert(mine[mine.size() - 1 - static_cast<std::size_t>(i)].path);
  }
  std::vector<const ReplayEntry*> by_score;
  for (const ReplayEntry& e : mine) by_score.push_back(&e);
  std::stable_sort(
      by_score.begin(), by_score.end(),
      [](const ReplayEntry* a, const ReplayEntry* b) { return a->header.score > b->header.score; });
  for (int i = 0; i < kKeepBestReplays && i < static_cast<int>(by_score.size()); ++i) {
    keep.insert(by_score[static_cast<std::size_t>(i)]->path);
  }
  keep.insert(path);
  for (const ReplayEntry& e : mine) {
    if (!keep.count(e.path)) std::filesystem::remove(e.path, ec);
  }
  return path;
}

ReplayEntry find_replay(const std::vector<ReplayEntry>& entries, const std::string& player,
                        const std::string& table, bool best) {
  ReplayEntry found;
  for (const ReplayEntry& e : entries) {  // oldest first: ">=" keeps the latest of equals
    if (!player.empty() && e.header.player != player) continue;
    if (!table.empty() && e.header.table != table) continue;
    if (found.path.empty() || !best || e.header.score >= found.header.score) found = e;
  }
  return found;
}

}  // namespace pinball
