// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Table loader harness: any bytes are either a valid table or a TableError whose message
// starts with "file:line:column: "; a valid table simulates without crashing or NaN.
#include <cmath>
#include <string>
#include <string_view>

#include "harness.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::fuzz {

namespace {

bool names_position(const std::string& msg) {
  // "fuzz.toml:LINE:COLUMN: what"
  const std::string_view m(msg);
  constexpr std::string_view kPrefix = "fuzz.toml:";
  if (m.substr(0, kPrefix.size()) != kPrefix) return false;
  std::size_t i = kPrefix.size();
  for (int part = 0; part < 2; ++part) {
    const std::size_t start = i;
    while (i < m.size() && m[i] >= '0' && m[i] <= '9') ++i;
    if (i == start || i >= m.size() || m[i] != ':') return false;
    ++i;
  }
  return i < m.size() && m[i] == ' ' && i + 1 < m.size();
}

void require_finite(const World& w, int step) {
  const Vec2& p = w.ball_position();
  const Vec2& v = w.ball_velocity();
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(v.x()) ||
      !std::isfinite(v.y())) {
    throw FuzzFailure("an accepted table gave a non-finite ball state at step " +
                      std::to_string(step));
  }
}

}  // namespace

int table_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  TableSpec t;
  try {
    t = parse_table(text, "fuzz.toml");
  } catch (const TableError& e) {
    if (!names_position(e.what())) {
      throw FuzzFailure(std::string("table error without file:line:column: ") + e.what());
    }
    return 0;
  }
  (void)table_summary(t);
  (void)t.fingerprint();
  // Whatever the loader accepts, the game must run: no exception, no NaN. A few hundred steps
  // with presses and releases cover the launch, collisions and both flipper sweeps.
  Game g(t, 1, 1);
  g.launch();
  for (int step = 0; step < 400 && g.ball_in_play(); ++step) {
    if (step % 37 == 5) g.press(kLeft, !g.world().flipper_up(kLeft));
    if (step % 53 == 11) g.press(kRight, !g.world().flipper_up(kRight));
    g.step();
    if (g.ball_in_play()) require_finite(g.world(), step);
  }
  return 0;
}

}  // namespace pinball::fuzz
