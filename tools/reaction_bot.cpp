// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Developer tool: a stand-in for a person at the keyboard, to ask of a table "can a player who
// sees the ball at F frames a second and presses R seconds later keep it alive and score?"
// (issue 9). It plays through Game's input path (press, launch) like the window does: every
// frame it looks at the ball; when the ball is in the lower part of the table, coming down and
// on a flipper's side, it decides to flip, and its finger moves R seconds later, holding the
// flipper H seconds. It watches every ball in play (multiball) and reacts to each. It launches
// with a fixed plunge strength. It never nudges.
// Usage: pinball_reaction TABLE N SEED [fps=10] [reaction=0.15] [hold=0.25] [strength=0.45]
//                         [games=0]
// With games=0, N one-ball games (the first ball of a fresh game each, as `pinball eval` plays
// balls); prints the mean score per ball (95% CI) and the median ball life. With games=1, N whole
// games of 3 balls, as `pinball play` (every ball, extra balls, progress carried across balls);
// prints the mean score per game (95% CI), the mean score per ball, the median game length in
// seconds and the balls per game.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "pinball/core/stats.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

int main(int argc, char** argv) {
  using namespace pinball;
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s TABLE BALLS SEED [fps] [reaction] [hold] [strength]\n",
                 argv[0]);
    return 2;
  }
  const TableSpec t = load_table(argv[1]);
  const long balls = std::atol(argv[2]);
  const auto seed = std::strtoull(argv[3], nullptr, 10);
  const double fps = argc > 4 ? std::atof(argv[4]) : 10;
  const double reaction = argc > 5 ? std::atof(argv[5]) : 0.15;
  const double hold = argc > 6 ? std::atof(argv[6]) : 0.25;
  const double strength = argc > 7 ? std::atof(argv[7]) : 0.45;
  const double dt = t.time_step;
  const auto frame_ticks = static_cast<long>(std::lround(1.0 / fps / dt));
  const auto reaction_ticks = static_cast<long>(std::lround(reaction / dt));
  const auto hold_ticks = static_cast<long>(std::lround(hold / dt));
  // "Near a flipper": within this distance of its pivot (a flipper length and a half).
  const bool games = argc > 8 && std::atoi(argv[8]) != 0;
  RunningStats score, per_ball;
  std::vector<double> life;
  long balls_played = 0;
  Game g(t, 0, games ? 3 : 1);  // a game of 3 balls, as `pinball play` plays by default
  const double mid_x = 0.5 * (t.flippers[0].pivot.x() + t.flippers[1].pivot.x());
  for (long b = 0; b < balls; ++b) {
    g.new_game(derive_seed(seed, static_cast<std::uint64_t>(b)));
    g.launch(strength);
    std::deque<std::pair<long, int>> presses;  // (tick, side) the finger will press at
    long release_at[2] = {-1, -1};
    long next_allowed[2] = {0, 0};
    long tick = 0;
    while (!g.game_over() && (games || g.ball_scores().empty())) {
      if (g.waiting_for_launch()) g.launch(strength);  // a new ball, or rolled back: plunge
      if (tick % frame_ticks == 0 && g.ball_in_play()) {
        const World& w = g.world();
        for (int i = 0; i < w.ball_count(); ++i) {
          if (w.ball_held(i)) continue;
          const Vec2 p = w.ball_position(i), v = w.ball_velocity(i);
          for (int side = 0; side < 2; ++side) {
            const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
            const bool my_side = side == kLeft ? p.x() < mid_x : p.x() >= mid_x;
            const bool near = (p - f.pivot).norm() < 1.6 * f.length + t.ball_radius;
            if (my_side && near && v.y() < 0.2 && tick >= next_allowed[side]) {
              presses.emplace_back(tick + reaction_ticks, side);
              next_allowed[side] = tick + reaction_ticks + hold_ticks + frame_ticks;
            }
          }
        }
      }
      while (!presses.empty() && presses.front().first <= tick) {
        const int side = presses.front().second;
        presses.pop_front();
        g.press(side, true);
        release_at[side] = tick + hold_ticks;
      }
      for (int side = 0; side < 2; ++side) {
        if (release_at[side] >= 0 && tick >= release_at[side]) {
          g.press(side, false);
          release_at[side] = -1;
        }
      }
      g.step();
      ++tick;
    }
    if (games) {
      score.add(static_cast<double>(g.score()));
      for (const std::int64_t s : g.ball_scores()) per_ball.add(static_cast<double>(s));
      balls_played += static_cast<long>(g.ball_scores().size());
    } else {
      score.add(static_cast<double>(g.ball_scores().empty() ? g.ball_score() : g.ball_scores()[0]));
    }
    life.push_back(static_cast<double>(tick) * dt);
  }
  std::sort(life.begin(), life.end());
  if (games) {
    std::printf(
        "table %s: %ld games, %.0f fps, reaction %.2f s, hold %.2f s, plunge %.2f: mean score per "
        "game %.1f (95%% CI %.1f .. %.1f), mean score per ball %.1f, median game length %.1f s, "
        "%.2f balls per game\n",
        t.name.c_str(), balls, fps, reaction, hold, strength, score.mean(),
        score.mean() - score.ci95_half_width(), score.mean() + score.ci95_half_width(),
        per_ball.mean(), life[life.size() / 2],
        static_cast<double>(balls_played) / static_cast<double>(balls));
    return 0;
  }
  std::printf(
      "table %s: %ld balls, %.0f fps, reaction %.2f s, hold %.2f s, plunge %.2f: mean score per "
      "ball %.1f (95%% CI %.1f .. %.1f), median ball life %.1f s\n",
      t.name.c_str(), balls, fps, reaction, hold, strength, score.mean(),
      score.mean() - score.ci95_half_width(), score.mean() + score.ci95_half_width(),
      life[life.size() / 2]);
  return 0;
}
