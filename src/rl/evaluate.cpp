#include "pinball/rl/evaluate.hpp"

namespace pinball {

EvalResult evaluate(Agent& agent, const TableSpec& table, std::int64_t balls, std::uint64_t seed,
                    const std::function<void(std::int64_t)>& progress) {
  EvalResult r;
  Environment env(table);
  r.ball_scores.reserve(static_cast<std::size_t>(balls));
  const std::uint64_t ticks0 = env.total_ticks();
  for (std::int64_t i = 0; i < balls; ++i) {
    TimeStep ts = env.reset(derive_seed(seed, static_cast<std::uint64_t>(i)));
    double score = ts.reward;
    while (!env.done()) {
      ts = env.step(agent.act(ts.observation));
      score += ts.reward;
      ++r.decisions;
    }
    r.ball_scores.push_back(score);
    r.stats.add(score);
    r.ends[static_cast<int>(env.game().last_ball_end())]++;
    if (progress) progress(i + 1);
  }
  r.steps = env.total_ticks() - ticks0;
  r.sim_seconds = static_cast<double>(r.steps) * table.time_step;
  return r;
}

}  // namespace pinball
