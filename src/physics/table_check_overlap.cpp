// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The geometric check's warnings of shapes in each other's way (table_checker.hpp): obstacles
// and drop targets overlapping other shapes, a flipper sweeping through a shape.
#include "table_checker.hpp"

namespace pinball::table_check {

// ---- warnings: overlapping shapes --------------------------------------------------------------

// Each obstacle (a round body) against every other shape. A wall's or an arc's end (or a
// polyline's corner) inside an obstacle is a post capping it, as tables do: no warning. A
// guard arc round an obstacle does not touch it: no warning.
void Checker::warn_obstacle_overlaps() {
  const auto& shapes = world_.static_shapes();  // an obstacle and a drop target: below
  const auto& bodies = world_.bodies();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& o = shapes[k];
    if (o.kind != ShapeKind::kCircle ||
        bodies[static_cast<std::size_t>(o.body)].kind != Body::Kind::kObstacle) {
      continue;
    }
    for (std::size_t m = 0; m < shapes.size(); ++m) {
      if (!spend(1)) {
        out_of_budget("whether the obstacles overlap other shapes (some were)");
        return;
      }
      const Shape& s = shapes[m];
      // Two obstacles are tested once, and blamed on the later one in the file.
      if (s.body == o.body || (s.kind == ShapeKind::kCircle && m > k) || !solid(s)) continue;
      const auto& [lo, hi] = bounds_[m];
      const double R = o.radius;
      if (o.a.x() + R < lo.x() || o.a.x() - R > hi.x() || o.a.y() + R < lo.y() ||
          o.a.y() - R > hi.y()) {
        continue;
      }
      const double depth = R - signed_distance(o.a, s);
      if (depth <= kOverlapTolerance) continue;
      auto inside = [&](const Vec2& e) { return (e - o.a).norm() < R + s.half_thickness; };
      if (s.kind == ShapeKind::kSegment && (inside(s.a) || inside(s.b))) continue;
      if (s.kind == ShapeKind::kArc && (inside(s.e0) || inside(s.e1))) continue;
      if (full()) continue;
      warn(element(o.body).node, element(o.body).name + " overlaps " + described(element(s.body)) +
                                     " by " + mm(depth) + " (is it where it was meant to be?)");
    }
  }
}

// Each drop target (a thick segment, standing) against every other solid: the static shapes,
// the drop targets before it in the file (two targets are blamed on the later one) and the
// flippers at rest; the target is blamed. As for an obstacle, an end inside the other shape
// (a wall or guide ending on the target, a target butting into a wall or capped by a post) is
// how tables are built: no warning. Arcs and flippers are measured at samples along the
// target's face line, every kOverlapTolerance / 2 (at most kMaxSamples), so an overlap is
// underestimated by at most a quarter of the tolerance.
void Checker::warn_drop_target_overlaps() {
  for (std::size_t k = statics_; k < shapes_.size(); ++k) {
    const Shape& d = shapes_[k];
    const double h = d.half_thickness;
    const auto& [dlo, dhi] = bounds_[k];
    const int n = std::clamp(
        static_cast<int>(std::ceil((d.b - d.a).norm() / (kOverlapTolerance / 2))), 1, kMaxSamples);
    // The least of dist(q) over the samples q; +infinity once over budget.
    auto least = [&](auto&& dist) {
      double m = std::numeric_limits<double>::infinity();
      if (!spend(n + 1)) return m;
      for (int i = 0; i <= n; ++i) {
        m = std::min(m, dist(Vec2(d.a + (d.b - d.a) * (static_cast<double>(i) / n))));
      }
      return m;
    };
    auto over = [&] {
      if (evaluations_ <= kMaxEvaluations) return false;
      out_of_budget("whether the drop targets overlap other shapes (some were)");
      return true;
    };
    for (std::size_t m = 0; m < k; ++m) {
      if (!spend(1)) {
        over();
        return;
      }
      const Shape& s = shapes_[m];
      const auto& [lo, hi] = bounds_[m];
      if (!solid(s) || dhi.x() < lo.x() || dlo.x() > hi.x() || dhi.y() < lo.y() ||
          dlo.y() > hi.y()) {
        continue;
      }
      const double reach = h + (s.kind == ShapeKind::kCircle ? s.radius : s.half_thickness);
      auto on_target = [&](const Vec2& e) { return segment_point_distance(e, d.a, d.b) < reach; };
      double depth = 0;
      bool end_inside = false;
      switch (s.kind) {
        case ShapeKind::kCircle:
          depth = reach - segment_point_distance(s.a, d.a, d.b);
          end_inside = (d.a - s.a).norm() < reach || (d.b - s.a).norm() < reach;
          break;
        case ShapeKind::kSegment:
          depth = reach - segments_distance(d.a, d.b, s.a, s.b);
          end_inside = on_target(s.a) || on_target(s.b) ||
                       segment_point_distance(d.a, s.a, s.b) < reach ||
                       segment_point_distance(d.b, s.a, s.b) < reach;
          break;
        case ShapeKind::kArc:
          depth = h - least([&](const Vec2& q) { return signed_distance(q, s); });
          if (over()) return;
          end_inside = on_target(s.e0) || on_target(s.e1) || signed_distance(d.a, s) < h ||
                       signed_distance(d.b, s) < h;
          break;
      }
      if (depth <= kOverlapTolerance || end_inside || full()) continue;
      warn(element(d.body).node, element(d.body).name + " overlaps " + described(element(s.body)) +
                                     " by " + mm(depth) + " (is it where it was meant to be?)");
    }
    for (std::size_t side = 0; side < 2; ++side) {
      const FlipperSpec& f = t_.flippers[side];
      const double reach = std::max(f.base_radius, f.length + f.tip_radius) + h;
      if (f.pivot.x() + reach < dlo.x() || f.pivot.x() - reach > dhi.x() ||
          f.pivot.y() + reach < dlo.y() || f.pivot.y() - reach > dhi.y()) {
        continue;
      }
      const double depth =
          h - least([&](const Vec2& q) { return flipper_solid(q, f, f.rest_angle); });
      if (over()) return;
      if (depth <= kOverlapTolerance) continue;
      rest_overlap_[k - statics_][side] = true;  // the sweep check says no more of it
      if (full()) continue;
      const ElementRef fl = element(flipper_body_[side]);
      warn(element(d.body).node, element(d.body).name + " overlaps " + described(fl) +
                                     " at rest by " + mm(depth) +
                                     " (is it where it was meant to be?)");
    }
  }
}

// ---- warnings: a flipper sweeping through a shape ----------------------------------------------

// True when part of `s` (more than kOverlapTolerance deep) lies in the region flipper `f`
// covers between rest and up, away from its base circle (which turns in place, so a wall
// ending on it is normal). Segments and arcs are sampled along their centre line, a circle
// along its outline and at its centre, within the flipper's reach: at most kMaxSamples
// points, every reach / 256 or 0.25 mm (so an intrusion is missed by at most half that).
bool Checker::sweep_hits(const FlipperSpec& f, const Shape& s) {
  const double reach = std::max(f.base_radius, f.length + f.tip_radius);
  double h = s.kind == ShapeKind::kCircle ? 0.0 : s.half_thickness;
  const double far = reach + h + kOverlapTolerance;
  const double step = std::min(2.5e-4, reach / 256);
  // The solid within h of q reaches into the sweep, clear of the base circle.
  auto hit = [&](const Vec2& q) {
    return (q - f.pivot).norm() > f.base_radius + h + kOverlapTolerance &&
           h - sweep_distance(q, f) > kOverlapTolerance;
  };
  // Samples p(u) for u in [u0, u1] at spacing `step` along a curve of the given length scale.
  auto sample = [&](double u0, double u1, double scale, auto&& p) {
    if (u1 < u0) return false;
    const int n = std::min(kMaxSamples, static_cast<int>(std::ceil((u1 - u0) * scale / step)));
    if (!spend(n + 1)) return false;
    for (int k = 0; k <= n; ++k) {
      if (hit(p(n > 0 ? u0 + (u1 - u0) * k / n : u0))) return true;
    }
    return false;
  };
  // The points of the circle (centre c, radius R) within `far` of the pivot, sampled.
  auto on_circle = [&](const Vec2& c, double R, double start, double span) {
    const Vec2 w = f.pivot - c;
    const double D = w.norm();
    const double cos_a = D > 0 ? (D * D + R * R - far * far) / (2 * D * R) : (R <= far ? -1 : 2);
    if (cos_a >= 1) return false;
    auto at = [&](double u) { return Vec2(c + R * Vec2(std::cos(u), std::sin(u))); };
    if (cos_a <= -1) return sample(start, start + span, R, at);
    const double half = std::acos(cos_a);
    double u0 = std::fmod(std::atan2(w.y(), w.x()) - half - start, 2 * kPi);
    if (u0 < 0) u0 += 2 * kPi;
    // The window [u0, u0 + 2 half] (and its turn back by 2 pi) within [0, span].
    for (const double base : {u0, u0 - 2 * kPi}) {
      const double a = std::max(0.0, base), b = std::min(span, base + 2 * half);
      if (sample(start + a, start + b, R, at)) return true;
    }
    return false;
  };
  switch (s.kind) {
    case ShapeKind::kCircle:
      if (on_circle(s.a, s.radius, 0, 2 * kPi)) return true;
      h = s.radius;  // the whole disc inside the sweep
      return spend(1) && hit(s.a);
    case ShapeKind::kSegment: {
      // The part of the segment within `far` of the pivot: |a + u (b - a) - pivot| <= far.
      const Vec2 d = s.b - s.a, w = s.a - f.pivot;
      const double A = d.squaredNorm(), B = w.dot(d), C = w.squaredNorm() - far * far;
      const double disc = B * B - A * C;
      if (disc < 0) return false;
      const double u0 = std::max(0.0, (-B - std::sqrt(disc)) / A);
      const double u1 = std::min(1.0, (-B + std::sqrt(disc)) / A);
      return sample(u0, u1, std::sqrt(A), [&](double u) { return Vec2(s.a + d * u); });
    }
    case ShapeKind::kArc:
      return on_circle(s.a, s.radius, s.start, s.span);
  }
  return false;
}

void Checker::warn_flipper_sweep(int side) {
  const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
  const double reach = std::max(f.base_radius, f.length + f.tip_radius) + kOverlapTolerance;
  const auto& shapes = shapes_;
  int last_body = -1;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    if (s.body == last_body || !solid(s)) continue;  // one warning per element
    // A drop target through the flipper at rest has had its warning (it overlaps it).
    if (is_target(k) && rest_overlap_[k - statics_][static_cast<std::size_t>(side)]) continue;
    const auto& [lo, hi] = bounds_[k];
    if (f.pivot.x() + reach < lo.x() || f.pivot.x() - reach > hi.x() ||
        f.pivot.y() + reach < lo.y() || f.pivot.y() - reach > hi.y()) {
      continue;
    }
    if (!sweep_hits(f, s)) {
      if (evaluations_ > kMaxEvaluations) {
        out_of_budget("whether " + element(flipper_body_[static_cast<std::size_t>(side)]).name +
                      " sweeps through a shape (some were)");
        return;
      }
      continue;
    }
    last_body = s.body;
    if (full()) continue;
    const ElementRef fl = element(flipper_body_[static_cast<std::size_t>(side)]);
    warn(fl.node, fl.name + " sweeps through " + described(element(s.body)) +
                      ": part of it lies where the flipper passes between rest_deg and up_deg, "
                      "and the flipper would go through it");
  }
}

}  // namespace pinball::table_check
