// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/world.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "pinball/core/check.hpp"
#include "pinball/core/hash.hpp"
#include "scene.hpp"

namespace pinball {

namespace {
// Collision-loop cap per step. A ball wedged in a corner resolves in a few iterations; past
// the cap it simply waits for the rest of the step (never advancing unchecked).
constexpr int kMaxIterations = 12;
// Chords along the inside of an arc (a ball sliding on a concave wall) stray at most this far
// (m) from the circle the centre runs on; at most this many of them per step.
constexpr double kSlideSagitta = 5e-5;
constexpr int kMaxSlides = 64;
}  // namespace

const char* to_string(BallEnd e) {
  static constexpr auto kNames =
      enum_names<BallEnd::kEscaped>({"in-play", "drain", "timeout", "stuck", "escaped"});
  return kNames[e];
}

World::World(const TableSpec& spec, std::uint64_t seed) {
  use_scene(StaticScene::make(spec));
  s_.rng.reseed(seed);
  const StaticScene& sc = *scene_;
  s_.time_limit = sc.spec.max_ball_time;
  s_.drop_up.assign(sc.drop_shapes.size(), 1);
  s_.sensor_inside.assign(sc.sensors.size(), 0);
  stamp_.assign(sc.shapes.size(), 0);
  for (int side = 0; side < 2; ++side) {
    s_.angle[side] = sc.spec.flippers[side].rest_angle;
    build_flipper(side);
  }
  update_plain();
}

World::~World() = default;

void World::use_scene(std::shared_ptr<const StaticScene> scene) {
  scene_ = std::move(scene);
  const StaticScene& sc = *scene_;
  const TableSpec& t = sc.spec;
  spec_ = &t;
  k_ = StepConstants{t.time_step,
                     t.gravity,
                     t.ball_radius,
                     t.rest_speed,
                     t.jitter,
                     t.drain_y,
                     t.width,
                     t.height,
                     t.stuck_distance,
                     t.stuck_time,
                     !sc.sensors.empty(),
                     !sc.drop_shapes.empty(),
                     sc.clear_origin,
                     sc.inv_clear_cell,
                     sc.clear_wd,
                     sc.clear_rowsd,
                     sc.clear_w,
                     sc.clear_all,
                     sc.clear_rest};
}

const std::vector<Body>& World::bodies() const {
  return scene_->bodies;
}
const std::vector<Shape>& World::static_shapes() const {
  return scene_->shapes;
}
const std::vector<Shape>& World::drop_shapes() const {
  return scene_->drop_shapes;
}

double World::energy() const {
  return 0.5 * s_.v.squaredNorm() + k_.gravity * s_.p.y();
}

void World::build_flipper(int side) {
  // At rest or up (almost always) the pose made once; between them, made now.
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double angle = s_.angle[side];
  if (same_bits(angle, f.rest_angle)) {
    pose_[side] = scene_->rest_pose[side];
  } else if (same_bits(angle, f.up_angle)) {
    pose_[side] = scene_->up_pose[side];
  } else {
    make_flipper_pose(f, scene_->flipper_body[side], scene_->spec.ball_radius, angle, pose_[side]);
  }
}

inline bool World::flipper_beyond(int side, const Sweep& sw) const {
  const FlipperSpec& f = scene_->spec.flippers[side];
  return flipper_out_of_reach(s_.p, sw.u, sw.t_max, f.pivot, pose_[side].axis, f.length,
                              scene_->flipper_grown[side]);
}

inline int World::static_reach(const Sweep& sw) const {
  if (!open_flight_) return kAny;
  const double fx = (s_.p.x() - k_.clear_origin.x()) * k_.inv_clear_cell;
  const double fy = (s_.p.y() - k_.clear_origin.y()) * k_.inv_clear_cell;
  // Outside the grid (or not a number): no bound, search in full.
  if (!(fx >= 0 && fy >= 0 && fx < k_.clear_wd && fy < k_.clear_rowsd)) return kAny;
  const std::size_t j =
      static_cast<std::size_t>(static_cast<int>(fy)) * static_cast<std::size_t>(k_.clear_w) +
      static_cast<std::size_t>(static_cast<int>(fx));
  const double len2 = sw.u.squaredNorm() * (sw.t_max * sw.t_max);
  const double all = k_.clear_all[j];
  if (len2 < all * all) return kNone;
  const ClearRest& c = k_.clear_rest[j];
  if (len2 < static_cast<double>(c.others) * c.others) return c.nearest;
  return kAny;
}

void World::sense(bool start) {
  // Locals, not the members: a write to the inside flags (bytes, which may alias anything)
  // would otherwise reload the ball's position at every sensor.
  const auto& sensors = scene_->sensors;
  const std::size_t n = sensors.size();
  std::uint8_t* inside = s_.sensor_inside.data();
  const Vec2 p = s_.p, last = s_.last_noted;
  const Vec2 d = p - last;
  const double len2 = d.squaredNorm();
  // A sensor the ball is outside of, whose box the piece's box misses, stays as it is: neither
  // entered nor inside (kBoxSlack is far above the rounding of the closest point below).
  const Box piece{std::min(p.x(), last.x()), std::min(p.y(), last.y()), std::max(p.x(), last.x()),
                  std::max(p.y(), last.y())};
  for (std::size_t k = 0; k < n; ++k) {
    const StaticScene::Sensor& sn = sensors[k];
    if (!inside[k] && !piece.meets(sn.box)) continue;
    const double r2 = sn.radius * sn.radius;
    const bool now_inside = (p - sn.centre).squaredNorm() < r2;
    // Entered when the piece from the last noted point comes within the radius while the
    // ball was outside; left when it ends outside.
    if (!start && !inside[k]) {
      const double t = len2 > 0 ? std::clamp((sn.centre - last).dot(d) / len2, 0.0, 1.0) : 0.0;
      if ((last + d * t - sn.centre).squaredNorm() < r2) {
        s_.rollovers_hit.push_back(static_cast<int>(k));
      }
    }
    inside[k] = now_inside;
  }
  s_.last_noted = p;
}

bool World::resolve(const Hit& hit, int body, const Vec2& surface_velocity) {
  const StaticScene& sc = *scene_;
  const Body& b = sc.bodies[body];
  const Vec2& n = hit.normal;
  if (hit.depth > 0) {
    s_.p += n * hit.depth;
    note();
  }
  if (surface_velocity.squaredNorm() > 0) ++s_.energy_inputs;  // a moving surface can give energy
  Vec2 rel = s_.v - surface_velocity;
  const double vn = rel.dot(n);
  if (vn >= -k_.rest_speed) {
    // Separating, or resting contact: slide, no bounce, no jitter.
    if (vn < 0) rel -= n * vn;
    s_.v = rel + surface_velocity;
    return false;
  }
  Vec2 out = rel - n * ((1 + b.restitution) * vn);
  if (b.kick > 0) out += n * b.kick;
  if (k_.jitter > 0) {
    // The paper's uncertainty cone: turn the outgoing direction by a small random angle,
    // keeping its speed; never turn it back into the surface.
    const Vec2 turned = rotate(out, s_.rng.uniform(-k_.jitter, k_.jitter));
    if (turned.dot(n) > 0) out = turned;
  }
  s_.contacts.push_back(Contact{body, -vn, s_.p - n * k_.ball_radius});
  const Vec2 v_in = s_.v;
  s_.v = out + surface_velocity;
  if (b.kick > 0) {
    ++s_.energy_inputs;
    s_.energy_supplied += 0.5 * (s_.v.squaredNorm() - v_in.squaredNorm());
  }
  return true;
}

// The box of the path p + u t, t in [0, t_max].
static Box path_box(const Vec2& p, const Sweep& sw) {
  const Vec2 end = p + sw.u * sw.t_max;
  return Box{std::min(p.x(), end.x()), std::min(p.y(), end.y()), std::max(p.x(), end.x()),
             std::max(p.y(), end.y())};
}

// Inlined into advance(), its one caller, which asks it once a step: as a call it cost about 4%
// of a Flail eval's instructions (registers saved and restored around a few comparisons).
template <bool kMulti>
[[gnu::always_inline]] inline bool World::path_clear(const Sweep& sw, int& reach) const {
  const StaticScene& sc = *scene_;
  reach = static_reach(sw);
  if (reach != kNone) return false;
  const Box path = path_box(s_.p, sw);
  for (int s = 0; s < 2; ++s) {
    if (path.meets(pose_[s].box) && !flipper_beyond(s, sw)) return false;
  }
  if constexpr (kMulti) {
    const double reach2 = 2 * k_.ball_radius + kBoxSlack;
    for (const Ball& o : s_.others) {
      if (path.meets(Box{o.p.x() - reach2, o.p.y() - reach2, o.p.x() + reach2, o.p.y() + reach2}))
        return false;
    }
  }
  if (!k_.drops) return true;
  for (std::size_t i = 0; i < sc.drop_shapes.size(); ++i) {
    if (s_.drop_up[i] && path.meets(sc.drop_boxes[i])) return false;
  }
  return true;
}

template <bool kMulti>
World::Found World::find_hit(const Sweep& sw, int skip_shape, int reach) {
  const StaticScene& sc = *scene_;
  const Vec2& u = sw.u;
  const double t_max = sw.t_max;
  const double r = k_.ball_radius;
  Found f;
  const Box path = path_box(s_.p, sw);
  // A ball in open flight, clear of every static shape by more than the path: no search. One
  // near a single shape and clear of the rest: that shape alone (the grid would find no other
  // that can be met, and the same query on it gives the same contact).
  if (reach == kUnknown) reach = static_reach(sw);
  if (reach >= 0) {
    if (reach != skip_shape) {
      auto h = time_of_impact(s_.p, u, r, sc.shapes[static_cast<std::size_t>(reach)], t_max);
      if (h) {
        f.hit = h;
        f.body = sc.shapes[static_cast<std::size_t>(reach)].body;
        f.shape = reach;
      }
    }
  } else if (reach == kAny) {
    // The grid cell of a coordinate along one axis. Truncation instead of floor: the two differ
    // only below 0, where the clamp gives 0 anyway.
    auto cell = [&sc](double v, double origin, int cells) {
      return std::clamp(static_cast<int>((v - origin) * sc.inv_cell), 0, cells - 1);
    };
    const int x0 = cell(path.x0, sc.grid_origin.x(), sc.grid_w);
    const int x1 = cell(path.x1, sc.grid_origin.x(), sc.grid_w);
    const int y0 = cell(path.y0, sc.grid_origin.y(), sc.grid_h);
    const int y1 = cell(path.y1, sc.grid_origin.y(), sc.grid_h);
    // One cell lists each shape once; over several, a shape is tested only the first time.
    const bool one_cell = x0 == x1 && y0 == y1;
    if (!one_cell && ++stamp_now_ == 0) {  // wrapped: clear the marks
      std::fill(stamp_.begin(), stamp_.end(), 0);
      stamp_now_ = 1;
    }
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto c = static_cast<std::size_t>(y * sc.grid_w + x);
        for (std::uint32_t k = sc.cell_start[c]; k < sc.cell_start[c + 1]; ++k) {
          const std::uint32_t i = sc.cell_items[k];
          if (!one_cell) {
            if (stamp_[i] == stamp_now_) continue;
            stamp_[i] = stamp_now_;
          }
          // The path's box must meet the shape's box grown by the ball's radius for any contact.
          if (!path.meets(sc.boxes[i])) continue;
          if (static_cast<int>(i) == skip_shape) continue;
          auto h = time_of_impact(s_.p, u, r, sc.shapes[i], f.hit ? f.hit->t : t_max);
          if (h && (!f.hit || h->t < f.hit->t)) {
            f.hit = h;
            f.body = sc.shapes[i].body;
            f.shape = static_cast<int>(i);
          }
        }
      }
    }
  }
  for (std::size_t i = 0; k_.drops && i < sc.drop_shapes.size(); ++i) {
    if (!s_.drop_up[i] || !path.meets(sc.drop_boxes[i])) continue;
    auto h = time_of_impact(s_.p, u, r, sc.drop_shapes[i], f.hit ? f.hit->t : t_max);
    if (h && (!f.hit || h->t < f.hit->t)) {
      f.hit = h;
      f.body = sc.drop_shapes[i].body;
      f.shape = -1;
    }
  }
  for (int s = 0; s < 2; ++s) {
    // The flipper as it stands, grown by the ball's radius (with open flight, also the nearer
    // bound of flipper_beyond; off, every flipper whose box meets the path is searched).
    if (!path.meets(pose_[s].box)) continue;
    if (open_flight_ && flipper_beyond(s, sw)) {
      ++flipper_skips_;
      continue;
    }
    for (const Shape& sh : pose_[s].shapes) {
      auto h = time_of_impact(s_.p, u, r, sh, f.hit ? f.hit->t : t_max);
      if (h && (!f.hit || h->t < f.hit->t)) {
        f.hit = h;
        f.body = sh.body;
        f.shape = -1;
      }
    }
  }
  if constexpr (kMulti) {
    if (!s_.others.empty()) hit_balls(sw, path, f);
  }
  return f;
}
template World::Found World::find_hit<true>(const Sweep&, int, int);

void World::hit_balls(const Sweep& sw, const Box& path, Found& f) const {
  // The other balls, standing where they are: circles of radius r (so 2 r between centres).
  const double r = k_.ball_radius;
  const double reach2 = 2 * r + kBoxSlack;
  for (std::size_t k = 0; k < s_.others.size(); ++k) {
    const Vec2& q = s_.others[k].p;
    if (!path.meets(Box{q.x() - reach2, q.y() - reach2, q.x() + reach2, q.y() + reach2})) continue;
    auto h = toi_circle(s_.p, sw.u, r, q, r, f.hit ? f.hit->t : sw.t_max);
    if (h && (!f.hit || h->t < f.hit->t)) {
      f.hit = h;
      f.body = -1;
      f.shape = -1;
      f.ball = static_cast<int>(k);
    }
  }
}

namespace {

// Gravity projected onto what the holding contacts (normals hold[0..holds-1]) allow: all of
// it, its part along one of them, or none (a ball wedged in a corner).
[[gnu::always_inline]] inline Vec2 held_gravity(const Vec2& g, const Vec2 (&hold)[2], int holds) {
  if (holds == 0) return g;
  const double a0 = g.dot(hold[0]);
  if (holds == 1) return a0 < 0 ? Vec2(g - hold[0] * a0) : g;
  const double a1 = g.dot(hold[1]);
  const Vec2 p0 = g - hold[0] * a0, p1 = g - hold[1] * a1;
  if (a0 >= 0 && a1 >= 0) return g;
  if (a0 < 0 && p0.dot(hold[1]) >= 0) return p0;
  if (a1 < 0 && p1.dot(hold[0]) >= 0) return p1;
  return Vec2(0, 0);
}

// A new holding contact of normal `n` for a ball of velocity `v` (already without speed into
// it): the same surface again replaces the last; one the ball leaves the previous contact for
// holds alone; else both hold, and a ball pressed into both (a wedge) stops.
[[gnu::always_inline]] inline void add_hold(const Vec2& n, Vec2& v, Vec2 (&hold)[2], int& holds) {
  if (holds > 0 && std::abs(n.dot(hold[holds - 1])) > 1 - 1e-9) {
    hold[holds - 1] = n;  // the same surface again
    return;
  }
  const Vec2 prev = holds > 0 ? hold[holds - 1] : Vec2(0, 0);
  const double along_prev = v.dot(prev);
  if (holds > 0 && along_prev > 1e-12) {
    hold[0] = n;  // it leaves the previous contact: only this one holds
    holds = 1;
    return;
  }
  if (holds > 0) v = Vec2(0, 0);  // pressed into both: a wedge stops it
  hold[0] = prev;
  hold[1] = n;
  if (holds == 0) hold[0] = n;
  holds = holds == 0 ? 1 : 2;
}

// Multiball: another ball the moving one rests against (normal n, from it to the moving ball).
// It stands still while this ball moves, so the move keeps no part into it (the chord's and
// gravity's) while the velocity keeps it: the two move on together (docs/physics.md).
struct BallHold {
  Vec2 n{0, 0};
  bool on = false;
  // Free again once moving away from it.
  void update(const Vec2& v) { on = on && v.dot(n) <= 0; }
  // The chord w of velocity v, without v's part into the other ball.
  Vec2 chord(const Vec2& v, const Vec2& w) const {
    const double d = v.dot(n);
    return on && d < 0 ? Vec2(w - n * d) : w;
  }
  Vec2 gravity(const Vec2& acc) const {
    const double an = acc.dot(n);
    return on && an < 0 ? Vec2(acc - n * an) : acc;
  }
  // Held by a wall too: the other ball then holds it as a wall does (no speed into it), the
  // holds' rule that never adds energy (alone, the ball hold keeps that too: docs/physics.md).
  void to_wall(Vec2& v, Vec2 (&hold)[2], int& holds) {
    if (!on || holds == 0) return;
    v -= n * v.dot(n);
    add_hold(n, v, hold, holds);
    on = false;
  }
};

}  // namespace

// The ball's flight within a step is the exact parabola of constant acceleration, followed
// piece by piece: over the time T left, the ball moves on the chord p + w t with w = v + a T/2
// (which ends exactly where the parabola does), its velocity being v + a t. Each contact is
// searched along the chord, so nothing is ever crossed; a contact mid-chord puts the ball on
// the chord, a little below the parabola, so a bounce never adds energy. A contact the ball
// would come back to within the step (resting, or a bounce too weak to beat gravity over the
// rest of the step) holds for the rest of the step: no speed into it, and the pull of gravity
// into it cancelled. A resting contact with the inside of an arc is followed along the arc
// (slide_along). Free flight conserves v^2/2 - a.p exactly.
template <bool kMulti, bool kKeepDeep>
void World::advance_impl(double duration, bool gravity) {
  double remaining = duration;
  const Vec2 g = vec2(0.0, gravity ? -k_.gravity : 0.0);
  Vec2 acc = g;
  // The holding contacts' normals (at most two: in the plane a third adds nothing). `acc` is
  // gravity projected onto what they allow: all of it, its part along one of them, or none
  // (a ball wedged in a corner).
  Vec2 hold[2];
  int holds = 0;
  int slide = -1;  // the arc whose inside the ball slides along
  int slides = 0;
  [[maybe_unused]] BallHold bh;  // multiball: another ball it rests against
  for (int iter = 0; remaining > 0;) {
    Found f;
    if constexpr (kMulti) bh.update(s_.v);
    if (slide >= 0 && slides < kMaxSlides) {
      ++slides;
      const Slide r = slide_along<kMulti>(slide, remaining, g.y(), f);
      if (r == Slide::kMoved) continue;
      slide = -1;
      if (r != Slide::kHit) continue;
    } else {
      slide = -1;
      if (iter++ >= kMaxIterations) {
        ++s_.capped_steps;
        return;
      }
      Vec2 w = s_.v + acc * (0.5 * remaining);
      if constexpr (kMulti) w = bh.chord(s_.v, w);
      // In open flight (most steps) nothing can be met: no search, the same move as below.
      int reach;
      const bool clear = path_clear<kMulti>(Sweep{w, remaining}, reach);
      if (clear)
        ++open_moves_;
      else
        f = find_hit<kMulti>(Sweep{w, remaining}, -1, reach);
      if (clear || !f.hit) {
        s_.p += w * remaining;
        s_.v += acc * remaining;
        note();
        return;
      }
      s_.p += w * f.hit->t;
      s_.v += acc * f.hit->t;
      remaining -= f.hit->t;
      note();
    }
    [[maybe_unused]] Hit scratch;
    const Hit& hit = kKeepDeep ? unpushed(*f.hit, scratch) : *f.hit;
    const bool bounced =
        kMulti && f.ball >= 0 ? resolve_ball(hit, f.ball) : resolve(hit, f.body, Vec2(0, 0));
    const Vec2& n = hit.normal;
    if (bounced && (s_.v + acc * (0.5 * remaining)).dot(n) >= 0) {
      // It bounced away, perhaps off what held it: gravity acts in full again (were it still
      // held, the next search finds that contact again at once).
      holds = 0;
      if constexpr (kMulti) bh.on = false;
    } else if (kMulti && f.ball >= 0) {
      bh = BallHold{n, s_.v.dot(n) <= 0};  // held by it while pressing into it
    } else if (hit.concave && f.shape >= 0 && (s_.v - n * s_.v.dot(n)).squaredNorm() > 1e-12) {
      // Resting on the inside of an arc: it slides along it (slide_along handles gravity);
      // what holds it afterwards is found anew.
      s_.v -= n * s_.v.dot(n);
      slide = f.shape;
      holds = 0;
    } else {
      // Held: no speed into the contact, nor away from it (a ball that would be back within
      // the step keeps none of a small separation, so holding never adds energy).
      s_.v -= n * s_.v.dot(n);
      add_hold(n, s_.v, hold, holds);
    }
    if constexpr (kMulti) bh.to_wall(s_.v, hold, holds);
    acc = held_gravity(g, hold, holds);
    if constexpr (kMulti) acc = bh.gravity(acc);
  }
}
template void World::advance_impl<true>(double, bool);
template void World::advance_impl<false, true>(double, bool);

// A ball resting against the inside of an arc and moving along it follows the arc on inscribed
// chords (each within kSlideSagitta of the circle its centre runs on), so however fast it goes
// it never leaves through the wall. The wall holds it while it pushes (v^2/rho at least
// gravity's pull away from it); its speed comes from energy, so sliding never adds any. The
// chord is checked against every other shape. Returns kNone when the ball is not sliding
// (separated, stopped, or past the arc's end), kHit with `found` filled when it met something.
template <bool kMulti>
World::Slide World::slide_along(int k, double& remaining, double gravity_y, Found& found) {
  const Vec2 gravity = vec2(0.0, gravity_y);
  const Shape& a = scene_->shapes[static_cast<std::size_t>(k)];
  const Vec2 d = s_.p - a.a;
  const double rho = d.norm();
  if (rho <= 1e-9) return Slide::kNone;
  const Vec2 radial = d / rho;
  const double s = s_.v.dot(perp(radial));
  const double speed = std::abs(s);
  if (speed < 1e-9 || s_.v.dot(radial) < -kApproachEpsilon) return Slide::kNone;
  if (s * s / rho + gravity.dot(radial) < 0) return Slide::kNone;  // gravity pulls it off
  const double dir = s > 0 ? 1.0 : -1.0;
  const double rest_angle = speed * remaining / rho;
  const double step_angle = std::min(rest_angle, std::sqrt(8 * kSlideSagitta / rho));
  // The angle left to the arc's end matters only if the step would reach it: a cheap test of
  // where the step ends first (a short step from inside an arc longer than two steps that ends
  // inside it has not crossed an end), the exact angle only if it might.
  double room = step_angle;
  const Vec2 ahead = rotate(d, dir * step_angle);
  if (a.span < 2 * step_angle || !arc_contains(a, ahead)) {
    double at = std::fmod(std::atan2(d.y(), d.x()) - a.start, 2 * kPi);
    if (at < 0) at += 2 * kPi;
    room = at > a.span ? 0.0 : (dir > 0 ? a.span - at : at);
  }
  const double ang = std::min(step_angle, room);
  if (ang <= 1e-12) {
    if (room <= 1e-12) {
      // At the arc's end, moving off it: a nanometre along the tangent (which keeps clear of
      // the end cap too) takes it past the end for certain, so that the faces' tests and this
      // one agree the wall has stopped.
      const double t = std::min(remaining, 1e-9 / speed);
      s_.p += s_.v * t;
      remaining -= t;
      note();
    }
    return Slide::kNone;
  }
  const Vec2 target = a.a + (ang == step_angle ? ahead : rotate(d, dir * ang));
  const double t_c = rho * ang / speed;
  const Vec2 u = (target - s_.p) / t_c;
  // Climbing, it may run out of speed on the way: it stops where its energy runs out.
  const double climb = gravity.dot(u);
  const double t_stop = climb < 0 ? s * s / (-2 * climb) : t_c;
  const bool stops = t_stop < t_c;
  found = find_hit<kMulti>(Sweep{u, stops ? t_stop : t_c}, k);
  const double t = found.hit ? found.hit->t : (stops ? t_stop : t_c);
  const Vec2 from = s_.p;
  s_.p = (found.hit || stops) ? Vec2(s_.p + u * t) : target;
  remaining = (!found.hit && !stops && ang == rest_angle) ? 0.0 : remaining - t;
  const Vec2 radial2 = (s_.p - a.a).normalized();
  const double s2 = std::max(0.0, s * s + 2 * gravity.dot(s_.p - from));
  s_.v = (stops && !found.hit) ? Vec2(0, 0) : Vec2(perp(radial2) * (dir * std::sqrt(s2)));
  note();
  if (found.hit) return Slide::kHit;
  return stops ? Slide::kNone : Slide::kMoved;
}

void World::step() {
  if (!ball_in_play()) return;
  if (!plain_) {
    if (s_.others.empty() && s_.held < 0) {
      step_lone();
    } else {
      step_balls();
    }
    return;
  }
  // A flipper stopped short by a pinned ball goes on once the ball has moved clear of it (one
  // flag read a step: the hot path).
  if (any_short_) {
    for (int s = 0; s < 2; ++s) {
      if (flipper_short(s) && ball_clear_of_flipper(s)) resume_flipper(s);
    }
    if (!ball_in_play()) return;
  }
  const double dt = k_.time_step;
  advance(dt, true);
  s_.ball_time += dt;
  ++s_.steps;

  if (ended_off_table()) {
    // drained or escaped
  } else if (s_.ball_time >= s_.time_limit) {
    end_ball(BallEnd::kTimeout);
  } else {
    if ((s_.p - s_.stuck_anchor).squaredNorm() > k_.stuck_distance * k_.stuck_distance ||
        s_.up[0] || s_.up[1]) {
      s_.stuck_anchor = s_.p;
      s_.stuck_since = s_.ball_time;
    } else if (s_.ball_time - s_.stuck_since >= k_.stuck_time) {
      end_ball(BallEnd::kStuck);
    }
  }
}

bool World::ended_off_table() {
  const double r = k_.ball_radius;
  // Below the drain line first: a fast ball may cross it and end the step beyond a side wall's
  // end, and that ball drained. Then off the table, or not a number (every comparison with NaN
  // is false; -inf is below the drain).
  if (s_.p.y() < k_.drain_y) {
    end_ball(BallEnd::kDrained);
  } else if (!(s_.p.x() >= -r && s_.p.x() <= k_.width + r && s_.p.y() <= k_.height + r)) {
    end_ball(BallEnd::kEscaped);
  } else {
    return false;
  }
  return true;
}

void World::set_angle(int side, double angle) {
  s_.angle[side] = angle;
  build_flipper(side);
  note();
}

void World::strike(int side, double omega) {
  const FlipperSpec& f = scene_->spec.flippers[side];
  Vec2 n;
  flipper_distance(s_.p, f.pivot, f.length, f.base_radius, f.tip_radius, pose_[side].axis, &n);
  const Vec2 cp = s_.p - n * k_.ball_radius;
  resolve(Hit{0, n, 0}, scene_->flipper_body[side], perp(cp - f.pivot) * omega);
}

void World::carry(int side, double at, double next) {
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double t = std::abs(next - at) / f.omega;
  if (!(t > 0)) return;
  const Vec2 axis = flipper_axis(side, next);
  const double r = k_.ball_radius;
  // The gap is kCarryGap over a whole slice, its share of it over a shorter one (the last slice
  // before `to` may be as short as rounding makes it: a fixed gap over it asked 1e8 m/s).
  const double gap = kCarryGap * std::min(1.0, std::abs(next - at) / kSweepSlice);
  // No point of the flipper moves faster than this: what the push may give the ball at most.
  const double fastest = f.omega * (f.length + std::max(f.base_radius, f.tip_radius) + r);
  const Vec2 v0 = s_.v;
  // Where the ball would be when the flipper stands at `next`, if nothing stops it: not inside
  // the flipper there. The normal changes a little with the push; a few rounds settle it.
  for (int round = 0; round < 3; ++round) {
    const Vec2 q = s_.p + s_.v * t;
    Vec2 n;
    const double d =
        flipper_distance(q, f.pivot, f.length, f.base_radius, f.tip_radius, axis, &n) - r;
    if (d >= gap) break;
    s_.v += n * ((gap - d) / t);
  }
  const Vec2 dv = s_.v - v0;
  const double push = dv.norm();
  if (push > fastest) s_.v = v0 + dv * (fastest / push);
}

// Instant, as in the paper: the flipper is at once where it first touches the ball (exactly:
// flipper_first_touch), strikes it, and is then fully extended. While the real flipper would
// finish its sweep (|to - contact| / omega, no game time passes) the struck ball flies ahead
// of it: the rest of the sweep is followed in slices, the ball moving with the flipper standing
// at its current angle, then the flipper turning with the ball standing and striking again if
// it catches up, so the ball can never pass through the flipper. A strike where the flipper's
// surface barely moves into the ball (near the pivot, where it turns in place) would leave it
// in the flipper's way: carry() gives it the flipper's speed there, so the flipper pushes it
// along as a real one does. Once the ball is out of the flipper's reach, the flipper stands at
// `to` and the ball flies out the rest of the time. Only a ball held against another solid
// stops the flipper (the strikes then make no headway).
double World::sweep_flipper(int side, double from, double to) {
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double r = k_.ball_radius;
  FlipperTurn turn(f, r, from, to);
  while (turning(side, turn)) {
    if ((s_.p - f.pivot).norm() > turn.reach + kContactSlop) {
      set_angle(side, to);
      if (!turn.first) advance(std::abs(to - turn.angle) / f.omega, false);
      return to;
    }
    const double next = turn.next();
    if (!turn.first) advance(std::abs(next - turn.angle) / f.omega, false);
    // pose_[side].axis is the axis at turn.angle (set_angle keeps the two together).
    const auto touch =
        flipper_first_touch(s_.p, r, f.pivot, f.length, f.base_radius, f.tip_radius, turn.angle,
                            next, pose_[side].axis, flipper_axis(side, next));
    if (!touch) {
      if (turn.first) return to;  // the sweep misses the ball
      turn.missed(next);
      set_angle(side, turn.angle);
      continue;
    }
    const bool pinned = turn.touched(*touch, next);
    set_angle(side, turn.angle);
    // Pinned: the flipper stops against the ball.
    if (pinned) return turn.angle;
    strike(side, turn.omega);
    if (turn.going()) carry(side, turn.angle, turn.slice_end(turn.angle));
  }
  return to;
}

bool World::turning(int side, FlipperTurn& turn) {
  if (!turn.going()) return false;
  if (!turn.at_end()) return true;
  set_angle(side, turn.to);
  return false;
}

void World::push_out_of_everything() {
  // The flipper at its new pose must not contain the ball; nor may anything else.
  const double r = k_.ball_radius;
  double pushed = 0;
  bool moved = false;
  // Out along `n` by the overlap -d (and a nanometre), with no speed left into the surface.
  auto push = [&](const Vec2& n, double d) {
    s_.p += n * (-d + 1e-9);
    const double vn = s_.v.dot(n);
    if (vn < 0) s_.v -= n * vn;
    moved = true;
    pushed += -d;
  };
  for (int round = 0; round < 4; ++round) {
    moved = false;
    for (int s = 0; s < 2; ++s) {
      const FlipperSpec& f = scene_->spec.flippers[s];
      Vec2 n;
      const double d = flipper_distance(s_.p, f.pivot, f.length, f.base_radius, f.tip_radius,
                                        pose_[s].axis, &n) -
                       r;
      if (d < 0) push(n, d);
    }
    for (std::size_t i = 0; i < scene_->drop_shapes.size(); ++i) {
      if (!s_.drop_up[i]) continue;
      const Shape& sh = scene_->drop_shapes[i];
      const double d = signed_distance(s_.p, sh) - r;
      if (d < 0) push(surface_normal(s_.p, sh), d);
    }
    // A ball whose clearance cell has a positive bound overlaps no static shape (a path of
    // length 0 is then clear of them all): nothing to test.
    const bool statics_clear = static_reach(Sweep{Vec2(0, 0), 0.0}) == kNone;
    for (std::size_t i = 0; !statics_clear && i < scene_->shapes.size(); ++i) {
      const Shape& sh = scene_->shapes[i];
      if (sh.one_way) continue;  // a ball passing a gate from behind overlaps it: no push
      // Only a shape whose box, grown by the ball's radius, holds the centre can overlap it.
      const Box& b = scene_->boxes[i];
      if (s_.p.x() > b.x1 || s_.p.x() < b.x0 || s_.p.y() > b.y1 || s_.p.y() < b.y0) continue;
      const double d = signed_distance(s_.p, sh) - r;
      if (d < 0) push(surface_normal(s_.p, sh), d);
    }
    if (moved) note();
    if (!moved) break;
  }
  if (pushed > 0) {
    ++push_outs_;
    longest_push_ = std::max(longest_push_, pushed);
  }
}

void World::set_flipper(int side, bool up) {
  PINBALL_CHECK(side == kLeft || side == kRight);  // an entry point: always on
  if (s_.up[side] == up) return;
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double from = s_.angle[side];
  const double to = up ? f.up_angle : f.rest_angle;
  s_.up[side] = up;
  if (!ball_in_play()) {
    if (to != s_.angle[side]) set_angle(side, to);
    any_short_ = flipper_short(0) || flipper_short(1);
    return;
  }
  if (plain_) {
    turn_flipper(side, from, to);
  } else {
    flip_balls(side, from, to);
  }
  // The other flipper, held but stopped short by a ball pinned against this one, goes on up
  // once this move has freed it (as its solenoid would).
  const int o = 1 - side;
  if (ball_in_play() && flipper_short(o)) resume_flipper(o);
}

void World::turn_flipper(int side, double from, double to) {
  // The sweep is a source of energy: what it gave is what it changed (its strikes, and the
  // struck ball's flight while the flipper finishes, in which no time passes and gravity does
  // not act). A push out of a solid afterwards is not.
  const double e0 = energy(), supplied = s_.energy_supplied;
  const double end = sweep_flipper(side, from, to);
  if (end != s_.angle[side]) set_angle(side, end);
  s_.energy_supplied = supplied + (energy() - e0);
  any_short_ = flipper_short(0) || flipper_short(1);
  // The struck ball's flight may have taken it out through the drain (or off the table).
  if (!ended_off_table()) push_out_of_everything();
}

bool World::ball_clear_of_flipper(int side) const {
  const FlipperSpec& f = scene_->spec.flippers[side];
  return flipper_distance(s_.p, f.pivot, f.length, f.base_radius, f.tip_radius, pose_[side].axis,
                          nullptr) -
             scene_->spec.ball_radius >
         1e-6;
}

bool World::flipper_short(int side) const {
  const FlipperSpec& f = scene_->spec.flippers[side];
  return !same_bits(s_.angle[side], s_.up[side] ? f.up_angle : f.rest_angle);
}

void World::resume_flipper(int side) {
  const FlipperSpec& f = scene_->spec.flippers[side];
  const double to = s_.up[side] ? f.up_angle : f.rest_angle;
  if (plain_) {
    turn_flipper(side, s_.angle[side], to);
  } else {
    flip_balls(side, s_.angle[side], to);
  }
}

}  // namespace pinball
