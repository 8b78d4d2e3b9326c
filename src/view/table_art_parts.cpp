// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The playfield art's parts that change (TableArt::draw_part): lamps lit, rollovers flashing,
// drop targets standing or down, slingshot and bumper flashes, the plunger.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "paint.hpp"
#include "table_art.hpp"
#include "table_art_shapes.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;
using namespace art;

namespace {

double luminance(const Rgb& c) {
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}

}  // namespace

void TableArt::draw_lamp(cairo_t* cr, int i, bool lit) const {
  const LampSpec& lp = t_.lamps[static_cast<std::size_t>(i)];
  const Rgb c = lamp_colour_[static_cast<std::size_t>(i)];
  if (lit) {
    glow(cr, lp.centre, lamp_reach(lp) * 2.4, c, 0.55);
    lamp_path(cr, lp);
    {
      const PatternPtr g(cairo_pattern_create_radial(lp.centre.x(), lp.centre.y(), 0, lp.centre.x(),
                                                     lp.centre.y(), lamp_reach(lp)));
      const Rgb hot = shade(c, 1.75);
      cairo_pattern_add_color_stop_rgb(g.get(), 0, hot.r, hot.g, hot.b);
      cairo_pattern_add_color_stop_rgb(g.get(), 1, c.r, c.g, c.b);
      cairo_set_source(cr, g.get());
      cairo_fill_preserve(cr);
    }
    cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
    set(cr, shade(c, 1.5));
    cairo_stroke(cr);
  } else {
    lamp_path(cr, lp);
    set(cr, shade(c, 0.24));
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
    set(cr, shade(c, 0.5));
    cairo_stroke(cr);
    // The glass: a faint highlight on the upper half.
    cairo_save(cr);
    lamp_path(cr, lp);
    cairo_clip(cr);
    cairo_rectangle(cr, lp.centre.x() - 2 * lp.radius, lp.centre.y() + lp.radius * 0.1,
                    4 * lp.radius, 2 * lp.radius);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.07);
    cairo_fill(cr);
    cairo_restore(cr);
  }
  draw_lamp_label(cr, i, lit);
}

void TableArt::draw_lamp_label(cairo_t* cr, int i, bool lit) const {
  const LampSpec& lp = t_.lamps[static_cast<std::size_t>(i)];
  if (lp.label.empty()) return;
  const Rgb c = lamp_colour_[static_cast<std::size_t>(i)];
  if (lamp_label_below_[static_cast<std::size_t>(i)]) {
    const double size = font_px(l_, 0.0095, 7);
    const Vec2 at = lp.centre - Vec2(0, lamp_reach(lp) + 0.011);
    // On the apron (the shoot-again lamp over the drain) the label must fit between the
    // flipper tips, or it runs into the apron's cards: in a small window it is left out (the
    // lamp still lights). It is logged with the apron's texts, so the layout test sees it.
    const bool on_apron = at.y() < apron_top_;
    if (on_apron && text_width(cr, lp.label, size, true) > (apron_gap1_ - apron_gap0_) * l_.scale) {
      return;
    }
    text_at(cr, lp.label, at, size, lit ? shade(c, 1.5) : shade(c, 0.75), Align::kCentre,
            lit ? 1.0 : 0.85, on_apron && !lit ? "apron" : nullptr);
    return;
  }
  const double size = font_px(l_, lp.radius * (lp.outline == LampShape::kRect ? 0.75 : 0.8), 7);
  const Rgb ink = luminance(shade(c, 1.4)) > 0.55 ? Rgb{0.1, 0.05, 0.02} : Rgb{1, 1, 1};
  label(cr, lp.label, lp.centre, size, lit ? ink : shade(c, 0.7), true, lit ? 0.95 : 0.9);
}

void TableArt::draw_rollover(cairo_t* cr, int i, std::uint32_t state) const {
  const RolloverSpec& r = t_.rollovers[static_cast<std::size_t>(i)];
  if (r.spinner) {
    draw_spinner_blade(cr, r, static_cast<int>(state >> 8));
    if ((state & 16u) != 0 && !r.label.empty()) {
      draw_lit_insert(cr, r.centre + Vec2(0, r.radius + 0.017), 0.0095, 0.022, r.label,
                      font_px(l_, 0.012, 7));
    }
    return;
  }
  const Vec2 c = r.centre;
  const double flash = static_cast<double>(state & 15u) / kFlashLevels;
  const bool lit = (state & 16u) != 0, skill = (state & 32u) != 0;
  if (skill) {
    // The lit skill-shot lane, blinking.
    rounded_rect(cr, c.x() - 0.024, c.y() - 0.035, 0.048, r.radius + 0.068, 0.008);
    set(cr, kSkill, 0.35);
    cairo_fill(cr);
  }
  if (lit || flash > 0) {
    glow(cr, c, r.radius * 1.8, lit ? kAmber : Rgb{1, 1, 1}, lit ? 0.55 : 0.8 * flash);
    cairo_arc(cr, c.x(), c.y(), r.radius * 0.92, 0, 2 * kPi);
    cairo_set_line_width(cr, stroke_m(l_, 0.0022, 1.5));
    set(cr, lit ? shade(kAmber, 1.3) : Rgb{1, 1, 1}, lit ? 1.0 : flash);
    cairo_stroke(cr);
  }
  if (skill || lit || flash > 0) {
    // The button over the glow, as in the static layer.
    rollover_button(cr, c, r.radius);
  }
  if (lit && !r.label.empty()) {
    const Vec2 at = c + Vec2(0, r.radius + 0.017);
    draw_lit_insert(cr, at, 0.0095, 0.022, r.label, font_px(l_, 0.012, 7));
  }
}

// Seen from above, the blade (a plate hung from the axle across the lane) is as long along the
// lane as the cosine of its angle shows it; its painted face (amber, with a stripe) faces up
// for half a turn, its bare back (steel) for the other.
void TableArt::draw_spinner_blade(cairo_t* cr, const RolloverSpec& r, int step) const {
  const Vec2 c = r.centre;
  const double hw = spinner_half_width(r);
  const double a = kPi * step / kSpinnerSteps;
  const double len = r.radius * 0.95 * std::cos(a);  // signed: the face up when positive
  const double h = std::max(std::abs(len), 0.0012);
  const double y0 = len >= 0 ? c.y() - h : c.y();
  rounded_rect(cr, c.x() - hw, y0, 2 * hw, h, 0.0008);
  set(cr, len >= 0 ? Rgb{0.95, 0.62, 0.12} : Rgb{0.72, 0.74, 0.8});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.0008, 1));
  set(cr, Rgb{0.2, 0.12, 0.05}, 0.9);
  cairo_stroke(cr);
  if (len >= 0 && h > 0.003) {
    cairo_rectangle(cr, c.x() - hw * 0.7, y0 + h * 0.4, 1.4 * hw, h * 0.2);
    set(cr, Rgb{0.55, 0.07, 0.09});
    cairo_fill(cr);
  }
  cairo_move_to(cr, c.x() - hw - 0.0015, c.y());  // the axle over the blade
  cairo_line_to(cr, c.x() + hw + 0.0015, c.y());
  cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
  set(cr, kRail, 0.95);
  cairo_stroke(cr);
}

void TableArt::draw_lit_insert(cairo_t* cr, const Vec2& at, double radius, double glow_radius,
                               const std::string& text, double size) const {
  glow(cr, at, glow_radius, kAmber, 0.6);
  cairo_arc(cr, at.x(), at.y(), radius, 0, 2 * kPi);
  set(cr, shade(kAmber, 1.25));
  cairo_fill(cr);
  label(cr, text, at, size, Rgb{0.15, 0.07, 0.0});
}

void TableArt::draw_drop(cairo_t* cr, int i, std::uint32_t state) const {
  const DropTargetSpec& d = t_.drop_targets[static_cast<std::size_t>(i)];
  const Vec2 at = drop_insert_[static_cast<std::size_t>(i)];
  const std::string number = std::to_string(drop_number_[static_cast<std::size_t>(i)]);
  if ((state & 1u) == 0) {
    // Down: its insert is lit.
    draw_lit_insert(cr, at, 0.0085, 0.02, number, font_px(l_, 0.011, 7));
    return;
  }
  // Standing: a solid target with its face towards the playfield.
  const Vec2 along = (d.b - d.a).normalized();
  Vec2 n = perp(along);
  if (n.dot(at - (d.a + d.b) / 2) < 0) n = -n;
  const double half = d.thickness / 2;
  const Vec2 p0 = d.a - n * half, p1 = d.b - n * half, p2 = d.b + n * half, p3 = d.a + n * half;
  cairo_move_to(cr, p0.x() + 0.0015, p0.y() - 0.002);
  cairo_line_to(cr, p1.x() + 0.0015, p1.y() - 0.002);
  cairo_line_to(cr, p2.x() + 0.0015, p2.y() - 0.002);
  cairo_line_to(cr, p3.x() + 0.0015, p3.y() - 0.002);
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.5);
  cairo_fill(cr);
  cairo_move_to(cr, p0.x(), p0.y());
  cairo_line_to(cr, p1.x(), p1.y());
  cairo_line_to(cr, p2.x(), p2.y());
  cairo_line_to(cr, p3.x(), p3.y());
  cairo_close_path(cr);
  const Vec2 back = (d.a + d.b) / 2 - n * half, front = (d.a + d.b) / 2 + n * half;
  {
    const PatternPtr g(cairo_pattern_create_linear(back.x(), back.y(), front.x(), front.y()));
    cairo_pattern_add_color_stop_rgb(g.get(), 0, 0.75, 0.42, 0.02);
    cairo_pattern_add_color_stop_rgb(g.get(), 1, kDropFace.r, kDropFace.g, kDropFace.b);
    cairo_set_source(cr, g.get());
    cairo_fill_preserve(cr);
  }
  cairo_set_line_width(cr, stroke_m(l_, 0.0008, 1));
  set(cr, Rgb{0.35, 0.18, 0.0});
  cairo_stroke(cr);
  cairo_move_to(cr, p3.x(), p3.y());
  cairo_line_to(cr, p2.x(), p2.y());
  cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
  cairo_set_source_rgba(cr, 1, 1, 0.9, 0.9);
  cairo_stroke(cr);
  const double size = font_px(l_, d.thickness * 0.95, 6);
  if (d.thickness * l_.scale >= 8.5) {  // the number, where the target is wide enough
    label(cr, number, (d.a + d.b) / 2, size, Rgb{0.3, 0.12, 0.0});
  }
}

void TableArt::draw_sling_face(cairo_t* cr, int i, double level) const {
  if (level <= 0) return;
  const WallSpec& face =
      t_.walls[static_cast<std::size_t>(slings_[static_cast<std::size_t>(i)].wall)];
  polyline(cr, face.points);
  const double w = stroke_m(l_, std::max(face.thickness, 0.005), 2.4);
  cairo_set_line_width(cr, w + 0.012);
  cairo_set_source_rgba(cr, 1.0, 0.85, 0.4, 0.35 * level);
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, w + 0.005);
  cairo_set_source_rgba(cr, 1.0, 0.9, 0.5, 0.5 * level);
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, w);
  cairo_set_source_rgba(cr, 1.0, 1.0, 0.92, level);
  cairo_stroke(cr);
}

void TableArt::draw_bumper_flash(cairo_t* cr, int i, std::uint32_t state) const {
  const ObstacleSpec& o = t_.obstacles[static_cast<std::size_t>(i)];
  const double f = static_cast<double>(state & 15u) / kFlashLevels;
  const Vec2 c = o.centre;
  if ((state & 16u) != 0) {
    cairo_arc(cr, c.x(), c.y(), o.radius * (o.kick > 0 ? 1.22 : 1.0) + 0.004, 0, 2 * kPi);
    cairo_set_line_width(cr, stroke_m(l_, 0.003, 2.0));
    set(cr, kLit, 0.95);
    cairo_stroke(cr);
  }
  if (f <= 0) return;
  glow(cr, c, o.radius * (1.7 + 0.5 * (1 - f)), Rgb{1.0, 0.85, 0.45}, 0.75 * f);
  const double cap = o.radius * 0.74;
  cairo_arc(cr, c.x(), c.y(), cap, 0, 2 * kPi);
  cairo_set_source_rgba(cr, 1.0, 0.97, 0.8, 0.9 * f);
  cairo_fill(cr);
  star_path(cr, c, cap * 0.62, cap * 0.26, 5, kPi / 2);
  cairo_set_source_rgba(cr, 1.0, 0.55, 0.2, f);
  cairo_fill(cr);
}

void TableArt::draw_plunger(cairo_t* cr, double pull) const {
  const TableSpec& t = t_;
  const Vec2 lp = t.launcher.position;
  const double cx = lp.x(), lane = lane_x1_ - lane_x0_;
  const double tip_top = lp.y() - t.ball_radius - travel_ * pull;
  const double tip_h = 0.007, tip_w = std::min(0.026, lane * 0.7);
  const double base = 0.004;
  // The rod, the spring (compressed with the pull), the rubber tip.
  cairo_rectangle(cr, cx - 0.0025, 0, 0.005, tip_top - tip_h);
  set(cr, kRail);
  cairo_fill(cr);
  const double s0 = base, s1 = tip_top - tip_h;
  const int coils = 6;
  cairo_move_to(cr, cx - tip_w * 0.36, s0);
  for (int k = 0; k < coils; ++k) {
    const double y = s0 + (s1 - s0) * (k + 0.5) / coils;
    cairo_line_to(cr, cx + (k % 2 == 0 ? 1 : -1) * tip_w * 0.36, y);
  }
  cairo_line_to(cr, cx + tip_w * 0.36 * (coils % 2 == 0 ? -1 : 1), s1);
  cairo_set_line_width(cr, stroke_m(l_, 0.0018, 1.2));
  set(cr, Rgb{0.85, 0.78, 0.5});
  cairo_stroke(cr);
  rounded_rect(cr, cx - tip_w / 2, tip_top - tip_h, tip_w, tip_h, 0.002);
  set(cr, Rgb{0.55, 0.07, 0.09});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.0008, 1));
  cairo_set_source_rgba(cr, 1, 0.6, 0.6, 0.7);
  cairo_stroke(cr);
  cairo_rectangle(cr, lane_x0_ + 0.002, 0, lane - 0.004, base);
  set(cr, Rgb{0.3, 0.32, 0.38});
  cairo_fill(cr);
  // The power scale: its segments light up with the pull, green to red.
  const double half = lane * 0.3;
  const int lit = static_cast<int>(std::ceil(pull * 10 - 1e-9));
  for (int k = 0; k < lit; ++k) {
    const double y = lp.y() + t.ball_radius + 0.018 + 0.013 * k;
    const double u = k / 9.0;
    rounded_rect(cr, cx - half, y, 2 * half, 0.009, 0.002);
    cairo_set_source_rgb(cr, std::min(1.0, 0.2 + 1.6 * u), std::min(1.0, 1.9 * (1 - u) + 0.1),
                         0.15);
    cairo_fill(cr);
  }
  if (pull > 0) {
    char b[16];
    std::snprintf(b, sizeof b, "%d%%", static_cast<int>(std::lround(pull * 100)));
    label(cr, b, Vec2(cx, lp.y() + t.ball_radius + 0.018 + 0.13 + 0.012), font_px(l_, 0.0095, 7),
          kInk, true, 0.9);
  }
}

}  // namespace pinball::view
