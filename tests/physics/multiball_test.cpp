// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Saucers, the kick and multiball (docs/physics.md, "Saucers" and "Multiball"), each through the
// World's public API, with the InvariantChecker watching every step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../test_tables.hpp"
#include "pinball/core/check.hpp"
#include "pinball/physics/invariants.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/physics/world.hpp"

namespace pinball::multiball_test {
namespace {

using testing_support::shipped;
using testing_support::shipped_text;
using testing_support::walled_box;

// Steps `w` n times under the checker; fails the test at the first violation.
::testing::AssertionResult run_checked(World& w, InvariantChecker& c, int n) {
  for (int s = 0; s < n && w.ball_in_play(); ++s) {
    w.step();
    if (auto bad = c.check()) return ::testing::AssertionFailure() << "step " << s << ": " << *bad;
  }
  return ::testing::AssertionSuccess();
}

// The walled box with gravity g and a saucer at (0.5, 0.3) kicking out straight up.
TableSpec saucer_box(double g = 1.11) {
  TableSpec t = walled_box(0.5, 0.0, g);
  SaucerSpec k;
  k.name = "scoop";
  k.centre = Vec2(0.5, 0.3);
  k.radius = 0.012;
  k.max_speed = 2.5;
  k.eject_angle = kPi / 2;
  k.eject_speed = 1.5;
  t.saucers.push_back(k);
  return t;
}

TEST(Saucer, ASlowBallIsHeldAtTheCentreUntilEjectedAndThenNotRecaptured) {
  World w(saucer_box(), 1);
  InvariantChecker c(w);
  w.place_ball(Vec2(0.5, 0.5), Vec2(0, -0.5));  // rolls down into it, well under max_speed
  c.restart();
  for (int s = 0; s < 2000 && !w.ball_held(0); ++s) {
    w.step();
    ASSERT_FALSE(c.check()) << *c.check();
  }
  ASSERT_TRUE(w.ball_held(0));
  EXPECT_TRUE(w.saucer_holding(0));
  EXPECT_EQ(w.ball_position(), Vec2(0.5, 0.3));
  EXPECT_EQ(w.ball_velocity(), Vec2(0, 0));
  ASSERT_EQ(w.saucers_entered().size(), 1u);
  EXPECT_EQ(w.saucers_entered()[0], 0);
  // Held: it stays put, in play, while its clock runs on past the stuck time.
  const double t0 = w.ball_time();
  w.clear_contacts();
  EXPECT_TRUE(w.saucers_entered().empty());
  for (int s = 0; s < 5000; ++s) w.step();
  EXPECT_TRUE(w.ball_in_play());
  EXPECT_EQ(w.ball_position(), Vec2(0.5, 0.3));
  EXPECT_NEAR(w.ball_time() - t0, 5.0, 1e-9);
  const auto inputs = w.energy_inputs();
  w.eject(0);
  EXPECT_FALSE(w.ball_held(0));
  EXPECT_EQ(w.energy_inputs(), inputs + 1);
  EXPECT_NEAR(w.ball_velocity().x(), 0.0, 1e-12);
  EXPECT_NEAR(w.ball_velocity().y(), 1.5, 1e-12);
  // It leaves: not captured again on its way out (it is slower than max_speed in the circle).
  EXPECT_TRUE(run_checked(w, c, 30));
  EXPECT_FALSE(w.ball_held(0));
  EXPECT_GT(w.ball_position().y(), 0.3 + 0.012);
  EXPECT_TRUE(w.saucers_entered().empty());
  // ... and caught again when it falls back in.
  EXPECT_TRUE(run_checked(w, c, 3000));
  EXPECT_TRUE(w.ball_held(0));
}

TEST(Saucer, AFastBallRollsOverIt) {
  World w(saucer_box(0.0), 1);
  w.place_ball(Vec2(0.5, 0.6), Vec2(0, -3.0));  // faster than max_speed 2.5
  for (int s = 0; s < 150; ++s) w.step();
  EXPECT_LT(w.ball_position().y(), 0.3 - 0.05);
  EXPECT_FALSE(w.ball_held(0));
  EXPECT_TRUE(w.saucers_entered().empty());
}

TEST(Saucer, EjectWithNoBallHeldDoesNothingAndABadIndexIsAnError) {
  World w(saucer_box(), 1);
  w.place_ball(Vec2(0.2, 0.8), Vec2(0, 0));
  const World::State before = w.snapshot();
  w.eject(0);
  EXPECT_EQ(w.snapshot(), before);
  EXPECT_THROW(w.eject(1), UserError);
}

TEST(Saucer, TheLoaderReadsItAndNamesTheLineOfABadValue) {
  std::string text = shipped_text("arcade");
  const std::string good =
      "\n[[saucer]]\nname = \"scoop\"\ncentre = [0.25, 0.80]\nradius = 0.015\nmax_speed = 2.0\n"
      "eject_deg = 200\neject_speed = 1.2\n";
  const TableSpec t = parse_table(text + good, "saucer.toml");
  const std::size_t shipped_saucers = load_table(shipped("arcade")).saucers.size();
  ASSERT_EQ(t.saucers.size(), shipped_saucers + 1);
  const SaucerSpec& k = t.saucers.back();
  EXPECT_EQ(k.name, "scoop");
  EXPECT_EQ(k.centre, Vec2(0.25, 0.80));
  EXPECT_DOUBLE_EQ(k.radius, 0.015);
  EXPECT_DOUBLE_EQ(k.max_speed, 2.0);
  EXPECT_DOUBLE_EQ(k.eject_angle, deg_to_rad(200));
  EXPECT_DOUBLE_EQ(k.eject_speed, 1.2);
  EXPECT_NE(t.fingerprint(), load_table(shipped("arcade")).fingerprint());
  // A negative kick-out speed: refused at its line and column.
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  try {
    parse_table(text + "\n[[saucer]]\ncentre = [0.25, 0.80]\neject_speed = -1\n", "bad.toml");
    FAIL() << "a negative eject_speed was accepted";
  } catch (const TableError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:" + std::to_string(lines + 4) + ":"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("eject_speed"), std::string::npos) << e.what();
  }
  // No eject_speed at all: it is required.
  EXPECT_THROW(parse_table(text + "\n[[saucer]]\ncentre = [0.25, 0.80]\n", "bad.toml"), TableError);
  // The ball held at the centre would lie inside a wall: the table check refuses it.
  try {
    parse_table(text + "\n[[saucer]]\ncentre = [0.005, 0.80]\neject_speed = 1\n", "wall.toml");
    FAIL() << "a saucer in the side wall was accepted";
  } catch (const TableError& e) {
    EXPECT_NE(std::string(e.what()).find("a ball held there would be"), std::string::npos)
        << e.what();
  }
}

TEST(Kick, SetsTheBallsVelocityAndCountsAsAnEnergyInput) {
  World w(walled_box(0.5, 0.0, 1.11), 1);
  w.place_ball(Vec2(0.5, 0.5), Vec2(0.1, 0));
  const auto inputs = w.energy_inputs();
  const double supplied = w.energy_supplied();
  w.kick(0, Vec2(0, 3));
  EXPECT_EQ(w.ball_velocity(), Vec2(0, 3));
  EXPECT_EQ(w.energy_inputs(), inputs + 1);
  EXPECT_NEAR(w.energy_supplied() - supplied, 0.5 * (9.0 - 0.01), 1e-12);
  EXPECT_THROW(w.kick(1, Vec2(0, 1)), UserError);
}

TEST(Multiball, AddedBallsAreCountedAndTheOneBallApiIsBallZero) {
  World w(walled_box(0.5, 0.0, 1.11), 1);
  w.place_ball(Vec2(0.3, 0.5), Vec2(0, 0));
  EXPECT_EQ(w.ball_count(), 1);
  w.add_ball_at(Vec2(0.6, 0.5), Vec2(0.5, 0));
  w.add_ball_at(Vec2(0.7, 0.7), Vec2(0, 0));
  ASSERT_EQ(w.ball_count(), 3);
  EXPECT_EQ(w.ball_position(), w.ball_position(0));
  EXPECT_EQ(w.ball_position(1), Vec2(0.6, 0.5));
  EXPECT_EQ(w.ball_velocity(1), Vec2(0.5, 0));
  EXPECT_THROW(w.add_ball_at(Vec2(0.61, 0.5), Vec2(0, 0)), UserError);  // overlaps ball 1
  w.add_ball_at(Vec2(0.2, 0.2), Vec2(0, 0));
  EXPECT_EQ(w.ball_count(), kMaxBalls);
  EXPECT_THROW(w.add_ball_at(Vec2(0.9, 0.9), Vec2(0, 0)), UserError);
  EXPECT_FALSE(w.add_ball());
  // place_ball starts over with one ball.
  w.place_ball(Vec2(0.5, 0.5), Vec2(0, 0));
  EXPECT_EQ(w.ball_count(), 1);
}

TEST(Multiball, AddBallFeedsFromTheLauncherOnlyWhenTheLaneIsClear) {
  const TableSpec t = load_table(shipped("arcade"));
  World w(t, 3);
  w.launch();
  EXPECT_FALSE(w.add_ball());  // the first ball still sits on the launcher
  for (int s = 0; s < 200; ++s) w.step();
  ASSERT_TRUE(w.ball_in_play());
  const auto rng_before = w.snapshot().rng;
  EXPECT_TRUE(w.add_ball());
  EXPECT_EQ(w.ball_count(), 2);
  EXPECT_NE(w.snapshot().rng, rng_before);  // the launch's random factor was drawn
  EXPECT_EQ(w.ball_position(1), t.launcher.position);
  EXPECT_GT(w.ball_velocity(1).norm(), 0.5 * t.launcher.speed);
}

TEST(Multiball, HeadOnEqualBallsSwapVelocitiesAndTheContactIsABallContact) {
  TableSpec t = walled_box(1.0, 0.0, 0.0);
  t.ball_restitution = 1.0;
  World w(t, 1);
  InvariantChecker c(w);
  w.place_ball(Vec2(0.3, 0.5), Vec2(1, 0));
  w.add_ball_at(Vec2(0.7, 0.5), Vec2(-1, 0));
  c.restart();
  for (int s = 0; s < 300 && w.ball_contacts().empty(); ++s) {
    w.step();
    ASSERT_FALSE(c.check()) << *c.check();
  }
  ASSERT_EQ(w.ball_contacts().size(), 1u);
  EXPECT_EQ(w.ball_contacts()[0].body, -1);
  EXPECT_NEAR(w.ball_contacts()[0].normal_speed, 2.0, 1e-9);
  EXPECT_NEAR(w.ball_contacts()[0].point.x(), 0.5, 1e-3);
  EXPECT_TRUE(w.contacts().empty());  // no table body was struck
  EXPECT_NEAR(w.ball_velocity(0).x(), -1.0, 1e-9);
  EXPECT_NEAR(w.ball_velocity(1).x(), 1.0, 1e-9);
  EXPECT_GE((w.ball_position(0) - w.ball_position(1)).norm(), 2 * t.ball_radius - 1e-9);
  w.clear_contacts();
  EXPECT_TRUE(w.ball_contacts().empty());
}

TEST(Multiball, AGlancingBlowKeepsMomentumAndLosesEnergyByTheRestitution) {
  TableSpec t = walled_box(1.0, 0.0, 0.0);
  t.ball_restitution = 0.9;
  World w(t, 1);
  w.place_ball(Vec2(0.3, 0.5), Vec2(2, 0));
  w.add_ball_at(Vec2(0.6, 0.51), Vec2(0, 0));
  for (int s = 0; s < 300 && w.ball_contacts().empty(); ++s) w.step();
  ASSERT_EQ(w.ball_contacts().size(), 1u);
  const Vec2 p = w.ball_velocity(0) + w.ball_velocity(1);
  EXPECT_NEAR(p.x(), 2.0, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  const double e = 0.5 * (w.ball_velocity(0).squaredNorm() + w.ball_velocity(1).squaredNorm());
  EXPECT_LT(e, 2.0);
  EXPECT_GT(e, 1.5);
}

TEST(Multiball, HighSpeedHeadOnNeverCrossesOrOverlaps) {
  // Two balls at 40 m/s each, straight at each other and at many offsets, in a jittered box.
  TableSpec t = walled_box(0.9, 0.0, 1.11);
  t.jitter = deg_to_rad(1.0);
  for (int run = 0; run < 30; ++run) {
    World w(t, static_cast<std::uint64_t>(run));
    InvariantChecker c(w);
    const double off = 0.001 * (run - 15);
    w.place_ball(Vec2(0.2, 0.5), Vec2(40, 0));
    w.add_ball_at(Vec2(0.8, 0.5 + off), Vec2(-40, 0));
    c.restart();
    ASSERT_TRUE(run_checked(w, c, 2000)) << "run " << run;
    EXPECT_EQ(w.ball_count(), 2);
  }
}

TEST(Multiball, ABallRestingOnABallStaysOnItWithNoOverlap) {
  // Ball B on the floor of the box; ball A dropped onto it from above: they come to rest, A
  // beside or on B, never in it; energy never grows (the checker).
  TableSpec t = walled_box(0.3, 0.0, 1.11);
  World w(t, 2);
  InvariantChecker c(w);
  const double r = t.ball_radius;
  w.place_ball(Vec2(0.5, r + 1e-6), Vec2(0, 0));
  w.add_ball_at(Vec2(0.5 + 0.2 * r, 0.2), Vec2(0, 0));
  c.restart();
  ASSERT_TRUE(run_checked(w, c, 8000));
  EXPECT_EQ(w.ball_count(), 2);
  EXPECT_GE((w.ball_position(0) - w.ball_position(1)).norm(), 2 * r - 1e-6);
  EXPECT_LT(w.ball_velocity(1).norm(), 0.05);
}

TEST(Multiball, ThreeBallsInTheShooterLaneStackWithoutOverlap) {
  const TableSpec t = load_table(shipped("arcade"));
  World w(t, 4);
  InvariantChecker c(w);
  const Vec2 l = t.launcher.position;
  const double r = t.ball_radius;
  w.place_ball(l, Vec2(0, 0));
  w.add_ball_at(l + Vec2(0, 2.2 * r), Vec2(0, -0.3));
  w.add_ball_at(l + Vec2(0, 4.4 * r), Vec2(0, -0.6));
  c.restart();
  ASSERT_TRUE(run_checked(w, c, 3000));
  ASSERT_EQ(w.ball_count(), 3);
  EXPECT_FALSE(w.add_ball());  // the lane is full: the trough waits
  // They lie one above the other in the lane, touching.
  for (int i = 0; i + 1 < 3; ++i) {
    EXPECT_NEAR((w.ball_position(i) - w.ball_position(i + 1)).norm(), 2 * r, 1e-3) << i;
  }
  // Launched from there (the bottom ball given the launch speed), all three leave the lane.
  w.kick(0, Vec2(0, t.launcher.speed));
  ASSERT_TRUE(run_checked(w, c, 3000));
}

TEST(Multiball, AFlipperStrikesEveryBallInItsSweep) {
  const TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[kLeft];
  World w(t, 5);
  InvariantChecker c(w);
  const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
  const Vec2 up(-axis.y(), axis.x());
  const double r = t.ball_radius;
  // Two balls lying on the flipper at rest, one near the pivot and one near the tip.
  w.place_ball(f.pivot + axis * (0.3 * f.length) + up * (f.base_radius + r + 1e-4), Vec2(0, 0));
  w.add_ball_at(f.pivot + axis * (0.85 * f.length) + up * (f.tip_radius + r + 1e-4), Vec2(0, 0));
  c.restart();
  w.set_flipper(kLeft, true);
  ASSERT_FALSE(c.check()) << *c.check();
  EXPECT_GT(w.ball_velocity(0).y(), 0.5);
  EXPECT_GT(w.ball_velocity(1).y(), 0.5);
  EXPECT_EQ(w.flipper_angle(kLeft), f.up_angle);
  ASSERT_TRUE(run_checked(w, c, 2000));
}

TEST(Multiball, ABallPinnedBetweenAFlipperAndAnotherBallNeverEndsInEither) {
  // Ball A on the left flipper's tip, ball B pressed on it from above, against the left guide:
  // the press may stop short against A, but no ball ends inside the flipper or another ball.
  const TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[kLeft];
  const double r = t.ball_radius;
  for (int k = 0; k < 12; ++k) {
    World w(t, static_cast<std::uint64_t>(k));
    InvariantChecker c(w);
    const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
    const Vec2 up(-axis.y(), axis.x());
    const Vec2 a = f.pivot + axis * (0.4 + 0.05 * k) * f.length +
                   up * (std::max(f.base_radius, f.tip_radius) + r + 1e-4);
    w.place_ball(a, Vec2(0, 0));
    const double ang = kPi / 2 + 0.1 * (k - 6);
    w.add_ball_at(a + Vec2(std::cos(ang), std::sin(ang)) * (2 * r + 1e-6), Vec2(0, -0.5));
    c.restart();
    ASSERT_TRUE(run_checked(w, c, 5)) << k;
    w.set_flipper(kLeft, true);
    ASSERT_FALSE(c.check()) << k << ": " << *c.check();
    ASSERT_TRUE(run_checked(w, c, 300)) << k;
    w.set_flipper(kLeft, false);
    ASSERT_FALSE(c.check()) << k << ": " << *c.check();
  }
}

TEST(Multiball, AFlipperPinningABallAgainstAHeldBallStopsShortAgainstIt) {
  // A saucer (made in code: the table check would refuse one so near a flipper) holds a ball
  // just above the left flipper's sweep; ball A lies on the flipper beneath it. The press
  // strikes A into the held ball, which cannot move; the flipper stops short, and neither ball
  // ends inside the flipper or the other (the checker, which also asks that the flipper
  // stopped only against a pinned or held ball).
  TableSpec t = load_table(shipped("single"));
  const FlipperSpec f = t.flippers[kLeft];
  const double r = t.ball_radius;
  const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
  const Vec2 up(-axis.y(), axis.x());
  const Vec2 a = f.pivot + axis * (0.6 * f.length) + up * (f.base_radius + r + 1e-4);
  SaucerSpec k;
  k.centre = a + up * (2 * r + 0.006);
  k.eject_speed = 1;
  t.saucers.push_back(k);
  World w(t, 13);
  InvariantChecker c(w);
  w.place_ball(k.centre, Vec2(0, 0));
  w.step();
  ASSERT_TRUE(w.ball_held(0));
  w.add_ball_at(a, Vec2(0, 0));
  c.restart();
  w.set_flipper(kLeft, true);
  ASSERT_FALSE(c.check()) << *c.check();
  // Stopped short: against ball A pinned under the held ball, or against the held ball itself
  // once A was struck clear (the held ball lies in the sweep).
  EXPECT_NE(w.flipper_angle(kLeft), f.up_angle);
  EXPECT_TRUE(w.ball_held(0));
  ASSERT_TRUE(run_checked(w, c, 500));
  w.set_flipper(kLeft, false);
  ASSERT_FALSE(c.check()) << *c.check();
  ASSERT_TRUE(run_checked(w, c, 500));
}

TEST(Multiball, ABallHeldInASaucerStaysWhenAnotherHitsIt) {
  TableSpec t = saucer_box();
  World w(t, 6);
  InvariantChecker c(w);
  w.place_ball(Vec2(0.5, 0.32), Vec2(0, -0.1));
  for (int s = 0; s < 500 && !w.ball_held(0); ++s) w.step();
  ASSERT_TRUE(w.ball_held(0));
  w.add_ball_at(Vec2(0.5, 0.8), Vec2(0, -4));  // straight down onto the held ball
  c.restart();
  for (int s = 0; s < 400; ++s) {
    w.step();
    ASSERT_FALSE(c.check()) << s << ": " << *c.check();
  }
  EXPECT_FALSE(w.ball_contacts().empty());
  EXPECT_TRUE(w.ball_held(0));
  EXPECT_EQ(w.ball_position(0), Vec2(0.5, 0.3));
  EXPECT_EQ(w.ball_velocity(0), Vec2(0, 0));
  // The saucer holds one ball: the other may come to rest beside it but is not captured.
  EXPECT_FALSE(w.ball_held(1));
}

TEST(Multiball, ALostBallIsCountedAndOnlyTheLastEndsTheBall) {
  const TableSpec t = load_table(shipped("single"));
  World w(t, 7);
  InvariantChecker c(w);
  // Ball 0 straight down the middle into the drain; ball 1 high up on the table.
  w.place_ball(Vec2(0.5 * t.width, t.drain_y + 0.05), Vec2(0, -2));
  w.add_ball_at(Vec2(0.5 * t.width, 0.8 * t.height), Vec2(0.3, 0));
  c.restart();
  const Vec2 second = w.ball_position(1);
  for (int s = 0; s < 200 && w.balls_lost() == 0; ++s) {
    w.step();
    ASSERT_FALSE(c.check()) << *c.check();
  }
  ASSERT_EQ(w.balls_lost(), 1);
  EXPECT_EQ(w.lost_balls()[0], BallEnd::kDrained);
  EXPECT_TRUE(w.ball_in_play());
  EXPECT_EQ(w.ball_end(), BallEnd::kInPlay);
  EXPECT_EQ(w.ball_count(), 1);
  EXPECT_LT((w.ball_position() - second).norm(), 0.1);  // the high ball is ball 0 now
  w.clear_contacts();
  EXPECT_EQ(w.balls_lost(), 0);
  for (int s = 0; s < 200000 && w.ball_in_play(); ++s) {
    w.step();
    ASSERT_FALSE(c.check()) << *c.check();
  }
  EXPECT_NE(w.ball_end(), BallEnd::kInPlay);
  EXPECT_EQ(w.balls_lost(), 0);  // the last ball's end is ball_end(), not a lost ball
}

TEST(Multiball, AStuckExtraBallIsTakenOffAsLost) {
  TableSpec t = walled_box(0.3, 0.0, 1.11);
  t.stuck_time = 1.0;
  World w(t, 8);
  const double r = t.ball_radius;
  w.place_ball(Vec2(0.3, 0.6), Vec2(0, 0));
  w.add_ball_at(Vec2(0.7, r + 1e-6), Vec2(0, 0));  // lies on the floor and never moves
  // Ball 0 falls and also lies still after a while: whichever sticks first is lost, the other
  // then ends the ball as stuck.
  for (int s = 0; s < 5000 && w.ball_in_play(); ++s) w.step();
  EXPECT_EQ(w.ball_end(), BallEnd::kStuck);
  ASSERT_EQ(w.balls_lost(), 1);
  EXPECT_EQ(w.lost_balls()[0], BallEnd::kStuck);
}

TEST(Multiball, NudgeMovesEveryMovingBallButNotAHeldOne) {
  World w(saucer_box(), 9);
  w.place_ball(Vec2(0.5, 0.32), Vec2(0, -0.1));
  for (int s = 0; s < 500 && !w.ball_held(0); ++s) w.step();
  ASSERT_TRUE(w.ball_held(0));
  w.add_ball_at(Vec2(0.2, 0.6), Vec2(0, 0));
  w.add_ball_at(Vec2(0.8, 0.6), Vec2(0.1, 0));
  w.nudge(Vec2(0.3, 0));
  EXPECT_EQ(w.ball_velocity(0), Vec2(0, 0));
  EXPECT_NEAR(w.ball_velocity(1).x(), 0.3, 1e-12);
  EXPECT_NEAR(w.ball_velocity(2).x(), 0.4, 1e-12);
  w.kick(0, Vec2(0, 5));  // a held ball is not kicked
  EXPECT_EQ(w.ball_velocity(0), Vec2(0, 0));
}

TEST(Multiball, ASnapshotHoldsEveryBallAndARestoredRunContinuesBitForBit) {
  const TableSpec t = load_table(shipped("arcade"));
  World a(t, 10);
  a.launch();
  for (int s = 0; s < 400; ++s) a.step();
  ASSERT_TRUE(a.add_ball());
  for (int s = 0; s < 300; ++s) a.step();
  ASSERT_EQ(a.ball_count(), 2);
  const World::State snap = a.snapshot();
  const std::uint64_t hash = a.state_hash();
  World b(t, 99);
  b.restore(snap);
  EXPECT_EQ(b.state_hash(), hash);
  EXPECT_EQ(b.ball_count(), 2);
  for (int s = 0; s < 3000; ++s) {
    const bool flip = (s / 150) % 2 == 1;
    a.set_flipper(kLeft, flip), b.set_flipper(kLeft, flip);
    a.set_flipper(kRight, !flip), b.set_flipper(kRight, !flip);
    a.step();
    b.step();
    ASSERT_EQ(a.snapshot(), b.snapshot()) << "step " << s;
  }
  // Another ball elsewhere is another state.
  World d(t, 10);
  d.restore(snap);
  World::State moved = snap;
  moved.others[0].p.x() += 1e-9;
  d.restore(moved);
  EXPECT_NE(d.state_hash(), hash);
}

// The soak's "flipper through a second ball" reports on the hostile tables (docs/reliability.md,
// "Multiball on the hostile tables"), made minimal: the left flipper is released while ball 1
// stands just above it (the release sweeps away from it: no touch, so ball 1's last logged
// point still has the flipper up), and in the next step ball 1 moves fast into the room the
// flipper left. The checker took that move as made with the flipper up, where the ball would
// have gone through it; the World made it with the flipper down, clear of it.
struct ReleasedUnderABall {
  TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[kLeft];
  const double r = t.ball_radius;
  World w{t, 21};
  Vec2 ball1;
  ReleasedUnderABall() {
    w.set_flipper(kLeft, true);  // no ball in play: it stands up at once
    const Vec2 axis(std::cos(f.up_angle), std::sin(f.up_angle));
    const Vec2 n(-axis.y(), axis.x());  // out of the up flipper's upper side
    const Vec2 q = f.pivot + axis * (0.6 * f.length) + n * (r + 0.02);
    const double d =
        flipper_distance(q, f.pivot, f.length, f.base_radius, f.tip_radius, f.up_angle, nullptr);
    ball1 = q - n * (d - (r + 1e-3));  // 1 mm above the up flipper
    w.place_ball(Vec2(0.1, 0.6), Vec2(0, 0));
    w.add_ball_at(ball1, -n * 9.0);  // 9 mm a step into where the up flipper stands
  }
  double from_up_flipper(const Vec2& p) const {
    return flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius, f.up_angle, nullptr);
  }
};

TEST(Multiball, ABallMovingIntoTheRoomAReleasedFlipperLeftIsNoViolation) {
  ReleasedUnderABall s;
  InvariantChecker c(s.w);
  s.w.set_flipper(kLeft, false);
  const auto released = c.check();
  ASSERT_FALSE(released) << *released;
  ASSERT_EQ(s.w.flipper_angle(kLeft), s.f.rest_angle);
  EXPECT_EQ(s.w.ball_position(1), s.ball1);  // the release never touched it
  s.w.step();
  // Ball 1 now lies deep in where the flipper stood up (the old report: more than half a radius
  // into it), and the move is legal: the flipper was down when it was made.
  EXPECT_LT(s.from_up_flipper(s.w.ball_position(1)), 0.5 * s.r);
  const auto stepped = c.check();
  EXPECT_FALSE(stepped) << *stepped;
  EXPECT_TRUE(run_checked(s.w, c, 500));
}

TEST(Multiball, TheCheckerSeesAPathThroughAFlipperThatTurnedWhileTheBallStood) {
  // The negative control of the test above: after the release, ball 1 is moved by hand (a
  // restore logs no path) to below the flipper at rest and stepped: its path from where it
  // stood, above the flipper, goes through the flipper as it stands now, and the checker says so.
  ReleasedUnderABall s;
  InvariantChecker c(s.w);
  s.w.set_flipper(kLeft, false);
  const auto released = c.check();
  ASSERT_FALSE(released) << *released;
  World::State st = s.w.snapshot();
  const Vec2 axis(std::cos(s.f.rest_angle), std::sin(s.f.rest_angle));
  st.others[0].p = s.f.pivot + axis * (0.6 * s.f.length) - Vec2(-axis.y(), axis.x()) * (2 * s.r);
  st.others[0].v = Vec2(0, 0);
  s.w.restore(st);
  s.w.step();
  const auto bad = c.check();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("went through the left flipper"), std::string::npos) << *bad;
}

TEST(Multiball, TheCheckerSeesTwoBallsOverlapping) {
  // The negative control: a state with the two balls 1 mm inside each other (made by hand;
  // the World never makes one) is reported.
  TableSpec t = walled_box(0.5, 0.0, 0.0);
  World w(t, 11);
  w.place_ball(Vec2(0.3, 0.5), Vec2(0, 0));
  w.add_ball_at(Vec2(0.6, 0.5), Vec2(0, 0));
  World::State s = w.snapshot();
  s.others[0].p = Vec2(0.3 + 2 * t.ball_radius - 0.001, 0.5);
  w.restore(s);
  InvariantChecker c(w);
  const auto bad = c.check();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("overlap"), std::string::npos) << *bad;
}

TEST(Multiball, TheCheckerSeesABallPathThroughAnotherBall) {
  // The negative control: ball 0 moved by hand (a restore, which logs no path) to the far side
  // of ball 1, then stepped: the path the checker sees runs from where ball 0 was through
  // ball 1, and it says so.
  TableSpec t = walled_box(0.5, 0.0, 0.0);
  World w(t, 12);
  w.place_ball(Vec2(0.3, 0.5), Vec2(0, 0));
  w.add_ball_at(Vec2(0.6, 0.5), Vec2(0, 0));
  InvariantChecker c(w);
  World::State s = w.snapshot();
  s.p = Vec2(0.9, 0.5);
  w.restore(s);
  w.step();
  const auto bad = c.check();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("went through ball 1"), std::string::npos) << *bad;
}

}  // namespace
}  // namespace pinball::multiball_test
