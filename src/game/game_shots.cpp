// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The ramps' and orbits' rules (docs/tables.md, [[ramp]] and [[orbit]]): a shot is made when a
// ball passes its first sensor and then its second within its time; it scores, is a shot of the
// progress rules (modes, jackpot), and lights what it names. Game (game.cpp) calls in where a
// rollover is passed. A table without ramps and orbits never reaches any of this.
#include <algorithm>

#include "pinball/game/game.hpp"

namespace pinball {

namespace {

std::uint64_t ticks_for(const TableSpec& t, double seconds) {
  return static_cast<std::uint64_t>(seconds / t.time_step + 0.5);
}

}  // namespace

void Game::find_shots(const TableSpec& t) {
  shots_ = !t.ramps.empty() || !t.orbits.empty();
  sensor_ramp_.assign(t.rollovers.size(), -1);
  rollover_orbits_.assign(t.rollovers.size(), {});
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) sensor_ramp_[i] = t.rollovers[i].ramp;
  for (std::size_t o = 0; o < t.orbits.size(); ++o) {
    for (const int r : {t.orbits[o].entry_rollover, t.orbits[o].exit_rollover}) {
      if (r >= 0 && r < static_cast<int>(t.rollovers.size())) {
        rollover_orbits_[static_cast<std::size_t>(r)].push_back(static_cast<int>(o));
      }
    }
  }
  r_.ramp_from.assign(t.ramps.size(), 0);
  r_.orbit_from.assign(t.orbits.size(), 0);
  r_.orbit_end.assign(t.orbits.size(), 0);
  r_.ramps_made.assign(t.ramps.size(), 0);
  r_.orbits_made.assign(t.orbits.size(), 0);
}

// A shot is made within one ball: a new ball starts with no sensor passed.
void Game::start_ball_shots() {
  std::fill(r_.ramp_from.begin(), r_.ramp_from.end(), 0);
  std::fill(r_.orbit_from.begin(), r_.orbit_from.end(), 0);
}

bool Game::ramp_sensor(int i) {
  const int ramp = sensor_ramp_[static_cast<std::size_t>(i)];
  if (ramp < 0) return false;
  const auto k = static_cast<std::size_t>(ramp);
  const RampSpec& r = table().ramps[k];
  const std::uint64_t now = r_.ticks + 1;
  std::uint64_t& from = r_.ramp_from[k];
  if (i == r.entrance) {
    from = now;  // (again, too, as a ball that failed to climb rolls back out past it)
  } else if (from != 0 && now - from <= ticks_for(table(), r.time)) {
    from = 0;
    ++r_.ramps_made[k];
    shot_made({ShotRef::Kind::kRamp, ramp}, r.points, r.lit, r.path.back());
  }
  return true;
}

void Game::orbit_pass(int i) {
  const TableSpec& t = table();
  for (const int o : rollover_orbits_[static_cast<std::size_t>(i)]) {
    const auto k = static_cast<std::size_t>(o);
    const OrbitSpec& s = t.orbits[k];
    const std::uint8_t end = i == s.entry_rollover ? 0 : 1;
    std::uint64_t& from = r_.orbit_from[k];
    const std::uint64_t now = r_.ticks + 1;
    // The other end passed first, within the time: made (the exit after the entry, or with
    // either_way the entry after the exit too).
    if (from != 0 && r_.orbit_end[k] != end && now - from <= ticks_for(t, s.time)) {
      from = 0;
      ++r_.orbits_made[k];
      shot_made({ShotRef::Kind::kOrbit, o}, s.points, s.lit,
                t.rollovers[static_cast<std::size_t>(i)].centre);
    } else if (end == 0 || s.either_way) {
      from = now;
      r_.orbit_end[k] = end;
    }
  }
}

void Game::shot_made(const ShotRef& e, int points, const ShotLights& lit, const Vec2& at) {
  award(points, 0);
  {
    Event& ev = emit(e.kind == ShotRef::Kind::kRamp ? EventKind::kRampMade : EventKind::kOrbitMade);
    ev.index = e.index;
    ev.points = points;
    ev.at = at;
  }
  if (progress_) shot(e, at);
  light_from_shot(lit, at);
}

// What a made shot lights (ShotLights), as the rule it names would light it.
void Game::light_from_shot(const ShotLights& lit, const Vec2& at) {
  using Kind = ShotLights::Kind;
  switch (lit.kind) {
    case Kind::kLock:
      if (!r_.lock_lit && !r_.multiball) {
        r_.lock_lit = true;
        emit(EventKind::kLockLit).at = at;
      }
      break;
    case Kind::kKickback:
      if (!r_.kickback_lit) {
        r_.kickback_lit = true;
        emit(EventKind::kKickbackLit).at = at;
      }
      break;
    case Kind::kExtraBall:
      if (!r_.extra_lit && r_.extra_earned < table().rules.max_extra_balls) {
        r_.extra_lit = true;
        emit(EventKind::kExtraBallLit).at = at;
      }
      break;
    case Kind::kGroup: {
      // The group's next member: the first that a hit of it would advance.
      const auto g = static_cast<std::size_t>(lit.group);
      for (std::size_t b = 0; b < members_[g].size(); ++b) {
        if (advances_group(lit.group, static_cast<int>(b), r_.progress[g])) {
          mark(lit.group, static_cast<int>(b), at);
          break;
        }
      }
      break;
    }
    case Kind::kNothing:
    case Kind::kUnknown:
      break;
  }
}

bool Game::shot_lit(const ShotRef& e) const {
  const TableSpec& t = table();
  const RulesSpec& rules = t.rules;
  if (r_.mode >= 0) {
    const auto& goals = t.modes[static_cast<std::size_t>(r_.mode)].targets;
    if (std::find(goals.begin(), goals.end(), e) != goals.end()) return true;
  }
  if (r_.multiball &&
      std::find(rules.jackpot_at.begin(), rules.jackpot_at.end(), e) != rules.jackpot_at.end()) {
    return true;
  }
  ShotLights lit;
  if (e.kind == ShotRef::Kind::kRamp && e.index >= 0 &&
      e.index < static_cast<int>(t.ramps.size())) {
    lit = t.ramps[static_cast<std::size_t>(e.index)].lit;
  } else if (e.kind == ShotRef::Kind::kOrbit && e.index >= 0 &&
             e.index < static_cast<int>(t.orbits.size())) {
    lit = t.orbits[static_cast<std::size_t>(e.index)].lit;
  }
  using Kind = ShotLights::Kind;
  switch (lit.kind) {
    case Kind::kLock:
      return !r_.lock_lit && !r_.multiball;
    case Kind::kKickback:
      return !r_.kickback_lit;
    case Kind::kExtraBall:
      return !r_.extra_lit && r_.extra_earned < rules.max_extra_balls;
    case Kind::kGroup:
      return !r_.over;
    case Kind::kNothing:
    case Kind::kUnknown:
      return false;
  }
  return false;
}

}  // namespace pinball
