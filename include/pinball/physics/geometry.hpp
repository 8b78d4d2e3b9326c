// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Collision primitives and the pure time-of-impact (TOI) functions of the swept ball.
// The ball centre moves along p + v t for t in [0, t_max]; a hit is the earliest t at which the
// ball (radius r) touches the shape while approaching it. All lengths in metres, times in s.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "pinball/core/types.hpp"

namespace pinball {

enum class ShapeKind : std::uint8_t { kSegment, kCircle, kArc };

// One collidable primitive. Geometry only; `body` names the table element it belongs to.
struct Shape {
  ShapeKind kind = ShapeKind::kSegment;
  Vec2 a{0, 0};               // segment start; circle / arc centre
  Vec2 b{0, 0};               // segment end; unused otherwise
  double radius = 0;          // circle / arc radius
  double half_thickness = 0;  // segment / arc: half the wall's thickness
  double start = 0;           // arc: start angle (rad); the arc runs counter-clockwise ...
  double span = 0;            // ... over `span` radians, 0 < span <= 2 pi
  bool one_way = false;       // segment: collides only from its left side (a -> b)
  int body = -1;              // index of the element in World::bodies()
  // Arc: its end points, precomputed by make_arc() so the hot loop needs no trigonometry.
  Vec2 e0{0, 0}, e1{0, 0};
  // Segment: (b - a) / |b - a| and |b - a|, precomputed by make_segment() (the same values the
  // query would compute; a square root and a division off every query's critical path).
  // length 0: not precomputed (a Shape filled in by hand), the query computes them.
  Vec2 dir{0, 0};
  double length = 0;
};

// A segment shape with its cached direction and length.
Shape make_segment(const Vec2& a, const Vec2& b, double half_thickness, bool one_way, int body);

// An arc shape with its cached end points.
Shape make_arc(const Vec2& centre, double radius, double half_thickness, double start, double span,
               int body);

// A predicted contact. `normal` points from the surface towards the ball centre; `depth` > 0
// when the ball already overlaps the shape at t = 0 by that much (numerical drift).
struct Hit {
  double t = 0;
  Vec2 normal{0, 0};
  double depth = 0;
  // On the concave (inner) face of an arc. A ball sliding along that face leaves through it on
  // any straight move, so such a contact is reported even when it is only grazing.
  bool concave = false;
};

// Below this approach speed (m/s) a touching ball is not treated as colliding again, so a
// resolved contact cannot re-trigger on rounding noise.
inline constexpr double kApproachEpsilon = 1e-7;
// Distance (m) within which the ball counts as touching a surface.
inline constexpr double kContactSlop = 1e-9;

std::optional<Hit> toi_circle(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                              double radius, double t_max);
std::optional<Hit> toi_segment(const Vec2& p, const Vec2& v, double r, const Vec2& a, const Vec2& b,
                               double half_thickness, bool one_way, double t_max);
std::optional<Hit> toi_arc(const Vec2& p, const Vec2& v, double r, const Vec2& centre,
                           double radius, double half_thickness, double start, double span,
                           double t_max);
// Dispatches on shape.kind.
std::optional<Hit> time_of_impact(const Vec2& p, const Vec2& v, double r, const Shape& shape,
                                  double t_max);

// Signed distance from point p to the shape's surface, minus nothing (negative inside).
double signed_distance(const Vec2& p, const Shape& shape);
// Closest-point normal (from the shape towards p) paired with signed_distance.
Vec2 surface_normal(const Vec2& p, const Shape& shape);

// True when the direction (unit vector or any non-zero vector) lies within the arc's angles.
bool angle_in_arc(const Vec2& dir, double start, double span);
// The same for an arc shape, from its cached end points (no trigonometry). `dir` is measured
// from the arc's centre.
// Direction test against an arc's cached end points, without atan2: for span <= pi the
// direction d (from the centre) must lie counter-clockwise of the start and clockwise of the
// end; a longer arc is the complement of the short arc from end to start. A full ring holds
// every direction: its two end points coincide only up to rounding, and the complement test
// would leave out a sliver of directions between them (the ring then had a hole that
// distances and searches missed). Inline: the slide along an arc asks it every chord.
inline bool arc_holds_direction(const Vec2& d, const Vec2& centre, const Vec2& e0, const Vec2& e1,
                                double span) {
  if (span >= 2 * kPi - 1e-12) return true;
  const Vec2 a = e0 - centre, b = e1 - centre;
  if (span <= kPi) return cross(a, d) >= 0 && cross(d, b) >= 0;
  return !(cross(b, d) > 0 && cross(d, a) > 0);
}
inline bool arc_contains(const Shape& arc, const Vec2& dir) {
  return arc_holds_direction(dir, arc.a, arc.e0, arc.e1, arc.span);
}

// Axis-aligned box of a shape, grown by `margin` on every side.
void shape_bounds(const Shape& s, double margin, Vec2& lo, Vec2& hi);

// Signed distance from p to an uneven capsule (a flipper) whose base circle (radius r1) is at
// `pivot` and tip circle (radius r2) at pivot + length * (cos angle, sin angle). If `normal`
// is not null it receives the outward unit normal at the closest surface point.
double flipper_distance(const Vec2& p, const Vec2& pivot, double length, double r1, double r2,
                        double angle, Vec2* normal);
// The same with the axis (cos angle, sin angle) given, for a caller that has it already.
double flipper_distance(const Vec2& p, const Vec2& pivot, double length, double r1, double r2,
                        const Vec2& axis, Vec2* normal);

// A flipper's outline at the angle whose (cos, sin) is `axis`: an uneven capsule as four
// primitives (base circle at the pivot, tip circle, the two outer tangent segments), whose
// boundaries' union is the flipper's outline. The World's flippers are made by this.
void flipper_outline(const Vec2& pivot, const Vec2& axis, double length, double r1, double r2,
                     int body, std::array<Shape, 4>& out);

// The distance from a flipper's axis segment (pivot to pivot + axis * length) within which its
// outline lies, grown by a ball's radius r and a micrometre to spare (far above rounding):
// max(r1, r2) + r + 1e-6. Infinite for a flipper with |r1 - r2| >= length (which the loader
// refuses), whose tangents reach further than that (the bound then never says "out of reach").
inline double flipper_reach_radius(double length, double r1, double r2, double r) {
  if (!(std::abs(r1 - r2) < length)) return std::numeric_limits<double>::infinity();
  return std::max(r1, r2) + r + 1e-6;
}

// True when no path p + u t, t in [0, t_max], can meet that flipper's outline (the time-of-impact
// queries on flipper_outline's four shapes would all find nothing): the ball is further from
// the axis segment than `reach` (flipper_reach_radius) plus the path's length. Conservative:
// false whenever in doubt (NaN, infinities).
inline bool flipper_out_of_reach(const Vec2& p, const Vec2& u, double t_max, const Vec2& pivot,
                                 const Vec2& axis, double length, double reach) {
  const Vec2 w = p - pivot;
  const double along = std::clamp(w.dot(axis), 0.0, length);
  const double r = std::sqrt(u.squaredNorm()) * t_max + reach;
  return (w - axis * along).squaredNorm() > r * r;
}

// True when a press from rest would touch a ball of radius r at p: the ball is inside the
// flipper's swept sector (grown by r), the only place an instant flip can reach it.
bool in_flipper_sweep(const Vec2& p, double r, const Vec2& pivot, double length, double r1,
                      double r2, double rest, double up);

// A flipper turning from angle `from` towards `to` (radians, either direction) about `pivot`
// while a ball of radius r stays at p: the first angle at which it touches the ball, exactly
// (no sampling): the ball's orbit about the pivot is intersected with the flipper's outline
// grown by r. Returns `from` if it touches already, nullopt if the sweep misses the ball.
std::optional<double> flipper_first_touch(const Vec2& p, double r, const Vec2& pivot, double length,
                                          double r1, double r2, double from, double to);
// The same with the axes at `from` and `to` given as (cos, sin) of those angles, for a caller
// that has them already (the World keeps its flippers' axes); the result is the same bit for bit.
std::optional<double> flipper_first_touch(const Vec2& p, double r, const Vec2& pivot, double length,
                                          double r1, double r2, double from, double to,
                                          const Vec2& axis_from, const Vec2& axis_to);

}  // namespace pinball
