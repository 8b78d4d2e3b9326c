// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/environment.hpp"

#include <algorithm>
#include <cmath>

#include "pinball/core/check.hpp"

namespace pinball {

int action_count(ActionSet set) {
  return set == ActionSet::kPlayer ? kPlayerActions : kNumActions;
}

const char* action_set_name(ActionSet set) {
  return set == ActionSet::kPlayer ? "player" : "paper";
}

ActionSet parse_action_set(const std::string& name) {
  if (name == "paper") return ActionSet::kPaper;
  if (name == "player") return ActionSet::kPlayer;
  throw UserError("unknown action set '" + name + "' (known: paper, player)");
}

std::string action_name(ActionSet set, int a, bool launch) {
  if (set == ActionSet::kPaper) return a == kFlip ? "flip" : "wait";
  if (launch) return "plunge " + std::to_string(a) + "/" + std::to_string(kPlayerActions - 1);
  static const char* const kNames[kPlayerActions] = {"release", "hold L",  "hold R",   "hold both",
                                                     "tap L",   "tap R",   "tap both", "nudge L",
                                                     "nudge R", "nudge up"};
  return a >= 0 && a < kPlayerActions ? kNames[a] : "?";
}

Environment::Environment(const TableSpec& spec, ActionSet actions, bool state_vector)
    : game_(spec, 0, 1),
      actions_(actions),
      state_vector_(state_vector),
      launch_decisions_(actions == ActionSet::kPlayer && has_plunger(spec)),
      clock_(spec) {}

bool Environment::has_plunger(const TableSpec& table) {
  return table.launcher.has_plunger();
}

bool Environment::in_control_region(const Game& game) {
  const World& w = game.world();
  if (!w.ball_in_play()) return false;
  for (int i = 0; i < w.ball_count(); ++i) {
    if (game.table().control.contains(w.ball_position(i))) return true;
  }
  return false;
}

double Environment::ball_urgency(const World& w, int ball) {
  const TableSpec& t = w.table();
  const Vec2& p = w.ball_position(ball);
  const double vy = w.ball_velocity(ball).y();
  // y(s) = p.y + vy s - g s^2 / 2 reaches drain_y at the larger root (the ball falls, then).
  const double drop = std::max(0.0, p.y() - t.drain_y);
  double time = 0;
  if (t.gravity > 0) {
    time = (vy + std::sqrt(vy * vy + 2 * t.gravity * drop)) / t.gravity;
  } else {
    time = vy < 0 ? drop / -vy : kLaneUrgency / 2;  // a flat table: at its speed, or never
  }
  if (w.ball_held(ball)) return kHeldUrgency + time;
  const bool lane =
      std::abs(p.x() - t.launcher.position.x()) < 2 * t.ball_radius && p.y() < 0.75 * t.height;
  return lane ? kLaneUrgency + time : time;
}

int Environment::balls_by_urgency(const World& w, std::array<int, kMaxBalls>& order) {
  const int n = std::min(w.ball_count(), kMaxBalls);
  std::array<double, kMaxBalls> key{};
  for (int i = 0; i < n; ++i) {
    order[static_cast<std::size_t>(i)] = i;
    if (n > 1) key[static_cast<std::size_t>(i)] = ball_urgency(w, i);
  }
  std::stable_sort(order.begin(), order.begin() + n, [&key](int a, int b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  return n;
}

int Environment::state_balls(const TableSpec& t) {
  return t.rules.lock.empty() ? 1 : std::clamp(t.rules.multiball_balls, 1, kMaxBalls);
}

namespace {
// The most urgent ball (0 without several balls), or -1 without a ball on the table.
int most_urgent(const World& w) {
  if (!w.has_ball()) return -1;
  if (w.ball_count() == 1) return 0;
  std::array<int, kMaxBalls> order{};
  Environment::balls_by_urgency(w, order);
  return order[0];
}
}  // namespace

Observation Environment::observe(const Game& game, bool state_vector, bool launch) {
  Observation o;
  const World& w = game.world();
  const int first = std::max(0, most_urgent(w));
  o.position = w.ball_position(first);
  o.velocity = w.ball_velocity(first);
  o.composite = game.composite_state();
  o.in_region = in_control_region(game);
  o.launch = launch;
  o.game = &game;
  if (state_vector) {
    o.state.resize(static_cast<std::size_t>(state_size(game.table())));
    write_state(game, launch, o.state.data());
  }
  return o;
}

namespace {
constexpr int kStateFixed = state_index::kFixed;  // the entries before the per-rollover ones
constexpr int kBallEntries = 5;                   // x, y, vx, vy, present of each further ball

// The rules' progress entries the table has (state_size), in their order.
std::vector<std::string> progress_names(const TableSpec& t) {
  std::vector<std::string> n;
  for (std::size_t m = 0; m < t.modes.size(); ++m) n.push_back("mode_" + std::to_string(m));
  if (!t.modes.empty()) n.push_back("mode_time");
  if (!t.rules.lock.empty()) {
    n.push_back("lock_lit");
    if (t.rules.locks > 0) n.push_back("balls_locked");
    n.push_back("multiball");
  }
  if (!t.rules.kickback.empty()) n.push_back("kickback_lit");
  if (t.rules.extra_ball_modes > 0) n.push_back("extra_ball_lit");
  return n;
}

int write_progress(const Game& game, float* out) {
  const TableSpec& t = game.table();
  const RulesSpec& r = t.rules;
  int k = 0;
  for (std::size_t m = 0; m < t.modes.size(); ++m) {
    out[k++] = game.mode() == static_cast<int>(m) ? 1.f : 0.f;
  }
  if (!t.modes.empty()) {
    const int m = game.mode();
    const double span = m >= 0 ? t.modes[static_cast<std::size_t>(m)].time : 0;
    out[k++] =
        span > 0 ? static_cast<float>(std::clamp(game.mode_time_left() / span, 0.0, 1.0)) : 0.f;
  }
  if (!r.lock.empty()) {
    out[k++] = game.lock_lit() ? 1.f : 0.f;
    if (r.locks > 0) {
      out[k++] = static_cast<float>(game.balls_locked()) / static_cast<float>(r.locks);
    }
    out[k++] = game.multiball() ? 1.f : 0.f;
  }
  if (!r.kickback.empty()) out[k++] = game.kickback_lit() ? 1.f : 0.f;
  if (r.extra_ball_modes > 0) out[k++] = game.extra_ball_lit() ? 1.f : 0.f;
  return k;
}

// The balls after the most urgent one, by urgency, in the state_balls() - 1 slots.
int write_other_balls(const World& w, float* out) {
  const TableSpec& t = w.table();
  const int slots = Environment::state_balls(t) - 1;
  std::array<int, kMaxBalls> order{};
  const int n = w.has_ball() ? Environment::balls_by_urgency(w, order) : 0;
  int k = 0;
  for (int s = 1; s <= slots; ++s) {
    if (s >= n) {
      for (int e = 0; e < kBallEntries; ++e) out[k++] = 0.f;
      continue;
    }
    const int i = order[static_cast<std::size_t>(s)];
    const Vec2& p = w.ball_position(i);
    const Vec2& v = w.ball_velocity(i);
    out[k++] = static_cast<float>(2 * p.x() / t.width - 1);
    out[k++] = static_cast<float>(2 * p.y() / t.height - 1);
    out[k++] = static_cast<float>(v.x() / 4);
    out[k++] = static_cast<float>(v.y() / 4);
    out[k++] = 1.f;
  }
  return k;
}
}  // namespace

int Environment::state_size(const TableSpec& t) {
  const int members = composite_members(t);
  return kStateFixed + static_cast<int>(t.rollovers.size()) + members +
         static_cast<int>(t.drop_targets.size()) + (state_balls(t) - 1) * kBallEntries +
         static_cast<int>(progress_names(t).size());
}

std::vector<std::string> Environment::state_names(const TableSpec& t) {
  std::vector<std::string> n = {
      "x",         "y",         "vx",         "vy",          "left_u",       "left_v",
      "right_u",   "right_v",   "left_angle", "right_angle", "left_pressed", "right_pressed",
      "in_region", "at_launch", "ball_save",  "multiplier",  "extra_ball",   "tilt_warnings",
      "tilted",    "ball_time"};
  for (std::size_t i = 0; i < t.rollovers.size(); ++i)
    n.push_back("skill_lane_" + std::to_string(i));
  const int members = composite_members(t);
  for (int i = 0; i < members; ++i) n.push_back("member_" + std::to_string(i));
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i)
    n.push_back("drop_up_" + std::to_string(i));
  for (int b = 1; b < state_balls(t); ++b) {
    const std::string ball = "ball" + std::to_string(b) + "_";
    for (const char* e : {"x", "y", "vx", "vy", "present"}) n.push_back(ball + e);
  }
  for (std::string& p : progress_names(t)) n.push_back(std::move(p));
  return n;
}

void Environment::write_state(const Game& game, bool launch, float* out) {
  const TableSpec& t = game.table();
  const World& w = game.world();
  const int first = most_urgent(w);
  const bool ball = first >= 0;
  const Vec2 p = ball ? w.ball_position(first) : t.launcher.position;
  const Vec2 v = ball ? w.ball_velocity(first) : Vec2(0, 0);
  int k = 0;
  out[k++] = static_cast<float>(2 * p.x() / t.width - 1);
  out[k++] = static_cast<float>(2 * p.y() / t.height - 1);
  out[k++] = static_cast<float>(v.x() / 4);
  out[k++] = static_cast<float>(v.y() / 4);
  for (int side = 0; side < 2; ++side) {
    // The ball in each flipper's frame at rest: along its axis and across it, in lengths.
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    const Vec2 d = p - f.pivot;
    const double c = std::cos(f.rest_angle), sn = std::sin(f.rest_angle);
    out[k++] = static_cast<float>(std::clamp((d.x() * c + d.y() * sn) / f.length, -4.0, 4.0));
    out[k++] = static_cast<float>(std::clamp((d.y() * c - d.x() * sn) / f.length, -4.0, 4.0));
  }
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    const double span = f.up_angle - f.rest_angle;
    out[k++] = static_cast<float>(span != 0 ? (w.flipper_angle(side) - f.rest_angle) / span : 0);
  }
  out[k++] = w.flipper_up(kLeft) ? 1.f : 0.f;
  out[k++] = w.flipper_up(kRight) ? 1.f : 0.f;
  out[k++] = in_control_region(game) ? 1.f : 0.f;
  out[k++] = launch ? 1.f : 0.f;
  const RulesSpec& r = t.rules;
  out[k++] = game.ball_save_on() && r.ball_save > 0
                 ? static_cast<float>((r.ball_save - w.ball_time()) / r.ball_save)
                 : 0.f;
  out[k++] = r.max_multiplier > 1 ? static_cast<float>(game.multiplier() - 1) /
                                        static_cast<float>(r.max_multiplier - 1)
                                  : 0.f;
  out[k++] = game.extra_balls_pending() > 0 ? 1.f : 0.f;
  out[k++] = static_cast<float>(game.tilt_warnings()) / static_cast<float>(t.nudge.warnings + 1);
  out[k++] = game.tilted() ? 1.f : 0.f;
  out[k++] = ball ? static_cast<float>(w.ball_time() / t.max_ball_time) : 0.f;
  // The lit skill lane once plunged (a waiting ball's aimed lane is not shown: agents do not
  // aim it, and the shipped agents were trained without it).
  const int skill = game.waiting_for_launch() ? -1 : game.skill_lane();
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    out[k++] = skill == static_cast<int>(i) ? 1.f : 0.f;
  }
  for (int g = 0; g < game.group_count(); ++g) {
    const std::uint32_t prog = game.group_progress(g);
    for (int b = 0; b < game.group_size(g); ++b) out[k++] = (prog >> b) & 1u ? 1.f : 0.f;
  }
  for (int i = 0; i < w.drop_target_count(); ++i) out[k++] = w.drop_target_up(i) ? 1.f : 0.f;
  k += write_other_balls(w, out + k);
  k += write_progress(game, out + k);
  if (k != state_size(t)) {  // always on: the callers' buffers are state_size() long
    check_failed(
        __FILE__, __LINE__,
        "state vector of " + std::to_string(k) + " entries, not " + std::to_string(state_size(t)));
  }
}

namespace {
// What a State keeps of the observation (the rest is the game's or made from it), copied
// from an Observation into a State or back.
template <class From, class To>
void copy_observed(const From& from, To& to) {
  to.position = from.position;
  to.velocity = from.velocity;
  to.composite = from.composite;
  to.in_region = from.in_region;
  to.launch = from.launch;
}
}  // namespace

Environment::State Environment::snapshot() const {
  State s;
  game_.save(s.game);
  copy_observed(obs_, s);
  s.done = done_;
  s.total_ticks = total_ticks_;
  return s;
}

void Environment::restore(const State& s) {
  game_.restore(s.game);
  copy_observed(s, obs_);
  obs_.game = &game_;
  if (state_vector_) {
    obs_.state.resize(static_cast<std::size_t>(state_size(game_.table())));
    write_state(game_, obs_.launch, obs_.state.data());
  }
  done_ = s.done;
  total_ticks_ = s.total_ticks;
}

namespace {
// A tap of the flippers in `mask` (bit 0 left, bit 1 right): those held go down first, then up
// and down at once. The paper's flip is a tap of both (its agents never hold a flipper).
void tap(Game& game, int mask) {
  for (int side = 0; side < 2; ++side) {
    if (((mask >> side) & 1) && game.world().flipper_up(side)) game.press(side, false);
  }
  for (int side = 0; side < 2; ++side) {
    if ((mask >> side) & 1) game.press(side, true);
  }
  for (int side = 0; side < 2; ++side) {
    if ((mask >> side) & 1) game.press(side, false);
  }
}
}  // namespace

void Environment::apply_action(Game& game, int action) {
  if (action == kFlip) tap(game, 3);
}

void Environment::apply_action(Game& game, ActionSet set, int action) {
  if (set == ActionSet::kPaper) {
    apply_action(game, action);
    return;
  }
  if (action >= kFirstNudge) {
    game.nudge(action - kFirstNudge);
    return;
  }
  if (action >= kFirstTap) {
    tap(game, action - kFirstTap + 1);  // a flipper not tapped stays as it is
    return;
  }
  for (int side = 0; side < 2; ++side) {
    const bool want = (action >> side) & 1;
    if (game.world().flipper_up(side) != want) game.press(side, want);
    if (!game.ball_in_play()) return;  // the strike ended the ball
  }
}

double Environment::launch_strength(int action) {
  return static_cast<double>(std::clamp(action, 0, kPlayerActions - 1)) / (kPlayerActions - 1);
}

TimeStep Environment::run_to_decision() {
  TimeStep ts;
  const std::int64_t before = game_.score();
  bool launch = false;
  while (game_.ball_in_play()) {
    game_.step();
    ++ts.ticks;
    // A ball that rolled back into the launcher is launched again: by the agent where it makes
    // launch decisions (at most kMaxLaunchDecisions a ball), else at full strength. (The ball
    // saver relaunches by itself: Game::finish_ball.)
    if (game_.waiting_for_launch() && game_.ball_scores().empty()) {
      if (launch_decisions_ && launches_this_ball_ < kMaxLaunchDecisions) {
        launch = true;
        break;
      }
      game_.launch();
    }
    if (!game_.ball_in_play()) break;
    clock_.ticked();
    if (clock_.due(in_control_region(game_))) break;
  }
  ts.reward = static_cast<double>(game_.score() - before);
  total_ticks_ += static_cast<std::uint64_t>(ts.ticks);
  if (!launch && !game_.ball_in_play()) {
    done_ = true;
    ts.truncated = game_.last_ball_end() == BallEnd::kTimeout;
    ts.terminal = !ts.truncated;
  }
  count_events();
  obs_ = observe(game_, state_vector_, launch);
  ts.observation = obs_;
  return ts;
}

void Environment::count_events() {
  for (const Event& e : game_.events()) ++event_counts_[static_cast<std::size_t>(e.kind)];
  game_.clear_events();
}

TimeStep Environment::reset(std::uint64_t seed) {
  game_.new_game(seed);
  done_ = false;
  launches_this_ball_ = 0;
  if (launch_decisions_) {
    // The first decision is the plunge.
    TimeStep ts;
    obs_ = observe(game_, state_vector_, true);
    ts.observation = obs_;
    return ts;
  }
  game_.launch();
  clock_.restart();
  return run_to_decision();
}

TimeStep Environment::step(int action) {
  if (done_) throw StepAfterEnd("Environment::step after the end of the ball (reset first)");
  if (action < 0 || action >= action_count()) {
    throw UserError("action " + std::to_string(action) + " is outside the " +
                    action_set_name(actions_) + " action set (0.." +
                    std::to_string(action_count() - 1) + ")");
  }
  if (obs_.launch) {
    ++launches_this_ball_;
    game_.launch(launch_strength(action));
    clock_.restart();
    return run_to_decision();
  }
  const std::int64_t before = game_.score();
  apply_action(game_, actions_, action);
  const double strike_reward = static_cast<double>(game_.score() - before);
  clock_.decided();
  TimeStep ts = run_to_decision();  // at once if the strike ended the ball
  ts.reward += strike_reward;
  return ts;
}

}  // namespace pinball
