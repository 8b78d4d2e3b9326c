// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Multiball, saucers and the kick (docs/physics.md, "Multiball" and "Saucers"). The one-ball
// routines of world.cpp move the ball in State's own fields; select(i) puts ball i there, so the
// same code moves every ball, the others standing as solid circles while it does.
#include <algorithm>
#include <cmath>

#include "pinball/core/check.hpp"
#include "pinball/physics/world.hpp"
#include "scene.hpp"

namespace pinball {

const World::Ball& World::other(int i) const {
  PINBALL_CHECK(i >= 1 && i <= static_cast<int>(s_.others.size()));
  return s_.others[static_cast<std::size_t>(i - 1)];
}

void World::swap_ball(Ball& b) {
  std::swap(s_.p, b.p);
  std::swap(s_.v, b.v);
  std::swap(s_.stuck_anchor, b.stuck_anchor);
  std::swap(s_.stuck_since, b.stuck_since);
  s_.sensor_inside.swap(b.sensor_inside);
  std::swap(s_.last_noted, b.last_noted);
  std::swap(s_.held, b.held);
  std::swap(s_.leaving, b.leaving);
}

void World::select(int i) {
  if (i == cur_) return;
  // Ball 0 back into State's fields (it sits in others[cur_ - 1] while cur_ is selected) ...
  if (cur_ != 0) swap_ball(s_.others[static_cast<std::size_t>(cur_ - 1)]);
  // ... then ball i out of others[i - 1], which then holds ball 0.
  if (i != 0) swap_ball(s_.others[static_cast<std::size_t>(i - 1)]);
  cur_ = i;
}

void World::update_plain() {
  plain_ = s_.others.empty() && s_.held < 0 && scene_->spec.saucers.empty();
}

double World::total_energy() {
  const int n = ball_count();
  double e = 0;
  for (int i = 0; i < n; ++i) {
    select(i);
    e += energy();
  }
  select(0);
  return e;
}

bool World::clear_of_balls(const Vec2& p) const {
  if (!s_.has_ball) return true;
  const double d = 2 * k_.ball_radius;
  if ((p - s_.p).squaredNorm() < d * d) return false;
  for (const Ball& b : s_.others) {
    if ((p - b.p).squaredNorm() < d * d) return false;
  }
  return true;
}

// A contact found overlapping pushes the ball out along the normal, unswept: with several balls
// only by rounding (under a micrometre) and clear of the other balls. A deeper one is a ball part
// way through a gate from behind that another ball knocked back onto it: pushed out, it would be
// lifted up the table (energy from nothing) and perhaps into a ball; it keeps its place and
// bounces off the gate.
const Hit& World::unpushed(const Hit& h, Hit& scratch) const {
  if (!(h.depth > 0) || (h.depth <= 1e-6 && others_clear_of(s_.p + h.normal * h.depth))) return h;
  scratch = h;
  scratch.depth = 0;
  return scratch;
}

bool World::others_clear_of(const Vec2& p) const {
  const double d = 2 * k_.ball_radius;
  for (const Ball& b : s_.others) {
    if ((p - b.p).squaredNorm() < d * d) return false;
  }
  return true;
}

void World::add_other(const Vec2& position, const Vec2& velocity) {
  Ball b;
  b.p = position;
  b.v = velocity;
  b.stuck_anchor = position;
  b.stuck_since = s_.ball_time;
  b.sensor_inside.assign(s_.sensor_inside.size(), 0);
  b.last_noted = position;
  s_.others.push_back(std::move(b));
  ++s_.energy_inputs;
  s_.energy_supplied += 0.5 * velocity.squaredNorm() + k_.gravity * position.y();
  update_plain();
  select(ball_count() - 1);
  note(true);
  select(0);
}

bool World::add_ball(double strength) {
  if (!ball_in_play() || ball_count() >= kMaxBalls) return false;
  const Vec2& at = scene_->spec.launcher.position;
  if (!clear_of_balls(at)) return false;  // before the RNG is drawn: a refusal changes nothing
  const Vec2 v = launch_velocity(strength);
  add_other(at, v);
  return true;
}

void World::add_ball_at(const Vec2& position, const Vec2& velocity) {
  if (!ball_in_play()) throw UserError("add_ball_at: no ball in play (place or launch one first)");
  if (ball_count() >= kMaxBalls) {
    throw UserError("add_ball_at: " + std::to_string(kMaxBalls) +
                    " balls are on the table already");
  }
  if (!clear_of_balls(position)) throw UserError("add_ball_at: it would overlap another ball");
  add_other(position, velocity);
}

void World::kick(int ball, const Vec2& v) {
  if (!ball_in_play()) return;
  if (ball < 0 || ball >= ball_count()) {
    throw UserError("kick: no ball " + std::to_string(ball) + " on the table");
  }
  select(ball);
  if (s_.held < 0) {
    const double e0 = energy();
    s_.v = v;
    ++s_.energy_inputs;
    s_.energy_supplied += energy() - e0;
  }
  select(0);
}

void World::nudge_balls(const Vec2& dv) {
  const int n = ball_count();
  for (int i = 0; i < n; ++i) {
    select(i);
    if (s_.held >= 0) continue;
    const double e0 = energy();
    s_.v += dv;
    ++s_.energy_inputs;
    s_.energy_supplied += energy() - e0;
  }
  select(0);
}

bool World::saucer_holding(int saucer) const {
  if (!s_.has_ball) return false;
  if (s_.held == saucer) return true;
  return std::any_of(s_.others.begin(), s_.others.end(),
                     [saucer](const Ball& b) { return b.held == saucer; });
}

void World::eject(int saucer) {
  const auto& saucers = scene_->spec.saucers;
  if (saucer < 0 || static_cast<std::size_t>(saucer) >= saucers.size()) {
    throw UserError("eject: no saucer " + std::to_string(saucer) + " on this table");
  }
  const int n = ball_count();
  for (int i = 0; i < n; ++i) {
    select(i);
    if (s_.held != saucer) continue;
    const SaucerSpec& k = saucers[static_cast<std::size_t>(saucer)];
    double a = k.eject_angle;
    if (k_.jitter > 0) a += s_.rng.uniform(-k_.jitter, k_.jitter);
    const double e0 = energy();
    s_.v = vec2(std::cos(a), std::sin(a)) * k.eject_speed;
    s_.held = -1;
    s_.leaving = saucer;  // not captured again before it has left the circle
    s_.stuck_anchor = s_.p;
    s_.stuck_since = s_.ball_time;
    ++s_.energy_inputs;
    s_.energy_supplied += energy() - e0;
    break;
  }
  select(0);
  update_plain();
}

// The selected ball, moved over the step from `from`: held by the first saucer whose circle its
// path came into at under the saucer's max_speed, if the saucer is free and the way to its
// centre clear (the move there is swept like any other, so it crosses nothing).
void World::capture(const Vec2& from) {
  const auto& saucers = scene_->spec.saucers;
  for (std::size_t k = 0; k < saucers.size(); ++k) {
    const SaucerSpec& sc = saucers[k];
    const double r2 = sc.radius * sc.radius;
    const int ki = static_cast<int>(k);
    if (s_.leaving == ki) {
      if ((s_.p - sc.centre).squaredNorm() >= r2) s_.leaving = -1;
      continue;
    }
    // The circle beyond the box of the step's piece by more than its radius on an axis: the
    // closest point below is too (a few comparisons, which skip only what that test would).
    const double reach = sc.radius + kBoxSlack;
    if (std::min(from.x(), s_.p.x()) - reach > sc.centre.x() ||
        std::max(from.x(), s_.p.x()) + reach < sc.centre.x() ||
        std::min(from.y(), s_.p.y()) - reach > sc.centre.y() ||
        std::max(from.y(), s_.p.y()) + reach < sc.centre.y()) {
      continue;
    }
    if (s_.v.squaredNorm() >= sc.max_speed * sc.max_speed) continue;
    const Vec2 d = s_.p - from;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((sc.centre - from).dot(d) / len2, 0.0, 1.0) : 0.0;
    if ((from + d * t - sc.centre).squaredNorm() >= r2) continue;
    if (saucer_holding(ki)) continue;
    if (find_hit<true>(Sweep{sc.centre - s_.p, 1.0}, -1).hit) continue;
    const double e0 = energy();
    s_.p = sc.centre;
    s_.v = Vec2(0, 0);
    s_.held = ki;
    // The cup sets the ball at its centre: what that changed of its energy (mostly the speed it
    // lost) is the saucer's, as a kicker's push is the kicker's.
    s_.energy_supplied += energy() - e0;
    s_.saucers_hit.push_back(ki);
    note();
    return;
  }
}

// Two balls of equal mass: the impulse along the normal n (from the other ball to this one)
// with the table's ball restitution, in the frame of their centre of mass; the outgoing
// relative velocity is turned by the table's jitter as a bounce off a wall is (keeping its
// speed, so neither momentum nor energy changes by it). A ball held in a saucer does not move:
// this one bounces off it as off a post. A resting contact (approach under rest_speed) gets
// the inelastic impulse (both keep the same speed along n), no jitter, and is no contact.
bool World::resolve_ball(const Hit& hit, int other_ball) {
  Ball& o = s_.others[static_cast<std::size_t>(other_ball)];
  const Vec2& n = hit.normal;
  if (hit.depth > 0) {
    s_.p += n * hit.depth;
    note();
  }
  const bool fixed = o.held >= 0;
  const Vec2 ov = fixed ? Vec2(0, 0) : o.v;
  const Vec2 rel = s_.v - ov;
  const double vn = rel.dot(n);
  if (vn >= -k_.rest_speed) {
    if (vn < 0) {
      if (fixed) {
        s_.v -= n * vn;
      } else {
        s_.v -= n * (0.5 * vn);
        o.v += n * (0.5 * vn);
      }
    }
    return false;
  }
  Vec2 out = rel - n * ((1 + scene_->spec.ball_restitution) * vn);
  if (k_.jitter > 0) {
    const Vec2 turned = rotate(out, s_.rng.uniform(-k_.jitter, k_.jitter));
    if (turned.dot(n) > 0) out = turned;
  }
  s_.ball_hits.push_back(Contact{-1, -vn, s_.p - n * k_.ball_radius});
  if (fixed) {
    s_.v = out;
  } else {
    const Vec2 centre = (s_.v + o.v) * 0.5;
    s_.v = centre + out * 0.5;
    o.v = centre - out * 0.5;
    if (in_sweep_) swept_[static_cast<std::size_t>(ball_of_other(other_ball))] = true;
  }
  return true;
}

std::optional<BallEnd> World::off_table() const {
  const double r = k_.ball_radius;
  if (s_.p.y() < k_.drain_y) return BallEnd::kDrained;
  if (!(s_.p.x() >= -r && s_.p.x() <= k_.width + r && s_.p.y() <= k_.height + r)) {
    return BallEnd::kEscaped;
  }
  return std::nullopt;
}

// Ball i (selected) ended: taken off and counted while others play on; the last ends the ball.
void World::end_or_lose(int i, BallEnd why) {
  if (ball_count() == 1) {
    end_ball(why);
    return;
  }
  if (path_) path_->push_back(PathPoint{s_.p, s_.angle, false, i, true});
  s_.lost.push_back(why);
  select(0);
  if (i == 0) {
    swap_ball(s_.others.front());  // ball 1 becomes ball 0
  }
  s_.others.erase(s_.others.begin() + (i == 0 ? 0 : i - 1));
  update_plain();
}

void World::step_balls() {
  if (any_short_) {
    for (int s = 0; s < 2; ++s) {
      if (!flipper_short(s)) continue;
      bool clear = true;
      for (int i = 0; i < ball_count() && clear; ++i) {
        select(i);
        clear = ball_clear_of_flipper(s);
      }
      select(0);
      if (clear) resume_flipper(s);
    }
    if (!ball_in_play()) return;
  }
  const double dt = k_.time_step;
  const bool saucers = !scene_->spec.saucers.empty();
  const int n = ball_count();
  for (int i = 0; i < n; ++i) {
    select(i);
    if (s_.held >= 0) continue;
    const Vec2 from = s_.p;
    advance_impl<true>(dt, true);
    if (saucers) capture(from);
  }
  select(0);
  s_.ball_time += dt;
  ++s_.steps;
  // Ends, last ball first (a lost ball's successors move down): off the table, then the time
  // limit (for all balls at once), then each moving ball's stuck rule.
  for (int i = ball_count() - 1; i >= 0 && ball_in_play(); --i) {
    select(i);
    if (auto why = off_table()) end_or_lose(i, *why);
  }
  select(0);
  if (!ball_in_play()) return;
  if (s_.ball_time >= s_.time_limit) {
    end_ball(BallEnd::kTimeout);
    return;
  }
  for (int i = ball_count() - 1; i >= 0 && ball_in_play(); --i) {
    select(i);
    if (s_.held >= 0 ||
        (s_.p - s_.stuck_anchor).squaredNorm() > k_.stuck_distance * k_.stuck_distance ||
        s_.up[0] || s_.up[1]) {
      s_.stuck_anchor = s_.p;
      s_.stuck_since = s_.ball_time;
    } else if (s_.ball_time - s_.stuck_since >= k_.stuck_time) {
      end_or_lose(i, BallEnd::kStuck);
    }
  }
  select(0);
}

// step_balls with ball 0 alone and moving (a table with saucers: the one-ball path has no
// capture), each part as step_balls does it for one ball: a short flipper resumes once the ball
// is clear of it, the move is the multiball one (with no other ball, advance_impl<true> is
// advance_impl<false> with the multiball overlap rule: <false, true>) and then the capture,
// and the ends come in the same order. end_or_lose of the only ball is end_ball.
void World::step_lone() {
  if (any_short_) {
    for (int s = 0; s < 2; ++s) {
      if (flipper_short(s) && ball_clear_of_flipper(s)) resume_flipper(s);
    }
    if (!ball_in_play()) return;
  }
  const double dt = k_.time_step;
  const Vec2 from = s_.p;
  advance_impl<false, true>(dt, true);
  capture(from);
  s_.ball_time += dt;
  ++s_.steps;
  if (auto why = off_table()) {
    end_ball(*why);
  } else if (s_.ball_time >= s_.time_limit) {
    end_ball(BallEnd::kTimeout);
  } else if (s_.held >= 0 ||
             (s_.p - s_.stuck_anchor).squaredNorm() > k_.stuck_distance * k_.stuck_distance ||
             s_.up[0] || s_.up[1]) {
    s_.stuck_anchor = s_.p;
    s_.stuck_since = s_.ball_time;
  } else if (s_.ball_time - s_.stuck_since >= k_.stuck_time) {
    end_ball(BallEnd::kStuck);
  }
}

void World::flip_balls(int side, double from, double to) {
  // As turn_flipper, over every ball: the energy the sweep gave all of them, then each ball's
  // end or push out.
  const double e0 = total_energy(), supplied = s_.energy_supplied;
  in_sweep_ = true;
  swept_.fill(false);
  const double end = sweep_balls(side, from, to);
  in_sweep_ = false;
  select(0);
  if (end != s_.angle[side]) set_angle(side, end);
  s_.energy_supplied = supplied + (total_energy() - e0);
  any_short_ = flipper_short(0) || flipper_short(1);
  for (int i = ball_count() - 1; i >= 0 && ball_in_play(); --i) {
    select(i);
    if (s_.held >= 0) continue;
    if (auto why = off_table()) {
      end_or_lose(i, *why);
    } else {
      push_out_of_everything();
    }
  }
  select(0);
}

// sweep_flipper over several balls: the flipper is at once where it first touches any of them
// and strikes that one; then the rest of the sweep goes in slices, the balls set moving by it
// (struck, or hit by a struck ball) flying each slice's time in turn, and the flipper turning
// to the first touch of any ball in the slice, striking it, and on. A ball the sweep never
// touches stands; one held in a saucer stops the flipper where it touches it. Returns where the
// flipper stopped (`to`, or short of it against a pinned ball).
double World::sweep_balls(int side, double from, double to) {
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double r = k_.ball_radius;
  FlipperTurn turn(f, r, from, to);
  while (turning(side, turn)) {
    const double next = turn.next();
    const int n = ball_count();
    if (!turn.first) {
      for (int i = 0; i < n; ++i) {
        if (!swept_[static_cast<std::size_t>(i)]) continue;
        select(i);
        if (s_.held < 0) advance_impl<true>(std::abs(next - turn.angle) / f.omega, false);
      }
    }
    std::optional<double> best;
    int who = -1;
    const Vec2 axis_next = flipper_axis(side, next);
    for (int i = 0; i < n; ++i) {
      select(i);
      if ((s_.p - f.pivot).norm() > turn.reach + kContactSlop) continue;
      const auto touch =
          flipper_first_touch(s_.p, r, f.pivot, f.length, f.base_radius, f.tip_radius, turn.angle,
                              next, pose_[side].axis, axis_next);
      if (touch && (!best || turn.sgn * (*touch - *best) < 0)) {
        best = touch;
        who = i;
      }
    }
    if (!best) {
      if (turn.first) return to;  // the sweep misses every ball
      turn.missed(next);
      set_angle(side, turn.angle);
      continue;
    }
    const bool pinned = turn.touched(*best, next);
    select(who);
    set_angle(side, turn.angle);
    // A ball held in a saucer cannot be moved: the flipper stops against it at once.
    if (s_.held >= 0 || pinned) return turn.angle;
    swept_[static_cast<std::size_t>(who)] = true;
    strike(side, turn.omega);
    if (turn.going()) carry(side, turn.angle, turn.slice_end(turn.angle));
  }
  return to;
}

}  // namespace pinball
