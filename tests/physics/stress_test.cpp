// Physics invariants under stress, randomised over many seeds on every shipped table: balls
// fired at up to 25 m/s (3x the fastest the tables give: the launcher 2.2 m/s, a flipper tip
// about 8 m/s) in random directions from random free points never tunnel through a wall, an
// obstacle or a flipper; without gravity and kickers the energy never grows; and whatever the
// timing of presses and releases, a flipper never leaves the ball inside itself.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../test_tables.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {
namespace {

constexpr double kMaxShotSpeed = 25.0;  // m/s
// Overlap allowed anywhere: rounding plus the push-out slack of a resolved contact.
constexpr double kOverlapTolerance = 2e-4;  // m

// The one overlap the model allows beyond that (docs/architecture.md): a ball sliding on the
// concave (inner) side of an arc moves on a straight chord during a step and dips in by the
// chord's sagitta, v^2 dt^2 / 2 r_in, until the next step pushes it out. It is not tunnelling:
// the ball never crosses the arc (checked separately). 1.05: slack for the speed changing in
// the step.
double concave_allowance(const Shape& s, const Vec2& p, double speed, double dt, double r) {
  if (s.kind != ShapeKind::kArc || (p - s.a).norm() >= s.radius) return 0;
  const double r_in = s.radius - s.half_thickness - r;
  if (r_in <= 0) return 0;
  const double step = speed * dt;
  return step * step / (2 * r_in) * 1.05;
}

// True if the segment [p, q] properly crosses the segment [a, b].
bool crosses(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
  const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// True if the centre's straight move from p to q went through `s`: across a wall's centre line
// (a one-way gate only from its left side), across an arc, or into an obstacle's disc. A bounce
// within the step bends the path away from the surface, so its chord never does this.
bool tunnels(const Vec2& p, const Vec2& q, const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kSegment:
      if (!crosses(p, q, s.a, s.b)) return false;
      return !s.one_way || cross(s.b - s.a, p - s.a) > 0;  // gates: left to right is a tunnel
    case ShapeKind::kCircle: {
      const Vec2 d = q - p;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((s.a - p).dot(d) / len2, 0.0, 1.0) : 0.0;
      return (p + d * t - s.a).norm() < s.radius;
    }
    case ShapeKind::kArc: {
      // Where the chord meets the arc's circle, within the arc's angles.
      const Vec2 d = q - p, f = p - s.a;
      const double a = d.squaredNorm(), b = f.dot(d), c = f.squaredNorm() - s.radius * s.radius;
      const double disc = b * b - a * c;
      if (a <= 0 || disc <= 0) return false;
      for (double sgn : {-1.0, 1.0}) {
        const double t = (-b + sgn * std::sqrt(disc)) / a;
        if (t > 0 && t < 1 && angle_in_arc(f + d * t, s.start, s.span)) {
          // A true crossing changes side; a chord grazing the circle twice inside one step on
          // the same side would not: compare the ends.
          const double side_p = f.norm() - s.radius, side_q = (q - s.a).norm() - s.radius;
          if ((side_p > 0) != (side_q > 0)) return true;
        }
      }
      return false;
    }
  }
  return false;
}

double flipper_gap(const World& w, int side) {
  const FlipperSpec& f = w.table().flippers[static_cast<std::size_t>(side)];
  return flipper_distance(w.ball_position(), f.pivot, f.length, f.base_radius, f.tip_radius,
                          w.flipper_angle(side), nullptr) -
         w.table().ball_radius;
}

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

struct Violation {
  std::string what;
  double worst = 0;
};

// Deepest overlap seen, and how often the concave-arc allowance was needed.
struct OverlapStats {
  double deepest = 0;
  std::int64_t beyond_tolerance = 0;
};

// Checks the ball after a move from `prev`: no tunnel through any static shape or (static)
// flipper, no overlap beyond the tolerance. Returns an empty string if all is well.
std::string check_move(const World& w, const Vec2& prev, double speed,
                       OverlapStats* stats = nullptr) {
  const TableSpec& t = w.table();
  const Vec2& p = w.ball_position();
  const double r = t.ball_radius;
  std::ostringstream os;
  os.precision(9);
  auto check = [&](const Shape& s, const char* what, std::size_t i) {
    if (tunnels(prev, p, s)) {
      os << "tunnelled through " << what << " " << i << " from (" << prev.x() << ", " << prev.y()
         << ") to (" << p.x() << ", " << p.y() << ")";
      return false;
    }
    if (s.one_way) return true;  // a gate is passable from behind: overlap is no violation
    const double allowed = kOverlapTolerance + concave_allowance(s, p, speed, t.time_step, r);
    const double overlap = r - signed_distance(p, s);
    if (stats) {
      stats->deepest = std::max(stats->deepest, overlap);
      stats->beyond_tolerance += overlap > kOverlapTolerance;
    }
    if (overlap > allowed) {
      os << "overlaps " << what << " " << i << " by " << overlap * 1e3 << " mm (allowed "
         << allowed * 1e3 << ") at (" << p.x() << ", " << p.y() << ")";
      return false;
    }
    return true;
  };
  const auto& shapes = w.static_shapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (!check(shapes[i], "static shape", i)) return os.str();
  }
  for (int side = 0; side < 2; ++side) {
    const auto fs = w.flipper_shapes(side);
    for (std::size_t i = 0; i < fs.size(); ++i) {
      if (!check(fs[i], side == kLeft ? "left flipper part" : "right flipper part", i))
        return os.str();
    }
    if (flipper_gap(w, side) < -kOverlapTolerance) {
      os << "inside the " << (side == kLeft ? "left" : "right") << " flipper by "
         << -flipper_gap(w, side) * 1e3 << " mm";
      return os.str();
    }
  }
  return "";
}

TEST(StressChecks, TheTunnelDetectorSeesTunnelsAndNotBounces) {
  Shape wall;
  wall.kind = ShapeKind::kSegment;
  wall.a = Vec2(0, 0);
  wall.b = Vec2(1, 0);
  EXPECT_TRUE(tunnels(Vec2(0.5, 0.02), Vec2(0.5, -0.02), wall));
  EXPECT_FALSE(tunnels(Vec2(0.4, 0.02), Vec2(0.6, 0.02), wall));   // a bounce's chord
  EXPECT_FALSE(tunnels(Vec2(1.1, 0.02), Vec2(1.1, -0.02), wall));  // past its end
  wall.one_way = true;
  EXPECT_TRUE(tunnels(Vec2(0.5, 0.02), Vec2(0.5, -0.02), wall));   // through a gate's front
  EXPECT_FALSE(tunnels(Vec2(0.5, -0.02), Vec2(0.5, 0.02), wall));  // through its back: allowed
  Shape disc;
  disc.kind = ShapeKind::kCircle;
  disc.a = Vec2(0, 0);
  disc.radius = 0.01;
  EXPECT_TRUE(tunnels(Vec2(-0.03, 0.005), Vec2(0.03, 0.005), disc));
  EXPECT_FALSE(tunnels(Vec2(-0.03, 0.02), Vec2(0.03, 0.02), disc));
  const Shape arc = make_arc(Vec2(0, 0), 0.1, 0.003, 0, kPi, 0);  // the upper half circle
  EXPECT_TRUE(tunnels(Vec2(0, 0.09), Vec2(0, 0.11), arc));
  EXPECT_FALSE(tunnels(Vec2(0, -0.09), Vec2(0, -0.11), arc));  // through the open half
  EXPECT_FALSE(tunnels(Vec2(-0.02, 0.09), Vec2(0.02, 0.09), arc));
}

class Stress : public ::testing::TestWithParam<const char*> {
 protected:
  TableSpec table() const { return load_table(testing_support::shipped(GetParam())); }
};

TEST_P(Stress, FastShotsFromRandomFreePointsNeverTunnel) {
  const TableSpec t = table();
  World w(t, 1);
  const double r = t.ball_radius;
  const int kShots = 400, kSteps = 3000;
  std::int64_t steps = 0;
  double fastest = 0;
  OverlapStats overlaps;
  for (int shot = 0; shot < kShots; ++shot) {
    Rng rng(derive_seed(0x57e55, static_cast<std::uint64_t>(shot)));
    w.reset(derive_seed(0x57e55 + 1, static_cast<std::uint64_t>(shot)));
    const Vec2 p0 = free_point(w, rng, 1e-3, Vec2(r, r), Vec2(t.width - r, t.height - r));
    const Vec2 v0 = random_velocity(rng, kMaxShotSpeed);
    w.place_ball(p0, v0);
    for (int k = 0; k < kSteps && w.ball_in_play(); ++k) {
      const Vec2 prev = w.ball_position();
      const double speed = std::max(w.ball_velocity().norm(), 0.0);
      w.step();
      ++steps;
      fastest = std::max(fastest, w.ball_velocity().norm());
      if (!w.ball_in_play() && w.ball_end() == BallEnd::kEscaped) break;  // started outside
      const std::string bad =
          check_move(w, prev, std::max(speed, w.ball_velocity().norm()), &overlaps);
      ASSERT_TRUE(bad.empty()) << GetParam() << " shot " << shot << " from (" << p0.x() << ", "
                               << p0.y() << ") at (" << v0.x() << ", " << v0.y() << ") m/s, step "
                               << k << ": " << bad;
    }
  }
  std::cout << "[ info ] " << GetParam() << ": " << kShots << " shots, " << steps
            << " steps, fastest " << fastest << " m/s; deepest overlap " << overlaps.deepest * 1e3
            << " mm, " << overlaps.beyond_tolerance
            << " steps beyond 0.2 mm (concave arcs, allowed)\n";
}

TEST_P(Stress, EnergyNeverGrowsWithoutGravityOrKickers) {
  TableSpec t = table();
  t.gravity = 0;
  for (auto& o : t.obstacles) o.kick = 0;
  World w(t, 1);
  const double r = t.ball_radius;
  const int kShots = 300, kSteps = 2000;
  int bounces = 0;
  for (int shot = 0; shot < kShots; ++shot) {
    Rng rng(derive_seed(0xe6e7, static_cast<std::uint64_t>(shot)));
    w.reset(derive_seed(0xe6e7 + 1, static_cast<std::uint64_t>(shot)));
    w.place_ball(free_point(w, rng, 1e-3, Vec2(r, r), Vec2(t.width - r, t.height - r)),
                 random_velocity(rng, kMaxShotSpeed));
    double e = 0.5 * w.ball_velocity().squaredNorm();
    for (int k = 0; k < kSteps && w.ball_in_play(); ++k) {
      w.clear_contacts();
      w.step();
      bounces += static_cast<int>(w.contacts().size());
      const double e1 = 0.5 * w.ball_velocity().squaredNorm();
      // Rounding in the rotation of the outgoing direction may add a few ulps, never more.
      ASSERT_LE(e1, e * (1 + 1e-12) + 1e-15)
          << GetParam() << " shot " << shot << " step " << k << ": energy grew from " << e << " to "
          << e1 << " J/kg";
      e = e1;
    }
  }
  std::cout << "[ info ] " << GetParam() << ": " << kShots << " shots, " << bounces
            << " bounces, energy never grew\n";
}

TEST_P(Stress, FlippersNeverLeaveTheBallInsideWhateverThePressTiming) {
  const TableSpec t = table();
  World w(t, 1);
  const double r = t.ball_radius;
  const int kBalls = 1500, kSteps = 600;
  std::int64_t moves = 0;
  double worst_after_move = 0, worst_after_step = 0;
  for (int ball = 0; ball < kBalls; ++ball) {
    Rng rng(derive_seed(0xf119, static_cast<std::uint64_t>(ball)));
    w.reset(derive_seed(0xf119 + 1, static_cast<std::uint64_t>(ball)));
    // Start near a flipper (within reach of its sweep), at any speed up to 25 m/s.
    const FlipperSpec& f = t.flippers[static_cast<std::size_t>(rng.below(2))];
    const double reach = f.length + f.base_radius + 2 * r;
    const Vec2 p0 =
        free_point(w, rng, 1e-4, f.pivot - Vec2(reach, reach), f.pivot + Vec2(reach, reach));
    w.place_ball(p0, random_velocity(rng, rng.uniform() < 0.5 ? 2.0 : kMaxShotSpeed));
    // Random press / release timing: toggles on random steps, several in one step, presses
    // and releases back to back, holds of any length.
    for (int k = 0; k < kSteps && w.ball_in_play(); ++k) {
      const int toggles = rng.uniform() < 0.15 ? static_cast<int>(rng.below(4)) + 1 : 0;
      for (int i = 0; i < toggles && w.ball_in_play(); ++i) {
        const int side = static_cast<int>(rng.below(2));
        w.set_flipper(side, !w.flipper_up(side));
        ++moves;
        if (!w.ball_in_play()) break;
        for (int s = 0; s < 2; ++s) {
          worst_after_move = std::max(worst_after_move, -flipper_gap(w, s));
          ASSERT_GE(flipper_gap(w, s), -1e-6)
              << GetParam() << " ball " << ball << " step " << k << ": a flipper move left the "
              << "ball inside the " << (s == kLeft ? "left" : "right") << " flipper by "
              << -flipper_gap(w, s) * 1e3 << " mm";
        }
      }
      w.step();
      if (!w.ball_in_play()) break;
      for (int s = 0; s < 2; ++s) {
        worst_after_step = std::max(worst_after_step, -flipper_gap(w, s));
        ASSERT_GE(flipper_gap(w, s), -kOverlapTolerance)
            << GetParam() << " ball " << ball << " step " << k << ": inside the "
            << (s == kLeft ? "left" : "right") << " flipper by " << -flipper_gap(w, s) * 1e3
            << " mm after a step";
      }
    }
  }
  std::cout << "[ info ] " << GetParam() << ": " << kBalls << " balls, " << moves
            << " flipper moves; deepest overlap after a move " << worst_after_move * 1e3
            << " mm, after a step " << worst_after_step * 1e3 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(Tables, Stress, ::testing::ValuesIn(testing_support::kShippedTables));

}  // namespace
}  // namespace pinball
