// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The session's records and matches: a person's balls to the scores file and to replays,
// high-game initials, versus matches (the person and an agent on the same balls, in turns)
// and replay mode. Split from session.cpp, whose clock, input and events drive these.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "pinball/core/check.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

namespace {

// "20261212T150405Z" from the ISO time.
std::string compact(const std::string& iso) {
  std::string s;
  for (char c : iso) {
    if (c != '-' && c != ':') s += c;
  }
  return s;
}

}  // namespace

std::int64_t Match::person_total() const {
  std::int64_t t = 0;
  for (std::int64_t s : person) t += s;
  return t;
}

std::int64_t Match::agent_total() const {
  std::int64_t t = 0;
  for (std::int64_t s : agent_scores) t += s;
  return t;
}

PairedDifference Match::paired() const {
  std::vector<double> a(person.begin(), person.end()), b(agent_scores.begin(), agent_scores.end());
  return paired_difference(a, b);
}

void Session::new_game_id() {
  // Unique enough for one scores file: when, which process, which game of it.
  game_id_ = compact(iso8601_utc_now()) + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(games_started_);
}

std::uint64_t Session::ball_seed() const {
  if (match_) return derive_seed(match_->seed, static_cast<std::uint64_t>(match_->ball));
  return derive_seed(game_seed_, static_cast<std::uint64_t>(launches_));
}

void Session::refresh_bests() {
  const int balls = bests_balls();
  bests_ = best_scores(scores_, table_.name, table_.fingerprint(), balls);
  top_ = top_games(scores_, table_.name, table_.fingerprint(), balls);
  // The game in progress is no high game yet (its first balls are in scores_): HIGH GAME is
  // of the games played to the end, and this one's once it is over.
  const bool in_progress = match_ ? match_->phase != Match::Phase::kFinal : !game_->game_over();
  const std::string& current = match_ ? match_->id : game_id_;
  if (!in_progress) return;
  std::vector<ScoreRecord> others;
  for (const ScoreRecord& r : scores_) {
    if (r.game != current) others.push_back(r);
  }
  top_ = top_games(others, table_.name, table_.fingerprint(), balls);
  if (!bests_.game || bests_.game->game != current) return;
  bests_.game = best_scores(others, table_.name, table_.fingerprint(), balls).game;
}

void Session::write_line(const ScoreRecord& r) {
  scores_.push_back(r);
  refresh_bests();
  if (o_.scores_path.empty()) return;
  try {
    append_score(o_.scores_path, r);
    ++balls_recorded_;
    if (save_error_.rfind("scores", 0) == 0) save_error_.clear();
  } catch (const std::exception& e) {
    if (o_.warn) o_.warn(std::string("score not saved: ") + e.what());
    save_error_ = std::string("scores not saved: ") + e.what();
  }
}

void Session::record_ball(const Event& e) {
  const std::string now = iso8601_utc_now();
  ScoreRecord r;
  r.time = now;
  r.player = o_.player;
  r.table = table_.name;
  r.ball_score = e.points;
  r.kind = PlayerKind::kPerson;
  r.fingerprint = table_.fingerprint();
  r.game = match_ ? match_->id : game_id_;
  r.ball = match_ ? match_->ball + 1 : launches_;
  r.balls = bests_balls();
  r.speed = recorder_->speed();
  if (match_) {
    match_->person.push_back(e.points);
    r.game_score = match_->person_total();
    versus_next_ = Next::kAgentTurn;
  } else {
    r.game_score = game_->score();
  }
  game_all_1x_ = game_all_1x_ && r.speed == 1;
  if (recorder_->recording() && !o_.replays_dir.empty() &&
      recorder_->inputs() <= kMaxReplayInputs) {
    try {
      store_replay(o_.replays_dir, recorder_->finish(o_.player, now, r.game, r.ball));
    } catch (const std::exception& ex) {
      if (o_.warn) o_.warn(std::string("replay not saved: ") + ex.what());
      if (save_error_.empty()) save_error_ = std::string("replay not saved: ") + ex.what();
    }
  }
  recorder_->cancel();
  const bool last = match_ ? match_->ball + 1 >= match_->balls : game_->game_over();
  if (last && game_all_1x_ && *r.game_score > 0) {
    // A new high game? Against the other games only (this one's earlier lines are in scores_).
    std::vector<ScoreRecord> others;
    for (const ScoreRecord& x : scores_) {
      if (x.game != r.game) others.push_back(x);
    }
    // A game among the table's top ten asks for initials (as a real machine's high-score
    // table does), not only a new high game.
    const int rank =
        rank_among(*r.game_score, top_games(others, table_.name, table_.fingerprint(), r.balls));
    if (rank > 0) {
      initials_rank_ = rank;
      initials_letter_ = 'A';
      pending_ = r;         // written when the initials are in (or the session ends)
      entering_ = !match_;  // a match asks at its end
      initials_from_ = wall_ + kInitialsGraceSeconds;  // not the flipper keys still being hit
      initials_.clear();
      return;
    }
  }
  write_line(r);
}

void Session::record_agent_ball(std::int64_t score) {
  match_->agent_scores.push_back(score);
  ScoreRecord r;
  r.time = iso8601_utc_now();
  r.player = player_name();
  r.table = table_.name;
  r.ball_score = score;
  r.kind = PlayerKind::kAgent;
  r.fingerprint = table_.fingerprint();
  r.game = match_->id;
  r.ball = match_->ball + 1;
  r.balls = match_->balls;
  r.speed = speed_;
  r.game_score = match_->agent_total();
  write_line(r);
  versus_next_ = Next::kResult;
}

void Session::initials_key(char letter) {
  if (!entering_ || wall_ < initials_from_) return;
  const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(letter)));
  if (c >= 'A' && c <= 'Z' && initials_.size() < 3) initials_ += c;
}

void Session::initials_cycle(int step) {
  if (!entering_ || wall_ < initials_from_ || initials_.size() >= 3) return;
  initials_letter_ = static_cast<char>('A' + ((initials_letter_ - 'A' + step) % 26 + 26) % 26);
}

void Session::initials_take() {
  if (!entering_ || wall_ < initials_from_ || initials_.size() >= 3) return;
  initials_ += initials_letter_;
  if (initials_.size() == 3) initials_done(true);  // the third letter enters them
}

void Session::initials_backspace() {
  if (entering_ && !initials_.empty()) initials_.pop_back();
}

void Session::initials_done(bool keep) {
  if (!pending_) return;
  pending_->initials = keep ? initials_ : "";
  const ScoreRecord r = *pending_;
  pending_.reset();
  entering_ = false;
  initials_.clear();
  write_line(r);
}

void Session::flush_pending() {
  initials_done(true);
}

// --- versus -----------------------------------------------------------------------------------

void Session::toggle_versus() {
  if (replay_) return;
  if (match_) {
    leave_versus();
    return;
  }
  start_versus(last_agent_.empty() ? o_.opponent : last_agent_);
}

bool Session::start_versus(const std::string& agent) {
  std::unique_ptr<Controller> c;
  try {
    c = o_.make_controller(agent, table_);
  } catch (const std::exception& e) {
    if (o_.warn) o_.warn(e.what());
    say(std::string("cannot play versus ") + agent + ": " + e.what(), 3, false);
    return false;
  }
  if (!c) return false;
  begin_versus(std::move(c));
  return true;
}

void Session::begin_versus(std::unique_ptr<Controller> agent) {
  PINBALL_CHECK(agent != nullptr);
  release_person_flippers();
  pulling_ = false;
  recorder_->cancel();
  flush_pending();
  if (controller_) {  // an agent was being watched
    controller_->on_exit();
    controller_.reset();
  }
  player_index_ = 0;
  opponent_ = std::move(agent);
  match_ = std::make_unique<Match>();
  match_->agent = opponent_->name();
  match_->seed = derive_seed(o_.seed, kVersusStream + matches_++);
  match_->balls = o_.balls;
  match_->id = compact(iso8601_utc_now()) + "-" + std::to_string(::getpid()) + "-v" +
               std::to_string(matches_);
  versus_next_ = Next::kNone;
  refresh_bests();
  begin_person_turn();
  say("versus " + match_->agent + ": the same " + std::to_string(match_->balls) +
          " balls, you first",
      3, false);
}

void Session::leave_versus() {
  if (!match_) return;
  flush_pending();
  if (controller_) opponent_ = std::move(controller_);
  if (opponent_) opponent_->on_exit();
  opponent_.reset();
  match_.reset();
  versus_next_ = Next::kNone;
  refresh_bests();
  start_game();
  say("versus over: free play", 2, false);
}

void Session::begin_person_turn() {
  match_->phase = Match::Phase::kPerson;
  game_->new_game(ball_seed());
  held_[0] = held_[1] = false;
  ball_by_person_ = false;
  agent_wait_ = 0;
}

void Session::begin_agent_turn() {
  match_->phase = Match::Phase::kAgent;
  match_->agent_since = wall_;
  game_->new_game(ball_seed());
  controller_ = std::move(opponent_);
  agent_wait_ = 0;
}

void Session::after_versus_ball() {
  const Next next = versus_next_;
  versus_next_ = Next::kNone;
  if (!match_) return;
  if (next == Next::kAgentTurn) {
    begin_agent_turn();
  } else if (next == Next::kResult) {
    opponent_ = std::move(controller_);
    match_->phase = Match::Phase::kResult;
    match_->result_since = wall_;
  }
}

void Session::next_versus_ball() {
  if (!match_ || match_->phase != Match::Phase::kResult) return;
  if (match_->ball + 1 >= match_->balls) {
    match_over();
    return;
  }
  ++match_->ball;
  begin_person_turn();
}

void Session::skip_agent_ball() {
  // The agent's ball run to its end now (it cannot outlast the ball time limit).
  const auto cap =
      static_cast<std::int64_t>((2 * kPersonBallTime + kAgentLaunchDelay) / table_.time_step) +
      1000;
  for (std::int64_t n = 0; match_ && match_->phase == Match::Phase::kAgent && n < cap; ++n) tick();
  // What the skipped ball did in an instant is not shown or heard at once behind the result:
  // its score popups, messages, lamp flashes, flipper swings and sounds.
  popups_.clear();
  messages_.clear();
  cues_.clear();
  std::fill(flash_until_.begin(), flash_until_.end(), 0.0);
  std::fill(rollover_until_.begin(), rollover_until_.end(), 0.0);
  for (int side = 0; side < 2; ++side) swing_[side] = Swing{game_->world().flipper_angle(side), {}};
}

void Session::match_over() {
  match_->phase = Match::Phase::kFinal;
  match_->final_since = wall_;
  refresh_bests();
  if (pending_) {
    entering_ = true;  // the initials panel says it: a new high game
    initials_letter_ = 'A';
    initials_from_ = wall_;  // asked after the person's Space on the last result
    initials_.clear();
  }
}

// --- replay mode ------------------------------------------------------------------------------

void Session::restart_replay() {
  messages_.clear();
  popups_.clear();
  replay_->start();
  take_events();
}

}  // namespace pinball::view
