// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/game/game.hpp"

#include <algorithm>

#include "pinball/core/check.hpp"
#include "pinball/core/enum_names.hpp"

namespace pinball {

const char* to_string(EventKind k) {
  static constexpr auto kNames = enum_names<EventKind::kOrbitMade>(
      {"launch",     "hit",          "bonus",          "flipper-strike", "ball-end",
       "game-over",  "flipper",      "contact",        "drop-target",    "bank-reset",
       "rollover",   "lamp",         "skill-shot",     "ball-saved",     "extra-ball",
       "end-bonus",  "multiplier",   "nudge",          "tilt-warning",   "tilt",
       "rearm",      "mode-started", "mode-completed", "mode-ended",     "lock-lit",
       "lock",       "multiball",    "multiball-end",  "jackpot",        "extra-ball-lit",
       "replay",     "match",        "kickback-lit",   "kickback",       "spinner",
       "ball-added", "ramp-made",    "orbit-made"});
  return kNames[k];
}

Game::Game(const TableSpec& spec, std::uint64_t seed, int balls_per_game)
    : world_(spec, seed), balls_per_game_(balls_per_game) {
  if (balls_per_game < 1) throw UserError("a game needs at least one ball");
  const TableSpec& t = world_.table();  // resolved (resolve_spec), if `spec` was not
  find_members(t);
  find_shots(t);
  if (composite_members(t) > kMaxCompositeMembers) {
    throw UserError("the bonus groups have more members than the composite state holds");
  }
  for (std::size_t g = 0; g < members_.size(); ++g) {
    // A sequential group's order is each member's bit once (the loader builds it so; a spec
    // made in code is checked here).
    std::vector<int> order = t.bonuses[g].order;
    if (order.empty()) continue;
    std::sort(order.begin(), order.end());
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (order.size() != members_[g].size() || order[k] != static_cast<int>(k)) {
        throw UserError("bonus group '" + t.bonuses[g].group +
                        "': its order must list each of its members exactly once");
      }
    }
  }
  r_.progress.assign(members_.size(), 0);
  r_.bank_pending.assign(members_.size(), 0);
  for (const LampSpec& l : t.lamps) {
    if (l.lit_by.kind == LampShows::Kind::kUnknown) {
      throw UserError("lamp '" + l.name + "' shows '" + l.shows + "', which is unknown");
    }
    if (l.lit_by.kind == LampShows::Kind::kMember && l.lit_by.member.group < 0) {
      throw UserError("lamp '" + l.name + "' shows a member in no group");
    }
    lamp_rules_.push_back(l.lit_by);
  }
  r_.lamps.assign(lamp_rules_.size(), 0);
  progress_ = t.rules.progress_rules() || !t.modes.empty() || !t.saucers.empty();
  r_.eject_at.assign(t.saucers.size(), 0);
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    if (t.rules.skill_group >= 0 && t.rollovers[i].member.group == t.rules.skill_group) {
      skill_lanes_.push_back(static_cast<int>(i));
    }
  }
  new_game(seed);
}

// The members of each bonus group, in the order of their bits (GroupRef::bit): obstacles,
// drop targets, rollovers, each in file order.
void Game::find_members(const TableSpec& t) {
  members_.resize(t.bonuses.size());
  const auto& bodies = world_.bodies();
  for (const Body::Kind kind : {Body::Kind::kObstacle, Body::Kind::kDropTarget}) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].kind != kind || bodies[b].group < 0) continue;
      const int drop = kind == Body::Kind::kDropTarget ? bodies[b].index : -1;
      members_[static_cast<std::size_t>(bodies[b].group)].push_back(
          Member{static_cast<int>(b), -1, drop});
    }
  }
  rollover_group_.assign(t.rollovers.size(), -1);
  rollover_bit_.assign(t.rollovers.size(), -1);
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    const GroupRef& m = t.rollovers[i].member;
    if (m.group < 0) continue;
    rollover_group_[i] = m.group;
    rollover_bit_[i] = m.bit;
    members_[static_cast<std::size_t>(m.group)].push_back(Member{-1, static_cast<int>(i), -1});
  }
}

void Game::new_game(std::uint64_t seed) {
  world_.reset(seed);
  r_.ball = 1;
  r_.over = false;
  r_.score = r_.ball_score = 0;
  r_.ball_scores.clear();
  events_.clear();
  r_.ticks = 0;
  r_.extra_earned = r_.extra_pending = 0;
  std::fill(r_.progress.begin(), r_.progress.end(), 0);
  std::fill(r_.bank_pending.begin(), r_.bank_pending.end(), 0);
  r_.any_bank_pending = false;
  r_.bonus = 0;
  r_.multiplier = 1;
  r_.saved = r_.tilted = r_.skill_open = false;
  r_.warnings = 0;
  r_.rolled_time = 0;
  const Rules fresh;
  r_.mode = fresh.mode;
  r_.mode_hits = r_.next_mode = r_.modes_completed = r_.locked = r_.feed = r_.jackpots = 0;
  r_.modes_done = 0;
  r_.replays = 0;
  r_.match = -1;
  r_.extra_lit = r_.lock_lit = r_.multiball = r_.kickback_lit = false;
  r_.mode_until = r_.multiball_save_until = 0;
  std::fill(r_.eject_at.begin(), r_.eject_at.end(), 0);
  std::fill(r_.ramps_made.begin(), r_.ramps_made.end(), 0);
  std::fill(r_.orbits_made.begin(), r_.orbits_made.end(), 0);
  start_ball_shots();
  arm_skill_shot();
  update_lamps();
}

void Game::restore(const State& s) {
  if (s.progress.size() != r_.progress.size() || s.lamps.size() != r_.lamps.size() ||
      s.eject_at.size() != r_.eject_at.size() || s.bank_pending.size() != r_.bank_pending.size() ||
      (!s.ramp_from.empty() && s.ramp_from.size() != r_.ramp_from.size()) ||
      (!s.orbit_from.empty() && s.orbit_from.size() != r_.orbit_from.size())) {
    throw UserError("a snapshot of another table cannot be restored here");
  }
  world_.restore(s.world);
  r_ = s;
  // A snapshot without the shots' state (the Python module's bytes do not carry it) restores
  // with no sensor passed and none made.
  if (shots_ && r_.ramp_from.empty() && r_.orbit_from.empty()) find_shots(table());
  lamp_inputs_.valid = false;
  events_.clear();
}

std::uint32_t Game::composite_state() const {
  std::uint32_t s = 0;
  int shift = 0;
  for (std::size_t g = 0; g < members_.size(); ++g) {
    s |= r_.progress[g] << shift;
    shift += static_cast<int>(members_[g].size());
  }
  return s;
}

int Game::composite_bit(int body) const {
  int shift = 0;
  for (const auto& m : members_) {
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i].body == body) return shift + static_cast<int>(i);
    }
    shift += static_cast<int>(m.size());
  }
  return -1;
}

bool Game::advances_group(int group, int bit, std::uint32_t progress) const {
  if ((progress >> bit) & 1u) return false;  // marked already
  const std::vector<int>& order = table().bonuses[static_cast<std::size_t>(group)].order;
  if (order.empty()) return true;
  // The next member is the first in the order not marked yet (the marked ones are a prefix).
  for (int next : order) {
    if (!((progress >> next) & 1u)) return next == bit;
  }
  return false;
}

bool Game::advances_bonus(int body, std::uint32_t composite) const {
  int shift = 0;
  for (std::size_t g = 0; g < members_.size(); ++g) {
    const auto& m = members_[g];
    const std::uint32_t mask = m.size() >= 32 ? ~0u : (1u << m.size()) - 1;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i].body == body) {
        return advances_group(static_cast<int>(g), static_cast<int>(i),
                              (composite >> shift) & mask);
      }
    }
    shift += static_cast<int>(m.size());
  }
  return false;
}

bool Game::rollover_lit(int i) const {
  const int g = rollover_group_[static_cast<std::size_t>(i)];
  return g >= 0 &&
         ((r_.progress[static_cast<std::size_t>(g)] >> rollover_bit_[static_cast<std::size_t>(i)]) &
          1u);
}

bool Game::ball_save_on() const {
  return world_.ball_in_play() && !r_.saved && !r_.tilted &&
         world_.ball_time() < table().rules.ball_save;
}

void Game::apply(const Input& in) {
  switch (in.kind) {
    case Input::Kind::kLaunch:
      launch(in.strength);
      break;
    case Input::Kind::kFlipper:
      press(in.arg, in.on);
      break;
    case Input::Kind::kNudge:
      nudge(in.arg);
      break;
  }
}

void Game::log_input(Input::Kind kind, int arg, bool on, double strength) {
  if (input_log_) input_log_->push_back(Input{r_.ticks, kind, arg, on, strength});
}

void Game::start_ball() {
  // The composite task is per ball: every group starts again, every drop target stands.
  std::fill(r_.progress.begin(), r_.progress.end(), 0);
  std::fill(r_.bank_pending.begin(), r_.bank_pending.end(), 0);
  r_.any_bank_pending = false;
  for (int i = 0; i < world_.drop_target_count(); ++i) world_.set_drop_target(i, true);
  r_.bonus = 0;
  r_.multiplier = 1;
  r_.saved = r_.tilted = false;
  r_.warnings = 0;
  r_.last_nudge = -1e9;
  if (shots_) start_ball_shots();
}

void Game::launch(double strength) {
  if (!waiting_for_launch()) return;
  log_input(Input::Kind::kLaunch, 0, false, strength);
  r_.ball_score = 0;
  start_ball();
  world_.launch(strength);
  const RulesSpec& rules = table().rules;
  // The skill-shot lane lit while the ball waited (arm_skill_shot, aimed with the flipper
  // buttons) is the one this plunge can make.
  r_.skill_open = rules.skill_group >= 0 && r_.skill_lane >= 0;
  Event& e = emit(EventKind::kLaunch);
  e.value = std::clamp(strength, 0.0, 1.0);
  e.at = world_.ball_position();
  update_lamps();
}

void Game::press(int side, bool up) {
  log_input(Input::Kind::kFlipper, side, up, 1);
  world_.clear_contacts();
  if (up && r_.tilted) return;  // tilt: the flippers are dead for the rest of the ball
  if (world_.flipper_up(side) != up) {
    if (up && waiting_for_launch()) aim_skill_shot(side);
    Event& e = emit(EventKind::kFlipper);
    e.index = side;
    e.on = up;
    e.at = world_.table().flippers[static_cast<std::size_t>(side)].pivot;
    // Lane change: a flipper button shifts the lit lanes of that group, as on real machines.
    if (const int lc = table().rules.lane_group; up && lc >= 0) {
      const auto g = static_cast<std::size_t>(lc);
      const auto n = static_cast<std::uint32_t>(members_[g].size());
      const std::uint32_t all = (1u << n) - 1, p = r_.progress[g];
      r_.progress[g] =
          side == kLeft ? (((p >> 1) | (p << (n - 1))) & all) : (((p << 1) | (p >> (n - 1))) & all);
    }
  }
  world_.set_flipper(side, up);
  score_contacts();
  score_rollovers();
  // A strike can end the ball (it flies ahead of the flipper and may leave the table).
  if (world_.has_ball() && world_.ball_end() != BallEnd::kInPlay) finish_ball(world_.ball_end());
  update_lamps();
}

void Game::nudge(int direction) {
  const NudgeSpec& n = table().nudge;
  if (n.speed <= 0 || !world_.ball_in_play() || r_.tilted || direction < 0 || direction > 2) return;
  log_input(Input::Kind::kNudge, direction, false, 1);
  const Vec2 dv =
      direction == 0 ? Vec2(n.speed, 0) : (direction == 1 ? Vec2(-n.speed, 0) : Vec2(0, n.speed));
  world_.nudge(dv);
  {
    Event& e = emit(EventKind::kNudge);
    e.index = direction;
    e.at = world_.ball_position();
  }
  const double now = world_.ball_time();
  if (now - r_.last_nudge < n.window) {
    ++r_.warnings;
    if (r_.warnings > n.warnings) {
      r_.tilted = true;
      r_.skill_open = false;  // no lane scores now: no skill shot to make either
      for (int s = 0; s < 2; ++s) world_.set_flipper(s, false);
      emit(EventKind::kTilt);
    } else {
      emit(EventKind::kTiltWarning).index = r_.warnings;
    }
  }
  r_.last_nudge = now;
  update_lamps();
}

void Game::step() {
  if (!world_.ball_in_play()) return;
  if (progress_ || !world_.contacts().empty() || !world_.rollovers_entered().empty()) {
    world_.clear_contacts();  // (with progress rules also the saucers and the balls lost)
  }
  world_.step();
  ++r_.ticks;
  if (progress_ && !world_.saucers_entered().empty()) score_saucers();
  if (!world_.contacts().empty()) score_contacts();
  if (!world_.rollovers_entered().empty() || !world_.contacts().empty()) score_rollovers();
  if (world_.ball_end() != BallEnd::kInPlay) finish_ball(world_.ball_end());
  if (world_.ball_in_play() && rolled_back()) {
    r_.rolled_time += world_.ball_time();
    if (r_.rolled_time >= world_.time_limit()) {
      // Plunge after plunge rolled back until the ball's time ran out: it ends as a timeout.
      finish_ball(BallEnd::kTimeout);
    } else {
      // The plunge did not get the ball out of the shooter lane: it waits to be launched
      // again, as on a real machine (not a lost ball).
      world_.remove_ball();
      r_.skill_open = false;
      emit(EventKind::kRearm).at = table().launcher.position;
    }
  }
  if (world_.ball_in_play()) {
    if (r_.skill_open && world_.ball_time() > table().rules.skill_window) r_.skill_open = false;
    if (r_.any_bank_pending) stand_up_banks();
    if (progress_) step_progress();
  }
  if (progress_) check_replay();
  if (!lamp_rules_.empty()) update_lamps();
}

bool Game::rolled_back() const {
  return launch_rolled_back(table(), world_.ball_position(), world_.ball_velocity(),
                            world_.ball_time());
}

void Game::award(int points, int bonus) {
  r_.score += points;
  r_.ball_score += points;
  r_.bonus += bonus;
}

void Game::mark(int group, int bit, const Vec2& at) {
  const auto g = static_cast<std::size_t>(group);
  r_.progress[g] |= 1u << bit;
  const std::size_t n = members_[g].size();
  const std::uint32_t all = n == 32 ? ~0u : (1u << n) - 1;
  if (r_.progress[g] == all) pay(group, at);
}

void Game::pay(int group, const Vec2& at) {
  const auto g = static_cast<std::size_t>(group);
  const BonusSpec& b = table().bonuses[g];
  const RulesSpec& rules = table().rules;
  r_.score += b.points;
  r_.ball_score += b.points;
  r_.progress[g] = 0;
  {
    Event& e = emit(EventKind::kBonus);
    e.points = b.points;
    e.group = group;
    e.at = at;
  }
  if (b.multiplier > 0 && r_.multiplier < rules.max_multiplier) {
    r_.multiplier = std::min(rules.max_multiplier, r_.multiplier + b.multiplier);
    Event& e = emit(EventKind::kMultiplier);
    e.index = r_.multiplier;
    e.at = at;
  }
  if (b.extra_ball && r_.extra_earned < rules.max_extra_balls) {
    ++r_.extra_earned;
    ++r_.extra_pending;
    emit(EventKind::kExtraBall).at = at;
  }
  for (const Member& m : members_[g]) {
    if (m.drop >= 0)
      r_.bank_pending[g] = r_.any_bank_pending = true;  // stand_up_banks() raises them
  }
  if (progress_) lit_by_group(group);
}

// A completed bank stands up again, target by target, as soon as the ball is clear of each.
void Game::stand_up_banks() {
  if (!r_.any_bank_pending) return;
  r_.any_bank_pending = false;
  for (std::size_t g = 0; g < members_.size(); ++g) {
    if (!r_.bank_pending[g]) continue;
    bool all = true;
    for (const Member& m : members_[g]) {
      if (m.drop < 0 || world_.drop_target_up(m.drop)) continue;
      const Shape& sh = world_.drop_shapes()[static_cast<std::size_t>(m.drop)];
      const double clear = table().ball_radius + sh.half_thickness + 1e-4;
      bool free = true;  // of every ball
      for (int b = 0; b < world_.ball_count(); ++b) {
        free = free && signed_distance(world_.ball_position(b), sh) + sh.half_thickness > clear;
      }
      if (free) {
        world_.set_drop_target(m.drop, true);
      } else {
        all = false;
      }
    }
    if (all) {
      r_.bank_pending[g] = 0;
      emit(EventKind::kBankReset).index = static_cast<int>(g);
    } else {
      r_.any_bank_pending = true;
    }
  }
}

void Game::score_contacts() {
  if (world_.contacts().empty()) return;
  const double hit_speed = table().hit_speed;
  for (const Contact& c : world_.contacts()) {
    const Body& b = world_.bodies()[static_cast<std::size_t>(c.body)];
    if (b.kind == Body::Kind::kFlipper) {
      Event& e = emit(EventKind::kFlipperStrike);
      e.body = c.body;
      e.index = b.index;
      e.speed = c.normal_speed;
      e.at = c.point;
      continue;
    }
    const bool drop = b.kind == Body::Kind::kDropTarget;
    // Tilted: the playfield is dead for the rest of the ball (no points, no targets down, no
    // progress), as on a real machine; the ball still bounces, and is heard.
    if (r_.tilted || c.normal_speed < hit_speed || (b.points <= 0 && !drop) ||
        (drop && !world_.drop_target_up(b.index))) {
      Event& e = emit(EventKind::kContact);
      e.body = c.body;
      e.speed = c.normal_speed;
      e.at = c.point;
      continue;
    }
    award(b.points, b.bonus);
    {
      Event& e = emit(drop ? EventKind::kDropTarget : EventKind::kHit);
      e.body = c.body;
      e.points = b.points;
      e.group = b.group;
      e.speed = c.normal_speed;
      e.at = c.point;
      if (drop) e.index = b.index;
    }
    if (drop) world_.set_drop_target(b.index, false);
    if (progress_) shot(element_of_body(c.body), c.point);
    if (b.group < 0) continue;
    const auto g = static_cast<std::size_t>(b.group);
    const auto& m = members_[g];
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (m[i].body == c.body && advances_group(b.group, static_cast<int>(i), r_.progress[g])) {
        mark(b.group, static_cast<int>(i), c.point);
      }
    }
  }
}

void Game::score_rollovers() {
  if (world_.rollovers_entered().empty() || r_.tilted) {  // tilted: no lane scores either
    if (!world_.contacts().empty() || r_.tilted) world_.clear_contacts();
    return;
  }
  for (int i : world_.rollovers_entered()) {
    if (shots_ && ramp_sensor(i)) continue;  // a ramp's hidden sensor: no rollover of its own
    const RolloverSpec& r = table().rollovers[static_cast<std::size_t>(i)];
    const int turns = r.spinner ? spinner_turns(r) : 1;
    award(r.points * turns, r.bonus);
    {
      Event& e = emit(r.spinner ? EventKind::kSpinner : EventKind::kRollover);
      e.index = i;
      e.points = r.points * turns;
      e.group = rollover_group_[static_cast<std::size_t>(i)];
      e.at = r.centre;
      e.value = turns;
    }
    if (progress_) {
      if (i == table().rules.kickback_rollover && r_.kickback_lit) kick_back(r);
      shot({ShotRef::Kind::kRollover, i}, r.centre);
    }
    if (r_.skill_open) {
      // Only the launch's first rollover can make the skill shot.
      r_.skill_open = false;
      if (i == r_.skill_lane) {
        const int pts = table().rules.skill_points;
        r_.score += pts;
        r_.ball_score += pts;
        Event& e = emit(EventKind::kSkillShot);
        e.points = pts;
        e.index = i;
        e.at = r.centre;
      }
    }
    const int g = rollover_group_[static_cast<std::size_t>(i)];
    const int bit = g >= 0 ? rollover_bit_[static_cast<std::size_t>(i)] : -1;
    if (g >= 0 && advances_group(g, bit, r_.progress[static_cast<std::size_t>(g)])) {
      mark(g, bit, r.centre);
    }
    if (shots_) orbit_pass(i);
  }
  world_.clear_contacts();
}

void Game::update_lamps() {
  if (lamp_rules_.empty()) return;
  // What the kinds read, once a tick (not once a lamp), and the lamps through a pointer: a
  // store to a byte may alias anything, so the members would be read again at every lamp.
  const bool save = ball_save_on(), extra = r_.extra_pending > 0;
  const bool tilt = r_.tilted && !r_.over;  // GAME OVER does not show a TILT (issue 29, bug 6)
  const int multiplier = r_.multiplier;
  // The lit lane shows while the ball waits too: the player aims it (aim_skill_shot).
  const bool aiming = !skill_lanes_.empty() && waiting_for_launch();
  const int skill =
      r_.skill_open || aiming ? r_.skill_lane : -2;  // -2: no lane (a rollover is >= -1)
  // The progress rules' lamps, packed: lock, multiball, kickback, extra ball lit, and from bit
  // 4 each mode that runs or was completed.
  const std::uint32_t pl =
      !progress_ ? 0u
                 : (r_.lock_lit ? 1u : 0u) | (r_.multiball ? 2u : 0u) |
                       (r_.kickback_lit ? 4u : 0u) | (r_.extra_lit ? 8u : 0u) |
                       ((r_.modes_done | (r_.mode >= 0 ? 1u << (r_.mode % 28) : 0u)) << 4);
  LampInputs& last = lamp_inputs_;
  if (last.valid && last.save == save && last.extra == extra && last.tilt == tilt &&
      last.multiplier == multiplier && last.skill == skill && last.progress_lamps == pl &&
      std::equal(r_.progress.begin(), r_.progress.end(), last.progress.begin(),
                 last.progress.end())) {
    return;
  }
  const std::uint32_t* progress = r_.progress.data();
  std::uint8_t* lamps = r_.lamps.data();
  for (std::size_t i = 0; i < lamp_rules_.size(); ++i) {
    const LampShows& r = lamp_rules_[i];
    bool on = false;
    switch (r.kind) {
      case LampShows::Kind::kUnknown:  // refused by the constructor
        break;
      case LampShows::Kind::kBallSave:
        on = save;
        break;
      case LampShows::Kind::kExtraBall:
        on = extra;
        break;
      case LampShows::Kind::kTilt:
        on = tilt;
        break;
      case LampShows::Kind::kMultiplier:
        on = multiplier >= r.multiplier;
        break;
      case LampShows::Kind::kMember:
        on = (progress[static_cast<std::size_t>(r.member.group)] >> r.member.bit) & 1u;
        break;
      case LampShows::Kind::kSkill:
        on = skill == r.rollover;
        break;
      case LampShows::Kind::kLock:
        on = pl & 1u;
        break;
      case LampShows::Kind::kMultiball:
        on = pl & 2u;
        break;
      case LampShows::Kind::kKickback:
        on = pl & 4u;
        break;
      case LampShows::Kind::kExtraLit:
        on = pl & 8u;
        break;
      case LampShows::Kind::kMode:
        on = (pl >> (4 + r.mode % 28)) & 1u;
        break;
    }
    if (on != (lamps[i] != 0)) {
      lamps[i] = on ? 1 : 0;
      Event& e = emit(EventKind::kLamp);
      e.index = static_cast<int>(i);
      e.on = on;
      e.at = table().lamps[i].centre;
    }
  }
  last.valid = true;
  last.save = save;
  last.extra = extra;
  last.tilt = tilt;
  last.multiplier = multiplier;
  last.skill = skill;
  last.progress_lamps = pl;
  last.progress.assign(r_.progress.begin(), r_.progress.end());
}

Event& Game::emit(EventKind kind) {
  Event& e = events_.emplace_back();
  e.kind = kind;
  e.time = world_.ball_time();
  return e;
}

void Game::finish_ball(BallEnd why) {
  const RulesSpec& rules = table().rules;
  if (why == BallEnd::kDrained && !r_.saved && !r_.tilted && world_.ball_time() < rules.ball_save) {
    // The ball saver: the drained ball is put back into play at once (an automatic plunge);
    // the ball, its score and its progress go on.
    r_.saved = true;
    emit(EventKind::kBallSaved).at = world_.ball_position();
    // The player's buttons are still held: their flippers stay up (issue 29, bug 1).
    relaunch();
    return;
  }
  if (why == BallEnd::kDrained && r_.multiball && r_.ticks < r_.multiball_save_until &&
      !r_.tilted) {
    // Multiball's ball saver: the last ball drained in its first seconds comes back too.
    emit(EventKind::kBallSaved).at = world_.ball_position();
    relaunch();
    return;
  }
  if (progress_) end_ball_progress();
  finish_ball_scoring(why);
}

// The ball saver's automatic plunge: the drained ball is put back into play at once; the
// ball, its score and its progress go on. The player's buttons are still held: their
// flippers stay up (issue 29, bug 1).
void Game::relaunch() {
  const bool held[2] = {world_.flipper_up(kLeft), world_.flipper_up(kRight)};
  world_.remove_ball();
  world_.launch(1.0);
  for (int s = 0; s < 2; ++s) {
    if (held[s]) world_.set_flipper(s, true);
  }
  Event& e = emit(EventKind::kLaunch);
  e.value = 1.0;
  e.at = world_.ball_position();
}

// The ball is over: its bonus, its score, and the next ball (or the end of the game).
void Game::finish_ball_scoring(BallEnd why) {
  if (!r_.tilted && r_.bonus > 0) {
    // The end-of-ball bonus, times its multiplier (lost to a tilt, as on real machines).
    const std::int64_t total = r_.bonus * r_.multiplier;
    r_.score += total;
    r_.ball_score += total;
    Event& e = emit(EventKind::kEndBonus);
    e.points = static_cast<int>(total);
    e.index = r_.multiplier;
    e.value = static_cast<double>(r_.bonus);
  }
  r_.last_end = why;
  r_.ball_scores.push_back(r_.ball_score);
  {
    Event& e = emit(EventKind::kBallEnd);
    e.points = static_cast<int>(r_.ball_score);
    e.end = why;
    e.at = world_.ball_position();
  }
  world_.remove_ball();  // the RNG stream runs on, so later balls differ
  r_.skill_open = false;
  r_.rolled_time = 0;
  if (r_.extra_pending > 0) {
    --r_.extra_pending;  // shoot again: the same ball number once more
  } else if (r_.ball >= balls_per_game_) {
    r_.over = true;
    if (progress_) check_replay();
    Event& e = emit(EventKind::kGameOver);
    e.points = static_cast<int>(r_.score);
    e.end = why;
    if (progress_) draw_match();
    return;
  } else {
    ++r_.ball;
  }
  // The next ball waits: nothing of this ball's shows any more (its lit lanes, its multiplier,
  // its dropped targets; issue 29, bug 5), and its skill-shot lane is lit for aiming.
  start_ball();
  arm_skill_shot();
}

}  // namespace pinball
