#include "pinball/physics/world.hpp"

#include <algorithm>
#include <cmath>

#include "pinball/core/check.hpp"
#include "pinball/core/hash.hpp"

namespace pinball {

namespace {
// Collision-loop cap per step. A ball wedged in a corner resolves in a few iterations; past
// the cap it simply waits for the rest of the step (never advancing unchecked).
constexpr int kMaxIterations = 12;
// Angular resolution of the flipper sweep search before bisection (radians).
const double kSweepSample = deg_to_rad(1.0);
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

World::World(const TableSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {
  PINBALL_CHECK_EQ(spec_.flippers.size(), 2u);
  build_static();
  for (int s = 0; s < 2; ++s) {
    Body b;
    b.kind = Body::Kind::kFlipper;
    b.index = s;
    b.restitution = spec_.flippers[s].restitution;
    flipper_body_[s] = static_cast<int>(bodies_.size());
    bodies_.push_back(b);
    angle_[s] = spec_.flippers[s].rest_angle;
    build_flipper(s);
  }
}

void World::build_static() {
  auto group_of = [&](const std::string& g) {
    for (std::size_t i = 0; i < spec_.bonuses.size(); ++i) {
      if (spec_.bonuses[i].group == g) return static_cast<int>(i);
    }
    return -1;
  };
  for (std::size_t i = 0; i < spec_.walls.size(); ++i) {
    const auto& w = spec_.walls[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kWall, static_cast<int>(i), w.restitution, 0, 0, -1});
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      Shape s;
      s.kind = ShapeKind::kSegment;
      s.a = w.points[k];
      s.b = w.points[k + 1];
      s.half_thickness = w.thickness / 2;
      s.one_way = w.one_way;
      s.body = body;
      shapes_.push_back(s);
    }
  }
  for (std::size_t i = 0; i < spec_.arcs.size(); ++i) {
    const auto& a = spec_.arcs[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kArc, static_cast<int>(i), a.restitution, 0, 0, -1});
    shapes_.push_back(
        make_arc(a.centre, a.radius, a.thickness / 2, a.start, a.end - a.start, body));
  }
  for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
    const auto& o = spec_.obstacles[i];
    const int body = static_cast<int>(bodies_.size());
    bodies_.push_back(Body{Body::Kind::kObstacle, static_cast<int>(i), o.restitution, o.kick,
                           o.points, o.group.empty() ? -1 : group_of(o.group)});
    Shape s;
    s.kind = ShapeKind::kCircle;
    s.a = o.centre;
    s.radius = o.radius;
    s.body = body;
    shapes_.push_back(s);
  }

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
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) cells[static_cast<std::size_t>(y * grid_w_ + x)].push_back(i);
    }
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<std::uint32_t>(cells[c].size());
    cell_items_.insert(cell_items_.end(), cells[c].begin(), cells[c].end());
  }
  stamp_.assign(shapes_.size(), 0);
}

void World::build_flipper(int side) {
  // An uneven capsule as four primitives: base circle, tip circle, and the two outer tangent
  // segments. The union of their boundaries is the flipper's outline.
  const FlipperSpec& f = spec_.flippers[side];
  const Vec2 axis(std::cos(angle_[side]), std::sin(angle_[side]));
  const Vec2 tip = f.pivot + axis * f.length;
  const double sin_a = (f.base_radius - f.tip_radius) / f.length;
  const double cos_a = std::sqrt(std::max(0.0, 1 - sin_a * sin_a));
  auto& sh = flipper_shapes_[side];
  const int body = flipper_body_[side];
  sh[0] = Shape{ShapeKind::kCircle, f.pivot, {0, 0}, f.base_radius, 0, 0, 0, false, body};
  sh[1] = Shape{ShapeKind::kCircle, tip, {0, 0}, f.tip_radius, 0, 0, 0, false, body};
  for (int k = 0; k < 2; ++k) {
    const double sgn = k == 0 ? 1.0 : -1.0;
    const Vec2 n = axis * sin_a + perp(axis) * (sgn * cos_a);
    sh[2 + k] = Shape{ShapeKind::kSegment,
                      f.pivot + n * f.base_radius,
                      tip + n * f.tip_radius,
                      0,
                      0,
                      0,
                      0,
                      false,
                      body};
  }
}

void World::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  contacts_.clear();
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
}

void World::place_ball(const Vec2& position, const Vec2& velocity) {
  has_ball_ = true;
  end_ = BallEnd::kInPlay;
  p_ = position;
  v_ = velocity;
  ball_time_ = 0;
  stuck_anchor_ = p_;
  stuck_since_ = 0;
}

void World::launch() {
  const auto& l = spec_.launcher;
  const double factor = 1 + rng_.uniform(-l.random, l.random);
  place_ball(l.position, Vec2(std::cos(l.direction), std::sin(l.direction)) * (l.speed * factor));
}

void World::end_ball(BallEnd why) {
  end_ = why;
}

void World::resolve(const Hit& hit, int body, const Vec2& surface_velocity) {
  const Body& b = bodies_[body];
  const Vec2& n = hit.normal;
  if (hit.depth > 0) p_ += n * hit.depth;
  Vec2 rel = v_ - surface_velocity;
  const double vn = rel.dot(n);
  if (vn >= 0) return;
  if (-vn < spec_.rest_speed) {
    rel -= n * vn;  // resting contact: slide, no bounce, no jitter
  } else {
    Vec2 out = rel - n * ((1 + b.restitution) * vn);
    if (b.kick > 0) out += n * b.kick;
    if (spec_.jitter > 0) {
      // The paper's uncertainty cone: turn the outgoing direction by a small random angle,
      // keeping its speed; never turn it back into the surface.
      const Vec2 turned = rotate(out, rng_.uniform(-spec_.jitter, spec_.jitter));
      if (turned.dot(n) > 0) out = turned;
    }
    rel = out;
    contacts_.push_back(Contact{body, -vn, p_ - n * spec_.ball_radius});
  }
  v_ = rel + surface_velocity;
}

void World::advance(double duration, int skip_flipper) {
  const double r = spec_.ball_radius;
  double remaining = duration;
  for (int iter = 0; remaining > 0; ++iter) {
    if (iter >= kMaxIterations) {
      ++capped_steps_;
      return;
    }
    const Vec2 end = p_ + v_ * remaining;
    const Vec2 lo = p_.cwiseMin(end) - grid_origin_;
    const Vec2 hi = p_.cwiseMax(end) - grid_origin_;
    const int x0 = std::clamp(static_cast<int>(std::floor(lo.x() / cell_)), 0, grid_w_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor(hi.x() / cell_)), 0, grid_w_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(lo.y() / cell_)), 0, grid_h_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor(hi.y() / cell_)), 0, grid_h_ - 1);
    if (++stamp_now_ == 0) {  // wrapped: clear the marks
      std::fill(stamp_.begin(), stamp_.end(), 0);
      stamp_now_ = 1;
    }
    std::optional<Hit> best;
    int best_body = -1;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto c = static_cast<std::size_t>(y * grid_w_ + x);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t i = cell_items_[k];
          if (stamp_[i] == stamp_now_) continue;
          stamp_[i] = stamp_now_;
          auto h = time_of_impact(p_, v_, r, shapes_[i], best ? best->t : remaining);
          if (h && (!best || h->t < best->t)) {
            best = h;
            best_body = shapes_[i].body;
          }
        }
      }
    }
    const double reach = r + v_.norm() * remaining;
    for (int s = 0; s < 2; ++s) {
      if (s == skip_flipper) continue;
      const FlipperSpec& f = spec_.flippers[s];
      if ((p_ - f.pivot).norm() > f.length + f.base_radius + f.tip_radius + reach) continue;
      for (const Shape& sh : flipper_shapes_[s]) {
        auto h = time_of_impact(p_, v_, r, sh, best ? best->t : remaining);
        if (h && (!best || h->t < best->t)) {
          best = h;
          best_body = sh.body;
        }
      }
    }
    if (!best) {
      p_ = end;
      return;
    }
    p_ += v_ * best->t;
    remaining -= best->t;
    resolve(*best, best_body, Vec2(0, 0));
  }
}

void World::step() {
  if (!ball_in_play()) return;
  const double dt = spec_.time_step;
  v_.y() -= spec_.gravity * dt;  // semi-implicit Euler: velocity first, then the swept move
  advance(dt, -1);
  ball_time_ += dt;
  ++steps_;

  const double r = spec_.ball_radius;
  if (!std::isfinite(p_.x()) || !std::isfinite(p_.y()) || p_.x() < -r || p_.x() > spec_.width + r ||
      p_.y() > spec_.height + r) {
    end_ball(BallEnd::kEscaped);
  } else if (p_.y() < spec_.drain_y) {
    end_ball(BallEnd::kDrained);
  } else if (ball_time_ >= spec_.max_ball_time) {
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

void World::sweep_flipper(int side, double from, double to) {
  const FlipperSpec& f = spec_.flippers[side];
  const double r = spec_.ball_radius;
  if ((p_ - f.pivot).norm() > f.length + std::max(f.base_radius, f.tip_radius) + r) return;
  auto gap = [&](double th) {
    return flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, th, nullptr) - r;
  };
  double contact = from;
  if (gap(from) > kContactSlop) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / kSweepSample)));
    double prev = from;
    bool found = false;
    for (int k = 1; k <= n && !found; ++k) {
      const double th = from + (to - from) * k / n;
      if (gap(th) <= 0) {
        double lo = prev, hi = th;         // gap(lo) > 0 >= gap(hi)
        for (int it = 0; it < 32; ++it) {  // 1 degree / 2^32: far below a nanometre
          const double mid = 0.5 * (lo + hi);
          (gap(mid) > 0 ? lo : hi) = mid;
        }
        contact = hi;
        found = true;
      }
      prev = th;
    }
    if (!found) return;
  }
  Vec2 n;
  flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, contact, &n);
  const double w = to > from ? f.omega : -f.omega;
  const Vec2 cp = p_ - n * r;
  const Vec2 surface_velocity = perp(cp - f.pivot) * w;
  resolve(Hit{0, n, 0}, flipper_body_[side], surface_velocity);
  // While the real flipper finishes its sweep the struck ball flies ahead of it.
  const double tau = std::abs(to - contact) / f.omega;
  if (tau > 0) advance(tau, side);
}

void World::push_out_of_everything() {
  // The flipper at its new pose must not contain the ball; nor may anything else.
  const double r = spec_.ball_radius;
  for (int round = 0; round < 4; ++round) {
    bool moved = false;
    for (int s = 0; s < 2; ++s) {
      const FlipperSpec& f = spec_.flippers[s];
      Vec2 n;
      const double d =
          flipper_distance(p_, f.pivot, f.length, f.base_radius, f.tip_radius, angle_[s], &n) - r;
      if (d < 0) {
        p_ += n * (-d + 1e-9);
        const double vn = v_.dot(n);
        if (vn < 0) v_ -= n * vn;
        moved = true;
      }
    }
    for (const Shape& sh : shapes_) {
      const double d = signed_distance(p_, sh) - r;
      if (d < 0 && !(sh.one_way && (p_ - sh.a).dot(perp(sh.b - sh.a)) < 0)) {
        const Vec2 n = surface_normal(p_, sh);
        p_ += n * (-d + 1e-9);
        const double vn = v_.dot(n);
        if (vn < 0) v_ -= n * vn;
        moved = true;
      }
    }
    if (!moved) return;
  }
}

void World::set_flipper(int side, bool up) {
  if (up_[side] == up) return;
  const FlipperSpec& f = spec_.flippers[side];
  const double from = angle_[side];
  const double to = up ? f.up_angle : f.rest_angle;
  up_[side] = up;
  if (ball_in_play()) sweep_flipper(side, from, to);
  angle_[side] = to;
  build_flipper(side);
  if (ball_in_play()) push_out_of_everything();
}

std::uint64_t World::state_hash() const {
  Hasher h;
  h.add(p_.x()), h.add(p_.y()), h.add(v_.x()), h.add(v_.y()), h.add(ball_time_);
  h.add(angle_[0]), h.add(angle_[1]);
  h.add(static_cast<std::uint64_t>(up_[0] | (up_[1] << 1) | (has_ball_ << 2)));
  h.add(static_cast<std::uint64_t>(end_));
  for (auto w : rng_.state()) h.add(w);
  return h.value();
}

}  // namespace pinball
