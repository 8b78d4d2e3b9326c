#pragma once
// A table description: pure data, as read from a TOML file (docs/tables.md has every key).
// Coordinates in metres: x to the right, y up the table (away from the player); angles in
// radians counter-clockwise from +x (the files use degrees).
#include <cstdint>
#include <string>
#include <vector>

#include "pinball/core/types.hpp"

namespace pinball {

struct WallSpec {  // a polyline of segments
  std::vector<Vec2> points;
  double restitution = 0.5;
  double thickness = 0.0;
  bool one_way = false;  // a gate: collides only from the left of each a -> b segment
};

struct ArcSpec {  // a thin curved wall, counter-clockwise from start to end
  Vec2 centre{0, 0};
  double radius = 0;
  double start = 0, end = 0;  // radians
  double restitution = 0.5;
  double thickness = 0.0;
};

struct ObstacleSpec {  // a round obstacle: target, bumper, or guard post (points = 0)
  std::string name;
  Vec2 centre{0, 0};
  double radius = 0;
  double restitution = 0.5;
  int points = 0;     // per collision
  double kick = 0.0;  // m/s added along the normal on a hit (a pop bumper); 0 = passive
  std::string group;  // bonus group, or empty
};

struct FlipperSpec {
  std::string side;  // "left" or "right"
  Vec2 pivot{0, 0};
  double length = 0;
  double base_radius = 0, tip_radius = 0;
  double rest_angle = 0, up_angle = 0;  // radians
  double omega = 75.0;                  // effective angular speed (rad/s) of the strike
  double restitution = 0.5;
};

struct LauncherSpec {
  Vec2 position{0, 0};
  double direction = kPi / 2;  // radians
  double speed = 0;            // m/s
  double random = 0;           // relative: speed * (1 + U(-random, random))
};

struct BonusSpec {
  std::string group;
  int points = 0;
};

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
};

struct TableSpec {
  std::string name;
  std::string description;
  std::string source_path;  // the file it came from (for messages)
  double width = 0, height = 0;
  double gravity = 0;         // m/s^2 along -y (from slope or given)
  double time_step = 0.001;   // s
  double max_ball_time = 90;  // s
  double jitter = 0;          // max deflection of an outgoing direction, radians
  double rest_speed = 0.005;  // m/s: normal speeds below this give resting contact
  double hit_speed = 0.05;    // m/s: slower contacts do not score
  double ball_radius = 0.0135;
  double stuck_time = 3.0;          // s without moving stuck_distance ends the ball
  double stuck_distance = 0.005;    // m
  double drain_y = 0;               // the ball drains when its centre falls below this
  Rect control;                     // the region near the flippers where agents decide
  double decision_interval = 0.01;  // s between agent decisions inside the region
  std::vector<WallSpec> walls;
  std::vector<ArcSpec> arcs;
  std::vector<ObstacleSpec> obstacles;
  std::vector<FlipperSpec> flippers;  // exactly two: left then right
  LauncherSpec launcher;
  std::vector<BonusSpec> bonuses;
  // What the loader found suspicious but loadable, each "file:line:column: warning: ..."
  // (docs/tables.md, "What check-table refuses and warns about"). Not part of the fingerprint.
  std::vector<std::string> warnings;

  // A stable fingerprint of the physical content (not name or path), for agent files.
  std::uint64_t fingerprint() const;
};

}  // namespace pinball
