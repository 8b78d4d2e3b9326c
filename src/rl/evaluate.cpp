// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/evaluate.hpp"

#include "pinball/rl/agent_controller.hpp"

namespace pinball {

namespace {
// One ball of `env` played by `agent` from `seed` to its end: the sum of its rewards. `each`
// sees every observation the agent acts on, just before it acts.
template <class Each>
double play_ball(Environment& env, Agent& agent, std::uint64_t seed, Each&& each) {
  TimeStep ts = env.reset(seed);
  double score = ts.reward;
  while (!env.done()) {
    each(ts.observation);
    ts = env.step(agent.act(ts.observation));
    score += ts.reward;
  }
  return score;
}
}  // namespace

EvalResult evaluate(Agent& agent, const TableSpec& table, std::int64_t balls, std::uint64_t seed,
                    const std::function<void(std::int64_t)>& progress) {
  EvalResult r;
  Environment env(table, agent.action_set(), agent.wants_state());
  r.ball_scores.reserve(static_cast<std::size_t>(balls));
  const std::uint64_t ticks0 = env.total_ticks();
  for (std::int64_t i = 0; i < balls; ++i) {
    const std::uint64_t ticks_before = env.total_ticks();
    const double score = play_ball(
        env, agent, derive_seed(seed, static_cast<std::uint64_t>(i)), [&](const Observation& o) {
          const World& w = env.game().world();
          if (!o.launch && (w.flipper_up(kLeft) || w.flipper_up(kRight)) &&
              o.velocity.squaredNorm() < 0.01) {
            ++r.cradled;
          }
          ++r.decisions;
        });
    r.ball_scores.push_back(score);
    r.ball_seconds.push_back(static_cast<double>(env.total_ticks() - ticks_before) *
                             table.time_step);
    r.stats.add(score);
    r.ends[static_cast<int>(env.game().last_ball_end())]++;
    if (progress) progress(i + 1);
  }
  r.steps = env.total_ticks() - ticks0;
  r.events = env.event_counts();
  r.sim_seconds = static_cast<double>(r.steps) * table.time_step;
  return r;
}

Replay record_ball(Agent& agent, const TableSpec& table, std::uint64_t seed, std::int64_t index,
                   const std::string& player) {
  Environment env(table, agent.action_set(), agent.wants_state());
  Replay r;
  env.set_input_log(&r.inputs);
  const std::uint64_t ball_seed = derive_seed(seed, static_cast<std::uint64_t>(index));
  const double score = play_ball(env, agent, ball_seed, [](const Observation&) {});
  env.set_input_log(nullptr);
  const Game& g = env.game();
  r.table = table.name;
  r.fingerprint = table.fingerprint();
  r.player = player;
  r.game = "eval-" + std::to_string(seed) + "-" + std::to_string(index);
  r.ball = 1;
  r.balls_per_game = 1;
  r.seed = ball_seed;
  r.time_limit = table.max_ball_time;
  r.score = static_cast<std::int64_t>(score);
  r.ticks = g.ticks();
  r.final_hash = g.world().state_hash();
  return r;
}

FeelResult measure_feel(std::unique_ptr<Agent> agent, const TableSpec& table, std::int64_t balls,
                        std::uint64_t seed) {
  FeelResult r;
  AgentController c(std::move(agent), table);
  Game g(table, seed, 1);
  const double r_ball = table.ball_radius;
  for (std::int64_t i = 0; i < balls; ++i) {
    g.new_game(derive_seed(seed, static_cast<std::uint64_t>(i)));
    g.launch(c.launch_strength(g));
    c.on_launch(g);
    std::int64_t ticks = 0, near = 0;
    while (g.ball_in_play()) {
      c.before_step(g);
      if (g.ball_in_play()) g.step();
      c.after_step(g);
      ++ticks;
      if (g.waiting_for_launch() && g.ball_scores().empty()) {
        g.launch(c.launch_strength(g));  // rolled back: launched again, as the environment does
        c.on_launch(g);
      }
      if (!g.ball_in_play()) break;
      const Vec2& p = g.world().ball_position();
      for (const FlipperSpec& f : table.flippers) {
        if (in_flipper_sweep(p, r_ball, f.pivot, f.length, f.base_radius, f.tip_radius,
                             f.rest_angle, f.up_angle)) {
          ++near;
          break;
        }
      }
    }
    r.life.push_back(static_cast<double>(ticks) * table.time_step);
    r.reach.push_back(static_cast<double>(near) * table.time_step);
    r.scores.push_back(static_cast<double>(g.ball_score()));
  }
  return r;
}

}  // namespace pinball
