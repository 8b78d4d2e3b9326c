// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The section readers of the loader: each section of a table file into the TableSpec, every key
// read by its spec in the key table, every problem a TableError at its file position.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "table_reader.hpp"

namespace pinball::table_file {

namespace {

// Members of bonus group `g`: obstacles, drop targets and rollovers (in that order, which is
// also the order of their bits in the composite state).
int group_members(const TableSpec& t, const std::string& g) {
  int n = 0;
  for (const auto& o : t.obstacles) n += o.group == g;
  for (const auto& d : t.drop_targets) n += d.group == g;
  for (const auto& r : t.rollovers) n += r.group == g;
  return n;
}

// [[bonus]].order of group `g`: each member once, by name, as the members' bits in that order
// (BonusSpec::order).
std::vector<int> read_order(const Section& s, const TableSpec& t, const std::string& g) {
  const Reader& rd = s.reader();
  const std::string what = s.where() + ".order";
  const toml::node& at = s.at("order");
  const auto names = s.strings("order");
  // The members as the composite state numbers them: obstacles, drop targets, rollovers.
  std::vector<std::string> members;
  for (const auto& o : t.obstacles) {
    if (o.group == g) members.push_back(o.name);
  }
  for (const auto& d : t.drop_targets) {
    if (d.group != g) continue;
    rd.fail(at, what + ": group '" + g + "' has a drop target ('" + d.name +
                    "'), and a bank cannot be ordered (a target knocked down out of order "
                    "could not be struck again until the next ball)");
  }
  for (const auto& r : t.rollovers) {
    if (r.group == g) members.push_back(r.name);
  }
  std::string list;
  for (const auto& m : members) list += (list.empty() ? "" : ", ") + m;
  for (std::size_t i = 0; i < members.size(); ++i) {
    for (std::size_t j = i + 1; j < members.size(); ++j) {
      if (members[i] == members[j]) {
        rd.fail(at, what + ": group '" + g + "' has two members named '" + members[i] +
                        "'; give them distinct names to order them");
      }
    }
  }
  std::vector<int> order;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& [name, node] = names[i];
    const std::string item = what + "[" + std::to_string(i) + "]";
    const auto it = std::find(members.begin(), members.end(), name);
    if (it == members.end()) {
      rd.fail(*node, item + ": '" + name + "' is not a member of group '" + g + "' (" + list + ")" +
                         did_you_mean(name, members));
    }
    const int bit = static_cast<int>(it - members.begin());
    if (std::find(order.begin(), order.end(), bit) != order.end()) {
      rd.fail(*node, item + ": '" + name + "' is listed twice (each member exactly once)");
    }
    order.push_back(bit);
  }
  if (order.size() < members.size()) {
    std::string missing;
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (std::find(order.begin(), order.end(), static_cast<int>(k)) == order.end()) {
        missing += (missing.empty() ? "'" : ", '") + members[k] + "'";
      }
    }
    rd.fail(at, what + " leaves out " + missing + " (it must list each member of group '" + g +
                    "' exactly once: " + list + ")");
  }
  return order;
}

// The keys of an element that scores and may be in a bonus group: obstacles, drop targets,
// rollovers.
template <typename Element>
void read_scoring(Section& s, Element& e) {
  e.points = s.integer("points");
  e.bonus = s.integer("bonus");
  e.group = s.string("group");
}

// The points `radius` from `centre` at both `angles` (an arc's ends, a flipper's tip at rest
// and up) must lie in the playfield; `at` is blamed.
void require_ends_inside(const Context& c, const Reader& rd, const toml::node& at,
                         const Vec2& centre, double radius, std::initializer_list<double> angles,
                         const std::string& what) {
  for (double ang : angles) {
    c.require_inside(rd, at, centre + radius * Vec2(std::cos(ang), std::sin(ang)), what);
  }
}

}  // namespace

// [table], which the ranges of the other sections refer to.
void read_table(const toml::table& root, const Reader& rd, TableSpec& t, Context& c) {
  read_single(root, rd, c, "table", [&](Section& s) {
    t.name = s.string("name");
    t.description = s.string("description");
    t.width = s.number("width");
    t.height = s.number("height");
    if (s.given("slope_deg") && s.given("gravity")) {
      rd.fail(s.at("gravity"), "give either slope_deg or gravity, not both");
    }
    if (s.given("gravity")) {
      t.gravity = s.number("gravity");
    } else {
      t.gravity = 9.80665 * std::sin(deg_to_rad(s.number("slope_deg")));
    }
    t.time_step = s.number("time_step");
    t.max_ball_time = s.number("max_ball_time");
    t.jitter = deg_to_rad(s.number("jitter_deg"));
    t.rest_speed = s.number("rest_speed");
    t.hit_speed = s.number("hit_speed");
  });
  c = Context{t.width, t.height, t.time_step};
}

// [ball], [[wall]] and [[arc]].
void read_walls(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_single(root, rd, c, "ball", [&](Section& s) {
    t.ball_radius = s.number("radius");
    t.ball_restitution = s.number("restitution");
  });
  read_each(root, rd, c, "wall", [&](Section& s) {
    const std::string& w = s.where();
    WallSpec wall;
    wall.points = s.points("points");
    wall.restitution = s.number("restitution");
    wall.thickness = s.number("thickness");
    wall.one_way = s.boolean("one_way");
    wall.kick = s.number("kick");
    wall.score = s.integer("score");
    wall.bonus = s.integer("bonus");
    wall.name = s.string("name");
    if (wall.one_way && (wall.kick > 0 || wall.score > 0)) {
      rd.fail(s.at(wall.kick > 0 ? "kick" : "score"), w + ": a one-way gate cannot kick or score");
    }
    t.walls.push_back(std::move(wall));
  });
  read_each(root, rd, c, "arc", [&](Section& s) {
    const std::string& w = s.where();
    ArcSpec a;
    a.centre = s.point("centre");
    a.radius = s.number("radius");
    const double s0 = s.number("start_deg");
    const double s1 = s.number("end_deg");
    if (!(s1 > s0) || s1 - s0 > 360) {
      rd.fail(s.at("end_deg"), w + ": end_deg must be greater than start_deg, by at most 360 "
                                   "(the arc runs counter-clockwise)");
    }
    a.start = deg_to_rad(s0);
    a.end = deg_to_rad(s1);
    a.restitution = s.number("restitution");
    a.thickness = s.number("thickness");
    require_ends_inside(c, rd, s.at("centre"), a.centre, a.radius, {a.start, a.end},
                        w + " end point");
    t.arcs.push_back(a);
  });
}

// [[obstacle]] and [[post]] (a post is an obstacle that scores nothing).
void read_obstacles(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  for (const std::string_view kind : {"obstacle", "post"}) {
    read_each(root, rd, c, kind, [&](Section& s) {
      ObstacleSpec o;
      o.name = s.string("name");
      o.centre = s.point("centre");
      o.radius = s.number("radius");
      o.restitution = s.number("restitution");
      if (kind == "obstacle") {
        o.kick = s.number("kick");
        read_scoring(s, o);
      }
      t.obstacles.push_back(std::move(o));
    });
  }
}

// [[flipper]]: exactly a left and a right one.
void read_flippers(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  const toml::node* n = root.get("flipper");
  if (!n) rd.fail(Pos{1, 1}, "missing required section [[flipper]] (a left and a right one)");
  read_each(root, rd, c, "flipper", [&](Section& s) {
    const std::string& w = s.where();
    FlipperSpec f;
    f.side = s.string("side");
    for (const auto& g : t.flippers) {
      if (g.side == f.side) {
        rd.fail(s.at("side"),
                "a second " + f.side + " flipper (a table has exactly two: one left, one right)");
      }
    }
    f.pivot = s.point("pivot");
    f.length = s.number("length");
    f.base_radius = s.number("base_radius");
    f.tip_radius = s.number("tip_radius");
    if (std::abs(f.base_radius - f.tip_radius) >= f.length) {
      rd.fail(s.at("tip_radius"), w + ": |base_radius - tip_radius| must be below length");
    }
    const double rest = s.number("rest_deg");
    const double up = s.number("up_deg");
    if (std::abs(up - rest) < 1.0) {
      rd.fail(s.at("up_deg"), w + ": the flipper has no sweep (up_deg must differ from "
                                  "rest_deg by at least 1 degree)");
    }
    if (std::abs(up - rest) > 180) rd.fail(s.at("up_deg"), w + ": sweep over 180 degrees");
    f.rest_angle = deg_to_rad(rest);
    f.up_angle = deg_to_rad(up);
    f.omega = s.number("omega");
    f.restitution = s.number("restitution");
    require_ends_inside(c, rd, s.at("length"), f.pivot, f.length, {f.rest_angle, f.up_angle},
                        w + " tip");
    t.flippers.push_back(f);
  });
  if (t.flippers.size() != 2) rd.fail(*n, "the table needs exactly two flippers, left and right");
  if (t.flippers[0].side != "left") std::swap(t.flippers[0], t.flippers[1]);
}

// [launcher], [drain], [control] and [stuck].
void read_play(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_single(root, rd, c, "launcher", [&](Section& s) {
    t.launcher.position = s.point("position");
    if (!c.inside(t.launcher.position, -t.ball_radius)) {
      rd.fail(s.at("position"),
              "[launcher].position is outside the playfield (the ball must "
              "fit inside [0, width] x [0, height])");
    }
    t.launcher.direction = deg_to_rad(s.number("direction_deg"));
    t.launcher.speed = s.number("speed");
    t.launcher.random = s.number("random");
    t.launcher.min_speed = s.number("min_speed");
  });
  read_single(root, rd, c, "drain", [&](Section& s) {
    t.drain_y = s.number("y");
    if (t.launcher.position.y() <= t.drain_y) {
      rd.fail(s.at("y"), "[drain].y is above the launcher: every ball would drain at once");
    }
  });
  read_single(root, rd, c, "control", [&](Section& s) {
    const TableKey& spec = s.spec("region", KeyType::kNumbers4);
    const toml::node& rn = s.at("region");
    const toml::array* ra = rn.as_array();
    if (!ra || ra->size() != 4) rd.fail(rn, "[control].region must be [x0, y0, x1, y1] (metres)");
    double v[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = rd.to_number(*ra->get(i), "[control].region[" + std::to_string(i) + "]",
                          s.bound(spec.lo), s.bound(spec.hi));
    }
    t.control = Rect{v[0], v[1], v[2], v[3]};
    if (!(v[2] > v[0] && v[3] > v[1])) rd.fail(rn, "[control].region needs x0 < x1 and y0 < y1");
    if (!c.inside(Vec2(v[0], v[1]), 1e-9) || !c.inside(Vec2(v[2], v[3]), 1e-9)) {
      rd.fail(rn, "[control].region is outside the playfield");
    }
    t.decision_interval = s.number("decision_interval");
  });
  read_single(root, rd, c, "stuck", [&](Section& s) {
    t.stuck_time = s.number("time");
    t.stuck_distance = s.number("distance");
  });
}

// [[drop_target]], [[rollover]] and [[lamp]]: the toys of a table made for people.
void read_toys(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_each(root, rd, c, "drop_target", [&](Section& s) {
    DropTargetSpec d;
    d.name = s.string("name");
    d.a = s.point("a");
    d.b = s.point("b");
    if ((d.b - d.a).norm() < 1e-3)
      rd.fail(s.at("b"), s.where() + ": a and b are less than 1 mm apart");
    d.thickness = s.number("thickness");
    d.restitution = s.number("restitution");
    read_scoring(s, d);
    t.drop_targets.push_back(std::move(d));
  });
  read_each(root, rd, c, "rollover", [&](Section& s) {
    RolloverSpec r;
    r.name = s.string("name");
    r.centre = s.point("centre");
    r.radius = s.number("radius");
    read_scoring(s, r);
    r.label = s.string("label");
    r.spinner = s.boolean("spinner");
    t.rollovers.push_back(std::move(r));
  });
  read_each(root, rd, c, "saucer", [&](Section& s) {
    SaucerSpec k;
    k.name = s.string("name");
    k.centre = s.point("centre");
    k.radius = s.number("radius");
    k.max_speed = s.number("max_speed");
    k.eject_angle = deg_to_rad(s.number("eject_deg"));
    k.eject_speed = s.number("eject_speed");
    t.saucers.push_back(std::move(k));
  });
  read_each(root, rd, c, "lamp", [&](Section& s) {
    LampSpec l;
    l.name = s.string("name");
    l.centre = s.point("centre");
    l.radius = s.number("radius");
    l.shape = s.string("shape");
    l.angle = deg_to_rad(s.number("angle_deg"));
    l.colour = s.string("colour");
    const bool hex = l.colour.size() == 7 && l.colour[0] == '#' &&
                     l.colour.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
    if (!hex) rd.fail(s.at("colour"), s.where() + ".colour must be \"#rrggbb\"");
    l.label = s.string("label");
    l.shows = s.string("shows");
    t.lamps.push_back(std::move(l));
  });
}

// [[bonus]]: one per group, each group with members, all groups within the composite state.
void read_bonuses(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  int members_in_groups = 0;
  read_each(root, rd, c, "bonus", [&](Section& s) {
    const std::string& w = s.where();
    BonusSpec b;
    b.group = s.string("group");
    const int members = group_members(t, b.group);
    if (members == 0) {
      rd.fail(s.at("group"),
              w + ": no obstacle, drop target or rollover is in group '" + b.group + "'");
    }
    for (const auto& o : t.bonuses) {
      if (o.group == b.group)
        rd.fail(s.at("group"), w + ": a second bonus for group '" + b.group + "'");
    }
    members_in_groups += members;
    if (members_in_groups > kMaxCompositeMembers) {
      rd.fail(s.at("group"),
              w + ": too many bonus-group members: the composite state has room for " +
                  std::to_string(kMaxCompositeMembers) +
                  " obstacles, drop targets and rollovers in all groups, and with '" + b.group +
                  "' the groups hold " + std::to_string(members_in_groups));
    }
    b.points = s.integer("points");
    b.multiplier = s.integer("multiplier");
    b.extra_ball = s.boolean("extra_ball");
    if (!s.given("points") && b.multiplier == 0 && !b.extra_ball) s.at("points");
    if (s.given("order")) b.order = read_order(s, t, b.group);
    t.bonuses.push_back(b);
  });
}

// [rules]' keys of progress through a game (modes, multiball, awards).
static void read_progress_rules(Section& s, RulesSpec& r) {
  r.mode_start = s.string("mode_start");
  r.extra_ball_modes = s.integer("extra_ball_modes");
  r.lock = s.string("lock");
  r.lock_lit_by = s.string("lock_lit_by");
  r.locks = s.integer("locks");
  r.multiball_balls = s.integer("multiball_balls");
  r.multiball_save = s.number("multiball_save");
  for (const auto& [name, node] : s.strings("jackpot")) r.jackpot.push_back(name);
  r.jackpot_points = s.integer("jackpot_points");
  r.jackpot_step = s.integer("jackpot_step");
  r.replay_score = s.integer("replay_score");
  r.match = s.boolean("match");
  r.kickback = s.string("kickback");
  r.kickback_lit_by = s.string("kickback_lit_by");
  r.kickback_speed = s.number("kickback_speed");
  r.saucer_hold = s.number("saucer_hold");
  r.spin_speed = s.number("spin_speed");
}

// [rules], [[mode]] and [nudge].
void read_rules(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_single(root, rd, c, "rules", [&](Section& s) {
    t.rules.ball_save = s.number("ball_save");
    t.rules.max_multiplier = s.integer("max_multiplier");
    t.rules.max_extra_balls = s.integer("max_extra_balls");
    t.rules.skill_shot = s.string("skill_shot");
    t.rules.skill_points = s.integer("skill_points");
    t.rules.skill_window = s.number("skill_window");
    t.rules.lane_change = s.string("lane_change");
    read_progress_rules(s, t.rules);
  });
  read_each(root, rd, c, "mode", [&](Section& s) {
    ModeSpec m;
    m.name = s.string("name");
    for (const auto& [name, node] : s.strings("shots")) m.shots.push_back(name);
    if (m.shots.empty()) rd.fail(s.at("shots"), s.where() + ".shots: name at least one shot");
    m.count = s.integer("count");
    m.time = s.number("time");
    m.points = s.integer("points");
    m.shot_points = s.integer("shot_points");
    t.modes.push_back(std::move(m));
  });
  read_single(root, rd, c, "nudge", [&](Section& s) {
    t.nudge.speed = s.number("speed");
    t.nudge.window = s.number("window");
    t.nudge.warnings = s.integer("warnings");
  });
}

}  // namespace pinball::table_file
