// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The geometric check of a parsed table. It builds the World from the table, so it tests the
// very shapes the simulation collides with (drop targets standing, as at every launch):
//   - errors: a ball that would start inside a solid; a launcher from which no ball can reach
//     the drain (a flood fill of the positions the ball's centre can take); a launch at full
//     strength that cannot leave the shooter lane (the simulation itself, run from the
//     launcher); a nudge window that can never give a tilt warning;
//   - warnings: obstacles and drop targets overlapping other shapes, flippers sweeping through
//     shapes, a control region no ball can enter.
// Every loop is bounded (kMaxCells, kMaxEvaluations, kMaxSamples, kMaxPlungeSteps), so any
// accepted input is checked in a few tens of milliseconds at most.
#include "table_check.hpp"

#include "table_checker.hpp"

namespace pinball {

using table_check::count;
using table_check::nth;

ElementRef element_of(const Body& b, const TableSpec& t, const toml::table& root) {
  const auto i = static_cast<std::size_t>(b.index);
  const std::string n = std::to_string(i);
  switch (b.kind) {
    case Body::Kind::kWall:
      if (i < t.walls.size() && t.walls[i].ramp >= 0) {  // a ramp's rail or gate (table_shots.cpp)
        const auto r = static_cast<std::size_t>(t.walls[i].ramp);
        return {"ramp[" + std::to_string(r) + "] '" + t.walls[i].name + "'", nth(root, "ramp", r)};
      }
      return {"wall[" + n + "]", nth(root, "wall", i)};
    case Body::Kind::kArc:
      return {"arc[" + n + "]", nth(root, "arc", i)};
    case Body::Kind::kObstacle: {
      // The loader reads every [[obstacle]], then every [[post]], into t.obstacles.
      const std::size_t obstacles = count(root, "obstacle");
      ElementRef e = i < obstacles ? ElementRef{"obstacle[" + n + "]", nth(root, "obstacle", i)}
                                   : ElementRef{"post[" + std::to_string(i - obstacles) + "]",
                                                nth(root, "post", i - obstacles)};
      if (i < t.obstacles.size() && t.obstacles[i].name != e.name) {
        e.name += " '" + t.obstacles[i].name + "'";
      }
      return e;
    }
    case Body::Kind::kDropTarget: {
      ElementRef e{"drop_target[" + n + "]", nth(root, "drop_target", i)};
      if (i < t.drop_targets.size() && t.drop_targets[i].name != e.name) {
        e.name += " '" + t.drop_targets[i].name + "'";
      }
      return e;
    }
    case Body::Kind::kFlipper: {
      // t.flippers holds the left one first; the file may hold them either way round.
      const std::string& side = t.flippers.at(i).side;
      for (std::size_t k = 0; k < count(root, "flipper"); ++k) {
        const toml::node* f = nth(root, "flipper", k);
        const toml::node* s = f->as_table() ? f->as_table()->get("side") : nullptr;
        if (s && s->as_string() && s->as_string()->get() == side) {
          return {"flipper[" + std::to_string(k) + "] (" + side + ")", f};
        }
      }
      return {"the " + side + " flipper", nullptr};
    }
  }
  return {"an element", nullptr};
}

namespace table_check {

// ---- errors: a ball that starts inside a solid ------------------------------------------------

void Checker::fail_launcher(const ElementRef& e, double depth, const char* how) const {
  fail(key_in(root_, "launcher", "position"),
       "[launcher].position " + point_text(t_.launcher.position) + ": the ball would start " +
           mm(depth) + " inside " + described(e) + how +
           "; move the launcher or the element so that the ball starts clear of every solid");
}

void Checker::check_launcher() const {
  const Vec2& p = t_.launcher.position;
  const double r = t_.ball_radius;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    if (!solid(s)) continue;
    // A gate is solid only from its left side (WallSpec::one_way); from behind it is open.
    if (s.one_way && cross(s.b - s.a, p - s.a) < 0) continue;
    const double depth = r - signed_distance(p, s);
    if (depth > kLaunchTolerance) {
      fail_launcher(element(s.body), depth, is_target(k) ? ", which stands at every launch" : "");
    }
  }
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
    for (const bool up : {false, true}) {
      const double depth = r - flipper_solid(p, f, up ? f.up_angle : f.rest_angle);
      if (depth > kLaunchTolerance) {
        fail_launcher(element(flipper_body_[static_cast<std::size_t>(side)]), depth,
                      up ? " when it is up" : " at rest");
      }
    }
  }
}

// ---- errors: a launch that cannot leave the shooter lane ---------------------------------------

// The game rolls a ball back when it lies still at the launcher after its launch
// (launch_rolled_back, table.hpp): it is taken off and waits to be launched again. If no launch
// at full strength leaves the shooter lane, every ball is rolled back for ever and no ball is
// ever played (eval never ends). So the simulation itself is run from the launcher, at full
// strength and the low end of [launcher].random, flippers at rest and drop targets standing,
// until the game's rule would roll the ball back (refused), its ball ends, or it has left the
// lane: got to a cell from which no way leads back to the launcher (a backward fill over the
// grid, drop targets and flippers left out, so that it holds every way back, however the
// targets and flippers stand). Only a bounce draws jitter, so a run with one is repeated from
// other seeds; without the grid (over budget) only the roll-back or the ball's end decide.
void Checker::check_plunge(Grid* g) {
  const LauncherSpec& l = t_.launcher;
  // A lane: the cells from which a ball can get back to the launcher, when no ball can get
  // there from the drain (a gate closes it, as on the shipped tables). A ball whose ball ends
  // in it, stuck or on timeout, never left it either.
  const bool lane = g && !flood(*g, Fill{kBlocked, kLane, true, Until::kDone}).drain;
  // Out of the lane: in a free cell (not one marked by rounding) from which the backward fill
  // found no way to the launcher.
  auto left_lane = [&](const Vec2& p) {
    const std::int64_t c = g ? g->cell(p) : -1;
    return c >= 0 && !(g->state[static_cast<std::size_t>(c)] & (kLane | kBlocked));
  };
  const Vec2 dir(std::cos(l.direction), std::sin(l.direction));
  const double speed = l.speed * (1 - l.random);
  std::int64_t steps = 0;
  for (std::uint64_t seed = 0; seed < kPlungeSeeds; ++seed) {
    world_.reset(seed);
    world_.place_ball(l.position, dir * speed);
    bool bounced = false;
    double farthest = 0;
    while (world_.ball_in_play()) {
      if (++steps > kMaxPlungeSteps) {
        warn(nullptr, "check-table's budget of " + std::to_string(kMaxPlungeSteps) +
                          " simulation steps ran out before the launched ball left the shooter "
                          "lane; not tested: whether a launch at full strength leaves it");
        return;
      }
      world_.step();
      bounced = bounced || !world_.contacts().empty();
      world_.clear_contacts();
      if (!world_.ball_in_play()) {
        const BallEnd end = world_.ball_end();
        if (lane && (end == BallEnd::kStuck || end == BallEnd::kTimeout)) {
          fail_plunge(speed, farthest, world_.ball_time(), to_string(end));
        }
        break;  // drained (or escaped, which the soak's tests look for): it was played
      }
      const Vec2& p = world_.ball_position();
      farthest = std::max(farthest, (p - l.position).norm());
      if (launch_rolled_back(t_, p, world_.ball_velocity(), world_.ball_time())) {
        fail_plunge(speed, farthest, world_.ball_time(), nullptr);
      }
      if (left_lane(p)) break;
    }
    if (!bounced || t_.jitter <= 0) break;  // no jitter drawn: every seed would do the same
  }
  world_.reset(0);
}

void Checker::fail_plunge(double speed, double farthest, double when, const char* end) const {
  const LauncherSpec& l = t_.launcher;
  std::ostringstream os;
  os << std::setprecision(4);
  os << "[launcher].speed = " << l.speed << ": even the strongest "
     << (l.has_plunger() ? "plunge" : "launch")
     << " cannot get the ball out of the shooter lane: launched at " << speed << " m/s";
  if (l.random > 0) os << " ([launcher].speed x (1 - random), random = " << l.random << ")";
  os << ", it gets " << mm(farthest) << " from the launcher and ";
  if (end) {
    os << "is still in the lane when its ball ends (" << end << ") after " << when << " s";
  } else {
    os << "comes back to rest there after " << when
       << " s, where the game rolls it back to be launched again";
  }
  os << ", so no ball is ever played; raise [launcher].speed";
  if (l.has_plunger())
    os << " (the plunger launches at min_speed = " << l.min_speed << " to speed)";
  os << ", lower the slope (g = " << t_.gravity
     << " m/s^2 along the table, from [table].slope_deg or gravity) or clear the lane";
  fail(key_in(root_, "launcher", "speed"), os.str());
}

// ---- errors: a nudge that can never tilt -------------------------------------------------------

// Game::nudge makes a nudge a tilt warning when it comes less than [nudge].window seconds after
// the previous one, and tilts at the warning after [nudge].warnings. The ball's clock never runs
// back, so with a window of 0 no nudge is ever a warning and the table can never tilt: nudges
// could push the ball on without limit. Any window above 0 can warn (two nudges in one step
// come 0 s apart), so 0 is the one value refused.
void Checker::check_nudge() const {
  const NudgeSpec& n = t_.nudge;
  if (n.speed <= 0 || n.window > 0) return;
  fail(key_in(root_, "nudge", "window"),
       "[nudge].window = " + num(n.window) +
           ": no nudge is ever a tilt warning (a nudge is one when it comes less than window "
           "seconds after the previous one), so the table can never tilt and nudges can push the "
           "ball on without limit; give the window a length above 0 s (the shipped arcade table "
           "has 1.5 s)");
}

// ---- errors: a saucer whose held ball would overlap a solid or meet a flipper ------------------

// World holds a captured ball at the saucer's centre, still and solid; a ball there must be clear
// of every solid (drop targets standing), and out of both flippers' reach in every pose, since a
// held ball is neither struck nor pushed (docs/physics.md, "Saucers").
void Checker::check_saucers() const {
  const double r = t_.ball_radius;
  for (std::size_t i = 0; i < t_.saucers.size(); ++i) {
    const SaucerSpec& k = t_.saucers[i];
    const toml::node* at = key_in(root_, "saucer", "centre");
    if (const toml::node* e = nth(root_, "saucer", i)) {
      if (e->as_table() && e->as_table()->get("centre")) at = e->as_table()->get("centre");
    }
    const std::string what =
        "saucer[" + std::to_string(i) + "] '" + k.name + "' centre " + point_text(k.centre);
    for (const Shape& s : shapes_) {
      if (s.one_way) continue;
      const double depth = r - signed_distance(k.centre, s);
      if (depth > kLaunchTolerance) {
        fail(at, what + ": a ball held there would be " + mm(depth) + " inside " +
                     described(element(s.body)) + "; move the saucer clear of it");
      }
    }
    for (int side = 0; side < 2; ++side) {
      const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
      const double reach = f.length + std::max(f.base_radius, f.tip_radius) + r;
      if ((k.centre - f.pivot).norm() <= reach) {
        fail(at, what + ": within the " + f.side +
                     " flipper's reach (a held ball is never struck); move it up the table");
      }
    }
  }
}

}  // namespace table_check

void check_table_geometry(TableSpec& t, const toml::table& root) {
  table_check::Checker(t, root).run();
}

}  // namespace pinball
