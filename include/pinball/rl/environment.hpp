// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The agents' view of pinball (ALE / Gymnasium shape). One episode is one ball. Decisions
// happen only while the ball is in the table's control region, at most every
// decision_interval seconds; in between the simulation runs on and the agent waits, so one
// step is a semi-MDP transition spanning k physics ticks.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pinball/core/check.hpp"
#include "pinball/game/game.hpp"
#include "pinball/rl/decision_clock.hpp"

namespace pinball {

// The paper's two actions (the paper's agents, and the default everywhere).
enum Action : int { kNoop = 0, kFlip = 1 };
inline constexpr int kNumActions = 2;

// Which actions an agent has (compare ALE's minimal and full action sets). Recorded in the
// agent file and in the Python module's spaces; docs/agents.md, "Action sets".
//   kPaper:  0 wait, 1 flip (press both flippers and release them at once).
//   kPlayer: a person's controls. At a decision in the control region:
//              0 release both, 1 hold left, 2 hold right, 3 hold both (held until the next
//              decision: a held flipper cradles the ball, and a release is an action);
//              4 tap left, 5 tap right, 6 tap both (press and release at once: the paper's
//              flip, one flipper or both; a held flipper is released first);
//              7, 8, 9 nudge (Game::nudge directions 0, 1, 2), the flippers kept as they are.
//            At a launch decision (a table with a plunger: min_speed < speed), action a pulls
//            the plunger to strength a / 9 (0: the softest plunge, 9: a full one).
enum class ActionSet : std::uint8_t { kPaper = 0, kPlayer = 1 };
inline constexpr int kPlayerActions = 10;
// A ball whose plunges keep rolling back gets this many launch decisions; after that it is
// launched at full strength, so no agent can keep a ball in the shooter lane for ever.
inline constexpr int kMaxLaunchDecisions = 4;
inline constexpr int kFirstTap = 4, kFirstNudge = 7;
int action_count(ActionSet set);
const char* action_set_name(ActionSet set);  // "paper" / "player"
// Parses "paper" / "player"; throws UserError for anything else.
ActionSet parse_action_set(const std::string& name);
// A short name of action `a` at a decision ("wait", "flip", "hold L", "nudge up", "plunge 3/6").
std::string action_name(ActionSet set, int a, bool launch = false);

struct Observation {
  Vec2 position{0, 0};          // m
  Vec2 velocity{0, 0};          // m/s
  std::uint32_t composite = 0;  // which bonus-group members were struck so far (Game bits)
  bool in_region = false;
  // A launch decision (the player's action set on a table with a plunger): the ball waits in
  // the shooter lane and the action sets the plunge (ActionSet).
  bool launch = false;
  // The game's state as a fixed-length vector (Environment::state_names gives the layout), when
  // the environment was asked for it (set_state_vector); empty otherwise.
  std::vector<float> state;
  // The live game at this decision point, for agents that plan with a model (Cheat restores
  // its exact snapshot: Game::State). Valid only during the act() / explore() call it is
  // passed to; learners must not keep it. nullptr in an observation built by hand (tests,
  // the Python module's arrays).
  const Game* game = nullptr;
};

struct TimeStep {
  Observation observation;
  double reward = 0;       // score gained since the previous decision
  int ticks = 0;           // k: physics ticks this transition took
  bool terminal = false;   // the ball drained (or stuck / escaped)
  bool truncated = false;  // the ball hit the maximum ball time
};

// Where each entry of the state vector is (Environment::state_names has the same order).
namespace state_index {
enum : int {
  kX,
  kY,
  kVx,
  kVy,  // the ball: position by the table's size, velocity / 4 m/s
  kLeftU,
  kLeftV,
  kRightU,
  kRightV,  // the ball in each flipper's rest frame, in its lengths
  kLeftAngle,
  kRightAngle,  // 0 at rest, 1 up
  kLeftPressed,
  kRightPressed,  // 0/1
  kInRegion,
  kAtLaunch,  // 0/1: where the decision is
  kBallSave,
  kMultiplier,
  kExtraBall,
  kTiltWarnings,
  kTilted,
  kBallTime,  // the rules
  kFixed      // then: a skill-lane flag per rollover, a bit per group member, one per drop target
};
}  // namespace state_index

// Environment::step after the ball ended (reset first): a UserError of its own kind, so that
// the Python module can raise Gymnasium's ResetNeeded for it without checking twice.
class StepAfterEnd : public UserError {
 public:
  using UserError::UserError;
};

class Environment {
 public:
  explicit Environment(const TableSpec& spec, ActionSet actions = ActionSet::kPaper,
                       bool state_vector = false);
  // Not copyable (its observation points at its own game): copy a State instead.
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  // Launches a new ball with the given seed and runs to the first decision point (or to the
  // ball's end if it never reaches the control region). The reward is what scored meanwhile.
  TimeStep reset(std::uint64_t seed);
  // Applies the action (ActionSet: with the paper's, kFlip presses both flippers and releases
  // them at once), then runs to the next decision point or the end of the ball. Throws
  // UserError after the end of the ball or for an action outside the action set.
  TimeStep step(int action);

  ActionSet action_set() const { return actions_; }
  int action_count() const { return pinball::action_count(actions_); }
  // Whether this environment makes launch decisions: the player's action set on a table with a
  // plunger. Otherwise every ball is launched at full strength, as the paper's launcher does.
  bool launch_decisions() const { return launch_decisions_; }
  static bool has_plunger(const TableSpec& table);

  bool done() const { return done_; }
  const Observation& observation() const { return obs_; }
  const Game& game() const { return game_; }
  const TableSpec& table() const { return game_.table(); }
  int ticks_per_decision() const { return clock_.period(); }
  std::uint64_t total_ticks() const { return total_ticks_; }
  // Every event of the game since this environment was made, counted by kind (EventKind):
  // what an agent did and earned (nudges, tilts, skill shots, bonuses, ...), for reports.
  const std::array<std::uint64_t, kEventKinds>& event_counts() const { return event_counts_; }
  // Appends every input the agent makes (launch, presses, nudges) to `log` with its tick, for
  // a replay of the ball (Game::set_input_log); nullptr: off.
  void set_input_log(std::vector<Input>* log) { game_.set_input_log(log); }

  // A snapshot of the environment: the game's (Game::State), the observation, whether the
  // ball is done, and the tick count. Restoring it into an Environment of the same table
  // continues bit-identically (rl tests). Comparable (==).
  struct State {
    Game::State game;
    Vec2 position{0, 0}, velocity{0, 0};
    std::uint32_t composite = 0;
    bool in_region = false;
    bool launch = false;
    bool done = true;
    std::uint64_t total_ticks = 0;
    bool operator==(const State&) const = default;
  };
  State snapshot() const;
  void restore(const State& s);

  // Flip-and-release through the game's input path (shared with the front end's agents).
  static void apply_action(Game& game, int action);
  // Any action set's action at a decision in the control region, through the game's input path
  // (press, nudge); a held flipper that is already up is not pressed again.
  static void apply_action(Game& game, ActionSet set, int action);
  // The plunge strength of action `a` at a launch decision (ActionSet).
  static double launch_strength(int action);
  // What an agent sees of the live game now (shared with the front end's agents): position
  // and velocity are the most urgent ball's (balls_by_urgency); with
  // `state_vector`, Observation::state is filled too.
  // `launch`: the observation is of a launch decision.
  static Observation observe(const Game& game, bool state_vector = false, bool launch = false);

  // The game's state as a vector of floats, each about in [-1, 1] (docs/agents.md, "The state
  // vector"): the ball (position by the table's size, velocity by 4 m/s, and its place in each
  // flipper's rest frame, in flipper lengths, clamped to +-4), the flippers (angle
  // from rest 0 to up 1, and pressed), where the decision is (in the control region, at the
  // launcher), the rules (ball-save time left, bonus multiplier, extra ball lit, tilt warnings,
  // tilted, the ball's time), then one entry per rollover (1 if it is the lit skill-shot lane),
  // one per bonus-group member (composite_state()'s bits: lanes lit, targets down) and one per
  // drop target (1 standing). Its length is fixed by the table.
  // On a table with multiball (a [rules].lock: state_balls() > 1), the ball entries above are
  // the most urgent ball's, and after the drop targets come the next state_balls() - 1 balls by
  // urgency, each (x, y, vx, vy as the first ball's, present 0/1; all 0 for an empty slot).
  // Then the rules' progress, one entry for each rule the table has: a one-hot of the mode
  // running over the table's modes and its time left (of the mode's time); the lock lit, the
  // balls locked (of locks) and multiball on; the kickback lit; the extra ball lit. A table
  // with none of these (the paper's) has the vector above, unchanged.
  static int state_size(const TableSpec& table);
  static std::vector<std::string> state_names(const TableSpec& table);
  static void write_state(const Game& game, bool launch, float* out);

  // Several balls (docs/agents.md, "Several balls"). The urgency of ball `ball` of the world
  // (smaller: more urgent): the seconds before its centre would fall to the drain line under
  // the table's slope alone, from its position and velocity (walls and flippers left out); a
  // ball in the shooter lane (within two radii of the launcher's x, below three quarters of
  // the table's height) ranks after every ball on the playfield (kLaneUrgency plus its time),
  // and a ball a saucer holds after those (kHeldUrgency).
  static constexpr double kLaneUrgency = 1e6, kHeldUrgency = 2e6;
  static double ball_urgency(const World& world, int ball);
  // The balls on the table, most urgent first (ties: the lower index first); returns how many
  // (World::ball_count()). With one ball: {0}.
  static int balls_by_urgency(const World& world, std::array<int, kMaxBalls>& order);
  // The balls the state vector holds: [rules].multiball_balls on a table with a lock (the only
  // way to multiball), else 1.
  static int state_balls(const TableSpec& table);
  // The decision clock's period on `table` (DecisionClock, decision_clock.hpp: the one rule).
  static int ticks_per_decision(const TableSpec& table) { return DecisionClock::period_of(table); }
  // Whether a ball in play is in the table's control region (any of them, in multiball).
  static bool in_control_region(const Game& game);

 private:
  // Runs the physics until the clock says the next decision is due (or the ball ends).
  TimeStep run_to_decision();
  void count_events();

  Game game_;
  ActionSet actions_;
  bool state_vector_;
  bool launch_decisions_;
  int launches_this_ball_ = 0;  // launch decisions made for the ball in play
  DecisionClock clock_;
  Observation obs_;
  bool done_ = true;
  std::uint64_t total_ticks_ = 0;
  std::array<std::uint64_t, kEventKinds> event_counts_{};
};

}  // namespace pinball
