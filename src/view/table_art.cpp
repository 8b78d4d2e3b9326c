// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The playfield art's parts and their states (table_art.hpp); the static layer's passes are in
// table_art_static.cpp, the parts' drawing in table_art_parts.cpp.
#include "table_art.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "paint.hpp"
#include "table_art_shapes.hpp"

namespace pinball::view {

using namespace paint;
using namespace palette;
using namespace art;

namespace {

// Blinks: the lit skill lane blinks at 4 Hz; waiting for the launch, the skill lamps chase.
constexpr double kBlinkHalf = 0.125;  // s on, s off
constexpr double kChaseStep = 0.25;   // s per step of the attract mode's lamp chase

int flash_level(double f) {
  return std::clamp(static_cast<int>(std::ceil(f * kFlashLevels)), 0, kFlashLevels);
}

bool near(const Vec2& a, const Vec2& b) {
  return (a - b).norm() < 1e-6;
}

}  // namespace

bool TableArt::wanted(const TableSpec& t) {
  if (!t.drop_targets.empty() || !t.rollovers.empty() || !t.lamps.empty()) return true;
  if (!t.saucers.empty() || !t.ramps.empty() || !t.orbits.empty()) return true;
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
  init_shots();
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
    for (std::size_t j = 0; j < i; ++j)
      n += t.drop_targets[j].member.group == d.member.group ? 1 : 0;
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
    if (r.ramp >= 0) continue;  // a ramp's hidden sensor
    Vec2 lo = r.centre - Vec2(r.radius * 1.8, r.radius * 1.8);
    Vec2 hi = r.centre + Vec2(r.radius * 1.8, r.radius * 1.8);
    if (!r.label.empty()) {
      lo = lo.cwiseMin(r.centre + Vec2(-0.026, -0.036));
      hi = hi.cwiseMax(r.centre + Vec2(0.026, r.radius + 0.041));
    }
    add_part(Kind::kRollover, static_cast<int>(i), -1, lo, hi);
  }
}

// Lamps: colour, where the label goes, what they show (lamp_roles.cpp).
void TableArt::init_lamps(cairo_t* cr) {
  const TableSpec& t = t_;
  lamps_ = lamp_roles(t);
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const LampSpec& lp = t.lamps[i];
    lamp_colour_.push_back(Rgb{lp.rgb.r / 255.0, lp.rgb.g / 255.0, lp.rgb.b / 255.0});
    const double size = font_px(l_, lp.radius * (lp.outline == LampShape::kRect ? 0.75 : 0.8), 7);
    const double room = l_.scale * lp.radius * (lp.outline == LampShape::kRect ? 2.4 : 1.75);
    const bool below = !lp.label.empty() && text_width(cr, lp.label, size, true) > room;
    lamp_label_below_.push_back(below);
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
  plunger_ = t.launcher.has_plunger();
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
  if (s.attract()) {
    // The attract mode: every lamp in a chase, one in three lit, stepping along the table's
    // lamps kChaseStep apart.
    const long long step = static_cast<long long>(std::floor(now / kChaseStep));
    return (step + i) % 3 == 0 ? 1 : 0;
  }
  const int skill = lamps_.skill_of_lamp[static_cast<std::size_t>(i)];
  if (skill >= 0) {
    // The lit lane blinks, while the ball waits (the player aims it) and after the plunge.
    return g.skill_lane() >= 0 && g.lamp_lit(i) && blink_on ? 1 : 0;
  }
  if (i == lamps_.save_lamp && g.lamp_lit(i)) {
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
        if (t_.rollovers[static_cast<std::size_t>(p.index)].spinner)
          v |= static_cast<std::uint32_t>(spinner_step(s.spinner_angle(p.index))) << 8;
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
      case Kind::kShot:
        v = shot_state(s, p.index);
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
  if (s.attract()) period = kChaseStep;
  if (g.skill_lane() >= 0 || (lamps_.save_lamp >= 0 && g.lamp_lit(lamps_.save_lamp)))
    period = kBlinkHalf;
  if (s.spinning()) return now + 1.0 / 60;  // a spinner blade turning: the next frame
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
  for (std::size_t i = 0; i < t_.rollovers.size(); ++i) {
    if (t_.rollovers[i].ramp < 0) paint_rollover(cr, static_cast<int>(i));
  }
  for (const SaucerSpec& sc : t_.saucers) paint_saucer(cr, sc);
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
  paint_ramps(cr);  // raised over the playfield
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
    case Kind::kShot:
      draw_shot(cr, p.index, state);
      break;
  }
}

}  // namespace pinball::view
