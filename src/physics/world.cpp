// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "pinball/core/check.hpp"
#include "pinball/core/hash.hpp"

namespace pinball {

namespace {
// Collision-loop cap per step. A ball wedged in a corner resolves in a few iterations; past
// the cap it simply waits for the rest of the step (never advancing unchecked).
constexpr int kMaxIterations = 12;
// Chords along the inside of an arc (a ball sliding on a concave wall) stray at most this far
// (m) from the circle the centre runs on; at most this many of them per step.
constexpr double kSlideSagitta = 5e-5;
constexpr int kMaxSlides = 64;
// While a struck ball flies ahead of its flipper, the flipper's remaining sweep is followed
// in turns of this angle (radians): the ball moves, then the flipper catches up.
const double kSweepSlice = deg_to_rad(1.0);
// A strike that finds the flipper less than kStallTurn (radians) further on than the one before
// makes no headway; after kMaxStalls of them in a row the ball is pinned (held against another
// solid, it cannot be moved) and the flipper stops where it meets it. However a sweep goes, it
// strikes at most kMaxStrikesPerSlice times per slice of it, and at least kMinStrikes.
constexpr double kStallTurn = 1e-4;
constexpr int kMaxStalls = 8;
constexpr int kMaxStrikesPerSlice = 4;
constexpr int kMinStrikes = 64;
// carry() sends a struck ball this far (m) clear of the flipper's next pose: beyond the
// contact slop, so that the next slice finds the flipper touching it only if it came back.
constexpr double kCarryGap = 4 * kContactSlop;
}  // namespace

const char* to_string(BallEnd e) {
  switch (e) {
    case BallEnd::kInPlay:
      return "in-play";
    case BallEnd::kDrained:
      return "drain";
    case BallEnd::kTimeout:
      return "timeout";
    case BallEnd::kStuck:
      return "stuck";
    case BallEnd::kEscaped:
      return "escaped";
  }
  return "?";
}

World::World(const TableSpec& spec, std::uint64_t seed)
    : spec_(spec), rng_(seed), time_limit_(spec.max_ball_time) {
  PINBALL_CHECK_EQ(spec_.flippers.size(), 2u);
  resolve_spec(spec_);  // a spec made in code has its names resolved too
  build_static();
  for (int s = 0; s < 2; ++s) {
    Body b;
    b.kind = Body::Kind::kFlipper;
    b.index = s;
    b.restitution = spec_.flippers[s].restitution;
    flipper_body_[s] = static_cast<int>(bodies_.size());
    bodies_.push_back(b);
    const FlipperSpec& f = spec_.flippers[s];
    make_flipper_pose(s, f.rest_angle, rest_pose_[s]);
    make_flipper_pose(s, f.up_angle, up_pose_[s]);
    flipper_grown_[s] =
        flipper_reach_radius(f.length, f.base_radius, f.tip_radius, spec_.ball_radius);
    angle_[s] = f.rest_angle;
    build_flipper(s);
  }
}

void World::build_static() {
  for (std::size_t i = 0; i < spec_.walls.size(); ++i) {
    const auto& w = spec_.walls[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(
        Body{Body::Kind::kWall, static_cast<int>(i), w.restitution, w.kick, w.score, -1, w.bonus});
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      shapes_.push_back(
          make_segment(w.points[k], w.points[k + 1], w.thickness / 2, w.one_way, body));
    }
  }
  for (std::size_t i = 0; i < spec_.arcs.size(); ++i) {
    const auto& a = spec_.arcs[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kArc, static_cast<int>(i), a.restitution, 0, 0, -1, 0});
    shapes_.push_back(
        make_arc(a.centre, a.radius, a.thickness / 2, a.start, a.end - a.start, body));
  }
  for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
    const auto& o = spec_.obstacles[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kObstacle, static_cast<int>(i), o.restitution, o.kick,
                           o.points, o.member.group, o.bonus});
    Shape s;
    s.kind = ShapeKind::kCircle;
    s.a = o.centre;
    s.radius = o.radius;
    s.body = body;
    shapes_.push_back(s);
  }

  // Drop targets: outside the grid (they come and go), each tested while it stands.
  for (std::size_t i = 0; i < spec_.drop_targets.size(); ++i) {
    const auto& d = spec_.drop_targets[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kDropTarget, static_cast<int>(i), d.restitution, 0, d.points,
                           d.member.group, d.bonus});
    const Shape s = make_segment(d.a, d.b, d.thickness / 2, false, body);
    drop_shapes_.push_back(s);
    Vec2 lo, hi;
    shape_bounds(s, spec_.ball_radius, lo, hi);
    drop_boxes_.push_back(Box{lo.x(), lo.y(), hi.x(), hi.y()});
  }
  drop_up_.assign(drop_shapes_.size(), 1);
  for (const auto& r : spec_.rollovers) sensors_.push_back(Sensor{r.centre, r.radius, false});

  // Grid over the playfield plus a margin, so a ball slightly outside still finds walls.
  const double margin = 4 * spec_.ball_radius;
  grid_origin_ = Vec2(-margin, std::min(0.0, spec_.drain_y) - margin);
  grid_w_ = static_cast<int>(std::ceil((spec_.width + 2 * margin) / cell_));
  grid_h_ = static_cast<int>(std::ceil((spec_.height - grid_origin_.y() + margin) / cell_));
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(grid_w_ * grid_h_));
  for (std::uint32_t i = 0; i < shapes_.size(); ++i) {
    Vec2 lo, hi;
    shape_bounds(shapes_[i], spec_.ball_radius + 1e-6, lo, hi);
    const int x0 =
        std::clamp(static_cast<int>((lo.x() - grid_origin_.x()) / cell_), 0, grid_w_ - 1);
    const int x1 =
        std::clamp(static_cast<int>((hi.x() - grid_origin_.x()) / cell_), 0, grid_w_ - 1);
    const int y0 =
        std::clamp(static_cast<int>((lo.y() - grid_origin_.y()) / cell_), 0, grid_h_ - 1);
    const int y1 =
        std::clamp(static_cast<int>((hi.y() - grid_origin_.y()) / cell_), 0, grid_h_ - 1);
    // A cell of the box lists the shape only if the shape, grown by the ball's radius, can reach
    // into it: the distance to the surface changes by at most the distance moved, so a cell
    // whose centre is further than that plus half its diagonal holds no point within reach
    // (a long diagonal wall's box covers many cells it never comes near).
    const double reach = spec_.ball_radius + 1e-6 + 0.5 * std::sqrt(2.0) * cell_ + 1e-9;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 centre = grid_origin_ + Vec2((x + 0.5) * cell_, (y + 0.5) * cell_);
        if (signed_distance(centre, shapes_[i]) > reach) continue;
        cells[static_cast<std::size_t>(y * grid_w_ + x)].push_back(i);
      }
    }
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<std::uint32_t>(cells[c].size());
    cell_items_.insert(cell_items_.end(), cells[c].begin(), cells[c].end());
  }
  stamp_.assign(shapes_.size(), 0);
  inv_cell_ = 1.0 / cell_;
  for (const Shape& sh : shapes_) {
    Vec2 lo, hi;
    shape_bounds(sh, spec_.ball_radius + 1e-6, lo, hi);
    boxes_.push_back(Box{lo.x(), lo.y(), hi.x(), hi.y()});
  }
  build_clearance();
}

// The clearance of a point x is c(x) = min over the static shapes of signed_distance(x) - r:
// how far the ball centred at x is from touching any of them. It changes by at most the
// distance moved, so over a cell of side h it is at least c(centre) - h / sqrt(2), and along a
// path of length L from any point of the cell at least that bound minus L. A time-of-impact
// query reports a contact only within kContactSlop of touching, so a path shorter than its
// cell's bound (less a margin far above rounding) meets no static shape: find_hit may skip
// them and return exactly what the full search would. Bounds are capped at kClearCap (longer
// than a step's path at any ordinary speed), so only shapes within that reach of a cell are
// measured. The grid depends on the static shapes and the ball alone, so Worlds of the same
// table in one process share one, made once (about 3 million instructions on a shipped table,
// which would matter where a World is made per ball).
namespace {
constexpr double kClearCap = 0.03;     // m
constexpr double kClearMargin = 1e-6;  // m

std::vector<double> clearance_key(const std::vector<Shape>& shapes, double r, double cell,
                                  const Vec2& origin, int w, int h) {
  std::vector<double> k{
      r, cell, origin.x(), origin.y(), static_cast<double>(w), static_cast<double>(h)};
  for (const Shape& s : shapes) {
    k.insert(k.end(), {static_cast<double>(s.kind), s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.radius,
                       s.half_thickness, s.start, s.span});
  }
  return k;
}
}  // namespace

void World::build_clearance() {
  const double r = spec_.ball_radius;
  const double margin = 4 * r;
  clear_origin_ = Vec2(-margin, std::min(0.0, spec_.drain_y) - margin);
  const double w = spec_.width + 2 * margin, h = spec_.height - clear_origin_.y() + margin;
  // 2.5 mm cells (5 mm left a ball in the shooter lane, 5.5 mm from each wall, with a bound
  // below its step), coarser on a very large table (at most about a million cells).
  clear_cell_ = std::max(0.0025, std::sqrt(w * h / 1e6));
  inv_clear_cell_ = 1.0 / clear_cell_;
  clear_w_ = static_cast<int>(std::ceil(w / clear_cell_));
  clear_rows_ = static_cast<int>(std::ceil(h / clear_cell_));
  clear_wd_ = clear_w_;
  clear_rowsd_ = clear_rows_;

  // The last few grids made stay cached (a World made per ball would otherwise remake it).
  constexpr std::size_t kCached = 8;
  static std::mutex mu;
  static std::vector<std::pair<std::vector<double>, std::shared_ptr<const ClearGrid>>>
      made;  // most recently used last
  std::vector<double> key =
      clearance_key(shapes_, r, clear_cell_, clear_origin_, clear_w_, clear_rows_);
  std::lock_guard<std::mutex> lock(mu);
  for (std::size_t i = 0; i < made.size(); ++i) {
    if (made[i].first == key) {
      clear_ = made[i].second;
      clear_all_ = clear_->all.data();
      clear_rest_ = clear_->rest.data();
      std::rotate(made.begin() + static_cast<std::ptrdiff_t>(i),
                  made.begin() + static_cast<std::ptrdiff_t>(i) + 1, made.end());
      return;
    }
  }
  if (made.size() >= kCached) made.erase(made.begin());
  // Per cell: the smallest bound, its shape, and the smallest over the other shapes.
  const std::size_t n = static_cast<std::size_t>(clear_w_) * clear_rows_;
  std::vector<double> c1(n, kClearCap), c2(n, kClearCap);
  std::vector<std::int32_t> k1(n, -1);
  const double half_diag = 0.5 * std::sqrt(2.0) * clear_cell_;
  auto cell_of = [&](double v, double o, int m) {
    return std::clamp(static_cast<int>(std::floor((v - o) * inv_clear_cell_)), 0, m - 1);
  };
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& sh = shapes_[i];
    // Outside the shape's box grown by r + cap + a cell, every point of a cell is further
    // than the cap from the shape.
    Vec2 lo, hi;
    shape_bounds(sh, r + kClearCap + clear_cell_, lo, hi);
    const int x0 = cell_of(lo.x(), clear_origin_.x(), clear_w_);
    const int x1 = cell_of(hi.x(), clear_origin_.x(), clear_w_);
    const int y0 = cell_of(lo.y(), clear_origin_.y(), clear_rows_);
    const int y1 = cell_of(hi.y(), clear_origin_.y(), clear_rows_);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 centre = clear_origin_ + Vec2((x + 0.5) * clear_cell_, (y + 0.5) * clear_cell_);
        const std::size_t j = static_cast<std::size_t>(y) * clear_w_ + x;
        const double v = signed_distance(centre, sh) - r;
        if (v < c1[j]) {
          c2[j] = c1[j];
          c1[j] = v;
          k1[j] = static_cast<std::int32_t>(i);
        } else if (v < c2[j]) {
          c2[j] = v;
        }
      }
    }
  }
  auto bound = [&](double v) {
    v -= half_diag + kClearMargin;
    float f = v > 0 ? static_cast<float>(v) : 0.0f;
    if (f > v) f = std::nextafter(f, 0.0f);  // round down: a bound must never grow
    return f;
  };
  auto grid = std::make_shared<ClearGrid>();
  grid->all.resize(n);
  grid->rest.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    grid->all[j] = bound(c1[j]);
    grid->rest[j] = ClearRest{bound(c2[j]), k1[j]};
  }
  clear_ = grid;
  clear_all_ = clear_->all.data();
  clear_rest_ = clear_->rest.data();
  made.emplace_back(std::move(key), clear_);
}

void World::build_flipper(int side) {
  // At rest or up (almost always) the pose made once; between them, made now.
  const FlipperSpec& f = spec_.flippers[side];
  const double angle = angle_[side];
  const FlipperPose& pose = same_bits(angle, f.rest_angle) ? rest_pose_[side]
                            : same_bits(angle, f.up_angle)
                                ? up_pose_[side]
                                : make_flipper_pose(side, angle, scratch_pose_);
  pose_[side] = pose;
}

const World::FlipperPose& World::make_flipper_pose(int side, double angle, FlipperPose& out) const {
  const FlipperSpec& f = spec_.flippers[side];
  const Vec2 axis = vec2(std::cos(angle), std::sin(angle));
  out.axis = axis;
  flipper_outline(f.pivot, axis, f.length, f.base_radius, f.tip_radius, flipper_body_[side],
                  out.shapes);
  const Vec2 tip = f.pivot + axis * f.length;
  const double g = spec_.ball_radius + 1e-6;
  const Vec2 lo = f.pivot.cwiseMin(tip) - Vec2(1, 1) * (std::max(f.base_radius, f.tip_radius) + g);
  const Vec2 hi = f.pivot.cwiseMax(tip) + Vec2(1, 1) * (std::max(f.base_radius, f.tip_radius) + g);
  out.box = Box{lo.x(), lo.y(), hi.x(), hi.y()};
  return out;
}

void World::loosen_clearance_for_test(double metres) {
  auto grid = std::make_shared<ClearGrid>(*clear_);
  for (float& a : grid->all) a += static_cast<float>(metres);
  for (ClearRest& c : grid->rest) c.others += static_cast<float>(metres);
  clear_ = std::move(grid);
  clear_all_ = clear_->all.data();
  clear_rest_ = clear_->rest.data();
}

void World::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  clear_contacts();
  std::fill(drop_up_.begin(), drop_up_.end(), 1);
  remove_ball();
}

void World::remove_ball() {
  has_ball_ = false;
  end_ = BallEnd::kInPlay;
  for (int s = 0; s < 2; ++s) {
    up_[s] = false;
    angle_[s] = spec_.flippers[s].rest_angle;
    build_flipper(s);
  }
  any_short_ = false;
}

void World::place_ball(const Vec2& position, const Vec2& velocity) {
  const double e0 = energy();
  has_ball_ = true;
  end_ = BallEnd::kInPlay;
  p_ = position;
  v_ = velocity;
  ball_time_ = 0;
  stuck_anchor_ = p_;
  stuck_since_ = 0;
  ++energy_inputs_;
  energy_supplied_ += energy() - e0;
  note(true);
}

void World::launch(double strength) {
  const auto& l = spec_.launcher;
  const double factor = 1 + rng_.uniform(-l.random, l.random);
  // strength 1 is exactly the fixed launcher's speed (the paper's tables have no plunger).
  const double s = std::clamp(strength, 0.0, 1.0);
  const double speed = s >= 1 ? l.speed : l.min_speed + (l.speed - l.min_speed) * s;
  place_ball(l.position, Vec2(std::cos(l.direction), std::sin(l.direction)) * (speed * factor));
}

void World::nudge(const Vec2& dv) {
  if (!ball_in_play()) return;
  const double e0 = energy();
  v_ += dv;
  ++energy_inputs_;
  energy_supplied_ += energy() - e0;
}

void World::sense(bool start) {
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    Sensor& s = sensors_[k];
    // Entered when the piece from the last noted point comes within the radius while the
    // ball was outside; left when it ends outside.
    bool touched;
    if (start) {
      touched = (p_ - s.centre).squaredNorm() < s.radius * s.radius;
    } else {
      const Vec2 d = p_ - last_noted_;
      const double len2 = d.squaredNorm();
      const double t =
          len2 > 0 ? std::clamp((s.centre - last_noted_).dot(d) / len2, 0.0, 1.0) : 0.0;
      touched = (last_noted_ + d * t - s.centre).squaredNorm() < s.radius * s.radius;
    }
    if (touched && !s.inside && !start) rollovers_hit_.push_back(static_cast<int>(k));
    s.inside = (p_ - s.centre).squaredNorm() < s.radius * s.radius;
  }
  last_noted_ = p_;
}

void World::end_ball(BallEnd why) {
  end_ = why;
}

bool World::resolve(const Hit& hit, int body, const Vec2& surface_velocity) {
  const Body& b = bodies_[body];
  const Vec2& n = hit.normal;
  if (hit.depth > 0) {
    p_ += n * hit.depth;
    note();
  }
  if (surface_velocity.squaredNorm() > 0) ++energy_inputs_;  // a moving surface can give energy
  Vec2 rel = v_ - surface_velocity;
  const double vn = rel.dot(n);
  if (vn >= -spec_.rest_speed) {
    // Separating, or resting contact: slide, no bounce, no jitter.
    if (vn < 0) rel -= n * vn;
    v_ = rel + surface_velocity;
    return false;
  }
  Vec2 out = rel - n * ((1 + b.restitution) * vn);
  if (b.kick > 0) out += n * b.kick;
  if (spec_.jitter > 0) {
    // The paper's uncertainty cone: turn the outgoing direction by a small random angle,
    // keeping its speed; never turn it back into the surface.
    const Vec2 turned = rotate(out, rng_.uniform(-spec_.jitter, spec_.jitter));
    if (turned.dot(n) > 0) out = turned;
  }
  contacts_.push_back(Contact{body, -vn, p_ - n * spec_.ball_radius});
  const Vec2 v_in = v_;
  v_ = out + surface_velocity;
  if (b.kick > 0) {
    ++energy_inputs_;
    energy_supplied_ += 0.5 * (v_.squaredNorm() - v_in.squaredNorm());
  }
  return true;
}

World::Box World::path_box(const Vec2& u, double t_max) const {
  const Vec2 end = p_ + u * t_max;
  return Box{std::min(p_.x(), end.x()), std::min(p_.y(), end.y()), std::max(p_.x(), end.x()),
             std::max(p_.y(), end.y())};
}

// Inlined into advance(), its one caller, which asks it once a step: as a call it cost about 4%
// of a Flail eval's instructions (registers saved and restored around a few comparisons).
[[gnu::always_inline]] inline bool World::path_clear(const Vec2& u, double t_max,
                                                     int& reach) const {
  reach = static_reach(u, t_max);
  if (reach != kNone) return false;
  const Box path = path_box(u, t_max);
  for (int s = 0; s < 2; ++s) {
    if (path.meets(pose_[s].box) && !flipper_beyond(s, u, t_max)) return false;
  }
  for (std::size_t i = 0; i < drop_shapes_.size(); ++i) {
    if (drop_up_[i] && path.meets(drop_boxes_[i])) return false;
  }
  return true;
}

World::Found World::find_hit(const Vec2& u, double t_max, int skip_shape, int reach) {
  const double r = spec_.ball_radius;
  Found f;
  const Box path = path_box(u, t_max);
  // A ball in open flight, clear of every static shape by more than the path: no search. One
  // near a single shape and clear of the rest: that shape alone (the grid would find no other
  // that can be met, and the same query on it gives the same contact).
  if (reach == kUnknown) reach = static_reach(u, t_max);
  if (reach >= 0) {
    if (reach != skip_shape) {
      auto h = time_of_impact(p_, u, r, shapes_[static_cast<std::size_t>(reach)], t_max);
      if (h) {
        f.hit = h;
        f.body = shapes_[static_cast<std::size_t>(reach)].body;
        f.shape = reach;
      }
    }
  } else if (reach == kAny) {
    // Truncation instead of floor: the two differ only below 0, where the clamp gives 0 anyway.
    const int x0 =
        std::clamp(static_cast<int>((path.x0 - grid_origin_.x()) * inv_cell_), 0, grid_w_ - 1);
    const int x1 =
        std::clamp(static_cast<int>((path.x1 - grid_origin_.x()) * inv_cell_), 0, grid_w_ - 1);
    const int y0 =
        std::clamp(static_cast<int>((path.y0 - grid_origin_.y()) * inv_cell_), 0, grid_h_ - 1);
    const int y1 =
        std::clamp(static_cast<int>((path.y1 - grid_origin_.y()) * inv_cell_), 0, grid_h_ - 1);
    // One cell lists each shape once; over several, a shape is tested only the first time.
    const bool one_cell = x0 == x1 && y0 == y1;
    if (!one_cell && ++stamp_now_ == 0) {  // wrapped: clear the marks
      std::fill(stamp_.begin(), stamp_.end(), 0);
      stamp_now_ = 1;
    }
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto c = static_cast<std::size_t>(y * grid_w_ + x);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t i = cell_items_[k];
          if (!one_cell) {
            if (stamp_[i] == stamp_now_) continue;
            stamp_[i] = stamp_now_;
          }
          // The path's box must meet the shape's box grown by the ball's radius for any contact.
          if (!path.meets(boxes_[i])) continue;
          if (static_cast<int>(i) == skip_shape) continue;
          auto h = time_of_impact(p_, u, r, shapes_[i], f.hit ? f.hit->t : t_max);
          if (h && (!f.hit || h->t < f.hit->t)) {
            f.hit = h;
            f.body = shapes_[i].body;
            f.shape = static_cast<int>(i);
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < drop_shapes_.size(); ++i) {
    if (!drop_up_[i] || !path.meets(drop_boxes_[i])) continue;
    auto h = time_of_impact(p_, u, r, drop_shapes_[i], f.hit ? f.hit->t : t_max);
    if (h && (!f.hit || h->t < f.hit->t)) {
      f.hit = h;
      f.body = drop_shapes_[i].body;
      f.shape = -1;
    }
  }
  for (int s = 0; s < 2; ++s) {
    // The flipper as it stands, grown by the ball's radius (with open flight, also the nearer
    // bound of flipper_beyond; off, every flipper whose box meets the path is searched).
    if (!path.meets(pose_[s].box)) continue;
    if (open_flight_ && flipper_beyond(s, u, t_max)) {
      ++flipper_skips_;
      continue;
    }
    for (const Shape& sh : pose_[s].shapes) {
      auto h = time_of_impact(p_, u, r, sh, f.hit ? f.hit->t : t_max);
      if (h && (!f.hit || h->t < f.hit->t)) {
        f.hit = h;
        f.body = sh.body;
        f.shape = -1;
      }
    }
  }
  return f;
}

// The ball's flight within a step is the exact parabola of constant acceleration, followed
// piece by piece: over the time T left, the ball moves on the chord p + w t with w = v + a T/2
// (which ends exactly where the parabola does), its velocity being v + a t. Each contact is
// searched along the chord, so nothing is ever crossed; a contact mid-chord puts the ball on
// the chord, a little below the parabola, so a bounce never adds energy. A contact the ball
// would come back to within the step (resting, or a bounce too weak to beat gravity over the
// rest of the step) holds for the rest of the step: no speed into it, and the pull of gravity
// into it cancelled. A resting contact with the inside of an arc is followed along the arc
// (slide_along). Free flight conserves v^2/2 - a.p exactly.
void World::advance(double duration, bool gravity) {
  double remaining = duration;
  const Vec2 g = vec2(0.0, gravity ? -spec_.gravity : 0.0);
  Vec2 acc = g;
  // The holding contacts' normals (at most two: in the plane a third adds nothing). `acc` is
  // gravity projected onto what they allow: all of it, its part along one of them, or none
  // (a ball wedged in a corner).
  Vec2 hold[2];
  int holds = 0;
  int slide = -1;  // the arc whose inside the ball slides along
  int slides = 0;
  for (int iter = 0; remaining > 0;) {
    Found f;
    if (slide >= 0 && slides < kMaxSlides) {
      ++slides;
      const Slide r = slide_along(slide, remaining, g.y(), f);
      if (r == Slide::kMoved) continue;
      slide = -1;
      if (r != Slide::kHit) continue;
    } else {
      slide = -1;
      if (iter++ >= kMaxIterations) {
        ++capped_steps_;
        return;
      }
      const Vec2 w = v_ + acc * (0.5 * remaining);
      // In open flight (most steps) nothing can be met: no search, the same move as below.
      int reach;
      const bool clear = path_clear(w, remaining, reach);
      if (clear)
        ++open_moves_;
      else
        f = find_hit(w, remaining, -1, reach);
      if (clear || !f.hit) {
        p_ += w * remaining;
        v_ += acc * remaining;
        note();
        return;
      }
      p_ += w * f.hit->t;
      v_ += acc * f.hit->t;
      remaining -= f.hit->t;
      note();
    }
    const Hit& hit = *f.hit;
    const bool bounced = resolve(hit, f.body, Vec2(0, 0));
    const Vec2& n = hit.normal;
    if (bounced && (v_ + acc * (0.5 * remaining)).dot(n) >= 0) {
      // It bounced away, perhaps off what held it: gravity acts in full again (were it still
      // held, the next search finds that contact again at once).
      holds = 0;
    } else if (hit.concave && f.shape >= 0 && (v_ - n * v_.dot(n)).squaredNorm() > 1e-12) {
      // Resting on the inside of an arc: it slides along it (slide_along handles gravity);
      // what holds it afterwards is found anew.
      v_ -= n * v_.dot(n);
      slide = f.shape;
      holds = 0;
    } else {
      // Held: no speed into the contact, nor away from it (a ball that would be back within
      // the step keeps none of a small separation, so holding never adds energy).
      v_ -= n * v_.dot(n);
      if (holds > 0 && std::abs(n.dot(hold[holds - 1])) > 1 - 1e-9) {
        hold[holds - 1] = n;  // the same surface again
      } else {
        const Vec2 prev = holds > 0 ? hold[holds - 1] : Vec2(0, 0);
        const double along_prev = v_.dot(prev);
        if (holds > 0 && along_prev > 1e-12) {
          hold[0] = n;  // it leaves the previous contact: only this one holds
          holds = 1;
        } else {
          if (holds > 0) v_ = Vec2(0, 0);  // pressed into both: a wedge stops it
          hold[0] = prev;
          hold[1] = n;
          if (holds == 0) hold[0] = n;
          holds = holds == 0 ? 1 : 2;
        }
      }
    }
    if (holds == 0) {
      acc = g;
    } else {
      const double a0 = g.dot(hold[0]);
      if (holds == 1) {
        acc = a0 < 0 ? Vec2(g - hold[0] * a0) : g;
      } else {
        const double a1 = g.dot(hold[1]);
        const Vec2 p0 = g - hold[0] * a0, p1 = g - hold[1] * a1;
        if (a0 >= 0 && a1 >= 0)
          acc = g;
        else if (a0 < 0 && p0.dot(hold[1]) >= 0)
          acc = p0;
        else if (a1 < 0 && p1.dot(hold[0]) >= 0)
          acc = p1;
        else
          acc = Vec2(0, 0);
      }
    }
  }
}

// A ball resting against the inside of an arc and moving along it follows the arc on inscribed
// chords (each within kSlideSagitta of the circle its centre runs on), so however fast it goes
// it never leaves through the wall. The wall holds it while it pushes (v^2/rho at least
// gravity's pull away from it); its speed comes from energy, so sliding never adds any. The
// chord is checked against every other shape. Returns kNone when the ball is not sliding
// (separated, stopped, or past the arc's end), kHit with `found` filled when it met something.
World::Slide World::slide_along(int k, double& remaining, double gravity_y, Found& found) {
  const Vec2 gravity = vec2(0.0, gravity_y);
  const Shape& a = shapes_[static_cast<std::size_t>(k)];
  const Vec2 d = p_ - a.a;
  const double rho = d.norm();
  if (rho <= 1e-9) return Slide::kNone;
  const Vec2 radial = d / rho;
  const double s = v_.dot(perp(radial));
  const double speed = std::abs(s);
  if (speed < 1e-9 || v_.dot(radial) < -kApproachEpsilon) return Slide::kNone;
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
      p_ += v_ * t;
      remaining -= t;
      note();
    }
    return Slide::kNone;
  }
  const Vec2 target = a.a + (ang == step_angle ? ahead : rotate(d, dir * ang));
  const double t_c = rho * ang / speed;
  const Vec2 u = (target - p_) / t_c;
  // Climbing, it may run out of speed on the way: it stops where its energy runs out.
  const double climb = gravity.dot(u);
  const double t_stop = climb < 0 ? s * s / (-2 * climb) : t_c;
  const bool stops = t_stop < t_c;
  found = find_hit(u, stops ? t_stop : t_c, k);
  const double t = found.hit ? found.hit->t : (stops ? t_stop : t_c);
  const Vec2 from = p_;
  p_ = (found.hit || stops) ? Vec2(p_ + u * t) : target;
  remaining = (!found.hit && !stops && ang == rest_angle) ? 0.0 : remaining - t;
  const Vec2 radial2 = (p_ - a.a).normalized();
  const double s2 = std::max(0.0, s * s + 2 * gravity.dot(p_ - from));
  v_ = (stops && !found.hit) ? Vec2(0, 0) : Vec2(perp(radial2) * (dir * std::sqrt(s2)));
  note();
  if (found.hit) return Slide::kHit;
  return stops ? Slide::kNone : Slide::kMoved;
}

void World::step() {
  if (!ball_in_play()) return;
  // A flipper stopped short by a pinned ball goes on once the ball has moved clear of it (one
  // flag read a step: the hot path).
  if (any_short_) {
    for (int s = 0; s < 2; ++s) {
      if (flipper_short(s) && ball_clear_of_flipper(s)) resume_flipper(s);
    }
    if (!ball_in_play()) return;
  }
  const double dt = spec_.time_step;
  advance(dt, true);
  ball_time_ += dt;
  ++steps_;

  if (ended_off_table()) {
    // drained or escaped
  } else if (ball_time_ >= time_limit_) {
    end_ball(BallEnd::kTimeout);
  } else {
    if ((p_ - stuck_anchor_).squaredNorm() > spec_.stuck_distance * spec_.stuck_distance ||
        up_[0] || up_[1]) {
      stuck_anchor_ = p_;
      stuck_since_ = ball_time_;
    } else if (ball_time_ - stuck_since_ >= spec_.stuck_time) {
      end_ball(BallEnd::kStuck);
    }
  }
}

bool World::ended_off_table() {
  const double r = spec_.ball_radius;
  // Below the drain line first: a fast ball may cross it and end the step beyond a side wall's
  // end, and that ball drained. Then off the table, or not a number (every comparison with NaN
  // is false; -inf is below the drain).
  if (p_.y() < spec_.drain_y) {
    end_ball(BallEnd::kDrained);
  } else if (!(p_.x() >= -r && p_.x() <= spec_.width + r && p_.y() <= spec_.height + r)) {
    end_ball(BallEnd::kEscaped);
  } else {
    return false;
  }
  return true;
}

void World::set_angle(int side, double angle) {
  angle_[side] = angle;
  build_flipper(side);
  note();
}

void World::strike(int side, double omega) {
  const FlipperSpec& f = spec_.flippers[side];
  Vec2 n;
  flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, pose_[side].axis, &n);
  const Vec2 cp = p_ - n * spec_.ball_radius;
  resolve(Hit{0, n, 0}, flipper_body_[side], perp(cp - f.pivot) * omega);
}

void World::carry(int side, double at, double next) {
  const FlipperSpec& f = spec_.flippers[side];
  const double t = std::abs(next - at) / f.omega;
  if (!(t > 0)) return;
  const Vec2 axis = flipper_axis(side, next);
  const double r = spec_.ball_radius;
  // The gap is kCarryGap over a whole slice, its share of it over a shorter one (the last slice
  // before `to` may be as short as rounding makes it: a fixed gap over it asked 1e8 m/s).
  const double gap = kCarryGap * std::min(1.0, std::abs(next - at) / kSweepSlice);
  // No point of the flipper moves faster than this: what the push may give the ball at most.
  const double fastest = f.omega * (f.length + std::max(f.base_radius, f.tip_radius) + r);
  const Vec2 v0 = v_;
  // Where the ball would be when the flipper stands at `next`, if nothing stops it: not inside
  // the flipper there. The normal changes a little with the push; a few rounds settle it.
  for (int round = 0; round < 3; ++round) {
    const Vec2 q = p_ + v_ * t;
    Vec2 n;
    const double d =
        flipper_distance(q, f.pivot, f.length, f.base_radius, f.tip_radius, axis, &n) - r;
    if (d >= gap) break;
    v_ += n * ((gap - d) / t);
  }
  const Vec2 dv = v_ - v0;
  const double push = dv.norm();
  if (push > fastest) v_ = v0 + dv * (fastest / push);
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
  const FlipperSpec& f = spec_.flippers[side];
  const double r = spec_.ball_radius;
  const double reach = f.length + std::max(f.base_radius, f.tip_radius) + r;
  const double sgn = to > from ? 1.0 : -1.0;
  const double omega = sgn * f.omega;
  const int max_strikes = std::max(
      kMinStrikes, kMaxStrikesPerSlice * static_cast<int>(std::abs(to - from) / kSweepSlice));
  auto slice_end = [&](double a) {
    return sgn > 0 ? std::min(a + kSweepSlice, to) : std::max(a - kSweepSlice, to);
  };
  double angle = from;
  int strikes = 0, stalls = 0;
  bool first = true;
  while (sgn * (to - angle) > 0) {
    // Within a nanoradian of the end (a touch found there by rounding): at the end. The ball is
    // then inside the flipper by rounding at most, which the push-out takes care of.
    if (!first && sgn * (to - angle) <= 1e-9) {
      set_angle(side, to);
      return to;
    }
    if ((p_ - f.pivot).norm() > reach + kContactSlop) {
      set_angle(side, to);
      if (!first) advance(std::abs(to - angle) / f.omega, false);
      return to;
    }
    const double next = first ? to : slice_end(angle);
    if (!first) advance(std::abs(next - angle) / f.omega, false);
    // pose_[side].axis is the axis at `angle` (set_angle keeps the two together).
    const auto touch = flipper_first_touch(p_, r, f.pivot, f.length, f.base_radius, f.tip_radius,
                                           angle, next, pose_[side].axis, flipper_axis(side, next));
    if (!touch) {
      if (first) return to;  // the sweep misses the ball
      angle = next;
      set_angle(side, angle);
      stalls = 0;
      continue;
    }
    // No headway: less than kStallTurn on, or (a slice cut short by the sweep's end) less
    // than a hundredth of the slice.
    const double stall_turn = std::min(kStallTurn, 0.01 * std::abs(next - angle));
    stalls = (!first && sgn * (*touch - angle) <= stall_turn) ? stalls + 1 : 0;
    first = false;
    angle = *touch;
    set_angle(side, angle);
    // Pinned: the flipper stops against the ball.
    if (stalls > kMaxStalls || ++strikes > max_strikes) return angle;
    strike(side, omega);
    if (sgn * (to - angle) > 0) carry(side, angle, slice_end(angle));
  }
  return to;
}

void World::push_out_of_everything() {
  // The flipper at its new pose must not contain the ball; nor may anything else.
  const double r = spec_.ball_radius;
  double pushed = 0;
  for (int round = 0; round < 4; ++round) {
    bool moved = false;
    for (int s = 0; s < 2; ++s) {
      const FlipperSpec& f = spec_.flippers[s];
      Vec2 n;
      const double d =
          flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, pose_[s].axis, &n) -
          r;
      if (d < 0) {
        p_ += n * (-d + 1e-9);
        const double vn = v_.dot(n);
        if (vn < 0) v_ -= n * vn;
        moved = true;
        pushed += -d;
      }
    }
    for (std::size_t i = 0; i < drop_shapes_.size(); ++i) {
      if (!drop_up_[i]) continue;
      const Shape& sh = drop_shapes_[i];
      const double d = signed_distance(p_, sh) - r;
      if (d < 0) {
        const Vec2 n = surface_normal(p_, sh);
        p_ += n * (-d + 1e-9);
        const double vn = v_.dot(n);
        if (vn < 0) v_ -= n * vn;
        moved = true;
        pushed += -d;
      }
    }
    // A ball whose clearance cell has a positive bound overlaps no static shape (a path of
    // length 0 is then clear of them all): nothing to test.
    const bool statics_clear = static_reach(Vec2(0, 0), 0.0) == kNone;
    for (std::size_t i = 0; !statics_clear && i < shapes_.size(); ++i) {
      const Shape& sh = shapes_[i];
      if (sh.one_way) continue;  // a ball passing a gate from behind overlaps it: no push
      // Only a shape whose box, grown by the ball's radius, holds the centre can overlap it.
      const Box& b = boxes_[i];
      if (p_.x() > b.x1 || p_.x() < b.x0 || p_.y() > b.y1 || p_.y() < b.y0) continue;
      const double d = signed_distance(p_, sh) - r;
      if (d < 0) {
        const Vec2 n = surface_normal(p_, sh);
        p_ += n * (-d + 1e-9);
        const double vn = v_.dot(n);
        if (vn < 0) v_ -= n * vn;
        moved = true;
        pushed += -d;
      }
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
  if (up_[side] == up) return;
  const FlipperSpec& f = spec_.flippers[side];
  const double from = angle_[side];
  const double to = up ? f.up_angle : f.rest_angle;
  up_[side] = up;
  if (!ball_in_play()) {
    if (to != angle_[side]) set_angle(side, to);
    any_short_ = flipper_short(0) || flipper_short(1);
    return;
  }
  turn_flipper(side, from, to);
  // The other flipper, held but stopped short by a ball pinned against this one, goes on up
  // once this move has freed it (as its solenoid would).
  const int o = 1 - side;
  if (ball_in_play() && flipper_short(o)) resume_flipper(o);
}

void World::turn_flipper(int side, double from, double to) {
  // The sweep is a source of energy: what it gave is what it changed (its strikes, and the
  // struck ball's flight while the flipper finishes, in which no time passes and gravity does
  // not act). A push out of a solid afterwards is not.
  const double e0 = energy(), supplied = energy_supplied_;
  const double end = sweep_flipper(side, from, to);
  if (end != angle_[side]) set_angle(side, end);
  energy_supplied_ = supplied + (energy() - e0);
  any_short_ = flipper_short(0) || flipper_short(1);
  // The struck ball's flight may have taken it out through the drain (or off the table).
  if (!ended_off_table()) push_out_of_everything();
}

bool World::ball_clear_of_flipper(int side) const {
  const FlipperSpec& f = spec_.flippers[side];
  return flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, pose_[side].axis,
                          nullptr) -
             spec_.ball_radius >
         1e-6;
}

bool World::flipper_short(int side) const {
  const FlipperSpec& f = spec_.flippers[side];
  return !same_bits(angle_[side], up_[side] ? f.up_angle : f.rest_angle);
}

void World::resume_flipper(int side) {
  const FlipperSpec& f = spec_.flippers[side];
  turn_flipper(side, angle_[side], up_[side] ? f.up_angle : f.rest_angle);
}

void World::save(State& out) const {
  out.rng = rng_.state();
  out.has_ball = has_ball_;
  out.end = end_;
  out.p = p_;
  out.v = v_;
  out.ball_time = ball_time_;
  out.stuck_anchor = stuck_anchor_;
  out.stuck_since = stuck_since_;
  out.up = up_;
  out.angle = angle_;
  out.time_limit = time_limit_;
  out.drop_up = drop_up_;
  out.sensor_inside.resize(sensors_.size());
  for (std::size_t k = 0; k < sensors_.size(); ++k) out.sensor_inside[k] = sensors_[k].inside;
  out.last_noted = last_noted_;
  out.contacts = contacts_;
  out.rollovers_hit = rollovers_hit_;
  out.steps = steps_;
  out.capped_steps = capped_steps_;
  out.energy_inputs = energy_inputs_;
  out.energy_supplied = energy_supplied_;
}

void World::restore(const State& s) {
  if (s.drop_up.size() != drop_up_.size() || s.sensor_inside.size() != sensors_.size()) {
    throw UserError("a snapshot of another table cannot be restored here");
  }
  rng_.set_state(s.rng);
  has_ball_ = s.has_ball;
  end_ = s.end;
  p_ = s.p;
  v_ = s.v;
  ball_time_ = s.ball_time;
  stuck_anchor_ = s.stuck_anchor;
  stuck_since_ = s.stuck_since;
  up_ = s.up;
  time_limit_ = s.time_limit;
  drop_up_ = s.drop_up;
  for (std::size_t k = 0; k < sensors_.size(); ++k) sensors_[k].inside = s.sensor_inside[k] != 0;
  last_noted_ = s.last_noted;
  contacts_ = s.contacts;
  rollovers_hit_ = s.rollovers_hit;
  steps_ = s.steps;
  capped_steps_ = s.capped_steps;
  energy_inputs_ = s.energy_inputs;
  energy_supplied_ = s.energy_supplied;
  for (int side = 0; side < 2; ++side) {
    angle_[side] = s.angle[side];
    build_flipper(side);
  }
  any_short_ = flipper_short(0) || flipper_short(1);
}

std::uint64_t World::state_hash() const {
  Hasher h;
  h.add(p_.x()), h.add(p_.y()), h.add(v_.x()), h.add(v_.y()), h.add(ball_time_);
  h.add(angle_[0]), h.add(angle_[1]);
  h.add(static_cast<std::uint64_t>(up_[0] | (up_[1] << 1) | (has_ball_ << 2)));
  h.add(static_cast<std::uint64_t>(end_));
  for (auto w : rng_.state()) h.add(w);
  if (!drop_up_.empty()) {
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < drop_up_.size(); ++i) bits = bits * 2 + drop_up_[i];
    h.add(bits);
  }
  return h.value();
}

}  // namespace pinball
