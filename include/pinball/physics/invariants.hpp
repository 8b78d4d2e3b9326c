// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The simulation's invariants, checked from outside the World: the one checker that the soak,
// the stress tests and the fuzzers use. It watches the ball's whole path (a World path log):
// every straight piece of it, and every turn of a flipper, is tested against every solid shape
// with geometry of its own (distances, not the World's time-of-impact code), so a ball that
// crossed anything between two steps is seen even if it ends the step outside.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pinball/physics/world.hpp"

namespace pinball {

class InvariantChecker {
 public:
  // Attaches a path log to `world` (detached again by the destructor). The world must outlive
  // the checker.
  explicit InvariantChecker(World& world);
  ~InvariantChecker();
  InvariantChecker(const InvariantChecker&) = delete;
  InvariantChecker& operator=(const InvariantChecker&) = delete;

  // Checks everything that happened since the last call (call it after every step(), press or
  // release): the state is finite; the ball is inside the playfield and overlaps no shape (by
  // more than rounding); no piece of its path came through a wall, an arc, an obstacle or a
  // flipper in the pose it had then; no flipper turned through the ball; with several balls
  // (multiball), no two overlap, no ball's path came through another (standing where it last
  // was) and no flipper turned through any of them; a flipper pressed or
  // released since the last call stands fully up (or down) unless the ball is pinned against
  // another solid (within kPinTolerance of it); and its energy v^2/2 + g y grew by no more than
  // the World says its energy sources (a launch, a flipper strike, a kicker, a nudge) supplied.
  // Returns a description of the first violation, or nothing.
  std::optional<std::string> check();

  // Forgets the path so far (say, after the ball was removed and a new one placed by a tool).
  void restart();

  // The piece of path from a to b (consecutive points of the log): nothing crossed. Public so
  // tests can show the checker sees a crossing.
  std::optional<std::string> check_piece(const PathPoint& a, const PathPoint& b) const;

  // How far (m) the ball may overlap a shape at the end of a move: rounding and push-out slack.
  static constexpr double kOverlapTolerance = 1e-6;
  // How far (m) a ball that stopped a flipper may be from the solid it is pinned against.
  static constexpr double kPinTolerance = 1e-4;

 private:
  std::optional<std::string> check_state() const;
  std::optional<std::string> check_ball(int ball) const;
  // The three parts of check_piece: the piece against the static shapes, the standing drop
  // targets, and the flippers (the ball's path through one, or one turning through the ball).
  std::optional<std::string> piece_through_statics(const PathPoint& a, const PathPoint& b) const;
  std::optional<std::string> piece_through_drops(const PathPoint& a, const PathPoint& b) const;
  std::optional<std::string> piece_through_flippers(const PathPoint& a, const PathPoint& b) const;
  std::optional<std::string> check_flippers();
  // The distance (m) from the ball's surface to the nearest solid other than flipper `side`.
  // With several balls: of ball `ball`, the others counting as solids.
  double clearance_but(int side, int ball = 0) const;
  // The piece from a to b of ball `ball` against the other balls where they last stood, and a
  // flipper's turn (from angles_ to b.angle) against them.
  std::optional<std::string> piece_through_balls(int ball, const PathPoint& a,
                                                 const PathPoint& b) const;
  void note_point(const PathPoint& pt, std::optional<std::string>& bad);
  double energy() const;

  World& world_;
  std::vector<Vec2> bounds_lo_, bounds_hi_;  // per static shape, grown by the ball's radius
  std::vector<PathPoint> log_;
  // Per ball, the last point of its path (have_: there is one), and the flippers' angles at the
  // last point of any ball.
  std::vector<PathPoint> lasts_;
  std::vector<bool> have_;
  std::array<double, 2> angles_{0, 0};
  double energy_ = 0;
  double supplied_ = 0;  // world_.energy_supplied() at the last check
  bool up_[2] = {false, false};
};

}  // namespace pinball
