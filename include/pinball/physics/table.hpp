// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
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
  double kick = 0.0;     // m/s added along the normal on a hit (a slingshot); 0 = passive
  int score = 0;         // points per scoring contact
  int bonus = 0;         // added to the end-of-ball bonus per scoring contact
  std::string name;      // for events and displays; empty: "wall[i]"
  // A rail or the exit gate the loader made for ramp `ramp` (TableSpec::ramps), or -1: a
  // [[wall]] of the file. Drawn with its ramp, not as a wall.
  int ramp = -1;
};

struct ArcSpec {  // a thin curved wall, counter-clockwise from start to end
  Vec2 centre{0, 0};
  double radius = 0;
  double start = 0, end = 0;  // radians
  double restitution = 0.5;
  double thickness = 0.0;
};

// The names and small languages of a table file, resolved once (resolve_spec, below): every
// reader of a TableSpec uses these typed fields, never the strings they came from. The strings
// stay, as the file has them: the fingerprint hashes some of them, and messages quote them.

// An element's bonus group: `group` is the index of the [[bonus]] whose group the element
// names (TableSpec::bonuses), `bit` its bit in that group (Game::group_progress). -1, -1: in no
// group that has a bonus.
struct GroupRef {
  int group = -1;
  int bit = -1;
  bool operator==(const GroupRef&) const = default;
};

// A colour as "#rrggbb" gives it.
struct Rgb24 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb24&) const = default;
};

struct ObstacleSpec {  // a round obstacle: target, bumper, or guard post (points = 0)
  std::string name;
  Vec2 centre{0, 0};
  double radius = 0;
  double restitution = 0.5;
  int points = 0;     // per collision
  double kick = 0.0;  // m/s added along the normal on a hit (a pop bumper); 0 = passive
  std::string group;  // bonus group, or empty
  int bonus = 0;      // added to the end-of-ball bonus per scoring contact
  GroupRef member;    // resolved from `group` (resolve_spec)
};

// A drop target: a thick segment, solid while standing; a scoring hit knocks it down (it no
// longer collides) until its bank (its bonus group) is completed and stands up again.
struct DropTargetSpec {
  std::string name;
  Vec2 a{0, 0}, b{0, 0};  // the target's face, end to end
  double thickness = 0.01;
  double restitution = 0.3;
  int points = 0;
  int bonus = 0;
  std::string group;  // its bank: a [[bonus]] group, or empty (then it stands up each ball)
  GroupRef member;    // resolved from `group` (resolve_spec)
};

// A rollover sensor: the ball's centre entering the circle triggers it; it never collides.
struct RolloverSpec {
  std::string name;
  Vec2 centre{0, 0};
  double radius = 0.01;
  int points = 0;
  int bonus = 0;
  std::string group;  // bonus group, or empty
  std::string label;  // drawn beside it ("A", "B", ...)
  // A spinner: a blade across a lane that a passing ball spins, `points` per turn; the turns
  // grow with the ball's speed (Game: one per spin_speed m/s, 1 to 20).
  bool spinner = false;
  GroupRef member;  // resolved from `group` (resolve_spec)
  // A hidden sensor the loader made for ramp `ramp` (its entrance or exit): never drawn,
  // scores nothing, no rollover event; only the ramp's rule reads it (Game). -1: a
  // [[rollover]] of the file.
  int ramp = -1;
};

// A named element of the table that a rule refers to ([rules].mode_start, lock, jackpot,
// kickback, [[mode]].shots), resolved by name (resolve_spec): a scoring obstacle, a named wall,
// a drop target, a rollover or a saucer. kNone: no name given, or none that matches.
struct ShotRef {
  enum class Kind : std::uint8_t {
    kNone,
    kObstacle,
    kWall,
    kDropTarget,
    kRollover,
    kSaucer,
    kRamp,   // a [[ramp]] made (TableSpec::ramps)
    kOrbit,  // an [[orbit]] made (TableSpec::orbits)
  };
  Kind kind = Kind::kNone;
  int index = -1;  // into the spec's vector of that kind
  bool operator==(const ShotRef&) const = default;
};

// A mode (a mission): started at [rules].mode_start, it asks for `count` scoring hits of its
// shots within `time` seconds, for `points` (docs/tables.md, [[mode]]).
struct ModeSpec {
  std::string name;                // shown while it runs
  std::vector<std::string> shots;  // the elements whose hits count
  int count = 1;                   // hits to complete it
  double time = 30;                // s of ball time to do it in
  int points = 0;                  // the award on completion
  int shot_points = 0;             // added to each counted hit while it runs
  std::vector<ShotRef> targets;    // resolved from `shots` (resolve_spec)
};

// A kickout saucer (scoop): a ball whose centre enters the circle slower than max_speed is held
// at the centre, at rest, until World::eject sends it out (docs/tables.md, [[saucer]]).
struct SaucerSpec {
  std::string name;
  Vec2 centre{0, 0};
  double radius = 0.012;   // m: the reach for the ball's centre
  double max_speed = 2.5;  // m/s: a faster ball rolls over it
  double eject_angle = 0;  // radians: the direction of the kick out
  double eject_speed = 0;  // m/s
};

// What a made ramp or orbit lights or advances (RampSpec::lights), resolved.
struct ShotLights {
  enum class Kind : std::uint8_t {
    kNothing,    // "" (not given)
    kLock,       // "lock": lights the lock ([rules].lock)
    kKickback,   // "kickback": lights the kickback ([rules].kickback)
    kExtraBall,  // "extra_ball": lights the extra ball at [rules].mode_start
    kGroup,      // a [[bonus]] group: marks its next member (as a hit of that member would)
    kUnknown,    // none of these (a table file cannot have it; the loader refuses it)
  };
  Kind kind = Kind::kNothing;
  int group = -1;  // kGroup: index into TableSpec::bonuses
  bool operator==(const ShotLights&) const = default;
};

// A ramp (docs/tables.md, [[ramp]]): a lane between two rails, made from its centreline by
// the loader, drawn raised. Made when a ball passes its entrance sensor and then its exit
// sensor within `time`. The loader appends its rails (and, with `gate`, a one-way wall across
// its exit end that nothing enters by) to TableSpec::walls and its two sensors to
// TableSpec::rollovers, each marked with the ramp's index.
struct RampSpec {
  std::string name;
  std::vector<Vec2> path;  // the centreline, entrance first
  double width = 0.034;    // m between the rails' faces
  double rail_thickness = 0.004;
  double rail_restitution = 0.5;
  bool gate = true;
  double time = 3.0;
  int points = 0;
  std::string lights;  // "", "lock", "kickback", "extra_ball" or a [[bonus]] group
  // Made by the loader: indices into TableSpec::rollovers (the sensors) and walls (rails).
  int entrance = -1, exit = -1;
  int left_rail = -1, right_rail = -1, exit_gate = -1;
  ShotLights lit;  // resolved from `lights` (resolve_spec)
};

// An orbit (docs/tables.md, [[orbit]]): a shot made of two rollovers passed in order, entry
// then exit, within `time` (with either_way, exit then entry too).
struct OrbitSpec {
  std::string name;
  std::string entry, exit;  // [[rollover]] names
  bool either_way = false;
  double time = 2.0;
  int points = 0;
  std::string lights;
  int entry_rollover = -1, exit_rollover = -1;  // resolved (resolve_spec); -1: no such rollover
  ShotLights lit;
};

enum class LampShape : std::uint8_t { kCircle, kArrow, kTriangle, kRect };

// What lights a lamp, as `shows` says it (LampSpec::shows), resolved.
struct LampShows {
  enum class Kind : std::uint8_t {
    kUnknown,     // none of the below (a table file cannot have it; Game refuses it)
    kBallSave,    // "ball_save"
    kExtraBall,   // "extra_ball"
    kTilt,        // "tilt"
    kMultiplier,  // "multiplier:N": the bonus multiplier is at least N
    kMember,      // "member:NAME": element NAME is marked in its group
    kSkill,       // "skill:NAME": rollover NAME is the lit skill-shot lane
    kLock,        // "lock": the lock is lit
    kMultiball,   // "multiball": multiball is on (its jackpots are lit)
    kKickback,    // "kickback": the kickback is lit
    kExtraLit,    // "extra_ball_lit": an extra ball waits at [rules].mode_start
    kMode,        // "mode:N": mode N (from 1, file order) runs, or was completed this game
  };
  Kind kind = Kind::kUnknown;
  int multiplier = 0;  // kMultiplier: N (0 if N is not a number)
  GroupRef member;     // kMember: the element's group and bit (-1, -1: no such member)
  int rollover = -1;   // kSkill: index into TableSpec::rollovers (-1: none of the group's)
  int mode = -1;       // kMode: index into TableSpec::modes (-1: no such mode)
  bool operator==(const LampShows&) const = default;
};

// A lamp (an insert in the playfield art) lit by the game's state; see docs/tables.md.
struct LampSpec {
  std::string name;
  Vec2 centre{0, 0};
  double radius = 0.012;
  std::string shape = "circle";  // circle, arrow, triangle, rect
  double angle = kPi / 2;        // arrow / triangle direction, radians
  std::string colour = "#ffcc33";
  std::string label;
  // What lights it: "ball_save", "extra_ball", "tilt", "multiplier:N" (the bonus multiplier
  // is at least N), "member:NAME" (element NAME is marked in its group), "skill:NAME" (NAME is
  // the lit skill-shot lane).
  std::string shows;
  // Resolved from the three strings above (resolve_spec). A shape or colour the loader would
  // refuse resolves to the defaults, a circle of #ffcc33.
  LampShape outline = LampShape::kCircle;
  Rgb24 rgb{0xff, 0xcc, 0x33};
  LampShows lit_by;
};

enum class FlipperSide : std::uint8_t { kLeft = 0, kRight = 1 };

struct FlipperSpec {
  std::string side;  // "left" or "right"
  // Resolved from `side` (resolve_spec); a side neither "left" nor "right" is taken from the
  // flipper's place in TableSpec::flippers (left first).
  FlipperSide hand = FlipperSide::kLeft;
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
  double speed = 0;            // m/s: the fixed launcher's speed, and a full plunge's
  double random = 0;           // relative: speed * (1 + U(-random, random))
  // A person's plunger: a plunge of strength s in [0, 1] launches at
  // min_speed + (speed - min_speed) s (times the same random factor). min_speed = speed: no
  // plunger skill (agents always launch at strength 1).
  double min_speed = 0;
  bool has_plunger() const { return min_speed < speed; }
};

struct BonusSpec {  // what completing a group pays
  std::string group;
  int points = 0;
  int multiplier = 0;       // added to the end-of-ball bonus multiplier
  bool extra_ball = false;  // an extra ball (shoot again)
  // A sequential group ([[bonus]].order): the members' bits (their index in the group:
  // obstacles, drop targets, rollovers, each in file order) in the order they must be struck.
  // Empty: any order. The rule itself is Game::advances_group.
  std::vector<int> order;
};

// Rules people know, as data; all off by default (the paper's tables use none of them).
struct RulesSpec {
  double ball_save = 0;     // s after a launch during which a drain gives the ball back
  int max_multiplier = 1;   // cap of the end-of-ball bonus multiplier
  int max_extra_balls = 1;  // extra balls a game can earn
  std::string skill_shot;   // a group of rollovers: one is lit at launch ...
  int skill_points = 0;     // ... and is worth this if it is the first the launch rolls over
  double skill_window = 4;  // s after the launch
  std::string lane_change;  // a group of rollovers whose lit lanes the flipper buttons shift
  // Resolved (resolve_spec): the index in TableSpec::bonuses of the group each names, or -1
  // (none named, or a group without a bonus).
  int skill_group = -1;
  int lane_group = -1;

  // Progress through a game (docs/tables.md, "Modes, multiball and awards"); all off unless
  // given. Elements are named (ShotRef); groups are [[bonus]] groups.
  std::string mode_start;      // where the next mode starts, when none runs; a lit extra ball
                               // is collected here too
  int extra_ball_modes = 0;    // modes completed that light the extra ball (0: never)
  std::string lock;            // where a ball locks while the lock is lit ...
  std::string lock_lit_by;     // ... which completing this group does
  int locks = 0;               // balls locked, then one more shot to the lock starts multiball
  int multiball_balls = 3;     // balls in play in multiball
  double multiball_save = 10;  // s after a multiball starts during which a drained ball returns
  std::vector<std::string> jackpot;  // shots that score the jackpot during multiball
  int jackpot_points = 0;            // the first jackpot, then jackpot_step more each time
  int jackpot_step = 0;
  std::int64_t replay_score = 0;  // a free game when the game's score reaches it (0: none)
  bool match = false;             // a match draw at game over (the score's last two digits)
  std::string kickback;           // an outlane rollover that kicks the ball back up while lit ...
  std::string kickback_lit_by;    // ... which completing this group does
  double kickback_speed = 3.0;    // m/s, straight up the table
  double saucer_hold = 1.0;       // s a saucer holds a ball before it kicks it out
  double spin_speed = 0.25;       // m/s of ball speed per spinner turn
  // Resolved (resolve_spec).
  ShotRef mode_start_at, lock_at;
  std::vector<ShotRef> jackpot_at;
  int kickback_rollover = -1;  // index into TableSpec::rollovers
  int lock_lit_group = -1, kickback_lit_group = -1;
  // Whether any of the above is on (the fingerprint and the game's fast paths).
  bool progress_rules() const {
    return !mode_start.empty() || !lock.empty() || replay_score > 0 || match || !kickback.empty();
  }
};

struct NudgeSpec {      // a person's nudge: a push of the table, felt as an impulse on the ball
  double speed = 0;     // m/s given to the ball; 0: no nudging on this table
  double window = 1.5;  // s: a nudge this soon after the previous one is a warning ...
  int warnings = 2;     // ... and the one after this many warnings in a ball tilts
  bool enabled() const { return speed > 0; }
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
  std::vector<DropTargetSpec> drop_targets;
  std::vector<RolloverSpec> rollovers;
  std::vector<LampSpec> lamps;
  std::vector<SaucerSpec> saucers;
  std::vector<RampSpec> ramps;
  std::vector<OrbitSpec> orbits;
  double ball_restitution = 0.9;      // ball on ball (several balls in play)
  std::vector<FlipperSpec> flippers;  // exactly two: left then right
  LauncherSpec launcher;
  std::vector<BonusSpec> bonuses;
  std::vector<ModeSpec> modes;
  RulesSpec rules;
  NudgeSpec nudge;
  // What the loader found suspicious but loadable, each "file:line:column: warning: ..."
  // (docs/tables.md, "What check-table refuses and warns about"). Not part of the fingerprint.
  std::vector<std::string> warnings;

  // A stable fingerprint of the physical content (not name or path), for agent files.
  std::uint64_t fingerprint() const;
};

// The roll-back rule (docs/tables.md, "Roll-back"): a ball lying still (under 5 cm/s) within
// one ball radius of the launcher, more than 0.05 s after it was put in play, did not leave the
// shooter lane. The game takes it off to be launched again (Game::step, Game::rolled_back); the
// table check refuses a table whose launch at full strength ends this way
// (src/physics/table_check.cpp), since its every ball would be rolled back for ever.
inline bool launch_rolled_back(const TableSpec& t, const Vec2& position, const Vec2& velocity,
                               double ball_time) {
  const double r = t.ball_radius;
  return (position - t.launcher.position).squaredNorm() < r * r && ball_time > 0.05 &&
         velocity.squaredNorm() < 0.05 * 0.05;
}

// The composite state (the paper's composite task): one bit per member of a bonus group, that
// is per obstacle, drop target and rollover whose `group` has a [[bonus]], group after group
// in [[bonus]] order (Game::composite_state). Agents that learn over it index 2^members
// values with it as it is, so this is the rule for all of them: the loader refuses a table
// whose groups hold more members in all (docs/tables.md, [[bonus]]), Game refuses to run one,
// and the agents size their tables by composite_members(), with no aliasing. 12 is what the
// agents capped at before there was one rule (2^12 composite values multiply a tabular
// agent's states, which must stay within 2^28); the shipped tables have 3 (composite) and 6
// (arcade).
constexpr int kMaxCompositeMembers = 12;

// How many bits the composite state of `t` (resolved: resolve_spec) has: its members over all
// bonus groups.
inline int composite_members(const TableSpec& t) {
  int n = 0;
  for (const auto& o : t.obstacles) n += o.member.group >= 0;
  for (const auto& d : t.drop_targets) n += d.member.group >= 0;
  for (const auto& r : t.rollovers) n += r.member.group >= 0;
  return n;
}

// Resolves the names and small languages of `t` into its typed fields: each element's bonus
// group and bit (GroupRef), [rules].skill_shot and lane_change, each lamp's shape, colour and
// what it shows, each flipper's side. The one place they are read: parse_table calls it, and
// so does World on the copy it keeps, so a TableSpec made in code is resolved too. It only
// reads the strings: a name that matches nothing resolves to -1 (or kUnknown), never an
// error (the loader's messages, with their file positions, say what is wrong). Idempotent.
void resolve_spec(TableSpec& t);

}  // namespace pinball
