#include "pinball/view/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hud.hpp"

namespace pinball::view {

namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr Rgb kLetterbox{0.02, 0.027, 0.047};
constexpr Rgb kHudBg{0.043, 0.063, 0.125};
constexpr Rgb kWall{0.66, 0.76, 0.91};
constexpr Rgb kGuard{0.5, 0.84, 1.0};
constexpr Rgb kGate{0.39, 0.9, 0.75};
constexpr Rgb kTarget{1.0, 0.36, 0.66};
constexpr Rgb kTargetDark{0.64, 0.1, 0.36};
constexpr Rgb kPost{0.54, 0.58, 0.66};
constexpr Rgb kText{0.91, 0.93, 0.99};
constexpr Rgb kLabel{0.5, 0.56, 0.7};
constexpr Rgb kAccent{1.0, 0.85, 0.3};
constexpr Rgb kDrain{1.0, 0.3, 0.3};
constexpr Rgb kLit{0.45, 1.0, 0.55};
constexpr Rgb kOverlay{1.0, 0.62, 0.2};
// Heights (fractions of the table's height) of the prompts and messages; drawing and the
// damage boxes both use them.
constexpr double kPromptY = 0.36, kBigMessageY = 0.42, kSmallMessageY = 0.86;

void set(cairo_t* cr, const Rgb& c, double a = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

// Font size in pixels for a size given in metres of table scale, with a readable minimum.
double font_px(const Layout& l, double metres, double min_px = 9) {
  return std::max(min_px, metres * l.scale);
}

enum class Align { kLeft, kCentre, kRight };

// Device-space text with its baseline at y; returns the advance width.
double text(cairo_t* cr, const std::string& s, double x, double y, double size, const Rgb& c,
            Align align = Align::kLeft, bool bold = false, double alpha = 1.0) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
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

double text_width(cairo_t* cr, const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void rounded_rect(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -kPi / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, kPi / 2);
  cairo_arc(cr, x + r, y + h - r, r, kPi / 2, kPi);
  cairo_arc(cr, x + r, y + r, r, kPi, 3 * kPi / 2);
  cairo_close_path(cr);
}

// Model coordinates (metres, y up) on top of the device transform.
void model_space(cairo_t* cr, const Layout& l) {
  cairo_identity_matrix(cr);
  cairo_translate(cr, l.origin_x, l.origin_y);
  cairo_scale(cr, l.scale, -l.scale);
}

// Stroke width in metres that is never thinner than `min_px` pixels.
double stroke_m(const Layout& l, double metres, double min_px) {
  return std::max(metres, min_px / l.scale);
}

// The uneven capsule of a flipper: base circle r1 at the pivot, tip circle r2 at `length`
// along `angle`, joined by the two outer tangents.
void flipper_path(cairo_t* cr, const FlipperSpec& f, double angle) {
  const double d = f.length;
  const double c = std::clamp((f.base_radius - f.tip_radius) / d, -1.0, 1.0);
  const double theta = std::acos(c);  // tangent points sit at +-theta from the axis
  const Vec2 tip = f.pivot + d * Vec2(std::cos(angle), std::sin(angle));
  cairo_new_sub_path(cr);
  cairo_arc(cr, f.pivot.x(), f.pivot.y(), f.base_radius, angle + theta, angle + 2 * kPi - theta);
  cairo_arc(cr, tip.x(), tip.y(), f.tip_radius, angle - theta, angle + theta);
  cairo_close_path(cr);
}

void draw_flipper(cairo_t* cr, const Layout& l, const FlipperSpec& f, double angle, double alpha) {
  // Shadow, body, rim, pivot.
  cairo_save(cr);
  cairo_translate(cr, 0.002, -0.003);
  flipper_path(cr, f, angle);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.35 * alpha);
  cairo_fill(cr);
  cairo_restore(cr);
  flipper_path(cr, f, angle);
  set(cr, kFlipperColour, alpha);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l, 0.0012, 1.2));
  cairo_set_source_rgba(cr, 1.0, 0.86, 0.7, 0.9 * alpha);
  cairo_stroke(cr);
  cairo_arc(cr, f.pivot.x(), f.pivot.y(), f.base_radius * 0.35, 0, 2 * kPi);
  cairo_set_source_rgba(cr, 0.35, 0.14, 0.05, alpha);
  cairo_fill(cr);
}

void draw_ball(cairo_t* cr, const Vec2& p, double r) {
  cairo_arc(cr, p.x() + 0.25 * r, p.y() - 0.35 * r, r * 1.02, 0, 2 * kPi);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.4);
  cairo_fill(cr);
  cairo_pattern_t* g =
      cairo_pattern_create_radial(p.x() - 0.35 * r, p.y() + 0.4 * r, 0.1 * r, p.x(), p.y(), r);
  cairo_pattern_add_color_stop_rgb(g, 0.0, 1.0, 1.0, 1.0);
  cairo_pattern_add_color_stop_rgb(g, 0.45, 0.86, 0.88, 0.92);
  cairo_pattern_add_color_stop_rgb(g, 1.0, 0.47, 0.5, 0.57);
  cairo_arc(cr, p.x(), p.y(), r, 0, 2 * kPi);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
}

void polyline(cairo_t* cr, const std::vector<Vec2>& pts) {
  cairo_move_to(cr, pts[0].x(), pts[0].y());
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, pts[i].x(), pts[i].y());
}

void arc_path(cairo_t* cr, const ArcSpec& a) {
  double end = a.end;
  while (end <= a.start) end += 2 * kPi;
  cairo_new_sub_path(cr);
  cairo_arc(cr, a.centre.x(), a.centre.y(), a.radius, a.start, end);
}

// Whole-pixel box around a fractional one, clamped to the target.
IntBox to_int(const PixelBox& b, int w, int h) {
  const int x0 = std::max(0, static_cast<int>(std::floor(b.x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(b.y)));
  const int x1 = std::min(w, static_cast<int>(std::ceil(b.x + b.w)));
  const int y1 = std::min(h, static_cast<int>(std::ceil(b.y + b.h)));
  return IntBox{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

bool overlap(const IntBox& a, const IntBox& b) {
  return a.x <= b.x + b.w && b.x <= a.x + a.w && a.y <= b.y + b.h && b.y <= a.y + a.h;
}

// Merges overlapping boxes into their bounding boxes until none overlap.
std::vector<IntBox> merge(std::vector<IntBox> v) {
  std::erase_if(v, [](const IntBox& b) { return b.w <= 0 || b.h <= 0; });
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < v.size() && !again; ++i) {
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        if (!overlap(v[i], v[j])) continue;
        const int x0 = std::min(v[i].x, v[j].x), y0 = std::min(v[i].y, v[j].y);
        const int x1 = std::max(v[i].x + v[i].w, v[j].x + v[j].w);
        const int y1 = std::max(v[i].y + v[i].h, v[j].y + v[j].h);
        v[i] = IntBox{x0, y0, x1 - x0, y1 - y0};
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(j));
        again = true;
        break;
      }
    }
  }
  return v;
}

}  // namespace

std::vector<PixelBox> Renderer::dynamic_boxes(const Session& s) const {
  const Layout& l = layout_;
  const TableSpec& t = s.table();
  const Game& game = s.game();
  const World& world = game.world();
  std::vector<PixelBox> out;
  // A model-space box grown by `m` metres and `px` pixels.
  auto add = [&](Vec2 lo, Vec2 hi, double m, double px) {
    lo -= Vec2(m, m);
    hi += Vec2(m, m);
    const Vec2 a = l.to_px(Vec2(lo.x(), hi.y())), b = l.to_px(Vec2(hi.x(), lo.y()));
    out.push_back(PixelBox{a.x() - px, a.y() - px, b.x() - a.x() + 2 * px, b.y() - a.y() + 2 * px});
  };
  for (const FlipperSpec& f : t.flippers) {
    Vec2 lo = f.pivot - Vec2(f.base_radius, f.base_radius);
    Vec2 hi = f.pivot + Vec2(f.base_radius, f.base_radius);
    const double a0 = std::min(f.rest_angle, f.up_angle), a1 = std::max(f.rest_angle, f.up_angle);
    for (int i = 0; i <= 32; ++i) {
      const double a = a0 + (a1 - a0) * i / 32.0;
      const Vec2 tip = f.pivot + f.length * Vec2(std::cos(a), std::sin(a));
      lo = lo.cwiseMin(tip - Vec2(f.tip_radius, f.tip_radius));
      hi = hi.cwiseMax(tip + Vec2(f.tip_radius, f.tip_radius));
    }
    add(lo, hi, 0.005, 3);  // shadow offset, rim stroke, antialiasing
  }
  const double r = t.ball_radius;
  if (world.has_ball() || game.waiting_for_launch()) {
    const Vec2 p = world.has_ball() ? world.ball_position() : t.launcher.position;
    add(p - Vec2(r, r), p + Vec2(r, r), 0.5 * r, 3);
  }
  for (const ObstacleSpec& o : t.obstacles) {
    if (o.points <= 0) continue;
    const Vec2 e(o.radius * 2.9, o.radius * 2.9);
    add(o.centre - e, o.centre + e, 0.004, 3);
  }
  const double popup_px = font_px(l, 0.018, 10);
  for (const Popup& p : s.popups()) {
    const double half = std::max(0.03, 3 * popup_px / l.scale);
    add(p.at + Vec2(-half, 0), p.at + Vec2(half, 0.05 + 1.5 * popup_px / l.scale), 0, 3);
  }
  const double band_l = l.field.x - 2, band_w = l.field.w + 4;
  if (game.game_over() || (game.waiting_for_launch() && s.person_playing())) {
    const double size = font_px(l, 0.018, 10);
    const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * kPromptY));
    out.push_back(PixelBox{band_l, c.y() - size * 6, band_w, size * 8.5});
  }
  for (const Message& m : s.messages()) {
    if (m.big) {
      const double size = font_px(l, 0.045, 18);
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * kBigMessageY));
      out.push_back(PixelBox{band_l, c.y() - size * 1.5, band_w, size * 2.3});
    } else {
      const double size = font_px(l, 0.016, 9);
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * kSmallMessageY));
      out.push_back(PixelBox{band_l, c.y() - size * 1.6, band_w, size * 2.4});
    }
  }
  return out;
}

Renderer::~Renderer() {
  if (static_) cairo_surface_destroy(static_);
}

void Renderer::build_static(const Session& s, int w, int h) {
  if (static_) cairo_surface_destroy(static_);
  static_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  static_w_ = w;
  static_h_ = h;
  static_gen_ = s.table_generation();
  ++static_builds_;
  const TableSpec& t = s.table();
  const Layout& l = layout_;
  cairo_t* cr = cairo_create(static_);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_BEST);

  set(cr, kLetterbox);
  cairo_paint(cr);

  // HUD strip and footer.
  set(cr, kHudBg);
  cairo_rectangle(cr, l.hud.x, l.hud.y, l.hud.w, l.hud.h);
  cairo_fill(cr);
  cairo_rectangle(cr, l.footer.x, l.footer.y, l.footer.w, l.footer.h);
  cairo_fill(cr);
  cairo_set_source_rgba(cr, kGuard.r, kGuard.g, kGuard.b, 0.25);
  cairo_rectangle(cr, l.hud.x, l.hud.y + l.hud.h - 1, l.hud.w, 1);
  cairo_rectangle(cr, l.footer.x, l.footer.y, l.footer.w, 1);
  cairo_fill(cr);
  footer_texts_.clear();
  static_footer_ = hud::footer_mode(s);
  hud::draw_footer(cr, l, static_footer_, &footer_texts_);

  // Playfield: a dark gradient inside the outline, with a faint vignette.
  model_space(cr, l);
  cairo_pattern_t* g = cairo_pattern_create_linear(0, t.height, 0, 0);
  cairo_pattern_add_color_stop_rgb(g, 0, kFieldTop.r, kFieldTop.g, kFieldTop.b);
  cairo_pattern_add_color_stop_rgb(g, 1, kFieldBottom.r, kFieldBottom.g, kFieldBottom.b);
  cairo_rectangle(cr, 0, 0, t.width, t.height);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
  cairo_pattern_t* v = cairo_pattern_create_radial(t.width / 2, t.height * 0.55, t.width * 0.2,
                                                   t.width / 2, t.height * 0.55, t.height * 0.7);
  cairo_pattern_add_color_stop_rgba(v, 0, 0, 0, 0, 0);
  cairo_pattern_add_color_stop_rgba(v, 1, 0, 0, 0, 0.35);
  cairo_rectangle(cr, 0, 0, t.width, t.height);
  cairo_set_source(cr, v);
  cairo_fill(cr);
  cairo_pattern_destroy(v);

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  // Drain line (below the flippers) and the launcher plunger.
  {
    const double dash[] = {0.012, 0.008};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, 0, t.drain_y);
    cairo_line_to(cr, t.width, t.drain_y);
    cairo_set_line_width(cr, stroke_m(l, 0.0015, 1.0));
    set(cr, kDrain, 0.55);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    const Vec2 lp = t.launcher.position;
    const Vec2 dir(std::cos(t.launcher.direction), std::sin(t.launcher.direction));
    const Vec2 base = lp - dir * (t.ball_radius * 1.3);
    const Vec2 side = perp(dir) * (t.ball_radius * 0.9);
    cairo_move_to(cr, (base + side).x(), (base + side).y());
    cairo_line_to(cr, (base - side).x(), (base - side).y());
    cairo_set_line_width(cr, stroke_m(l, 0.004, 2.0));
    set(cr, kPost, 0.9);
    cairo_stroke(cr);
    const Vec2 rod = base - dir * 0.03;
    cairo_move_to(cr, base.x(), base.y());
    cairo_line_to(cr, rod.x(), rod.y());
    cairo_set_line_width(cr, stroke_m(l, 0.0025, 1.5));
    cairo_stroke(cr);
  }

  // Walls and arcs: a soft glow, then the wall itself at its real thickness.
  auto stroke_twice = [&](double thickness, const Rgb& c) {
    const double w = stroke_m(l, thickness, 2.6);
    cairo_set_line_width(cr, w + 6 / l.scale);
    set(cr, c, 0.12);
    cairo_stroke_preserve(cr);
    cairo_set_line_width(cr, w);
    set(cr, c);
    cairo_stroke(cr);
  };
  for (const WallSpec& w : t.walls) {
    if (w.points.size() < 2) continue;
    polyline(cr, w.points);
    if (w.one_way) {
      const double dash[] = {0.006, 0.005};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_set_line_width(cr, stroke_m(l, w.thickness, 2.0));
      set(cr, kGate, 0.9);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    } else {
      stroke_twice(w.thickness, kWall);
    }
  }
  for (const ArcSpec& a : t.arcs) {
    arc_path(cr, a);
    stroke_twice(a.thickness, a.thickness > 0 ? kGuard : kWall);
  }

  // Obstacles: scoring targets glow pink; guard posts (no points) are grey.
  for (const ObstacleSpec& o : t.obstacles) {
    const bool scores = o.points > 0;
    const Rgb& c = scores ? kTarget : kPost;
    if (scores) {
      cairo_pattern_t* halo = cairo_pattern_create_radial(o.centre.x(), o.centre.y(), o.radius,
                                                          o.centre.x(), o.centre.y(), o.radius * 2);
      cairo_pattern_add_color_stop_rgba(halo, 0, c.r, c.g, c.b, 0.25);
      cairo_pattern_add_color_stop_rgba(halo, 1, c.r, c.g, c.b, 0);
      cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius * 2, 0, 2 * kPi);
      cairo_set_source(cr, halo);
      cairo_fill(cr);
      cairo_pattern_destroy(halo);
    }
    cairo_pattern_t* rg =
        cairo_pattern_create_radial(o.centre.x() - o.radius * 0.3, o.centre.y() + o.radius * 0.3,
                                    o.radius * 0.1, o.centre.x(), o.centre.y(), o.radius);
    const Rgb dark = scores ? kTargetDark : Rgb{0.25, 0.28, 0.34};
    cairo_pattern_add_color_stop_rgb(rg, 0, std::min(1.0, c.r + 0.2), std::min(1.0, c.g + 0.3),
                                     std::min(1.0, c.b + 0.25));
    cairo_pattern_add_color_stop_rgb(rg, 1, dark.r, dark.g, dark.b);
    cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius, 0, 2 * kPi);
    cairo_set_source(cr, rg);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(rg);
    cairo_set_line_width(cr, stroke_m(l, 0.0015, 1.2));
    cairo_set_source_rgba(cr, 1, 1, 1, scores ? 0.7 : 0.4);
    cairo_stroke(cr);
  }
  cairo_identity_matrix(cr);

  // Points labels under each scoring obstacle (static: they never change).
  for (const ObstacleSpec& o : t.obstacles) {
    if (o.points <= 0) continue;
    const Vec2 p = l.to_px(o.centre);
    text(cr, std::to_string(o.points), p.x(), p.y() + font_px(l, 0.0075, 7) * 0.36,
         font_px(l, 0.0105, 7), Rgb{1, 1, 1}, Align::kCentre, true, 0.9);
  }
  // The table name, faint, low in the field.
  text(cr, t.name, l.field.x + l.field.w / 2, l.to_px(Vec2(0, 0.47)).y(), font_px(l, 0.02, 10),
       kLabel, Align::kCentre, true, 0.18);
  cairo_destroy(cr);
  cairo_surface_flush(static_);
}

void Renderer::draw(cairo_surface_t* target, const Session& s, const FrameStats& stats) {
  const int w = cairo_image_surface_get_width(target);
  const int h = cairo_image_surface_get_height(target);
  const bool rebuilt = !static_ || w != static_w_ || h != static_h_ ||
                       s.table_generation() != static_gen_ || hud::footer_mode(s) != static_footer_;
  if (rebuilt) {
    layout_ = compute_layout(s.table(), w, h);
    build_static(s, w, h);
  }
  const Layout& l = layout_;
  const TableSpec& t = s.table();
  const Game& game = s.game();
  const World& world = game.world();

  const HudText hud = hud::hud_text(s, stats);
  frame_texts_.clear();
  // Incremental drawing: restore the static layer and redraw only where something was or is
  // now; overlays, help and the pause veil cover the table, so those frames are drawn whole.
  const bool full_mode = s.overlay() || s.help() || s.paused() || hud::panel_showing(s);
  const bool full = full_redraw_ || rebuilt || target != last_target_ || full_mode || prev_full_;
  std::vector<PixelBox> boxes = dynamic_boxes(s);
  damage_.clear();
  bool hud_changed = full || !(hud == prev_hud_);
  if (full) {
    damage_.push_back(IntBox{0, 0, w, h});
  } else {
    for (const PixelBox& b : prev_boxes_) damage_.push_back(to_int(b, w, h));
    for (const PixelBox& b : boxes) damage_.push_back(to_int(b, w, h));
    // The HUD is redrawn when its text changed or anything else reaches into it (the ball
    // at the very top of the table).
    const IntBox hud_box =
        to_int(PixelBox{l.hud.x - 1, l.hud.y - 1, l.hud.w + 2, l.hud.h + 2}, w, h);
    for (const IntBox& b : damage_) hud_changed = hud_changed || overlap(b, hud_box);
    if (hud_changed) damage_.push_back(hud_box);
    damage_ = merge(std::move(damage_));
  }
  prev_hud_ = hud;
  prev_boxes_ = std::move(boxes);
  prev_full_ = full_mode;
  last_target_ = target;

  cairo_t* cr = cairo_create(target);
  for (const IntBox& b : damage_) cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  cairo_clip(cr);
  cairo_set_source_surface(cr, static_, 0, 0);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);

  // Overlay underneath the moving parts: region, grid, heat, the ball's cell.
  const OverlayInfo info =
      s.overlay() && s.controller() ? s.controller()->overlay(game) : OverlayInfo{};
  if (s.overlay()) {
    model_space(cr, l);
    const Rect r = s.controller() ? info.region : t.control;
    const int cx = info.cells_x, cy = info.cells_y;
    const double cw = cx > 0 ? (r.x1 - r.x0) / cx : 0, ch = cy > 0 ? (r.y1 - r.y0) / cy : 0;
    if (cx > 0 && cy > 0 && info.heat.size() == static_cast<std::size_t>(cx * cy)) {
      // The greedy value per cell as a warm glow (brighter = better); a flat map (an
      // untrained agent) says nothing and is not drawn.
      // Scaled between the 5th and 95th percentiles, so one outlying cell does not wash out
      // the rest.
      std::vector<double> sorted = info.heat;
      std::sort(sorted.begin(), sorted.end());
      double lo = sorted[sorted.size() / 20], hi = sorted[sorted.size() - 1 - sorted.size() / 20];
      if (hi - lo <= 1e-12) lo = sorted.front(), hi = sorted.back();
      if (hi - lo > 1e-12) {
        for (int j = 0; j < cy; ++j) {
          for (int i = 0; i < cx; ++i) {
            const double u = std::clamp(
                (info.heat[static_cast<std::size_t>(j * cx + i)] - lo) / (hi - lo), 0.0, 1.0);
            cairo_rectangle(cr, r.x0 + i * cw, r.y0 + j * ch, cw, ch);
            cairo_set_source_rgba(cr, 1.0, 0.35 + 0.45 * u, 0.1, 0.05 + 0.5 * u);
            cairo_fill(cr);
          }
        }
      }
    }
    cairo_set_line_width(cr, 1 / l.scale);
    if (cx > 0 && cy > 0) {
      for (int i = 1; i < cx; ++i) {
        cairo_move_to(cr, r.x0 + i * cw, r.y0);
        cairo_line_to(cr, r.x0 + i * cw, r.y1);
      }
      for (int j = 1; j < cy; ++j) {
        cairo_move_to(cr, r.x0, r.y0 + j * ch);
        cairo_line_to(cr, r.x1, r.y0 + j * ch);
      }
      set(cr, kOverlay, cw * l.scale < 10 ? 0.07 : 0.18);  // fine grids stay faint
      cairo_stroke(cr);
      if (info.cell_x >= 0 && info.cell_y >= 0) {
        cairo_rectangle(cr, r.x0 + info.cell_x * cw, r.y0 + info.cell_y * ch, cw, ch);
        set(cr, kOverlay, 0.55);
        cairo_fill(cr);
      }
    }
    cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    cairo_set_line_width(cr, 1.5 / l.scale);
    set(cr, kOverlay, 0.8);
    cairo_stroke(cr);
  }

  model_space(cr, l);
  // Obstacle flashes and the bonus group members struck this ball.
  const auto& bodies = world.bodies();
  std::vector<int> member_index(bodies.size(), -1);
  {
    std::vector<int> seen(static_cast<std::size_t>(game.group_count()), 0);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].group >= 0) member_index[b] = seen[static_cast<std::size_t>(bodies[b].group)]++;
    }
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].kind != Body::Kind::kObstacle) continue;
    const ObstacleSpec& o = t.obstacles[static_cast<std::size_t>(bodies[b].index)];
    if (bodies[b].group >= 0 && member_index[b] >= 0 &&
        (game.group_progress(bodies[b].group) >> member_index[b]) & 1u) {
      cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius + 0.004, 0, 2 * kPi);
      cairo_set_line_width(cr, stroke_m(l, 0.003, 2.0));
      set(cr, kLit, 0.95);
      cairo_stroke(cr);
    }
    const double f = s.flash(static_cast<int>(b));
    if (f > 0) {
      cairo_pattern_t* glow =
          cairo_pattern_create_radial(o.centre.x(), o.centre.y(), 0, o.centre.x(), o.centre.y(),
                                      o.radius * (1.6 + 1.2 * (1 - f)));
      cairo_pattern_add_color_stop_rgba(glow, 0, 1, 1, 0.85, 0.95 * f);
      cairo_pattern_add_color_stop_rgba(glow, 0.55, kAccent.r, kAccent.g, kAccent.b, 0.6 * f);
      cairo_pattern_add_color_stop_rgba(glow, 1, kAccent.r, kAccent.g, kAccent.b, 0);
      cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius * (1.6 + 1.2 * (1 - f)), 0, 2 * kPi);
      cairo_set_source(cr, glow);
      cairo_fill(cr);
      cairo_pattern_destroy(glow);
    }
  }

  // Flippers at their current angle; an agent's strike shows as a brief ghost at full stroke
  // (it presses and releases within one tick, so the real flipper is back at rest already).
  for (int side = 0; side < 2 && side < static_cast<int>(t.flippers.size()); ++side) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    const double kick = s.flipper_kick(side);
    if (kick > 0) draw_flipper(cr, l, f, f.up_angle, 0.45 * kick);
    draw_flipper(cr, l, f, world.flipper_angle(side), 1.0);
  }

  // The ball: in play, or waiting at the launcher.
  if (world.has_ball()) {
    draw_ball(cr, world.ball_position(), t.ball_radius);
  } else if (game.waiting_for_launch()) {
    draw_ball(cr, t.launcher.position, t.ball_radius);
  }
  if (s.overlay() && world.ball_in_play()) {
    const Vec2 p = world.ball_position();
    const Vec2 q = p + world.ball_velocity() * 0.05;
    cairo_move_to(cr, p.x(), p.y());
    cairo_line_to(cr, q.x(), q.y());
    cairo_set_line_width(cr, 1.5 / l.scale);
    set(cr, kOverlay, 0.9);
    cairo_stroke(cr);
  }
  cairo_identity_matrix(cr);

  // Popups rising from struck obstacles.
  for (const Popup& p : s.popups()) {
    const double age = (s.wall_time() - p.born) / std::max(1e-6, p.until - p.born);
    const Vec2 at = l.to_px(p.at + Vec2(0, 0.01 + 0.04 * age));
    text(cr, p.text, at.x(), at.y(), font_px(l, 0.018, 10), kAccent, Align::kCentre, true,
         std::clamp(1.3 - age, 0.0, 1.0));
  }

  // HUD: score (big), ball n of N, high game; second row: player, a note, table and speed.
  // Drawn only when its text changed (or the frame is whole).
  if (hud_changed) {
    hud_texts_.clear();
    hud::draw_hud(cr, l, hud, s, &hud_texts_);
  }

  // Messages: small ones under the top arc, big ones mid-table on a panel.
  for (const Message& m : s.messages()) {
    const double left = m.until - s.wall_time();
    const double a = std::clamp(left / 0.4, 0.0, 1.0);
    if (m.big) {
      const double size = font_px(l, 0.045, 18);
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * kBigMessageY));
      const double tw = text_width(cr, m.text, size, true);
      rounded_rect(cr, c.x() - tw / 2 - size * 0.6, c.y() - size * 1.1, tw + size * 1.2,
                   size * 1.55, size * 0.3);
      cairo_set_source_rgba(cr, 0.05, 0.05, 0.1, 0.75 * a);
      cairo_fill(cr);
      text(cr, m.text, c.x(), c.y(), size, kAccent, Align::kCentre, true, a);
    } else {
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * kSmallMessageY));
      text(cr, m.text, c.x(), c.y(), font_px(l, 0.016, 9), kText, Align::kCentre, true, a);
    }
  }

  // Persistent prompts ("Space to launch", game over, whose turn).
  hud::draw_prompts(cr, l, s, &frame_texts_);

  // Overlay text: the controller's last decision and its values.
  if (s.overlay()) {
    const double size = font_px(l, 0.0125, 8);
    double y = l.field.y + size * 1.6;
    const double x = l.field.x + size;
    auto line = [&](const std::string& str) {
      text(cr, str, x, y, size, kOverlay, Align::kLeft, false, 0.95);
      y += size * 1.35;
    };
    line(s.controller() ? "decision: " + info.last_decision : "overlay: control region");
    if (world.ball_in_play()) {
      char b[96];
      std::snprintf(b, sizeof b, "ball (%.3f, %.3f) m  v (%.2f, %.2f) m/s",
                    world.ball_position().x(), world.ball_position().y(), world.ball_velocity().x(),
                    world.ball_velocity().y());
      line(b);
    }
    if (info.cell_x >= 0 && info.cell_y >= 0) {
      line("cell " + std::to_string(info.cell_x) + ", " + std::to_string(info.cell_y));
    }
    for (std::size_t i = 0; i < info.values.size(); ++i) {
      char b[96];
      std::snprintf(b, sizeof b, "%s  %.3f",
                    i < info.value_labels.size() ? info.value_labels[i].c_str() : "value",
                    info.values[i]);
      line(b);
    }
    for (std::size_t i = 0; i < info.switch_probs.size(); ++i) {
      char b[96];
      std::snprintf(b, sizeof b, "%s  p=%.2f",
                    i < info.switch_labels.size() ? info.switch_labels[i].c_str() : "map",
                    info.switch_probs[i]);
      line(b);
    }
  }

  // Pause veil and the help panel on top of everything.
  if (s.paused()) {
    cairo_rectangle(cr, l.field.x, l.field.y, l.field.w, l.field.h);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
    cairo_fill(cr);
    const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * 0.55));
    text(cr, "PAUSED", c.x(), c.y(), font_px(l, 0.045, 18), kText, Align::kCentre, true);
    text(cr, "P to resume", c.x(), c.y() + font_px(l, 0.03, 12), font_px(l, 0.016, 9), kLabel,
         Align::kCentre);
  }
  // Versus results and initials entry, then the help panel, over everything.
  hud::draw_panels(cr, l, s, &frame_texts_);
  if (s.help()) hud::draw_help(cr, l, s, &frame_texts_);
  cairo_destroy(cr);
  cairo_surface_flush(target);
}

std::vector<DrawnText> Renderer::texts() const {
  std::vector<DrawnText> all = footer_texts_;
  all.insert(all.end(), hud_texts_.begin(), hud_texts_.end());
  all.insert(all.end(), frame_texts_.begin(), frame_texts_.end());
  return all;
}

}  // namespace pinball::view
