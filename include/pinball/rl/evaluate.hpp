// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Headless evaluation: an agent plays N balls, greedily, at full speed.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "pinball/core/stats.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/rl/agent.hpp"

namespace pinball {

struct EvalResult {
  std::vector<double> ball_scores;
  std::vector<double> ball_seconds;  // each ball's simulated time
  RunningStats stats;
  double sim_seconds = 0;
  std::uint64_t steps = 0;
  std::uint64_t decisions = 0;
  std::uint64_t ends[5] = {0, 0, 0, 0, 0};  // count per BallEnd
  // What the agent did (docs/results.md, "What was learned"): every game event by kind, and
  // the decisions taken with the ball at rest (under 0.1 m/s) on or by a held flipper.
  std::array<std::uint64_t, kEventKinds> events{};
  std::uint64_t cradled = 0;
};

// Ball i is played with seed derive_seed(seed, i), so each ball is reproducible on its own.
// `progress` (optional) is called after every ball with the number of balls done.
EvalResult evaluate(Agent& agent, const TableSpec& table, std::int64_t balls, std::uint64_t seed,
                    const std::function<void(std::int64_t)>& progress = {});

// Plays ball `index` of `evaluate(agent, table, ., seed)` again, alone, recording it as a
// replay (game/replay.hpp) that `pinball replay` plays back exactly. The agent must choose by
// the state it sees (every built-in agent does: greedy learners, Cheat, the planner). `player`
// names the agent in the replay.
Replay record_ball(Agent& agent, const TableSpec& table, std::uint64_t seed, std::int64_t index,
                   const std::string& player);

// How the table feels to a player, per ball: how long the ball lives, and how long it spends
// inside a flipper's swept sector (where a flip can reach it). Played through AgentController,
// so with exactly the environment's decisions; ball i uses derive_seed(seed, i) as evaluate().
struct FeelResult {
  std::vector<double> life;   // s per ball
  std::vector<double> reach;  // s per ball within reach of either flipper
  std::vector<double> scores;
};
FeelResult measure_feel(std::unique_ptr<Agent> agent, const TableSpec& table, std::int64_t balls,
                        std::uint64_t seed);

}  // namespace pinball
