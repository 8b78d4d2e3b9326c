// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The C++ half of the Python module, with no Python in it: tables by name, the flat
// observation layout, one environment seeded exactly as `pinball eval` seeds its balls, and a
// batch of environments stepped over a thread pool with auto-reset. module.cpp binds it.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pinball/core/rng.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/environment.hpp"
#include "thread_pool.hpp"

namespace pinball::python {

// step() before reset(), or after the ball ended: Python's pinball.ResetNeeded.
class ResetNeededError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The table file for `table`: an existing file, or the name of a shipped table (as the
// CLI's --table). Throws UserError naming the shipped tables when it is neither.
std::string resolve_table_path(const std::string& table);
std::shared_ptr<const TableSpec> load_shared_table(const std::string& table);

// Which observation the Python environment gives (docs/python.md, "Observation layouts"):
//   kPaper (the default): float64, in this order
//     0 x, 1 y (m)   2 vx, 3 vy (m/s)   4 in_region (0/1)
//     5 left_flipper, 6 right_flipper (angle, rad)   7.. one 0/1 per composite-task bit
//     (x, y, vx, vy are the most urgent ball's, Environment::balls_by_urgency); then, on a
//     table with multiball (Environment::state_balls() > 1), the next balls by urgency, each
//     ballK_x, ballK_y (m), ballK_vx, ballK_vy (m/s), ballK_present (0/1; all 0 when empty)
//   kState: Environment's state vector (Environment::state_names), each float converted
//     exactly to float64.
enum class ObsKind : std::uint8_t { kPaper = 0, kState = 1 };
const char* obs_kind_name(ObsKind kind);  // "paper" / "state"
// Parses "paper" / "state"; throws UserError naming the known ones for anything else.
ObsKind parse_obs_kind(const std::string& name);

inline constexpr int kObsInRegion = 4;
inline constexpr int kObsFixed = 7;
struct ObsLayout {
  ObsKind kind = ObsKind::kPaper;
  int composite_bits = 0;
  int state_size = 0;     // Environment::state_size(table)
  int state_members = 0;  // kState: the index of member_0, the first composite-state entry
  int other_balls = 0;    // kPaper: the slots of the balls after the most urgent one
  int size() const {
    return kind == ObsKind::kState ? state_size : kObsFixed + composite_bits + 5 * other_balls;
  }
};
ObsLayout obs_layout(const TableSpec& table, ObsKind kind = ObsKind::kPaper);
std::vector<std::string> obs_names(const TableSpec& table, ObsKind kind = ObsKind::kPaper);
// Bounds of each component. kPaper: the table's rectangle, unbounded velocities, the
// flippers' angle ranges, [0, 1] for the flags. kState: what Environment::write_state can
// produce (docs/python.md): positions in [-2, 2], unbounded velocities, the ball in the
// flippers' frames in [-4, 4], [0, 1] for flags and fractions, the ball's time up to one tick
// past the time limit; unbounded for an entry this module does not know.
void obs_bounds(const TableSpec& table, ObsKind kind, std::vector<double>& low,
                std::vector<double>& high);
void write_obs(const ObsLayout& layout, const Observation& o, const World& world, double* out);
// What an agent sees, back from a flat observation: exact for float64 (kPaper) and for the
// state vector (kState: Observation::state, launch and in_region from it, composite from the
// member entries; position and velocity de-normalised, so only close to the game's).
Observation read_obs(const ObsLayout& layout, const TableSpec& table, const double* in);

// One environment. Ball j after seed(S) is played with derive_seed(S, j), as ball j of
// `pinball eval --seed S`. A ball that ends before its first decision point (a table whose
// launch never reaches the control region) still gives one transition: the next step()
// returns it with 0 ticks and 0 reward, ignoring the action.
class SeededEnv {
 public:
  SeededEnv(std::shared_ptr<const TableSpec> table, std::uint64_t seed,
            ActionSet actions = ActionSet::kPaper, ObsKind obs = ObsKind::kPaper);

  void seed(std::uint64_t base);  // the next reset() plays ball 0 of `base`
  void set_next_ball(std::uint64_t j) { rec_.next_ball = j; }  // the next reset() plays ball j
  const TimeStep& reset();           // plays the next ball of the sequence
  const TimeStep& step(int action);  // throws ResetNeededError when needs_reset()

  // The ball in play as a replay (pickle, deepcopy): ball `ball` of `base`, played from its
  // reset with `actions`. A ball is a pure function of its seed and its actions, so replay()
  // rebuilds it, launch decisions included (how many a ball has had, kMaxLaunchDecisions, is
  // not in Environment::State); restore() of the environment's snapshot then makes it bit
  // for bit the recorded env, with what a replay from a fresh env does not give (the tick
  // counts of the balls before, the tilt clock of the last nudge).
  struct Record {
    std::uint64_t base = 0, ball = 0, next_ball = 0;
    bool started = false;
    std::vector<std::uint8_t> actions;  // every step() of the current ball, in order
  };
  Record record() const { return rec_; }
  // Makes this env (of the same table, action set and layout; fresh or not) the recorded one
  // as far as a replay goes.
  void replay(const Record& rec);
  Environment::State snapshot() const { return env_.snapshot(); }
  // Environment::restore, and the observation step() and write_obs() give from it.
  void restore(const Environment::State& s);

  bool needs_reset() const { return !rec_.started || (env_.done() && !pending_end_); }
  std::uint64_t base_seed() const { return rec_.base; }
  std::uint64_t ball_index() const { return rec_.ball; }  // j of the current (or last) ball
  std::uint64_t ball_seed() const { return derive_seed(rec_.base, rec_.ball); }
  double score() const { return static_cast<double>(env_.game().score()); }  // this ball's
  BallEnd ball_end() const;  // kInPlay until the ball ended
  // Whether the current (or last) observation is at a launch decision.
  bool launch() const { return last_.observation.launch; }
  const Environment& env() const { return env_; }
  const ObsLayout& layout() const { return layout_; }
  void write_obs(double* out) const;

 private:
  std::shared_ptr<const TableSpec> table_;
  Environment env_;
  ObsLayout layout_;
  Record rec_;                // the seeds, the ball and its actions since its reset
  bool pending_end_ = false;  // the last reset ended the ball: one 0-tick transition owed
  TimeStep last_;
};

// What VectorEnv does with an env whose ball ended (Gymnasium's AutoresetMode):
//   kSameStep: resets it in the same step() (obs is the new ball's first; final_obs the
//              ended ball's last), pinball's own convention;
//   kNextStep: the next step() resets it instead of stepping it (its action is ignored, reward
//              0, terminated and truncated false), Gymnasium's default;
//   kDisabled: step() refuses until reset() (with a mask) starts its next ball.
enum class Autoreset : std::uint8_t { kSameStep = 0, kNextStep = 1, kDisabled = 2 };

// Where BatchEnv writes one call's results: arrays of n (obs, final_obs: n x obs size).
struct BatchOut {
  double* obs = nullptr;
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  std::int64_t* ticks = nullptr;
  std::int8_t* ball_end = nullptr;  // BallEnd of the transition (0: in play)
  double* score = nullptr;          // the ball's score at the end of the transition
  double* final_obs = nullptr;      // the observation before any auto-reset
  double* reset_reward = nullptr;   // what the auto-reset ball scored before its first decision
  std::int64_t* episode = nullptr;  // ball index j each env is on after the call
  bool* launch = nullptr;           // optional: obs is at a launch decision
  bool* was_reset = nullptr;        // optional: env i started a new ball in this call
  std::uint64_t* seed = nullptr;    // optional (reset): the ball's own seed
};

// n environments on one table, env i seeded with seeds[i], stepped in parallel. Auto-reset
// on the same step: an env whose ball ended in step() starts its next ball at once, and obs
// is that ball's first observation (final_obs keeps the ended ball's last one).
class BatchEnv {
 public:
  BatchEnv(std::shared_ptr<const TableSpec> table, const std::vector<std::uint64_t>& seeds,
           int threads, ActionSet actions = ActionSet::kPaper, ObsKind obs = ObsKind::kPaper,
           Autoreset autoreset = Autoreset::kSameStep);

  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  const ObsLayout& layout() const { return layout_; }
  const SeededEnv& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }

  Autoreset autoreset() const { return autoreset_; }

  // Reseeds every env (when `seeds` is non-null, one per env) and plays each one's next ball
  // to its first decision: obs, reset_reward (as `reward`), score, ball_end, episode. With
  // `mask` (n flags), only the envs it marks; the others keep their ball, and their entries
  // of `out` tell where they are (reward 0). The first reset() must reset every env.
  void reset(const std::vector<std::uint64_t>* seeds, const BatchOut& out,
             const bool* mask = nullptr);
  // actions[i] in the action set (checked by the caller). Throws ResetNeededError before reset()
  // and, with Autoreset::kDisabled, for an env whose ball ended (checked before anything moves).
  // With `ids` (`count` distinct env indices, checked by the caller), only those envs step:
  // actions[k] and row k of `out` are env ids[k]'s (VectorEnv.send); the others stay as they are.
  void step(const std::int64_t* actions, const BatchOut& out, const int* ids = nullptr,
            int count = 0);

 private:
  std::vector<std::unique_ptr<SeededEnv>> envs_;
  ObsLayout layout_;
  Autoreset autoreset_;
  bool started_ = false;
  ThreadPool pool_;
};

// Hardware threads (at least 1).
int hardware_threads();

}  // namespace pinball::python
