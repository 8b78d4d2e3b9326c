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
  return w.ball_in_play() && game.table().control.contains(w.ball_position());
}

Observation Environment::observe(const Game& game, bool state_vector, bool launch) {
  Observation o;
  const World& w = game.world();
  o.position = w.ball_position();
  o.velocity = w.ball_velocity();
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
}

int Environment::state_size(const TableSpec& t) {
  const int members = composite_members(t);
  return kStateFixed + static_cast<int>(t.rollovers.size()) + members +
         static_cast<int>(t.drop_targets.size());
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
  return n;
}

void Environment::write_state(const Game& game, bool launch, float* out) {
  const TableSpec& t = game.table();
  const World& w = game.world();
  const bool ball = w.has_ball();
  const Vec2 p = ball ? w.ball_position() : t.launcher.position;
  const Vec2 v = ball ? w.ball_velocity() : Vec2(0, 0);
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
