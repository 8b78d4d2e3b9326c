// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include <gtest/gtest.h>

#include <cmath>

#include "pinball/core/rng.hpp"
#include "pinball/physics/geometry.hpp"

namespace pinball {
namespace {

TEST(TimeOfImpact, CircleHeadOnHitsAtCombinedRadius) {
  auto h = toi_circle(Vec2(0, 0), Vec2(1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.07, 1e-12);
  EXPECT_NEAR(h->normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(h->normal.y(), 0.0, 1e-12);
}

TEST(TimeOfImpact, CircleOffsetHitIsTangentGeometry) {
  // Offset 0.02 with combined radius 0.03: contact where the centre is 0.03 from the obstacle.
  auto h = toi_circle(Vec2(0, 0.02), Vec2(1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.1 - std::sqrt(0.03 * 0.03 - 0.02 * 0.02), 1e-12);
  const Vec2 at = Vec2(0, 0.02) + Vec2(1, 0) * h->t;
  EXPECT_NEAR((at - Vec2(0.1, 0)).norm(), 0.03, 1e-12);
}

TEST(TimeOfImpact, CircleMissAndMovingAwayAndTooLate) {
  EXPECT_FALSE(toi_circle(Vec2(0, 0.05), Vec2(1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0));
  EXPECT_FALSE(toi_circle(Vec2(0, 0), Vec2(-1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0));
  EXPECT_FALSE(toi_circle(Vec2(0, 0), Vec2(1, 0), 0.01, Vec2(0.1, 0), 0.02, 0.069));
}

TEST(TimeOfImpact, OverlapApproachingIsImmediateWithDepth) {
  auto h = toi_circle(Vec2(0.075, 0), Vec2(1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 0.0);
  EXPECT_NEAR(h->depth, 0.005, 1e-12);
  // The same overlap while leaving is no hit: the ball is allowed out.
  EXPECT_FALSE(toi_circle(Vec2(0.075, 0), Vec2(-1, 0), 0.01, Vec2(0.1, 0), 0.02, 1.0));
}

TEST(TimeOfImpact, SegmentFaceFromEitherSide) {
  auto h = toi_segment(Vec2(0, 0.1), Vec2(0, -1), 0.01, Vec2(-1, 0), Vec2(1, 0), 0, false, 1);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.09, 1e-12);
  EXPECT_NEAR(h->normal.y(), 1.0, 1e-12);
  auto g = toi_segment(Vec2(0, -0.1), Vec2(0, 1), 0.01, Vec2(-1, 0), Vec2(1, 0), 0.001, false, 1);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->t, 0.089, 1e-12);  // half thickness 1 mm: the face is 1 mm off the line
  EXPECT_NEAR(g->normal.y(), -1.0, 1e-12);
}

TEST(TimeOfImpact, SegmentEndCapIsRound) {
  // Moving along y = 0.005 towards the end (0, 0) of a segment lying on x <= 0... from +x.
  auto h = toi_segment(Vec2(0.1, 0.005), Vec2(-1, 0), 0.01, Vec2(-1, 0), Vec2(0, 0), 0, false, 1);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.1 - std::sqrt(0.01 * 0.01 - 0.005 * 0.005), 1e-12);
  EXPECT_GT(h->normal.x(), 0.8);
}

TEST(TimeOfImpact, OneWayGatePassesFromBehind) {
  // Left side of a -> b = (-1,0) -> (1,0) is +y. From +y it blocks; from -y it lets through.
  EXPECT_TRUE(toi_segment(Vec2(0, 0.1), Vec2(0, -1), 0.01, Vec2(-1, 0), Vec2(1, 0), 0, true, 1));
  EXPECT_FALSE(toi_segment(Vec2(0, -0.1), Vec2(0, 1), 0.01, Vec2(-1, 0), Vec2(1, 0), 0, true, 1));
}

TEST(TimeOfImpact, ArcInnerFaceCatchesBallFromInside) {
  // Upper half circle of radius 0.5; a ball inside moving up hits it at 0.5 - r.
  auto h = toi_arc(Vec2(0, 0), Vec2(0, 1), 0.01, Vec2(0, 0), 0.5, 0, 0, kPi, 1);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.49, 1e-12);
  EXPECT_NEAR(h->normal.y(), -1.0, 1e-12);
  // Moving down, through the open lower half: no face, and the end caps are far away.
  EXPECT_FALSE(toi_arc(Vec2(0, 0), Vec2(0, -1), 0.01, Vec2(0, 0), 0.5, 0, 0, kPi, 1));
}

TEST(TimeOfImpact, ArcOuterFaceAndEndCap) {
  auto h = toi_arc(Vec2(0, 1), Vec2(0, -1), 0.01, Vec2(0, 0), 0.5, 0.002, 0, kPi, 1);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 1 - 0.5 - 0.002 - 0.01, 1e-12);
  EXPECT_NEAR(h->normal.y(), 1.0, 1e-12);
  // Aimed at the end point (0.5, 0) from below: the round cap.
  auto c = toi_arc(Vec2(0.5, -0.2), Vec2(0, 1), 0.01, Vec2(0, 0), 0.5, 0, 0, kPi, 1);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 0.19, 1e-12);
  EXPECT_NEAR(c->normal.y(), -1.0, 1e-9);
}

TEST(TimeOfImpact, AngleInArcWrapsAround) {
  EXPECT_TRUE(angle_in_arc(Vec2(1, -0.1), deg_to_rad(-30), deg_to_rad(240)));
  EXPECT_TRUE(angle_in_arc(Vec2(-1, -0.1), deg_to_rad(-30), deg_to_rad(240)));
  EXPECT_FALSE(angle_in_arc(Vec2(0, -1), deg_to_rad(-30), deg_to_rad(240)));
}

TEST(FlipperDistance, MatchesCirclesAndFlank) {
  const Vec2 pivot(0, 0);
  // Beyond the tip along the axis: distance to the tip circle.
  EXPECT_NEAR(flipper_distance(Vec2(0.2, 0), pivot, 0.1, 0.02, 0.01, 0, nullptr), 0.09, 1e-12);
  // Behind the pivot: distance to the base circle.
  EXPECT_NEAR(flipper_distance(Vec2(-0.1, 0), pivot, 0.1, 0.02, 0.01, 0, nullptr), 0.08, 1e-12);
  // Inside is negative.
  EXPECT_LT(flipper_distance(Vec2(0.05, 0), pivot, 0.1, 0.02, 0.01, 0, nullptr), 0);
  // Rotated by 90 degrees, above the flank: normal points away from the axis.
  Vec2 n;
  const double d = flipper_distance(Vec2(-0.1, 0.05), pivot, 0.1, 0.02, 0.01, kPi / 2, &n);
  EXPECT_GT(d, 0.07);
  EXPECT_LT(n.x(), -0.99);
}

// flipper_out_of_reach may say "out of reach" only where the four time-of-impact queries on the
// flipper's outline find nothing: random flippers (tip larger than the base too), balls and
// paths around them, many of them passing within a few millimetres of the bound. Not vacuous:
// both answers occur, and some "out of reach" paths end closer than 2 mm to touching.
TEST(FlipperReach, OutOfReachOnlyWhereNoQueryFindsAContact) {
  Rng rng(12);
  int out = 0, in = 0, hits = 0, close_calls = 0;
  for (int k = 0; k < 200000; ++k) {
    const double length = rng.uniform(0.02, 0.2);
    const double r1 = rng.uniform(0.001, 0.03), r2 = rng.uniform(0.001, 0.03);
    const double r = rng.uniform(0.001, 0.03);
    const double angle = rng.uniform(-kPi, kPi);
    const Vec2 pivot(rng.uniform(0, 1), rng.uniform(0, 1));
    const Vec2 axis(std::cos(angle), std::sin(angle));
    std::array<Shape, 4> outline;
    flipper_outline(pivot, axis, length, r1, r2, 0, outline);
    const double reach = flipper_reach_radius(length, r1, r2, r);
    // A start near the flipper's reach, a path of up to 5 cm in any direction.
    const double s = rng.uniform(-0.05, length + 0.05);
    const double off = (rng.uniform() < 0.5 ? -1 : 1) * rng.uniform(0, reach + 0.05);
    const Vec2 p = pivot + axis * s + perp(axis) * off;
    const double dir = rng.uniform(-kPi, kPi), len = rng.uniform(0, 0.05);
    const double t_max = rng.uniform(0.0005, 0.002);
    const Vec2 u = Vec2(std::cos(dir), std::sin(dir)) * (len / t_max);
    bool met = false;
    for (const Shape& sh : outline) met = met || time_of_impact(p, u, r, sh, t_max).has_value();
    hits += met;
    if (flipper_out_of_reach(p, u, t_max, pivot, axis, length, reach)) {
      ++out;
      ASSERT_FALSE(met) << "case " << k << ": out of reach, but a query meets the flipper";
      // How near the path's end comes: the outline's distance less the ball's radius.
      const Vec2 end = p + u * t_max;
      double gap = flipper_distance(end, pivot, length, r1, r2, axis, nullptr) - r;
      if (gap < 0.002) ++close_calls;
    } else {
      ++in;
    }
  }
  EXPECT_GT(out, 10000);
  EXPECT_GT(in, 10000);
  EXPECT_GT(hits, 1000);
  EXPECT_GT(close_calls, 100);
  // A flipper whose radii differ by its length or more (refused by the loader) is never out
  // of reach: its tangents reach further than max(r1, r2) from the axis.
  EXPECT_TRUE(std::isinf(flipper_reach_radius(0.01, 0.03, 0.005, 0.01)));
  EXPECT_FALSE(flipper_out_of_reach(Vec2(5, 5), Vec2(0, 0), 0.001, Vec2(0, 0), Vec2(1, 0), 0.01,
                                    flipper_reach_radius(0.01, 0.03, 0.005, 0.01)));
}

}  // namespace
}  // namespace pinball
