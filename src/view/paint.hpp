// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Small cairo helpers shared by the renderer's passes (renderer.cpp) and the playfield art
// (table_art*.cpp) and the HUD (hud.cpp): colours, text, paths, the model-space transform.
// Internal to src/view.
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "pinball/physics/table.hpp"
#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/draw_types.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/palette.hpp"

namespace pinball::view::paint {

inline constexpr const char* kFont = "DejaVu Sans";

inline void set(cairo_t* cr, const Rgb& c, double a = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

// c scaled towards black (k < 1) or mixed towards white (k > 1: k - 1 of white).
inline Rgb shade(const Rgb& c, double k) {
  if (k <= 1) return Rgb{c.r * k, c.g * k, c.b * k};
  const double w = std::min(1.0, k - 1);
  return Rgb{c.r + (1 - c.r) * w, c.g + (1 - c.g) * w, c.b + (1 - c.b) * w};
}

// Font size in pixels for a size given in metres of table scale, with a readable minimum.
inline double font_px(const Layout& l, double metres, double min_px = 9) {
  return std::max(min_px, metres * l.scale);
}

enum class Align { kLeft, kCentre, kRight };

inline void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// Device-space text with its baseline at y; returns the advance width.
inline double text(cairo_t* cr, const std::string& s, double x, double y, double size, const Rgb& c,
                   Align align = Align::kLeft, bool bold = false, double alpha = 1.0) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  double x0 = x;
  if (align == Align::kCentre) x0 = x - e.x_advance / 2;
  if (align == Align::kRight) x0 = x - e.x_advance;
  cairo_move_to(cr, std::round(x0), std::round(y));
  set(cr, c, alpha);
  cairo_show_text(cr, s.c_str());
  return e.x_advance;
}

inline double text_width(cairo_t* cr, const std::string& s, double size, bool bold) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// The largest size up to `size` at which `s` is at most `width` pixels wide (at least min).
inline double fit_size(cairo_t* cr, const std::string& s, double size, double width, bool bold,
                       double min_size = 6) {
  const double w = text_width(cr, s, size, bold);
  return w > width && w > 0 ? std::max(min_size, size * width / w) : size;
}

inline void rounded_rect(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -kPi / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, kPi / 2);
  cairo_arc(cr, x + r, y + h - r, r, kPi / 2, kPi);
  cairo_arc(cr, x + r, y + r, r, kPi, 3 * kPi / 2);
  cairo_close_path(cr);
}

// Model coordinates (metres, y up) on top of the device transform.
inline void model_space(cairo_t* cr, const Layout& l) {
  cairo_identity_matrix(cr);
  cairo_translate(cr, l.origin_x, l.origin_y);
  cairo_scale(cr, l.scale, -l.scale);
}

// Stroke width in metres that is never thinner than `min_px` pixels.
inline double stroke_m(const Layout& l, double metres, double min_px) {
  return std::max(metres, min_px / l.scale);
}

// The path's first point (`first`), or a line on to `p`.
inline void path_to(cairo_t* cr, const Vec2& p, bool first) {
  if (first) {
    cairo_move_to(cr, p.x(), p.y());
  } else {
    cairo_line_to(cr, p.x(), p.y());
  }
}

inline void polyline(cairo_t* cr, const std::vector<Vec2>& pts) {
  cairo_move_to(cr, pts[0].x(), pts[0].y());
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, pts[i].x(), pts[i].y());
}

inline void arc_path(cairo_t* cr, const ArcSpec& a) {
  double end = a.end;
  while (end <= a.start) end += 2 * kPi;
  cairo_new_sub_path(cr);
  cairo_arc(cr, a.centre.x(), a.centre.y(), a.radius, a.start, end);
}

// A radial glow: `c` at alpha `a` in the centre fading to nothing at radius r (model units).
inline void glow(cairo_t* cr, const Vec2& p, double r, const Rgb& c, double a) {
  cairo_new_path(cr);
  const PatternPtr g(cairo_pattern_create_radial(p.x(), p.y(), 0, p.x(), p.y(), r));
  cairo_pattern_add_color_stop_rgba(g.get(), 0, c.r, c.g, c.b, a);
  cairo_pattern_add_color_stop_rgba(g.get(), 0.45, c.r, c.g, c.b, a * 0.45);
  cairo_pattern_add_color_stop_rgba(g.get(), 1, c.r, c.g, c.b, 0);
  cairo_arc(cr, p.x(), p.y(), r, 0, 2 * kPi);
  cairo_set_source(cr, g.get());
  cairo_fill(cr);
}

// A ball of radius r about c lit from the upper left, `hi` to `lo`, as the path and the source
// (the caller fills it).
inline void sphere(cairo_t* cr, const Vec2& c, double r, const Rgb& hi, const Rgb& lo) {
  const PatternPtr g(
      cairo_pattern_create_radial(c.x() - 0.3 * r, c.y() + 0.3 * r, 0.1 * r, c.x(), c.y(), r));
  cairo_pattern_add_color_stop_rgb(g.get(), 0, hi.r, hi.g, hi.b);
  cairo_pattern_add_color_stop_rgb(g.get(), 1, lo.r, lo.g, lo.b);
  cairo_arc(cr, c.x(), c.y(), r, 0, 2 * kPi);
  cairo_set_source(cr, g.get());
}

// The playfield's paint (model space): the rectangle (0, 0)-(w, h) in a gradient from `top`
// (at y = h) down to `bottom` (at y = 0).
inline void fill_field(cairo_t* cr, double w, double h, const Rgb& top, const Rgb& bottom) {
  const PatternPtr g(cairo_pattern_create_linear(0, h, 0, 0));
  cairo_pattern_add_color_stop_rgb(g.get(), 0, top.r, top.g, top.b);
  cairo_pattern_add_color_stop_rgb(g.get(), 1, bottom.r, bottom.g, bottom.b);
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_set_source(cr, g.get());
  cairo_fill(cr);
}

inline std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// "12,345"
inline std::string grouped(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

// The pixel box of a model-space box grown by `m` metres and `px` pixels.
inline PixelBox px_box(const Layout& l, Vec2 lo, Vec2 hi, double m, double px) {
  lo -= Vec2(m, m);
  hi += Vec2(m, m);
  const Vec2 a = l.to_px(Vec2(lo.x(), hi.y())), b = l.to_px(Vec2(hi.x(), lo.y()));
  return PixelBox{a.x() - px, a.y() - px, b.x() - a.x() + 2 * px, b.y() - a.y() + 2 * px};
}

}  // namespace pinball::view::paint
