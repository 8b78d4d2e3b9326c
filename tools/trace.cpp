// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Developer tool: plays balls with an agent and writes the trajectories (CSV: ball, t, x, y,
// vx, vy, score) of the first balls that match a filter, for tools/render_table.py.
// Usage: pinball_trace TABLE AGENT BALLS SEED [filter: 0 all, 1 scoring, 2 escaped] > trace.csv
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent.hpp"

int main(int argc, char** argv) {
  using namespace pinball;
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s TABLE AGENT BALLS SEED [filter]\n", argv[0]);
    return 2;
  }
  const TableSpec t = load_table(argv[1]);
  auto agent = make_agent(argv[2], t);
  const long balls = std::atol(argv[3]);
  const auto seed = std::strtoull(argv[4], nullptr, 10);
  const int filter = argc > 5 ? std::atoi(argv[5]) : 0;  // 1 scoring, 2 escaped
  std::printf("ball,t,x,y,vx,vy,score\n");
  Game g(t, 0, 1);
  for (long b = 0; b < balls; ++b) {
    g.new_game(derive_seed(seed, static_cast<std::uint64_t>(b)));
    g.launch();
    std::vector<std::string> rows;
    const int k = static_cast<int>(t.decision_interval / t.time_step + 0.5);
    int tick = 0;
    while (g.ball_in_play()) {
      if (tick % k == 0 && t.control.contains(g.world().ball_position())) {
        Observation o;
        o.position = g.world().ball_position();
        o.velocity = g.world().ball_velocity();
        o.in_region = true;
        Environment::apply_action(g, agent->act(o));
      }
      g.step();
      ++tick;
      if (tick % 5 == 0 || filter == 2) {
        const auto& p = g.world().ball_position();
        const auto& v = g.world().ball_velocity();
        char buf[160];
        std::snprintf(buf, sizeof buf, "%ld,%.3f,%.5f,%.5f,%.4f,%.4f,%lld", b,
                      g.world().ball_time(), p.x(), p.y(), v.x(), v.y(),
                      static_cast<long long>(g.ball_score()));
        rows.emplace_back(buf);
      }
    }
    if (filter == 0 || (filter == 1 && g.ball_score() > 0) ||
        (filter == 2 && g.last_ball_end() == BallEnd::kEscaped)) {
      for (auto& r : rows) std::printf("%s\n", r.c_str());
    }
  }
  return 0;
}
