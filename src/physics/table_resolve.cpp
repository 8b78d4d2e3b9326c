// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// resolve_spec: the names and small languages of a table, turned into indices and enums once.
#include <string>
#include <string_view>
#include <vector>

#include "pinball/physics/table.hpp"

namespace pinball {

namespace {

// The index of the [[bonus]] for group `g`, or -1 (also for the empty name: no group).
int bonus_of(const TableSpec& t, const std::string& g) {
  if (g.empty()) return -1;
  for (std::size_t i = 0; i < t.bonuses.size(); ++i) {
    if (t.bonuses[i].group == g) return static_cast<int>(i);
  }
  return -1;
}

// Each element's group and bit: the bits of a group number its obstacles, then its drop
// targets, then its rollovers, each in file order (the composite state's order).
void resolve_groups(TableSpec& t) {
  std::vector<int> size(t.bonuses.size(), 0);
  auto join = [&](const std::string& name, GroupRef& m) {
    m.group = bonus_of(t, name);
    m.bit = m.group < 0 ? -1 : size[static_cast<std::size_t>(m.group)]++;
  };
  for (auto& o : t.obstacles) join(o.group, o.member);
  for (auto& d : t.drop_targets) join(d.group, d.member);
  for (auto& r : t.rollovers) join(r.group, r.member);
  t.rules.skill_group = bonus_of(t, t.rules.skill_shot);
  t.rules.lane_group = bonus_of(t, t.rules.lane_change);
}

// The member named `name` of a bonus group: the first in [[bonus]] order, then bit order.
GroupRef member_named(const TableSpec& t, std::string_view name) {
  GroupRef best;
  auto consider = [&](const std::string& n, const GroupRef& m) {
    if (n != name || m.group < 0) return;
    if (best.group < 0 || m.group < best.group || (m.group == best.group && m.bit < best.bit)) {
      best = m;
    }
  };
  for (const auto& o : t.obstacles) consider(o.name, o.member);
  for (const auto& d : t.drop_targets) consider(d.name, d.member);
  for (const auto& r : t.rollovers) consider(r.name, r.member);
  return best;
}

// N of "multiplier:N": digits only (saturating far above any table's cap), else 0.
int multiplier_of(std::string_view digits) {
  int n = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return 0;
    n = n >= 100000 ? 100000 : n * 10 + (c - '0');
  }
  return n;
}

LampShows shows_of(const TableSpec& t, const std::string& sh) {
  using Kind = LampShows::Kind;
  LampShows s;
  // "prefix:NAME" with a NAME: the NAME, else nothing.
  auto named = [&](std::string_view prefix, Kind kind) {
    if (sh.size() <= prefix.size() || sh.compare(0, prefix.size(), prefix) != 0) return false;
    s.kind = kind;
    return true;
  };
  if (sh == "ball_save") {
    s.kind = Kind::kBallSave;
  } else if (sh == "extra_ball") {
    s.kind = Kind::kExtraBall;
  } else if (sh == "tilt") {
    s.kind = Kind::kTilt;
  } else if (sh == "lock") {
    s.kind = Kind::kLock;
  } else if (sh == "multiball") {
    s.kind = Kind::kMultiball;
  } else if (sh == "kickback") {
    s.kind = Kind::kKickback;
  } else if (sh == "extra_ball_lit") {
    s.kind = Kind::kExtraLit;
  } else if (named("mode:", Kind::kMode)) {
    const int n = multiplier_of(std::string_view(sh).substr(5));
    s.mode = n >= 1 && n <= static_cast<int>(t.modes.size()) ? n - 1 : -1;
  } else if (named("multiplier:", Kind::kMultiplier)) {
    s.multiplier = multiplier_of(std::string_view(sh).substr(11));
  } else if (named("member:", Kind::kMember)) {
    s.member = member_named(t, std::string_view(sh).substr(7));
  } else if (named("skill:", Kind::kSkill)) {
    // The last rollover of that name in the skill-shot group.
    for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
      const RolloverSpec& r = t.rollovers[i];
      if (t.rules.skill_group >= 0 && r.member.group == t.rules.skill_group &&
          std::string_view(sh).substr(6) == r.name) {
        s.rollover = static_cast<int>(i);
      }
    }
  }
  return s;
}

// "#rrggbb" (either case), or `fallback`.
Rgb24 colour_of(const std::string& s, Rgb24 fallback) {
  if (s.size() != 7 || s[0] != '#') return fallback;
  unsigned v = 0;
  for (std::size_t i = 1; i < 7; ++i) {
    const char c = s[i];
    const int d = c >= '0' && c <= '9'   ? c - '0'
                  : c >= 'a' && c <= 'f' ? c - 'a' + 10
                  : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                         : -1;
    if (d < 0) return fallback;
    v = (v << 4) | static_cast<unsigned>(d);
  }
  return Rgb24{static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
               static_cast<std::uint8_t>(v)};
}

LampShape shape_of(const std::string& s) {
  if (s == "arrow") return LampShape::kArrow;
  if (s == "triangle") return LampShape::kTriangle;
  if (s == "rect") return LampShape::kRect;
  return LampShape::kCircle;
}

// The element a rule names: the first of that name among the scoring obstacles, the named
// walls, the drop targets, the rollovers, the saucers, the ramps and the orbits, in that order.
ShotRef element_named(const TableSpec& t, const std::string& name) {
  using Kind = ShotRef::Kind;
  if (name.empty()) return {};
  auto find = [&](const auto& v, Kind kind) -> ShotRef {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].name == name) return {kind, static_cast<int>(i)};
    }
    return {};
  };
  for (const ShotRef& e :
       {find(t.obstacles, Kind::kObstacle), find(t.walls, Kind::kWall),
        find(t.drop_targets, Kind::kDropTarget), find(t.rollovers, Kind::kRollover),
        find(t.saucers, Kind::kSaucer), find(t.ramps, Kind::kRamp), find(t.orbits, Kind::kOrbit)}) {
    if (e.kind != Kind::kNone) return e;
  }
  return {};
}

// What a ramp or orbit lights (ShotLights).
ShotLights lights_of(const TableSpec& t, const std::string& s) {
  using Kind = ShotLights::Kind;
  if (s.empty()) return {};
  if (s == "lock") return {Kind::kLock};
  if (s == "kickback") return {Kind::kKickback};
  if (s == "extra_ball") return {Kind::kExtraBall};
  const int g = bonus_of(t, s);
  return g >= 0 ? ShotLights{Kind::kGroup, g} : ShotLights{Kind::kUnknown};
}

// A [[rollover]] of the file (not a ramp's sensor) by name: the first, or -1.
int rollover_named(const TableSpec& t, const std::string& name) {
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    if (t.rollovers[i].ramp < 0 && t.rollovers[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void resolve_shots(TableSpec& t) {
  for (RampSpec& r : t.ramps) r.lit = lights_of(t, r.lights);
  for (OrbitSpec& o : t.orbits) {
    o.lit = lights_of(t, o.lights);
    o.entry_rollover = rollover_named(t, o.entry);
    o.exit_rollover = rollover_named(t, o.exit);
  }
}

void resolve_rules(TableSpec& t) {
  RulesSpec& r = t.rules;
  r.mode_start_at = element_named(t, r.mode_start);
  r.lock_at = element_named(t, r.lock);
  r.jackpot_at.clear();
  for (const std::string& n : r.jackpot) r.jackpot_at.push_back(element_named(t, n));
  const ShotRef kb = element_named(t, r.kickback);
  r.kickback_rollover = kb.kind == ShotRef::Kind::kRollover ? kb.index : -1;
  r.lock_lit_group = bonus_of(t, r.lock_lit_by);
  r.kickback_lit_group = bonus_of(t, r.kickback_lit_by);
  for (ModeSpec& m : t.modes) {
    m.targets.clear();
    for (const std::string& n : m.shots) m.targets.push_back(element_named(t, n));
  }
}

}  // namespace

void resolve_spec(TableSpec& t) {
  resolve_groups(t);
  resolve_rules(t);
  resolve_shots(t);
  for (LampSpec& l : t.lamps) {
    l.outline = shape_of(l.shape);
    l.rgb = colour_of(l.colour, Rgb24{0xff, 0xcc, 0x33});
    l.lit_by = shows_of(t, l.shows);
  }
  for (std::size_t i = 0; i < t.flippers.size(); ++i) {
    FlipperSpec& f = t.flippers[i];
    f.hand = f.side == "left"    ? FlipperSide::kLeft
             : f.side == "right" ? FlipperSide::kRight
             : i == 0            ? FlipperSide::kLeft
                                 : FlipperSide::kRight;
  }
}

}  // namespace pinball
