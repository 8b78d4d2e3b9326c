// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "pinball/core/check.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::view {

namespace {
constexpr double kFlashSeconds = 0.35;
constexpr double kPopupSeconds = 0.9;

std::string points_text(std::int64_t n) {
  return std::to_string(n) + (n == 1 ? " point" : " points");
}

// Concatenation by append: GCC 12's -Wrestrict misfires on "literal" + std::string&&.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}
}  // namespace

Session::Session(SessionOptions options) : o_(std::move(options)) {
  if (o_.tables.empty()) throw UserError("no table to play");
  if (o_.balls < 1) throw UserError("--balls must be at least 1");
  if (!(o_.speed >= kMinSpeed && o_.speed <= kMaxSpeed)) {
    throw UserError("--speed must be between 0.25 and 64");
  }
  speed_ = o_.speed;
  overlay_ = o_.overlay;
  muted_ = o_.muted;
  table_index_ = std::clamp(o_.table_index, 0, static_cast<int>(o_.tables.size()) - 1);
  if (!o_.scores_path.empty()) scores_ = read_scores(o_.scores_path, o_.warn);
  load_table(table_index_);  // throws for a bad starting table: the user asked for it
  if (o_.replay) {
    check_replay_table(*o_.replay, table_);  // throws, saying why, for a changed table
    replay_ = std::make_unique<ReplayPlayer>(*o_.replay, *game_);
    restart_replay();
    return;
  }
  if (!o_.versus.empty()) {
    // The named agent must exist: an error, not a message in the window.
    std::unique_ptr<Controller> c = o_.make_controller(o_.versus, table_);
    if (!c) throw UserError("no agent '" + o_.versus + "'");
    begin_versus(std::move(c));
    return;
  }
  if (!o_.first_agent.empty()) {
    auto it = std::find(o_.agents.begin(), o_.agents.end(), o_.first_agent);
    if (it == o_.agents.end()) it = o_.agents.insert(o_.agents.begin(), o_.first_agent);
    player_index_ = 1 + static_cast<int>(it - o_.agents.begin());
    last_agent_ = o_.first_agent;
    // The named agent must exist: build it here so a bad name is an error, not a warning.
    controller_ = o_.make_controller(o_.first_agent, table_);
    if (!controller_) throw UserError("no agent '" + o_.first_agent + "'");
    controller_->on_launch(*game_);
  }
}

Session::~Session() {
  try {
    finish();
  } catch (...) {
    // finish() saves agent state; a destructor must not throw.
  }
}

void Session::finish() {
  if (finished_) return;
  finished_ = true;
  flush_pending();  // a high game whose initials were being typed is saved with what was typed
  if (controller_) controller_->on_exit();
  if (opponent_) opponent_->on_exit();
}

void Session::show_game(const Game& game) {
  if (game.table().fingerprint() != table_.fingerprint()) {
    throw UserError("cannot show a game of table '" + game.table().name + "' in a session of '" +
                    table_.name + "'");
  }
  recorder_->cancel();
  *game_ = game;
  // The game jumps: draw its flippers where they are, with no swing.
  for (int side = 0; side < 2; ++side) swing_[side] = Swing{game_->world().flipper_angle(side), {}};
  game_->set_input_log(nullptr);
}

void Session::load_table(int index) {
  table_ = pinball::load_table(o_.tables[static_cast<std::size_t>(index)]);
  table_index_ = index;
  ++table_generation_;
  recorder_.reset();  // it points into the old game
  game_ = std::make_unique<Game>(table_, o_.seed, o_.balls);
  recorder_ = std::make_unique<BallRecorder>(*game_);
  refresh_bests();
  flash_until_.assign(game_->world().bodies().size(), 0.0);
  rollover_until_.assign(table_.rollovers.size(), 0.0);
  spins_.clear();
  popups_.clear();
  for (int side = 0; side < 2; ++side) {
    swing_[side] = Swing{table_.flippers[static_cast<std::size_t>(side)].rest_angle, {}};
  }
  start_game();
}

void Session::start_game() {
  flush_pending();
  game_seed_ = derive_seed(o_.seed, games_started_++);
  game_->new_game(game_seed_);
  recorder_->cancel();
  launches_ = 0;
  game_all_1x_ = true;
  new_game_id();
  refresh_bests();
  accumulator_ = 0;
  agent_wait_ = 0;
  ball_by_person_ = false;
  pulling_ = false;
  held_[0] = held_[1] = false;
  if (controller_) controller_->on_launch(*game_);
}

bool Session::set_player(int index) {
  const int n = 1 + static_cast<int>(o_.agents.size());
  index = ((index % n) + n) % n;
  if (index == 0 && player_index_ == 0 && !controller_) {
    // Round every agent and back (none could be loaded): the person's game goes on as it was.
    say("you play: " + o_.player, 1.5, false);
    return true;
  }
  recorder_->cancel();  // a ball someone else plays on is nobody's replay
  if (index == 0) {
    const bool from_agent = player_index_ != 0;
    release_person_flippers();
    if (controller_) controller_->on_exit();
    controller_.reset();
    player_index_ = 0;
    ball_by_person_ = false;  // a ball an agent started is not a person's
    // A person's game is theirs from its first ball: not the agents' game played on (and a
    // person's own game, when every agent failed to load, stays theirs).
    const bool touched =
        from_agent && (game_->ball_in_play() || game_->score() > 0 || game_->ball_number() > 1);
    if (touched && !match_) start_game();
    say("you play: " + o_.player + (touched ? ", a new game" : ""), 1.5, false);
    return true;
  }
  std::unique_ptr<Controller> c;
  try {
    c = o_.make_controller(o_.agents[static_cast<std::size_t>(index - 1)], table_);
  } catch (const std::exception& e) {
    if (o_.warn) o_.warn(e.what());
    say(std::string("cannot use agent: ") + e.what(), 3, false);
    return false;
  }
  if (!c) return false;
  release_person_flippers();
  if (controller_) controller_->on_exit();
  controller_ = std::move(c);
  player_index_ = index;
  last_agent_ = o_.agents[static_cast<std::size_t>(index - 1)];
  ball_by_person_ = false;
  agent_wait_ = 0;
  controller_->on_launch(*game_);
  say("watching: " + controller_->name(), 1.5, false);
  return true;
}

std::string Session::player_name() const {
  return controller_ ? controller_->name() : o_.player;
}

void Session::release_person_flippers() {
  for (int side = 0; side < 2; ++side) {
    if (held_[side]) game_->press(side, false);
    held_[side] = false;
  }
  take_events();
}

void Session::flipper_key(int side, bool down) {
  if (side != 0 && side != 1) return;
  if (!person_playing() || paused_) {
    held_[side] = false;  // agents own the flippers; paused, nothing moves
    return;
  }
  if (held_[side] == down) return;
  held_[side] = down;
  if (down) ++presses_[side];
  game_->press(side, down);
  take_events();
}

void Session::launch_key() {
  if (paused_ || entering_) return;
  if (replay_) {
    restart_replay();
    return;
  }
  if (match_ && match_->phase != Match::Phase::kPerson) {
    switch (match_->phase) {
      case Match::Phase::kAgent:
        if (wall_ - match_->agent_since >= kVersusHurrySeconds) skip_agent_ball();
        break;
      case Match::Phase::kResult:
        if (wall_ - match_->result_since >= kVersusHurrySeconds) next_versus_ball();
        break;
      default:  // the final result: a new match against the same agent
        if (wall_ - match_->final_since >= kVersusHurrySeconds) begin_versus(std::move(opponent_));
        break;
    }
    return;
  }
  if (!person_playing()) return;
  if (game_->game_over()) {
    // Space on GAME OVER starts a new game, nothing more: its ball waits at the plunger for a
    // press of its own (the release of this one must not fire it at no strength).
    start_game();
    return;
  }
  if (!game_->waiting_for_launch() || pulling_) return;
  if (table_.launcher.has_plunger()) {
    pulling_ = true;  // the plunger: the strength comes from how long Space is held
    pull_start_ = wall_;
  } else {
    fire_plunger(1.0);
  }
}

void Session::launch_release() {
  if (!pulling_) return;
  const double strength = plunger_pull();
  pulling_ = false;
  if (person_playing() && !paused_ && game_->waiting_for_launch()) fire_plunger(strength);
}

double Session::plunger_pull() const {
  if (!pulling_) return 0;
  return std::clamp((wall_ - pull_start_) / kPlungerPullSeconds, 0.0, 1.0);
}

void Session::fire_plunger(double strength) {
  game_->world().set_time_limit(kPersonBallTime);
  recorder_->begin(ball_seed());  // reseeds the world: every ball starts from its own seed
  recorder_->note_speed(speed_);
  game_->launch(strength);
  ++launches_;
  ball_by_person_ = true;
  take_events();
}

void Session::nudge_key(int direction) {
  if (!person_playing() || paused_ || !game_->ball_in_play()) return;
  game_->nudge(direction);
  take_events();
}

void Session::toggle_help() {
  help_ = !help_;
  if (help_ && !paused_) {
    toggle_pause();  // the ball must not drain behind the panel
    paused_by_help_ = true;
  } else if (!help_ && paused_by_help_) {
    paused_by_help_ = false;
    if (paused_) toggle_pause();
  }
}

void Session::toggle_pause() {
  paused_by_help_ = false;
  paused_ = !paused_;
  if (!paused_) help_ = false;  // the ball must not run behind the panel either
  if (paused_) {
    pulling_ = false;
    release_person_flippers();
  } else {
    accumulator_ = 0;  // no catch-up for the time spent paused
  }
}

void Session::quit_key() {
  if (help_) {
    toggle_help();
  } else {
    request_quit();
  }
}

bool Session::confirmed(char key, const char* message) {
  const bool under_way = person_playing() && !game_->game_over() &&
                         (game_->ball_in_play() || game_->score() > 0 || game_->ball_number() > 1);
  if (!under_way) return true;
  if (confirm_key_ == key && wall_ <= confirm_until_) {
    confirm_key_ = 0;
    return true;
  }
  confirm_key_ = key;
  confirm_until_ = wall_ + kConfirmSeconds;
  say(message, kConfirmSeconds, false);
  return false;
}

void Session::new_game() {
  if (replay_) return;
  if (!confirmed('N', match_ ? "N again: this match starts over, and its balls are lost"
                             : "N again: a new game, and this one is lost")) {
    return;
  }
  release_person_flippers();
  if (match_) {
    // N in a match: the match starts again from its first ball, with new balls.
    if (controller_) opponent_ = std::move(controller_);
    begin_versus(std::move(opponent_));
    return;
  }
  start_game();
  say("new game", 1.2, false);
}

void Session::next_table() {
  if (replay_ || match_) {
    say(replay_ ? "a replay stays on its table" : "T: not during a versus match (V leaves it)", 2,
        false);
    return;
  }
  const int n = static_cast<int>(o_.tables.size());
  if (n > 1 && !confirmed('T', "T again: the next table, and this game is lost")) return;
  for (int k = 1; k <= n; ++k) {
    const int i = (table_index_ + k) % n;
    try {
      load_table(i);
      if (controller_) {
        // Agents are built for one table (its regions, its fingerprint): rebuild.
        std::unique_ptr<Controller> c = o_.make_controller(controller_->name(), table_);
        controller_->on_exit();
        controller_ = std::move(c);
        controller_->on_launch(*game_);
      }
      say("table: " + table_.name, 1.5, false);
      return;
    } catch (const std::exception& e) {
      if (o_.warn) o_.warn(e.what());
      if (controller_ && table_index_ == i) {
        // The table loaded but the agent does not fit it: a person plays on.
        controller_->on_exit();
        controller_.reset();
        player_index_ = 0;
        say(std::string("agent unavailable here: ") + e.what(), 3, false);
        return;
      }
    }
  }
}

void Session::next_player() {
  if (replay_ || match_) {
    say(replay_ ? "a replay has no players to switch"
                : "A: not during a versus match (V leaves it)",
        2, false);
    return;
  }
  if (o_.agents.empty()) return;  // nobody to hand the game to
  // A is next to Z: one slip of the finger does not hand a person's game to an agent.
  if (!confirmed('A', game_->ball_in_play()
                          ? "A again: an agent plays on, and this ball is not yours"
                          : "A again: an agent plays on with this game")) {
    return;
  }
  // A broken agent (say, an unreadable file) is skipped; the person always works.
  const int n = 1 + static_cast<int>(o_.agents.size());
  for (int k = 1; k <= n; ++k) {
    if (set_player(player_index_ + k)) return;
  }
}

void Session::faster() {
  for (double s : kSpeeds) {
    if (s > speed_ * 1.0001) {
      speed_ = s;
      break;
    }
  }
  recorder_->note_speed(speed_);  // a ball played partly at another speed is marked so
}

void Session::slower() {
  for (auto it = std::rbegin(kSpeeds); it != std::rend(kSpeeds); ++it) {
    if (*it < speed_ * 0.9999) {
      speed_ = *it;
      break;
    }
  }
  recorder_->note_speed(speed_);
}

void Session::focus_lost() {
  pulling_ = false;
  release_person_flippers();
  // Watching an agent (perhaps learning) goes on in the background; a person's game waits.
  if (person_playing() && !paused_) paused_ = true;
}

std::int64_t Session::advance(double wall_dt) {
  wall_ += std::max(0.0, wall_dt);
  if (paused_) {
    // Paused, the messages wait (they are not drawn under PAUSED): their time stands still.
    for (Message& m : messages_) {
      m.born += std::max(0.0, wall_dt);
      m.until += std::max(0.0, wall_dt);
    }
  }
  const auto alive = [this](const auto& m) { return m.until > wall_; };
  std::erase_if(messages_, [&](const Message& m) { return !alive(m); });
  std::erase_if(popups_, [&](const Popup& p) { return !alive(p); });
  update_swings();
  if (wall_ >= attract_due()) enter_attract();
  if (paused_) return 0;
  if (match_ && match_->phase == Match::Phase::kResult &&
      wall_ - match_->result_since >= kVersusResultSeconds) {
    next_versus_ball();
  }
  const double dt = table_.time_step;
  accumulator_ += std::max(0.0, wall_dt) * speed_;
  accumulator_ = std::min(accumulator_, kMaxCatchUp * speed_);
  std::int64_t steps = 0;
  while (accumulator_ >= dt) {
    accumulator_ -= dt;
    tick();
    ++steps;
    if (quit_) break;
  }
  return steps;
}

void Session::tick() {
  const double dt = table_.time_step;
  Game& g = *game_;
  if (replay_) {
    if (!replay_->done()) {
      replay_->step();
      take_events();
    }
    return;
  }
  if (controller_) {
    if (g.game_over()) {
      agent_wait_ += dt;
      if (agent_wait_ >= kAgentRestartDelay) start_game();
      return;
    }
    if (g.waiting_for_launch()) {
      agent_wait_ += dt;
      if (agent_wait_ >= kAgentLaunchDelay) {
        agent_wait_ = 0;
        if (match_) {
          // The person's ball again: the same seed and the same time limit.
          g.world().set_time_limit(kPersonBallTime);
          g.world().rng().reseed(ball_seed());
        } else {
          g.world().set_time_limit(table_.max_ball_time);
        }
        g.launch(controller_->launch_strength(g));
        ++launches_;
        controller_->on_launch(g);
        take_events();
      }
      return;
    }
    if (!g.ball_in_play()) return;
    controller_->before_step(g);
    g.step();
    controller_->after_step(g);
    take_events();
    return;
  }
  if (!g.ball_in_play()) return;
  g.step();
  take_events();
}

void Session::take_events() {
  Game& g = *game_;
  const auto& bodies = g.world().bodies();
  // The wall time the simulation has reached: the accumulator holds what is still to run.
  const double cue_time = wall_ - accumulator_ / speed_;
  for (const Event& e : g.events()) {
    cues_for(e, g, cue_time, cue_state_, cues_);
    describe_event(e);
    describe_progress(e);
    switch (e.kind) {
      case EventKind::kHit: {
        if (e.body >= 0 && static_cast<std::size_t>(e.body) < flash_until_.size()) {
          flash_until_[static_cast<std::size_t>(e.body)] = wall_ + kFlashSeconds;
          const Body& b = bodies[static_cast<std::size_t>(e.body)];
          Vec2 at = g.world().ball_position();
          if (b.kind == Body::Kind::kObstacle) {
            const auto& o = table_.obstacles[static_cast<std::size_t>(b.index)];
            at = o.centre + Vec2(0, o.radius);
          }
          popup(e.points, at, e.body);
        }
        break;
      }
      case EventKind::kBonus: {
        say(cat("BONUS +", std::to_string(e.points)), 1.6, true);
        break;
      }
      case EventKind::kBallEnd: {
        const bool person = ball_by_person_ && person_playing();
        if (person) {
          record_ball(e);
        } else if (match_ && match_->phase == Match::Phase::kAgent) {
          record_agent_ball(e.points);
        }
        if (replay_) {
          say(cat("replay over: ", points_text(e.points),
                  " (played: ", points_text(replay_->replay().score), ")"),
              8, false);
        } else if (match_) {
          say(cat(person ? "your ball " : player_name() + "'s ball ",
                  std::to_string(match_->ball + 1), ": ", points_text(e.points)),
              2.5, false);
        } else {
          say(cat("ball ", std::to_string(g.ball_scores().size()), ": ", points_text(e.points)),
              1.8, false);
        }
        ball_by_person_ = false;
        held_[0] = held_[1] = false;  // the flippers dropped with the ball: a new press lifts
        break;
      }
      case EventKind::kGameOver:
        agent_wait_ = 0;
        idle_since_ = wall_;  // the attract mode comes after GAME OVER has been up a while
        break;
      default:
        break;
    }
  }
  g.clear_events();
  if (versus_next_ != Next::kNone) after_versus_ball();  // changes the game: after the loop
  if (cues_.size() > kMaxPendingCues) {
    cues_.erase(cues_.begin(), cues_.end() - static_cast<std::ptrdiff_t>(kMaxPendingCues));
  }
}

std::vector<SoundCue> Session::take_cues() {
  std::vector<SoundCue> out;
  out.swap(cues_);
  return out;
}

void Session::update_swings() {
  for (int side = 0; side < 2; ++side) {
    Swing& w = swing_[side];
    // A frame shows each position the button gave the flipper, one a frame
    // (flipper_visual_angle: the first not yet shown). A press is drawn up in the frame after
    // it, where the physics has it (issue 29: no frames of lag); an agent's press and release
    // within one tick is still seen, up for one frame. A new frame: the one shown is done.
    if (!w.targets.empty()) {
      w.angle = w.targets.front();
      w.targets.erase(w.targets.begin());
    }
    // The game also drops the flippers without a press (a ball's end, a tilt): with nothing
    // queued, the drawn flipper is where the flipper is.
    if (w.targets.empty() && side < static_cast<int>(table_.flippers.size())) {
      w.angle = game_->world().flipper_angle(side);
    }
  }
}

// What the player is told on screen about an event (beyond flashes and popups).
void Session::describe_event(const Event& e) {
  const Game& g = *game_;
  switch (e.kind) {
    case EventKind::kFlipper: {
      if (e.index < 0 || e.index > 1) break;
      const FlipperSpec& f = table_.flippers[static_cast<std::size_t>(e.index)];
      swing_[e.index].targets.push_back(e.on ? f.up_angle : f.rest_angle);
      break;
    }
    case EventKind::kDropTarget:
    case EventKind::kRollover:
      if (e.kind == EventKind::kRollover && e.index >= 0 &&
          static_cast<std::size_t>(e.index) < rollover_until_.size()) {
        rollover_until_[static_cast<std::size_t>(e.index)] = wall_ + kFlashSeconds;
      }
      if (e.points > 0) {
        // Keyed apart from the bodies' popups (a rollover is no body).
        popup(e.points, e.at,
              (e.kind == EventKind::kRollover ? 1 : 2) * (1 << 20) + std::max(0, e.index));
      }
      break;
    case EventKind::kSkillShot:
      say(cat("SKILL SHOT +", std::to_string(e.points)), 2.0, true);
      break;
    case EventKind::kBallSaved:
      say("BALL SAVED", 1.8, true);
      break;
    case EventKind::kLaunch:
      last_launch_ = e.value;
      break;
    case EventKind::kRearm:
      if (person_playing()) say("too soft: the ball rolled back, launch again", 2.0, false);
      break;
    case EventKind::kExtraBall:
      say("EXTRA BALL", 2.0, true);
      break;
    case EventKind::kMultiplier:
      say(cat("BONUS ", std::to_string(e.index), "x"), 1.6, true);
      break;
    case EventKind::kNudge:
      // The push's direction (Game::nudge: 0 right, 1 left, 2 up): the table jolts that way.
      shake_dir_ = e.index == 0 ? Vec2(1, 0) : (e.index == 1 ? Vec2(-1, 0) : Vec2(0, 1));
      shake_born_ = wall_;
      break;
    case EventKind::kTiltWarning:
      // The bob swings and touches: WARNING, and DANGER for the last one a tilt allows.
      bob_ = TiltBob{
          e.index >= table_.nudge.warnings ? TiltBob::Level::kDanger : TiltBob::Level::kWarning,
          wall_};
      break;
    case EventKind::kTilt:
      bob_ = TiltBob{TiltBob::Level::kTilt, wall_};  // its panel says TILT while the ball rolls
      break;
    case EventKind::kEndBonus:
      bonus_count_ =
          BonusCount{static_cast<std::int64_t>(e.value), e.points, e.index, wall_, wall_ + 1.6};
      break;
    case EventKind::kBallEnd:
      // A ball that did not drain says why it ended.
      if (e.end == BallEnd::kTimeout) {
        char b[64];
        std::snprintf(b, sizeof b, "time up: a ball lasts at most %.0f s", g.world().time_limit());
        say(b, 3.0, true);
      } else if (e.end == BallEnd::kStuck) {
        say("ball stuck: taken off", 2.5, true);
      } else if (e.end == BallEnd::kEscaped) {
        say("ball lost (escaped the table)", 2.5, true);
      }
      break;
    default:
      break;
  }
}

void Session::toggle_mute() {
  muted_ = !muted_;
  say(muted_ ? "sound off (M)" : "sound on", 1.2, false);
}

void Session::popup(std::int64_t points, const Vec2& at, int key) {
  // Hits on one thing while its popup is young add up in it ("+30", not three "+10" piled on
  // one another, as at 8x on a slingshot); it stays where it began and lasts from the latest.
  for (Popup& p : popups_) {
    if (p.key == key && wall_ - p.born < kPopupSeconds / 2) {
      p.points += points;
      p.text = cat("+", std::to_string(p.points));
      p.until = wall_ + kPopupSeconds;
      return;
    }
  }
  popups_.push_back(
      Popup{cat("+", std::to_string(points)), at, wall_, wall_ + kPopupSeconds, points, key});
  if (popups_.size() > 12) popups_.erase(popups_.begin());
}

void Session::say(const std::string& text, double seconds, bool big) {
  if (big) {
    std::erase_if(messages_, [](const Message& m) { return m.big; });
  } else {
    std::erase_if(messages_, [](const Message& m) { return !m.big; });
  }
  messages_.push_back(Message{text, wall_, wall_ + seconds, big});
}

double Session::flash(int body) const {
  if (body < 0 || static_cast<std::size_t>(body) >= flash_until_.size()) return 0;
  const double left = flash_until_[static_cast<std::size_t>(body)] - wall_;
  return left > 0 ? std::min(1.0, left / kFlashSeconds) : 0.0;
}

double Session::rollover_flash(int i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= rollover_until_.size()) return 0;
  const double left = rollover_until_[static_cast<std::size_t>(i)] - wall_;
  return left > 0 ? std::min(1.0, left / kFlashSeconds) : 0.0;
}

bool Session::attract_allowed() const {
  // A person's game not under way: before its first launch, or over. Not while watching an
  // agent, in versus or a replay, during initials, the help or a pause.
  if (!person_playing() || match_ || replay_ || entering_ || help_ || paused_ || pulling_) {
    return false;
  }
  return game_->game_over() || (launches_ == 0 && game_->ball_number() == 1 &&
                                game_->score() == 0 && game_->waiting_for_launch());
}

double Session::attract_due() const {
  if (o_.attract_after <= 0 || attract_ || !attract_allowed()) {
    return std::numeric_limits<double>::max();
  }
  return idle_since_ + o_.attract_after;
}

void Session::enter_attract() {
  std::unique_ptr<Controller> demo;
  try {
    demo = o_.make_controller(o_.attract_agent, table_);
  } catch (const std::exception& e) {
    if (o_.warn) o_.warn(std::string("attract mode: no demo: ") + e.what());
  }
  idle_since_ = wall_;  // tried: the next try after another idle spell
  if (!demo) return;
  release_person_flippers();
  controller_ = std::move(demo);
  attract_ = true;
  attract_since_ = wall_;
  start_game();  // the demo's own game; a person's finished game is already recorded
}

bool Session::attract_scores() const {
  if (!attract_) return false;
  const double cycle = kAttractDemoSeconds + kAttractScoresSeconds;
  return std::fmod(wall_ - attract_since_, cycle) >= kAttractDemoSeconds;
}

bool Session::any_key() {
  idle_since_ = wall_;
  if (!attract_) return false;
  attract_ = false;
  if (controller_) controller_->on_exit();
  controller_.reset();
  player_index_ = 0;
  messages_.clear();
  popups_.clear();
  start_game();  // a fresh game for the person; the key that left the demo does nothing more
  say("new game: " + o_.player, 1.5, false);
  return true;
}

int Session::music_theme() const {
  MusicState state = MusicState::kPlay;
  if (attract_) {
    state = MusicState::kAttract;
  } else if (replay_ || paused_ || game_->game_over() || entering_) {
    state = MusicState::kSilent;
  }
  return pinball::view::music_theme(state, music_mode(), music_multiball());
}

Vec2 Session::shake() const {
  const double age = wall_ - shake_born_;
  if (shake_born_ < 0 || age < 0 || age >= kShakeSeconds) return Vec2(0, 0);
  // A jolt that rings down: a damped swing of about 8 Hz, gone by kShakeSeconds.
  const double k = std::exp(-age / 0.06) * std::cos(2 * kPi * age / 0.12);
  return shake_dir_ * (kShakeMetres * k);
}

Session::TiltBob::Level Session::tilt_bob() const {
  if (bob_.level == TiltBob::Level::kTilt) {
    // TILT stays lit while the tilted ball rolls (and at least kTiltBobSeconds), never on the
    // GAME OVER screen (issue 29, bug 6).
    if (game_->game_over()) return TiltBob::Level::kNone;
    if (game_->tilted() || wall_ - bob_.born < kTiltBobSeconds) return bob_.level;
    return TiltBob::Level::kNone;
  }
  if (bob_.born < 0 || wall_ - bob_.born >= kTiltBobSeconds) return TiltBob::Level::kNone;
  return bob_.level;
}

double Session::tilt_bob_angle() const {
  const TiltBob::Level level = tilt_bob();
  if (level == TiltBob::Level::kNone) return 0;
  const double age = std::max(0.0, wall_ - bob_.born);
  // Knocked out to the ring by the nudge, then swinging back and forth, dying away (a
  // pendulum of about 2 Hz); after a tilt it rests against the ring.
  if (level == TiltBob::Level::kTilt) return 0.42;
  return 0.42 * std::exp(-age / 0.8) * std::cos(2 * kPi * age / 0.5);
}

bool Session::animating() const {
  if (shake_born_ >= 0 && wall_ - shake_born_ < kShakeSeconds) return true;
  if (bob_.born >= 0 && wall_ - bob_.born < kTiltBobSeconds) return true;
  if (paused_) return false;
  if (replay_ && !replay_->done()) return true;
  if (match_ && match_->phase == Match::Phase::kResult) return true;  // the next ball comes
  if (game_->ball_in_play() || pulling_) return true;
  if (!swing_[0].targets.empty() || !swing_[1].targets.empty()) return true;
  if (bonus_count_.until > wall_) return true;
  if (controller_) return true;  // an agent launches and restarts on its own
  if (!messages_.empty() || !popups_.empty()) return true;
  for (double f : flash_until_) {
    if (f > wall_) return true;
  }
  for (double f : rollover_until_) {
    if (f > wall_) return true;
  }
  return false;
}

std::string Session::status() const {
  const World& w = game_->world();
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "t=%.4f steps=%llu ball=%d x=%.9g y=%.9g flippers=%d,%d angles=%.6g,%.6g "
                "score=%lld ball_n=%d/%d over=%d paused=%d speed=%g player=%s person=%d "
                "recorded=%d presses=%d,%d table=%s muted=%d pull=%.3f launch=%.3f tilted=%d "
                "warnings=%d help=%d high_game=%lld best_ball=%lld initials=%d:%s save_error=%d",
                wall_, static_cast<unsigned long long>(w.steps()), w.has_ball() ? 1 : 0,
                w.ball_position().x(), w.ball_position().y(), w.flipper_up(0) ? 1 : 0,
                w.flipper_up(1) ? 1 : 0, w.flipper_angle(0), w.flipper_angle(1),
                static_cast<long long>(game_->score()), game_->ball_number(),
                game_->balls_per_game(), game_->game_over() ? 1 : 0, paused_ ? 1 : 0, speed_,
                player_name().c_str(), person_playing() ? 1 : 0, balls_recorded_, presses_[0],
                presses_[1], table_.name.c_str(), muted_ ? 1 : 0, plunger_pull(), last_launch_,
                game_->tilted() ? 1 : 0, game_->tilt_warnings(), help_ ? 1 : 0,
                static_cast<long long>(bests_.game ? bests_.game->score : -1),
                static_cast<long long>(bests_.ball ? bests_.ball->score : -1), entering_ ? 1 : 0,
                initials_.empty() ? "-" : initials_.c_str(), save_error_.empty() ? 0 : 1);
  std::string out = buf;
  out += attract_ ? (attract_scores() ? " attract=2" : " attract=1") : " attract=0";
  if (match_) {
    static const char* const kPhase[] = {"person", "agent", "result", "final"};
    std::snprintf(buf, sizeof buf, " versus=%s vs_phase=%s vs_ball=%d/%d vs_you=%lld vs_agent=%lld",
                  match_->agent.c_str(), kPhase[static_cast<int>(match_->phase)], match_->ball + 1,
                  match_->balls, static_cast<long long>(match_->person_total()),
                  static_cast<long long>(match_->agent_total()));
    out += buf;
  }
  // The table's top ten as the game-over and attract screens show them: name:score, best
  // first (spaces in a name as '_').
  out += " top=";
  for (std::size_t i = 0; i < top_.size(); ++i) {
    std::string name = top_[i].shown_name();
    std::replace(name.begin(), name.end(), ' ', '_');
    out += (i ? "," : "") + name + ":" + std::to_string(top_[i].score);
  }
  if (top_.empty()) out += "-";
  if (replay_) {
    std::snprintf(buf, sizeof buf, " replay=1 replay_done=%d replay_tick=%llu",
                  replay_->done() ? 1 : 0, static_cast<unsigned long long>(replay_->tick()));
    out += buf;
  }
  return out;
}

}  // namespace pinball::view
