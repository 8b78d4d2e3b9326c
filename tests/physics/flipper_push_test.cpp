// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// A flipper moves a free ball from any resting contact (issue 28, item 1): pressed (or released)
// against a ball at rest touching its base circle, its flank or its tip, on every shipped
// table, it turns fully, gives the ball speed, never pushes it out of itself, and the energy
// it gave is counted (InvariantChecker's ledger). Only a ball held against another solid may
// stop it.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "../test_tables.hpp"
#include "pinball/physics/invariants.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

// The ball's distance (m) from every static shape and standing drop target, less its radius.
double static_gap(const World& w, const Vec2& p) {
  double best = 1e9;
  for (const Shape& s : w.static_shapes()) best = std::min(best, signed_distance(p, s));
  for (int i = 0; i < w.drop_target_count(); ++i) {
    if (w.drop_target_up(i)) {
      best = std::min(best, signed_distance(p, w.drop_shapes()[static_cast<std::size_t>(i)]));
    }
  }
  return best - w.table().ball_radius;
}

struct Placement {
  std::string where;
  Vec2 p;
};

// Resting placements touching flipper `side` at rest, which a press sweeps into: on the base
// circle (every degree of the arc the leading flank reaches), on the leading flank, and at the
// tip. Only those at least 2 mm clear of everything else (a free ball).
std::vector<Placement> placements(const World& w, int side) {
  const TableSpec& t = w.table();
  const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
  const double r = t.ball_radius;
  const double sgn = f.up_angle > f.rest_angle ? 1.0 : -1.0;
  const double sweep = std::abs(f.up_angle - f.rest_angle);
  const double sin_a = (f.base_radius - f.tip_radius) / f.length;
  const double lead = f.rest_angle + sgn * (kPi / 2 - std::asin(sin_a));  // leading tangent point
  std::vector<Placement> out;
  auto add = [&](const std::string& where, const Vec2& p) {
    if (static_gap(w, p) > 2e-3) out.push_back({where, p});
  };
  // The base circle, from the leading tangent point on (in the flipper's turn) to the sweep's
  // end, exactly touching (rho = r1 + r, the double root) and a nanometre out.
  for (double d = 0; d <= sweep; d += deg_to_rad(1.0)) {
    for (double extra : {0.0, 1e-9}) {
      const double a = lead + sgn * d;
      std::ostringstream os;
      os << "base circle at " << rad_to_deg(d) << " deg past the tangent point (+" << extra << ")";
      add(os.str(), f.pivot + Vec2(std::cos(a), std::sin(a)) * (f.base_radius + r + extra));
    }
  }
  // The leading flank at rest, from next to the pivot to the tip, and the tip's far end.
  const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
  const Vec2 n = axis * sin_a + perp(axis) * (sgn * std::sqrt(1 - sin_a * sin_a));
  for (double u : {0.0, 0.01, 0.05, 0.2, 0.5, 0.8, 1.0}) {
    const Vec2 on =
        f.pivot + n * f.base_radius + (axis * f.length + n * (f.tip_radius - f.base_radius)) * u;
    add("flank at " + std::to_string(u), on + n * (r + 1e-9));
  }
  add("tip's end", f.pivot + axis * (f.length + f.tip_radius + r + 1e-9));
  return out;
}

class FlipperPush : public ::testing::TestWithParam<const char*> {};

TEST_P(FlipperPush, APressMovesAFreeRestingBallFromAnyContact) {
  const TableSpec t = load_table(shipped(GetParam()));
  int tried = 0, thrown = 0;
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    World probe(t, 1);
    for (const Placement& pl : placements(probe, side)) {
      World w(t, 7);
      w.place_ball(pl.p, Vec2(0, 0));
      InvariantChecker checker(w);
      const std::uint64_t pushes = w.push_outs();
      w.set_flipper(side, true);
      ++tried;
      SCOPED_TRACE(std::string(side == kLeft ? "left" : "right") + " flipper, " + pl.where);
      // Fully up, however little the flipper's surface moves where it first touches.
      EXPECT_EQ(w.flipper_angle(side), f.up_angle);
      EXPECT_EQ(w.push_outs(), pushes) << "the ball was left inside the flipper and pushed out "
                                       << w.longest_push_out() * 1e3 << " mm";
      const auto bad = checker.check();
      EXPECT_FALSE(bad) << *bad;
      const double speed = w.ball_velocity().norm();
      // Touching where the flipper sweeps, it was moved: some speed, at least a tenth of what
      // the base circle's edge moves at (omega (r1 + r)), and the ball is no longer where it lay.
      if (pl.where.rfind("tip's end", 0) == 0) continue;  // the tip turns away from its end
      EXPECT_GT(speed, 0.1 * f.omega * (f.base_radius + t.ball_radius));
      EXPECT_GT((w.ball_position() - pl.p).norm(), 1e-4);
      thrown += speed > 0.1 * f.omega * (f.base_radius + t.ball_radius);
    }
  }
  EXPECT_GT(tried, 40) << "too few free placements to test";
  EXPECT_GT(thrown, 30);
}

// The same from above: a ball resting on a raised flipper's base circle where its leading flank
// reaches it on the way down is moved by a release, not left inside.
TEST_P(FlipperPush, AReleaseMovesAFreeRestingBallOnTheBaseCircle) {
  const TableSpec t = load_table(shipped(GetParam()));
  int tried = 0;
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(side)];
    const double sgn = f.rest_angle > f.up_angle ? 1.0 : -1.0;  // the release's turn
    const double sin_a = (f.base_radius - f.tip_radius) / f.length;
    const double lead = f.up_angle + sgn * (kPi / 2 - std::asin(sin_a));
    for (double d = deg_to_rad(1.0); d < std::abs(f.up_angle - f.rest_angle); d += deg_to_rad(3)) {
      World w(t, 3);
      w.set_flipper(side, true);
      const double a = lead + sgn * d;
      const Vec2 p = f.pivot + Vec2(std::cos(a), std::sin(a)) * (f.base_radius + t.ball_radius);
      if (static_gap(w, p) < 2e-3) continue;
      w.place_ball(p, Vec2(0, 0));
      InvariantChecker checker(w);
      w.set_flipper(side, false);
      ++tried;
      EXPECT_EQ(w.flipper_angle(side), f.rest_angle) << "at " << rad_to_deg(d) << " deg";
      const auto bad = checker.check();
      EXPECT_FALSE(bad) << *bad;
      EXPECT_EQ(w.push_outs(), 0u) << "at " << rad_to_deg(d) << " deg";
    }
  }
  EXPECT_GT(tried, 4);
}

INSTANTIATE_TEST_SUITE_P(Tables, FlipperPush, ::testing::Values("single", "composite", "arcade"),
                         [](const auto& info) { return std::string(info.param); });

// A ball really held (in a corner of two walls over the flipper's flank) still stops the
// flipper where it meets it: the pinned case the strikes' no-headway rule is for. The checker
// accepts that stop, and the ball is not pushed through anything.
TEST(FlipperPinned, ABallWedgedInACornerStopsTheFlipper) {
  TableSpec t = load_table(shipped("single"));
  const FlipperSpec& f = t.flippers[kLeft];
  const double r = t.ball_radius;
  const Vec2 axis(std::cos(f.rest_angle), std::sin(f.rest_angle));
  const double u = 0.5, rad = f.base_radius + (f.tip_radius - f.base_radius) * u;
  const Vec2 c0 = f.pivot + axis * (u * f.length) + perp(axis) * (rad + r);
  Vec2 n;  // the flank's normal there; the ball a micrometre off the flank
  const double gap =
      flipper_distance(c0, f.pivot, f.length, f.base_radius, f.tip_radius, f.rest_angle, &n) - r;
  const Vec2 c = c0 + n * (1e-6 - gap);
  for (double turn : {deg_to_rad(40.0), deg_to_rad(-40.0)}) {
    const Vec2 d = rotate(n, turn);  // where the wall touches the ball
    WallSpec w;
    const Vec2 at = c + d * (r + 0.001 + 1e-6);
    w.points = {at - perp(d) * 0.03, at + perp(d) * 0.03};
    w.thickness = 0.002;
    w.restitution = 0.3;
    t.walls.push_back(w);
  }
  World w(t, 1);
  w.place_ball(c, Vec2(0, 0));
  InvariantChecker checker(w);
  w.set_flipper(kLeft, true);
  EXPECT_LT(w.flipper_angle(kLeft), f.rest_angle + deg_to_rad(5.0))
      << "wedged in the corner, the ball cannot move: the flipper must stop at it";
  const auto bad = checker.check();
  EXPECT_FALSE(bad) << *bad;
  // Released and pressed again: the same stop, and still nothing crossed.
  w.set_flipper(kLeft, false);
  w.set_flipper(kLeft, true);
  EXPECT_LT(w.flipper_angle(kLeft), f.rest_angle + deg_to_rad(5.0));
  const auto again = checker.check();
  EXPECT_FALSE(again) << *again;
}

}  // namespace
}  // namespace pinball
