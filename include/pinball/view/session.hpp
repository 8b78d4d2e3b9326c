// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// One front-end session: the game being played, who plays it (a person at the keyboard or a
// Controller), the simulation clock and speed, the tables T cycles through, the visual effects
// and the scores file. No X11 and no cairo: the window (x11_window) feeds it wall time and
// keys, the renderer draws it, and the offscreen screenshot mode runs it on a virtual clock.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pinball/core/stats.hpp"
#include "pinball/game/controller.hpp"
#include "pinball/game/game.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/view/music.hpp"
#include "pinball/view/sound_cues.hpp"

namespace pinball::view {

// Builds the controller (agent) called `name` for `table`; throws on failure (for example an
// unknown name or, later, an agent file that does not fit the table). The app supplies it, so
// the view never depends on the agents.
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(const std::string& name, const TableSpec& table)>;

// The speeds + and - step through (simulated seconds per wall second).
inline constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4, 8, 16, 32, 64};
inline constexpr double kMinSpeed = 0.25, kMaxSpeed = 64;
// At most this much wall time (s) is caught up in one advance(); the rest is dropped, so a
// stall (a suspended process, a slow frame) slows the game down instead of spiralling.
inline constexpr double kMaxCatchUp = 0.1;
// Agents launch this long (simulated s) after a ball becomes ready, and start a new game this
// long after a game ends.
inline constexpr double kAgentLaunchDelay = 0.6;
inline constexpr double kAgentRestartDelay = 2.5;
// Holding Space this long (wall s) pulls the plunger all the way.
inline constexpr double kPlungerPullSeconds = 1.0;
// The initials panel opens the moment a game's last ball drains, while the player may still be
// hitting the flipper keys (Z is a letter): letters typed within this long (wall s) of its
// opening are not taken.
inline constexpr double kInitialsGraceSeconds = 1.0;
// A person's ball may stay in play this long (simulated s): cradling is not a timeout. Agents
// keep the table's max_ball_time.
inline constexpr double kPersonBallTime = 1800.0;
// A nudge shakes the table (issue 29): the playfield is drawn displaced in the nudge's
// direction by up to kShakeMetres (model metres), a jolt that rings down over kShakeSeconds
// (wall time) and then is gone.
inline constexpr double kShakeMetres = 0.006;
inline constexpr double kShakeSeconds = 0.2;
// The tilt bob's warning (a tilt warning, or the tilt itself) shows this long (wall s).
inline constexpr double kTiltBobSeconds = 1.2;
// Sound cues kept for the front end between two take_cues() (older ones are dropped).
inline constexpr std::size_t kMaxPendingCues = 512;
// Versus: how long (wall s) a ball's two scores stay up before the next ball (Space: at once).
inline constexpr double kVersusResultSeconds = 4.0;
// Versus: Space skips the agent's ball, or the result, only once it has been up this long
// (wall s): a Space hit as the person's ball drains (to launch the next, as in play) must not
// skip the agent's ball the person wanted to watch.
inline constexpr double kVersusHurrySeconds = 1.0;
// Versus match k of a session with seed S is seeded derive_seed(S, kVersusStream + k); its
// ball i, for the person and the agent alike, derive_seed(that, i).
inline constexpr std::uint64_t kVersusStream = 1ull << 40;

// The attract mode (issue 29): after this long (wall s) with no key, at the start or after
// GAME OVER, the CLI's default; in it the demo's game is shown kAttractDemoSeconds, then the
// high scores kAttractScoresSeconds, in turn.
inline constexpr double kAttractSeconds = 20.0;
inline constexpr double kAttractDemoSeconds = 8.0;
inline constexpr double kAttractScoresSeconds = 5.0;

struct SessionOptions {
  std::vector<std::string> tables;  // table files; T cycles through them (at least one)
  int table_index = 0;              // the one to start on
  int balls = 3;                    // balls per game
  std::string player = "player";    // the person's name in the scores file
  std::string scores_path;          // where a person's balls are appended; empty: nowhere
  std::uint64_t seed = 1;           // game g is played with derive_seed(seed, g)
  double speed = 1;                 // in [kMinSpeed, kMaxSpeed]
  std::vector<std::string> agents;  // A cycles: the person, then these (by factory name)
  std::string first_agent;          // start with this agent; empty: a person plays
  ControllerFactory make_controller;
  std::function<void(const std::string&)> warn;  // non-fatal problems (stderr); may be empty
  bool overlay = false;                          // start with the H overlay shown
  bool muted = false;                            // start with the sound off (--mute)
  std::string replays_dir;         // where a person's balls are saved as replays; empty: nowhere
  std::string versus;              // non-empty: start in a versus match against this agent
  std::string opponent = "cheat";  // V in play: against the agent last chosen with A, else this
  std::optional<Replay> replay;    // show this replay (pinball replay); tables[0] is its table
  // The attract mode: after this many wall seconds with no key while no person's game is under
  // way (before the first launch, or after GAME OVER); 0: never (--no-attract; the default
  // here, so tests and the Python module see none). The demo is played by this agent.
  double attract_after = 0;
  std::string attract_agent = "cheat";
};

// A versus match (docs/frontend.md, "Versus"): the person and the agent play the same balls
// in turns, the person first; ball i of both starts from the world seed derive_seed(seed, i).
struct Match {
  enum class Phase : std::uint8_t {
    kPerson,  // the person's ball (waiting for Space, or in play)
    kAgent,   // the agent's ball on the same seed
    kResult,  // both scores of the ball shown
    kFinal,   // the match is over: means, paired difference, winner
  };
  std::string agent;  // the opponent's name
  std::uint64_t seed = 0;
  int balls = 3;
  std::string id;  // the game id of both sides' lines in the scores file
  int ball = 0;    // 0-based index of the ball being played (or last played)
  Phase phase = Phase::kPerson;
  std::vector<std::int64_t> person, agent_scores;  // per ball, in order
  double result_since = 0;                         // wall time the last result went up
  double agent_since = 0;                          // wall time the agent's ball began
  double final_since = 0;                          // wall time the final result went up
  std::int64_t person_total() const;
  std::int64_t agent_total() const;
  // person - agent on the balls both played.
  PairedDifference paired() const;
};

// A short text shown for a while (wall time).
struct Message {
  std::string text;
  double born = 0, until = 0;  // session wall time, s
  bool big = false;            // centre of the table, large (bonus, game over)
};

// "+6" rising from a struck obstacle.
struct Popup {
  std::string text;
  Vec2 at{0, 0};  // model position, m
  double born = 0, until = 0;
  std::int64_t points = 0;  // what `text` says (hits on one thing add up)
  int key = -1;             // what was hit: its body, or a rollover or drop target
};

class Session {
 public:
  // Loads the starting table (throws TableError / UserError) and builds the first player.
  explicit Session(SessionOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Advances the wall clock by `wall_dt` seconds (>= 0). Unless paused, the accumulator gains
  // wall_dt * speed simulated seconds (capped by kMaxCatchUp * speed) and every whole time
  // step in it is run: controller, game step, events. Returns the physics steps run.
  std::int64_t advance(double wall_dt);

  // Input, as keys map to it. Flipper keys are ignored while an agent plays.
  void flipper_key(int side, bool down);
  // Space / Enter pressed: a new game after game over; on a table with a plunger
  // ([launcher].min_speed below speed) it starts pulling the plunger, else it launches at once.
  void launch_key();
  // Space / Enter released: fires the plunger with the strength the pull reached.
  void launch_release();
  // How far the plunger is pulled, 0..1 (0 when it is not): it reaches 1 after
  // kPlungerPullSeconds of holding (wall time) and stays there.
  double plunger_pull() const;
  // A nudge key (X: 0, period: 1, Up: 2), for a person's ball in play (Game::nudge).
  void nudge_key(int direction);
  // P: pauses or resumes; resuming also closes the help panel (no ball runs behind it).
  void toggle_pause();
  // N and T: a new game, the next table. During a person's game under way the first press only
  // warns, as A does.
  void new_game();
  void next_table();
  // A: the next player (you, then each agent). During your game under way the first press
  // only warns; a second within kConfirmSeconds hands it on. Back to you: a new game.
  void next_player();
  void faster();
  void slower();
  void toggle_overlay() { overlay_ = !overlay_; }
  // F1: the help panel; opening it pauses the game (closing it resumes what it paused).
  void toggle_help();
  // V: starts a versus match against the opponent (SessionOptions::opponent, or the agent last
  // chosen with A), or leaves the match being played.
  void toggle_versus();
  // Starts a versus match against `agent` (the factory builds it); false, and says why in the
  // window, if it cannot be built.
  bool start_versus(const std::string& agent);
  const Match* match() const { return match_.get(); }
  // Replay mode (SessionOptions::replay): the replay being shown, and whether it has ended.
  const Replay* replay() const { return replay_ ? &replay_->replay() : nullptr; }
  bool replay_done() const { return replay_ && replay_->done(); }
  // A new high game total was made: the window takes up to 3 initials (letters, Backspace,
  // Enter; Esc saves without them). The game's last line is written when they are entered.
  // After a drain, letters are taken only kInitialsGraceSeconds after the panel opened.
  bool entering_initials() const { return entering_; }
  const std::string& initials() const { return initials_; }
  void initials_key(char letter);
  // As on a real machine: the flipper keys step the letter offered (initials_letter) back and
  // on through A-Z, the launch key takes it; the third letter taken enters the initials.
  void initials_cycle(int step);
  void initials_take();
  char initials_letter() const { return initials_letter_; }
  // The place among the table's top ten the game asking for initials takes (1: a new high
  // game).
  int initials_rank() const { return initials_rank_; }
  void initials_backspace();
  void initials_done(bool keep);
  // The attract mode: the lamps chase, the demo agent plays (nothing it does is recorded),
  // and the table's high scores show in turn (attract_scores()).
  bool attract() const { return attract_; }
  bool attract_scores() const;
  // A key was pressed (KeyInput, before anything else): in the attract mode it leaves it for a
  // new game of the person's, and the key does nothing more (true); else it restarts the idle
  // clock (false).
  bool any_key();
  // The wall time at which the attract mode begins if no key comes (a huge number if it
  // cannot now): the window wakes then.
  double attract_due() const;
  // M: the sound off or on (the window's mixer follows muted()); says so briefly.
  void toggle_mute();
  void focus_lost();  // releases held flippers; pauses while a person plays
  void request_quit() { quit_ = true; }
  // Esc: closes the help panel if it is open (as F1 does), else quits.
  void quit_key();
  // Calls the controller's on_exit() (once); the window calls it when it closes.
  void finish();
  // Makes the session's game a copy of `game`, a game on the same table that something
  // else steps (the Python module's render() draws an environment's game this way). Throws
  // UserError if `game` is on another table.
  void show_game(const Game& game);

  const Game& game() const { return *game_; }
  const TableSpec& table() const { return table_; }
  int table_generation() const { return table_generation_; }  // changes when the table does
  const Controller* controller() const { return controller_.get(); }
  // A person at the keyboard plays the ball (not an agent, not a replay).
  bool person_playing() const { return controller_ == nullptr && !replay_; }
  // "alice" for a person, "flail" for an agent.
  std::string player_name() const;
  double speed() const { return speed_; }
  bool paused() const { return paused_; }
  bool overlay() const { return overlay_; }
  bool help() const { return help_; }
  bool quit_requested() const { return quit_; }
  double wall_time() const { return wall_; }
  // People's best game total (of this many balls per game) and best single ball on this table
  // (scores file plus this session's balls; scores.hpp, best_scores).
  const BestScores& bests() const { return bests_; }
  // The table's top ten people's games (of bests_balls() balls, best first, with initials
  // where entered; top_games): what the game-over and attract screens show. The game in
  // progress is not in it until it is over.
  const std::vector<HighScore>& top_scores() const { return top_; }
  // The game length bests().game is of: the match's balls in versus, else the session's.
  int bests_balls() const { return match_ ? match_->balls : o_.balls; }
  // Whether a person's balls go to a scores file (not in a Python frame or a replay).
  bool keeps_scores() const { return !o_.scores_path.empty(); }
  int balls_recorded() const { return balls_recorded_; }
  // Why the last scores line or replay could not be written (shown in the window); empty: ok.
  const std::string& save_error() const { return save_error_; }
  // Fraction 0..1 of a struck body's flash still showing (1 right after the hit).
  double flash(int body) const;
  // The same for rollover sensor i (TableSpec::rollovers), after the ball rolled over it.
  double rollover_flash(int i) const;
  // Spinner rollover i's blade angle (radians; 0 at rest): after a kSpinner event it turns
  // the event's turns, fast and then slowing, for a moment (hud_progress.cpp).
  double spinner_angle(int i) const;
  bool spinning() const;  // some spinner blade is turning
  // The angle to draw flipper `side` at (radians): where the physics flipper is
  // (World::flipper_angle), from the frame after a press on, with no frames of lag; positions
  // the button gave it within one frame (an agent's one-tick strike) are shown a frame each.
  double flipper_visual_angle(int side) const {
    return swing_[side].targets.empty() ? swing_[side].angle : swing_[side].targets.front();
  }
  // The end-of-ball bonus being counted on screen (shown while `until` is ahead).
  struct BonusCount {
    std::int64_t base = 0, total = 0;
    int multiplier = 1;
    double born = 0, until = 0;  // wall time
  };
  const BonusCount& bonus_count() const { return bonus_count_; }
  // Where the playfield is drawn now, displaced by the latest nudge's shake (model metres;
  // zero when none is under way): a function of the nudge events and the session's clock.
  Vec2 shake() const;
  // The tilt bob: after a tilt warning (kWarning, or kDanger for the last one before a tilt)
  // it swings and the warning is shown for kTiltBobSeconds; after a tilt it has struck the
  // ring (kTilt). `born` is the session wall time of the event.
  struct TiltBob {
    enum class Level : std::uint8_t { kNone, kWarning, kDanger, kTilt } level = Level::kNone;
    double born = -1;
  };
  // The bob's warning showing now (kNone when it is over; a tilt stays until the ball ends).
  TiltBob::Level tilt_bob() const;
  // The bob's swing now, radians from hanging straight down (0 when it shows no warning).
  double tilt_bob_angle() const;
  const std::vector<Message>& messages() const { return messages_; }
  const std::vector<Popup>& popups() const { return popups_; }
  // True while something moves on screen (ball in play, effects fading, an agent about to
  // launch): the loop renders at the frame rate; otherwise it only redraws on events.
  bool animating() const;
  // One line for tests and tools: time, steps, ball, flippers, score, player, ...
  std::string status() const;
  bool muted() const { return muted_; }  // the sound is off (M, --mute)
  // The music's theme now (music.hpp, music_theme): the attract mode's, the play theme in a
  // game (a person's or an agent's), a mode's or multiball's from music_mode() and
  // music_multiball(); none on GAME OVER, paused, or in a replay.
  int music_theme() const;
  // The music selector's inputs from the game: the mode running (-1: none) and whether a
  // multiball is on (Game::mode, Game::multiball).
  int music_mode() const { return game_->mode(); }
  bool music_multiball() const { return game_->multiball(); }
  // The sound cues of the events since the last call (sound_cues.hpp), oldest first; at
  // most kMaxPendingCues are kept for a front end that does not take them.
  std::vector<SoundCue> take_cues();

 private:
  void load_table(int index);
  void start_game();
  void new_game_id();
  // Whether the key's action may go ahead: at once when no person's game is under way, else on
  // a second press within kConfirmSeconds (the first says `message`; issue 29, bug 4).
  bool confirmed(char key, const char* message);
  std::uint64_t ball_seed() const;  // the world seed of the person's next launch
  void record_ball(const Event& e);
  void record_agent_ball(std::int64_t score);
  void write_line(const ScoreRecord& r);
  void flush_pending();
  void refresh_bests();
  // Versus.
  void begin_versus(std::unique_ptr<Controller> agent);
  void leave_versus();
  void begin_person_turn();
  void begin_agent_turn();
  void after_versus_ball();
  void next_versus_ball();
  void skip_agent_ball();
  void match_over();
  // Replay mode.
  void restart_replay();
  bool set_player(int index);  // 0 = person, i = agents[i - 1]; false if it cannot be built
  void tick();
  void take_events();
  void say(const std::string& text, double seconds, bool big);
  void popup(std::int64_t points, const Vec2& at, int key);
  void release_person_flippers();
  void fire_plunger(double strength);
  void update_swings();
  void describe_event(const Event& e);

  SessionOptions o_;
  TableSpec table_;
  int table_index_ = 0;
  int table_generation_ = 0;
  std::unique_ptr<Game> game_;
  std::unique_ptr<Controller> controller_;
  int player_index_ = 0;
  std::uint64_t games_started_ = 0;
  double speed_ = 1;
  double accumulator_ = 0;  // simulated seconds not yet stepped
  double wall_ = 0;
  double agent_wait_ = 0;  // simulated seconds an agent has waited to launch / restart
  bool paused_ = false, overlay_ = false, help_ = false, quit_ = false, finished_ = false;
  bool held_[2] = {false, false};
  int presses_[2] = {0, 0};      // flipper presses a person made (status line, tests)
  bool ball_by_person_ = false;  // the ball in play was played by a person throughout
  BestScores bests_;
  std::vector<ScoreRecord> scores_;
  int balls_recorded_ = 0;
  std::string save_error_;
  std::unique_ptr<BallRecorder> recorder_;  // the person's balls, for replays
  std::string game_id_;                     // the scores file's game id of this game
  std::uint64_t game_seed_ = 0;             // this game's seed: ball k gets derive_seed(it, k)
  int launches_ = 0;                        // balls launched in this game
  bool game_all_1x_ = true;                 // every ball of this game was played at 1x
  std::optional<ScoreRecord> pending_;      // the last line of a new high game, for initials
  bool entering_ = false;
  double initials_from_ = 0;  // wall time from which initials_key takes letters
  std::string initials_;
  char initials_letter_ = 'A';
  int initials_rank_ = 0;
  std::vector<HighScore> top_;
  bool paused_by_help_ = false;
  // A during a person's game: a second press before this wall time hands it to an agent.
  static constexpr double kConfirmSeconds = 2.5;
  // A, N and T during a person's game under way: the key pressed once, and until when a
  // second press goes ahead (confirmed()).
  char confirm_key_ = 0;
  double confirm_until_ = -1;
  std::unique_ptr<Match> match_;
  std::unique_ptr<Controller> opponent_;  // the versus agent while the person plays
  std::uint64_t matches_ = 0;
  enum class Next : std::uint8_t { kNone, kAgentTurn, kResult } versus_next_ = Next::kNone;
  std::string last_agent_;  // the agent last chosen with A
  std::unique_ptr<ReplayPlayer> replay_;
  std::vector<double> flash_until_;     // per body, wall time
  std::vector<double> rollover_until_;  // per rollover sensor, wall time
  // Spinner blades turning (hud_progress.cpp): from angle `rest` on by `sweep` in [born, until).
  struct Spin {
    double born = 0, until = 0, rest = 0, sweep = 0;
  };
  std::vector<Spin> spins_;                // per rollover (sized on the first spin)
  void describe_progress(const Event& e);  // the callouts and spins of progress events
  std::vector<Message> messages_;
  std::vector<Popup> popups_;
  bool pulling_ = false;
  double pull_start_ = 0;
  double last_launch_ = 0;  // the latest launch's strength (status line, tests)
  struct Swing {
    double angle = 0;
    std::vector<double> targets;  // angles still to swing to, in order
  };
  Swing swing_[2];
  BonusCount bonus_count_;
  Vec2 shake_dir_{0, 0};    // the latest nudge's direction (unit), model axes
  double shake_born_ = -1;  // its wall time
  TiltBob bob_;
  bool muted_ = false;
  bool attract_ = false;
  double idle_since_ = 0;     // wall time of the last key (or of leaving the attract mode)
  double attract_since_ = 0;  // wall time the attract mode began
  bool attract_allowed() const;
  void enter_attract();
  CueState cue_state_;
  std::vector<SoundCue> cues_;
};

}  // namespace pinball::view
