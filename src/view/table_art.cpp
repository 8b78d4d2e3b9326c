// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "table_art.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "paint.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;

namespace {

// Blinks: the lit skill lane blinks at 4 Hz; waiting for the launch, the skill lamps chase.
constexpr double kBlinkHalf = 0.125;  // s on, s off
constexpr double kChaseStep = 0.25;   // s per chase step
constexpr int kFlashLevels = 8;       // flashes are drawn in this many steps
constexpr int kPullLevels = 48;       // the plunger's pull, in steps

double luminance(const Rgb& c) {
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}

int flash_level(double f) {
  return std::clamp(static_cast<int>(std::ceil(f * kFlashLevels)), 0, kFlashLevels);
}

void star_path(cairo_t* cr, const Vec2& c, double r_out, double r_in, int points, double turn) {
  for (int k = 0; k < 2 * points; ++k) {
    const double a = turn + kPi * k / points;
    const double r = k % 2 == 0 ? r_out : r_in;
    const Vec2 p = c + r * Vec2(std::cos(a), std::sin(a));
    if (k == 0) {
      cairo_move_to(cr, p.x(), p.y());
    } else {
      cairo_line_to(cr, p.x(), p.y());
    }
  }
  cairo_close_path(cr);
}

// A lamp's outline (model space).
void lamp_path(cairo_t* cr, const LampSpec& s) {
  const Vec2 c = s.centre;
  const double r = s.radius;
  const Vec2 u(std::cos(s.angle), std::sin(s.angle)), v = perp(u);
  auto at = [&](double a, double b) {
    const Vec2 p = c + r * (a * u + b * v);
    return p;
  };
  if (s.shape == "arrow") {
    const double pts[][2] = {{1.35, 0},     {0.1, 1.15},  {0.1, 0.45}, {-1.2, 0.45},
                             {-1.2, -0.45}, {0.1, -0.45}, {0.1, -1.15}};
    for (std::size_t k = 0; k < std::size(pts); ++k) {
      const Vec2 p = at(pts[k][0], pts[k][1]);
      if (k == 0) {
        cairo_move_to(cr, p.x(), p.y());
      } else {
        cairo_line_to(cr, p.x(), p.y());
      }
    }
    cairo_close_path(cr);
  } else if (s.shape == "triangle") {
    for (int k = 0; k < 3; ++k) {
      const double a = s.angle + 2 * kPi * k / 3;
      const Vec2 p = c + 1.3 * r * Vec2(std::cos(a), std::sin(a));
      if (k == 0) {
        cairo_move_to(cr, p.x(), p.y());
      } else {
        cairo_line_to(cr, p.x(), p.y());
      }
    }
    cairo_close_path(cr);
  } else if (s.shape == "rect") {
    rounded_rect(cr, c.x() - 1.3 * r, c.y() - 0.6 * r, 2.6 * r, 1.2 * r, 0.25 * r);
  } else {
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.x(), c.y(), r, 0, 2 * kPi);
  }
}

// How far a lamp's shape reaches from its centre.
double lamp_reach(const LampSpec& s) {
  return s.radius * (s.shape == "circle" ? 1.0 : 1.4);
}

// A stroked path three times: shadow, body, highlight (a chrome rail or a rubber).
void stroke_rail(cairo_t* cr, double w, const Rgb& body, double highlight) {
  cairo_save(cr);
  cairo_translate(cr, 0.0012, -0.0018);
  cairo_set_line_width(cr, w * 1.15);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
  cairo_stroke_preserve(cr);
  cairo_restore(cr);
  cairo_set_line_width(cr, w);
  set(cr, body);
  cairo_stroke_preserve(cr);
  cairo_save(cr);
  cairo_translate(cr, -0.25 * w, 0.25 * w);
  cairo_set_line_width(cr, w * 0.32);
  cairo_set_source_rgba(cr, 1, 1, 1, highlight);
  cairo_stroke(cr);
  cairo_restore(cr);
  cairo_new_path(cr);
}

bool near(const Vec2& a, const Vec2& b) {
  return (a - b).norm() < 1e-6;
}

}  // namespace

bool TableArt::wanted(const TableSpec& t) {
  if (!t.drop_targets.empty() || !t.rollovers.empty() || !t.lamps.empty()) return true;
  for (const WallSpec& w : t.walls) {
    if (w.kick > 0) return true;
  }
  for (const ObstacleSpec& o : t.obstacles) {
    if (o.kick > 0) return true;
  }
  return false;
}

TextZones TableArt::zones() {
  // Between the flippers and the multiplier inserts; between the drop targets' height and the
  // bumpers; under the top of the arc.
  return TextZones{0.31, 0.545, 0.94};
}

void TableArt::add_part(Kind kind, int index, int body, Vec2 lo, Vec2 hi, double margin_px) {
  parts_.push_back(Part{kind, index, body, px_box(l_, lo, hi, 0, margin_px)});
}

namespace {
// The index of the body made from spec element `index` of `kind`, or -1.
int body_of(const std::vector<Body>& bodies, Body::Kind kind, int index) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].kind == kind && bodies[b].index == index) return static_cast<int>(b);
  }
  return -1;
}
}  // namespace

TableArt::TableArt(const Session& s, const Layout& l, cairo_t* cr) : t_(s.table()), l_(l) {
  const auto& bodies = s.game().world().bodies();
  init_kickers(bodies);
  init_drops();
  init_rollovers();
  init_lamps(cr);
  init_lane();
}

// Slingshots (a kicking wall and the frame wall that shares both its ends) and bumpers.
void TableArt::init_kickers(const std::vector<Body>& bodies) {
  const TableSpec& t = t_;
  sling_frame_.assign(t.walls.size(), false);
  for (std::size_t i = 0; i < t.walls.size(); ++i) {
    const WallSpec& w = t.walls[i];
    if (w.kick <= 0 || w.points.size() < 2) continue;
    Sling sl{static_cast<int>(i), {}};
    for (std::size_t j = 0; j < t.walls.size() && sl.shape.empty(); ++j) {
      const WallSpec& f = t.walls[j];
      if (j == i || f.kick > 0 || f.points.size() < 3) continue;
      const bool joins =
          (near(f.points.front(), w.points.front()) && near(f.points.back(), w.points.back())) ||
          (near(f.points.front(), w.points.back()) && near(f.points.back(), w.points.front()));
      if (!joins) continue;
      sl.shape = f.points;
      sling_frame_[j] = true;
    }
    slings_.push_back(sl);
    Vec2 lo = w.points[0], hi = w.points[0];
    for (const Vec2& p : w.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    add_part(Kind::kSling, static_cast<int>(slings_.size()) - 1,
             body_of(bodies, Body::Kind::kWall, static_cast<int>(i)), lo - Vec2(0.014, 0.014),
             hi + Vec2(0.014, 0.014));
  }
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) {
    const ObstacleSpec& o = t.obstacles[i];
    if (o.points <= 0 && o.kick <= 0) continue;  // posts never change
    const Vec2 e(o.radius * 2.3, o.radius * 2.3);
    add_part(Kind::kBumper, static_cast<int>(i),
             body_of(bodies, Body::Kind::kObstacle, static_cast<int>(i)), o.centre - e,
             o.centre + e);
  }
}

// Drop targets, numbered within their bank, each with an insert in front of it.
void TableArt::init_drops() {
  const TableSpec& t = t_;
  drop_number_.assign(t.drop_targets.size(), 1);
  drop_insert_.assign(t.drop_targets.size(), Vec2(0, 0));
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i) {
    const DropTargetSpec& d = t.drop_targets[i];
    int n = 1;
    for (std::size_t j = 0; j < i; ++j) n += t.drop_targets[j].group == d.group ? 1 : 0;
    drop_number_[i] = n;
    const Vec2 mid = (d.a + d.b) / 2, along = (d.b - d.a).normalized();
    Vec2 normal = perp(along);
    if (normal.dot(Vec2(t.width / 2, t.height / 2) - mid) < 0) normal = -normal;
    drop_insert_[i] = mid + normal * (d.thickness / 2 + 0.016);
    const double half = d.thickness / 2 + 0.002;
    Vec2 lo = d.a.cwiseMin(d.b) - Vec2(half, half), hi = d.a.cwiseMax(d.b) + Vec2(half, half);
    lo = lo.cwiseMin(drop_insert_[i] - Vec2(0.021, 0.021));
    hi = hi.cwiseMax(drop_insert_[i] + Vec2(0.021, 0.021));
    add_part(Kind::kDrop, static_cast<int>(i), -1, lo, hi);
  }
}

// Rollovers: the button, its label's insert above it, the skill lane's strip round it.
void TableArt::init_rollovers() {
  const TableSpec& t = t_;
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    const RolloverSpec& r = t.rollovers[i];
    Vec2 lo = r.centre - Vec2(r.radius * 1.8, r.radius * 1.8);
    Vec2 hi = r.centre + Vec2(r.radius * 1.8, r.radius * 1.8);
    if (!r.label.empty()) {
      lo = lo.cwiseMin(r.centre + Vec2(-0.026, -0.036));
      hi = hi.cwiseMax(r.centre + Vec2(0.026, r.radius + 0.041));
    }
    add_part(Kind::kRollover, static_cast<int>(i), -1, lo, hi);
  }
}

// Lamps: colour, where the label goes, what they show.
void TableArt::init_lamps(cairo_t* cr) {
  const TableSpec& t = t_;
  skill_of_lamp_.assign(t.lamps.size(), -1);
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const LampSpec& lp = t.lamps[i];
    lamp_colour_.push_back(parse_colour(lp.colour, Rgb{1.0, 0.8, 0.2}));
    const double size = font_px(l_, lp.radius * (lp.shape == "rect" ? 0.75 : 0.8), 7);
    const double room = l_.scale * lp.radius * (lp.shape == "rect" ? 2.4 : 1.75);
    const bool below = !lp.label.empty() && text_width(cr, lp.label, size, true) > room;
    lamp_label_below_.push_back(below);
    if (lp.shows.rfind("skill:", 0) == 0) {
      skill_lamps_.push_back(static_cast<int>(i));
      for (std::size_t k = 0; k < t.rollovers.size(); ++k) {
        if (t.rollovers[k].name == lp.shows.substr(6)) skill_of_lamp_[i] = static_cast<int>(k);
      }
    }
    if (lp.shows == "ball_save") save_lamp_ = static_cast<int>(i);
    const double reach = lamp_reach(lp) * 2.4;
    Vec2 lo = lp.centre - Vec2(reach, reach), hi = lp.centre + Vec2(reach, reach);
    if (below) {
      const double w = text_width(cr, lp.label, font_px(l_, 0.0095, 7), true) / l_.scale;
      lo = lo.cwiseMin(lp.centre - Vec2(w / 2 + 0.004, lamp_reach(lp) + 0.03));
      hi = hi.cwiseMax(lp.centre + Vec2(w / 2 + 0.004, 0));
    }
    add_part(Kind::kLamp, static_cast<int>(i), -1, lo, hi);
  }
}

// The shooter lane: between the nearest wall points either side of the launcher.
void TableArt::init_lane() {
  const TableSpec& t = t_;
  plunger_ = t.launcher.min_speed < t.launcher.speed;
  const Vec2 lp = t.launcher.position;
  lane_x0_ = 0;
  lane_x1_ = t.width;
  for (const WallSpec& w : t.walls) {
    for (const Vec2& p : w.points) {
      if (p.y() > lp.y() + 0.2) continue;
      if (p.x() < lp.x() - t.ball_radius && p.x() > lane_x0_) lane_x0_ = p.x();
      if (p.x() > lp.x() + t.ball_radius && p.x() < lane_x1_) lane_x1_ = p.x();
    }
  }
  travel_ = std::clamp(lp.y() - t.ball_radius - 0.018, 0.0, 0.018);
  if (plunger_) {
    add_part(Kind::kPlunger, 0, -1, Vec2(lane_x0_, 0),
             Vec2(lane_x1_, lp.y() + t.ball_radius + 0.175), 2);
  }
}

// ---- State ------------------------------------------------------------------------------

double TableArt::pull_state(const Session& s) const {
  if (!plunger_) return 0;
  return std::round(s.plunger_pull() * kPullLevels) / kPullLevels;
}

Vec2 TableArt::waiting_ball(const Session& s) const {
  const Vec2 dir(std::cos(t_.launcher.direction), std::sin(t_.launcher.direction));
  return t_.launcher.position - dir * (travel_ * pull_state(s));
}

std::uint32_t TableArt::lamp_state(const Session& s, int i) const {
  const Game& g = s.game();
  const double now = s.wall_time();
  const bool blink_on = static_cast<long long>(std::floor(now / kBlinkHalf)) % 2 == 0;
  const int skill = skill_of_lamp_[static_cast<std::size_t>(i)];
  if (skill >= 0) {
    if (g.skill_lane() >= 0) return g.lamp_lit(i) && blink_on ? 1 : 0;
    if (g.waiting_for_launch() && !skill_lamps_.empty()) {
      // Waiting for the plunge: the skill lamps chase, to say there is a skill shot.
      const long long step = static_cast<long long>(std::floor(now / kChaseStep));
      const auto n = static_cast<long long>(skill_lamps_.size());
      return skill_lamps_[static_cast<std::size_t>(step % n)] == i ? 1 : 0;
    }
    return 0;
  }
  if (i == save_lamp_ && g.lamp_lit(i)) {
    // The ball saver's last two seconds: the lamp blinks.
    const double left = t_.rules.ball_save - g.world().ball_time();
    return left > 2 || blink_on ? 1 : 0;
  }
  return g.lamp_lit(i) ? 1 : 0;
}

void TableArt::states(const Session& s, std::vector<std::uint32_t>& out) const {
  out.assign(parts_.size(), 0);
  const Game& g = s.game();
  const World& w = g.world();
  const auto& bodies = w.bodies();
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Part& p = parts_[k];
    std::uint32_t v = 0;
    switch (p.kind) {
      case Kind::kLamp:
        v = lamp_state(s, p.index);
        break;
      case Kind::kRollover: {
        v = static_cast<std::uint32_t>(flash_level(s.rollover_flash(p.index)));
        if (g.rollover_lit(p.index)) v |= 16;
        const bool blink_on =
            static_cast<long long>(std::floor(s.wall_time() / kBlinkHalf)) % 2 == 0;
        if (g.skill_lane() == p.index && blink_on) v |= 32;
        break;
      }
      case Kind::kDrop:
        v = p.index < w.drop_target_count() && w.drop_target_up(p.index) ? 1 : 0;
        break;
      case Kind::kSling:
        v = static_cast<std::uint32_t>(flash_level(s.flash(p.body)));
        break;
      case Kind::kBumper: {
        v = static_cast<std::uint32_t>(flash_level(s.flash(p.body)));
        if (p.body >= 0) {
          const Body& b = bodies[static_cast<std::size_t>(p.body)];
          const int bit = g.composite_bit(p.body);
          if (b.group >= 0 && bit >= 0) {
            int shift = 0;
            for (int gi = 0; gi < b.group; ++gi) shift += g.group_size(gi);
            if ((g.group_progress(b.group) >> (bit - shift)) & 1u) v |= 16;
          }
        }
        break;
      }
      case Kind::kPlunger:
        v = static_cast<std::uint32_t>(std::lround(pull_state(s) * kPullLevels));
        break;
    }
    out[k] = v;
  }
}

double TableArt::next_change(const Session& s) const {
  constexpr double kNever = std::numeric_limits<double>::max();
  if (s.paused()) return kNever;
  const Game& g = s.game();
  const double now = s.wall_time();
  double period = 0;
  if (!skill_lamps_.empty() && g.waiting_for_launch()) period = kChaseStep;
  if (g.skill_lane() >= 0 || (save_lamp_ >= 0 && g.lamp_lit(save_lamp_))) period = kBlinkHalf;
  if (period <= 0) return kNever;
  return (std::floor(now / period) + 1) * period;
}

// ---- Static layer -------------------------------------------------------------------------

void TableArt::draw_static(cairo_t* cr) const {
  texts_.clear();
  cairo_save(cr);
  model_space(cr, l_);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  paint_field(cr);
  paint_beds(cr);
  paint_shooter_lane(cr);
  paint_apron(cr);
  paint_corners(cr);
  for (std::size_t i = 0; i < t_.lamps.size(); ++i) draw_lamp(cr, static_cast<int>(i), false);
  for (std::size_t i = 0; i < t_.rollovers.size(); ++i) paint_rollover(cr, static_cast<int>(i));
  for (std::size_t i = 0; i < t_.drop_targets.size(); ++i) paint_drop_slot(cr, static_cast<int>(i));
  paint_rails(cr);
  paint_slings(cr);
  for (const ObstacleSpec& o : t_.obstacles) {
    if (o.points > 0 || o.kick > 0) {
      paint_bumper(cr, o);
    } else {
      paint_post(cr, o);
    }
  }
  paint_texts(cr);
  cairo_restore(cr);
}

void TableArt::label(cairo_t* cr, const std::string& s, const Vec2& at, double size, const Rgb& c,
                     bool bold, double alpha) const {
  text_at(cr, s, at, size, c, Align::kCentre, alpha, nullptr, bold);
}

void TableArt::text_at(cairo_t* cr, const std::string& s, const Vec2& at, double size, const Rgb& c,
                       Align align, double alpha, const char* where, bool bold) const {
  cairo_save(cr);
  cairo_identity_matrix(cr);
  const Vec2 p = l_.to_px(at);
  const double base = p.y() + size * 0.36;
  if (where != nullptr) {
    select_font(cr, size, bold);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    const double w = text_width(cr, s, size, bold);
    const double x =
        align == Align::kLeft ? p.x() : (align == Align::kRight ? p.x() - w : p.x() - w / 2);
    texts_.push_back(DrawnText{
        s, PixelBox{x, base - fe.ascent, w, fe.ascent + fe.descent},
        PixelBox{0, 0, static_cast<double>(l_.width), static_cast<double>(l_.height)}, where});
  }
  text(cr, s, p.x(), base, size, c, align, bold, alpha);
  cairo_new_path(cr);  // show_text leaves a current point; the next arc must not join it
  cairo_restore(cr);
}

void TableArt::paint_field(cairo_t* cr) const {
  const TableSpec& t = t_;
  cairo_pattern_t* g = cairo_pattern_create_linear(0, t.height, 0, 0);
  cairo_pattern_add_color_stop_rgb(g, 0, kFieldHigh.r, kFieldHigh.g, kFieldHigh.b);
  cairo_pattern_add_color_stop_rgb(g, 1, kFieldLow.r, kFieldLow.g, kFieldLow.b);
  cairo_rectangle(cr, 0, 0, t.width, t.height);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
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
    if (!r.label.empty()) continue;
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
      if (t.drop_targets[j].group != t.drop_targets[i].group) continue;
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
  for (const LampSpec& lp : t.lamps) {
    if (lp.shows.rfind("multiplier:", 0) == 0) {
      mult.emplace_back(std::atoi(lp.shows.c_str() + 11), lp.centre);
    }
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
  cairo_pattern_t* g = cairo_pattern_create_linear(x0, 0, x1, 0);
  cairo_pattern_add_color_stop_rgb(g, 0, 0.05, 0.06, 0.12);
  cairo_pattern_add_color_stop_rgb(g, 0.5, 0.09, 0.10, 0.19);
  cairo_pattern_add_color_stop_rgb(g, 1, 0.05, 0.06, 0.12);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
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
  cairo_pattern_t* g = cairo_pattern_create_linear(0, lb.y(), 0, 0);
  cairo_pattern_add_color_stop_rgb(g, 0, kApron.r + 0.05, kApron.g + 0.05, kApron.b + 0.06);
  cairo_pattern_add_color_stop_rgb(g, 1, kApron.r, kApron.g, kApron.b);
  cairo_set_source(cr, g);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(g);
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
  const double name_size = fit_size(cr, upper(t.name), font_px(l_, 0.024, 10),
                                    (left_end - 2 * pad) * l_.scale * 0.75, true);
  text_at(cr, upper(t.name), Vec2(pad, top - 0.022), name_size, kInk, Align::kLeft, 0.9, "apron");
  std::vector<std::string> rules;
  for (const BonusSpec& b : t.bonuses) {
    std::string line = upper(b.group) + "  " + grouped(b.points);
    if (b.multiplier > 0) line += " + " + std::to_string(b.multiplier) + "X";
    if (b.extra_ball) line += " + EXTRA BALL";
    rules.push_back(line);
  }
  if (!t.rules.skill_shot.empty()) rules.push_back("SKILL SHOT  " + grouped(t.rules.skill_points));
  std::vector<std::string> keys;
  if (plunger_) keys.push_back("HOLD SPACE: PLUNGE");
  if (t.nudge.speed > 0) keys.push_back("NUDGE  X  .  \u2191");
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
    if (w.points.size() < 2 || w.kick > 0 || sling_frame_[i]) continue;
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
      cairo_pattern_t* g = cairo_pattern_create_linear(corner.x(), corner.y(), mid.x(), mid.y());
      cairo_pattern_add_color_stop_rgb(g, 0, kSlingLow.r, kSlingLow.g, kSlingLow.b);
      cairo_pattern_add_color_stop_rgb(g, 1, kSlingHigh.r, kSlingHigh.g, kSlingHigh.b);
      cairo_set_source(cr, g);
      cairo_fill_preserve(cr);
      cairo_pattern_destroy(g);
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
  cairo_pattern_t* body =
      cairo_pattern_create_radial(c.x() - 0.3 * r, c.y() + 0.3 * r, 0.1 * r, c.x(), c.y(), r);
  cairo_pattern_add_color_stop_rgb(body, 0, 1, 1, 1);
  cairo_pattern_add_color_stop_rgb(body, 1, 0.62, 0.64, 0.72);
  cairo_arc(cr, c.x(), c.y(), r, 0, 2 * kPi);
  cairo_set_source(cr, body);
  cairo_fill(cr);
  cairo_pattern_destroy(body);
  const double cap = r * 0.74;
  cairo_pattern_t* g = cairo_pattern_create_radial(c.x() - 0.3 * cap, c.y() + 0.3 * cap, 0.1 * cap,
                                                   c.x(), c.y(), cap);
  cairo_pattern_add_color_stop_rgb(g, 0, 1.0, 0.5, 0.55);
  cairo_pattern_add_color_stop_rgb(g, 1, shade(kBumperCap, 0.7).r, shade(kBumperCap, 0.7).g,
                                   shade(kBumperCap, 0.7).b);
  cairo_arc(cr, c.x(), c.y(), cap, 0, 2 * kPi);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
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
  // The slot in the playfield, the wire button in it.
  cairo_arc(cr, c.x(), c.y(), r.radius, 0, 2 * kPi);
  set(cr, Rgb{0.02, 0.02, 0.05});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.0012, 1));
  set(cr, kRail, 0.7);
  cairo_stroke(cr);
  cairo_pattern_t* g = cairo_pattern_create_radial(c.x() - 0.2 * r.radius, c.y() + 0.2 * r.radius,
                                                   0.05 * r.radius, c.x(), c.y(), 0.6 * r.radius);
  cairo_pattern_add_color_stop_rgb(g, 0, 1, 1, 1);
  cairo_pattern_add_color_stop_rgb(g, 1, 0.5, 0.53, 0.6);
  cairo_arc(cr, c.x(), c.y(), 0.6 * r.radius, 0, 2 * kPi);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
  if (r.label.empty()) return;
  const Vec2 at = c + Vec2(0, r.radius + 0.017);
  cairo_arc(cr, at.x(), at.y(), 0.0095, 0, 2 * kPi);
  set(cr, shade(kAmber, 0.22));
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.001, 1));
  set(cr, shade(kAmber, 0.5));
  cairo_stroke(cr);
  label(cr, r.label, at, font_px(l_, 0.012, 7), shade(kAmber, 0.65));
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
  const Vec2 at = drop_insert_[static_cast<std::size_t>(i)];
  cairo_arc(cr, at.x(), at.y(), 0.0085, 0, 2 * kPi);
  set(cr, shade(kAmber, 0.22));
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, stroke_m(l_, 0.001, 1));
  set(cr, shade(kAmber, 0.5));
  cairo_stroke(cr);
  label(cr, std::to_string(drop_number_[static_cast<std::size_t>(i)]), at, font_px(l_, 0.011, 7),
        shade(kAmber, 0.65));
}

void TableArt::paint_texts(cairo_t* cr) const {
  const TableSpec& t = t_;
  if (!skill_lamps_.empty()) {
    double x = 0, y = 1e9, r = 0;
    for (int i : skill_lamps_) {
      const LampSpec& lp = t.lamps[static_cast<std::size_t>(i)];
      x += lp.centre.x();
      y = std::min(y, lp.centre.y());
      r = std::max(r, lamp_reach(lp));
    }
    x /= static_cast<double>(skill_lamps_.size());
    label(cr, "SKILL SHOT", Vec2(x, y - r - 0.011), font_px(l_, 0.0105, 7), kSkill, true, 0.7);
  }
  double x = 0, y = 1e9, r = 0;
  int n = 0;
  for (const LampSpec& lp : t.lamps) {
    if (lp.shows.rfind("multiplier:", 0) != 0) continue;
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

// ---- Lamps and parts ----------------------------------------------------------------------

void TableArt::draw_lamp(cairo_t* cr, int i, bool lit) const {
  const LampSpec& lp = t_.lamps[static_cast<std::size_t>(i)];
  const Rgb c = lamp_colour_[static_cast<std::size_t>(i)];
  if (lit) {
    glow(cr, lp.centre, lamp_reach(lp) * 2.4, c, 0.55);
    lamp_path(cr, lp);
    cairo_pattern_t* g = cairo_pattern_create_radial(lp.centre.x(), lp.centre.y(), 0, lp.centre.x(),
                                                     lp.centre.y(), lamp_reach(lp));
    const Rgb hot = shade(c, 1.75);
    cairo_pattern_add_color_stop_rgb(g, 0, hot.r, hot.g, hot.b);
    cairo_pattern_add_color_stop_rgb(g, 1, c.r, c.g, c.b);
    cairo_set_source(cr, g);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(g);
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
  const double size = font_px(l_, lp.radius * (lp.shape == "rect" ? 0.75 : 0.8), 7);
  const Rgb ink = luminance(shade(c, 1.4)) > 0.55 ? Rgb{0.1, 0.05, 0.02} : Rgb{1, 1, 1};
  label(cr, lp.label, lp.centre, size, lit ? ink : shade(c, 0.7), true, lit ? 0.95 : 0.9);
}

void TableArt::draw_rollover(cairo_t* cr, int i, std::uint32_t state) const {
  const RolloverSpec& r = t_.rollovers[static_cast<std::size_t>(i)];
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
    cairo_pattern_t* g = cairo_pattern_create_radial(c.x() - 0.2 * r.radius, c.y() + 0.2 * r.radius,
                                                     0.05 * r.radius, c.x(), c.y(), 0.6 * r.radius);
    cairo_pattern_add_color_stop_rgb(g, 0, 1, 1, 1);
    cairo_pattern_add_color_stop_rgb(g, 1, 0.5, 0.53, 0.6);
    cairo_arc(cr, c.x(), c.y(), 0.6 * r.radius, 0, 2 * kPi);
    cairo_set_source(cr, g);
    cairo_fill(cr);
    cairo_pattern_destroy(g);
  }
  if (lit && !r.label.empty()) {
    const Vec2 at = c + Vec2(0, r.radius + 0.017);
    glow(cr, at, 0.022, kAmber, 0.6);
    cairo_arc(cr, at.x(), at.y(), 0.0095, 0, 2 * kPi);
    set(cr, shade(kAmber, 1.25));
    cairo_fill(cr);
    label(cr, r.label, at, font_px(l_, 0.012, 7), Rgb{0.15, 0.07, 0.0});
  }
}

void TableArt::draw_drop(cairo_t* cr, int i, std::uint32_t state) const {
  const DropTargetSpec& d = t_.drop_targets[static_cast<std::size_t>(i)];
  const Vec2 at = drop_insert_[static_cast<std::size_t>(i)];
  const std::string number = std::to_string(drop_number_[static_cast<std::size_t>(i)]);
  if ((state & 1u) == 0) {
    // Down: its insert is lit.
    glow(cr, at, 0.02, kAmber, 0.6);
    cairo_arc(cr, at.x(), at.y(), 0.0085, 0, 2 * kPi);
    set(cr, shade(kAmber, 1.25));
    cairo_fill(cr);
    label(cr, number, at, font_px(l_, 0.011, 7), Rgb{0.15, 0.07, 0.0});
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
  cairo_pattern_t* g = cairo_pattern_create_linear(back.x(), back.y(), front.x(), front.y());
  cairo_pattern_add_color_stop_rgb(g, 0, 0.75, 0.42, 0.02);
  cairo_pattern_add_color_stop_rgb(g, 1, kDropFace.r, kDropFace.g, kDropFace.b);
  cairo_set_source(cr, g);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(g);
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

void TableArt::draw_part(cairo_t* cr, std::size_t k, std::uint32_t state) const {
  const Part& p = parts_[k];
  switch (p.kind) {
    case Kind::kLamp:
      if (state != 0) draw_lamp(cr, p.index, true);
      break;
    case Kind::kRollover:
      draw_rollover(cr, p.index, state);
      break;
    case Kind::kDrop:
      draw_drop(cr, p.index, state);
      break;
    case Kind::kSling:
      draw_sling_face(cr, p.index, static_cast<double>(state) / kFlashLevels);
      break;
    case Kind::kBumper:
      draw_bumper_flash(cr, p.index, state);
      break;
    case Kind::kPlunger:
      draw_plunger(cr, static_cast<double>(state) / kPullLevels);
      break;
  }
}

}  // namespace pinball::view
