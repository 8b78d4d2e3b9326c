// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The rules of progress through a game (docs/tables.md, "Modes, multiball and awards"): the
// aimable skill shot, modes started at a saucer or lane, locks and multiball with its ball saver
// and jackpots, an extra ball lit by modes, a kickback, spinners, the replay score and the
// match. Each rule is written here once; Game (game.cpp) calls in where a shot is made, a tick
// passes or a ball ends. A table without these rules never reaches any of them.
#include <algorithm>
#include <type_traits>

#include "pinball/game/game.hpp"

namespace pinball {

namespace {

bool contains(const std::vector<ShotRef>& v, const ShotRef& e) {
  return std::find(v.begin(), v.end(), e) != v.end();
}

// A ball this close to the launcher would overlap the next ball served there.
bool launcher_clear(const World& w) {
  const Vec2& at = w.table().launcher.position;
  const double clear = 2.5 * w.table().ball_radius;
  for (int i = 0; i < w.ball_count(); ++i) {
    if ((w.ball_position(i) - at).squaredNorm() < clear * clear) return false;
  }
  return true;
}

// Seconds of simulation as a count of ticks.
std::uint64_t ticks_of(const TableSpec& t, double seconds) {
  return static_cast<std::uint64_t>(seconds / t.time_step + 0.5);
}

// The ball nearest to `at` (a sensor's centre: the ball that set it off).
int nearest_ball(const World& w, const Vec2& at) {
  int best = 0;
  for (int i = 1; i < w.ball_count(); ++i) {
    if ((w.ball_position(i) - at).squaredNorm() < (w.ball_position(best) - at).squaredNorm()) {
      best = i;
    }
  }
  return best;
}

}  // namespace

// A spinner turns once per spin_speed m/s of the passing ball, 1 to 20 times.
int Game::spinner_turns(const RolloverSpec& r) const {
  if (world_.ball_count() == 0) return 1;
  const double v = world_.ball_velocity(nearest_ball(world_, r.centre)).norm();
  return std::clamp(static_cast<int>(v / table().rules.spin_speed), 1, 20);
}

// The lit kickback sends the ball that rolled into its outlane straight back up the table.
void Game::kick_back(const RolloverSpec& r) {
  r_.kickback_lit = false;
  world_.kick(nearest_ball(world_, r.centre), Vec2(0, table().rules.kickback_speed));
  Event& e = emit(EventKind::kKickback);
  e.index = table().rules.kickback_rollover;
  e.at = r.centre;
}

std::vector<std::int64_t> Game::carry() const {
  return {r_.skill_lane, r_.next_mode, r_.modes_completed, r_.modes_done,   r_.extra_lit,
          r_.lock_lit,   r_.locked,    r_.kickback_lit,    r_.extra_earned, r_.jackpots};
}

void Game::set_carry(const std::vector<std::int64_t>& c) {
  const auto n = static_cast<int>(table().modes.size());
  auto take = [&](std::size_t i, auto& field, std::int64_t lo, std::int64_t hi) {
    if (i < c.size()) {
      field = static_cast<std::remove_reference_t<decltype(field)>>(std::clamp(c[i], lo, hi));
    }
  };
  const auto rollovers = static_cast<std::int64_t>(table().rollovers.size());
  take(0, r_.skill_lane, -1, rollovers - 1);
  take(1, r_.next_mode, 0, std::max(0, n - 1));
  take(2, r_.modes_completed, 0, 1 << 20);
  take(3, r_.modes_done, 0, (std::int64_t{1} << 28) - 1);
  take(4, r_.extra_lit, 0, 1);
  take(5, r_.lock_lit, 0, 1);
  take(6, r_.locked, 0, 3);
  take(7, r_.kickback_lit, 0, 1);
  take(8, r_.extra_earned, 0, 100);
  take(9, r_.jackpots, 0, 1 << 20);
  lamp_inputs_.valid = false;
  update_lamps();
}

double Game::mode_time_left() const {
  if (r_.mode < 0 || r_.ticks >= r_.mode_until) return 0;
  return static_cast<double>(r_.mode_until - r_.ticks) * table().time_step;
}

std::int64_t Game::jackpot_value() const {
  const RulesSpec& r = table().rules;
  return r.jackpot_points + static_cast<std::int64_t>(r.jackpot_step) * r_.jackpots;
}

// The skill shot a person aims: the lit lane is chosen when the ball starts to wait, the
// flipper buttons move it while the ball waits (aim_skill_shot), and the lane lit at the plunge
// is the one that counts (launch). The choice peeks at the simulation's RNG (a copy draws it)
// without moving its stream on, so it is seeded like the rest, and a ball replayed from its
// seed (ReplayPlayer, which reseeds before the launch) sees the same lane.
void Game::arm_skill_shot() {
  if (skill_lanes_.empty()) return;
  Rng peek = world_.rng();
  r_.skill_lane = skill_lanes_[static_cast<std::size_t>(peek.below(skill_lanes_.size()))];
}

int Game::skill_lane() const {
  const bool aiming = !skill_lanes_.empty() && waiting_for_launch();
  return r_.skill_open || aiming ? r_.skill_lane : -1;
}

void Game::aim_skill_shot(int side) {
  const auto n = static_cast<int>(skill_lanes_.size());
  if (n == 0) return;
  const auto at = std::find(skill_lanes_.begin(), skill_lanes_.end(), r_.skill_lane);
  const int i = at == skill_lanes_.end() ? 0 : static_cast<int>(at - skill_lanes_.begin());
  const int next = side == kLeft ? (i + n - 1) % n : (i + 1) % n;
  r_.skill_lane = skill_lanes_[static_cast<std::size_t>(next)];
}

ShotRef Game::element_of_body(int body) const {
  const Body& b = world_.bodies()[static_cast<std::size_t>(body)];
  switch (b.kind) {
    case Body::Kind::kObstacle:
      return {ShotRef::Kind::kObstacle, b.index};
    case Body::Kind::kWall:
      return {ShotRef::Kind::kWall, b.index};
    case Body::Kind::kDropTarget:
      return {ShotRef::Kind::kDropTarget, b.index};
    default:
      return {};
  }
}

// A scoring hit of element `e` (or a pass over it, or a ball entering it): what the modes,
// the lock, the jackpot and the mode start make of it.
void Game::shot(const ShotRef& e, const Vec2& at) {
  if (!progress_ || r_.tilted || e.kind == ShotRef::Kind::kNone) return;
  const RulesSpec& rules = table().rules;
  if (r_.mode >= 0) mode_shot(e, at);
  if (r_.multiball && contains(rules.jackpot_at, e)) {
    const std::int64_t pts = jackpot_value();
    r_.score += pts;
    r_.ball_score += pts;
    ++r_.jackpots;
    Event& ev = emit(EventKind::kJackpot);
    ev.points = static_cast<int>(pts);
    ev.at = at;
  }
  if (e == rules.lock_at) lock_shot(at);
  if (e == rules.mode_start_at) {
    if (r_.extra_lit) {
      r_.extra_lit = false;
      ++r_.extra_earned;
      ++r_.extra_pending;
      emit(EventKind::kExtraBall).at = at;
    }
    if (r_.mode < 0 && !r_.multiball) start_mode(at);
  }
}

void Game::mode_shot(const ShotRef& e, const Vec2& at) {
  const ModeSpec& m = table().modes[static_cast<std::size_t>(r_.mode)];
  if (!contains(m.targets, e)) return;
  r_.score += m.shot_points;
  r_.ball_score += m.shot_points;
  if (++r_.mode_hits < m.count) return;
  r_.score += m.points;
  r_.ball_score += m.points;
  ++r_.modes_completed;
  r_.modes_done |= 1u << (r_.mode % 28);
  {
    Event& ev = emit(EventKind::kModeCompleted);
    ev.index = r_.mode;
    ev.points = m.points;
    ev.at = at;
  }
  r_.mode = -1;
  const int need = table().rules.extra_ball_modes;
  if (need > 0 && r_.modes_completed % need == 0 && !r_.extra_lit &&
      r_.extra_earned < table().rules.max_extra_balls) {
    r_.extra_lit = true;
    emit(EventKind::kExtraBallLit).at = at;
  }
}

// The next mode, in file order and round again once all have been played.
void Game::start_mode(const Vec2& at) {
  const auto n = static_cast<int>(table().modes.size());
  if (n == 0) return;
  r_.mode = r_.next_mode;
  r_.next_mode = (r_.next_mode + 1) % n;
  r_.mode_hits = 0;
  r_.mode_until =
      r_.ticks + ticks_of(table(), table().modes[static_cast<std::size_t>(r_.mode)].time);
  Event& ev = emit(EventKind::kModeStarted);
  ev.index = r_.mode;
  ev.at = at;
}

// A shot to the lock: while it is lit, it locks a ball (the lock is virtual: the ball plays
// on, as on most modern machines); once `locks` balls are locked, the next lit shot starts
// multiball, served from the launcher.
void Game::lock_shot(const Vec2& at) {
  const RulesSpec& rules = table().rules;
  if (r_.multiball || !r_.lock_lit) return;
  r_.lock_lit = false;
  if (r_.locked < rules.locks) {
    ++r_.locked;
    Event& ev = emit(EventKind::kLock);
    ev.index = r_.locked;
    ev.at = at;
    return;
  }
  r_.locked = 0;
  r_.multiball = true;
  r_.feed = std::max(0, rules.multiball_balls - world_.ball_count());
  r_.multiball_save_until = r_.ticks + ticks_of(table(), rules.multiball_save);
  if (r_.mode >= 0) {  // a mode does not run on into multiball
    emit(EventKind::kModeEnded).index = r_.mode;
    r_.mode = -1;
  }
  Event& ev = emit(EventKind::kMultiball);
  ev.index = rules.multiball_balls;
  ev.at = at;
}

void Game::lit_by_group(int group) {
  const RulesSpec& rules = table().rules;
  if (group == rules.lock_lit_group && !r_.lock_lit && !r_.multiball) {
    r_.lock_lit = true;
    emit(EventKind::kLockLit);
  }
  if (group == rules.kickback_lit_group && !r_.kickback_lit) {
    r_.kickback_lit = true;
    emit(EventKind::kKickbackLit);
  }
}

// Once a tick with the ball in play: the mode's timer, serving multiball's balls, and the
// balls lost while others play on.
void Game::step_progress() {
  if (r_.mode >= 0 && r_.ticks >= r_.mode_until) {
    emit(EventKind::kModeEnded).index = r_.mode;
    r_.mode = -1;
  }
  lose_extra_balls();
  if (r_.feed > 0 && world_.ball_in_play() && launcher_clear(world_) &&
      world_.ball_count() < kMaxBalls && world_.add_ball(1.0)) {
    --r_.feed;
    emit(EventKind::kBallAdded).at = table().launcher.position;
  }
  // Saucers hold a ball for saucer_hold, then kick it out.
  for (std::size_t s = 0; s < r_.eject_at.size(); ++s) {
    if (r_.eject_at[s] == 0 || r_.ticks < r_.eject_at[s]) continue;
    r_.eject_at[s] = 0;
    world_.eject(static_cast<int>(s));
  }
}

// Balls that came to rest in a saucer: a shot of it, and its kick out is due saucer_hold on.
void Game::score_saucers() {
  for (int s : world_.saucers_entered()) {
    r_.eject_at[static_cast<std::size_t>(s)] =
        r_.ticks + std::max<std::uint64_t>(1, ticks_of(table(), table().rules.saucer_hold));
    shot({ShotRef::Kind::kSaucer, s}, table().saucers[static_cast<std::size_t>(s)].centre);
  }
}

// Balls that drained while others play on (World::balls_lost): in multiball's first seconds
// each comes back; otherwise multiball ends when one ball is left.
void Game::lose_extra_balls() {
  for (int k = 0; k < world_.balls_lost(); ++k) {
    if (r_.multiball && r_.ticks < r_.multiball_save_until && !r_.tilted) {
      ++r_.feed;
      emit(EventKind::kBallSaved).at = table().launcher.position;
    }
  }
  if (r_.multiball && r_.feed == 0 && world_.ball_count() <= 1) {
    r_.multiball = false;
    emit(EventKind::kMultiballEnd);
  }
}

// The ball ended: what was of this ball only ends with it.
void Game::end_ball_progress() {
  if (r_.mode >= 0) {
    emit(EventKind::kModeEnded).index = r_.mode;
    r_.mode = -1;
  }
  if (r_.multiball) emit(EventKind::kMultiballEnd);
  r_.multiball = false;
  r_.feed = 0;
  std::fill(r_.eject_at.begin(), r_.eject_at.end(), 0);
}

void Game::check_replay() {
  const std::int64_t at = table().rules.replay_score;
  if (at > 0 && r_.replays == 0 && r_.score >= at) {
    ++r_.replays;
    emit(EventKind::kReplay);
  }
}

// The match at game over: a number 00, 10, ..., 90 drawn by the simulation's RNG; the score's
// last two digits equal to it win a free game.
void Game::draw_match() {
  if (!table().rules.match) return;
  r_.match = static_cast<int>(world_.rng().below(10)) * 10;
  Event& ev = emit(EventKind::kMatch);
  ev.index = r_.match;
  ev.on = r_.score % 100 == r_.match;
}

}  // namespace pinball
