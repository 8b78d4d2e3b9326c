// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The playfield art's static layer (TableArt::draw_static's passes): the painted field, the
// beds under the toys, the shooter lane, the apron and its cards, rails, slingshots, bumpers,
// posts, rollover slots, drop target slots and the field's texts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "paint.hpp"
#include "pinball/view/key_bindings.hpp"
#include "table_art.hpp"
#include "table_art_shapes.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;
using namespace art;

void TableArt::paint_field(cairo_t* cr) const {
  const TableSpec& t = t_;
  fill_field(cr, t.width, t.height, kFieldHigh, kFieldLow);
  // Glows: magenta round the bumpers, teal behind the top lanes, blue over the flippers.
  Vec2 bump(0, 0), lanes(0, 0);
  int nb = 0, nl = 0;
  for (const ObstacleSpec& o : t.obstacles) {
    if (o.kick > 0) bump += o.centre, ++nb;
  }
  for (const RolloverSpec& r : t.rollovers) {
    if (!r.label.empty()) lanes += r.centre, ++nl;
  }
  if (nb > 0) glow(cr, bump / nb, 0.24, kNebula, 0.42);
  if (nl > 0) glow(cr, lanes / nl, 0.16, kLaneTeal, 0.30);
  glow(cr, Vec2(t.width * 0.46, 0.30), 0.24, Rgb{0.2, 0.35, 0.95}, 0.22);
  // A field of stars in the upper half (a fixed pattern).
  std::uint32_t seed = 0x9e3779b9u;
  auto next = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / 16777216.0;
  };
  for (int k = 0; k < 90; ++k) {
    const double x = 0.01 + next() * (t.width - 0.02), y = t.height * (0.42 + 0.58 * next());
    const double r = 0.0006 + 0.0014 * next(), a = 0.25 + 0.6 * next();
    cairo_arc(cr, x, y, std::max(r, 0.6 / l_.scale), 0, 2 * kPi);
    cairo_set_source_rgba(cr, 0.9, 0.92, 1.0, a);
    cairo_fill(cr);
  }
  // Faint guide lines of the art: chevrons up the middle, over the flippers.
  const double cx = (t.flippers[0].pivot.x() + t.flippers[1].pivot.x()) / 2;
  for (int k = 0; k < 3; ++k) {
    const double y = t.flippers[0].pivot.y() + 0.14 + 0.035 * k;
    cairo_move_to(cr, cx - 0.03, y - 0.018);
    cairo_line_to(cr, cx, y);
    cairo_line_to(cr, cx + 0.03, y - 0.018);
    cairo_set_line_width(cr, 0.006);
    cairo_set_source_rgba(cr, 0.35, 0.55, 1.0, 0.14 + 0.05 * k);
    cairo_stroke(cr);
  }
}

void TableArt::paint_corners(cairo_t* cr) const {
  // Outside the outline arc (a wide arc with no thickness: the top of the table): cabinet.
  for (const ArcSpec& a : t_.arcs) {
    if (a.thickness > 0 || a.radius < 0.3 * t_.width) continue;
    cairo_save(cr);
    cairo_rectangle(cr, 0, a.centre.y(), t_.width, t_.height - a.centre.y());
    cairo_clip(cr);
    cairo_rectangle(cr, -0.01, a.centre.y(), t_.width + 0.02, t_.height + 0.01 - a.centre.y());
    cairo_new_sub_path(cr);
    cairo_arc(cr, a.centre.x(), a.centre.y(), a.radius, 0, 2 * kPi);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    set(cr, kCabinet);
    cairo_fill(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
    cairo_restore(cr);
  }
}

void TableArt::paint_beds(cairo_t* cr) const {
  const TableSpec& t = t_;
  // Top lanes: a painted strip down each labelled lane.
  for (const RolloverSpec& r : t.rollovers) {
    if (r.label.empty()) continue;
    rounded_rect(cr, r.centre.x() - 0.025, r.centre.y() - 0.036, 0.05, r.radius + 0.07, 0.008);
    set(cr, kLaneTeal, 0.22);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
    set(cr, kLaneTeal, 0.5);
    cairo_stroke(cr);
  }
  // In- and outlanes: a strip with a chevron pointing down the lane.
  for (const RolloverSpec& r : t.rollovers) {
    if (!r.label.empty() || r.ramp >= 0) continue;  // (a ramp's sensors are hidden)
    const double w = r.radius * 2.6;
    rounded_rect(cr, r.centre.x() - w / 2, r.centre.y() - 0.05, w, 0.1, w / 2);
    cairo_set_source_rgba(cr, 0.25, 0.45, 1.0, 0.16);
    cairo_fill(cr);
    for (int k = 0; k < 2; ++k) {
      const double y = r.centre.y() - r.radius - 0.012 - 0.014 * k;
      cairo_move_to(cr, r.centre.x() - w * 0.32, y + 0.007);
      cairo_line_to(cr, r.centre.x(), y);
      cairo_line_to(cr, r.centre.x() + w * 0.32, y + 0.007);
    }
    cairo_set_line_width(cr, stroke_m(l_, 0.0025, 1.2));
    cairo_set_source_rgba(cr, 0.55, 0.75, 1.0, 0.45);
    cairo_stroke(cr);
  }
  // A starburst under each pop bumper.
  for (const ObstacleSpec& o : t.obstacles) {
    if (o.kick <= 0) continue;
    star_path(cr, o.centre, o.radius * 2.1, o.radius * 1.25, 10, kPi / 2);
    set(cr, kBumperSkirt, 0.22);
    cairo_fill(cr);
  }
  // A panel behind each bank of drop targets.
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i) {
    if (drop_number_[i] != 1) continue;
    Vec2 lo = drop_insert_[i], hi = drop_insert_[i];
    for (std::size_t j = 0; j < t.drop_targets.size(); ++j) {
      if (t.drop_targets[j].member.group != t.drop_targets[i].member.group) continue;
      for (const Vec2& p : {t.drop_targets[j].a, t.drop_targets[j].b, drop_insert_[j]}) {
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      }
    }
    lo -= Vec2(0.012, 0.014);
    hi += Vec2(0.014, 0.014);
    rounded_rect(cr, lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y(), 0.01);
    cairo_set_source_rgba(cr, 0.95, 0.35, 0.1, 0.2);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
    cairo_set_source_rgba(cr, 1.0, 0.55, 0.2, 0.5);
    cairo_stroke(cr);
  }
  // A band through the multiplier inserts, in order.
  std::vector<std::pair<int, Vec2>> mult;
  for (const auto& [lamp, multiplier] : lamps_.multipliers) {
    mult.emplace_back(multiplier, t.lamps[static_cast<std::size_t>(lamp)].centre);
  }
  std::sort(mult.begin(), mult.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  if (mult.size() >= 2) {
    cairo_move_to(cr, mult[0].second.x(), mult[0].second.y());
    for (std::size_t k = 1; k < mult.size(); ++k) {
      cairo_line_to(cr, mult[k].second.x(), mult[k].second.y());
    }
    cairo_set_line_width(cr, 0.04);
    cairo_set_source_rgba(cr, 0.55, 0.32, 0.02, 0.45);
    cairo_stroke_preserve(cr);
    cairo_set_line_width(cr, 0.032);
    cairo_set_source_rgba(cr, 0.12, 0.07, 0.02, 0.7);
    cairo_stroke(cr);
  }
}

void TableArt::paint_shooter_lane(cairo_t* cr) const {
  const TableSpec& t = t_;
  const Vec2 lp = t.launcher.position;
  const double x0 = lane_x0_, x1 = lane_x1_;
  double top = lp.y();
  for (const WallSpec& w : t.walls) {
    for (const Vec2& p : w.points) {
      if (std::abs(p.x() - x0) < 1e-9) top = std::max(top, p.y());
    }
  }
  cairo_rectangle(cr, x0, 0, x1 - x0, top);
  {
    const PatternPtr g(cairo_pattern_create_linear(x0, 0, x1, 0));
    cairo_pattern_add_color_stop_rgb(g.get(), 0, 0.05, 0.06, 0.12);
    cairo_pattern_add_color_stop_rgb(g.get(), 0.5, 0.09, 0.10, 0.19);
    cairo_pattern_add_color_stop_rgb(g.get(), 1, 0.05, 0.06, 0.12);
    cairo_set_source(cr, g.get());
    cairo_fill(cr);
  }
  // Chevrons up the lane, and the plunger's power scale (lit while pulling: draw_plunger).
  const double cx = (x0 + x1) / 2, half = (x1 - x0) * 0.3;
  for (double y = lp.y() + 0.24; y < top - 0.04; y += 0.05) {
    cairo_move_to(cr, cx - half, y - 0.012);
    cairo_line_to(cr, cx, y);
    cairo_line_to(cr, cx + half, y - 0.012);
  }
  cairo_set_line_width(cr, stroke_m(l_, 0.003, 1.2));
  cairo_set_source_rgba(cr, 0.4, 0.9, 0.75, 0.25);
  cairo_stroke(cr);
  if (!plunger_) return;
  for (int k = 0; k < 10; ++k) {
    const double y = lp.y() + t.ball_radius + 0.018 + 0.013 * k;
    rounded_rect(cr, cx - half, y, 2 * half, 0.009, 0.002);
  }
  cairo_set_source_rgba(cr, 0.5, 0.6, 0.8, 0.16);
  cairo_fill(cr);
}

void TableArt::paint_apron(cairo_t* cr) const {
  const TableSpec& t = t_;
  const FlipperSpec& fl = t.flippers[0];
  const FlipperSpec& fr = t.flippers[1];
  // The apron's top edge runs a little under each flipper at rest, from the side walls to
  // under the tips, and leaves the middle open to the drain.
  auto under = [](const FlipperSpec& f, double along, double radius) {
    const double c = std::cos(f.rest_angle), sn = std::sin(f.rest_angle);
    const double flip = c >= 0 ? 1 : -1;  // the normal that points up the table: (-sin, cos)
    const double gap = radius + 0.013;
    return Vec2(f.pivot.x() + along * c + flip * sn * gap,
                f.pivot.y() + along * sn - flip * c * gap);
  };
  const Vec2 lb = under(fl, 0, fl.base_radius), lt = under(fl, fl.length, fl.tip_radius);
  const Vec2 rb = under(fr, 0, fr.base_radius), rt = under(fr, fr.length, fr.tip_radius);
  const double right = lane_x0_ > t.width / 2 ? lane_x0_ : t.width;
  const double floor_y = std::max(t.drain_y + 0.006, 0.024);
  cairo_move_to(cr, 0, 0);
  cairo_line_to(cr, 0, lb.y());
  cairo_line_to(cr, lb.x(), lb.y());
  cairo_line_to(cr, lt.x(), lt.y());
  cairo_line_to(cr, lt.x(), floor_y + 0.008);
  cairo_curve_to(cr, lt.x(), floor_y + 0.002, lt.x() + 0.002, floor_y, lt.x() + 0.008, floor_y);
  cairo_line_to(cr, rt.x() - 0.008, floor_y);
  cairo_curve_to(cr, rt.x() - 0.002, floor_y, rt.x(), floor_y + 0.002, rt.x(), floor_y + 0.008);
  cairo_line_to(cr, rt.x(), rt.y());
  cairo_line_to(cr, rb.x(), rb.y());
  cairo_line_to(cr, right, rb.y());
  cairo_line_to(cr, right, 0);
  cairo_close_path(cr);
  {
    const PatternPtr g(cairo_pattern_create_linear(0, lb.y(), 0, 0));
    cairo_pattern_add_color_stop_rgb(g.get(), 0, kApron.r + 0.05, kApron.g + 0.05, kApron.b + 0.06);
    cairo_pattern_add_color_stop_rgb(g.get(), 1, kApron.r, kApron.g, kApron.b);
    cairo_set_source(cr, g.get());
    cairo_fill_preserve(cr);
  }
  cairo_set_line_width(cr, stroke_m(l_, 0.003, 1.6));
  set(cr, kApronRim, 0.9);
  cairo_stroke(cr);
  // The drain: a dark slot in the apron between the flippers.
  const double dx0 = lt.x() + 0.002, dx1 = rt.x() - 0.002;
  rounded_rect(cr, dx0, 0.004, dx1 - dx0, floor_y - 0.008, 0.008);
  set(cr, Rgb{0.01, 0.01, 0.02});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.0015, 1));
  set(cr, kApronRim, 0.5);
  cairo_stroke(cr);
  apron_top_ = lb.y();
  apron_gap0_ = lt.x();
  apron_gap1_ = rt.x();
  paint_apron_texts(cr, lb.y(), lt.x(), rt.x());
}

void TableArt::paint_apron_texts(cairo_t* cr, double top, double left_end,
                                 double right_start) const {
  const TableSpec& t = t_;
  const double right = lane_x0_ > t.width / 2 ? lane_x0_ : t.width;
  const double pad = 0.011;
  // Text is measured in pixels, not in the model space the caller draws in.
  cairo_save(cr);
  cairo_identity_matrix(cr);
  // Left: the table's name and the rule card, left-aligned; right: how to play.
  const double name_size = fit_size(cr, paint::upper(t.name), font_px(l_, 0.024, 10),
                                    (left_end - 2 * pad) * l_.scale * 0.75, true);
  text_at(cr, paint::upper(t.name), Vec2(pad, top - 0.022), name_size, kInk, Align::kLeft, 0.9,
          "apron");
  std::vector<std::string> rules;
  for (const BonusSpec& b : t.bonuses) {
    std::string line = paint::upper(b.group) + "  " + grouped(b.points);
    if (b.multiplier > 0) line += " + " + std::to_string(b.multiplier) + "X";
    if (b.extra_ball) line += " + EXTRA BALL";
    rules.push_back(line);
  }
  if (!t.rules.skill_shot.empty()) rules.push_back("SKILL SHOT  " + grouped(t.rules.skill_points));
  std::vector<std::string> keys = apron_lines(plunger_, t.nudge.enabled());
  if (t.rules.ball_save > 0) {
    keys.push_back("BALL SAVE " + std::to_string(std::lround(t.rules.ball_save)) + " S");
  }
  // A card of lines under the name's height; a line too long for its wing even at the
  // smallest size is left out. Lines are 0.0155 m apart, or further where the smallest text
  // is taller than that (a small window): a line never runs into the one above it, and the
  // lines that no longer fit above the apron's foot are left out.
  const double small = font_px(l_, 0.0095, 7);
  auto extents = [&](double size) {
    select_font(cr, size, true);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    return fe;
  };
  const double px0 = l_.to_px(Vec2(0, 0)).y();  // pixel row of model y = 0; y up is px down
  auto base_px = [&](double y, double size) { return px0 - y * l_.scale + size * 0.36; };
  const double name_bottom = base_px(top - 0.022, name_size) + extents(name_size).descent;
  auto card = [&](const std::vector<std::string>& lines, double x, double room_m, Align align,
                  const Rgb& c, double alpha, double above_px) {
    const double room = room_m * l_.scale;
    double y = top - 0.048;
    for (const std::string& line : lines) {
      const double size = fit_size(cr, line, small, room, true);
      if (text_width(cr, line, size, true) > room) continue;
      const cairo_font_extents_t fe = extents(size);
      // Its top below the bottom of the line above it.
      y = std::min(y, (px0 + size * 0.36 - fe.ascent - above_px) / l_.scale);
      if (y < 0.01) break;
      text_at(cr, line, Vec2(x, y), size, c, align, alpha, "apron");
      above_px = base_px(y, size) + fe.descent;
      y -= 0.0155;
    }
  };
  card(rules, pad, left_end - 2 * pad, Align::kLeft, kAmber, 0.85, name_bottom);
  card(keys, right - pad, right - right_start - 2 * pad, Align::kRight, kInk, 0.75,
       -std::numeric_limits<double>::infinity());
  cairo_restore(cr);
}

void TableArt::paint_rails(cairo_t* cr) const {
  const TableSpec& t = t_;
  const Vec2 lp = t.launcher.position;
  for (std::size_t i = 0; i < t.walls.size(); ++i) {
    const WallSpec& w = t.walls[i];
    if (w.points.size() < 2 || w.kick > 0 || sling_frame_[i] || w.ramp >= 0) continue;
    if (w.one_way) {
      polyline(cr, w.points);
      const double dash[] = {0.006, 0.005};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_set_line_width(cr, stroke_m(l_, 0.002, 1.6));
      cairo_set_source_rgba(cr, 0.39, 0.9, 0.75, 0.9);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      continue;
    }
    // Each segment, but not the shooter lane's floor: the plunger stands there.
    const double width = stroke_m(l_, std::max(w.thickness, 0.0035), 2.2);
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      const Vec2 a = w.points[k], b = w.points[k + 1];
      const bool lane_floor =
          plunger_ && a.y() < lp.y() && b.y() < lp.y() && std::min(a.x(), b.x()) >= lane_x0_ - 1e-9;
      if (lane_floor) continue;
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
      stroke_rail(cr, width, kRail, 0.55);
    }
  }
  for (const ArcSpec& a : t.arcs) {
    arc_path(cr, a);
    stroke_rail(cr, stroke_m(l_, std::max(a.thickness, 0.004), 2.4), kRail, 0.55);
  }
}

void TableArt::paint_slings(cairo_t* cr) const {
  for (const Sling& sl : slings_) {
    const WallSpec& face = t_.walls[static_cast<std::size_t>(sl.wall)];
    if (!sl.shape.empty()) {
      // The plastic: a gradient from the frame's corner to the kicking face.
      polyline(cr, sl.shape);
      cairo_close_path(cr);
      Vec2 corner = sl.shape[1];
      const Vec2 mid = (face.points.front() + face.points.back()) / 2;
      {
        const PatternPtr g(cairo_pattern_create_linear(corner.x(), corner.y(), mid.x(), mid.y()));
        cairo_pattern_add_color_stop_rgb(g.get(), 0, kSlingLow.r, kSlingLow.g, kSlingLow.b);
        cairo_pattern_add_color_stop_rgb(g.get(), 1, kSlingHigh.r, kSlingHigh.g, kSlingHigh.b);
        cairo_set_source(cr, g.get());
        cairo_fill_preserve(cr);
      }
      cairo_set_line_width(cr, stroke_m(l_, 0.0014, 1));
      cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
      cairo_stroke(cr);
      // The rubber round the frame.
      polyline(cr, sl.shape);
      stroke_rail(cr, stroke_m(l_, 0.005, 2.2), kRubber, 0.3);
    }
    polyline(cr, face.points);
    stroke_rail(cr, stroke_m(l_, std::max(face.thickness, 0.005), 2.4), kRubber, 0.35);
  }
}

void TableArt::paint_bumper(cairo_t* cr, const ObstacleSpec& o) const {
  const Vec2 c = o.centre;
  const double r = o.radius;
  cairo_arc(cr, c.x() + 0.002, c.y() - 0.003, r * 1.22, 0, 2 * kPi);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
  cairo_fill(cr);
  if (o.kick > 0) {
    // The skirt, the white body, the cap with its star.
    cairo_arc(cr, c.x(), c.y(), r * 1.22, 0, 2 * kPi);
    set(cr, shade(kBumperSkirt, 0.8));
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
    set(cr, shade(kBumperSkirt, 0.45));
    cairo_stroke(cr);
  }
  sphere(cr, c, r, Rgb{1, 1, 1}, Rgb{0.62, 0.64, 0.72});
  cairo_fill(cr);
  const double cap = r * 0.74;
  sphere(cr, c, cap, Rgb{1.0, 0.5, 0.55}, shade(kBumperCap, 0.7));
  cairo_fill(cr);
  star_path(cr, c, cap * 0.62, cap * 0.26, 5, kPi / 2);
  cairo_set_source_rgba(cr, 1, 0.95, 0.85, 0.85);
  cairo_fill(cr);
}

void TableArt::paint_post(cairo_t* cr, const ObstacleSpec& o) const {
  const Vec2 c = o.centre;
  const double r = std::max(o.radius, 2.5 / l_.scale);
  cairo_arc(cr, c.x(), c.y(), r, 0, 2 * kPi);
  set(cr, kRubber);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.001, 1));
  cairo_set_source_rgba(cr, 1, 1, 1, 0.35);
  cairo_stroke(cr);
  cairo_arc(cr, c.x(), c.y(), r * 0.4, 0, 2 * kPi);
  set(cr, kRail);
  cairo_fill(cr);
}

void TableArt::paint_rollover(cairo_t* cr, int i) const {
  const RolloverSpec& r = t_.rollovers[static_cast<std::size_t>(i)];
  const Vec2 c = r.centre;
  if (r.spinner) {
    paint_spinner_frame(cr, r);
    if (!r.label.empty())
      paint_insert(cr, c + Vec2(0, r.radius + 0.017), 0.0095, r.label, font_px(l_, 0.012, 7));
    return;
  }
  // The slot in the playfield, the wire button in it.
  cairo_arc(cr, c.x(), c.y(), r.radius, 0, 2 * kPi);
  set(cr, Rgb{0.02, 0.02, 0.05});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
  set(cr, kRail, 0.7);
  cairo_stroke(cr);
  rollover_button(cr, c, r.radius);
  if (r.label.empty()) return;
  paint_insert(cr, c + Vec2(0, r.radius + 0.017), 0.0095, r.label, font_px(l_, 0.012, 7));
}

// A spinner's frame: the shadowed slot under the blade, the two brackets and the axle across
// the lane (the blade, which turns, is a part: draw_spinner_blade).
void TableArt::paint_spinner_frame(cairo_t* cr, const RolloverSpec& r) const {
  const Vec2 c = r.centre;
  const double hw = spinner_half_width(r);
  rounded_rect(cr, c.x() - hw, c.y() - r.radius, 2 * hw, 2 * r.radius, 0.002);
  set(cr, Rgb{0.02, 0.02, 0.05}, 0.75);
  cairo_fill(cr);
  for (int side = -1; side <= 1; side += 2) {
    rounded_rect(cr, c.x() + side * (hw + 0.0015) - 0.0015, c.y() - 0.004, 0.003, 0.008, 0.001);
    set(cr, kRail);
    cairo_fill(cr);
  }
  cairo_move_to(cr, c.x() - hw - 0.0015, c.y());
  cairo_line_to(cr, c.x() + hw + 0.0015, c.y());
  cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
  set(cr, kRail, 0.9);
  cairo_stroke(cr);
}

// A saucer (a scoop, a kickout hole): a dark hole sunk in the playfield with a metal rim.
void TableArt::paint_saucer(cairo_t* cr, const SaucerSpec& sc) const {
  const Vec2 c = sc.centre;
  const double hole = std::max(sc.radius, t_.ball_radius * 1.15);
  const double rim = hole + std::max(0.003, t_.ball_radius * 0.3);
  cairo_arc(cr, c.x(), c.y(), rim, 0, 2 * kPi);
  {
    const PatternPtr g(
        cairo_pattern_create_linear(c.x() - rim, c.y() + rim, c.x() + rim, c.y() - rim));
    cairo_pattern_add_color_stop_rgb(g.get(), 0, 0.92, 0.93, 0.97);
    cairo_pattern_add_color_stop_rgb(g.get(), 1, 0.38, 0.4, 0.46);
    cairo_set_source(cr, g.get());
    cairo_fill(cr);
  }
  cairo_arc(cr, c.x(), c.y(), hole, 0, 2 * kPi);
  {
    const PatternPtr g(
        cairo_pattern_create_radial(c.x(), c.y() - hole * 0.2, 0, c.x(), c.y(), hole));
    cairo_pattern_add_color_stop_rgb(g.get(), 0, 0.0, 0.0, 0.0);
    cairo_pattern_add_color_stop_rgb(g.get(), 0.7, 0.03, 0.03, 0.05);
    cairo_pattern_add_color_stop_rgb(g.get(), 1, 0.12, 0.12, 0.16);
    cairo_set_source(cr, g.get());
    cairo_fill(cr);
  }
  if (sc.name.empty()) return;
  label(cr, paint::upper(sc.name), c - Vec2(0, rim + 0.009), font_px(l_, 0.0095, 7),
        shade(kAmber, 0.85), true, 0.9);
}

void TableArt::paint_insert(cairo_t* cr, const Vec2& at, double radius, const std::string& text,
                            double size) const {
  cairo_arc(cr, at.x(), at.y(), radius, 0, 2 * kPi);
  set(cr, shade(kAmber, 0.22));
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.001, 1));
  set(cr, shade(kAmber, 0.5));
  cairo_stroke(cr);
  label(cr, text, at, size, shade(kAmber, 0.65));
}

void TableArt::paint_drop_slot(cairo_t* cr, int i) const {
  const DropTargetSpec& d = t_.drop_targets[static_cast<std::size_t>(i)];
  cairo_move_to(cr, d.a.x(), d.a.y());
  cairo_line_to(cr, d.b.x(), d.b.y());
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_set_line_width(cr, d.thickness + 0.002);
  set(cr, Rgb{0.01, 0.01, 0.02});
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, std::max(0.0006, 1 / l_.scale));
  set(cr, shade(kDropFace, 0.35));
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  paint_insert(cr, drop_insert_[static_cast<std::size_t>(i)], 0.0085,
               std::to_string(drop_number_[static_cast<std::size_t>(i)]), font_px(l_, 0.011, 7));
}

void TableArt::paint_texts(cairo_t* cr) const {
  const TableSpec& t = t_;
  if (!lamps_.skill_lamps.empty()) {
    double x = 0, y = 1e9, r = 0;
    for (int i : lamps_.skill_lamps) {
      const LampSpec& lp = t.lamps[static_cast<std::size_t>(i)];
      x += lp.centre.x();
      y = std::min(y, lp.centre.y());
      r = std::max(r, lamp_reach(lp));
    }
    x /= static_cast<double>(lamps_.skill_lamps.size());
    label(cr, "SKILL SHOT", Vec2(x, y - r - 0.011), font_px(l_, 0.0105, 7), kSkill, true, 0.7);
  }
  double x = 0, y = 1e9, r = 0;
  int n = 0;
  for (const auto& [lamp, multiplier] : lamps_.multipliers) {
    const LampSpec& lp = t.lamps[static_cast<std::size_t>(lamp)];
    x += lp.centre.x();
    y = std::min(y, lp.centre.y());
    r = std::max(r, lp.radius);
    ++n;
  }
  if (n > 0) {
    label(cr, "BONUS MULTIPLIER", Vec2(x / n, y - r - 0.012), font_px(l_, 0.0105, 7), kAmber, true,
          0.75);
  }
}

}  // namespace pinball::view
