// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "effects.hpp"
#include "hud.hpp"
#include "paint.hpp"
#include "pinball/view/sound_cues.hpp"
#include "table_art.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;

namespace {

// A ball faster than this (m/s) draws a motion trail: as long as the way it covers in
// kTrailFrames frames at (speed - kTrailOnset), at most kTrailMax.
constexpr double kTrailSpeed = 2.0, kTrailOnset = 1.5, kTrailFrames = 1.6, kTrailMax = 0.09;

// The uneven capsule of a flipper: base circle r1 at the pivot, tip circle r2 at `length`
// along `angle`, joined by the two outer tangents.
void flipper_path(cairo_t* cr, const FlipperSpec& f, double angle, double grow = 0) {
  const double d = f.length, r1 = f.base_radius + grow, r2 = f.tip_radius + grow;
  const double c = std::clamp((r1 - r2) / d, -1.0, 1.0);
  const double theta = std::acos(c);  // tangent points sit at +-theta from the axis
  const Vec2 tip = f.pivot + d * Vec2(std::cos(angle), std::sin(angle));
  cairo_new_sub_path(cr);
  cairo_arc(cr, f.pivot.x(), f.pivot.y(), r1, angle + theta, angle + 2 * kPi - theta);
  cairo_arc(cr, tip.x(), tip.y(), r2, angle - theta, angle + theta);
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

// The art's flipper: a red rubber round the body (two fills: cheaper than a stroke), a
// chrome pivot.
void draw_rubber_flipper(cairo_t* cr, const Layout& l, const FlipperSpec& f, double angle) {
  const double band = stroke_m(l, 0.0024, 1.6);
  cairo_save(cr);
  cairo_translate(cr, 0.002, -0.003);
  flipper_path(cr, f, angle, band / 2);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.35);
  cairo_fill(cr);
  cairo_restore(cr);
  flipper_path(cr, f, angle, band / 2);
  cairo_set_source_rgb(cr, 0.78, 0.08, 0.12);
  cairo_fill(cr);
  flipper_path(cr, f, angle, -band / 2);
  set(cr, kFlipperColour);
  cairo_fill(cr);
  cairo_arc(cr, f.pivot.x(), f.pivot.y(), f.base_radius * 0.35, 0, 2 * kPi);
  cairo_set_source_rgb(cr, 0.8, 0.82, 0.88);
  cairo_fill(cr);
}

void draw_ball(cairo_t* cr, const Vec2& p, double r) {
  cairo_arc(cr, p.x() + 0.25 * r, p.y() - 0.35 * r, r * 1.02, 0, 2 * kPi);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.4);
  cairo_fill(cr);
  const PatternPtr g(
      cairo_pattern_create_radial(p.x() - 0.35 * r, p.y() + 0.4 * r, 0.1 * r, p.x(), p.y(), r));
  cairo_pattern_add_color_stop_rgb(g.get(), 0.0, 1.0, 1.0, 1.0);
  cairo_pattern_add_color_stop_rgb(g.get(), 0.45, 0.86, 0.88, 0.92);
  cairo_pattern_add_color_stop_rgb(g.get(), 1.0, 0.47, 0.5, 0.57);
  cairo_arc(cr, p.x(), p.y(), r, 0, 2 * kPi);
  cairo_set_source(cr, g.get());
  cairo_fill(cr);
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

bool touches(const std::vector<IntBox>& damage, const IntBox& b) {
  for (const IntBox& d : damage) {
    if (overlap(d, b)) return true;
  }
  return false;
}

// The tail of a fast ball's motion trail (model space); nothing for a slow ball.
std::optional<Vec2> trail_tail(const Session& s) {
  const World& w = s.game().world();
  if (!w.ball_in_play()) return std::nullopt;
  const Vec2 v = w.ball_velocity();
  const double speed = v.norm();
  if (!(speed > kTrailSpeed)) return std::nullopt;
  const double per_frame = std::clamp(s.speed(), 0.25, 4.0) / 60;
  const double len = std::min(kTrailMax, (speed - kTrailOnset) * per_frame * kTrailFrames);
  return w.ball_position() - v / speed * len;
}

// A fading, tapering streak from the ball back to `tail`, with a few ghosts of the ball on it.
void draw_trail(cairo_t* cr, const Vec2& p, const Vec2& tail, double r) {
  const Vec2 d = p - tail;
  const double len = d.norm();
  if (len <= 1e-9) return;
  const Vec2 n = perp(d / len);
  const Vec2 a = p + n * (0.9 * r), b = p - n * (0.9 * r);
  const Vec2 c = tail - n * (0.15 * r), e = tail + n * (0.15 * r);
  cairo_move_to(cr, a.x(), a.y());
  cairo_line_to(cr, e.x(), e.y());
  cairo_line_to(cr, c.x(), c.y());
  cairo_line_to(cr, b.x(), b.y());
  cairo_close_path(cr);
  {
    const PatternPtr g(cairo_pattern_create_linear(p.x(), p.y(), tail.x(), tail.y()));
    cairo_pattern_add_color_stop_rgba(g.get(), 0, 0.86, 0.9, 1.0, 0.5);
    cairo_pattern_add_color_stop_rgba(g.get(), 1, 0.6, 0.7, 1.0, 0);
    cairo_set_source(cr, g.get());
    cairo_fill(cr);
  }
  for (int k = 1; k <= 3; ++k) {
    const Vec2 q = p - d * (k / 4.0);
    cairo_arc(cr, q.x(), q.y(), r * (1 - 0.2 * k), 0, 2 * kPi);
    cairo_set_source_rgba(cr, 0.8, 0.84, 0.92, 0.22 * (1 - 0.25 * k));
    cairo_fill(cr);
  }
}

// ---- Static layer passes ------------------------------------------------------------------

// The letterbox and the HUD strip's and footer's backgrounds (the footer's keys: hud.cpp);
// the letterbox alone for a table-only frame.
void paint_frame(cairo_t* cr, const Layout& l, bool table_only) {
  set(cr, kLetterbox);
  cairo_paint(cr);
  if (table_only) return;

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
}

// The paper's tables: a dark field, the drain line, the launcher, the walls and arcs.
void paint_paper_field(cairo_t* cr, const Layout& l, const TableSpec& t) {
  // Playfield: a dark gradient inside the outline, with a faint vignette.
  model_space(cr, l);
  fill_field(cr, t.width, t.height, kFieldTop, kFieldBottom);
  {
    const PatternPtr v(cairo_pattern_create_radial(t.width / 2, t.height * 0.55, t.width * 0.2,
                                                   t.width / 2, t.height * 0.55, t.height * 0.7));
    cairo_pattern_add_color_stop_rgba(v.get(), 0, 0, 0, 0, 0);
    cairo_pattern_add_color_stop_rgba(v.get(), 1, 0, 0, 0, 0.35);
    cairo_rectangle(cr, 0, 0, t.width, t.height);
    cairo_set_source(cr, v.get());
    cairo_fill(cr);
  }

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
}

// The paper's tables: obstacles, their points, the table's name.
void paint_paper_obstacles(cairo_t* cr, const Layout& l, const TableSpec& t) {
  model_space(cr, l);
  // Obstacles: scoring targets glow pink; guard posts (no points) are grey.
  for (const ObstacleSpec& o : t.obstacles) {
    const bool scores = o.points > 0;
    const Rgb& c = scores ? kTarget : kPost;
    if (scores) {
      const PatternPtr halo(cairo_pattern_create_radial(o.centre.x(), o.centre.y(), o.radius,
                                                        o.centre.x(), o.centre.y(), o.radius * 2));
      cairo_pattern_add_color_stop_rgba(halo.get(), 0, c.r, c.g, c.b, 0.25);
      cairo_pattern_add_color_stop_rgba(halo.get(), 1, c.r, c.g, c.b, 0);
      cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius * 2, 0, 2 * kPi);
      cairo_set_source(cr, halo.get());
      cairo_fill(cr);
    }
    sphere(cr, o.centre, o.radius,
           Rgb{std::min(1.0, c.r + 0.2), std::min(1.0, c.g + 0.3), std::min(1.0, c.b + 0.25)},
           scores ? kTargetDark : Rgb{0.25, 0.28, 0.34});
    cairo_fill_preserve(cr);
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
}

// ---- Per-frame passes ----------------------------------------------------------------------

// Under the moving parts: the control region, the controller's grid, heat and the ball's cell.
void draw_overlay_under(cairo_t* cr, const Layout& l, const Session& s, const OverlayInfo& info) {
  const TableSpec& t = s.table();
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
}

// The paper's tables: obstacle flashes and the bonus group members struck this ball.
void draw_obstacle_effects(cairo_t* cr, const Layout& l, const Session& s) {
  const TableSpec& t = s.table();
  const Game& game = s.game();
  const World& world = game.world();
  model_space(cr, l);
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
      const PatternPtr glow(cairo_pattern_create_radial(o.centre.x(), o.centre.y(), 0, o.centre.x(),
                                                        o.centre.y(),
                                                        o.radius * (1.6 + 1.2 * (1 - f))));
      cairo_pattern_add_color_stop_rgba(glow.get(), 0, 1, 1, 0.85, 0.95 * f);
      cairo_pattern_add_color_stop_rgba(glow.get(), 0.55, kAccent.r, kAccent.g, kAccent.b, 0.6 * f);
      cairo_pattern_add_color_stop_rgba(glow.get(), 1, kAccent.r, kAccent.g, kAccent.b, 0);
      cairo_arc(cr, o.centre.x(), o.centre.y(), o.radius * (1.6 + 1.2 * (1 - f)), 0, 2 * kPi);
      cairo_set_source(cr, glow.get());
      cairo_fill(cr);
    }
  }
}

// Flippers at the angle the session draws them at: they swing over a few frames after each
// press, an agent's one-tick strike included, so every strike is seen.
void draw_flippers(cairo_t* cr, const Layout& l, const Session& s, bool rubber) {
  const TableSpec& t = s.table();
  model_space(cr, l);
  for (int side = 0; side < 2 && side < static_cast<int>(t.flippers.size()); ++side) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    if (rubber) {
      draw_rubber_flipper(cr, l, f, s.flipper_visual_angle(side));
    } else {
      draw_flipper(cr, l, f, s.flipper_visual_angle(side), 1.0);
    }
  }
}

// The ball: in play (with its trail when fast), or waiting in the lane (on the plunger).
void draw_ball_pass(cairo_t* cr, const Layout& l, const Session& s, const TableArt* art) {
  const TableSpec& t = s.table();
  const Game& game = s.game();
  const World& world = game.world();
  model_space(cr, l);
  if (world.has_ball()) {
    if (const auto tail = trail_tail(s))
      draw_trail(cr, world.ball_position(), *tail, t.ball_radius);
    draw_ball(cr, world.ball_position(), t.ball_radius);
    // Multiball: the other balls (a held one sits at its saucer's centre).
    for (int i = 1; i < world.ball_count(); ++i)
      draw_ball(cr, world.ball_position(i), t.ball_radius);
  } else if (game.waiting_for_launch()) {
    draw_ball(cr, art ? art->waiting_ball(s) : t.launcher.position, t.ball_radius);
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
}

// Popups rising from struck obstacles.
void draw_popups(cairo_t* cr, const Layout& l, const Session& s) {
  for (const Popup& p : s.popups()) {
    const double age = (s.wall_time() - p.born) / std::max(1e-6, p.until - p.born);
    const Vec2 at = l.to_px(p.at + Vec2(0, 0.01 + 0.04 * age));
    text(cr, p.text, at.x(), at.y(), font_px(l, 0.018, 10), kAccent, Align::kCentre, true,
         std::clamp(1.3 - age, 0.0, 1.0));
  }
}

// Sizes of the big messages' headline and detail lines.
double big_size(const Layout& l) {
  return font_px(l, 0.045, 18);
}

// A big message mid-table on a panel. "headline: detail" is two lines, the detail smaller;
// both shrink to fit the table's width.
void draw_big_message(cairo_t* cr, const Layout& l, const TableSpec& t, const std::string& msg,
                      double a, const TextZones& z, bool art) {
  std::string head = msg, detail;
  if (const auto colon = msg.find(": "); colon != std::string::npos) {
    head = upper(msg.substr(0, colon));
    detail = msg.substr(colon + 2);
  }
  const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * z.big_y));
  const double room = l.field.w * 0.9;
  const double size = fit_size(cr, head, big_size(l), room - big_size(l) * 1.2, true);
  const double dsize =
      detail.empty() ? 0 : fit_size(cr, detail, font_px(l, 0.018, 10), room - size * 1.2, true);
  const double tw = std::max(text_width(cr, head, size, true),
                             detail.empty() ? 0.0 : text_width(cr, detail, dsize, true));
  rounded_rect(cr, c.x() - tw / 2 - size * 0.6, c.y() - size * 1.1, tw + size * 1.2,
               size * 1.55 + dsize * 1.5, size * 0.3);
  if (art) {
    cairo_set_source_rgba(cr, 0.04, 0.03, 0.1, 0.82 * a);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 2);
    set(cr, kAccent, 0.7 * a);
    cairo_stroke(cr);
  } else {
    cairo_set_source_rgba(cr, 0.05, 0.05, 0.1, 0.75 * a);
    cairo_fill(cr);
  }
  text(cr, head, c.x(), c.y(), size, kAccent, Align::kCentre, true, a);
  if (!detail.empty()) {
    text(cr, detail, c.x(), c.y() + dsize * 1.45, dsize, kText, Align::kCentre, true, a);
  }
}

// Messages: small ones near the top of the table, big ones mid-table on a panel.
void draw_messages(cairo_t* cr, const Layout& l, const Session& s, const TextZones& z, bool art) {
  const TableSpec& t = s.table();
  for (const Message& m : s.messages()) {
    const double left = m.until - s.wall_time();
    const double a = std::clamp(left / 0.4, 0.0, 1.0);
    if (m.big) {
      draw_big_message(cr, l, t, m.text, a, z, art);
    } else {
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * z.small_y));
      const double size = fit_size(cr, m.text, font_px(l, 0.016, 9), l.field.w * 0.94, true);
      text(cr, m.text, c.x(), c.y(), size, kText, Align::kCentre, true, a);
    }
  }
}

bool bonus_showing(const Session& s) {
  return s.bonus_count().until > s.wall_time();
}

// The end-of-ball bonus counted up, one step per tick of its sound (sound_cues.cpp).
void draw_bonus_count(cairo_t* cr, const Layout& l, const Session& s, const TextZones& z) {
  if (!bonus_showing(s)) return;
  const Session::BonusCount& b = s.bonus_count();
  const TableSpec& t = s.table();
  const int n = bonus_ticks(static_cast<double>(b.base), b.multiplier);
  const double gap = bonus_tick_interval(n);
  const double age = s.wall_time() - b.born;
  // The first tick sounds at once, then one every `gap`.
  const int ticks = n <= 0 || gap <= 0 ? n : std::clamp(static_cast<int>(age / gap) + 1, 0, n);
  const long long shown = n > 0 ? std::llround(static_cast<double>(b.total) * ticks / n)
                                : static_cast<long long>(b.total);
  std::string head = "BONUS  " + grouped(b.base);
  if (b.multiplier > 1) head += "  \u00d7 " + std::to_string(b.multiplier);
  const std::string count = grouped(shown);
  const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * z.prompt_y));
  const double small = font_px(l, 0.018, 10), big = font_px(l, 0.04, 16);
  const double tw =
      std::max(text_width(cr, head, small, true), text_width(cr, "0" + count, big, true));
  const double a = std::clamp((b.until - s.wall_time()) / 0.3, 0.0, 1.0);
  rounded_rect(cr, c.x() - tw / 2 - small, c.y() - small * 1.9, tw + 2 * small,
               small * 1.6 + big * 1.45, small * 0.5);
  cairo_set_source_rgba(cr, 0.04, 0.03, 0.1, 0.85 * a);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 2);
  set(cr, kAccent, 0.7 * a);
  cairo_stroke(cr);
  text(cr, head, c.x(), c.y() - small * 0.5, small, kText, Align::kCentre, true, a);
  text(cr, count, c.x(), c.y() + big * 1.0, big, kAccent, Align::kCentre, true, a);
}

// Overlay text: the controller's last decision and its values.
void draw_overlay_text(cairo_t* cr, const Layout& l, const Session& s, const OverlayInfo& info) {
  const World& world = s.game().world();
  {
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
    // One line per value: its label (or `unnamed`) and the value in `format`.
    auto values = [&](const std::vector<double>& v, const std::vector<std::string>& labels,
                      const char* unnamed, const char* format) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        char b[96];
        std::snprintf(b, sizeof b, format, i < labels.size() ? labels[i].c_str() : unnamed, v[i]);
        line(b);
      }
    };
    values(info.values, info.value_labels, "value", "%s  %.3f");
    values(info.switch_probs, info.switch_labels, "map", "%s  p=%.2f");
  }
}

// The pause veil.

}  // namespace

Renderer::Renderer() = default;

Renderer::~Renderer() = default;

// The box a flipper's whole sweep stays in.
static PixelBox flipper_box(const Layout& l, const FlipperSpec& f) {
  Vec2 lo = f.pivot - Vec2(f.base_radius, f.base_radius);
  Vec2 hi = f.pivot + Vec2(f.base_radius, f.base_radius);
  const double a0 = std::min(f.rest_angle, f.up_angle), a1 = std::max(f.rest_angle, f.up_angle);
  for (int i = 0; i <= 32; ++i) {
    const double a = a0 + (a1 - a0) * i / 32.0;
    const Vec2 tip = f.pivot + f.length * Vec2(std::cos(a), std::sin(a));
    lo = lo.cwiseMin(tip - Vec2(f.tip_radius, f.tip_radius));
    hi = hi.cwiseMax(tip + Vec2(f.tip_radius, f.tip_radius));
  }
  return px_box(l, lo, hi, 0.005, 3);  // shadow offset, rim, antialiasing
}

// Where the texts go: the art's tables have their own places for them.
static TextZones zones_of(const TableArt* art) {
  return art ? TableArt::zones() : TextZones{};
}

double Renderer::next_change(const Session& s) const {
  return art_ ? art_->next_change(s) : std::numeric_limits<double>::max();
}

std::vector<PixelBox> Renderer::dynamic_boxes(const Session& s) const {
  const Layout& l = layout_;
  const TableSpec& t = s.table();
  const Game& game = s.game();
  const World& world = game.world();
  const TextZones z = zones_of(art_.get());
  std::vector<PixelBox> out;
  // A model-space box grown by `m` metres and `px` pixels.
  auto add = [&](Vec2 lo, Vec2 hi, double m, double px) {
    out.push_back(px_box(l, lo, hi, m, px));
  };
  const double r = t.ball_radius;
  if (world.has_ball()) {
    Vec2 lo = world.ball_position(), hi = lo;
    if (const auto tail = trail_tail(s)) lo = lo.cwiseMin(*tail), hi = hi.cwiseMax(*tail);
    add(lo - Vec2(r, r), hi + Vec2(r, r), 0.5 * r, 3);
    for (int i = 1; i < world.ball_count(); ++i) {
      const Vec2& p = world.ball_position(i);
      add(p - Vec2(r, r), p + Vec2(r, r), 0.5 * r, 3);
    }
  } else if (game.waiting_for_launch()) {
    // Waiting in the lane: on a plunger table anywhere the pull may take it.
    const Vec2 p = t.launcher.position;
    const double back = art_ ? art_->plunger_travel() : 0;
    add(p - Vec2(r, r + back), p + Vec2(r, r), 0.5 * r, 3);
  }
  if (!art_) {
    for (const ObstacleSpec& o : t.obstacles) {
      if (o.points <= 0) continue;
      const Vec2 e(o.radius * 2.9, o.radius * 2.9);
      add(o.centre - e, o.centre + e, 0.004, 3);
    }
  }
  const double popup_px = font_px(l, 0.018, 10);
  for (const Popup& p : s.popups()) {
    const double half = std::max(0.03, 3 * popup_px / l.scale);
    add(p.at + Vec2(-half, 0), p.at + Vec2(half, 0.05 + 1.5 * popup_px / l.scale), 0, 3);
  }
  const double band_l = l.field.x - 2, band_w = l.field.w + 4;
  const double size = font_px(l, 0.018, 10);
  const Vec2 prompt = l.to_px(Vec2(t.width / 2, t.height * z.prompt_y));
  if (game.game_over() || (game.waiting_for_launch() && s.person_playing())) {
    out.push_back(PixelBox{band_l, prompt.y() - size * 6, band_w, size * 8.5});
  }
  if (bonus_showing(s)) {
    const double big = font_px(l, 0.04, 16);
    out.push_back(PixelBox{band_l, prompt.y() - size * 2.5, band_w, size * 3 + big * 2});
  }
  if (effects::tilt_bob_showing(s)) out.push_back(effects::tilt_bob_box(l, t));
  for (const Message& m : s.messages()) {
    if (m.big) {
      const double big = big_size(l);
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * z.big_y));
      out.push_back(PixelBox{band_l, c.y() - big * 1.5, band_w, big * 3.0});
    } else {
      const double small = font_px(l, 0.016, 9);
      const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * z.small_y));
      out.push_back(PixelBox{band_l, c.y() - small * 1.6, band_w, small * 2.4});
    }
  }
  return out;
}

void Renderer::build_static(const Session& s, int w, int h) {
  static_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  static_w_ = w;
  static_h_ = h;
  static_gen_ = s.table_generation();
  ++static_builds_;
  const TableSpec& t = s.table();
  const Layout& l = layout_;
  CairoPtr owned(cairo_create(static_.get()));
  cairo_t* cr = owned.get();
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_BEST);
  paint_frame(cr, l, table_only_);
  footer_texts_.clear();
  static_footer_ = hud::footer_mode(s);
  static_table_only_ = table_only_;
  if (table_only_) hud_texts_.clear();  // none is drawn
  if (!table_only_) hud::draw_footer(cr, l, static_footer_, &footer_texts_);
  art_.reset();
  art_state_.clear();
  if (TableArt::wanted(t)) {
    art_ = std::make_unique<TableArt>(s, l, cr);
    art_->draw_static(cr);
  } else {
    paint_paper_field(cr, l, t);
    paint_paper_obstacles(cr, l, t);
  }
  owned.reset();  // done drawing: then the surface is flushed
  cairo_surface_flush(static_.get());
}

void Renderer::draw(cairo_surface_t* target, const Session& s, const FrameStats& stats) {
  const int w = cairo_image_surface_get_width(target);
  const int h = cairo_image_surface_get_height(target);
  const bool rebuilt = !static_ || w != static_w_ || h != static_h_ ||
                       s.table_generation() != static_gen_ ||
                       hud::footer_mode(s) != static_footer_ || table_only_ != static_table_only_;
  if (rebuilt) {
    layout_ = compute_layout(s.table(), w, h, table_only_);
    build_static(s, w, h);
  }
  const Layout& l = layout_;
  const TableSpec& t = s.table();
  const HudText hud = hud::hud_text(s, stats);
  frame_texts_.clear();
  // Incremental drawing: restore the static layer and redraw only where something was or is
  // now; overlays, help and the pause veil cover the table, so those frames are drawn whole.
  // A shaking table is drawn displaced: whole frames while it shakes, and the one after.
  const effects::Shift shift = effects::shake_pixels(l, s);
  const bool full_mode =
      s.overlay() || s.help() || s.paused() || hud::panel_showing(s) || !shift.none();
  const bool full = full_redraw_ || rebuilt || target != last_target_ || full_mode || prev_full_;
  std::vector<PixelBox> boxes = dynamic_boxes(s);
  std::vector<std::uint32_t> art_now;
  if (art_) art_->states(s, art_now);
  damage_.clear();
  bool hud_changed = !table_only_ && (full || !(hud == prev_hud_));
  if (full) {
    damage_.push_back(IntBox{0, 0, w, h});
  } else {
    for (const PixelBox& b : prev_boxes_) damage_.push_back(to_int(b, w, h));
    for (const PixelBox& b : boxes) damage_.push_back(to_int(b, w, h));
    // A flipper that moved since the last frame (its box holds the whole sweep).
    for (int side = 0; side < 2 && side < static_cast<int>(t.flippers.size()); ++side) {
      if (s.flipper_visual_angle(side) != prev_flipper_[side]) {
        damage_.push_back(to_int(flipper_box(l, t.flippers[static_cast<std::size_t>(side)]), w, h));
      }
    }
    // The art's parts whose state changed (a lamp lit, a target dropped, a blink).
    for (std::size_t k = 0; k < art_now.size(); ++k) {
      if (k >= art_state_.size() || art_now[k] != art_state_[k]) {
        damage_.push_back(to_int(art_->box(k), w, h));
      }
    }
    // The HUD is redrawn when its text changed or anything else reaches into it (the ball
    // at the very top of the table).
    if (!table_only_) {
      const IntBox hud_box =
          to_int(PixelBox{l.hud.x - 1, l.hud.y - 1, l.hud.w + 2, l.hud.h + 2}, w, h);
      for (const IntBox& b : damage_) hud_changed = hud_changed || overlap(b, hud_box);
      if (hud_changed) damage_.push_back(hud_box);
    }
    damage_ = merge(std::move(damage_));
    grow_to_whole_parts(t);
  }
  prev_hud_ = hud;
  prev_boxes_ = std::move(boxes);
  prev_full_ = full_mode;
  last_target_ = target;
  art_state_ = std::move(art_now);
  for (int side = 0; side < 2; ++side) prev_flipper_[side] = s.flipper_visual_angle(side);

  paint_over_static(target, s, hud, hud_changed, shift);
}

void Renderer::paint_over_static(cairo_surface_t* target, const Session& s, const HudText& hud,
                                 bool hud_changed, const effects::Shift& shift) {
  const Layout& l = layout_;
  CairoPtr owned(cairo_create(target));
  cairo_t* cr = owned.get();
  for (const IntBox& b : damage_) cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  cairo_clip(cr);
  cairo_set_source_surface(cr, static_.get(), 0, 0);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  const OverlayInfo info =
      s.overlay() && s.controller() ? s.controller()->overlay(s.game()) : OverlayInfo{};
  if (shift.none()) {
    draw_table(cr, s, info);
  } else {
    // The playfield (its margin and all that moves on it) drawn again, displaced, through a
    // second context on the target with a device offset: every pass below it, model_space()'s
    // identity matrix included, lands displaced. The HUD and footer stay where they are.
    owned.reset();
    cairo_surface_set_device_offset(target, shift.x, shift.y);
    CairoPtr moved(cairo_create(target));
    const double top = l.hud.y + l.hud.h, bottom = table_only_ ? l.height : l.footer.y;
    cairo_rectangle(moved.get(), l.content.x - shift.x, top - shift.y, l.content.w, bottom - top);
    cairo_clip(moved.get());
    cairo_set_source_surface(moved.get(), static_.get(), 0, 0);
    cairo_paint(moved.get());
    draw_table(moved.get(), s, info);
    moved.reset();
    cairo_surface_set_device_offset(target, 0, 0);
    owned.reset(cairo_create(target));
    cr = owned.get();
  }
  draw_texts(cr, s, hud, hud_changed, info);
  owned.reset();
  cairo_surface_flush(target);
}

void Renderer::grow_to_whole_parts(const TableSpec& t) {
  // A part or flipper the damage reaches is redrawn whole: drawn only in part, gradients and
  // antialiased edges come out a shade different from a full redraw's (pixman steps
  // gradients along each span, and the rasteriser's coverage depends on the clip).
  std::vector<IntBox> whole;
  for (const FlipperSpec& f : t.flippers) {
    whole.push_back(to_int(flipper_box(layout_, f), layout_.width, layout_.height));
  }
  for (std::size_t k = 0; art_ && k < art_->parts(); ++k) {
    whole.push_back(to_int(art_->box(k), layout_.width, layout_.height));
  }
  std::vector<bool> in(whole.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t k = 0; k < whole.size(); ++k) {
      if (in[k] || !touches(damage_, whole[k])) continue;
      in[k] = true;
      damage_.push_back(whole[k]);
      grew = true;
    }
    if (grew) damage_ = merge(std::move(damage_));
  }
}

void Renderer::draw_table(cairo_t* cr, const Session& s, const OverlayInfo& info) {
  const Layout& l = layout_;
  if (s.overlay()) draw_overlay_under(cr, l, s, info);
  if (art_) {
    // The parts in a damaged box (all of them in a whole frame), as their state shows them.
    model_space(cr, l);
    for (std::size_t k = 0; k < art_->parts(); ++k) {
      const IntBox b = to_int(art_->box(k), l.width, l.height);
      if (touches(damage_, b)) art_->draw_part(cr, k, art_state_[k]);
    }
  } else {
    draw_obstacle_effects(cr, l, s);
  }
  draw_flippers(cr, l, s, art_ != nullptr);
  draw_ball_pass(cr, l, s, art_.get());
  draw_popups(cr, l, s);
}

void Renderer::draw_texts(cairo_t* cr, const Session& s, const HudText& hud, bool hud_changed,
                          const OverlayInfo& info) {
  const Layout& l = layout_;
  const TextZones z = zones_of(art_.get());
  if (table_only_) return;  // the table alone: none of the texts below
  // The HUD only when its text changed (or the frame is whole).
  if (hud_changed) {
    hud_texts_.clear();
    hud::draw_hud(cr, l, hud, s, &hud_texts_);
  }
  // Paused, the messages wait (they would run into PAUSED, which takes their place).
  if (!s.paused()) draw_messages(cr, l, s, z, art_ != nullptr);
  if (!hud::panel_showing(s)) draw_bonus_count(cr, l, s, z);  // a versus panel covers it
  // Persistent prompts ("Space to launch", game over, whose turn), not while the bonus is
  // being counted where they go.
  if (!bonus_showing(s)) hud::draw_prompts(cr, l, s, z.prompt_y, &frame_texts_);
  effects::draw_tilt_bob(cr, l, s, &frame_texts_);
  if (s.overlay()) draw_overlay_text(cr, l, s, info);
  // The pause veil, versus results and initials entry, then the help panel, over everything.
  if (s.paused()) hud::draw_pause(cr, l, s, &frame_texts_);
  hud::draw_panels(cr, l, s, &frame_texts_);
  if (s.help()) hud::draw_help(cr, l, s, &frame_texts_);
}

std::vector<DrawnText> Renderer::texts() const {
  std::vector<DrawnText> all = footer_texts_;
  all.insert(all.end(), hud_texts_.begin(), hud_texts_.end());
  all.insert(all.end(), frame_texts_.begin(), frame_texts_.end());
  if (art_) all.insert(all.end(), art_->texts().begin(), art_->texts().end());
  return all;
}

}  // namespace pinball::view
