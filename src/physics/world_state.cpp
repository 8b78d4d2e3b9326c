// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The World's state entry points: reset, a ball put in play (placed or launched), the nudge,
// restore and the state's hash.
#include <algorithm>
#include <cmath>

#include "pinball/core/check.hpp"
#include "pinball/core/hash.hpp"
#include "pinball/physics/world.hpp"
#include "scene.hpp"

namespace pinball {

void World::reset(std::uint64_t seed) {
  s_.rng.reseed(seed);
  clear_contacts();
  std::fill(s_.drop_up.begin(), s_.drop_up.end(), 1);
  remove_ball();
}

void World::remove_ball() {
  s_.has_ball = false;
  s_.others.clear();
  s_.held = s_.leaving = -1;
  update_plain();
  s_.end = BallEnd::kInPlay;
  for (int s = 0; s < 2; ++s) {
    s_.up[s] = false;
    s_.angle[s] = scene_->spec.flippers[s].rest_angle;
    build_flipper(s);
  }
  any_short_ = false;
}

void World::place_ball(const Vec2& position, const Vec2& velocity) {
  const double e0 = energy();
  s_.has_ball = true;
  s_.end = BallEnd::kInPlay;
  s_.p = position;
  s_.v = velocity;
  s_.ball_time = 0;
  s_.stuck_anchor = s_.p;
  s_.stuck_since = 0;
  ++s_.energy_inputs;
  s_.energy_supplied += energy() - e0;
  if (!plain_) {
    s_.others.clear();
    s_.held = s_.leaving = -1;
    update_plain();
  }
  note(true);
}

Vec2 World::launch_velocity(double strength) {
  const auto& l = scene_->spec.launcher;
  const double factor = 1 + s_.rng.uniform(-l.random, l.random);
  // strength 1 is exactly the fixed launcher's speed (the paper's tables have no plunger).
  const double s = std::clamp(strength, 0.0, 1.0);
  const double speed = s >= 1 ? l.speed : l.min_speed + (l.speed - l.min_speed) * s;
  return Vec2(std::cos(l.direction), std::sin(l.direction)) * (speed * factor);
}

void World::launch(double strength) {
  const Vec2 v = launch_velocity(strength);
  place_ball(scene_->spec.launcher.position, v);
}

void World::nudge(const Vec2& dv) {
  if (!ball_in_play()) return;
  if (!plain_) {
    nudge_balls(dv);
    return;
  }
  const double e0 = energy();
  s_.v += dv;
  ++s_.energy_inputs;
  s_.energy_supplied += energy() - e0;
}

void World::restore(const State& s) {
  if (s.drop_up.size() != s_.drop_up.size() || s.sensor_inside.size() != s_.sensor_inside.size()) {
    throw UserError("a snapshot of another table cannot be restored here");
  }
  for (const Ball& b : s.others) {
    if (b.sensor_inside.size() != s_.sensor_inside.size() ||
        (b.held >= 0 && static_cast<std::size_t>(b.held) >= scene_->spec.saucers.size())) {
      throw UserError("a snapshot of another table cannot be restored here");
    }
  }
  s_ = s;
  cur_ = 0;
  update_plain();
  for (int side = 0; side < 2; ++side) build_flipper(side);
  any_short_ = flipper_short(0) || flipper_short(1);
}

std::uint64_t World::state_hash() const {
  Hasher h;
  h.add(s_.p.x()), h.add(s_.p.y()), h.add(s_.v.x()), h.add(s_.v.y()), h.add(s_.ball_time);
  h.add(s_.angle[0]), h.add(s_.angle[1]);
  h.add(static_cast<std::uint64_t>(s_.up[0] | (s_.up[1] << 1) | (s_.has_ball << 2)));
  h.add(static_cast<std::uint64_t>(s_.end));
  for (auto w : s_.rng.state()) h.add(w);
  if (!s_.drop_up.empty()) {
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < s_.drop_up.size(); ++i) bits = bits * 2 + s_.drop_up[i];
    h.add(bits);
  }
  // Multiball and saucers: only where used, so a one-ball state hashes as it always did.
  if (!s_.others.empty() || s_.held >= 0 || s_.leaving >= 0) {
    h.add(static_cast<std::uint64_t>(s_.held + 1)),
        h.add(static_cast<std::uint64_t>(s_.leaving + 1));
    for (const Ball& b : s_.others) {
      h.add(b.p.x()), h.add(b.p.y()), h.add(b.v.x()), h.add(b.v.y());
      h.add(static_cast<std::uint64_t>(b.held + 1)),
          h.add(static_cast<std::uint64_t>(b.leaving + 1));
    }
  }
  return h.value();
}

}  // namespace pinball
