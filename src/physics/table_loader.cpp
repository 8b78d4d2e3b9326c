// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The loader: parse_table reads a table file's text section by section (table_sections.cpp,
// through the reader of table_reader.cpp and the key table of table_keys.cpp), resolves its
// names (resolve_spec, table_resolve.cpp), checks what spans sections, and finally the geometry
// (table_check.cpp).
#include "pinball/physics/table_loader.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "pinball/core/file.hpp"
#include "table_check.hpp"
#include "table_reader.hpp"

namespace pinball {

namespace {

using namespace table_file;

constexpr std::size_t kMaxTableBytes = 1 << 20;  // a table is a few kB; refuse giants early

// Every group an element names must have a [[bonus]]: a typo would silently drop the bonus.
void check_groups(const toml::table& root, const Reader& rd, const TableSpec& t) {
  auto check = [&](std::string_view key, std::size_t i, const std::string& g, const GroupRef& m) {
    if (g.empty() || m.group >= 0) return;
    const toml::node* n = root.get(key)->as_array()->get(i)->as_table()->get("group");
    std::vector<std::string> groups;
    for (const auto& b : t.bonuses) groups.push_back(b.group);
    rd.fail(*n, std::string(key) + "[" + std::to_string(i) + "]: group '" + g +
                    "' has no [[bonus]] (a [[bonus]] with group = \"" + g +
                    "\" says what it pays)" + did_you_mean(g, groups));
  };
  // Obstacles and posts share t.obstacles (obstacles first); only obstacles have groups.
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) {
    check("obstacle", i, t.obstacles[i].group, t.obstacles[i].member);
  }
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i) {
    check("drop_target", i, t.drop_targets[i].group, t.drop_targets[i].member);
  }
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    check("rollover", i, t.rollovers[i].group, t.rollovers[i].member);
  }
}

// [rules].skill_shot and lane_change name groups of rollovers only; a lane change would break
// an order.
void check_rules(const toml::table& root, const Reader& rd, const TableSpec& t) {
  auto at = [&](std::string_view key) -> const toml::node& {
    return *root.get("rules")->as_table()->get(key);
  };
  auto rollover_group = [&](std::string_view key, const std::string& g, int group, int at_least) {
    if (g.empty()) return;
    int n = 0, members = 0;
    for (const auto& r : t.rollovers) n += group >= 0 && r.member.group == group;
    for (const auto& o : t.obstacles) members += group >= 0 && o.member.group == group;
    for (const auto& d : t.drop_targets) members += group >= 0 && d.member.group == group;
    if (n < at_least || members > 0) {
      rd.fail(at(key), "[rules]." + std::string(key) + ": group '" + g + "' must be " +
                           std::to_string(at_least) + " or more rollovers and nothing else");
    }
  };
  rollover_group("skill_shot", t.rules.skill_shot, t.rules.skill_group, 1);
  rollover_group("lane_change", t.rules.lane_change, t.rules.lane_group, 2);
  if (const int g = t.rules.lane_group; g >= 0 && !t.bonuses[g].order.empty()) {
    rd.fail(at("lane_change"), "[rules].lane_change: group '" + t.rules.lane_change +
                                   "' has an order ([[bonus]].order), which a lane "
                                   "change would break (it moves the lit lanes)");
  }
}

// The elements and groups the progress rules and the modes name must exist, and the rules
// that go together must be given together.
void check_progress(const toml::table& root, const Reader& rd, const TableSpec& t) {
  const RulesSpec& r = t.rules;
  const toml::table* rules = root.get("rules") ? root.get("rules")->as_table() : nullptr;
  auto at = [&](std::string_view key) -> const toml::node& {
    return rules && rules->get(key) ? *rules->get(key) : *rd.need(*rules, key, "[rules]");
  };
  auto element = [&](const toml::node& n, const std::string& what, const std::string& name,
                     const ShotRef& e) {
    if (!name.empty() && e.kind == ShotRef::Kind::kNone) {
      rd.fail(
          n,
          what +
              ": no scoring obstacle, named wall, drop target, rollover, saucer, ramp or orbit is "
              "named '" +
              name + "'");
    }
  };
  auto group = [&](std::string_view key, const std::string& name, int g) {
    if (!name.empty() && g < 0) {
      rd.fail(at(key), "[rules]." + std::string(key) + ": group '" + name + "' has no [[bonus]]");
    }
  };
  if (!rules) return;
  if (!r.mode_start.empty()) {
    element(at("mode_start"), "[rules].mode_start", r.mode_start, r.mode_start_at);
  }
  if (!r.mode_start.empty() && t.modes.empty()) {
    rd.fail(at("mode_start"), "[rules].mode_start: the table has no [[mode]] to start");
  }
  if (r.extra_ball_modes > 0 && r.mode_start.empty()) {
    rd.fail(at("extra_ball_modes"), "[rules].extra_ball_modes needs a mode_start to collect it at");
  }
  if (!r.lock.empty()) element(at("lock"), "[rules].lock", r.lock, r.lock_at);
  group("lock_lit_by", r.lock_lit_by, r.lock_lit_group);
  if (!r.lock.empty() && (r.locks < 1 || r.lock_lit_by.empty())) {
    rd.fail(at("lock"), "[rules].lock needs locks (1 or more) and lock_lit_by");
  }
  for (std::size_t i = 0; i < r.jackpot.size(); ++i) {
    element(*at("jackpot").as_array()->get(i), "[rules].jackpot[" + std::to_string(i) + "]",
            r.jackpot[i], r.jackpot_at[i]);
  }
  if (!r.jackpot.empty() && r.lock.empty()) {
    rd.fail(at("jackpot"), "[rules].jackpot needs a multiball (lock, locks, lock_lit_by)");
  }
  if (!r.kickback.empty() && r.kickback_rollover < 0) {
    rd.fail(at("kickback"), "[rules].kickback: no rollover is named '" + r.kickback + "'");
  }
  group("kickback_lit_by", r.kickback_lit_by, r.kickback_lit_group);
  if (!r.kickback.empty() && r.kickback_lit_by.empty()) {
    rd.fail(at("kickback"), "[rules].kickback needs kickback_lit_by");
  }
}

void check_modes(const toml::table& root, const Reader& rd, const TableSpec& t) {
  if (!t.modes.empty() && t.rules.mode_start.empty()) {
    rd.fail(*root.get("mode")->as_array()->get(0)->as_table()->get("name"),
            "mode[0]: a [[mode]] needs [rules].mode_start, where modes start");
  }
  if (t.modes.size() > 16) {
    rd.fail(*root.get("mode")->as_array()->get(16)->as_table()->get("name"),
            "mode[16]: a table has at most 16 modes");
  }
  for (std::size_t m = 0; m < t.modes.size(); ++m) {
    const toml::array* shots =
        root.get("mode")->as_array()->get(m)->as_table()->get("shots")->as_array();
    for (std::size_t i = 0; i < t.modes[m].shots.size(); ++i) {
      if (t.modes[m].targets[i].kind != ShotRef::Kind::kNone) continue;
      rd.fail(*shots->get(i), "mode[" + std::to_string(m) + "].shots[" + std::to_string(i) +
                                  "]: no scoring obstacle, named wall, drop target, rollover, "
                                  "saucer, ramp or orbit is named '" +
                                  t.modes[m].shots[i] + "'");
    }
  }
}

// What each lamp shows must be something the game knows (after [rules]: multipliers, skill).
void check_lamps(const toml::table& root, const Reader& rd, const TableSpec& t) {
  using Kind = LampShows::Kind;
  const toml::array* lamps = root.get("lamp") ? root.get("lamp")->as_array() : nullptr;
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    const std::string& sh = t.lamps[i].shows;
    const LampShows& shows = t.lamps[i].lit_by;
    const toml::node& at = *lamps->get(i)->as_table()->get("shows");
    const std::string w = "lamp[" + std::to_string(i) + "].shows";
    const std::string name = sh.substr(sh.find(':') + 1);  // of member:NAME and skill:NAME
    switch (shows.kind) {
      case Kind::kBallSave:
      case Kind::kExtraBall:
      case Kind::kTilt:
        break;
      case Kind::kLock:
      case Kind::kMultiball:
        if (t.rules.lock.empty()) rd.fail(at, w + ": '" + sh + "' needs [rules].lock");
        break;
      case Kind::kKickback:
        if (t.rules.kickback.empty()) rd.fail(at, w + ": 'kickback' needs [rules].kickback");
        break;
      case Kind::kExtraLit:
        if (t.rules.extra_ball_modes == 0) {
          rd.fail(at, w + ": 'extra_ball_lit' needs [rules].extra_ball_modes");
        }
        break;
      case Kind::kMode:
        if (shows.mode < 0) {
          rd.fail(at, w + ": '" + sh + "' needs N from 1 to the number of [[mode]]s (" +
                          std::to_string(t.modes.size()) + ")");
        }
        break;
      case Kind::kMultiplier:
        if (shows.multiplier < 2 || shows.multiplier > t.rules.max_multiplier) {
          rd.fail(at, w + ": '" + sh + "' needs a multiplier from 2 to [rules].max_multiplier (" +
                          std::to_string(t.rules.max_multiplier) + ")");
        }
        break;
      case Kind::kMember:
        if (shows.member.group < 0) {
          rd.fail(at, w + ": no obstacle, drop target or rollover named '" + name + "' in a group");
        }
        break;
      case Kind::kSkill:
        if (shows.rollover < 0) {
          rd.fail(at, w + ": '" + name + "' is not a rollover of the skill-shot group");
        }
        break;
      case Kind::kUnknown:
        rd.fail(at, w + ": '" + sh +
                        "' is not something a lamp can show (ball_save, extra_ball, tilt, "
                        "multiplier:N, member:NAME, skill:NAME, lock, multiball, kickback, "
                        "extra_ball_lit, mode:N)");
    }
  }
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
  for (const TableSection& s : table_sections()) sections.push_back(s.name);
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
  read_rules(root, rd, t, c);
  read_shots(root, rd, t, c);
  resolve_spec(t);  // names to indices: what the checks below and every reader use
  check_groups(root, rd, t);
  check_rules(root, rd, t);
  check_lamps(root, rd, t);
  check_progress(root, rd, t);
  check_modes(root, rd, t);
  check_shots(root, rd, t);
  if (t.walls.empty() && t.arcs.empty()) rd.fail(Pos{1, 1}, "the table has no walls");
  check_table_geometry(t, root);  // last: every section read (table_check.cpp)
  return t;
}

TableSpec load_table(const std::string& path) {
  std::string text;
  try {
    text = read_small_file(path, kMaxTableBytes, "table file");
  } catch (const UserError& e) {
    throw TableError(e.what());  // what every problem with a table is
  }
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
