// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/world.hpp"

#include "pinball/core/hash.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_tables.hpp"
#include "pinball/physics/invariants.hpp"

namespace pinball {
namespace {

using testing_support::open_box;
using testing_support::shipped;
using testing_support::walled_box;

TEST(SweptCollision, FastBallNeverCrossesThinWall) {
  // A 1 mm wall across the middle of the box; a ball at 30 m/s from many angles and offsets
  // must stay on its own side (y > 0.5) for a whole second of bouncing.
  TableSpec t = walled_box(1.0);
  WallSpec mid;
  mid.points = {Vec2(0, 0.5), Vec2(1, 0.5)};
  mid.thickness = 0.001;
  mid.restitution = 1.0;
  t.walls.push_back(mid);
  World w(t, 1);
  const int mid_wall = static_cast<int>(t.walls.size()) - 1;
  for (int i = 0; i < 60; ++i) {
    const double ang = -kPi / 2 + (i - 30) * 0.05;  // mostly downward, into the wall
    w.place_ball(Vec2(0.1 + 0.013 * i, 0.52 + 0.003 * (i % 7)),
                 Vec2(std::cos(ang), std::sin(ang)) * 30.0);
    int hits = 0;  // bounces off the thin wall: the run did test it
    for (int s = 0; s < 1000; ++s) {
      w.clear_contacts();
      w.step();
      ASSERT_GT(w.ball_position().y(), 0.5 + 0.0005) << "run " << i << " step " << s;
      for (const Contact& c : w.contacts()) {
        const Body& b = w.bodies()[static_cast<std::size_t>(c.body)];
        hits += b.kind == Body::Kind::kWall && b.index == mid_wall;
      }
    }
    EXPECT_GE(hits, 1) << "run " << i << ": the ball never struck the thin wall";
  }
}

TEST(SweptCollision, BallInCornerBetweenTwoSegmentsLeavesIt) {
  // A 20-degree wedge opening to the right; the ball is fired into its point.
  TableSpec t = open_box();
  const Vec2 apex(0.2, 0.5);
  WallSpec w1, w2;
  w1.points = {apex, apex + Vec2(std::cos(0.17), std::sin(0.17)) * 0.6};
  w2.points = {apex, apex + Vec2(std::cos(-0.17), std::sin(-0.17)) * 0.6};
  w1.restitution = w2.restitution = 0.8;
  t.walls = {w1, w2};
  World w(t, 3);
  w.place_ball(Vec2(0.6, 0.5), Vec2(-5, 0.1));
  double min_x = 1;
  for (int s = 0; s < 2000; ++s) {
    w.step();
    min_x = std::min(min_x, w.ball_position().x());
    for (const Shape& sh : w.static_shapes()) {
      ASSERT_GE(signed_distance(w.ball_position(), sh), t.ball_radius - 1e-6) << "step " << s;
    }
  }
  EXPECT_LT(min_x, 0.35);                 // it went deep into the wedge...
  EXPECT_GT(w.ball_position().x(), 0.6);  // ...and came back out
  EXPECT_GT(w.ball_velocity().x(), 0.0);
  EXPECT_LT(w.capped_steps(), 5u);
}

TEST(SweptCollision, BouncesNeverAddEnergyWithoutKick) {
  // Random restitution <= 1, jitter on, no gravity: speed never grows, over thousands of hits.
  TableSpec t = walled_box(1.0, 0.002);
  t.jitter = deg_to_rad(3);
  t.rest_speed = 0;
  Rng rng(7);
  for (int k = 0; k < 12; ++k) {
    const Vec2 centre = Vec2(rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85));
    const double radius = rng.uniform(0.01, 0.05);
    t.obstacles.push_back(testing_support::make_obstacle(centre, radius, rng.uniform(0.3, 1.0)));
  }
  ArcSpec a = testing_support::make_arc(Vec2(0.5, 0.5), 0.45, 0.3, 2.5);
  a.restitution = 0.95;
  t.arcs.push_back(a);
  World w(t, 11);
  std::size_t bounces = 0;
  for (int trial = 0; trial < 20; ++trial) {
    w.place_ball(Vec2(0.5, 0.08), Vec2(rng.uniform(-8, 8), rng.uniform(1, 8)));
    double speed = w.ball_velocity().norm();
    for (int s = 0; s < 3000; ++s) {
      w.clear_contacts();
      w.step();
      bounces += w.contacts().size();
      const double now = w.ball_velocity().norm();
      ASSERT_LE(now, speed * (1 + 1e-12) + 1e-12) << "trial " << trial << " step " << s;
      speed = now;
    }
  }
  EXPECT_GT(bounces, 300u);
}

// Issue 28's soak (single table, seed 28, ball 5360): a ball sliding down the inside of the
// target's guard arc at 5.6 m/s, touching it, with 1.5e-7 m/s of its velocity away from the
// face, was found by no contact test and ended the step 0.4 mm inside the wall. The exact
// state, then the same kind of start all round the arc's inside: touching, fast along the face,
// a hair away from it or into it; one step never leaves the ball inside the arc.
TEST(SweptCollision, ABallSlidingAlongTheInsideOfAnArcNeverEndsInIt) {
  const TableSpec t = load_table(shipped("single"));
  {
    World w(t, 1);
    w.place_ball(Vec2(0.19850000153700659, 0.62001101923410262),
                 Vec2(-0.0015638698106415522, -5.6059118575160678));
    InvariantChecker c(w);
    w.step();
    const auto bad = c.check();
    EXPECT_FALSE(bad) << *bad;
  }
  const Shape* guard = nullptr;
  World probe(t, 1);
  for (const Shape& s : probe.static_shapes()) {
    if (s.kind == ShapeKind::kArc && s.radius < 0.1) guard = &s;
  }
  ASSERT_NE(guard, nullptr);
  const double rho = guard->radius - guard->half_thickness - t.ball_radius;
  Rng rng(28);
  int tried = 0;
  for (int k = 0; k < 4000; ++k) {
    const double a = guard->start + rng.uniform(0.05, 0.95) * guard->span;
    const Vec2 radial(std::cos(a), std::sin(a));
    // On the face, or a hair into it (up to 0.1 nm: as rounding leaves a ball that touches).
    const Vec2 p = guard->a + radial * (rho + rng.uniform(0, 1e-10));
    const double along = rng.uniform(0.5, 12.0) * (rng.uniform(0, 1) < 0.5 ? -1 : 1);
    const double away = rng.uniform(-1e-6, 1e-6);  // m/s, towards the centre when > 0
    World w(t, 1);
    bool free = true;
    for (const Shape& s : w.static_shapes()) {
      if (&s - &w.static_shapes()[0] != guard - &probe.static_shapes()[0]) {
        free = free && signed_distance(p, s) > t.ball_radius + 1e-3;
      }
    }
    if (!free) continue;
    ++tried;
    w.place_ball(p, perp(radial) * along - radial * away);
    InvariantChecker c(w);
    w.step();
    const auto bad = c.check();
    ASSERT_FALSE(bad) << "start " << k << " at " << rad_to_deg(a) << " deg, " << along
                      << " m/s along, " << away << " m/s away: " << *bad;
  }
  EXPECT_GT(tried, 1000);
}

// The single table's left flipper, for the flipper tests.
struct FlipperFixture : ::testing::Test {
  TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[kLeft];
  // A point on the flipper's upper flank at fraction u of its length, touching a ball there.
  Vec2 touching_above(double angle, double u) const {
    const Vec2 axis(std::cos(angle), std::sin(angle));
    const double rad = f.base_radius + (f.tip_radius - f.base_radius) * u;
    return f.pivot + axis * (f.length * u) + perp(axis) * (rad + t.ball_radius + 1e-6);
  }
};

TEST_F(FlipperFixture, BallRestingOnRaisedFlipperStaysPutWithoutJitter) {
  World w(t, 5);
  w.set_flipper(kLeft, true);
  w.place_ball(touching_above(f.up_angle, 0.6), Vec2(0, 0));
  for (int s = 0; s < 3000; ++s) w.step();  // rolls down into the crook and settles
  ASSERT_TRUE(w.ball_in_play());
  const Vec2 settled = w.ball_position();
  const auto rng_before = w.rng().state();
  w.clear_contacts();
  for (int s = 0; s < 3000; ++s) w.step();
  EXPECT_LT((w.ball_position() - settled).norm(), 1e-5);
  EXPECT_LT(w.ball_velocity().norm(), 2e-3);
  EXPECT_TRUE(w.contacts().empty()) << "resting contact must not bounce";
  EXPECT_EQ(w.rng().state(), rng_before) << "resting contact must draw no jitter";
  EXPECT_TRUE(w.ball_in_play());  // a held flipper is not a stuck ball
}

TEST_F(FlipperFixture, InstantFlipOfRestingBallSendsItUpTheTable) {
  World w(t, 9);
  w.place_ball(touching_above(f.rest_angle, 0.5), Vec2(0, 0));
  w.set_flipper(kLeft, true);
  const Vec2 v = w.ball_velocity();
  // omega 75 rad/s at ~3.9 cm from the pivot, restitution 0.5: about 3.8 m/s.
  EXPECT_GT(v.y(), 2.0);
  EXPECT_GT(v.norm(), 3.0);
  EXPECT_LT(v.norm(), 7.5);
  EXPECT_GE(flipper_distance(w.ball_position(), f.pivot, f.length, f.base_radius, f.tip_radius,
                             f.up_angle, nullptr),
            t.ball_radius - 1e-9);
  // The figure docs/architecture.md gives ("a ball resting at mid-flipper now flies off at
  // 6.2 m/s, 74 degrees above horizontal"), to the last bit: the physics is deterministic.
  EXPECT_DOUBLE_EQ(v.norm(), 6.2452096182627832);
  EXPECT_DOUBLE_EQ(rad_to_deg(std::atan2(v.y(), v.x())), 73.831278503622229);
}

TEST_F(FlipperFixture, BallNeverEndsInsideFlipperWhateverTheTiming) {
  Rng rng(21);
  World w(t, 21);
  int strikes = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    w.reset(static_cast<std::uint64_t>(trial));
    const double rho = rng.uniform(0.0, f.length + 0.03);
    const double ang = rng.uniform(f.rest_angle - 0.6, f.up_angle + 0.6);
    Vec2 p = f.pivot + rho * Vec2(std::cos(ang), std::sin(ang));
    if (flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius, f.rest_angle, nullptr) <
        t.ball_radius) {
      continue;  // start outside the rest pose
    }
    bool bad_start = false;
    for (const Shape& sh : w.static_shapes()) bad_start |= signed_distance(p, sh) < t.ball_radius;
    if (bad_start) continue;
    w.place_ball(p, Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3)));
    for (int s = 0; s < 200 && w.ball_in_play(); ++s) {
      if (rng.uniform() < 0.2) {
        w.clear_contacts();
        w.set_flipper(kLeft, !w.flipper_up(kLeft));
        strikes += static_cast<int>(w.contacts().size());
      }
      w.step();
      if (!w.ball_in_play()) break;
      const double d = flipper_distance(w.ball_position(), f.pivot, f.length, f.base_radius,
                                        f.tip_radius, w.flipper_angle(kLeft), nullptr);
      ASSERT_GE(d, t.ball_radius - 1e-6) << "trial " << trial << " step " << s;
    }
  }
  EXPECT_GT(strikes, 200);
}

TEST(World, DrainTimeoutAndStuckEndEveryBall) {
  TableSpec t = walled_box(0.5, 0, 1.0);
  {
    TableSpec d = open_box(1.0);
    d.drain_y = 0.1;
    World w(d, 1);
    w.place_ball(Vec2(0.5, 0.5), Vec2(0, 0));
    while (w.ball_in_play()) w.step();
    EXPECT_EQ(w.ball_end(), BallEnd::kDrained);
  }
  {
    TableSpec s = t;
    s.stuck_time = 1.0;
    World w(s, 1);
    w.place_ball(Vec2(0.5, 0.5), Vec2(0, 0));  // falls to the floor and lies there
    int steps = 0;
    while (w.ball_in_play() && steps < 100000) w.step(), ++steps;
    EXPECT_EQ(w.ball_end(), BallEnd::kStuck);
  }
  {
    TableSpec s = walled_box(1.0, 0, 0.0);
    s.max_ball_time = 2.0;
    World w(s, 1);
    w.place_ball(Vec2(0.5, 0.5), Vec2(1.3, 0.7));  // bounces forever in a lossless box
    int steps = 0;
    while (w.ball_in_play() && steps < 100000) w.step(), ++steps;
    EXPECT_EQ(w.ball_end(), BallEnd::kTimeout);
    EXPECT_NEAR(w.ball_time(), 2.0, 2e-3);
  }
}

// Runs the single table with scripted flipper inputs and returns the final state hash.
std::uint64_t scripted_run(std::uint64_t seed) {
  const TableSpec t = load_table(shipped("single"));
  World w(t, seed);
  Hasher h;
  for (int ball = 0; ball < 20; ++ball) {
    w.launch();
    for (int s = 0; s < 20000 && w.ball_in_play(); ++s) {
      if (s % 37 == 0) w.set_flipper(kLeft, true);
      if (s % 37 == 5) w.set_flipper(kLeft, false);
      if (s % 53 == 0) w.set_flipper(kRight, true);
      if (s % 53 == 30) w.set_flipper(kRight, false);
      w.step();
    }
    h.add(w.state_hash());
    w.remove_ball();
  }
  return h.value();
}

TEST(Determinism, SameSeedSameBitsDifferentSeedDifferentRun) {
  const std::uint64_t a = scripted_run(42);
  EXPECT_EQ(a, scripted_run(42));
  EXPECT_NE(a, scripted_run(43));
  // Golden value: pins the physics bit for bit. If you change the physics on purpose, update
  // it (and say so in the commit); if it changes by accident, something broke determinism.
  EXPECT_EQ(a, 0x34eb2822e14fbd4cull) << std::hex << "golden hash is now 0x" << a;
}

}  // namespace
}  // namespace pinball
