// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Tables built in code for physics tests, and the shipped ones by name.
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pinball/physics/table.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::testing_support {

inline std::string shipped(const std::string& name) {
  return std::string(PINBALL_TABLES_DIR) + "/" + name + ".toml";
}
// A file's text; throws (a test's setup failing) if it cannot be read.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test setup: cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
// A shipped table's TOML text, by name.
inline std::string shipped_text(const std::string& name) {
  return read_text(shipped(name));
}
// The arcade table's text without its progress rules: no [rules] keys of modes, multiball,
// awards or the kickback, no [[mode]], and no lamp that shows them (blocks end at a blank line).
inline std::string arcade_text_without_progress() {
  static const std::regex kKey(
      "^(mode_start|extra_ball_modes|lock|lock_lit_by|locks|multiball_balls|multiball_save|"
      "jackpot|jackpot_points|jackpot_step|replay_score|match|kickback|kickback_lit_by|"
      "kickback_speed|saucer_hold) = .*");
  static const std::regex kShows("^shows = \"(lock|multiball|kickback|extra_ball_lit|mode:.*)\"");
  std::istringstream in(shipped_text("arcade"));
  std::vector<std::string> block;
  std::string out, line;
  const auto flush = [&] {
    bool drop = false;
    for (const std::string& l : block) {
      drop = drop || l == "[[mode]]" || std::regex_match(l, kShows);
    }
    if (!drop) {
      for (const std::string& l : block) out += l + "\n";
    }
    block.clear();
  };
  while (std::getline(in, line)) {
    if (std::regex_match(line, kKey)) continue;
    if (line.empty()) {
      flush();
      out += "\n";
    } else {
      block.push_back(line);
    }
  }
  flush();
  return out;
}

inline const char* kShippedTables[] = {"single", "composite"};
// The two paper tables, loaded once per test binary.
inline const TableSpec& single() {
  static const TableSpec t = load_table(shipped("single"));
  return t;
}
inline const TableSpec& composite() {
  static const TableSpec t = load_table(shipped("composite"));
  return t;
}
// The shipped composite table with its bonus made sequential: [[bonus]].order = `order` (a
// TOML array of the members' names), nothing else changed.
inline TableSpec sequential_composite(
    const std::string& order = "[\"left\", \"middle\", \"right\"]") {
  std::ifstream in(shipped("composite"), std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  std::string text = os.str();
  const std::string bonus = "group = \"abc\"\npoints = 100\n";
  const std::size_t at = text.find(bonus);
  if (at == std::string::npos) throw std::logic_error("test setup: composite's bonus moved");
  text.insert(at + bonus.size(), "order = " + order + "\n");
  return parse_table(text, "sequential.toml");
}

// A 1 m x 1 m box with no gravity and no jitter; two tiny flippers tucked in the bottom
// corners, out of the way. Tests add the walls and obstacles they need.
inline TableSpec open_box(double gravity = 0.0) {
  TableSpec t;
  t.name = "box";
  t.width = 1.0;
  t.height = 1.0;
  t.gravity = gravity;
  t.jitter = 0;
  t.drain_y = -0.5;
  t.max_ball_time = 1000;
  t.stuck_time = 1000;
  t.control = Rect{0, 0, 1, 1};
  FlipperSpec l;
  l.side = "left";
  l.pivot = Vec2(0.02, 0.02);
  l.length = 0.01;
  l.base_radius = 0.002;
  l.tip_radius = 0.001;
  l.rest_angle = 0;
  l.up_angle = 0.5;
  FlipperSpec r = l;
  r.side = "right";
  r.pivot = Vec2(0.98, 0.02);
  r.rest_angle = kPi;
  r.up_angle = kPi - 0.5;
  t.flippers = {l, r};
  t.launcher.position = Vec2(0.5, 0.5);
  t.launcher.speed = 1;
  return t;
}

// A round obstacle at `centre`: a post (no points, no kick) unless the test gives it more.
inline ObstacleSpec make_obstacle(const Vec2& centre, double radius, double restitution = 0.5) {
  ObstacleSpec o;
  o.centre = centre;
  o.radius = radius;
  o.restitution = restitution;
  return o;
}

// A thin arc round `centre`, counter-clockwise from `start` to `end` (radians); restitution
// and thickness as ArcSpec has them unless the test sets them.
inline ArcSpec make_arc(const Vec2& centre, double radius, double start, double end) {
  return ArcSpec{centre, radius, start, end};
}

// The box with its four walls (restitution e, thickness `thick`).
inline TableSpec walled_box(double e = 1.0, double thick = 0.0, double gravity = 0.0) {
  TableSpec t = open_box(gravity);
  WallSpec w;
  w.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};
  w.restitution = e;
  w.thickness = thick;
  t.walls.push_back(w);
  return t;
}

}  // namespace pinball::testing_support
