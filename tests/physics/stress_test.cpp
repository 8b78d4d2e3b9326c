// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Physics invariants under stress, randomised over many seeds on every shipped table, all
// checked by the physics library's InvariantChecker (the same one the soak uses): balls fired
// at up to 25 m/s (3x the fastest the tables give) in random directions from random free
// points never pass through a wall, an obstacle or a flipper; without gravity and kickers the
// energy never grows; and whatever the timing of presses and releases, a flipper never sweeps
// through the ball or leaves it inside itself.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "../sanitized.hpp"
#include "../test_tables.hpp"
#include "pinball/physics/invariants.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {
namespace {

constexpr double kMaxShotSpeed = 25.0;  // m/s

// A random point at least `clearance` from every shape and flipper.
Vec2 free_point(const World& w, Rng& rng, double clearance, const Vec2& lo, const Vec2& hi) {
  const double r = w.table().ball_radius;
  for (;;) {
    const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    bool ok = true;
    for (const Shape& s : w.static_shapes()) ok = ok && signed_distance(p, s) > r + clearance;
    for (int side = 0; side < 2 && ok; ++side) {
      const FlipperSpec& f = w.table().flippers[static_cast<std::size_t>(side)];
      ok = flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius,
                            w.flipper_angle(side), nullptr) > r + clearance;
    }
    if (ok) return p;
  }
}

Vec2 random_velocity(Rng& rng, double max_speed) {
  const double angle = rng.uniform(0, 2 * kPi);
  return Vec2(std::cos(angle), std::sin(angle)) * rng.uniform(0, max_speed);
}

// The shipped table, a world on it and the world's checker.
class Stress : public ::testing::TestWithParam<const char*> {
 protected:
  const TableSpec t = load_table(testing_support::shipped(GetParam()));
  World w{t, 1};
  InvariantChecker checker{w};
  const double r = t.ball_radius;

  // Plays `balls` seeded balls on `world`: ball i from the world seed derive_seed(salt + 1, i),
  // put in play by `place` with its own generator, Rng(derive_seed(salt, i)); then `step`
  // (given the step's number and the ball's generator) while the ball is in play, `max_steps`
  // times at most. Stops at the first fatal failure (call it in ASSERT_NO_FATAL_FAILURE).
  template <typename Place, typename Step>
  static void play(World& world, std::uint64_t salt, int balls, int max_steps, Place place,
                   Step step) {
    for (int ball = 0; ball < balls; ++ball) {
      Rng rng(derive_seed(salt, static_cast<std::uint64_t>(ball)));
      world.reset(derive_seed(salt + 1, static_cast<std::uint64_t>(ball)));
      place(rng);
      for (int k = 0; k < max_steps && world.ball_in_play(); ++k) {
        step(ball, k, rng);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
};

TEST_P(Stress, FastShotsFromRandomFreePointsNeverTunnel) {
  std::int64_t steps = 0;
  double fastest = 0;
  Vec2 p0, v0;
  ASSERT_NO_FATAL_FAILURE(play(
      w, 0x57e55, 400, 3000,
      [&](Rng& rng) {
        p0 = free_point(w, rng, 1e-3, Vec2(r, r), Vec2(t.width - r, t.height - r));
        // Both shipped tables are closed at the top by the arc round (0.257, 0.81): a point in
        // a corner above it is outside the table.
        while (p0.y() > 0.81 && (p0 - Vec2(0.257, 0.81)).norm() > 0.257 - r) {
          p0 = free_point(w, rng, 1e-3, Vec2(r, r), Vec2(t.width - r, t.height - r));
        }
        v0 = random_velocity(rng, kMaxShotSpeed);
        w.place_ball(p0, v0);
        checker.restart();
      },
      [&](int shot, int k, Rng&) {
        w.step();
        ++steps;
        fastest = std::max(fastest, w.ball_velocity().norm());
        const auto bad = checker.check();
        ASSERT_FALSE(bad) << GetParam() << " shot " << shot << " from (" << p0.x() << ", " << p0.y()
                          << ") at (" << v0.x() << ", " << v0.y() << ") m/s, step " << k << ": "
                          << *bad;
      }));
  // The shots are seeded: their steps and top speed are exact.
  const std::map<std::string, std::pair<std::int64_t, double>> want = {
      {"single", {689264, 24.961231059922486}}, {"composite", {650110, 24.961231059922486}}};
  if (pinball_test::kExactFigures) {
    EXPECT_EQ(steps, want.at(GetParam()).first);
    EXPECT_DOUBLE_EQ(fastest, want.at(GetParam()).second);
  }
}

TEST_P(Stress, EnergyNeverGrowsWithoutGravityOrKickers) {
  TableSpec flat = t;
  flat.gravity = 0;
  for (auto& o : flat.obstacles) o.kick = 0;
  World still(flat, 1);
  const int kShots = 300;
  int bounces = 0;
  double e = 0;
  ASSERT_NO_FATAL_FAILURE(play(
      still, 0xe6e7, kShots, 2000,
      [&](Rng& rng) {
        still.place_ball(free_point(still, rng, 1e-3, Vec2(r, r), Vec2(t.width - r, t.height - r)),
                         random_velocity(rng, kMaxShotSpeed));
        e = 0.5 * still.ball_velocity().squaredNorm();
      },
      [&](int shot, int k, Rng&) {
        still.clear_contacts();
        still.step();
        bounces += static_cast<int>(still.contacts().size());
        const double e1 = 0.5 * still.ball_velocity().squaredNorm();
        // Rounding in the rotation of the outgoing direction may add a few ulps, never more.
        ASSERT_LE(e1, e * (1 + 1e-12) + 1e-15)
            << GetParam() << " shot " << shot << " step " << k << ": energy grew from " << e
            << " to " << e1 << " J/kg";
        e = e1;
      }));
  const std::map<std::string, int> want = {{"single", 2641}, {"composite", 2906}};
  if (pinball_test::kExactFigures) {
    EXPECT_EQ(bounces, want.at(GetParam()));  // seeded: exact
  }
  // Not a vacuous pass: the balls did bounce, several times each before they drained (about
  // 9 a shot on the paper's tables).
  EXPECT_GT(bounces, 3 * kShots);
}

TEST_P(Stress, FlippersNeverCrossOrHoldTheBallWhateverThePressTiming) {
  std::int64_t moves = 0;
  ASSERT_NO_FATAL_FAILURE(play(
      w, 0xf119, 1500, 600,
      [&](Rng& rng) {
        // Start near a flipper (within reach of its sweep), at any speed up to 25 m/s.
        const FlipperSpec& f = t.flippers[static_cast<std::size_t>(rng.below(2))];
        const double reach = f.length + f.base_radius + 2 * r;
        const Vec2 p0 =
            free_point(w, rng, 1e-4, f.pivot - Vec2(reach, reach), f.pivot + Vec2(reach, reach));
        w.place_ball(p0, random_velocity(rng, rng.uniform() < 0.5 ? 2.0 : kMaxShotSpeed));
        checker.restart();
      },
      [&](int ball, int k, Rng& rng) {
        // Random press / release timing: toggles on random steps, several in one step, presses
        // and releases back to back, holds of any length.
        const int toggles = rng.uniform() < 0.15 ? static_cast<int>(rng.below(4)) + 1 : 0;
        for (int i = 0; i < toggles && w.ball_in_play(); ++i) {
          const int side = static_cast<int>(rng.below(2));
          w.set_flipper(side, !w.flipper_up(side));
          ++moves;
          const auto bad = checker.check();
          ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ", a "
                            << (side == kLeft ? "left" : "right") << " flipper "
                            << (w.flipper_up(side) ? "press" : "release") << ": " << *bad;
        }
        w.step();
        const auto bad = checker.check();
        ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ": " << *bad;
      }));
  const std::map<std::string, std::int64_t> want = {{"single", 201150}, {"composite", 201777}};
  if (pinball_test::kExactFigures) {
    EXPECT_EQ(moves, want.at(GetParam()));  // seeded: exact
  }
}

INSTANTIATE_TEST_SUITE_P(Tables, Stress, ::testing::ValuesIn(testing_support::kShippedTables));

}  // namespace
}  // namespace pinball
