#pragma once
// Headless evaluation: an agent plays N balls, greedily, at full speed.
#include <cstdint>
#include <functional>
#include <vector>

#include "pinball/core/stats.hpp"
#include "pinball/rl/agent.hpp"

namespace pinball {

struct EvalResult {
  std::vector<double> ball_scores;
  RunningStats stats;
  double sim_seconds = 0;
  std::uint64_t steps = 0;
  std::uint64_t decisions = 0;
  std::uint64_t ends[5] = {0, 0, 0, 0, 0};  // count per BallEnd
};

// Ball i is played with seed derive_seed(seed, i), so each ball is reproducible on its own.
// `progress` (optional) is called after every ball with the number of balls done.
EvalResult evaluate(Agent& agent, const TableSpec& table, std::int64_t balls, std::uint64_t seed,
                    const std::function<void(std::int64_t)>& progress = {});

}  // namespace pinball
