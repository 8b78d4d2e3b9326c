// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "effects.hpp"

#include <algorithm>
#include <cmath>

#include "paint.hpp"
#include "pinball/view/palette.hpp"

namespace pinball::view::effects {

namespace {
using namespace palette;
// The panel's place and size on the table (fractions of its width and height; metres).
constexpr double kBobX = 0.5, kBobY = 0.61, kPanelW = 0.15, kPanelH = 0.14;
constexpr double kString = 0.062, kBobRadius = 0.0085, kRingRadius = 0.019;
}  // namespace

Shift shake_pixels(const Layout& l, const Session& s) {
  const Vec2 m = s.shake();
  return Shift{static_cast<int>(std::lround(m.x() * l.scale)),
               static_cast<int>(std::lround(-m.y() * l.scale))};
}

bool tilt_bob_showing(const Session& s) {
  return s.tilt_bob() != Session::TiltBob::Level::kNone;
}

PixelBox tilt_bob_box(const Layout& l, const TableSpec& t) {
  const Vec2 c(t.width * kBobX, t.height * kBobY);
  return paint::px_box(l, c - Vec2(kPanelW / 2, kPanelH / 2), c + Vec2(kPanelW / 2, kPanelH / 2),
                       0.002, 3);
}

void draw_tilt_bob(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log) {
  using Level = Session::TiltBob::Level;
  const Level level = s.tilt_bob();
  if (level == Level::kNone) return;
  const TableSpec& t = s.table();
  const Vec2 c(t.width * kBobX, t.height * kBobY);
  cairo_save(cr);
  paint::model_space(cr, l);
  // The panel.
  paint::rounded_rect(cr, c.x() - kPanelW / 2, c.y() - kPanelH / 2, kPanelW, kPanelH, 0.01);
  cairo_set_source_rgba(cr, 0.05, 0.02, 0.04, 0.96);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, paint::stroke_m(l, 0.0015, 1.2));
  paint::set(cr, kAlert, 0.85);
  cairo_stroke(cr);
  // The bob hangs from a pivot at the top of the panel into the ring it touches on a tilt.
  const Vec2 pivot = c + Vec2(0, kPanelH / 2 - 0.012);
  const double a = s.tilt_bob_angle();
  const Vec2 bob = pivot + kString * Vec2(std::sin(a), -std::cos(a));
  const Vec2 ring = pivot + Vec2(0, -kString);
  cairo_arc(cr, ring.x(), ring.y(), kRingRadius, 0, 2 * kPi);
  cairo_set_line_width(cr, paint::stroke_m(l, 0.0022, 1.5));
  paint::set(cr, level == Level::kTilt ? kAlert : kRail);
  cairo_stroke(cr);
  cairo_move_to(cr, pivot.x(), pivot.y());
  cairo_line_to(cr, bob.x(), bob.y());
  cairo_set_line_width(cr, paint::stroke_m(l, 0.001, 1.0));
  paint::set(cr, kRail);
  cairo_stroke(cr);
  // A plumb bob: a brass cone pointing down the string, its tip at `bob`.
  const Vec2 down = (bob - pivot).normalized(), across(-down.y(), down.x());
  const Vec2 top = bob - down * (2.2 * kBobRadius);
  cairo_move_to(cr, bob.x(), bob.y());
  cairo_line_to(cr, top.x() + across.x() * kBobRadius, top.y() + across.y() * kBobRadius);
  cairo_line_to(cr, top.x() - across.x() * kBobRadius, top.y() - across.y() * kBobRadius);
  cairo_close_path(cr);
  paint::set(cr, kAmber);
  cairo_fill(cr);
  cairo_restore(cr);
  // The word, under the ring.
  const char* word = level == Level::kTilt     ? "TILT"
                     : level == Level::kDanger ? "DANGER"
                                               : "WARNING";
  const double size = paint::font_px(l, 0.022, 12);
  const Vec2 at = l.to_px(c + Vec2(0, -kPanelH / 2 + 0.008));
  const double w = paint::text(cr, word, at.x(), at.y(), size, kAlert, paint::Align::kCentre, true);
  if (log) {
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    log->push_back(DrawnText{word,
                             PixelBox{std::round(at.x() - w / 2), std::round(at.y()) - fe.ascent, w,
                                      fe.ascent + fe.descent},
                             tilt_bob_box(l, t), "tilt", size});
  }
}

}  // namespace pinball::view::effects
