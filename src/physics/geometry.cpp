// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pinball {

namespace {

constexpr double kTwoPi = 2 * kPi;

// Earliest time the centre, outside a circle of radius R around c, reaches distance R.
std::optional<Hit> enter_circle(const Vec2& p, const Vec2& v, const Vec2& c, double R,
                                double t_max) {
  const Vec2 d = p - c;
  const double dd = d.squaredNorm();
  const double b = d.dot(v);
  if (dd <= (R + kContactSlop) * (R + kContactSlop)) {
    const double dist = std::sqrt(dd);
    if (dist <= 0) return std::nullopt;  // degenerate: centre exactly on c
    const Vec2 n = d / dist;
    if (n.dot(v) < -kApproachEpsilon) return Hit{0.0, n, std::max(0.0, R - dist)};
    return std::nullopt;
  }
  if (b >= 0) return std::nullopt;  // moving away
  const double a = v.squaredNorm();
  const double c0 = dd - R * R;
  const double disc = b * b - a * c0;
  if (disc < 0) return std::nullopt;
  const double t = c0 / (-b + std::sqrt(disc));  // stable form of the smaller root
  if (t < 0 || t > t_max) return std::nullopt;
  const Vec2 n = (d + v * t) / R;
  if (n.dot(v) >= -kApproachEpsilon) return std::nullopt;  // grazing
  return Hit{t, n.normalized(), 0.0};
}

// Earliest time t in [0, t_max] the centre, moving outward, reaches distance R from c (the
// larger root). The contact normal points inward (towards c).
std::optional<double> leave_circle(const Vec2& p, const Vec2& v, const Vec2& c, double R,
                                   double t_max) {
  const Vec2 d = p - c;
  const double a = v.squaredNorm();
  if (a <= 0) return std::nullopt;
  const double b = d.dot(v);
  const double c0 = d.squaredNorm() - R * R;
  const double disc = b * b - a * c0;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  // The larger root in its cancellation-free form for each sign of b (c0 = 0, a centre on the
  // circle moving inward, then gives the far exit -2b/a, not 0/0).
  const double t = (b >= 0) ? (b + s > 0 ? -c0 / (b + s) : 0.0) : (-b + s) / a;
  if (!(t >= 0) || t > t_max) return std::nullopt;
  return t;
}

void keep_earliest(std::optional<Hit>& best, const std::optional<Hit>& h) {
  if (h && (!best || h->t < best->t)) best = h;
}

}  // namespace

Shape make_arc(const Vec2& centre, double radius, double half_thickness, double start, double span,
               int body) {
  Shape s;
  s.kind = ShapeKind::kArc;
  s.a = centre;
  s.radius = radius;
  s.half_thickness = half_thickness;
  s.start = start;
  s.span = span;
  s.body = body;
  s.e0 = centre + radius * Vec2(std::cos(start), std::sin(start));
  s.e1 = centre + radius * Vec2(std::cos(start + span), std::sin(start + span));
  return s;
}

namespace {

std::optional<Hit> arc_hit(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                           double radius, double half_thickness, const Vec2& e0, const Vec2& e1,
                           double span, double t_max);

}  // namespace

bool angle_in_arc(const Vec2& dir, double start, double span) {
  double a = std::atan2(dir.y(), dir.x()) - start;
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a <= span;
}

std::optional<Hit> toi_circle(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                              double radius, double t_max) {
  return enter_circle(p, v, centre, radius + r, t_max);
}

namespace {
// toi_segment with the segment's unit direction u and length len given.
std::optional<Hit> segment_hit(const Vec2& p, const Vec2& v, double r, const Vec2& a, const Vec2& b,
                               const Vec2& u, double len, double half_thickness, bool one_way,
                               double t_max) {
  const double R = r + half_thickness;
  const Vec2 n = perp(u);
  const Vec2 ap = p - a;
  const double along0 = u.dot(ap);
  const double d0 = n.dot(ap);
  if (one_way && d0 < 0) return std::nullopt;  // behind a gate: passes through

  // Already touching or overlapping: contact at t = 0 if approaching.
  const double clamped = std::clamp(along0, 0.0, len);
  const Vec2 q = a + u * clamped;
  const Vec2 qp = p - q;
  const double dist = qp.norm();
  if (dist <= R + kContactSlop) {
    Vec2 nn = dist > 1e-12 ? Vec2(qp / dist) : Vec2(d0 >= 0 ? n : Vec2(-n));
    if (one_way && nn.dot(n) < 0) return std::nullopt;
    if (nn.dot(v) < -kApproachEpsilon) return Hit{0.0, nn, std::max(0.0, R - dist)};
    return std::nullopt;
  }
  const double side = d0 >= 0 ? 1.0 : -1.0;
  if (side * d0 < R) {
    // Within the face's slab but beyond an end: only that end's cap can be met.
    auto h = enter_circle(p, v, along0 < 0 ? a : b, R, t_max);
    if (h && one_way && h->normal.dot(n) < 0) return std::nullopt;
    return h;
  }
  const double vn = side * n.dot(v);
  if (vn >= -kApproachEpsilon) return std::nullopt;  // parallel or moving away from the line
  const double t_face = (side * d0 - R) / -vn;
  if (t_face > t_max) return std::nullopt;  // caps can only be reached later than the face
  const double along = along0 + u.dot(v) * std::max(t_face, 0.0);
  if (t_face >= 0 && along >= 0 && along <= len) return Hit{t_face, n * side, 0.0};
  // Outside the face's extent: the first contact, if any, is with the nearer end cap.
  auto h = enter_circle(p, v, along < 0 ? a : b, R, t_max);
  if (h && one_way && h->normal.dot(n) < 0) return std::nullopt;
  return h;
}

}  // namespace

Shape make_segment(const Vec2& a, const Vec2& b, double half_thickness, bool one_way, int body) {
  Shape s;
  s.kind = ShapeKind::kSegment;
  s.a = a;
  s.b = b;
  s.half_thickness = half_thickness;
  s.one_way = one_way;
  s.body = body;
  const Vec2 ab = b - a;
  s.length = ab.norm();
  s.dir = ab / s.length;
  return s;
}

std::optional<Hit> toi_segment(const Vec2& p, const Vec2& v, double r, const Vec2& a, const Vec2& b,
                               double half_thickness, bool one_way, double t_max) {
  const Vec2 ab = b - a;
  const double len = ab.norm();
  const Vec2 u = ab / len;
  return segment_hit(p, v, r, a, b, u, len, half_thickness, one_way, t_max);
}

std::optional<Hit> toi_arc(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                           double radius, double half_thickness, double start, double span,
                           double t_max) {
  const Shape s = make_arc(centre, radius, half_thickness, start, span, -1);
  return arc_hit(p, v, r, centre, radius, half_thickness, s.e0, s.e1, span, t_max);
}

namespace {

std::optional<Hit> arc_hit(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                           double radius, double half_thickness, const Vec2& e0, const Vec2& e1,
                           double span, double t_max) {
  const double R = r + half_thickness;
  const Vec2 d = p - centre;
  const double dist_c = d.norm();
  // Every contact (faces, end caps) is within R of the arc's circle: a path that stays more
  // than that inside it or outside it meets nothing.
  const double speed = std::sqrt(v.squaredNorm());
  const double travel = speed * t_max + R + 2 * kContactSlop;
  // v.normalized() where v is not 0, without its second square root (Eigen's is v / this).
  auto unit_v = [&]() -> Vec2 { return v / speed; };
  if (dist_c + travel < radius || dist_c - travel > radius) return std::nullopt;

  // Overlap at t = 0 (touching or drifted in): push back along the closest-point normal.
  const bool within = dist_c > 1e-12 && arc_holds_direction(d, centre, e0, e1, span);
  {
    const Vec2 q = within ? Vec2(centre + d * (radius / dist_c))
                          : ((p - e0).squaredNorm() < (p - e1).squaredNorm() ? e0 : e1);
    const Vec2 qp = p - q;
    const double dist = qp.norm();
    if (dist <= R + kContactSlop) {
      if (dist <= 1e-12) return std::nullopt;
      const Vec2 nn = qp / dist;
      const bool inner = within && dist_c < radius;
      if (nn.dot(v) < -kApproachEpsilon) return Hit{0.0, nn, std::max(0.0, R - dist), inner};
      // Touching the concave face and moving along it: any straight move leaves through the
      // wall at once, however slowly, so it is a (grazing) contact now. So is a move a little
      // away from the face from a centre on or just beyond the inner face's circle (r_in, by
      // rounding) whose chord never gets inside that circle (b^2 < a c0: the exit test below
      // has no root to find): a ball sliding at 5.6 m/s with 1.5e-7 m/s of it away from the
      // face was found by no test and ended the step 0.4 mm inside the wall (issue 28's soak,
      // single table, seed 28). A chord that does get inside is left to the exit test, which
      // finds where it comes back to the face.
      // (Not at an end of the arc moving off it: there the wall stops and the ball goes free.)
      const double r_in = radius - R, c0 = d.squaredNorm() - r_in * r_in, b = d.dot(v);
      if (inner && v.squaredNorm() > 0 &&
          (nn.dot(v) < kApproachEpsilon || (c0 >= 0 && b * b - v.squaredNorm() * c0 < 0)) &&
          arc_holds_direction(d + unit_v() * 1e-7, centre, e0, e1, span)) {
        return Hit{0.0, nn, std::max(0.0, R - dist), true};
      }
      // Separating from the nearest point. On a curved wall the path may still leave through
      // another part of it later: test the faces and caps below.
    }
  }

  std::optional<Hit> best;
  // Outer face, approached from outside.
  const double r_out = radius + R;
  if (dist_c > r_out) {
    auto h = enter_circle(p, v, centre, r_out, t_max);
    if (h && arc_holds_direction(p + v * h->t - centre, centre, e0, e1, span))
      keep_earliest(best, h);
  }
  // Inner face, approached from inside (the centre leaves the disc of radius r_in).
  const double r_in = radius - R;
  if (r_in > 0) {
    auto t = leave_circle(p, v, centre, r_in, t_max);
    if (t) {
      const Vec2 at = p + v * *t - centre;
      const Vec2 n = -at.normalized();
      // Every exit is a contact, a grazing one included (the advance slides it along the face).
      // The chord must go on into the wall within the arc's angles (an exit exactly at an end,
      // moving off the arc, meets no wall; the end caps are tested below).
      if (arc_holds_direction(at, centre, e0, e1, span) &&
          arc_holds_direction(at + unit_v() * 1e-7, centre, e0, e1, span)) {
        keep_earliest(best, Hit{*t, n, 0.0, true});
      }
    }
  }
  // An end cap further than the path's reach (a micrometre over, far above rounding) cannot
  // be met: enter_circle would find no contact, so it is not asked.
  const double cap_reach2 = (travel + 1e-6) * (travel + 1e-6);
  for (const Vec2* e : {&e0, &e1}) {
    if ((p - *e).squaredNorm() <= cap_reach2)
      keep_earliest(best, enter_circle(p, v, *e, R, best ? best->t : t_max));
  }
  return best;
}

}  // namespace

std::optional<Hit> time_of_impact(const Vec2& p, const Vec2& v, double r, const Shape& s,
                                  double t_max) {
  switch (s.kind) {
    case ShapeKind::kSegment:
      if (s.length > 0) {
        return segment_hit(p, v, r, s.a, s.b, s.dir, s.length, s.half_thickness, s.one_way, t_max);
      }
      return toi_segment(p, v, r, s.a, s.b, s.half_thickness, s.one_way, t_max);
    case ShapeKind::kCircle:
      return toi_circle(p, v, r, s.a, s.radius, t_max);
    case ShapeKind::kArc:
      return arc_hit(p, v, r, s.a, s.radius, s.half_thickness, s.e0, s.e1, s.span, t_max);
  }
  return std::nullopt;
}

namespace {
// Closest point on the shape's centre line (segment, circle boundary, arc) to p, and the
// half-thickness of the solid around that line (0 for a circle, whose interior is solid).
Vec2 closest_point(const Vec2& p, const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kSegment: {
      const Vec2 ab = s.b - s.a;
      const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      return s.a + ab * t;
    }
    case ShapeKind::kCircle: {
      const Vec2 d = p - s.a;
      const double n = d.norm();
      return n > 1e-12 ? Vec2(s.a + d * (s.radius / n)) : Vec2(s.a + Vec2(s.radius, 0));
    }
    case ShapeKind::kArc: {
      const Vec2 d = p - s.a;
      const double n = d.norm();
      if (n > 1e-12 && arc_holds_direction(d, s.a, s.e0, s.e1, s.span))
        return s.a + d * (s.radius / n);
      return (p - s.e0).squaredNorm() < (p - s.e1).squaredNorm() ? s.e0 : s.e1;
    }
  }
  return s.a;
}
}  // namespace

double signed_distance(const Vec2& p, const Shape& s) {
  if (s.kind == ShapeKind::kCircle) return (p - s.a).norm() - s.radius;
  return (p - closest_point(p, s)).norm() - s.half_thickness;
}

Vec2 surface_normal(const Vec2& p, const Shape& s) {
  if (s.kind == ShapeKind::kCircle) {
    const Vec2 d = p - s.a;
    const double n = d.norm();
    return n > 1e-12 ? Vec2(d / n) : Vec2(0, 1);
  }
  const Vec2 d = p - closest_point(p, s);
  const double n = d.norm();
  if (n > 1e-12) return d / n;
  if (s.kind == ShapeKind::kSegment) return perp((s.b - s.a).normalized());
  return Vec2(0, 1);
}

void shape_bounds(const Shape& s, double margin, Vec2& lo, Vec2& hi) {
  switch (s.kind) {
    case ShapeKind::kSegment:
      lo = s.a.cwiseMin(s.b);
      hi = s.a.cwiseMax(s.b);
      margin += s.half_thickness;
      break;
    case ShapeKind::kCircle:
      lo = s.a - Vec2(s.radius, s.radius);
      hi = s.a + Vec2(s.radius, s.radius);
      break;
    case ShapeKind::kArc: {
      // The end points plus every axis extreme (0, 90, 180, 270 degrees) the arc passes.
      lo = s.e0.cwiseMin(s.e1);
      hi = s.e0.cwiseMax(s.e1);
      const Vec2 axes[4] = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
      for (const Vec2& d : axes) {
        if (arc_holds_direction(d, Vec2(0, 0), s.e0 - s.a, s.e1 - s.a, s.span)) {
          lo = lo.cwiseMin(s.a + d * s.radius);
          hi = hi.cwiseMax(s.a + d * s.radius);
        }
      }
      margin += s.half_thickness;
      break;
    }
  }
  lo -= Vec2(margin, margin);
  hi += Vec2(margin, margin);
}

double flipper_distance(const Vec2& p, const Vec2& pivot, double length, double r1, double r2,
                        double angle, Vec2* normal) {
  return flipper_distance(p, pivot, length, r1, r2, Vec2(std::cos(angle), std::sin(angle)), normal);
}

double flipper_distance(const Vec2& p, const Vec2& pivot, double length, double r1, double r2,
                        const Vec2& axis, Vec2* normal) {
  // Local frame: the flipper's axis along +x from the pivot. Uneven-capsule distance, after
  // the formulation of I. Quilez ("2D distance functions", uneven capsule).
  const Vec2 w = p - pivot;
  const double along = w.dot(axis);
  const double across = cross(axis, w);  // signed: > 0 on the left of the axis
  const double side = across >= 0 ? 1.0 : -1.0;
  const double y = std::abs(across);
  const double b = (r1 - r2) / length;
  const double a = std::sqrt(std::max(0.0, 1.0 - b * b));
  const double k = -b * y + a * along;  // position along the tangent direction
  double dist;
  Vec2 n_local;  // (along, across) components
  if (k < 0) {
    const double len = std::hypot(along, y);
    dist = len - r1;
    n_local = len > 1e-12 ? vec2(along / len, y / len) : Vec2(-1, 0);
  } else if (k > a * length) {
    const double dx = along - length;
    const double len = std::hypot(dx, y);
    dist = len - r2;
    n_local = len > 1e-12 ? vec2(dx / len, y / len) : Vec2(1, 0);
  } else {
    dist = a * y + b * along - r1;
    n_local = vec2(b, a);
  }
  if (normal) {
    const Vec2 left = perp(axis);
    *normal = axis * n_local.x() + left * (n_local.y() * side);
  }
  return dist;
}

void flipper_outline(const Vec2& pivot, const Vec2& axis, double length, double r1, double r2,
                     int body, std::array<Shape, 4>& sh) {
  const Vec2 tip = pivot + axis * length;
  const double sin_a = (r1 - r2) / length;
  const double cos_a = std::sqrt(std::max(0.0, 1 - sin_a * sin_a));
  sh[0] = Shape{ShapeKind::kCircle, pivot, {0, 0}, r1, 0, 0, 0, false, body};
  sh[1] = Shape{ShapeKind::kCircle, tip, {0, 0}, r2, 0, 0, 0, false, body};
  for (int k = 0; k < 2; ++k) {
    const double sgn = k == 0 ? 1.0 : -1.0;
    const Vec2 n = axis * sin_a + perp(axis) * (sgn * cos_a);
    sh[2 + k] = make_segment(pivot + n * r1, tip + n * r2, 0, false, body);
  }
}

bool in_flipper_sweep(const Vec2& p, double r, const Vec2& pivot, double length, double r1,
                      double r2, double rest, double up) {
  if ((p - pivot).norm() > length + std::max(r1, r2) + r) return false;
  return flipper_first_touch(p, r, pivot, length, r1, r2, rest, up).has_value();
}

std::optional<double> flipper_first_touch(const Vec2& p, double r, const Vec2& pivot, double length,
                                          double r1, double r2, double from, double to) {
  return flipper_first_touch(p, r, pivot, length, r1, r2, from, to,
                             vec2(std::cos(from), std::sin(from)),
                             vec2(std::cos(to), std::sin(to)));
}

std::optional<double> flipper_first_touch(const Vec2& p, double r, const Vec2& pivot, double length,
                                          double r1, double r2, double from, double to,
                                          const Vec2& axis_from, const Vec2& axis_to) {
  const double sweep = std::abs(to - from);
  const double sgn = to >= from ? 1.0 : -1.0;
  const Vec2& axis = axis_from;  // the flipper's axis at `from`
  {
    // The swept flipper stays within max(r1, r2) of the wedge its axis sweeps (a sweep is at
    // most half a turn, so the wedge is convex): a ball farther than r from that grown wedge is
    // never touched. Cheap, and exact (it only says no where the full test would).
    const Vec2 q = p - pivot;
    const Vec2& a0 = axis;
    const Vec2& a1 = axis_to;
    const double m = std::max(r1, r2) + r + 1e-9;
    if (sgn * cross(a0, q) < -m || sgn * cross(q, a1) < -m ||
        q.squaredNorm() > (length + m) * (length + m)) {
      if (sweep <= kPi) return std::nullopt;
    }
  }
  double min_turn = 0;
  {
    Vec2 n;
    if (flipper_distance(p, pivot, length, r1, r2, axis, &n) - r <= kContactSlop) {
      // Touching already: a contact if the flipper's surface there moves into the ball. Where
      // it does not (the base circle turns in place; the back of the flipper moves away) the
      // touch is ignored and only a later contact counts.
      const Vec2 cp = p - n * r;
      if (sgn * perp(cp - pivot).dot(n) > 1e-12) return from;
      min_turn = 1e-9;
    }
  }
  const Vec2 d = p - pivot;
  const double rho2 = d.squaredNorm();
  const double rho = std::sqrt(rho2);
  // Turning the flipper by +a is turning the ball by -a in the flipper's frame: the ball's
  // centre runs on the circle |x - pivot| = rho. The grown outline is the convex hull of the
  // base disc (radius r1 + r, centred on the pivot, so the orbit never meets it unless it
  // starts inside) and the tip disc (r2 + r), bounded by their two outer tangents. Every point
  // of the tip circle and of the tangents lies in the closed hull, and the first point of the
  // orbit in the hull lies on one of them, so the earliest of those crossings is the contact.
  const Vec2 tip = pivot + axis * length;
  const double R1 = r1 + r, R2 = r2 + r;
  const double phi_p = std::atan2(d.y(), d.x());
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const Vec2& x) {
    const Vec2 q = x - pivot;
    double a = sgn * (phi_p - std::atan2(q.y(), q.x()));
    a = std::fmod(a, kTwoPi);
    if (a < 0) a += kTwoPi;
    if (a >= min_turn && a <= sweep && a < best) best = a;
  };
  // The tip circle.
  {
    const double L = length;
    if (rho <= L + R2 && rho >= std::abs(L - R2)) {
      const double a = (rho2 - R2 * R2 + L * L) / (2 * L);
      const double h = std::sqrt(std::max(0.0, rho2 - a * a));
      consider(pivot + axis * a + perp(axis) * h);
      consider(pivot + axis * a - perp(axis) * h);
    }
  }
  // The two tangents.
  const double sin_a = (r1 - r2) / length;
  const double cos_a = std::sqrt(std::max(0.0, 1 - sin_a * sin_a));
  if (rho <= R1 + kContactSlop) {
    // A ball touching the base circle (its orbit runs along the edge of the grown base disc):
    // the outline reaches it where the leading tangent leaves the disc, at the tangent point,
    // a double root of the crossing below that rounding can lose. Taken directly, from a turn
    // of 0 (touching there now; or just past it, a few microradians inside).
    const Vec2 n = axis * sin_a + perp(axis) * (sgn > 0 ? cos_a : -cos_a);
    const Vec2 q = n;
    double a = sgn * (phi_p - std::atan2(q.y(), q.x()));
    a = std::fmod(a, kTwoPi);
    if (a < 0) a += kTwoPi;
    if (a > kTwoPi - 1e-6) a = 0;
    if (a <= sweep && a < best) best = a;
  }
  for (int k = 0; k < 2; ++k) {
    const Vec2 n = axis * sin_a + perp(axis) * (k == 0 ? cos_a : -cos_a);
    const Vec2 a0 = pivot + n * R1, a1 = tip + n * R2;
    const Vec2 e = a1 - a0, f = a0 - pivot;
    const double A = e.squaredNorm(), B = f.dot(e), C = f.squaredNorm() - rho2;
    const double disc = B * B - A * C;
    if (A <= 0 || disc < 0) continue;
    const double sq = std::sqrt(disc);
    for (double s : {(-B - sq) / A, (-B + sq) / A}) {
      if (s >= 0 && s <= 1) consider(a0 + e * s);
    }
  }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return from + sgn * best;
}

}  // namespace pinball
