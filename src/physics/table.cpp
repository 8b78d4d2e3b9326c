// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/table.hpp"

#include "pinball/core/hash.hpp"

namespace pinball {

namespace {

// The fingerprint's part of the spinners, the progress rules and the modes (issue 29), only
// where a table has them.
void add_progress(Hasher& h, const TableSpec& t) {
  const RulesSpec& rules = t.rules;
  for (const auto& r : t.rollovers) {
    if (r.spinner) h.add(r.name), h.add(std::uint64_t{1});
  }
  if (rules.progress_rules() || !t.modes.empty()) {
    for (const std::string& x :
         {rules.mode_start, rules.lock, rules.lock_lit_by, rules.kickback, rules.kickback_lit_by}) {
      h.add(x);
    }
    for (const std::string& x : rules.jackpot) h.add(x);
    for (int x : {rules.extra_ball_modes, rules.locks, rules.multiball_balls, rules.jackpot_points,
                  rules.jackpot_step}) {
      h.add(static_cast<std::uint64_t>(x));
    }
    h.add(static_cast<std::uint64_t>(rules.replay_score));
    h.add(static_cast<std::uint64_t>(rules.match));
    for (double x :
         {rules.multiball_save, rules.kickback_speed, rules.saucer_hold, rules.spin_speed}) {
      h.add(x);
    }
    for (const ModeSpec& m : t.modes) {
      h.add(m.name);
      for (const std::string& x : m.shots) h.add(x);
      h.add(static_cast<std::uint64_t>(m.count)), h.add(m.time);
      h.add(static_cast<std::uint64_t>(m.points)), h.add(static_cast<std::uint64_t>(m.shot_points));
    }
  }
}

// The ramps and orbits, only where a table has them (their rails and sensors are among the
// walls and rollovers).
void add_shots(Hasher& h, const TableSpec& t) {
  for (const auto& r : t.ramps) {
    h.add(r.name), h.add(r.lights), h.add(r.time), h.add(static_cast<std::uint64_t>(r.points));
  }
  for (const auto& o : t.orbits) {
    h.add(o.name), h.add(o.entry), h.add(o.exit), h.add(o.lights), h.add(o.time);
    h.add(static_cast<std::uint64_t>(o.points)), h.add(static_cast<std::uint64_t>(o.either_way));
  }
}

}  // namespace

std::uint64_t TableSpec::fingerprint() const {
  Hasher h;
  for (double x : {width, height, gravity, time_step, max_ball_time, jitter, rest_speed, hit_speed,
                   ball_radius, stuck_time, stuck_distance, drain_y, control.x0, control.y0,
                   control.x1, control.y1, decision_interval}) {
    h.add(x);
  }
  for (const auto& w : walls) {
    for (const auto& p : w.points) h.add(p.x()), h.add(p.y());
    h.add(w.restitution), h.add(w.thickness), h.add(static_cast<std::uint64_t>(w.one_way));
  }
  for (const auto& a : arcs) {
    for (double x :
         {a.centre.x(), a.centre.y(), a.radius, a.start, a.end, a.restitution, a.thickness}) {
      h.add(x);
    }
  }
  for (const auto& o : obstacles) {
    for (double x : {o.centre.x(), o.centre.y(), o.radius, o.restitution, o.kick}) h.add(x);
    h.add(static_cast<std::uint64_t>(o.points));
    h.add(o.group);
  }
  for (const auto& f : flippers) {
    h.add(f.side);
    for (double x : {f.pivot.x(), f.pivot.y(), f.length, f.base_radius, f.tip_radius, f.rest_angle,
                     f.up_angle, f.omega, f.restitution}) {
      h.add(x);
    }
  }
  for (double x : {launcher.position.x(), launcher.position.y(), launcher.direction, launcher.speed,
                   launcher.random}) {
    h.add(x);
  }
  for (const auto& b : bonuses) h.add(b.group), h.add(static_cast<std::uint64_t>(b.points));
  // What later versions added enters only where it is used, so the fingerprint of a table
  // without it (the paper's) is what it always was.
  for (const auto& w : walls) {
    if (w.kick != 0 || w.score != 0 || w.bonus != 0) {
      h.add(w.kick), h.add(static_cast<std::uint64_t>(w.score));
      h.add(static_cast<std::uint64_t>(w.bonus));
    }
  }
  for (const auto& o : obstacles) {
    if (o.bonus != 0) h.add(static_cast<std::uint64_t>(o.bonus));
  }
  for (const auto& d : drop_targets) {
    for (double x : {d.a.x(), d.a.y(), d.b.x(), d.b.y(), d.thickness, d.restitution}) h.add(x);
    h.add(static_cast<std::uint64_t>(d.points)), h.add(static_cast<std::uint64_t>(d.bonus));
    h.add(d.group);
  }
  for (const auto& r : rollovers) {
    for (double x : {r.centre.x(), r.centre.y(), r.radius}) h.add(x);
    h.add(static_cast<std::uint64_t>(r.points)), h.add(static_cast<std::uint64_t>(r.bonus));
    h.add(r.group);
  }
  for (const auto& b : bonuses) {
    if (b.multiplier != 0 || b.extra_ball) {
      h.add(static_cast<std::uint64_t>(b.multiplier));
      h.add(static_cast<std::uint64_t>(b.extra_ball));
    }
  }
  for (std::size_t i = 0; i < bonuses.size(); ++i) {
    if (bonuses[i].order.empty()) continue;
    h.add(static_cast<std::uint64_t>(i));  // a sequential group plays differently
    for (int bit : bonuses[i].order) h.add(static_cast<std::uint64_t>(bit));
  }
  if (launcher.min_speed != launcher.speed) h.add(launcher.min_speed);
  const RulesSpec def_rules;
  if (rules.ball_save != def_rules.ball_save || rules.max_multiplier != def_rules.max_multiplier ||
      rules.max_extra_balls != def_rules.max_extra_balls || !rules.skill_shot.empty() ||
      !rules.lane_change.empty()) {
    h.add(rules.ball_save), h.add(static_cast<std::uint64_t>(rules.max_multiplier));
    h.add(static_cast<std::uint64_t>(rules.max_extra_balls)), h.add(rules.skill_shot);
    h.add(static_cast<std::uint64_t>(rules.skill_points)), h.add(rules.skill_window);
    h.add(rules.lane_change);
  }
  for (const auto& k : saucers) {
    for (double x :
         {k.centre.x(), k.centre.y(), k.radius, k.max_speed, k.eject_angle, k.eject_speed})
      h.add(x);
  }
  if (ball_restitution != 0.9) h.add(ball_restitution);
  add_progress(h, *this);
  add_shots(h, *this);
  if (nudge.speed != 0) {
    h.add(nudge.speed), h.add(nudge.window), h.add(static_cast<std::uint64_t>(nudge.warnings));
  }
  return h.value();
}

}  // namespace pinball
