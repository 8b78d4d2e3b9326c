// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Scores-file harness: any bytes read as a scores file give only well-formed records (each one
// survives format -> parse unchanged) and warnings naming the file; nothing throws.
#include <sstream>
#include <string>

#include "harness.hpp"
#include "pinball/game/scores.hpp"

namespace pinball::fuzz {

namespace {

// format_score_line turns control characters into spaces; the round trip keeps the rest.
std::string printable(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return s;
}

void check_record(const ScoreRecord& r, const std::string& where) {
  if (r.time.size() != 20 || r.player.empty() || r.table.empty() || r.ball_score < 0) {
    throw FuzzFailure(where + ": a malformed record was accepted");
  }
  const std::string line = format_score_line(r);
  if (line.find('\n') != std::string::npos) throw FuzzFailure(where + ": formatted line has \\n");
  const auto back = parse_score_line(line);
  if (!back) throw FuzzFailure(where + ": formatted record does not parse: " + line);
  if (back->time != printable(r.time) || back->player != printable(r.player) ||
      back->table != printable(r.table) || back->ball_score != r.ball_score ||
      back->kind != r.kind || back->fingerprint != r.fingerprint ||
      back->game != printable(r.game) || back->ball != r.ball || back->balls != r.balls ||
      back->speed != r.speed || back->game_score != r.game_score || back->initials != r.initials) {
    throw FuzzFailure(where + ": record changed on a round trip: " + line);
  }
}

}  // namespace

int scores_one(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  std::size_t warnings = 0;
  const auto records = read_scores(in, "fuzz.csv", [&](const std::string& w) {
    ++warnings;
    if (w.rfind("fuzz.csv:", 0) != 0) throw FuzzFailure("warning not naming the file: " + w);
  });
  for (const auto& r : records) check_record(r, "read_scores");
  // Line by line, as parse_score_line sees them.
  std::size_t start = 0, lines = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::string line = text.substr(start, nl == std::string::npos ? nl : nl - start);
    ++lines;
    if (auto r = parse_score_line(line)) check_record(*r, "line " + std::to_string(lines));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  if (records.size() + warnings > lines) throw FuzzFailure("more records and warnings than lines");
  // Any record made of these bytes (split into player and table) formats to a line that
  // parses back to it.
  const std::size_t cut = size / 2;
  ScoreRecord r{"2026-12-12T10:00:00Z", text.substr(0, cut), text.substr(cut),
                static_cast<std::int64_t>(size) * 7919};
  if (!r.player.empty() && !r.table.empty()) check_record(r, "made-up record");
  // The same with every field of the current format filled in.
  r.kind = size % 2 ? PlayerKind::kAgent : PlayerKind::kPerson;
  r.fingerprint = static_cast<std::uint64_t>(size) * 0x9e3779b97f4a7c15ull;
  r.game = text.substr(0, cut / 2);
  r.ball = static_cast<int>(size % 7) + 1;
  r.balls = 3;
  r.speed = size % 3 ? 1.0 : 0.25;
  r.game_score = r.ball_score + 1;
  r.initials = std::string(size % 4, 'Q');
  if (!r.player.empty() && !r.table.empty()) check_record(r, "made-up full record");
  return 0;
}

}  // namespace pinball::fuzz
