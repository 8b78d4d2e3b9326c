// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The art of the ramps and orbits (docs/tables.md, [[ramp]] and [[orbit]]): a ramp drawn raised
// over the playfield (its drop shadow on the playfield, a translucent plastic surface, chrome
// rails), and the parts that change: the arrow insert at a ramp's entrance with its entrance
// flap, and the arrow inserts at an orbit's two rollovers, lit while the shot is lit
// (Game::shot_lit).
#include <cmath>
#include <vector>

#include "paint.hpp"
#include "table_art.hpp"
#include "table_art_shapes.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;
using namespace art;

namespace {

constexpr double kShadowX = 0.007, kShadowY = -0.009;  // the raised ramp's shadow (m)
constexpr double kArrow = 0.011;                       // an arrow insert's size (m)

// The lane's outline: the left rail's points, then the right rail's back.
std::vector<Vec2> lane_outline(const TableSpec& t, const RampSpec& r) {
  std::vector<Vec2> o = t.walls[static_cast<std::size_t>(r.left_rail)].points;
  const auto& right = t.walls[static_cast<std::size_t>(r.right_rail)].points;
  o.insert(o.end(), right.rbegin(), right.rend());
  return o;
}

// An arrow insert at `c` pointing along `u`.
void arrow_path(cairo_t* cr, const Vec2& c, const Vec2& u, double r) {
  const Vec2 v = perp(u);
  const double pts[][2] = {{1.35, 0},     {0.1, 1.15},  {0.1, 0.45}, {-1.2, 0.45},
                           {-1.2, -0.45}, {0.1, -0.45}, {0.1, -1.15}};
  for (std::size_t k = 0; k < std::size(pts); ++k) {
    path_to(cr, c + r * (pts[k][0] * u + pts[k][1] * v), k == 0);
  }
  cairo_close_path(cr);
}

}  // namespace

Vec2 TableArt::ramp_arrow(int i, Vec2& dir) const {
  const RampSpec& r = t_.ramps[static_cast<std::size_t>(i)];
  dir = (r.path[1] - r.path[0]).normalized();
  return r.path[0] - dir * (kArrow * 2.2);
}

Vec2 TableArt::orbit_arrow(int i, int end) const {
  const OrbitSpec& o = t_.orbits[static_cast<std::size_t>(i)];
  const RolloverSpec& r =
      t_.rollovers[static_cast<std::size_t>(end == 0 ? o.entry_rollover : o.exit_rollover)];
  return r.centre - Vec2(0, r.radius + kArrow * 1.8);
}

void TableArt::init_shots() {
  for (std::size_t i = 0; i < t_.ramps.size(); ++i) {
    Vec2 dir;
    const Vec2 a = ramp_arrow(static_cast<int>(i), dir);
    const RampSpec& r = t_.ramps[i];
    const double reach = r.width + r.rail_thickness;
    Vec2 lo = a.cwiseMin(r.path[0]) - Vec2(reach, reach);
    Vec2 hi = a.cwiseMax(r.path[0]) + Vec2(reach, reach);
    add_part(Kind::kShot, static_cast<int>(i), -1, lo, hi);
  }
  for (std::size_t i = 0; i < t_.orbits.size(); ++i) {
    const OrbitSpec& o = t_.orbits[i];
    if (o.entry_rollover < 0 || o.exit_rollover < 0) continue;
    for (int end = 0; end < 2; ++end) {
      const Vec2 a = orbit_arrow(static_cast<int>(i), end);
      const Vec2 d(kArrow * 1.6, kArrow * 1.6);
      add_part(Kind::kShot, static_cast<int>(t_.ramps.size() + 2 * i) + end, -1, a - d, a + d);
    }
  }
}

// A part's state: bit 0 lit; bit 1 (ramps) a ball at the entrance, the flap swung open.
std::uint32_t TableArt::shot_state(const Session& s, int index) const {
  const Game& g = s.game();
  const auto ramps = static_cast<int>(t_.ramps.size());
  const ShotRef e = index < ramps ? ShotRef{ShotRef::Kind::kRamp, index}
                                  : ShotRef{ShotRef::Kind::kOrbit, (index - ramps) / 2};
  std::uint32_t v = !s.attract() && g.shot_lit(e) ? 1 : 0;
  if (index < ramps) {
    const RampSpec& r = t_.ramps[static_cast<std::size_t>(index)];
    const RolloverSpec& in = t_.rollovers[static_cast<std::size_t>(r.entrance)];
    const World& w = g.world();
    for (int b = 0; b < w.ball_count(); ++b) {
      if ((w.ball_position(b) - in.centre).norm() < in.radius + t_.ball_radius) v |= 2;
    }
  }
  return v;
}

// The static layer: each ramp's shadow, plastic and rails (over the playfield and its rails).
void TableArt::paint_ramps(cairo_t* cr) const {
  for (const RampSpec& r : t_.ramps) {
    const std::vector<Vec2> outline = lane_outline(t_, r);
    cairo_save(cr);
    cairo_translate(cr, kShadowX, kShadowY);
    polyline(cr, outline);
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
    cairo_fill(cr);
    cairo_restore(cr);
    // The plastic: clear blue, brighter towards its top.
    polyline(cr, outline);
    cairo_close_path(cr);
    const Vec2 a = r.path.front(), b = r.path.back();
    const PatternPtr p(cairo_pattern_create_linear(a.x(), a.y(), b.x(), b.y()));
    cairo_pattern_add_color_stop_rgba(p.get(), 0, 0.45, 0.7, 1.0, 0.30);
    cairo_pattern_add_color_stop_rgba(p.get(), 0.5, 0.6, 0.85, 1.0, 0.45);
    cairo_pattern_add_color_stop_rgba(p.get(), 1, 0.45, 0.7, 1.0, 0.30);
    cairo_set_source(cr, p.get());
    cairo_fill(cr);
    // The rails: chrome, a little wider than the walls they are.
    for (const int w : {r.left_rail, r.right_rail}) {
      polyline(cr, t_.walls[static_cast<std::size_t>(w)].points);
      stroke_rail(cr, stroke_m(l_, std::max(r.rail_thickness, 0.004), 2.4), kRail, 0.8);
    }
  }
}

// A shot's part: a ramp's arrow and entrance flap, or one of an orbit's arrows.
void TableArt::draw_shot(cairo_t* cr, int index, std::uint32_t state) const {
  const auto ramps = static_cast<int>(t_.ramps.size());
  Vec2 at, dir(0, 1);
  if (index < ramps) {
    at = ramp_arrow(index, dir);
  } else {
    at = orbit_arrow((index - ramps) / 2, (index - ramps) % 2);
  }
  const bool lit = (state & 1u) != 0;
  if (lit) glow(cr, at, kArrow * 2.4, kAmber, 0.6);
  arrow_path(cr, at, dir, kArrow);
  set(cr, lit ? shade(kAmber, 1.25) : shade(kAmber, 0.22));
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.001, 1));
  set(cr, shade(kAmber, 0.5));
  cairo_stroke(cr);
  if (index >= ramps) return;
  // The entrance flap: a plate across the entrance, seen edge on when a ball swings it open.
  const RampSpec& r = t_.ramps[static_cast<std::size_t>(index)];
  if (!r.gate) return;
  const Vec2 n = perp(dir) * (r.width / 2);
  const Vec2 c = r.path[0];
  const double open = (state & 2u) != 0 ? 0.3 : 1.0;  // the flap's drawn width across the lane
  cairo_move_to(cr, c.x() - n.x(), c.y() - n.y());
  cairo_line_to(cr, c.x() + n.x() * (2 * open - 1), c.y() + n.y() * (2 * open - 1));
  cairo_set_line_width(cr, stroke_m(l_, 0.003, 1.5));
  set(cr, shade(kRail, 1.1), 0.9);
  cairo_stroke(cr);
}

}  // namespace pinball::view
