// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The static scene of a World (private to src/physics): everything that is made once from the
// table and never changes while balls are played. The resolved table, the bodies and shapes,
// the broad-phase grid, the clearance grid, the flippers' poses at rest and up, the drop
// targets' shapes and the rollovers' circles. Immutable once made and shared (shared_ptr to
// const) by every World of the table and every copy of a World; what changes is World::State.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "pinball/physics/geometry.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {

// Named tolerances of the scene's bounds (m).
// Every box and grid entry is grown by this beyond the ball's radius: a contact that a
// time-of-impact query reports within kContactSlop is never outside a box.
inline constexpr double kBoxSlack = 1e-6;
// A broad-phase cell lists a shape whose reach is within this of the cell's half diagonal.
inline constexpr double kCellSlack = 1e-9;
// Clearance bounds are capped at this (longer than a step's path at any ordinary speed) ...
inline constexpr double kClearCap = 0.03;
// ... and lowered by this margin, far above rounding.
inline constexpr double kClearMargin = 1e-6;

// A flipper's sweep (World::sweep_flipper, and sweep_balls with several balls).
// While a struck ball flies ahead of its flipper, the flipper's remaining sweep is followed
// in turns of this angle (radians): the ball moves, then the flipper catches up.
const double kSweepSlice = deg_to_rad(1.0);
// A strike that finds the flipper less than kStallTurn (radians) further on than the one before
// makes no headway; after kMaxStalls of them in a row the ball is pinned (held against another
// solid, it cannot be moved) and the flipper stops where it meets it. However a sweep goes, it
// strikes at most kMaxStrikesPerSlice times per slice of it, and at least kMinStrikes.
constexpr double kStallTurn = 1e-4;
constexpr int kMaxStalls = 8;
constexpr int kMaxStrikesPerSlice = 4;
constexpr int kMinStrikes = 64;
// carry() sends a struck ball this far (m) clear of the flipper's next pose: beyond the
// contact slop, so that the next slice finds the flipper touching it only if it came back.
constexpr double kCarryGap = 4 * kContactSlop;

// One turn of a flipper from `from` to `to`, as sweep_flipper (one ball) and sweep_balls follow
// it: its direction and speed, its reach, its strike budget and slices, and where it stands
// with the strikes and stalls so far.
struct FlipperTurn {
  FlipperTurn(const FlipperSpec& f, double ball_radius, double from, double to_angle)
      : to(to_angle),
        reach(f.length + std::max(f.base_radius, f.tip_radius) + ball_radius),
        sgn(to_angle > from ? 1.0 : -1.0),
        omega(sgn * f.omega),
        max_strikes(std::max(
            kMinStrikes,
            kMaxStrikesPerSlice * static_cast<int>(std::abs(to_angle - from) / kSweepSlice))),
        angle(from) {}
  const double to, reach, sgn, omega;  // omega: signed, rad/s
  const int max_strikes;
  double angle;  // where the flipper stands
  int strikes = 0, stalls = 0;
  bool first = true;  // before the first touch (the first search is over the whole turn)

  bool going() const { return sgn * (to - angle) > 0; }
  // Within a nanoradian of the end after a touch (found there by rounding): at the end. The
  // ball is then inside the flipper by rounding at most, which the push-out takes care of.
  bool at_end() const { return !first && sgn * (to - angle) <= 1e-9; }
  double slice_end(double a) const {
    return sgn > 0 ? std::min(a + kSweepSlice, to) : std::max(a - kSweepSlice, to);
  }
  // Where the next search for a touch ends: the whole turn first, then a slice.
  double next() const { return first ? to : slice_end(angle); }
  // A slice with no touch: the flipper turned through it.
  void missed(double next_angle) {
    angle = next_angle;
    stalls = 0;
  }
  // A touch at `touch` in the search up to `next_angle`: the flipper stands there. True when
  // the ball is pinned: no headway (less than kStallTurn on, or, a slice cut short by the
  // turn's end, less than a hundredth of the slice) more than kMaxStalls times in a row, or the
  // strike budget spent.
  bool touched(double touch, double next_angle) {
    const double stall_turn = std::min(kStallTurn, 0.01 * std::abs(next_angle - angle));
    stalls = (!first && sgn * (touch - angle) <= stall_turn) ? stalls + 1 : 0;
    first = false;
    angle = touch;
    return stalls > kMaxStalls || ++strikes > max_strikes;
  }
};

// Flipper `f` (body index `body`) at `angle`, for a ball of radius `ball_radius`.
void make_flipper_pose(const FlipperSpec& f, int body, double ball_radius, double angle,
                       FlipperPose& out);

// The clearance grid (scene.cpp): per fine cell a lower bound, over every point of the cell,
// on how far the ball's surface is from the nearest static shape (capped). `all` is read
// every step; `rest` only when that bound is too short (a third of the size, so more of `all`
// stays in the cache).
struct ClearRest {
  float others;          // the bound over every static shape but `nearest`
  std::int32_t nearest;  // the shape of the smallest bound, or -1 (none within the cap)
};
struct ClearGrid {
  std::vector<float> all;
  std::vector<ClearRest> rest;
};

struct StaticScene {
  TableSpec spec;
  std::vector<Body> bodies;   // walls, arcs, obstacles, drop targets, then the two flippers
  std::vector<Shape> shapes;  // the static shapes (walls, arcs, obstacles)
  std::array<int, 2> flipper_body{};

  // Broad phase: a uniform grid over the table; each cell lists the static shapes whose bounds
  // (grown by the ball radius) reach into it.
  double cell = 0.04, inv_cell = 25;
  Vec2 grid_origin{0, 0};
  int grid_w = 0, grid_h = 0;
  std::vector<std::uint32_t> cell_start;  // size grid_w * grid_h + 1
  std::vector<std::uint32_t> cell_items;
  std::vector<Box> boxes;  // per static shape: its bounds grown by the ball's radius

  // The clearance grid: made once per table and process (cached), shared.
  double clear_cell = 0.0025, inv_clear_cell = 400;
  Vec2 clear_origin{0, 0};
  int clear_w = 0, clear_rows = 0;
  double clear_wd = 0, clear_rowsd = 0;  // the same, as doubles for the range test
  std::shared_ptr<const ClearGrid> clear;
  const float* clear_all = nullptr;  // clear's arrays
  const ClearRest* clear_rest = nullptr;

  // Each flipper's poses at rest and up: the angles a flipper stands at almost always.
  std::array<FlipperPose, 2> rest_pose{}, up_pose{};
  // Per flipper, flipper_reach_radius (geometry.hpp) for the table's ball (World::flipper_beyond).
  std::array<double, 2> flipper_grown{0, 0};

  // Drop targets: outside the grid (they come and go), each tested while it stands.
  std::vector<Shape> drop_shapes;
  std::vector<Box> drop_boxes;  // grown by the ball's radius

  // The rollovers' circles (their inside flags are World::State::sensor_inside).
  struct Sensor {
    Vec2 centre{0, 0};
    double radius = 0;
    Box box{};  // the circle's box grown by kBoxSlack: a path whose box misses it misses it
  };
  std::vector<Sensor> sensors;

  // Builds the scene of `spec` (two flippers, resolved).
  static std::shared_ptr<const StaticScene> make(const TableSpec& spec);
  // Points clear_all / clear_rest at `grid`.
  void use_clearance(std::shared_ptr<const ClearGrid> grid);
};

// The same double bit for bit (== would take -0 for +0, whose sine differs in sign).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

[[gnu::always_inline]] inline void World::note(bool start) {
  if (k_.sensors) sense(start);
  if (path_) path_->push_back(PathPoint{s_.p, s_.angle, start, cur_});
}

inline Vec2 World::flipper_axis(int side, double angle) const {
  const FlipperSpec& f = scene_->spec.flippers[side];
  if (same_bits(angle, f.rest_angle)) return scene_->rest_pose[side].axis;
  if (same_bits(angle, f.up_angle)) return scene_->up_pose[side].axis;
  return vec2(std::cos(angle), std::sin(angle));
}

// The hooks the physics tests use to reach inside a World (tests/physics): never in the game.
struct WorldTesting {
  // Off, every move searches in full (no clearance grid): for tests, which check that the two
  // give the same World bit for bit.
  static void set_open_flight(World& w, bool on) { w.open_flight_ = on; }
  // The negative control: every clearance bound of this World (its own copy of the scene;
  // other Worlds of the table keep theirs) made `metres` too generous, so that open flight is
  // unsound and the comparison with it off must see a difference.
  static void loosen_clearance(World& w, double metres);
  // The same for flipper_beyond's bound: each flipper's reach made `metres` too short.
  static void loosen_flipper_reach(World& w, double metres);
  // Moves made in open flight since the World was made; flippers found out of reach and not
  // searched (neither in a snapshot: they change no outcome).
  static std::uint64_t open_flight_moves(const World& w) { return w.open_moves_; }
  static std::uint64_t flipper_skips(const World& w) { return w.flipper_skips_; }
};

}  // namespace pinball
