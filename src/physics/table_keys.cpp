// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The key table: every section's keys, with their types, units, ranges, defaults and meanings
// (table_keys.hpp), and how docs/tables.md writes them.
#include "pinball/physics/table_keys.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "pinball/core/enum_names.hpp"

namespace pinball {

namespace {

using Ref = KeyBound::Ref;
using Kind = KeyDefault::Kind;

constexpr double kBig = 100.0;  // no table coordinate or length is anywhere near 100 m

constexpr KeyBound num(double k) {
  return {k};
}
constexpr KeyBound min_side(double k) {
  return {k, Ref::kMinSide};
}
constexpr KeyBound max_side() {
  return {1, Ref::kMaxSide};
}
constexpr KeyBound height(double k) {
  return {k, Ref::kHeight};
}
constexpr KeyBound time_step() {
  return {1, Ref::kTimeStep};
}
constexpr KeyBound key_value(std::string_view key) {
  return {1, Ref::kKey, key};
}

constexpr KeyDefault required() {
  return {};
}
constexpr KeyDefault value(double v) {
  return {Kind::kValue, v};
}
constexpr KeyDefault text(std::string_view s) {
  return {Kind::kString, 0, s};
}
constexpr KeyDefault entry_name() {
  return {Kind::kEntryName};
}
constexpr KeyDefault same_as(std::string_view key) {
  return {Kind::kKey, 0, key};
}
constexpr KeyDefault computed(std::string_view how) {
  return {Kind::kComputed, 0, how};
}

constexpr TableKey make_key(std::string_view name, KeyType type, std::string_view unit,
                            KeyDefault d, std::string_view meaning) {
  TableKey k;
  k.name = name;
  k.type = type;
  k.unit = unit;
  k.def = d;
  k.meaning = meaning;
  return k;
}
constexpr TableKey number(std::string_view name, std::string_view unit, KeyDefault d, KeyBound lo,
                          KeyBound hi, std::string_view meaning) {
  TableKey k = make_key(name, KeyType::kNumber, unit, d, meaning);
  k.lo = lo;
  k.hi = hi;
  return k;
}
constexpr TableKey integer(std::string_view name, KeyDefault d, double lo, double hi,
                           std::string_view meaning) {
  TableKey k = make_key(name, KeyType::kInteger, "", d, meaning);
  k.lo = num(lo);
  k.hi = num(hi);
  return k;
}
constexpr TableKey string(std::string_view name, KeyDefault d, std::string_view meaning) {
  return make_key(name, KeyType::kString, "", d, meaning);
}
constexpr TableKey boolean(std::string_view name, bool d, std::string_view meaning) {
  return make_key(name, KeyType::kBoolean, "", value(d ? 1 : 0), meaning);
}
// A point in metres; `inside`: it must lie in the playfield (else only within +-kBig).
constexpr TableKey point(std::string_view name, bool inside, std::string_view meaning,
                         KeyType type = KeyType::kPoint) {
  TableKey k = make_key(name, type, "m", required(), meaning);
  k.lo = num(-kBig);
  k.hi = num(kBig);
  k.inside = inside;
  return k;
}
constexpr TableKey ranged(TableKey k, std::string_view range) {
  k.range = range;
  return k;
}
constexpr TableKey non_empty(TableKey k) {
  k.non_empty = true;
  return k;
}
constexpr TableKey one_of(TableKey k, std::string_view choices) {
  k.choices = choices;
  return k;
}
constexpr TableKey shown(TableKey k, std::string_view how) {
  k.def.shown = how;
  return k;
}

constexpr int kMaxPoints = 1000000;
constexpr TableKey kName = string("name", entry_name(), "for events and displays");
constexpr TableKey kRestitution =
    number("restitution", "", value(0.5), num(0), num(1), "fraction of normal speed kept");
constexpr TableKey kThickness = number("thickness", "m", value(0), num(0), num(0.1), "full width");

constexpr TableKey kTableKeys[] = {
    non_empty(string("name", required(), "short name, for messages and summaries")),
    string("description", text(""), "one line for people"),
    number("width", "m", required(), num(0.05), num(10), "playfield width (x)"),
    number("height", "m", required(), num(0.05), num(10), "playfield length up the table (y)"),
    number("slope_deg", "degrees", value(6.5), num(0.1), num(89), "tilt: g = 9.80665 sin(slope)"),
    number("gravity", "m/s^2", computed("(from slope)"), num(0.01), num(100),
           "gravity along the table, instead of slope_deg"),
    number("time_step", "s", value(0.001), num(1e-5), num(0.01), "fixed simulation step"),
    number("max_ball_time", "s", value(90), num(0.1), num(3600), "a ball this long times out"),
    number("jitter_deg", "degrees", value(1.0), num(0), num(10), "random turn after a bounce"),
    number("rest_speed", "m/s", value(0.005), num(0), num(1), "slower contacts rest, no bounce"),
    number("hit_speed", "m/s", value(0.05), num(0), num(10), "slower contacts do not score"),
};
constexpr TableKey kBallKeys[] = {
    number("radius", "m", value(0.0135), num(0.001), min_side(0.25), "ball radius"),
    number("restitution", "", value(0.9), num(0), num(1), "ball on ball (multiball)"),
};
constexpr TableKey kWallKeys[] = {
    ranged(point("points", true, "the polyline's points", KeyType::kPoints), "at least 2 points"),
    kRestitution,
    kThickness,
    boolean("one_way", false, "a gate: collides only from the left of a -> b"),
    number("kick", "m/s", value(0), num(0), num(20), "speed added in a bounce (slingshot)"),
    integer("score", value(0), 0, kMaxPoints, "points per scoring contact"),
    integer("bonus", value(0), 0, kMaxPoints, "added to the end-of-ball bonus per contact"),
    kName,
};
constexpr TableKey kArcKeys[] = {
    point("centre", false, "centre of the circle"),
    number("radius", "m", required(), num(1e-3), num(kBig), "radius of the circle"),
    number("start_deg", "degrees", required(), num(-720), num(720), "where the arc begins"),
    number("end_deg", "degrees", required(), num(-720), num(720), "where it ends (ccw)"),
    kRestitution,
    kThickness,
};
// A [[post]] takes the first four: an obstacle that never scores.
constexpr TableKey kObstacleKeys[] = {
    kName,
    point("centre", true, "centre"),
    number("radius", "m", required(), num(1e-3), min_side(0.5), "radius"),
    kRestitution,
    integer("points", value(0), 0, kMaxPoints, "points per scoring collision"),
    number("kick", "m/s", value(0), num(0), num(20), "speed added in a bounce (pop bumper)"),
    string("group", text(""), "its bonus group"),
    integer("bonus", value(0), 0, kMaxPoints, "added to the end-of-ball bonus per collision"),
};
constexpr TableKey kFlipperKeys[] = {
    one_of(string("side", required(), "which flipper"), "left|right"),
    point("pivot", true, "centre of the base circle"),
    number("length", "m", required(), num(1e-3), max_side(), "pivot to tip centre"),
    number("base_radius", "m", required(), num(1e-4), key_value("length"), "radius at the pivot"),
    number("tip_radius", "m", required(), num(1e-4), key_value("length"), "radius at the tip"),
    number("rest_deg", "degrees", required(), num(-360), num(360), "angle when released"),
    number("up_deg", "degrees", required(), num(-360), num(360), "angle when held"),
    number("omega", "rad/s", value(75.0), num(1), num(1000), "angular speed of the strike"),
    kRestitution,
};
constexpr TableKey kLauncherKeys[] = {
    ranged(point("position", false, "ball centre at launch"),
           "inside the playfield, at least one ball radius from every edge, clear of every "
           "solid, with a way to the drain (below)"),
    number("direction_deg", "degrees", value(90), num(-360), num(360), "launch direction"),
    number("speed", "m/s", required(), num(0.01), num(50), "launch speed (a full plunge)"),
    number("random", "", value(0), num(0), num(0.5), "relative spread of the speed"),
    number("min_speed", "m/s", same_as("speed"), num(0.01), key_value("speed"),
           "the softest plunge"),
};
constexpr TableKey kDrainKeys[] = {
    number("y", "m", required(), height(-1), height(1), "a ball below this drains"),
};
constexpr TableKey kControlKeys[] = {
    ranged(point("region", false, "[x0, y0, x1, y1]: where agents decide", KeyType::kNumbers4),
           "`x0 < x1`, `y0 < y1`, both corners inside the playfield"),
    number("decision_interval", "s", value(0.01), time_step(), num(1), "time between decisions"),
};
constexpr TableKey kStuckKeys[] = {
    number("time", "s", value(3.0), num(0.1), num(3600), "still this long: stuck"),
    number("distance", "m", value(0.005), num(0), num(1), "how far counts as moving"),
};
constexpr TableKey kBonusKeys[] = {
    ranged(non_empty(string("group", required(), "the group this bonus is for")),
           "non-empty; at least one obstacle, drop target or rollover must have this `group`"),
    shown(integer("points", value(0), 0, kMaxPoints, "paid when the group is complete"),
          "required unless `multiplier` or `extra_ball` is given"),
    integer("multiplier", value(0), 0, 10, "added to the bonus multiplier"),
    boolean("extra_ball", false, "completing the group earns an extra ball"),
    ranged(make_key("order", KeyType::kStrings, "", computed("none (any order)"),
                    "the members' names in the order they must be struck"),
           "each member of the group exactly once, by name; not with drop targets or the "
           "`lane_change` group"),
};
constexpr TableKey kDropTargetKeys[] = {
    kName,
    ranged(point("a", true, "one end of the face"), "inside the playfield, at least 1 mm apart"),
    ranged(point("b", true, "the other end"), "inside the playfield, at least 1 mm apart"),
    number("thickness", "m", value(0.01), num(0.001), num(0.1), "full thickness"),
    number("restitution", "", value(0.3), num(0), num(1), "fraction of normal speed kept"),
    integer("points", value(0), 0, kMaxPoints, "points when knocked down"),
    integer("bonus", value(0), 0, kMaxPoints, "added to the end-of-ball bonus"),
    string("group", text(""), "its bank"),
};
constexpr TableKey kRolloverKeys[] = {
    kName,
    point("centre", true, "centre"),
    number("radius", "m", value(0.01), num(0.001), min_side(0.25), "reach for the ball's centre"),
    integer("points", value(0), 0, kMaxPoints, "points per pass"),
    integer("bonus", value(0), 0, kMaxPoints, "added to the end-of-ball bonus per pass"),
    string("group", text(""), "its group"),
    string("label", text(""), "drawn beside it"),
    boolean("spinner", false, "a spinner: `points` per turn, more turns the faster the ball"),
};
constexpr TableKey kModeKeys[] = {
    non_empty(string("name", required(), "shown while it runs")),
    ranged(make_key("shots", KeyType::kStrings, "", required(), "the elements whose hits count"),
           "names of scoring obstacles, named walls, drop targets, rollovers, saucers, ramps or "
           "orbits"),
    integer("count", value(1), 1, 1000, "hits to complete it"),
    number("time", "s", value(30), num(1), num(600), "ball time to complete it in"),
    integer("points", value(0), 0, kMaxPoints, "the award on completion"),
    integer("shot_points", value(0), 0, kMaxPoints, "added to each counted hit"),
};
constexpr TableKey kSaucerKeys[] = {
    kName,
    point("centre", true, "where a captured ball is held"),
    number("radius", "m", value(0.012), num(0.001), min_side(0.25), "reach for the ball's centre"),
    number("max_speed", "m/s", value(2.5), num(0.01), num(50), "a faster ball rolls over it"),
    number("eject_deg", "degrees", value(90), num(-360), num(360), "direction of the kick out"),
    number("eject_speed", "m/s", required(), num(0.01), num(20), "speed of the kick out"),
};
constexpr TableKey kShotLights =
    ranged(string("lights", text(""), "what making it lights or advances"),
           "`\"lock\"`, `\"kickback\"`, `\"extra_ball\"` or a [[bonus]] group");
constexpr TableKey kRampKeys[] = {
    kName,
    ranged(point("path", true, "its centreline, entrance first", KeyType::kPoints),
           "at least 2 points; rising to its top, then falling (no dip)"),
    ranged(number("width", "m", value(0.034), num(0.001), min_side(0.5), "between the rails"),
           "above the ball's diameter"),
    number("rail_thickness", "m", value(0.004), num(0.001), num(0.05), "each rail's width"),
    number("rail_restitution", "", value(0.5), num(0), num(1), "the rails' bounce"),
    boolean("gate", true, "an entrance gate: nothing enters by the exit"),
    ranged(number("time", "s", value(3.0), num(0), num(600), "entrance to exit within this"),
           "above 0 .. 600"),
    integer("points", value(0), 0, kMaxPoints, "points when made"),
    kShotLights,
};
constexpr TableKey kOrbitKeys[] = {
    kName,
    ranged(string("entry", required(), "the rollover passed first"), "a [[rollover]]'s name"),
    ranged(string("exit", required(), "the rollover passed second"), "a [[rollover]]'s name"),
    boolean("either_way", false, "exit then entry counts too"),
    ranged(number("time", "s", value(2.0), num(0), num(600), "from the first to the second"),
           "above 0 .. 600"),
    integer("points", value(0), 0, kMaxPoints, "points when made"),
    kShotLights,
};
constexpr TableKey kLampKeys[] = {
    kName,
    point("centre", true, "centre"),
    number("radius", "m", value(0.012), num(0.001), min_side(0.25), "size"),
    one_of(string("shape", text("circle"), "its outline"), "circle|arrow|triangle|rect"),
    number("angle_deg", "degrees", value(90), num(-360), num(360), "where it points"),
    ranged(string("colour", text("#ffcc33"), "its colour when lit"), "`\"#rrggbb\"`"),
    string("label", text(""), "text on or beside it"),
    ranged(string("shows", required(), "what lights it"), "see below"),
};
constexpr TableKey kRulesKeys[] = {
    number("ball_save", "s", value(0.0), num(0), num(60), "a drain this soon gives the ball back"),
    integer("max_multiplier", value(1), 1, 10, "cap of the bonus multiplier"),
    integer("max_extra_balls", value(1), 0, 10, "extra balls a game can earn"),
    ranged(string("skill_shot", text(""), "the skill-shot group"), "a group of rollovers only"),
    integer("skill_points", value(0), 0, kMaxPoints, "the skill shot's award"),
    number("skill_window", "s", value(4.0), num(0.1), num(60), "time to make the skill shot"),
    ranged(string("lane_change", text(""), "the group the flipper buttons shift"),
           "a group of 2 or more rollovers only"),
    ranged(string("mode_start", text(""), "where the next [[mode]] starts"),
           "an element's name; needs a [[mode]]"),
    integer("extra_ball_modes", value(0), 0, 100,
            "modes completed that light the extra ball at `mode_start` (0: never)"),
    ranged(string("lock", text(""), "where a ball locks while the lock is lit"),
           "an element's name; with `locks` and `lock_lit_by`"),
    ranged(string("lock_lit_by", text(""), "the group whose completion lights the lock"),
           "a [[bonus]] group"),
    integer("locks", value(0), 0, 3, "balls locked before the next lock shot starts multiball"),
    integer("multiball_balls", value(3), 2, 4, "balls in play in multiball"),
    number("multiball_save", "s", value(10), num(0), num(60),
           "a ball drained this soon after multiball starts comes back"),
    ranged(make_key("jackpot", KeyType::kStrings, "", computed("none"),
                    "the shots that score the jackpot during multiball"),
           "elements' names"),
    integer("jackpot_points", value(0), 0, kMaxPoints, "the first jackpot"),
    integer("jackpot_step", value(0), 0, kMaxPoints, "added to the jackpot each time"),
    integer("replay_score", value(0), 0, 1000000000, "a free game at this score (0: none)"),
    boolean("match", false, "a match draw at game over"),
    ranged(string("kickback", text(""), "an outlane rollover that kicks the ball back up"),
           "a rollover's name; with `kickback_lit_by`"),
    ranged(string("kickback_lit_by", text(""), "the group whose completion lights the kickback"),
           "a [[bonus]] group"),
    number("kickback_speed", "m/s", value(3.0), num(0.1), num(20), "the kick, up the table"),
    number("saucer_hold", "s", value(1.0), num(0), num(10), "a saucer holds a ball this long"),
    number("spin_speed", "m/s", value(0.25), num(0.01), num(10), "ball speed per spinner turn"),
};
constexpr TableKey kNudgeKeys[] = {
    number("speed", "m/s", required(), num(0.01), num(2), "velocity change of a nudge"),
    number("window", "s", value(1.5), num(0), num(10), "a nudge this soon is a warning"),
    integer("warnings", value(2), 0, 10, "the next warning after these tilts"),
};

// In the order the "unknown key" message lists them.
constexpr TableSection kSections[] = {
    {"table", false, true, kTableKeys},
    {"ball", false, false, kBallKeys},
    {"wall", true, false, kWallKeys},
    {"arc", true, false, kArcKeys},
    {"obstacle", true, false, kObstacleKeys},
    {"post", true, false, std::span<const TableKey>(kObstacleKeys).first(4)},
    {"flipper", true, true, kFlipperKeys},
    {"launcher", false, true, kLauncherKeys},
    {"drain", false, true, kDrainKeys},
    {"control", false, true, kControlKeys},
    {"bonus", true, false, kBonusKeys},
    {"stuck", false, false, kStuckKeys},
    {"drop_target", true, false, kDropTargetKeys},
    {"rollover", true, false, kRolloverKeys},
    {"lamp", true, false, kLampKeys},
    {"saucer", true, false, kSaucerKeys},
    {"ramp", true, false, kRampKeys},
    {"orbit", true, false, kOrbitKeys},
    {"mode", true, false, kModeKeys},
    {"rules", false, false, kRulesKeys},
    {"nudge", false, false, kNudgeKeys},
};

std::string format_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string describe_bound(const KeyBound& b) {
  switch (b.ref) {
    case Ref::kNone:
      return format_number(b.k);
    case Ref::kMinSide:
    case Ref::kMaxSide: {
      std::string s = b.ref == Ref::kMinSide ? "min(W, H)" : "max(W, H)";
      if (b.k != 1) s.append("/").append(format_number(1 / b.k));  // in steps: PR105329
      return s;
    }
    case Ref::kHeight:
      return b.k == 1 ? "H" : b.k == -1 ? "-H" : format_number(b.k) + " H";
    case Ref::kTimeStep:
      return "time_step";
    case Ref::kKey:
      return std::string(b.key);
  }
  return "?";
}

}  // namespace

std::span<const TableSection> table_sections() {
  return kSections;
}

const TableSection* find_section(std::string_view name) {
  for (const TableSection& s : kSections) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const TableKey* find_key(const TableSection& s, std::string_view name) {
  for (const TableKey& k : s.keys) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

std::string describe_type(KeyType t) {
  static constexpr auto kNames =
      enum_names<KeyType::kStrings>({"string", "number", "integer", "boolean", "point",
                                     "array of points", "array of 4 numbers", "array of strings"});
  return kNames[t];
}

std::string describe_choices(std::string_view choices) {
  const auto list = split_choices(choices);
  std::string s;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i > 0) s += i + 1 == list.size() ? " or " : ", ";
    s.append("\"").append(list[i]).append("\"");  // in steps: GCC 12 warns falsely (PR105329)
  }
  return s;
}

std::string describe_range(const TableKey& k) {
  if (!k.range.empty()) return std::string(k.range);
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      return describe_bound(k.lo) + " .. " + describe_bound(k.hi);
    case KeyType::kPoint:
    case KeyType::kPoints:
    case KeyType::kNumbers4:
      return k.inside ? "inside the playfield"
                      : describe_bound(k.lo) + " .. " + describe_bound(k.hi);
    case KeyType::kString:
      return !k.choices.empty() ? describe_choices(k.choices) : k.non_empty ? "non-empty" : "";
    case KeyType::kBoolean:
    case KeyType::kStrings:
      return "";
  }
  return "";
}

std::string describe_default(const TableKey& k, const TableSection& s) {
  if (!k.def.shown.empty()) return std::string(k.def.shown);
  switch (k.def.kind) {
    case Kind::kRequired:
      return "required";
    case Kind::kValue:
      if (k.type == KeyType::kBoolean) return k.def.value != 0 ? "true" : "false";
      return format_number(k.def.value);
    case Kind::kString:
      return std::string("\"").append(k.def.text).append("\"");
    case Kind::kEntryName:
      return std::string(s.name) + "[i]";
    case Kind::kKey:
    case Kind::kComputed:
      return std::string(k.def.text);
  }
  return "?";
}

std::vector<std::string_view> split_choices(std::string_view c) {
  std::vector<std::string_view> out;
  for (std::size_t i = 0; i <= c.size();) {
    const std::size_t bar = std::min(c.find('|', i), c.size());
    out.push_back(c.substr(i, bar - i));
    i = bar + 1;
  }
  return out;
}

}  // namespace pinball
