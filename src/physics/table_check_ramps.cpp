// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The geometric check's error of a ramp in another solid's way (table_checker.hpp): a ramp is
// drawn raised but its rails are walls of the playfield, so a rail or its exit gate that
// crosses another solid would cut that solid (or the lane) in two.
#include "table_checker.hpp"

namespace pinball::table_check {

// The ramp whose rail or gate shape `s` is, or -1.
int Checker::ramp_of(const Shape& s) const {
  const Body& b = world_.bodies()[static_cast<std::size_t>(s.body)];
  if (b.kind != Body::Kind::kWall) return -1;
  return t_.walls[static_cast<std::size_t>(b.index)].ramp;
}

// How deep the segment shape `r` (a rail) reaches into shape `s` (m; <= 0: apart).
double Checker::rail_depth(const Shape& r, const Shape& s) {
  const double h = r.half_thickness;
  switch (s.kind) {
    case ShapeKind::kCircle:
      return h + s.radius - segment_point_distance(s.a, r.a, r.b);
    case ShapeKind::kSegment:
      return h + s.half_thickness - segments_distance(r.a, r.b, s.a, s.b);
    case ShapeKind::kArc: {
      const int n =
          std::clamp(static_cast<int>(std::ceil((r.b - r.a).norm() / (kOverlapTolerance / 2))), 1,
                     kMaxSamples);
      if (!spend(n + 1)) return 0;
      double least = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= n; ++i) {
        least = std::min(least, signed_distance(Vec2(r.a + (r.b - r.a) * (1.0 * i / n)), s));
      }
      return h - least;
    }
  }
  return 0;
}

void Checker::check_ramps() {
  if (t_.ramps.empty()) return;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& r = shapes_[k];
    const int ramp = is_target(k) ? -1 : ramp_of(r);
    if (ramp < 0 || r.kind != ShapeKind::kSegment) continue;
    const auto& [rlo, rhi] = bounds_[k];
    for (std::size_t m = 0; m < shapes_.size(); ++m) {
      const Shape& s = shapes_[m];
      if (!spend(1)) {
        out_of_budget("whether the ramps' rails cross other solids");
        return;
      }
      if (!is_target(m) && ramp_of(s) == ramp) continue;  // its own rails and gate
      const auto& [lo, hi] = bounds_[m];
      if (rhi.x() < lo.x() || rlo.x() > hi.x() || rhi.y() < lo.y() || rlo.y() > hi.y()) continue;
      const double depth = rail_depth(r, s);
      if (depth <= kOverlapTolerance) continue;
      const RampSpec& spec = t_.ramps[static_cast<std::size_t>(ramp)];
      // Its "left rail", "right rail" or "exit gate" (the wall's name after the ramp's).
      const Body& b = world_.bodies()[static_cast<std::size_t>(r.body)];
      const std::string part =
          t_.walls[static_cast<std::size_t>(b.index)].name.substr(spec.name.size() + 1);
      fail(nth(root_, "ramp", static_cast<std::size_t>(ramp)),
           "ramp[" + std::to_string(ramp) + "] '" + spec.name + "': its " + part + " crosses " +
               described(element(s.body)) + " by " + mm(depth) +
               "; a ramp's rails are walls on the playfield, so move the ramp or the element "
               "until they are clear of each other");
    }
  }
}

}  // namespace pinball::table_check
