// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Shapes the playfield art draws in more than one of its passes (internal to src/view):
// table_art.cpp (parts and state), table_art_static.cpp (the static layer) and
// table_art_parts.cpp (the parts that change).
#include <cairo.h>

#include <cmath>
#include <iterator>

#include "paint.hpp"
#include "pinball/physics/table.hpp"

namespace pinball::view::art {

inline constexpr int kFlashLevels = 8;    // flashes are drawn in this many steps
inline constexpr int kPullLevels = 48;    // the plunger's pull, in steps
inline constexpr int kSpinnerSteps = 16;  // a spinner blade's half turn (pi), in steps

// A spinner's blade angle (radians) as one of kSpinnerSteps drawn steps of a half turn (the
// blade looks the same turned by pi).
inline int spinner_step(double angle) {
  const double u = std::fmod(angle, kPi) / kPi;
  const int k = static_cast<int>(std::lround((u < 0 ? u + 1 : u) * kSpinnerSteps));
  return k % kSpinnerSteps;
}

// Half the width of a spinner's blade across its lane.
inline double spinner_half_width(const RolloverSpec& r) {
  return r.radius * 1.3;
}

inline void star_path(cairo_t* cr, const Vec2& c, double r_out, double r_in, int points,
                      double turn) {
  for (int k = 0; k < 2 * points; ++k) {
    const double a = turn + kPi * k / points;
    const double r = k % 2 == 0 ? r_out : r_in;
    paint::path_to(cr, c + r * Vec2(std::cos(a), std::sin(a)), k == 0);
  }
  cairo_close_path(cr);
}

// A lamp's outline (model space).
inline void lamp_path(cairo_t* cr, const LampSpec& s) {
  const Vec2 c = s.centre;
  const double r = s.radius;
  const Vec2 u(std::cos(s.angle), std::sin(s.angle)), v = perp(u);
  if (s.outline == LampShape::kArrow) {
    const double pts[][2] = {{1.35, 0},     {0.1, 1.15},  {0.1, 0.45}, {-1.2, 0.45},
                             {-1.2, -0.45}, {0.1, -0.45}, {0.1, -1.15}};
    for (std::size_t k = 0; k < std::size(pts); ++k) {
      paint::path_to(cr, c + r * (pts[k][0] * u + pts[k][1] * v), k == 0);
    }
    cairo_close_path(cr);
  } else if (s.outline == LampShape::kTriangle) {
    for (int k = 0; k < 3; ++k) {
      const double a = s.angle + 2 * kPi * k / 3;
      paint::path_to(cr, c + 1.3 * r * Vec2(std::cos(a), std::sin(a)), k == 0);
    }
    cairo_close_path(cr);
  } else if (s.outline == LampShape::kRect) {
    paint::rounded_rect(cr, c.x() - 1.3 * r, c.y() - 0.6 * r, 2.6 * r, 1.2 * r, 0.25 * r);
  } else {
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.x(), c.y(), r, 0, 2 * kPi);
  }
}

// How far a lamp's shape reaches from its centre.
inline double lamp_reach(const LampSpec& s) {
  return s.radius * (s.outline == LampShape::kCircle ? 1.0 : 1.4);
}

// A stroked path three times: shadow, body, highlight (a chrome rail or a rubber).
inline void stroke_rail(cairo_t* cr, double w, const Rgb& body, double highlight) {
  cairo_save(cr);
  cairo_translate(cr, 0.0012, -0.0018);
  cairo_set_line_width(cr, w * 1.15);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
  cairo_stroke_preserve(cr);
  cairo_restore(cr);
  cairo_set_line_width(cr, w);
  paint::set(cr, body);
  cairo_stroke_preserve(cr);
  cairo_save(cr);
  cairo_translate(cr, -0.25 * w, 0.25 * w);
  cairo_set_line_width(cr, w * 0.32);
  cairo_set_source_rgba(cr, 1, 1, 1, highlight);
  cairo_stroke(cr);
  cairo_restore(cr);
  cairo_new_path(cr);
}

// A rollover's wire button, lit from the upper left.
inline void rollover_button(cairo_t* cr, const Vec2& c, double radius) {
  const PatternPtr g(cairo_pattern_create_radial(c.x() - 0.2 * radius, c.y() + 0.2 * radius,
                                                 0.05 * radius, c.x(), c.y(), 0.6 * radius));
  cairo_pattern_add_color_stop_rgb(g.get(), 0, 1, 1, 1);
  cairo_pattern_add_color_stop_rgb(g.get(), 1, 0.5, 0.53, 0.6);
  cairo_arc(cr, c.x(), c.y(), 0.6 * radius, 0, 2 * kPi);
  cairo_set_source(cr, g.get());
  cairo_fill(cr);
}

}  // namespace pinball::view::art
