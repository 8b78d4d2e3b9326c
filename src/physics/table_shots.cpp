// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// [[ramp]] and [[orbit]]: the named shots of a table for people (docs/tables.md). A ramp's
// rails, exit gate and two hidden sensors are made here from its centreline and appended to
// the table's walls and rollovers; an orbit names two rollovers. check_shots (after
// resolve_spec) checks what they name.
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "table_reader.hpp"

namespace pinball::table_file {

namespace {

Vec2 left_normal(const Vec2& d) {
  return Vec2(-d.y(), d.x());
}

// The path's y rises (or stays) to its top and then falls (or stays): no dip in which a ball
// that fails to climb would come to rest inside the lane. Returns the first point after a dip,
// or 0 for none.
std::size_t first_dip(const std::vector<Vec2>& p) {
  bool falling = false;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dy = p[i].y() - p[i - 1].y();
    if (dy < 0) falling = true;
    if (dy > 0 && falling) return i;
  }
  return 0;
}

// The rails of a ramp: the centreline offset to each side by `o`, mitred at the corners.
// Returns false (and the corner in `bad`) where the path turns too sharply for a lane.
bool make_rails(const std::vector<Vec2>& p, double o, std::vector<Vec2>& left,
                std::vector<Vec2>& right, std::size_t& bad) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = left_normal((p[i > 0 ? i : 1] - p[i > 0 ? i - 1 : 0]).normalized());
    const Vec2 out =
        left_normal((p[i + 1 < n ? i + 1 : i] - p[i + 1 < n ? i : i - 1]).normalized());
    const Vec2 m = (in + out).normalized();
    const double c = m.dot(out);  // cos of half the turn
    if (c < 0.5) {                // a turn of more than 120 degrees at one corner
      bad = i;
      return false;
    }
    left.push_back(p[i] + m * (o / c));
    right.push_back(p[i] - m * (o / c));
  }
  return true;
}

void read_ramp(Section& s, const Reader& rd, TableSpec& t, const Context& c) {
  const std::string& w = s.where();
  RampSpec r;
  r.name = s.string("name");
  r.path = s.points("path", " (entrance and exit)");
  const toml::node& pn = s.at("path");
  const toml::array* pts = pn.as_array();  // an array of 2 points or more (points())
  if (const std::size_t dip = first_dip(r.path)) {
    rd.fail(*pts->get(dip), w + ".path[" + std::to_string(dip) +
                                "] climbs again after the path fell: a ball that fails to "
                                "climb would come to rest in the dip, trapped in the lane (a "
                                "ramp's path rises to its top, then falls)");
  }
  r.width = s.number("width");
  if (r.width <= 2 * t.ball_radius) {
    std::ostringstream os;
    os << w << ".width = " << r.width << " must be above the ball's diameter (" << 2 * t.ball_radius
       << " m, [ball].radius x 2), or no ball fits between the rails";
    rd.fail(s.at("width"), os.str());
  }
  double length = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i) length += (r.path[i] - r.path[i - 1]).norm();
  if (length < 2 * r.width) {
    rd.fail(pn, w + ".path is shorter than twice the width: no room for its entrance and exit "
                    "sensors, one width each");
  }
  r.rail_thickness = s.number("rail_thickness");
  r.rail_restitution = s.number("rail_restitution");
  r.gate = s.boolean("gate");
  r.time = s.number("time");
  if (r.time <= 0) rd.fail(s.at("time"), w + ".time must be above 0 s");
  r.points = s.integer("points");
  r.lights = s.string("lights");

  // The rails, their centrelines half a width and half a rail out from the path.
  std::vector<Vec2> left, right;
  std::size_t bad = 0;
  if (!make_rails(r.path, r.width / 2 + r.rail_thickness / 2, left, right, bad)) {
    rd.fail(*pts->get(bad), w + ".path[" + std::to_string(bad) +
                                "]: the path turns by more than 120 degrees here, too sharply "
                                "for a lane between two rails");
  }
  for (std::size_t i = 0; i < left.size(); ++i) {
    for (const Vec2& q : {left[i], right[i]}) {
      c.require_inside(rd, *pts->get(i), q, w + " rail at path[" + std::to_string(i) + "]");
    }
  }
  const int index = static_cast<int>(t.ramps.size());
  auto add_wall = [&](std::vector<Vec2> points, const std::string& what, bool one_way) {
    WallSpec wall;
    wall.points = std::move(points);
    wall.restitution = r.rail_restitution;
    wall.thickness = one_way ? 0.0 : r.rail_thickness;
    wall.one_way = one_way;
    wall.name = r.name + " " + what;
    wall.ramp = index;
    t.walls.push_back(std::move(wall));
    return static_cast<int>(t.walls.size()) - 1;
  };
  r.left_rail = add_wall(left, "left rail", false);
  r.right_rail = add_wall(right, "right rail", false);
  // With a gate, nothing enters by the exit: a one-way wall across the exit end, solid only
  // from outside (its left side is the way out, WallSpec::one_way).
  if (r.gate) r.exit_gate = add_wall({left.back(), right.back()}, "exit gate", true);
  // The sensors: a width into the lane from each end, reaching its rails.
  const Vec2 d0 = (r.path[1] - r.path[0]).normalized();
  const Vec2 dn = (r.path.back() - r.path[r.path.size() - 2]).normalized();
  auto add_sensor = [&](const Vec2& at, const std::string& what) {
    RolloverSpec k;
    k.name = r.name + " " + what;
    k.centre = at;
    k.radius = r.width / 2;
    k.ramp = index;
    t.rollovers.push_back(std::move(k));
    return static_cast<int>(t.rollovers.size()) - 1;
  };
  r.entrance = add_sensor(r.path[0] + d0 * (r.width / 2), "entrance");
  r.exit = add_sensor(r.path.back() - dn * (r.width / 2), "exit");
  t.ramps.push_back(std::move(r));
}

}  // namespace

// [[ramp]] and [[orbit]], after every other section (the rollovers and the ball).
void read_shots(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_each(root, rd, c, "ramp", [&](Section& s) { read_ramp(s, rd, t, c); });
  read_each(root, rd, c, "orbit", [&](Section& s) {
    OrbitSpec o;
    o.name = s.string("name");
    o.entry = s.string("entry");
    o.exit = s.string("exit");
    o.either_way = s.boolean("either_way");
    o.time = s.number("time");
    if (o.time <= 0) rd.fail(s.at("time"), s.where() + ".time must be above 0 s");
    o.points = s.integer("points");
    o.lights = s.string("lights");
    t.orbits.push_back(std::move(o));
  });
}

// What the ramps and orbits name (after resolve_spec): the orbits' rollovers, and what each
// lights.
void check_shots(const toml::table& root, const Reader& rd, const TableSpec& t) {
  std::vector<std::string> rollovers, groups;
  for (const auto& r : t.rollovers) {
    if (r.ramp < 0) rollovers.push_back(r.name);
  }
  for (const auto& b : t.bonuses) groups.push_back(b.group);
  auto lights = [&](const toml::table& e, const std::string& w, const std::string& what,
                    const ShotLights& lit) {
    using Kind = ShotLights::Kind;
    const toml::node* at = e.get("lights");
    const std::string sw = w + ".lights: '" + what + "'";
    switch (lit.kind) {
      case Kind::kNothing:
      case Kind::kGroup:
        return;
      case Kind::kLock:
        if (t.rules.lock.empty()) rd.fail(*at, sw + " needs [rules].lock");
        return;
      case Kind::kKickback:
        if (t.rules.kickback.empty()) rd.fail(*at, sw + " needs [rules].kickback");
        return;
      case Kind::kExtraBall:
        if (t.rules.mode_start.empty()) {
          rd.fail(*at, sw + " needs [rules].mode_start, where a lit extra ball is collected");
        }
        return;
      case Kind::kUnknown:
        rd.fail(*at, sw +
                         " is not something a shot can light (\"lock\", \"kickback\", "
                         "\"extra_ball\", or a [[bonus]] group)" +
                         did_you_mean(what, groups));
    }
  };
  for (std::size_t i = 0; i < t.ramps.size(); ++i) {
    const toml::table& e = *root.get("ramp")->as_array()->get(i)->as_table();
    lights(e, "ramp[" + std::to_string(i) + "]", t.ramps[i].lights, t.ramps[i].lit);
  }
  for (std::size_t i = 0; i < t.orbits.size(); ++i) {
    const OrbitSpec& o = t.orbits[i];
    const toml::table& e = *root.get("orbit")->as_array()->get(i)->as_table();
    const std::string w = "orbit[" + std::to_string(i) + "]";
    for (const auto& [key, name, index] : {std::tuple{"entry", o.entry, o.entry_rollover},
                                           std::tuple{"exit", o.exit, o.exit_rollover}}) {
      if (index >= 0) continue;
      rd.fail(*e.get(key), w + "." + key + ": no [[rollover]] is named '" + name + "'" +
                               did_you_mean(name, rollovers));
    }
    if (o.entry_rollover == o.exit_rollover) {
      rd.fail(*e.get("exit"), w + ".exit: the same rollover as its entry ('" + o.exit +
                                  "'); an orbit runs between two");
    }
    lights(e, w, o.lights, o.lit);
  }
}

}  // namespace pinball::table_file
