// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// No crossing, ever: the checker sees a path through anything, the flipper cases and the arc
// cases that used to cross no longer do, the exact first touch of a sweep, energy at coarse
// steps, and the hostile tables in tests/physics/hostile/ played with every step checked.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "../sanitized.hpp"
#include "../test_tables.hpp"
#include "physics/scene.hpp"
#include "pinball/physics/invariants.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

PathPoint at(const World& w, Vec2 p) {
  return PathPoint{p, {w.flipper_angle(0), w.flipper_angle(1)}, false};
}

TEST(InvariantChecker, SeesAPathThroughAWallAnArcAnObstacleAGateAndAFlipper) {
  TableSpec t = testing_support::walled_box();
  WallSpec inner;
  inner.points = {Vec2(0.2, 0.5), Vec2(0.8, 0.5)};
  WallSpec gate;
  gate.points = {Vec2(0.2, 0.3), Vec2(0.8, 0.3)};
  gate.one_way = true;  // stops a ball on its left (above it), lets one from below through
  t.walls.push_back(inner);
  t.walls.push_back(gate);
  ArcSpec arc = testing_support::make_arc(Vec2(0.5, 0.75), 0.1, 0, kPi);  // the upper half
  arc.thickness = 0.006;
  t.arcs.push_back(arc);
  t.obstacles.push_back(testing_support::make_obstacle(Vec2(0.15, 0.8), 0.01));
  World w(t, 1);
  InvariantChecker c(w);
  // Through each of them.
  EXPECT_TRUE(c.check_piece(at(w, {0.5, 0.52}), at(w, {0.5, 0.48})));      // the wall
  EXPECT_TRUE(c.check_piece(at(w, {0.5, 0.84}), at(w, {0.5, 0.87})));      // the arc
  EXPECT_TRUE(c.check_piece(at(w, {0.12, 0.805}), at(w, {0.18, 0.805})));  // the post
  EXPECT_TRUE(c.check_piece(at(w, {0.5, 0.32}), at(w, {0.5, 0.28})));      // the gate's front
  // Not through: a chord beside the wall, past its end, under the arc's open half, a gate
  // passed from behind.
  EXPECT_FALSE(c.check_piece(at(w, {0.4, 0.52}), at(w, {0.6, 0.52})));
  EXPECT_FALSE(c.check_piece(at(w, {0.9, 0.52}), at(w, {0.9, 0.48})));
  EXPECT_FALSE(c.check_piece(at(w, {0.5, 0.66}), at(w, {0.5, 0.6})));
  EXPECT_FALSE(c.check_piece(at(w, {0.5, 0.28}), at(w, {0.5, 0.32})));
  // A flipper: a path across it, and a flipper turned through a standing ball.
  const FlipperSpec& f = t.flippers[kLeft];
  const Vec2 mid = f.pivot + Vec2(std::cos(f.rest_angle), std::sin(f.rest_angle)) * 0.005;
  EXPECT_TRUE(c.check_piece(at(w, mid + Vec2(0, 0.003)), at(w, mid - Vec2(0, 0.003))));
  PathPoint a = at(w, f.pivot + Vec2(0.006, 0.0025));
  PathPoint b = a;
  b.angle[kLeft] = f.up_angle;
  EXPECT_TRUE(c.check_piece(a, b));
  b.p = a.p = f.pivot + Vec2(0.0, -0.02);  // far below the sweep: fine
  EXPECT_FALSE(c.check_piece(a, b));
}

// The two balls of `pinball eval --agent flail --table single --seed 1` (balls 526 and 1071)
// that went through a raised flipper: the ball touches the flipper's base circle moving away
// from it when the flipper is pressed. Before the fix the struck-ball flight ignored that
// flipper and carried the ball 44 to 48 mm straight through it.
void press_at_the_root(int side, Vec2 near, Vec2 v) {
  const TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
  World w(t, 1);
  const Vec2 dir = (near - f.pivot).normalized();
  w.place_ball(f.pivot + dir * (f.base_radius + t.ball_radius + 1e-9), v);
  InvariantChecker c(w);
  w.set_flipper(side, true);
  const auto bad = c.check();
  EXPECT_FALSE(bad) << *bad;
  EXPECT_NEAR(w.flipper_angle(side), f.up_angle, 1e-12);
  // Where it went: above the raised flipper (it was in the sweep), never under it.
  const Vec2 axis(std::cos(f.up_angle), std::sin(f.up_angle));
  const double side_of = cross(axis, w.ball_position() - f.pivot) * (side == kLeft ? 1 : -1);
  EXPECT_GT(side_of, 0) << "the ball ended under the raised flipper at (" << w.ball_position().x()
                        << ", " << w.ball_position().y() << ")";
  // And the game goes on cleanly.
  for (int k = 0; k < 2000 && w.ball_in_play(); ++k) {
    w.step();
    const auto bad2 = c.check();
    ASSERT_FALSE(bad2) << "step " << k << ": " << *bad2;
  }
}

TEST(FlipperPress, BallMovingOffTheRightRootIsStruckNotPassedThrough) {
  press_at_the_root(kRight, Vec2(0.3246, 0.1799), Vec2(-3.09, -1.52));
}

TEST(FlipperPress, BallMovingOffTheLeftRootIsStruckNotPassedThrough) {
  press_at_the_root(kLeft, Vec2(0.1583, 0.1756), Vec2(3.08, -1.65));
}

// The first touch is exact: against a dense scan of the sweep (0.001 degree), for random balls
// and flippers, it is never later than the scan's first contact and the gap there is zero.
TEST(FlipperPress, FirstTouchIsExactNotSampled) {
  Rng rng(7);
  int touched = 0;
  const int kCases = pinball_test::cases(3000);
  for (int i = 0; i < kCases; ++i) {
    const Vec2 pivot(0, 0);
    const double length = rng.uniform(0.02, 0.45);
    const double r1 = rng.uniform(0.002, 0.015), r2 = rng.uniform(0.0001, std::min(r1, 0.01));
    const double r = rng.uniform(0.001, 0.03);
    const double from = rng.uniform(-kPi, kPi);
    const double sweep = rng.uniform(0.05, 2.5) * (rng.uniform() < 0.5 ? -1 : 1);
    const Vec2 p = Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)) * (length + r);
    if (flipper_distance(p, pivot, length, r1, r2, from, nullptr) - r <= 1e-6) continue;
    const auto got = flipper_first_touch(p, r, pivot, length, r1, r2, from, from + sweep);
    std::optional<double> scan;
    const int n = static_cast<int>(std::abs(sweep) / deg_to_rad(0.001));
    for (int k = 1; k <= n; ++k) {
      const double a = from + sweep * k / n;
      if (flipper_distance(p, pivot, length, r1, r2, a, nullptr) - r <= 0) {
        scan = a;
        break;
      }
    }
    ASSERT_EQ(got.has_value(), scan.has_value()) << "case " << i;
    if (!got) continue;
    ++touched;
    EXPECT_LE((*got - from) / sweep, (*scan - from) / sweep + 1e-12) << "case " << i;
    EXPECT_NEAR(flipper_distance(p, pivot, length, r1, r2, *got, nullptr) - r, 0, 1e-9)
        << "case " << i;
  }
  EXPECT_GT(touched, kCases / 10);
}

// A long thin flipper (45 cm, 0.1 mm tip) and a 1 mm ball: a 1-degree sampled sweep stepped over
// the ball near the tip (the tip moves 7.9 mm between samples).
TEST(FlipperPress, LongThinFlipperMeetsATinyBallNearItsTip) {
  const TableSpec t = load_table(std::string(PINBALL_HOSTILE_DIR) + "/long-flipper.toml");
  const FlipperSpec& f = t.flippers[kLeft];
  World w(t, 1);
  const double mid = 0.5 * (f.rest_angle + f.up_angle) + 0.0031;
  w.place_ball(f.pivot + Vec2(std::cos(mid), std::sin(mid)) * (f.length - 0.001), Vec2(0, 0));
  InvariantChecker c(w);
  w.clear_contacts();
  w.set_flipper(kLeft, true);
  EXPECT_FALSE(c.check());
  EXPECT_EQ(w.contacts().size() > 0, true) << "the flipper swept through the ball";
}

// A ball sliding fast round the inside of the top arc stays inside it, whatever the chord.
TEST(ArcSlide, FastBallsOnTheInsideOfTheTopArcNeverLeave) {
  for (const char* name : {"tiny-ball-fast", "coarse-step"}) {
    const TableSpec t = load_table(std::string(PINBALL_HOSTILE_DIR) + "/" + name + ".toml");
    World w(t, 1);
    InvariantChecker c(w);
    int escaped = 0;
    for (int ball = 0; ball < 300; ++ball) {
      w.reset(derive_seed(11, static_cast<std::uint64_t>(ball)));
      w.launch();
      c.restart();
      while (w.ball_in_play()) {
        w.step();
        const auto bad = c.check();
        ASSERT_FALSE(bad) << name << " ball " << ball << ": " << *bad;
      }
      escaped += w.ball_end() == BallEnd::kEscaped;
    }
    EXPECT_EQ(escaped, 0) << name;
  }
}

// A ball that starts overlapping an arc's end and moves away from the nearest point, but into
// the curved wall further on, is stopped by it (it used to get no hit at all).
TEST(ArcSlide, BallLeavingTheNearestPointIntoTheCurvedWallIsStopped) {
  TableSpec t = testing_support::open_box();
  ArcSpec arc = testing_support::make_arc(Vec2(0.5, 0.5), 0.2, 0, kPi);
  arc.thickness = 0.004;
  t.arcs.push_back(arc);
  World w(t, 1);
  const double r = t.ball_radius;
  // Inside, just under the arc's right end, overlapping its end cap a little, moving up-left:
  // away from the end point, into the arc's inner face.
  w.place_ball(Vec2(0.7 - 0.002 - r + 1e-5, 0.5 + 0.001), Vec2(-1, 6));
  InvariantChecker c(w);
  bool met_the_arc = false;
  for (int k = 0; k < 200 && w.ball_position().y() > 0.5; ++k) {
    w.clear_contacts();
    w.step();
    for (const Contact& ct : w.contacts())
      met_the_arc |= w.bodies()[ct.body].kind == Body::Kind::kArc;
    const auto bad = c.check();
    ASSERT_FALSE(bad) << "step " << k << ": " << *bad;
    EXPECT_LT((w.ball_position() - arc.centre).norm(), arc.radius) << "step " << k;
  }
  EXPECT_TRUE(met_the_arc);
}

// Gravity 100 m/s^2, a 10 ms step and elastic bounces everywhere (all accepted by the loader):
// the old integrator took an elastic ball from 500 to 3,383 J/kg in 600 s. Now the energy never
// grows, step by step (the checker), and after 600 s it has not grown at all.
TEST(Energy, NeverGrowsAtTheCoarsestStepAndStrongestGravity) {
  TableSpec t = testing_support::walled_box(1.0, 0.0, 100.0);  // elastic walls, g = 100
  t.time_step = 0.01;
  t.jitter = deg_to_rad(1.0);
  // Something round to bounce off at odd angles.
  t.obstacles.push_back(testing_support::make_obstacle(Vec2(0.4, 0.3), 0.05, 1.0));
  World w(t, 3);
  InvariantChecker c(w);
  w.place_ball(Vec2(0.25, 0.5), Vec2(3, 10));
  auto energy = [&] {
    return 0.5 * w.ball_velocity().squaredNorm() + t.gravity * w.ball_position().y();
  };
  const double e0 = energy();
  for (int k = 0; k < 60000 && w.ball_in_play(); ++k) {
    w.step();
    const auto bad = c.check();
    ASSERT_FALSE(bad) << "step " << k << ": " << *bad;
  }
  // Elastic, g 100, 10 ms steps: 104.5 J/kg at the start (0.5 * (3^2 + 10^2) + 100 * 0.5);
  // after 600 s the ball lies on the floor, 1.35 J/kg (g times its radius, 13.5 mm): energy
  // was lost at contacts and never made.
  EXPECT_DOUBLE_EQ(e0, 104.5);
  EXPECT_DOUBLE_EQ(energy(), 1.3500000000000001);
  EXPECT_NEAR(w.ball_time(), 600, 1e-6);
  EXPECT_LE(energy(), e0 * (1 + 1e-9));
}

// The open-flight shortcut (a ball provably clear of everything moves without a search)
// changes nothing: on the shipped and the hostile tables, a World with it and one without
// play the same balls with the same presses, and agree bit for bit after every step and
// press (compared right after each press too). The shortcut must also have been taken, or the
// test would prove nothing.
// The first step or press at which `fast` (open flight on, its clearance loosened by `loosen`
// metres when positive) and a World without open flight disagree, or nullopt; `moves` gets
// fast's open-flight moves and `steps` the steps played.
std::optional<std::string> first_difference_with_and_without_open_flight(
    const TableSpec& t, const std::string& name, int balls, double loosen, std::uint64_t& moves,
    std::int64_t& steps, double loosen_flippers = 0, std::uint64_t* skips = nullptr) {
  World fast(t, 5), full(t, 5);
  WorldTesting::set_open_flight(full, false);
  if (loosen > 0) WorldTesting::loosen_clearance(fast, loosen);
  if (loosen_flippers > 0) WorldTesting::loosen_flipper_reach(fast, loosen_flippers);
  const auto every = static_cast<std::int64_t>(std::max(1.0, t.decision_interval / t.time_step));
  steps = 0;
  auto where = [&](int ball, const char* what, std::int64_t k) {
    return name + " ball " + std::to_string(ball) + " " + what + " " + std::to_string(k);
  };
  std::optional<std::string> diff;
  for (int ball = 0; ball < balls && !diff; ++ball) {
    for (World* w : {&fast, &full}) {
      w->reset(derive_seed(8, static_cast<std::uint64_t>(ball)));
      w->launch();
    }
    for (std::int64_t k = 0; fast.ball_in_play() && k < 200000; ++k) {
      if (ball % 2 == 1 && k % every == 0 && t.control.contains(fast.ball_position())) {
        const bool up = (k / every) % 3 != 0;
        for (World* w : {&fast, &full}) w->set_flipper((k / every) % 2, up);
        // A press moves the ball too (the struck ball flies ahead of the sweep).
        if (fast.state_hash() != full.state_hash()) {
          diff = where(ball, "press", k);
          break;
        }
      }
      fast.step();
      full.step();
      ++steps;
      if (fast.state_hash() != full.state_hash() || fast.contacts() != full.contacts()) {
        diff = where(ball, "step", k);
        break;
      }
      fast.clear_contacts();
      full.clear_contacts();
    }
    if (!diff && fast.ball_in_play() != full.ball_in_play()) diff = where(ball, "end", 0);
  }
  EXPECT_EQ(WorldTesting::open_flight_moves(full), 0u);
  moves = WorldTesting::open_flight_moves(fast);
  if (skips) *skips = WorldTesting::flipper_skips(fast);
  return diff;
}

// Steps played and open-flight moves made by expect_same_with_and_without_open_flight on each
// table, in the optimised build (the sanitized suite plays a third of the balls): the shares
// are exact, and on the paper tables they are the "open flight (71% of the steps on the paper's
// tables)" of docs/performance.md (single 72.3%, composite 69.5%).
struct OpenFlightCount {
  std::int64_t steps;
  std::uint64_t moves;
};
const std::map<std::string, OpenFlightCount> kOpenFlightCounts = {
    {"single", {315250, 228076}},          {"composite", {301735, 209636}},
    {"arcade", {1971206, 329503}},         {"bumper-cluster", {309297, 255980}},
    {"plunger-50-thin", {346460, 277223}}, {"fast-flippers", {131186, 90185}},
    {"kick-20-thin", {95688, 52565}},      {"coarse-step", {20265, 11685}},
    {"huge-ball", {326580, 270506}},       {"dome", {180470, 152877}},
    {"heavy-elastic", {6555, 4}},          {"tiny-ball-fast", {67052, 50497}},
    {"drop-inlanes", {329509, 259698}},    {"nudge-flippers", {171580, 126079}},
    {"long-flipper", {121351, 117404}},    {"full-ring", {23220, 22710}},
    {"fine-step", {341739, 189313}},       {"tiny-ball-coarse-step", {9359, 5857}},
    {"wedges", {319508, 287588}},          {"thin-walls-50", {325662, 304917}},
};

void expect_same_with_and_without_open_flight(const TableSpec& t, const std::string& name,
                                              int balls, int at_most = 0) {
  std::uint64_t moves = 0;
  std::int64_t steps = 0;
  auto diff = first_difference_with_and_without_open_flight(t, name, balls, 0, moves, steps);
  ASSERT_FALSE(diff) << "open flight changed the game at " << *diff;
  // A table where open flight is rare (heavy-elastic: 4 of 6,555 steps in 30 balls) may show
  // none in the sanitized suite's third of the balls: then the whole count, so that the
  // comparison is never vacuous.
  if (moves == 0 && at_most > balls) {
    diff = first_difference_with_and_without_open_flight(t, name, at_most, 0, moves, steps);
    ASSERT_FALSE(diff) << "open flight changed the game at " << *diff;
  }
  EXPECT_GT(moves, 0u) << name;
  if (pinball_test::kSanitized) return;
  const auto want = kOpenFlightCounts.find(name);
  ASSERT_NE(want, kOpenFlightCounts.end())
      << name << ": " << steps << " steps, " << moves << " in open flight";
  EXPECT_EQ(steps, want->second.steps) << name;
  EXPECT_EQ(moves, want->second.moves) << name;
}

TEST(OpenFlight, ChangesNothingOnTheShippedTables) {
  for (const char* name : {"single", "composite", "arcade"}) {
    expect_same_with_and_without_open_flight(load_table(shipped(name)), name,
                                             pinball_test::cases(60));
  }
}

TEST(OpenFlight, ChangesNothingOnTheHostileTables) {
  for (const auto& e : std::filesystem::directory_iterator(PINBALL_HOSTILE_DIR)) {
    if (e.path().extension() != ".toml") continue;
    const TableSpec t = load_table(e.path().string());
    const int n = t.time_step < 1e-4 ? 2 : 30;
    expect_same_with_and_without_open_flight(t, e.path().stem().string(), pinball_test::cases(n),
                                             n);
  }
}

// The negative control: the comparison above does see an unsound shortcut. Every clearance
// bound made 4 mm too generous (on both bounds, so the single-shape search is unsound too),
// the same balls differ from the full search within a few balls on each paper table.
TEST(OpenFlight, TheComparisonSeesClearanceBoundsMadeTooGenerous) {
  for (const char* name : {"single", "composite"}) {
    std::uint64_t moves = 0;
    std::int64_t steps = 0;
    const auto diff = first_difference_with_and_without_open_flight(load_table(shipped(name)), name,
                                                                    20, 0.004, moves, steps);
    EXPECT_TRUE(diff.has_value()) << name << ": " << steps << " steps, no difference";
    // Seeded balls: the first difference is always here.
    if (diff) {
      EXPECT_EQ(*diff, std::string(name) + " ball 0 step 416");
    }
  }
}

// And for the flippers' bound (flipper_beyond: a path too far from a flipper skips its four
// queries, and a step in open flight near a flipper needs no search): each flipper's reach
// made 4 mm too short, the static bounds left sound, the same balls differ within a few
// balls on each paper table.
TEST(OpenFlight, TheComparisonSeesAFlipperReachMadeTooShort) {
  for (const char* name : {"single", "composite"}) {
    std::uint64_t moves = 0;
    std::int64_t steps = 0;
    // Sound, the same 40 balls agree, and the bound was used.
    const TableSpec t = load_table(shipped(name));
    std::uint64_t skips = 0;
    ASSERT_FALSE(
        first_difference_with_and_without_open_flight(t, name, 40, 0, moves, steps, 0, &skips));
    EXPECT_GT(skips, 0u) << name << ": no flipper was ever skipped by the search";
    const auto diff = first_difference_with_and_without_open_flight(load_table(shipped(name)), name,
                                                                    40, 0, moves, steps, 0.004);
    EXPECT_TRUE(diff.has_value()) << name << ": " << steps << " steps, no difference";
    if (diff) {
      EXPECT_EQ(*diff, std::string(name) + " ball 1 step 1288");  // seeded: always here
    }
  }
}

// A full ring (span 360 degrees) is solid in every direction: its end points coincide up to
// rounding, and a direction test against them used to leave out a sliver (the 45-degree ray
// here), so that the distance there was measured to the far side of the ring. The broad phase
// then dropped the ring from cells on that ray (balls dropped onto it sank in), and the
// open-flight grid gave those cells the cap (balls passed through; hostile/full-ring.toml).
TEST(FullRing, IsSolidInEveryDirection) {
  const Shape ring = make_arc(Vec2(0.5, 0.5), 0.1, 0.0, deg_to_rad(225.0), 2 * kPi, -1);
  for (int k = 0; k < 3600; ++k) {
    const double a = deg_to_rad(k * 0.1);
    for (double rho : {0.05, 0.099, 0.101, 0.2}) {
      const Vec2 p = Vec2(0.5, 0.5) + Vec2(std::cos(a), std::sin(a)) * rho;
      ASSERT_NEAR(signed_distance(p, ring), std::abs(rho - 0.1), 1e-12) << "angle " << k * 0.1;
    }
  }
  // On the diagonal through the centre exactly (the ray of the old sliver).
  for (double t : {0.03, 0.06, 0.0707, 0.08, 0.1}) {
    const Vec2 p(0.5 + t, 0.5 + t);
    EXPECT_NEAR(signed_distance(p, ring), std::abs(std::sqrt(2.0) * t - 0.1), 1e-12);
  }
}

TEST(FullRing, BallsDroppedOntoItNeverSinkIn) {
  TableSpec t = testing_support::walled_box(0.5, 0.0, 1.11);
  const double start = deg_to_rad(225.0);
  t.arcs.push_back(testing_support::make_arc(Vec2(0.5, 0.5), 0.1, start, start + 2 * kPi));
  for (bool open : {false, true}) {
    World w(t, 1);
    WorldTesting::set_open_flight(w, open);
    InvariantChecker c(w);
    for (int i = 0; i < 141; ++i) {
      w.reset(7);
      w.place_ball(Vec2(0.55 + 0.0005 * i, 0.9), Vec2(0, 0));
      c.restart();
      for (int k = 0; w.ball_in_play() && k < 3000; ++k) {
        w.step();
        const auto bad = c.check();
        ASSERT_FALSE(bad) << "drop at x = " << 0.55 + 0.0005 * i << " step " << k << ": " << *bad;
      }
    }
  }
}

// Every hostile table, played by a do-nothing ball and a flailing one (both flippers pressed
// and released every decision interval while the ball is in the control region), every step
// and every press checked. On a table with [nudge], every other flailing ball nudges instead:
// at each decision in the control region it holds the flipper on the ball's side up (for two
// decisions in three, then lets it fall) and, while it is up, nudges the ball at the table's
// nudge speed in each of the next three steps (a burst at a raised flipper), to the right, to
// the left or up the table, the direction changing from one burst to the next. The World
// applies a nudge as the Game does, with no tilt.
class Hostile : public ::testing::TestWithParam<std::string> {};

// What EveryStepAndPressIsClean's seeded balls did on each hostile table in the optimised build
// (120 balls a table, 4 at the 10 us step): the steps they played, the nudges given, and how
// many drained, timed out and were stuck. A new table in tests/physics/hostile/ needs its line
// here (the test prints the figures when it has none).
struct HostileFigures {
  std::int64_t steps, nudges;
  int drained, timed_out, stuck;
};
const std::map<std::string, HostileFigures> kHostileFigures = {
    {"bumper-cluster", {867769, 0, 119, 1, 0}},
    {"coarse-step", {71367, 0, 120, 0, 0}},
    {"dome", {1033127, 0, 91, 29, 0}},
    {"drop-inlanes", {1682898, 0, 104, 16, 0}},
    {"fast-flippers", {317645, 0, 120, 0, 0}},
    {"fine-step", {952698, 0, 3, 1, 0}},
    {"full-ring", {92880, 0, 120, 0, 0}},
    {"heavy-elastic", {19311, 0, 120, 0, 0}},
    {"huge-ball", {1305624, 0, 61, 59, 0}},
    {"kick-20-thin", {394730, 0, 120, 0, 0}},
    {"long-flipper", {287349, 0, 120, 0, 0}},
    {"nudge-flippers", {1095328, 2787, 102, 18, 0}},
    {"plunger-50-thin", {1083489, 0, 87, 33, 0}},
    {"thin-walls-50", {1362233, 0, 80, 40, 0}},
    {"tiny-ball-coarse-step", {126782, 0, 119, 1, 0}},
    {"tiny-ball-fast", {26342, 0, 120, 0, 0}},
    {"wedges", {1451939, 0, 86, 34, 0}},
};

TEST_P(Hostile, EveryStepAndPressIsClean) {
  const std::string path = std::string(PINBALL_HOSTILE_DIR) + "/" + GetParam() + ".toml";
  const TableSpec t = load_table(path);
  World w(t, 1);
  InvariantChecker c(w);
  const int balls = pinball_test::cases(t.time_step < 1e-4 ? 4 : 120);
  const auto every = static_cast<std::int64_t>(std::max(1.0, t.decision_interval / t.time_step));
  const double n = t.nudge.speed;
  const Vec2 nudges[3] = {Vec2(n, 0), Vec2(-n, 0), Vec2(0, n)};
  const double middle = 0.5 * (t.flippers[kLeft].pivot.x() + t.flippers[kRight].pivot.x());
  std::int64_t steps = 0, nudged = 0;
  int ends[5] = {0, 0, 0, 0, 0};
  for (int ball = 0; ball < balls; ++ball) {
    const bool flail = ball % 2 == 1;
    const bool nudge = flail && n > 0 && ball % 4 == 3;
    w.reset(derive_seed(21, static_cast<std::uint64_t>(ball)));
    w.launch();
    c.restart();
    int burst = 0;  // nudges still to come in this burst, one a step
    int decisions = 0, bursts = 0;
    for (std::int64_t k = 0; w.ball_in_play(); ++k) {
      if (nudge && k % every == 0 && t.control.contains(w.ball_position())) {
        const int side = w.ball_position().x() < middle ? kLeft : kRight;
        const int want = decisions % 3 != 2 ? side : -1;
        for (int s = 0; s < 2 && w.ball_in_play(); ++s) {
          if (w.flipper_up(s) == (s == want)) continue;
          w.set_flipper(s, s == want);
          const auto bad = c.check();
          ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ": " << *bad;
        }
        if (want >= 0) {
          burst = 3;
          ++bursts;
        }
        ++decisions;
      } else if (flail && !nudge && k % every == 0 && t.control.contains(w.ball_position())) {
        for (int side = 0; side < 2 && w.ball_in_play(); ++side) {
          w.set_flipper(side, true);
          auto bad = c.check();
          ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ": " << *bad;
          w.set_flipper(side, false);
          bad = c.check();
          ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ": " << *bad;
        }
      }
      if (burst > 0 && w.ball_in_play()) {
        --burst;
        ++nudged;
        w.nudge(nudges[bursts % 3]);
        const auto bad = c.check();
        ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " nudge at step " << k << ": "
                          << *bad;
      }
      w.step();
      ++steps;
      const auto bad = c.check();
      ASSERT_FALSE(bad) << GetParam() << " ball " << ball << " step " << k << ": " << *bad;
    }
    ends[static_cast<int>(w.ball_end())]++;
  }
  // Every ball ended in the table's own ways: drained, timed out or stuck, never escaped.
  const int drained = ends[static_cast<int>(BallEnd::kDrained)];
  const int timed_out = ends[static_cast<int>(BallEnd::kTimeout)];
  const int stuck = ends[static_cast<int>(BallEnd::kStuck)];
  EXPECT_EQ(ends[static_cast<int>(BallEnd::kEscaped)], 0);
  EXPECT_EQ(drained + timed_out + stuck, balls) << GetParam();
  if (n > 0) {
    EXPECT_GT(nudged, 0) << GetParam() << ": no ball was nudged";
  }
  if (!pinball_test::kExactFigures) return;
  const auto want = kHostileFigures.find(GetParam());
  ASSERT_NE(want, kHostileFigures.end())
      << GetParam() << ": no figures in kHostileFigures; these balls gave {" << steps << ", "
      << nudged << ", " << drained << ", " << timed_out << ", " << stuck << "}";
  EXPECT_EQ(steps, want->second.steps) << GetParam();
  EXPECT_EQ(nudged, want->second.nudges) << GetParam();
  EXPECT_EQ(drained, want->second.drained) << GetParam();
  EXPECT_EQ(timed_out, want->second.timed_out) << GetParam();
  EXPECT_EQ(stuck, want->second.stuck) << GetParam();
}

// Found by `pinball soak` over the hostile tables (issue 28) and fixed in the World: a struck
// ball's flight that leaves through the drain ends the ball (drained); carry() asks no more
// than the flipper's fastest surface moves, and a gap in proportion to the slice; a held flipper
// stopped short by a pinned ball goes on once the ball is freed. Hostile.* above, whose
// do-nothing and flailing balls do not meet them, passed before the fixes too; each test below
// is the World-level reproduction of the soak's ball (each failed before its fix).
//
// kick-20-thin (`pinball soak --table tests/physics/hostile/kick-20-thin.toml --balls 500
// --seed 1`, ball 291, flail, ball seed 1572900717546672566, step 10075; and 3 balls of the
// soak over every hostile table with `--balls 20000 --seed 1`): a ball leaves the lane between
// the two kicking walls at 204 m/s, and a press of the right flipper strikes it near the tip;
// its flight while the flipper finishes the sweep (no step, so no drain test) carries it 1.3 m,
// out through the drain line and past the left edge: "the ball at (-0.586626, -0.905994) is
// outside the playfield" (here, from the state before the press: (-0.136007, -1.102746)).
TEST(FlipperPress, AFastBallStruckAboveTheDrainIsNotCarriedOffTheTable) {
  const TableSpec t = load_table(std::string(PINBALL_HOSTILE_DIR) + "/kick-20-thin.toml");
  World w(t, 1);
  w.place_ball(Vec2(0.24959689597726009, 0.15916434070515403),
               Vec2(77.901971010320807, -191.16779433650314));
  InvariantChecker c(w);
  w.set_flipper(kRight, true);
  const auto bad = c.check();
  EXPECT_FALSE(bad) << *bad;
}

// drop-inlanes, and the shipped arcade table (`pinball soak --table
// tests/physics/hostile/drop-inlanes.toml --agents dqn --balls 200 --seed 1`, the learning dqn's
// ball 28, step 19456): the ball rests on the raised right flipper near its base, 0.05 mm
// above it; the dqn taps the held flipper (release, then press, in one tick) and the press sends
// the ball off at 1.35e8 m/s. The World counts the 9.1e15 J/kg as the flipper's, so the checker
// passes it, and the next step takes the ball 64 km away, below the drain, where it ends
// "drain". On arcade one learning dqn lane does this in 3 of 3,000 balls. What gives it away in
// the soak comes later: the World's energy ledger (energy_supplied(), a running total) then
// holds about 1e15, whose rounding (0.25 J/kg) makes every later ball on that lane (from ball
// 29 on) fail the energy check by 0.04 to 0.95 J/kg.
TEST(FlipperPress, ATapOfAHeldFlipperUnderARestingBallGivesItAFlippersSpeed) {
  const TableSpec t = load_table(shipped("arcade"));
  World w(t, 1);
  w.place_ball(Vec2(0.45, 0.6), Vec2(0, 0));  // out of the way while the flippers go up
  w.set_flipper(kLeft, true);
  w.set_flipper(kRight, true);
  w.place_ball(Vec2(0.3330871816657815, 0.17321692313124448),
               Vec2(0.12301485143117985, -0.05919981779608674));
  InvariantChecker c(w);
  w.set_flipper(kRight, false);
  w.set_flipper(kRight, true);
  const auto bad = c.check();
  EXPECT_FALSE(bad) << *bad;
  // A flipper gives at most its surface speed (the tip: omega (length + tip radius), 6.5 m/s
  // here), about doubled by the bounce, to a ball at rest.
  EXPECT_LT(w.ball_velocity().norm(), 20.0)
      << "v = (" << w.ball_velocity().x() << ", " << w.ball_velocity().y() << ")";
}

// huge-ball (`pinball soak` over every hostile table, `--balls 1320 --seed 1`: ball 1319, the
// learning dqn, step 7696, on the working tree between d110e40 and 4d18e89; at 85c619f the soak
// no longer meets it, but this state, restored from that soak's World with its RNG, still
// fails): the 12 cm ball lies between the flippers with the right one up. The dqn holds the left
// and lets the right go (one tick). The left press meets the ball held against the raised right
// flipper and stops at -54.4 degrees (the ball is pinned, rightly); the right release then
// strikes the ball away at 11.7 m/s, and the left flipper, still held, stays at -54.4 degrees
// beside a free ball: "the left flipper stopped at -54.358 deg, short of 28.000 deg, against a
// free ball (21.936 mm from any other solid)".
TEST(FlipperPinned, AHeldFlipperStoppedByAPinnedBallGoesOnUpOnceTheBallIsFreed) {
  const TableSpec t = load_table(std::string(PINBALL_HOSTILE_DIR) + "/huge-ball.toml");
  World w(t, 1);
  w.place_ball(Vec2(0.3, 0.8), Vec2(0, 0));
  w.set_flipper(kRight, true);
  World::State s = w.snapshot();
  s.rng.set_state(
      {5469424315091739431u, 8597800224382766553u, 17132008995187440382u, 13978803697459998377u});
  s.p = Vec2(0.21558649438601443, 0.16294835770744201);
  s.v = Vec2(1.7623187877713899, -2.6344780379838788);
  s.ball_time = 7.696;
  s.stuck_anchor = s.p;
  s.stuck_since = s.ball_time;
  w.restore(s);
  InvariantChecker c(w);
  w.set_flipper(kLeft, true);  // the dqn's "hold left": left first, then right
  w.set_flipper(kRight, false);
  const auto bad = c.check();
  EXPECT_FALSE(bad) << *bad;
}

std::vector<std::string> hostile_tables() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(PINBALL_HOSTILE_DIR)) {
    if (e.path().extension() == ".toml") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every table in tests/physics/hostile/, found by name when the binary lists its tests (so a new
// table is a new test after the next build). Two of them, kick-20-thin and drop-inlanes, make
// `pinball soak` (Game-level agents) report violations that these balls did not meet: see the
// reproductions above.
INSTANTIATE_TEST_SUITE_P(Tables, Hostile, ::testing::ValuesIn(hostile_tables()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace pinball
