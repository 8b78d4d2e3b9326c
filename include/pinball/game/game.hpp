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
  kLaunch,         // a ball was put into play; `value` = launch strength 0..1 (1: the fixed launcher)
  kHit,            // a scoring contact: `body`, `points`, `speed`, `at`
  kBonus,          // a bonus group was completed: `group`, `points`
  kFlipperStrike,  // a flipper struck the ball: `body` (the flipper), `index` = side, `speed`, `at`
  kBallEnd,        // the ball ended: `end`, `points` = the ball's score
  kGameOver,       // the last ball ended: `points` = the game's score
  kFlipper,        // a flipper button moved: `index` = side, `on` = pressed
  kContact,        // a bouncing contact that scores nothing (wall, post, guard): `body`, `speed`, `at`
  kDropTarget,     // a drop target went down: `body`, `index` = target, `speed`, `at`
  kBankReset,      // a bank of drop targets stood up again: `index` = bank
  kRollover,       // the ball rolled over a sensor: `index` = sensor, `points`, `at`
  kLamp,           // a lamp changed: `index` = lamp, `on`
  kSkillShot,      // the launch reached the lit skill-shot sensor: `points`
  kBallSaved,      // the ball saver returned a drained ball to the launcher
  kExtraBall,      // an extra ball was earned
  kEndBonus,       // the end-of-ball bonus: `points` = total, `index` = multiplier, `value` = base
  kMultiplier,     // the bonus multiplier went up: `index` = the new multiplier
  kNudge,          // the player nudged the table: `index` = direction (0 left, 1 right, 2 up)
  kTiltWarning,    // a nudge too many: `index` = warnings so far this ball
  kTilt,           // tilt: the flippers are dead for the rest of the ball
};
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

class Game {
 public:
  Game(const TableSpec& spec, std::uint64_t seed, int balls_per_game = 3);

  // Starts a new game: score 0, ball 1 waiting at the launcher. Reseeds the simulation.
  void new_game(std::uint64_t seed);
  // Puts the waiting ball into play (no-op if none is waiting).
  void launch();
  // Flipper button: up = pressed. The same path for keyboard and agents.
  void press(int side, bool up);
  // One fixed physics step; scores contacts, ends the ball on drain/timeout/stuck.
  void step();

  bool waiting_for_launch() const { return !over_ && !world_.has_ball(); }
  bool ball_in_play() const { return world_.ball_in_play(); }
  bool game_over() const { return over_; }
  std::int64_t score() const { return score_; }
  std::int64_t ball_score() const { return ball_score_; }
  BallEnd last_ball_end() const { return last_end_; }  // why the latest ball ended
  int ball_number() const { return ball_; }            // 1-based, current or last ball
  int balls_per_game() const { return balls_per_game_; }
  const std::vector<std::int64_t>& ball_scores() const { return ball_scores_; }

  // Members of bonus group g struck since the group last paid (bit i = i-th member).
  std::uint32_t group_progress(int g) const { return progress_[static_cast<std::size_t>(g)]; }
  // All groups' progress packed (group 0 in the low bits), for agents' composite state.
  std::uint32_t composite_state() const;
  // The bit of composite_state() that body `body` sets when struck, or -1 if none.
  int composite_bit(int body) const;
  int group_count() const { return static_cast<int>(members_.size()); }
  int group_size(int g) const {
    return static_cast<int>(members_[static_cast<std::size_t>(g)].size());
  }

  const std::vector<Event>& events() const { return events_; }
  void clear_events() { events_.clear(); }

  const World& world() const { return world_; }
  World& world() { return world_; }
  const TableSpec& table() const { return world_.table(); }

 private:
  void finish_ball(BallEnd why);
  Event& emit(EventKind kind);  // appends an event stamped with the ball clock
  void score_contacts();

  World world_;
  int balls_per_game_;
  int ball_ = 1;
  bool over_ = false;
  BallEnd last_end_ = BallEnd::kInPlay;
  std::int64_t score_ = 0, ball_score_ = 0;
  std::vector<std::int64_t> ball_scores_;
  std::vector<std::vector<int>> members_;  // per group: body indices
  std::vector<std::uint32_t> progress_;
  std::vector<Event> events_;
};

}  // namespace pinball
