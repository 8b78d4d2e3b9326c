#pragma once
// Headless training at full speed. Ball i of a run with seed S is played with seed
// derive_seed(S, i) and the agent's own RNG carries its exploration, so a run resumed from a
// checkpoint continues exactly as the uninterrupted run would have.
#include <atomic>
#include <functional>

#include "pinball/rl/agent_file.hpp"

namespace pinball {

struct TrainHooks {
  // After every ball, with the score of that ball.
  std::function<void(const TrainState&, double ball_score)> on_ball;
  // Every checkpoint_every balls, when stopped early, and at the end.
  std::function<void(const TrainState&)> on_checkpoint;
  std::int64_t checkpoint_every = 5000;
  const std::atomic<bool>* stop = nullptr;  // set asynchronously (signals) to end early
};

// Seeds a fresh agent's exploration RNG for a run with seed S.
void start_training(LearningAgent& agent, TrainState& state, std::uint64_t seed,
                    std::int64_t block);
// Trains until state.balls_done == total_balls (or *stop). Returns true if finished.
bool train(LearningAgent& agent, const TableSpec& table, TrainState& state,
           std::int64_t total_balls, const TrainHooks& hooks);

}  // namespace pinball
