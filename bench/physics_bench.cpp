// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Google Benchmark: one physics step, whole balls, and the time-of-impact kernels.
// Run: build/default/bench/pinball_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <string>

#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/evaluate.hpp"

namespace pinball {
namespace {

TableSpec table(const char* name) {
  return load_table(std::string(PINBALL_TABLES_DIR) + "/" + name + ".toml");
}

// One fixed step of a ball in play (relaunched when it drains), flippers at rest. On a table
// with a saucer (the arcade) a ball it holds is kicked out at once, so that every step is of a
// moving ball (held, it would wait out the ball's time limit in steps that do nothing).
void BM_PhysicsStep(benchmark::State& state, const char* name) {
  const TableSpec t = table(name);
  const bool saucers = !t.saucers.empty();
  World w(t, 1);
  w.launch();
  for (auto _ : state) {
    w.step();
    if (!w.ball_in_play()) {
      w.launch();
    } else if (saucers && w.ball_held(0)) {
      for (int k = 0; k < static_cast<int>(t.saucers.size()); ++k) w.eject(k);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PhysicsStep, single, "single");
BENCHMARK_CAPTURE(BM_PhysicsStep, composite, "composite");
BENCHMARK_CAPTURE(BM_PhysicsStep, arcade, "arcade");

// One fixed step with n balls on the table (multiball), flippers at rest: a drained ball is
// fed again from the launcher as soon as the shooter lane is clear (World::add_ball), so the
// table holds n balls nearly all the time (the counter `balls` is the mean). n = 1 is the
// one-ball path, as BM_PhysicsStep.
void BM_PhysicsStepBalls(benchmark::State& state, const char* name) {
  const TableSpec t = table(name);
  const int n = static_cast<int>(state.range(0));
  World w(t, 1);
  w.launch();
  std::int64_t on_table = 0;
  for (auto _ : state) {
    w.step();
    if (!w.ball_in_play()) w.launch();
    if (w.ball_count() < n) w.add_ball();
    on_table += w.ball_count();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["balls"] =
      benchmark::Counter(static_cast<double>(on_table), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_PhysicsStepBalls, arcade, "arcade")->Arg(1)->Arg(2)->Arg(3);

// Whole balls played by an agent through the environment (what eval and training do).
void BM_WholeBall(benchmark::State& state, const char* name, const char* agent_name) {
  const TableSpec t = table(name);
  auto agent = make_agent(agent_name, t);
  std::uint64_t seed = 0;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const EvalResult r = evaluate(*agent, t, 1, seed++);
    steps += r.steps;
    benchmark::DoNotOptimize(r.stats.mean());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_ball"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(steps) * t.time_step, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_WholeBall, single_flail, "single", "flail")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WholeBall, composite_flail, "composite", "flail")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WholeBall, single_do_nothing, "single", "do-nothing")
    ->Unit(benchmark::kMicrosecond);

void BM_ToiSegment(benchmark::State& state) {
  Vec2 p(0, 0.1), v(0.3, -1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(toi_segment(p, v, 0.0135, Vec2(-1, 0), Vec2(1, 0), 0, false, 0.2));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ToiSegment);

void BM_ToiCircle(benchmark::State& state) {
  Vec2 p(0, 0), v(1, 0.1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(toi_circle(p, v, 0.0135, Vec2(0.1, 0), 0.02, 0.2));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ToiCircle);

void BM_ToiArc(benchmark::State& state) {
  const Shape s = make_arc(Vec2(0, 0), 0.5, 0.003, 0, kPi, 0);
  Vec2 p(0.1, 0), v(0.2, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(time_of_impact(p, v, 0.0135, s, 1.0));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ToiArc);

}  // namespace
}  // namespace pinball
