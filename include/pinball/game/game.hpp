// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Game rules on top of the simulation: balls per game, score, per-ball score, bonus groups,
// and events the front end and agents observe. A person and an agent drive it through the
// same calls: launch() and press().
#include <cstdint>
#include <string>
#include <vector>

#include "pinball/physics/world.hpp"

namespace pinball {

// What happened in the game, in order, for the front end (drawing, sound), agents and tests.
// Events only report: nothing that consumes them can change the simulation.
enum class EventKind : std::uint8_t {
  kLaunch,  // a ball was put into play; `value` = launch strength 0..1 (1: the fixed launcher)
  kHit,     // a scoring contact: `body`, `points`, `speed`, `at`
  kBonus,   // a bonus group was completed: `group`, `points`
  kFlipperStrike,  // a flipper struck the ball: `body` (the flipper), `index` = side, `speed`, `at`
  kBallEnd,        // the ball ended: `end`, `points` = the ball's score
  kGameOver,       // the last ball ended: `points` = the game's score
  kFlipper,        // a flipper button moved: `index` = side, `on` = pressed
  kContact,     // a bouncing contact that scores nothing (wall, post, guard): `body`, `speed`, `at`
  kDropTarget,  // a drop target went down: `body`, `index` = target, `speed`, `at`
  kBankReset,   // a bank of drop targets stood up again: `index` = bank
  kRollover,    // the ball rolled over a sensor: `index` = sensor, `points`, `at`
  kLamp,        // a lamp changed: `index` = lamp, `on`
  kSkillShot,   // the launch reached the lit skill-shot sensor: `points`
  kBallSaved,   // the ball saver returned a drained ball to the launcher
  kExtraBall,   // an extra ball was earned
  kEndBonus,    // the end-of-ball bonus: `points` = total, `index` = multiplier, `value` = base
  kMultiplier,  // the bonus multiplier went up: `index` = the new multiplier
  kNudge,       // the player nudged the table: `index` = direction (0 left, 1 right, 2 up)
  kTiltWarning,  // a nudge too many: `index` = warnings so far this ball
  kTilt,         // tilt: the flippers are dead for the rest of the ball
  kRearm,        // a plunge too weak to leave the shooter lane rolled back: launch again
  // Progress through a game ([rules] and [[mode]]; docs/tables.md).
  kModeStarted,    // a mode started: `index` = mode
  kModeCompleted,  // its goal was reached: `index` = mode, `points` = its award
  kModeEnded,      // it ran out of time, or the ball ended, unfinished: `index` = mode
  kLockLit,        // the lock is lit
  kLock,           // a ball was locked: `index` = balls locked
  kMultiball,      // multiball started: `index` = balls it plays with
  kMultiballEnd,   // one ball is left: multiball is over
  kJackpot,        // a jackpot: `points`
  kExtraBallLit,   // the extra ball is lit at the mode start
  kReplay,         // the score reached the replay score: a free game
  kMatch,          // the match draw at game over: `index` = the number drawn, `on` = a match
  kKickbackLit,    // the kickback is lit
  kKickback,       // the kickback kicked the ball back into play: `index` = rollover
  kSpinner,        // a spinner turned: `index` = rollover, `value` = turns, `points`
  kBallAdded,      // another ball was put into play (multiball, or a saved multiball ball)
  kRampMade,       // a ramp was made: `index` = ramp (TableSpec::ramps), `points`, `at` (its exit)
  kOrbitMade,      // an orbit was made: `index` = orbit, `points`, `at` (the second rollover)
};
inline constexpr int kEventKinds = static_cast<int>(EventKind::kOrbitMade) + 1;
const char* to_string(EventKind k);

struct Event {
  EventKind kind = EventKind::kLaunch;
  int body = -1;                   // the body struck (kHit, kFlipperStrike, kContact, kDropTarget)
  int points = 0;                  // points awarded (kHit, kBonus, ...); kBallEnd: the ball's score
  int group = -1;                  // kHit (if in a group), kBonus: the bonus group
  BallEnd end = BallEnd::kInPlay;  // kBallEnd: why the ball ended
  double time = 0;                 // ball clock (s) when it happened
  int index = -1;                  // see EventKind: a side, sensor, lamp, bank or count
  bool on = false;                 // kFlipper: pressed; kLamp: lit
  double speed = 0;                // m/s: the impact's normal speed, where there is one
  double value = 0;                // kLaunch: strength 0..1; kEndBonus: the base bonus
  Vec2 at{0, 0};                   // where it happened (m), where there is a place
};

// One input to the game, for replays: what a person (or an agent) did, and at which tick.
struct Input {
  enum class Kind : std::uint8_t { kFlipper, kLaunch, kNudge };
  std::uint64_t tick = 0;  // Game::ticks() when it was applied (before that tick's step)
  Kind kind = Kind::kFlipper;
  int arg = 0;          // kFlipper: side; kNudge: direction (0 left key, 1 right key, 2 up key)
  bool on = false;      // kFlipper: pressed
  double strength = 1;  // kLaunch: plunger strength 0..1
};

class Game {
 public:
  Game(const TableSpec& spec, std::uint64_t seed, int balls_per_game = 3);

  // Starts a new game: score 0, ball 1 waiting at the launcher. Reseeds the simulation.
  void new_game(std::uint64_t seed);
  // Puts the waiting ball into play (no-op if none is waiting). `strength` is a person's
  // plunge, 0..1; agents use the fixed launcher, 1 (docs/tables.md, [launcher].min_speed).
  void launch(double strength = 1.0);
  // Flipper button: up = pressed. The same path for keyboard and agents. After a tilt a press
  // does nothing until the next ball.
  void press(int side, bool up);
  // A person's nudge of the table ([nudge] in the table): direction 0 (the left key) pushes
  // the ball to the right, 1 (the right key) to the left, 2 (the up key) up the table. Nudges
  // in quick succession give tilt warnings, and too many tilt the ball.
  void nudge(int direction);
  // An input as logged (input_log): the launch, press or nudge it records (replays).
  void apply(const Input& in);
  // One fixed physics step; scores contacts and rollovers, ends the ball on drain/timeout/stuck
  // (or gives it back, while the ball saver is on).
  void step();

  bool waiting_for_launch() const { return !r_.over && !world_.has_ball(); }
  bool ball_in_play() const { return world_.ball_in_play(); }
  bool game_over() const { return r_.over; }
  std::int64_t score() const { return r_.score; }
  std::int64_t ball_score() const { return r_.ball_score; }
  BallEnd last_ball_end() const { return r_.last_end; }  // why the latest ball ended
  int ball_number() const { return r_.ball; }            // 1-based, current or last ball
  int balls_per_game() const { return balls_per_game_; }
  const std::vector<std::int64_t>& ball_scores() const { return r_.ball_scores; }
  // Physics steps of this game so far (the clock of replays).
  std::uint64_t ticks() const { return r_.ticks; }

  // Members of bonus group g struck (obstacles), down (drop targets) or lit (rollovers) since
  // the group last paid (bit i = i-th member: obstacles, drop targets, rollovers, file order).
  std::uint32_t group_progress(int g) const { return r_.progress[static_cast<std::size_t>(g)]; }
  // All groups' progress packed (group 0 in the low bits), for agents' composite state.
  std::uint32_t composite_state() const;
  // The bit of composite_state() that body `body` sets when struck, or -1 if none.
  int composite_bit(int body) const;
  // The bonus rule, the one place it is written: whether a scoring strike of member `bit` of
  // group `group`, whose progress is `progress` (group_progress's bits), counts towards the
  // group's bonus. In a group without an order: if the member is not marked yet. In a
  // sequential group ([[bonus]].order): only if it is the next member in that order; a strike
  // out of order scores its own points and leaves the progress as it is.
  bool advances_group(int group, int bit, std::uint32_t progress) const;
  // The same for a strike of body `body` when the composite state is `composite` (as
  // composite_state() packs it): false for a body in no bonus group.
  bool advances_bonus(int body, std::uint32_t composite) const;
  int group_count() const { return static_cast<int>(members_.size()); }
  int group_size(int g) const {
    return static_cast<int>(members_[static_cast<std::size_t>(g)].size());
  }
  // Rollover i is lit (marked in its group, or ... ); false for rollovers in no group.
  bool rollover_lit(int i) const;

  // The rules' state (docs/tables.md): the end-of-ball bonus so far and its multiplier, the
  // ball saver, the skill shot, extra balls, tilt.
  std::int64_t end_bonus() const { return r_.bonus; }
  int multiplier() const { return r_.multiplier; }
  bool ball_save_on() const;
  // The lit skill-shot lane (a rollover index), while the ball waits to be plunged (the player
  // aims it) and after the plunge until it is made or missed; else -1.
  int skill_lane() const;
  int extra_balls_pending() const { return r_.extra_pending; }
  int tilt_warnings() const { return r_.warnings; }
  bool tilted() const { return r_.tilted; }
  // Progress through the game ([rules] and [[mode]]; docs/tables.md).
  int mode() const { return r_.mode; }  // the mode running, or -1
  int mode_hits() const { return r_.mode_hits; }
  double mode_time_left() const;  // s; 0 when no mode runs
  int modes_completed() const { return r_.modes_completed; }
  bool extra_ball_lit() const { return r_.extra_lit; }
  bool lock_lit() const { return r_.lock_lit; }
  int balls_locked() const { return r_.locked; }
  bool multiball() const { return r_.multiball; }
  int jackpots() const { return r_.jackpots; }
  std::int64_t jackpot_value() const;  // what the next jackpot pays
  bool kickback_lit() const { return r_.kickback_lit; }
  int replays() const { return r_.replays; }
  int match_number() const { return r_.match; }  // -1 until a match draw
  // What a ball takes over from the balls before it (the lit skill lane, the modes played and
  // completed, the lock, the kickback, the extra balls earned, the jackpots), as numbers: a
  // replay of a ball in mid-game records it at the launch and sets it before replaying.
  std::vector<std::int64_t> carry() const;
  // Sets what carry() returned (an empty or shorter list sets nothing, or the first values).
  void set_carry(const std::vector<std::int64_t>& c);
  // Ramps and orbits (TableSpec::ramps, orbits; docs/tables.md): whether shot `e` (a kRamp or
  // kOrbit) is lit: a goal of the running mode, a jackpot shot in multiball, or what it lights
  // is still to light (the lock, the kickback, the extra ball, a member of its group).
  bool shot_lit(const ShotRef& e) const;
  // Times ramp i and orbit i were made this game.
  int ramp_made(int i) const { return r_.ramps_made[static_cast<std::size_t>(i)]; }
  int orbit_made(int i) const { return r_.orbits_made[static_cast<std::size_t>(i)]; }
  // Lamp i (TableSpec::lamps) is lit.
  bool lamp_lit(int i) const { return r_.lamps[static_cast<std::size_t>(i)] != 0; }

  // A snapshot of the whole game: the World's (World::State) and the rules' state (score,
  // balls, bonus groups, lamps, ball saver, skill shot, tilt, extra balls, the tick clock).
  // Restoring it into a Game of the same table (jitter may differ) continues exactly as this
  // one would. Events are a report, not state: restore() clears them. The input log is not
  // part of it either.
  // The rules' state, one value: what the game adds to the World's.
  struct Rules {
    int ball = 1;
    bool over = false;
    BallEnd last_end = BallEnd::kInPlay;
    std::int64_t score = 0, ball_score = 0;
    std::vector<std::int64_t> ball_scores;
    std::vector<std::uint32_t> progress;
    std::vector<std::uint8_t> bank_pending;  // per group: drop targets waiting to stand up
    bool any_bank_pending = false;
    std::vector<std::uint8_t> lamps;
    std::uint64_t ticks = 0;
    // Per ball.
    std::int64_t bonus = 0;
    int multiplier = 1;
    bool saved = false;  // the ball saver was used on this ball
    int skill_lane = -1;
    bool skill_open = false;
    int warnings = 0;
    bool tilted = false;
    double last_nudge = -1e9;
    // The ball clock of this ball's plunges that rolled back: they count against its time
    // limit, so a plunger that can never get the ball out ends it (a timeout), never
    // relaunches forever.
    double rolled_time = 0;
    // Per game.
    int extra_earned = 0, extra_pending = 0;
    // Progress through the game ([rules] and [[mode]]), kept across balls unless said.
    int mode = -1;                 // the mode running (this ball only), or -1
    int mode_hits = 0;             // its counted hits so far
    std::uint64_t mode_until = 0;  // the tick it runs out at
    int next_mode = 0;             // the mode the next start at mode_start begins
    int modes_completed = 0;
    std::uint32_t modes_done = 0;  // bit m: mode m was completed this game
    bool extra_lit = false;        // an extra ball waits at mode_start
    bool lock_lit = false;
    int locked = 0;                          // balls locked towards multiball
    bool multiball = false;                  // this ball only
    std::uint64_t multiball_save_until = 0;  // tick
    int feed = 0;                            // balls still to serve into play (multiball)
    int jackpots = 0;
    bool kickback_lit = false;
    int replays = 0;                      // free games won by score
    int match = -1;                       // the number the match drew at game over, or -1
    std::vector<std::uint64_t> eject_at;  // per saucer: the tick it kicks its ball out (0: none)
    // Ramps and orbits (game_shots.cpp), per ball: the tick + 1 its first sensor was passed
    // (0: none); for an orbit also which end that was (0 entry, 1 exit). Per game: times made.
    std::vector<std::uint64_t> ramp_from, orbit_from;
    std::vector<std::uint8_t> orbit_end;
    std::vector<int> ramps_made, orbits_made;
    bool operator==(const Rules&) const = default;
  };
  struct State : Rules {
    World::State world;
    bool operator==(const State&) const = default;
  };
  State snapshot() const {
    State s;
    save(s);
    return s;
  }
  // snapshot() into an existing State, reusing its buffers: two assignments.
  void save(State& out) const {
    static_cast<Rules&>(out) = r_;
    world_.save(out.world);
  }
  // Throws UserError for a snapshot of a table with other groups or lamps.
  void restore(const State& s);

  const std::vector<Event>& events() const { return events_; }
  void clear_events() { events_.clear(); }
  // Appends every input (press, launch, nudge) to `log` with its tick; nullptr: off.
  void set_input_log(std::vector<Input>* log) { input_log_ = log; }

  const World& world() const { return world_; }
  World& world() { return world_; }
  const TableSpec& table() const { return world_.table(); }

 private:
  // A member of a bonus group: an obstacle or drop target (by body) or a rollover.
  struct Member {
    int body = -1;      // obstacles and drop targets
    int rollover = -1;  // rollovers
    int drop = -1;      // drop targets: index into the spec's drop_targets
  };
  void find_members(const TableSpec& t);
  void finish_ball(BallEnd why);
  void finish_ball_scoring(BallEnd why);
  void relaunch();
  int spinner_turns(const RolloverSpec& r) const;
  void kick_back(const RolloverSpec& r);
  bool rolled_back() const;  // the ball lies still at the launcher again
  void score_contacts();
  void score_rollovers();
  void award(int points, int bonus);
  void mark(int group, int bit, const Vec2& at);
  void pay(int group, const Vec2& at);
  void stand_up_banks();
  void update_lamps();
  // What the lamps were last worked out from (update_lamps): while it stays the same, so do the
  // lamps, and update_lamps returns at once (most ticks: it ran 430,000 times in 20 arcade balls,
  // a fifth of an eval's instructions). Not state: restore() forgets it.
  struct LampInputs {
    bool valid = false, save = false, extra = false, tilt = false;
    int multiplier = 0, skill = 0;
    std::uint32_t progress_lamps = 0;  // progress_lamp_bits()
    std::vector<std::uint32_t> progress;
  };
  LampInputs lamp_inputs_;
  void start_ball();
  // The progress rules (game_progress.cpp).
  void arm_skill_shot();  // the next ball's lit skill lane, while it waits
  void aim_skill_shot(int side);
  void shot(const ShotRef& e, const Vec2& at);  // a scoring hit or pass of element e
  void mode_shot(const ShotRef& e, const Vec2& at);
  void start_mode(const Vec2& at);
  void lock_shot(const Vec2& at);
  void lit_by_group(int group);  // after group `group` paid its bonus
  void step_progress();
  void score_saucers();
  void lose_extra_balls();
  void end_ball_progress();
  void check_replay();
  // Ramps and orbits (game_shots.cpp): rollover i was passed. ramp_sensor: true if it is a
  // ramp's hidden sensor (which scores nothing of its own); orbit_pass: a pass of an orbit's
  // rollover, after its own scoring.
  void find_shots(const TableSpec& t);
  void start_ball_shots();
  bool ramp_sensor(int i);
  void orbit_pass(int i);
  void shot_made(const ShotRef& e, int points, const ShotLights& lit, const Vec2& at);
  void light_from_shot(const ShotLights& lit, const Vec2& at);
  void draw_match();
  ShotRef element_of_body(int body) const;
  void log_input(Input::Kind kind, int arg, bool on, double strength);
  Event& emit(EventKind kind);  // appends an event stamped with the ball clock

  World world_;
  int balls_per_game_;
  Rules r_;
  // Made once from the table (the resolved TableSpec): not state.
  std::vector<std::vector<Member>> members_;        // per group
  std::vector<int> rollover_group_, rollover_bit_;  // per rollover
  std::vector<LampShows> lamp_rules_;               // per lamp: what lights it
  bool progress_ = false;                           // the table has progress rules or modes
  std::vector<int> skill_lanes_;                    // the skill-shot group's rollovers
  // Per rollover: the ramp whose sensor it is, the orbits it ends (-1: none).
  std::vector<int> sensor_ramp_;
  std::vector<std::vector<int>> rollover_orbits_;
  bool shots_ = false;  // the table has ramps or orbits
  // Reports, not state.
  std::vector<Event> events_;
  std::vector<Input>* input_log_ = nullptr;
};

}  // namespace pinball
