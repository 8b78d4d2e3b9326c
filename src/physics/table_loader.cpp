// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/table_loader.hpp"

#include <sys/stat.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "pinball/core/text.hpp"
#include "pinball/physics/table_keys.hpp"
#include "table_check.hpp"

namespace pinball {

namespace {

constexpr std::size_t kMaxTableBytes = 1 << 20;  // a table is a few kB; refuse giants early

struct Pos {
  std::uint32_t line = 1, column = 1;
};

Pos pos_of(const toml::source_region& r) {
  if (r.begin.line == 0) return {};
  return {r.begin.line, r.begin.column};
}

// Reads typed, range-checked values and reports every problem at its file position.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(Pos p, const std::string& what) const {
    std::ostringstream os;
    os << file_ << ":" << p.line << ":" << p.column << ": " << what;
    throw TableError(os.str());
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& what) const {
    fail(pos_of(n.source()), what);
  }

  const toml::table& table_at(const toml::node& n, const std::string& where) const {
    if (!n.is_table()) fail(n, where + " must be a table");
    return *n.as_table();
  }

  void check_keys(const toml::table& t, const std::vector<std::string_view>& allowed,
                  const std::string& where) const {
    for (auto&& [k, v] : t) {
      bool ok = false;
      for (auto a : allowed) ok = ok || k.str() == a;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        const bool section = v.is_table() || v.is_array_of_tables();
        fail(pos_of(k.source()), std::string(section ? "unknown section '" : "unknown key '") +
                                     std::string(k.str()) + "' in " + where + " (allowed: " + list +
                                     ")");
      }
    }
  }

  const toml::node* need(const toml::table& t, std::string_view key,
                         const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) fail(pos_of(t.source()), "missing required key '" + std::string(key) + "' in " + where);
    return n;
  }

  double to_number(const toml::node& n, const std::string& what, double lo, double hi) const {
    double x;
    if (n.is_integer()) {
      x = static_cast<double>(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      x = n.as_floating_point()->get();
    } else {
      fail(n, what + " must be a number, not " + type_name(n));
    }
    if (!std::isfinite(x)) fail(n, what + " must be finite, not " + std::to_string(x));
    if (x < lo || x > hi) {
      std::ostringstream os;
      os << what << " = " << x << " is out of range [" << lo << ", " << hi << "]";
      fail(n, os.str());
    }
    return x;
  }

  double number(const toml::table& t, std::string_view key, const std::string& where, double lo,
                double hi) const {
    return to_number(*need(t, key, where), where + "." + std::string(key), lo, hi);
  }
  double number_or(const toml::table& t, std::string_view key, const std::string& where, double def,
                   double lo, double hi) const {
    const toml::node* n = t.get(key);
    return n ? to_number(*n, where + "." + std::string(key), lo, hi) : def;
  }

  int integer_or(const toml::table& t, std::string_view key, const std::string& where, int def,
                 int lo, int hi) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    const std::string what = where + "." + std::string(key);
    if (!n->is_integer()) fail(*n, what + " must be an integer, not " + type_name(*n));
    const auto x = n->as_integer()->get();
    if (x < lo || x > hi) {
      fail(*n, what + " = " + std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
    }
    return static_cast<int>(x);
  }

  std::string string_or(const toml::table& t, std::string_view key, const std::string& where,
                        const std::string& def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_string()) {
      fail(*n, where + "." + std::string(key) + " must be a string, not " + type_name(*n));
    }
    return n->as_string()->get();
  }

  bool bool_or(const toml::table& t, std::string_view key, const std::string& where,
               bool def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_boolean()) {
      fail(*n, where + "." + std::string(key) + " must be true or false, not " + type_name(*n));
    }
    return n->as_boolean()->get();
  }

  Vec2 to_point(const toml::node& n, const std::string& what, double lo, double hi) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2) fail(n, what + " must be a point [x, y] (metres)");
    return Vec2(to_number(*a->get(0), what + "[0]", lo, hi),
                to_number(*a->get(1), what + "[1]", lo, hi));
  }
  Vec2 point(const toml::table& t, std::string_view key, const std::string& where, double lo,
             double hi) const {
    return to_point(*need(t, key, where), where + "." + std::string(key), lo, hi);
  }

  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::table:
        return "a table";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a float";
      case toml::node_type::boolean:
        return "a boolean";
      default:
        return "a date or time";
    }
  }

  // Calls f(table, where) for each entry of an array of tables [[key]].
  template <typename F>
  void each_table(const toml::table& root, std::string_view key, F&& f) const {
    const toml::node* n = root.get(key);
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr)
      fail(*n,
           "'" + std::string(key) + "' must be an array of tables [[" + std::string(key) + "]]");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
      f(table_at(*arr->get(i), where), where);
    }
  }

 private:
  std::string file_;
};

constexpr double kBig = 100.0;  // no table coordinate or length is anywhere near 100 m

// ---- the ASCII rule ------------------------------------------------------------------------
//
// toml++ 3.3.0 (Debian 12) has undefined behaviour on some non-ASCII input (marzer/
// tomlplusplus#190, #295, fixed upstream after 3.3.0): is_non_ascii_horizontal_whitespace
// (toml++/impl/unicode_autogenerated.h) reaches TOML_UNREACHABLE (__builtin_unreachable) for
// U+00A1..U+0499, U+2C5E..U+3057 (but U+3000) and U+FB26..U+FEFE, a typo such as `café = 1`
// among them. It returns false at once for every code point below U+00A0 (its first test),
// before that path. Refusing every byte of
// 0x80 or above before toml++ sees the text keeps it off that path, for these reasons:
//  - it is the only such function compiled in: the other non-ASCII tests in the file are
//    is_non_ascii_vertical_whitespace (three comparisons, defined everywhere) and the Unicode
//    bare-key tests, which exist only under TOML_LANG_UNRELEASED (not defined here);
//  - every caller (is_horizontal_whitespace, is_whitespace, is_value_terminator, and
//    consume_leading_whitespace, all in toml++/impl/parser.inl) passes it `*cp`, the code point
//    the UTF-8 reader decoded from the input, never a computed value;
//  - the reader turns a byte below 0x80 into the code point of the same value (its ASCII fast
//    path copies the bytes; its decoder maps a single byte below 0x80 to itself), so ASCII text
//    gives only code points below U+0080 < U+00A0;
//  - a \uXXXX or \UXXXXXXXX escape is decoded from ASCII hex digits into a value that is
//    checked for surrogates and U+10FFFF and appended to the string as UTF-8 bytes
//    (parse_basic_string), never passed to a whitespace test.
// The one exception is a UTF-8 byte-order mark at the very start, which toml++ skips before
// decoding anything (utf8_byte_stream's constructor), so it is allowed. Non-ASCII text in a
// name or description is written as \uXXXX escapes ("caf\u00e9"), which reach the TableSpec
// as UTF-8. The tripwire fuzz (tools/fuzz.sh --tripwire, a copy of toml++ that traps on any
// non-ASCII code point given to that function) is the regression check.
constexpr std::string_view kByteOrderMark = "\xef\xbb\xbf";

// The code point of the UTF-8 sequence at the start of `s`, or -1 if it is not valid UTF-8.
long decode_utf8(std::string_view s) {
  const auto b = [&](std::size_t i) {
    return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u;
  };
  const unsigned lead = b(0);
  const std::size_t n = lead >= 0xf0 && lead < 0xf5 ? 4 : lead >= 0xe0 ? 3 : lead >= 0xc2 ? 2 : 0;
  if (n == 0 || lead >= 0xf5) return -1;
  long cp = static_cast<long>(lead & (0x7fu >> n));
  for (std::size_t i = 1; i < n; ++i) {
    if ((b(i) & 0xc0) != 0x80) return -1;
    cp = (cp << 6) | static_cast<long>(b(i) & 0x3f);
  }
  const long least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return -1;
  return cp;
}

void refuse_non_ascii(std::string_view text, const Reader& rd) {
  const std::size_t start = text.substr(0, 3) == kByteOrderMark ? 3 : 0;
  std::uint32_t line = 1, col = 1;
  for (std::size_t i = start; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      col = 1;
      continue;
    }
    if (c < 0x80) {
      ++col;  // every byte before this one on the line is ASCII: columns are bytes here
      continue;
    }
    const long cp = decode_utf8(text.substr(i, 4));
    char what[64], escape[16];
    if (cp < 0) {
      std::snprintf(what, sizeof what, "a byte 0x%02X that is neither ASCII nor UTF-8", c);
      std::snprintf(escape, sizeof escape, "\\uXXXX");
    } else {
      std::snprintf(what, sizeof what, "a non-ASCII character (U+%04lX)", cp);
      std::snprintf(escape, sizeof escape, cp > 0xffff ? "\\U%08lX" : "\\u%04lX", cp);
    }
    rd.fail(Pos{line, col}, std::string(what) +
                                ": a table file is ASCII; write non-ASCII text in names and other "
                                "strings as \\uXXXX escapes (here " +
                                escape + "), and none in keys or comments");
  }
}

// ---- the keys of every section -------------------------------------------------------------

using Ref = KeyBound::Ref;
using Kind = KeyDefault::Kind;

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
    {"rules", false, false, kRulesKeys},
    {"nudge", false, false, kNudgeKeys},
};

const TableSection& section_spec(std::string_view name) {
  const TableSection* s = find_section(name);
  if (!s) throw std::logic_error("table loader: no section '" + std::string(name) + "'");
  return *s;
}

// What the bounds of a key refer to: the table's size and step, read first.
struct Context {
  double width = 0, height = 0, time_step = 0;
  bool inside(const Vec2& p, double tol) const {
    return p.x() >= -tol && p.x() <= width + tol && p.y() >= -tol && p.y() <= height + tol;
  }
  void require_inside(const Reader& rd, const toml::node& n, const Vec2& p,
                      const std::string& what) const {
    if (!inside(p, 1e-9)) {
      std::ostringstream os;
      os << what << " (" << p.x() << ", " << p.y() << ") is outside the playfield [0, " << width
         << "] x [0, " << height << "]";
      rd.fail(n, os.str());
    }
  }
};

// One section's table, read by its keys' specs: each read takes the key's type, range and
// default from the spec, so a reader names a key and never its range or default.
class Section {
 public:
  Section(const Reader& rd, const toml::table& s, std::string where, const TableSection& spec,
          const Context& ctx)
      : rd_(rd), s_(s), where_(std::move(where)), spec_(spec), ctx_(ctx) {
    std::vector<std::string_view> allowed;
    for (const TableKey& k : spec.keys) allowed.push_back(k.name);
    rd.check_keys(s, allowed, where_);
  }

  const std::string& where() const { return where_; }
  const toml::table& table() const { return s_; }
  const Reader& reader() const { return rd_; }
  bool given(std::string_view key) const { return s_.get(key) != nullptr; }
  // The value of a key that is given (to blame it), or the required key's absence.
  const toml::node& at(std::string_view key) const { return *rd_.need(s_, key, where_); }
  const TableKey& spec(std::string_view key, KeyType type) const {
    const TableKey* k = find_key(spec_, key);
    if (!k || k->type != type) {
      throw std::logic_error("table loader: no key " + where_ + "." + std::string(key) +
                             " of this type in the key table");
    }
    return *k;
  }

  double bound(const KeyBound& b) const {
    switch (b.ref) {
      case Ref::kNone:
        return b.k;
      case Ref::kMinSide:
        return b.k * std::min(ctx_.width, ctx_.height);
      case Ref::kMaxSide:
        return b.k * std::max(ctx_.width, ctx_.height);
      case Ref::kHeight:
        return b.k * ctx_.height;
      case Ref::kTimeStep:
        return b.k * ctx_.time_step;
      case Ref::kKey:
        return b.k * earlier(b.key);
    }
    return b.k;
  }

  double number(std::string_view key) {
    const TableKey& k = spec(key, KeyType::kNumber);
    const toml::node* n = s_.get(key);
    const double x = n ? rd_.to_number(*n, what(key), bound(k.lo), bound(k.hi)) : fallback(k);
    read_.emplace_back(key, x);
    return x;
  }

  int integer(std::string_view key) {
    const TableKey& k = spec(key, KeyType::kInteger);
    const toml::node* n = s_.get(key);
    if (!n) return static_cast<int>(fallback(k));
    if (!n->is_integer())
      rd_.fail(*n, what(key) + " must be an integer, not " + Reader::type_name(*n));
    const auto x = n->as_integer()->get();
    const auto lo = static_cast<int>(bound(k.lo)), hi = static_cast<int>(bound(k.hi));
    if (x < lo || x > hi) {
      rd_.fail(*n, what(key) + " = " + std::to_string(x) + " is out of range [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(x);
  }

  std::string string(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kString);
    std::string s;
    if (k.def.kind == Kind::kEntryName) {
      s = rd_.string_or(s_, key, where_, where_);
    } else {
      s = rd_.string_or(s_, key, where_, std::string(k.def.text));
      if (k.def.kind == Kind::kRequired) at(key);
    }
    if (k.non_empty && s.empty()) rd_.fail(at(key), what(key) + " is empty");
    if (!k.choices.empty()) {
      bool ok = false;
      for (std::string_view c : split_choices(k.choices)) ok = ok || s == c;
      if (!ok) rd_.fail(at(key), what(key) + " must be " + describe_choices(k.choices));
    }
    return s;
  }

  bool boolean(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kBoolean);
    return rd_.bool_or(s_, key, where_, k.def.value != 0);
  }

  Vec2 point(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kPoint);
    const Vec2 p = rd_.to_point(at(key), what(key), bound(k.lo), bound(k.hi));
    if (k.inside) ctx_.require_inside(rd_, at(key), p, what(key));
    return p;
  }

  // An array of strings, each with its node (to blame it); empty if the key is not given.
  std::vector<std::pair<std::string, const toml::node*>> strings(std::string_view key) const {
    spec(key, KeyType::kStrings);
    std::vector<std::pair<std::string, const toml::node*>> out;
    const toml::node* n = s_.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) rd_.fail(*n, what(key) + " must be an array of strings, not " + Reader::type_name(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      if (!e.is_string()) {
        rd_.fail(e, what(key) + "[" + std::to_string(i) + "] must be a string, not " +
                        Reader::type_name(e));
      }
      out.emplace_back(e.as_string()->get(), &e);
    }
    return out;
  }

  static std::vector<std::string_view> split_choices(std::string_view c) {
    std::vector<std::string_view> out;
    for (std::size_t i = 0; i <= c.size();) {
      const std::size_t bar = std::min(c.find('|', i), c.size());
      out.push_back(c.substr(i, bar - i));
      i = bar + 1;
    }
    return out;
  }

 private:
  std::string what(std::string_view key) const { return where_ + "." + std::string(key); }

  double earlier(std::string_view key) const {
    for (const auto& [k, v] : read_) {
      if (k == key) return v;
    }
    throw std::logic_error("table loader: " + what(key) + " is used before it is read");
  }

  // The value of a key that is not given: its default, or the error that it is required.
  double fallback(const TableKey& k) const {
    switch (k.def.kind) {
      case Kind::kRequired:
        at(k.name);  // fails: it is not given
        break;
      case Kind::kValue:
        return k.def.value;
      case Kind::kKey:
        return earlier(k.def.text);
      default:
        break;
    }
    throw std::logic_error("table loader: " + what(k.name) + " has no numeric default");
  }

  const Reader& rd_;
  const toml::table& s_;
  std::string where_;
  const TableSection& spec_;
  const Context& ctx_;
  std::vector<std::pair<std::string_view, double>> read_;  // numbers read so far, for bounds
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
      if (b.k != 1) s += "/" + format_number(1 / b.k);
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
  switch (t) {
    case KeyType::kString:
      return "string";
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kBoolean:
      return "boolean";
    case KeyType::kPoint:
      return "point";
    case KeyType::kPoints:
      return "array of points";
    case KeyType::kNumbers4:
      return "array of 4 numbers";
    case KeyType::kStrings:
      return "array of strings";
  }
  return "?";
}

std::string describe_choices(std::string_view choices) {
  const auto list = Section::split_choices(choices);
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
      std::string near;
      std::size_t best = 3;  // a near miss: at most two edits, and fewer than the name's length
      for (const auto& m : members) {
        const std::size_t d = edit_distance(name, m);
        if (d < best && d < std::max(name.size(), m.size())) best = d, near = m;
      }
      rd.fail(*node, item + ": '" + name + "' is not a member of group '" + g + "' (" + list + ")" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?"));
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

// A required [section] (missing: an error at 1:1) or an optional one (nullptr if absent).
const toml::table* single_section(const toml::table& root, const Reader& rd, std::string_view key,
                                  bool required) {
  const toml::node* n = root.get(key);
  std::string where = "[";  // built in steps: GCC 12 warns falsely on "lit" + string (PR105329)
  where.append(key).append("]");
  if (!n) {
    if (required) rd.fail(Pos{1, 1}, "missing required section " + where);
    return nullptr;
  }
  return &rd.table_at(*n, where);
}

// Calls f(section) for [key] if the file has it (it must, if the key table says required).
template <typename F>
void read_single(const toml::table& root, const Reader& rd, const Context& c, std::string_view key,
                 F&& f) {
  const TableSection& spec = section_spec(key);
  if (const toml::table* s = single_section(root, rd, key, spec.required)) {
    std::string where = "[";
    where.append(key).append("]");
    Section sec(rd, *s, where, spec, c);
    f(sec);
  }
}

// Calls f(section) for each entry of [[key]].
template <typename F>
void read_each(const toml::table& root, const Reader& rd, const Context& c, std::string_view key,
               F&& f) {
  const TableSection& spec = section_spec(key);
  rd.each_table(root, key, [&](const toml::table& s, const std::string& w) {
    Section sec(rd, s, w, spec, c);
    f(sec);
  });
}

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
  read_single(root, rd, c, "ball", [&](Section& s) { t.ball_radius = s.number("radius"); });
  read_each(root, rd, c, "wall", [&](Section& s) {
    const std::string& w = s.where();
    WallSpec wall;
    const TableKey& spec = s.spec("points", KeyType::kPoints);
    const toml::node& pn = s.at("points");
    const toml::array* pts = pn.as_array();
    if (!pts) rd.fail(pn, w + ".points must be an array of points [[x, y], ...]");
    if (pts->size() < 2) rd.fail(pn, w + ".points needs at least two points");
    for (std::size_t i = 0; i < pts->size(); ++i) {
      const std::string what = w + ".points[" + std::to_string(i) + "]";
      Vec2 p = rd.to_point(*pts->get(i), what, s.bound(spec.lo), s.bound(spec.hi));
      c.require_inside(rd, *pts->get(i), p, what);
      if (!wall.points.empty() && (p - wall.points.back()).norm() < 1e-6) {
        rd.fail(*pts->get(i), what + " repeats the previous point: a zero-length segment");
      }
      wall.points.push_back(p);
    }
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
    for (double ang : {a.start, a.end}) {
      c.require_inside(rd, s.at("centre"), a.centre + a.radius * Vec2(std::cos(ang), std::sin(ang)),
                       w + " end point");
    }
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
        o.points = s.integer("points");
        o.kick = s.number("kick");
        o.group = s.string("group");
        o.bonus = s.integer("bonus");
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
    for (double ang : {f.rest_angle, f.up_angle}) {
      c.require_inside(rd, s.at("length"), f.pivot + f.length * Vec2(std::cos(ang), std::sin(ang)),
                       w + " tip");
    }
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
    d.points = s.integer("points");
    d.bonus = s.integer("bonus");
    d.group = s.string("group");
    t.drop_targets.push_back(std::move(d));
  });
  read_each(root, rd, c, "rollover", [&](Section& s) {
    RolloverSpec r;
    r.name = s.string("name");
    r.centre = s.point("centre");
    r.radius = s.number("radius");
    r.points = s.integer("points");
    r.bonus = s.integer("bonus");
    r.group = s.string("group");
    r.label = s.string("label");
    t.rollovers.push_back(std::move(r));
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

// Every group an element names must have a [[bonus]]: a typo would silently drop the bonus.
void check_groups(const toml::table& root, const Reader& rd, const TableSpec& t) {
  auto has_bonus = [&](const std::string& g) {
    for (const auto& b : t.bonuses) {
      if (b.group == g) return true;
    }
    return false;
  };
  auto check = [&](std::string_view key, std::size_t i, const std::string& g) {
    if (g.empty() || has_bonus(g)) return;
    const toml::node* n = root.get(key)->as_array()->get(i)->as_table()->get("group");
    std::string near;
    std::size_t best = 3;  // a near miss: at most two edits, and fewer than the name's length
    for (const auto& b : t.bonuses) {
      const std::size_t d = edit_distance(g, b.group);
      if (d < best && d < std::max(g.size(), b.group.size())) best = d, near = b.group;
    }
    rd.fail(*n, std::string(key) + "[" + std::to_string(i) + "]: group '" + g +
                    "' has no [[bonus]] (a [[bonus]] with group = \"" + g +
                    "\" says what it pays)" +
                    (near.empty() ? "" : "; did you mean '" + near + "'?"));
  };
  // Obstacles and posts share t.obstacles (obstacles first); only obstacles have groups.
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) {
    if (!t.obstacles[i].group.empty()) check("obstacle", i, t.obstacles[i].group);
  }
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i) {
    check("drop_target", i, t.drop_targets[i].group);
  }
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) check("rollover", i, t.rollovers[i].group);
}

// [rules] and [nudge].
void read_rules(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c) {
  read_single(root, rd, c, "rules", [&](Section& s) {
    auto rollover_group = [&](std::string_view key, const std::string& g, int at_least) {
      int n = 0;
      for (const auto& r : t.rollovers) n += r.group == g;
      if (n < at_least || n != group_members(t, g)) {
        rd.fail(s.at(key), "[rules]." + std::string(key) + ": group '" + g + "' must be " +
                               std::to_string(at_least) + " or more rollovers and nothing else");
      }
    };
    t.rules.ball_save = s.number("ball_save");
    t.rules.max_multiplier = s.integer("max_multiplier");
    t.rules.max_extra_balls = s.integer("max_extra_balls");
    t.rules.skill_shot = s.string("skill_shot");
    t.rules.skill_points = s.integer("skill_points");
    t.rules.skill_window = s.number("skill_window");
    t.rules.lane_change = s.string("lane_change");
    if (!t.rules.skill_shot.empty()) rollover_group("skill_shot", t.rules.skill_shot, 1);
    if (!t.rules.lane_change.empty()) rollover_group("lane_change", t.rules.lane_change, 2);
    for (const auto& b : t.bonuses) {
      if (b.group == t.rules.lane_change && !b.order.empty()) {
        rd.fail(s.at("lane_change"), "[rules].lane_change: group '" + b.group +
                                         "' has an order ([[bonus]].order), which a lane "
                                         "change would break (it moves the lit lanes)");
      }
    }
  });
  read_single(root, rd, c, "nudge", [&](Section& s) {
    t.nudge.speed = s.number("speed");
    t.nudge.window = s.number("window");
    t.nudge.warnings = s.integer("warnings");
  });
}

// What each lamp shows must be something the game knows (after [rules]: multipliers, skill).
void check_lamps(const toml::table& root, const Reader& rd, const TableSpec& t) {
  const toml::array* lamps = root.get("lamp") ? root.get("lamp")->as_array() : nullptr;
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const std::string& sh = t.lamps[i].shows;
    const toml::node& at = *lamps->get(i)->as_table()->get("shows");
    const std::string w = "lamp[" + std::to_string(i) + "].shows";
    auto named = [&](const std::string& prefix) {
      return sh.rfind(prefix, 0) == 0 ? sh.substr(prefix.size()) : std::string();
    };
    if (sh == "ball_save" || sh == "extra_ball" || sh == "tilt") continue;
    if (const std::string m = named("multiplier:"); !m.empty()) {
      const int k = std::atoi(m.c_str());
      if (m.find_first_not_of("0123456789") != std::string::npos || k < 2 ||
          k > t.rules.max_multiplier) {
        rd.fail(at, w + ": '" + sh + "' needs a multiplier from 2 to [rules].max_multiplier (" +
                        std::to_string(t.rules.max_multiplier) + ")");
      }
      continue;
    }
    if (const std::string m = named("member:"); !m.empty()) {
      bool found = false;
      for (const auto& o : t.obstacles) found |= o.name == m && !o.group.empty();
      for (const auto& d : t.drop_targets) found |= d.name == m && !d.group.empty();
      for (const auto& r : t.rollovers) found |= r.name == m && !r.group.empty();
      if (!found)
        rd.fail(at, w + ": no obstacle, drop target or rollover named '" + m + "' in a group");
      continue;
    }
    if (const std::string m = named("skill:"); !m.empty()) {
      bool found = false;
      for (const auto& r : t.rollovers) found |= r.name == m && r.group == t.rules.skill_shot;
      if (t.rules.skill_shot.empty() || !found) {
        rd.fail(at, w + ": '" + m + "' is not a rollover of the skill-shot group");
      }
      continue;
    }
    rd.fail(at, w + ": '" + sh +
                    "' is not something a lamp can show (ball_save, extra_ball, tilt, "
                    "multiplier:N, member:NAME, skill:NAME)");
  }
}

// Refuses binary and empty text before the parser sees them: a clear message beats a UTF-8
// error.
void refuse_binary_or_empty(std::string_view text, const Reader& rd) {
  std::uint32_t line = 1, col = 1;
  bool blank = true;
  for (char c : text) {
    if (c == '\0') rd.fail(Pos{line, col}, "this is a binary file, not a TOML table");
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  }
  if (blank)
    rd.fail(Pos{1, 1}, "empty table file (expected a [table] section, see docs/tables.md)");
}

}  // namespace

TableSpec parse_table(std::string_view text, const std::string& name) {
  Reader rd(name);
  refuse_binary_or_empty(text, rd);
  refuse_non_ascii(text, rd);
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    rd.fail(pos_of(e.source()), "syntax error: " + std::string(e.description()));
  }
  std::vector<std::string_view> sections;
  for (const TableSection& s : kSections) sections.push_back(s.name);
  rd.check_keys(root, sections, "the file");

  TableSpec t;
  t.source_path = name;
  Context c;
  read_table(root, rd, t, c);
  read_walls(root, rd, t, c);
  read_obstacles(root, rd, t, c);
  read_flippers(root, rd, t, c);
  read_play(root, rd, t, c);
  read_toys(root, rd, t, c);
  read_bonuses(root, rd, t, c);
  check_groups(root, rd, t);
  read_rules(root, rd, t, c);
  check_lamps(root, rd, t);
  if (t.walls.empty() && t.arcs.empty()) rd.fail(Pos{1, 1}, "the table has no walls");
  check_table_geometry(t, root);  // last: every section read (table_check.cpp)
  return t;
}

TableSpec load_table(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    throw TableError(
        path + ": cannot open table file: " +
        (err == ENOENT ? std::string("no such file") : std::string(std::strerror(err))));
  }
  if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode) || S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) {
    throw TableError(path + ": is not a regular file");
  }
  if (S_ISDIR(st.st_mode)) throw TableError(path + ": is a directory, not a table file");
  if (static_cast<std::size_t>(st.st_size) > kMaxTableBytes) {
    throw TableError(path + ": table file is too large (" + std::to_string(st.st_size) +
                     " bytes; the limit is 1 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TableError(path + ": cannot open table file: " + std::strerror(errno));
  std::string text;
  text.resize(kMaxTableBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxTableBytes) throw TableError(path + ": table file is too large");
  return parse_table(text, path);
}

std::string table_summary(const TableSpec& t) {
  int scoring = 0, posts = 0;
  for (const auto& o : t.obstacles) (o.points > 0 ? scoring : posts)++;
  std::size_t segments = 0;
  for (const auto& w : t.walls) segments += w.points.size() - 1;
  std::ostringstream os;
  os << t.source_path << ": ok: table '" << t.name << "', " << t.width << " x " << t.height
     << " m, g " << t.gravity << " m/s^2, " << segments << " wall segments, " << t.arcs.size()
     << " arcs, " << scoring << " scoring obstacles, " << posts << " posts, " << t.bonuses.size()
     << " bonus groups, fingerprint " << std::hex << t.fingerprint();
  return os.str();
}

}  // namespace pinball
