// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/invariants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pinball {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// The point of the segment [a, b] nearest to c.
Vec2 nearest_on(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0) return a;
  return a + d * std::clamp((c - a).dot(d) / len2, 0.0, 1.0);
}

// Distance between the segments [p, q] and [a, b].
double segment_segment(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
  const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return 0;
  }
  return std::min({(nearest_on(a, b, p) - p).norm(), (nearest_on(a, b, q) - q).norm(),
                   (nearest_on(p, q, a) - a).norm(), (nearest_on(p, q, b) - b).norm()});
}

// Distance from point x to an arc's centre line.
double arc_distance(const Vec2& x, const Shape& s) {
  const Vec2 d = x - s.a;
  if (d.norm() > 1e-12 && angle_in_arc(d, s.start, s.span)) return std::abs(d.norm() - s.radius);
  return std::min((x - s.e0).norm(), (x - s.e1).norm());
}

// Smallest distance from the segment [p, q] to an arc's centre line: the distance is smooth
// between the chord's ends, its meetings with the circle and with the two rays through the
// arc's ends, so its minimum is at one of those or at a stationary point (nearest the centre,
// nearest an end point).
double segment_arc(const Vec2& p, const Vec2& q, const Shape& s) {
  Vec2 pts[9] = {p, q, nearest_on(p, q, s.a), nearest_on(p, q, s.e0), nearest_on(p, q, s.e1)};
  int np = 5;
  const Vec2 d = q - p, f = p - s.a;
  const double a = d.squaredNorm();
  if (a > 0) {
    const double b = f.dot(d), c = f.squaredNorm() - s.radius * s.radius;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      for (double sg : {-1.0, 1.0}) {
        const double t = (-b + sg * std::sqrt(disc)) / a;
        if (t >= 0 && t <= 1) pts[np++] = p + d * t;
      }
    }
    for (const Vec2& e : {s.e0, s.e1}) {  // the ray from the centre through an end point
      const Vec2 ray = e - s.a;
      const double den = cross(d, ray);
      if (std::abs(den) < 1e-18) continue;
      const double t = cross(s.a - p, ray) / den;
      if (t >= 0 && t <= 1) pts[np++] = p + d * t;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < np; ++i) best = std::min(best, arc_distance(pts[i], s));
  return best;
}

// Signed distance from x (in the flipper's frame: pivot at 0, axis along +x) to the uneven
// capsule of radii r1 at 0 and r2 at (length, 0): the distance to the convex hull of the two
// discs, written out on its own (not the simulation's flipper_distance).
double capsule_distance(const Vec2& x, double length, double r1, double r2) {
  const double y = std::abs(x.y());
  const double s = (r1 - r2) / length, c = std::sqrt(std::max(0.0, 1 - s * s));
  // The tangent touches the base circle at angle acos(s) from the axis; which part of the
  // outline is nearest follows from where x projects along the tangent.
  const double along = c * x.x() - s * y;
  if (along < 0) return std::hypot(x.x(), y) - r1;
  if (along > c * length) return std::hypot(x.x() - length, y) - r2;
  return s * x.x() + c * y - r1;
}

// Smallest signed distance from the segment [p, q] to a flipper's outline at `angle`. The
// flipper is convex, so the distance is convex along the segment: golden-section search.
double segment_flipper(const Vec2& p, const Vec2& q, const FlipperSpec& f, double angle) {
  const Vec2 axis(std::cos(angle), std::sin(angle));
  auto local = [&](const Vec2& x) {
    const Vec2 d = x - f.pivot;
    return Vec2(d.dot(axis), cross(axis, d));
  };
  const Vec2 lp = local(p), lq = local(q);
  auto dist = [&](double t) {
    return capsule_distance(lp + (lq - lp) * t, f.length, f.base_radius, f.tip_radius);
  };
  double lo = 0, hi = 1;
  const double k = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - k * (hi - lo), x2 = lo + k * (hi - lo);
  double f1 = dist(x1), f2 = dist(x2);
  for (int i = 0; i < 60 && hi - lo > 1e-10; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - k * (hi - lo), f1 = dist(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + k * (hi - lo), f2 = dist(x2);
    }
  }
  return std::min({dist(0), dist(1), f1, f2});
}

const char* side_name(int s) {
  return s == kLeft ? "left" : "right";
}

std::string describe(const World& w, const Shape& sh) {
  const Body& b = w.bodies()[static_cast<std::size_t>(sh.body)];
  switch (b.kind) {
    case Body::Kind::kWall:
      return "wall[" + std::to_string(b.index) + "]";
    case Body::Kind::kArc:
      return "arc[" + std::to_string(b.index) + "]";
    case Body::Kind::kObstacle:
      return "obstacle '" + w.table().obstacles[static_cast<std::size_t>(b.index)].name + "'";
    case Body::Kind::kFlipper:
      return "a flipper";
    case Body::Kind::kDropTarget:
      return "drop target '" + w.table().drop_targets[static_cast<std::size_t>(b.index)].name + "'";
  }
  return "a shape";
}

// "the ball's path from (x, y) to (x, y)": the piece of path a message is about.
std::string path_text(const PathPoint& a, const PathPoint& b) {
  return "the ball's path from " +
         fmt("(%.6f, %.6f) to (%.6f, %.6f)", a.p.x(), a.p.y(), b.p.x(), b.p.y());
}

}  // namespace

InvariantChecker::InvariantChecker(World& world) : world_(world) {
  for (const Shape& sh : world_.static_shapes()) {
    Vec2 lo, hi;
    shape_bounds(sh, world_.table().ball_radius, lo, hi);
    bounds_lo_.push_back(lo);
    bounds_hi_.push_back(hi);
  }
  world_.set_path_log(&log_);
  restart();
}

InvariantChecker::~InvariantChecker() {
  world_.set_path_log(nullptr);
}

void InvariantChecker::restart() {
  log_.clear();
  lasts_.clear();
  have_.clear();
  angles_ = {world_.flipper_angle(0), world_.flipper_angle(1)};
  for (int i = 0; i < world_.ball_count(); ++i) {
    lasts_.push_back(PathPoint{world_.ball_position(i), angles_, false, i});
    have_.push_back(true);
  }
  energy_ = energy();
  supplied_ = world_.energy_supplied();
  for (int s = 0; s < 2; ++s) up_[s] = world_.flipper_up(s);
}

double InvariantChecker::energy() const {
  double e = 0;
  for (int i = 0; i < world_.ball_count(); ++i) {
    const Vec2& v = world_.ball_velocity(i);
    e += 0.5 * v.squaredNorm() + world_.table().gravity * world_.ball_position(i).y();
  }
  return e;
}

void InvariantChecker::note_point(const PathPoint& pt, std::optional<std::string>& bad) {
  const auto i = static_cast<std::size_t>(pt.ball);
  if (pt.gone) {  // the ball left the table: the ones after it move down
    if (i < lasts_.size()) {
      lasts_.erase(lasts_.begin() + pt.ball);
      have_.erase(have_.begin() + pt.ball);
    }
    return;
  }
  if (i >= lasts_.size()) {
    lasts_.resize(i + 1);
    have_.resize(i + 1, false);
  }
  if (!bad && have_[i] && !pt.start) {
    // The piece from the ball's last point was made with the flippers as they stand now
    // (angles_, the angles of the latest point of any ball), not as they stood at that point:
    // with several balls, a flipper may have turned since while this ball stood, and that turn
    // was checked against it where it stood (piece_through_balls). With one ball the two are
    // the same.
    PathPoint from = lasts_[i];
    from.angle = angles_;
    bad = check_piece(from, pt);
  }
  if (!bad && lasts_.size() > 1) bad = piece_through_balls(pt.ball, have_[i] ? lasts_[i] : pt, pt);
  lasts_[i] = pt;
  have_[i] = true;
  angles_ = pt.angle;
}

std::optional<std::string> InvariantChecker::piece_through_balls(int ball, const PathPoint& a,
                                                                 const PathPoint& b) const {
  const double r = world_.table().ball_radius;
  for (std::size_t j = 0; j < lasts_.size(); ++j) {
    if (static_cast<int>(j) == ball || !have_[j]) continue;
    const Vec2& q = lasts_[j].p;
    // A legal path keeps the centres 2 r apart; one within 1.5 r went into the other ball.
    if (!b.start && (nearest_on(a.p, b.p, q) - q).norm() < 1.5 * r) {
      return path_text(a, b) + " of ball " + std::to_string(ball) + " went through ball " +
             std::to_string(j) + fmt(" at (%.6f, %.6f)", q.x(), q.y());
    }
    if (b.angle != angles_) {
      // A flipper turned (ball `ball` standing at b): not through ball j, standing at q.
      if (auto e = piece_through_flippers(PathPoint{q, angles_}, PathPoint{q, b.angle})) {
        return *e + " (ball " + std::to_string(j) + ")";
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::check() {
  std::optional<std::string> bad;
  for (const PathPoint& pt : log_) note_point(pt, bad);
  log_.clear();
  if (!bad) bad = check_state();
  if (!bad) bad = check_flippers();
  for (int s = 0; s < 2; ++s) up_[s] = world_.flipper_up(s);
  const double e = energy();
  const double supplied = world_.energy_supplied();
  if (!bad && world_.has_ball() && std::isfinite(e)) {
    // What the sources gave, and rounding: a bounce, a rest, a slide or a push out of a solid
    // never adds energy.
    const double given = supplied - supplied_;
    const double tol =
        1e-9 * (1 + std::abs(energy_) + std::abs(given)) + world_.table().gravity * 1e-8;
    if (e - energy_ > given + tol) {
      bad = fmt("energy grew from %.9g to %.9g J/kg, by %.3g more than its sources gave (%.9g)",
                energy_, e, e - energy_ - given, given);
    }
  }
  energy_ = e;
  supplied_ = supplied;
  return bad;
}

double InvariantChecker::clearance_but(int side, int ball) const {
  const World& w = world_;
  const TableSpec& t = w.table();
  const Vec2& p = w.ball_position(ball);
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < w.ball_count(); ++j) {
    if (j != ball) best = std::min(best, (p - w.ball_position(j)).norm() - t.ball_radius);
  }
  for (const Shape& sh : w.static_shapes()) {
    if (!sh.one_way) best = std::min(best, signed_distance(p, sh));
  }
  for (int i = 0; i < w.drop_target_count(); ++i) {
    if (w.drop_target_up(i)) {
      best = std::min(best, signed_distance(p, w.drop_shapes()[static_cast<std::size_t>(i)]));
    }
  }
  const FlipperSpec& o = t.flippers[static_cast<std::size_t>(1 - side)];
  const double a = w.flipper_angle(1 - side);
  const Vec2 axis(std::cos(a), std::sin(a));
  const Vec2 d = p - o.pivot;
  best = std::min(best, capsule_distance(Vec2(d.dot(axis), cross(axis, d)), o.length, o.base_radius,
                                         o.tip_radius));
  return best - t.ball_radius;
}

std::optional<std::string> InvariantChecker::check_flippers() {
  const World& w = world_;
  if (!w.ball_in_play()) return std::nullopt;
  for (int s = 0; s < 2; ++s) {
    if (w.flipper_up(s) == up_[s]) continue;  // not pressed or released since the last check
    const FlipperSpec& f = w.table().flippers[static_cast<std::size_t>(s)];
    const double target = w.flipper_up(s) ? f.up_angle : f.rest_angle;
    const double at = w.flipper_angle(s);
    if (at == target) continue;
    // Stopped short: only a ball it cannot move (held against another solid) may stop it. With
    // several balls, the one nearest the flipper is the one it met.
    int ball = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < w.ball_count(); ++i) {
      const double d = flipper_distance(w.ball_position(i), f.pivot, f.length, f.base_radius,
                                        f.tip_radius, at, nullptr);
      if (d < nearest) nearest = d, ball = i;
    }
    // A ball held in a saucer is held by it: a flipper may stop against it.
    if (w.ball_held(ball)) continue;
    const double gap = clearance_but(s, ball);
    if (gap > kPinTolerance) {
      return std::string("the ") + side_name(s) + " flipper stopped at " +
             fmt("%.3f deg, short of %.3f deg, against a free ball (%.3f mm from any other solid)",
                 rad_to_deg(at), rad_to_deg(target), gap * 1e3);
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::check_state() const {
  const World& w = world_;
  const int n = w.ball_count();
  const double r2 = 2 * w.table().ball_radius - kOverlapTolerance;
  for (int i = 0; i < n; ++i) {
    if (auto e = check_ball(i)) return n > 1 ? "ball " + std::to_string(i) + ": " + *e : *e;
    for (int j = i + 1; j < n && w.ball_in_play(); ++j) {
      const double d = (w.ball_position(i) - w.ball_position(j)).norm();
      if (d < r2) {
        return "balls " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " +
               fmt("%.6f mm", (2 * w.table().ball_radius - d) * 1e3);
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::check_ball(int ball) const {
  const World& w = world_;
  const Vec2& p = w.ball_position(ball);
  const Vec2& v = w.ball_velocity(ball);
  if (!w.has_ball()) return std::nullopt;
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(v.x()) ||
      !std::isfinite(v.y())) {
    return "NaN or infinite ball state";
  }
  if (w.ball_end() == BallEnd::kEscaped) return "the ball escaped the playfield";
  if (!w.ball_in_play()) return std::nullopt;
  const TableSpec& t = w.table();
  const double r = t.ball_radius - kOverlapTolerance;
  if (p.x() < r || p.x() > t.width - r || p.y() > t.height - r) {
    return fmt("the ball at (%.6f, %.6f) is outside the playfield", p.x(), p.y());
  }
  for (int s = 0; s < 2; ++s) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(s)];
    // Beyond the flipper's reach in any pose the ball cannot overlap it.
    const double reach = f.length + std::max(f.base_radius, f.tip_radius) + t.ball_radius;
    if ((p - f.pivot).squaredNorm() > reach * reach) continue;
    const double d = flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius,
                                      w.flipper_angle(s), nullptr);
    if (d < t.ball_radius - kOverlapTolerance) {
      return std::string("the ball is inside the ") + side_name(s) + " flipper by " +
             fmt("%.6f mm", (t.ball_radius - d) * 1e3);
    }
  }
  for (int i = 0; i < w.drop_target_count(); ++i) {
    if (!w.drop_target_up(i)) continue;
    const Shape& sh = w.drop_shapes()[static_cast<std::size_t>(i)];
    const double d = signed_distance(p, sh);
    if (d < t.ball_radius - kOverlapTolerance) {
      return "the ball overlaps " + describe(w, sh) + " by " +
             fmt("%.6f mm", (t.ball_radius - d) * 1e3);
    }
  }
  const auto& shapes = w.static_shapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape& sh = shapes[i];
    if (sh.one_way) continue;  // a gate may be passed from behind
    // Outside the shape's box grown by the ball's radius the ball is clear of it.
    if ((p.array() < bounds_lo_[i].array()).any() || (p.array() > bounds_hi_[i].array()).any()) {
      continue;
    }
    const double d = signed_distance(p, sh);
    if (d < t.ball_radius - kOverlapTolerance) {
      return "the ball overlaps " + describe(w, sh) + " by " +
             fmt("%.6f mm", (t.ball_radius - d) * 1e3);
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::check_piece(const PathPoint& a,
                                                         const PathPoint& b) const {
  // A legal path keeps the centre a ball radius (plus half the thickness) from every centre
  // line; one that came within half of that went into the solid: it crossed, or nearly.
  if ((b.p - a.p).squaredNorm() > 0) {
    if (auto e = piece_through_statics(a, b)) return e;
    if (auto e = piece_through_drops(a, b)) return e;
  }
  return piece_through_flippers(a, b);
}

std::optional<std::string> InvariantChecker::piece_through_statics(const PathPoint& a,
                                                                   const PathPoint& b) const {
  const World& w = world_;
  const double r = w.table().ball_radius;
  const Vec2 lo = a.p.cwiseMin(b.p), hi = a.p.cwiseMax(b.p);
  const auto& shapes = w.static_shapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape& sh = shapes[i];
    // Only shapes whose box, grown by the ball's radius, meets the piece's box can be near.
    if ((lo.array() > bounds_hi_[i].array()).any() || (hi.array() < bounds_lo_[i].array()).any()) {
      continue;
    }
    double d = 0, limit = 0;
    switch (sh.kind) {
      case ShapeKind::kSegment:
        if (sh.one_way) {
          // A gate stops a ball on its left only: crossing from left to right is through it.
          const double da = cross(sh.b - sh.a, a.p - sh.a), db = cross(sh.b - sh.a, b.p - sh.a);
          if (!(da > 0 && db < 0) || segment_segment(a.p, b.p, sh.a, sh.b) > 0) continue;
          return "the ball went through the closed side of gate " + describe(w, sh) +
                 fmt(" from (%.6f, %.6f) to (%.6f, %.6f)", a.p.x(), a.p.y(), b.p.x(), b.p.y());
        }
        d = segment_segment(a.p, b.p, sh.a, sh.b);
        limit = 0.5 * (r + sh.half_thickness);
        break;
      case ShapeKind::kCircle:
        d = (nearest_on(a.p, b.p, sh.a) - sh.a).norm();
        limit = sh.radius + 0.5 * r;
        break;
      case ShapeKind::kArc:
        d = segment_arc(a.p, b.p, sh);
        limit = 0.5 * (r + sh.half_thickness);
        break;
    }
    if (d < limit) {
      return path_text(a, b) + " went through " + describe(w, sh);
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::piece_through_drops(const PathPoint& a,
                                                                 const PathPoint& b) const {
  const World& w = world_;
  const double r = w.table().ball_radius;
  for (int i = 0; i < w.drop_target_count(); ++i) {
    if (!w.drop_target_up(i)) continue;
    const Shape& sh = w.drop_shapes()[static_cast<std::size_t>(i)];
    if (segment_segment(a.p, b.p, sh.a, sh.b) < 0.5 * (r + sh.half_thickness)) {
      return path_text(a, b) + " went through " + describe(w, sh);
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::piece_through_flippers(const PathPoint& a,
                                                                    const PathPoint& b) const {
  const World& w = world_;
  const TableSpec& t = w.table();
  const double r = t.ball_radius;
  const bool moved = (b.p - a.p).squaredNorm() > 0;
  for (int s = 0; s < 2; ++s) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(s)];
    const auto si = static_cast<std::size_t>(s);
    // Out of the flipper's reach in every pose: nothing to check.
    const double reach = f.length + std::max(f.base_radius, f.tip_radius) + r;
    if ((nearest_on(a.p, b.p, f.pivot) - f.pivot).norm() > reach) continue;
    if (moved) {
      for (double ang : {a.angle[si], b.angle[si]}) {
        if (segment_flipper(a.p, b.p, f, ang) < 0.5 * r) {
          return path_text(a, b) + " went through the " + side_name(s) + " flipper";
        }
      }
    }
    if (a.angle[si] != b.angle[si]) {
      // The flipper turned (with the ball standing at b): it must not have swept through it.
      const double from = a.angle[si], to = b.angle[si];
      // In the flipper's frame the ball turns the other way about the pivot: sample its orbit.
      const Vec2 rel = b.p - f.pivot;
      const int n = std::max(2, static_cast<int>(std::ceil(std::abs(to - from) / 1e-3)));
      for (int k = 0; k <= n; ++k) {
        const double ang = from + (to - from) * k / n;
        const Vec2 axis(std::cos(ang), std::sin(ang));
        const double d = capsule_distance(Vec2(rel.dot(axis), cross(axis, rel)), f.length,
                                          f.base_radius, f.tip_radius);
        if (d < 0.5 * r) {
          return std::string("the ") + side_name(s) + " flipper turned through the ball at " +
                 fmt("(%.6f, %.6f), angle %.3f deg", b.p.x(), b.p.y(), rad_to_deg(ang));
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace pinball
