// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The table simulation: one ball, static walls and obstacles, two instant flippers, a fixed
// launcher and a drain. Fixed time step, swept (continuous) collision, seeded jitter.
// Deterministic: the same table, seed and inputs give bit-identical states.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "pinball/core/rng.hpp"
#include "pinball/physics/geometry.hpp"
#include "pinball/physics/table.hpp"

namespace pinball {

// A table element the ball can touch, with its material and scoring.
struct Body {
  enum class Kind : std::uint8_t { kWall, kArc, kObstacle, kFlipper, kDropTarget };
  Kind kind = Kind::kWall;
  int index = 0;  // into the spec's walls / arcs / obstacles / flippers / drop_targets
  double restitution = 0.5;
  double kick = 0;
  int points = 0;
  int group = -1;  // index into TableSpec::bonuses, or -1
  int bonus = 0;   // added to the end-of-ball bonus per scoring contact
};

// A collision that bounced (not a resting contact), recorded during step() / set_flipper().
struct Contact {
  int body = -1;
  double normal_speed = 0;  // m/s, the approach speed along the normal (> 0)
  Vec2 point{0, 0};
  bool operator==(const Contact&) const = default;
};

enum class BallEnd : std::uint8_t { kInPlay, kDrained, kTimeout, kStuck, kEscaped };
const char* to_string(BallEnd e);

enum Side : int { kLeft = 0, kRight = 1 };

// One point of the ball's path: where the ball was and how the flippers stood. With a path
// log attached (World::set_path_log), every move of the ball or of a flipper appends one, so
// a checker can test each straight piece of the path against every shape (InvariantChecker).
struct PathPoint {
  Vec2 p{0, 0};
  std::array<double, 2> angle{0, 0};
  bool start = false;  // a ball was put in play here: no path leads to this point
};

class World {
 public:
  World(const TableSpec& spec, std::uint64_t seed);

  const TableSpec& table() const { return spec_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Shape>& static_shapes() const { return shapes_; }
  std::span<const Shape> flipper_shapes(int side) const { return pose_[side].shapes; }

  // Restarts the RNG stream from `seed` and removes the ball; flippers go to rest.
  void reset(std::uint64_t seed);
  // Takes the ball off the table (after it ended); flippers go to rest; the RNG runs on.
  void remove_ball();
  // Puts a new ball into play at the launcher: a plunge of `strength` in [0, 1] (1: the fixed
  // launcher agents use) at min_speed + (speed - min_speed) strength, times 1 + U(-random, random).
  void launch(double strength = 1.0);
  // A nudge: the ball's velocity changes by `dv` (m/s) at once. No-op without a ball in play.
  void nudge(const Vec2& dv);
  // The longest a ball may stay in play (s) before it ends with "timeout": the table's
  // max_ball_time unless set otherwise (a person's game sets a longer one).
  void set_time_limit(double seconds) { time_limit_ = seconds; }
  double time_limit() const { return time_limit_; }
  // Puts the ball anywhere, in play (tests and tools). Its ball clock restarts.
  void place_ball(const Vec2& position, const Vec2& velocity);

  // Presses (up = true) or releases a flipper. Instant, as in the paper: on a press, if the
  // ball is in the swept sector the flipper strikes it where they first touch, then stands
  // fully extended; on a release it sweeps back to rest the same way. Never leaves the ball
  // inside the flipper.
  void set_flipper(int side, bool up);
  bool flipper_up(int side) const { return up_[side]; }
  // A flipper that met a ball it could not move (pinned against a wall) stops where it met it:
  // its angle is then short of up_angle (or rest_angle) until the next press or release.
  double flipper_angle(int side) const { return angle_[side]; }

  // Advances one fixed time step (table().time_step seconds). No-op without a ball in play.
  void step();

  bool ball_in_play() const { return end_ == BallEnd::kInPlay && has_ball_; }
  bool has_ball() const { return has_ball_; }
  BallEnd ball_end() const { return end_; }
  const Vec2& ball_position() const { return p_; }
  const Vec2& ball_velocity() const { return v_; }
  double ball_time() const { return ball_time_; }  // seconds since this ball was put in play

  // Bouncing contacts since the last clear_contacts().
  const std::vector<Contact>& contacts() const { return contacts_; }
  // Rollovers (indices into the spec's rollovers) the ball entered since clear_contacts().
  const std::vector<int>& rollovers_entered() const { return rollovers_hit_; }
  void clear_contacts() {
    contacts_.clear();
    rollovers_hit_.clear();
  }

  // Drop targets: standing (solid) or down. All stand when the world is reset.
  int drop_target_count() const { return static_cast<int>(drop_up_.size()); }
  bool drop_target_up(int i) const { return drop_up_[static_cast<std::size_t>(i)] != 0; }
  void set_drop_target(int i, bool up) { drop_up_[static_cast<std::size_t>(i)] = up ? 1 : 0; }
  // The drop targets' shapes (index i is drop target i), solid only while standing.
  const std::vector<Shape>& drop_shapes() const { return drop_shapes_; }

  std::uint64_t steps() const { return steps_; }
  // Times something gave the ball energy: a launch or placement, a flipper strike, a kicker.
  std::uint64_t energy_inputs() const { return energy_inputs_; }
  // The energy per unit mass (J/kg, signed) those sources gave the ball in all: each launch or
  // placement, nudge and kicker's bounce adds the change it made to v^2/2 + g y, each press or
  // release the change its sweep made (strikes and the struck ball's flight while the flipper
  // finishes). Nothing else may add energy (InvariantChecker checks it): a bounce, a rest, a
  // slide, a push out of a solid.
  double energy_supplied() const { return energy_supplied_; }
  // Times the ball was pushed out of a solid it was found inside (after a flipper's move), and
  // the longest such push (m). Not in a snapshot: diagnostics for tests.
  std::uint64_t push_outs() const { return push_outs_; }
  double longest_push_out() const { return longest_push_; }
  // Steps whose collision loop hit its iteration cap (the ball then waits out the step).
  std::uint64_t capped_steps() const { return capped_steps_; }
  // Hash of the state that decides what happens next: ball, flippers, ball clock, end reason,
  // RNG and drop targets, bit for bit (not the stuck detector, sensors or counters).
  std::uint64_t state_hash() const;
  Rng& rng() { return rng_; }

  // A snapshot: everything that decides what happens next (ball, ball clock, flippers, drop
  // targets, sensors, RNG, time limit, stuck detector) and the counters and the contacts not
  // yet cleared, bit for bit. Restoring it into a World built from the same table (its
  // jitter may differ: Cheat's model has none) makes that World continue exactly as this one
  // would (physics tests). Not in it: the path log and the broad phase's scratch marks,
  // which never change an outcome. Copyable and comparable (==), like OpenSpiel's
  // State::Clone or ALE's cloneState.
  struct State {
    Rng::State rng{};
    bool has_ball = false;
    BallEnd end = BallEnd::kInPlay;
    Vec2 p{0, 0}, v{0, 0};
    double ball_time = 0;
    Vec2 stuck_anchor{0, 0};
    double stuck_since = 0;
    std::array<bool, 2> up{false, false};
    std::array<double, 2> angle{0, 0};
    double time_limit = 0;
    std::vector<std::uint8_t> drop_up;
    std::vector<std::uint8_t> sensor_inside;
    Vec2 last_noted{0, 0};
    std::vector<Contact> contacts;
    std::vector<int> rollovers_hit;
    std::uint64_t steps = 0, capped_steps = 0, energy_inputs = 0;
    double energy_supplied = 0;
    bool operator==(const State&) const = default;
  };
  State snapshot() const {
    State s;
    save(s);
    return s;
  }
  // snapshot() into an existing State, reusing its buffers (no allocation once warm).
  void save(State& out) const;
  // Puts this World in state `s`. Throws UserError if `s` is of a table with other counts
  // of drop targets or rollovers.
  void restore(const State& s);

  // A ball in open flight, provably clear of everything for the rest of a step, moves without
  // a collision search (the clearance grid, world.cpp). Off, every move searches in full: for
  // tests, which check that the two give the same World bit for bit.
  void set_open_flight(bool on) { open_flight_ = on; }
  // The tests' negative control: every clearance bound of this World (its own copy; other
  // Worlds of the table keep theirs) made `metres` too generous, so that open flight is
  // unsound and the comparison with it off must see a difference. Never in the game.
  void loosen_clearance_for_test(double metres);
  // The same for flipper_beyond's bound: each flipper's reach made `metres` too short.
  void loosen_flipper_reach_for_test(double metres) {
    for (double& g : flipper_grown_) g -= metres;
  }
  // Moves made that way since the World was made (not in a snapshot: it changes no outcome).
  std::uint64_t open_flight_moves() const { return open_moves_; }
  // Times find_hit found a flipper near the path out of its reach and did not search it (not
  // in a snapshot: it changes no outcome).
  std::uint64_t flipper_skips() const { return flipper_skips_; }

  // Appends every move of the ball and of the flippers to `log` (nullptr: off, the default).
  // For checkers and tests; the simulation is the same with it on or off.
  void set_path_log(std::vector<PathPoint>* log) { path_ = log; }

 private:
  void build_static();
  void build_flipper(int side);
  // The earliest contact along p + u t, t in [0, t_max], with the static shapes (except
  // `skip_shape`) and the flippers at their current angles.
  struct Found {
    std::optional<Hit> hit;
    int body = -1;
    int shape = -1;  // index into shapes_, or -1 for a flipper
  };
  // `reach`: static_reach(u, t_max) when the caller has it already (kUnknown: not yet asked).
  Found find_hit(const Vec2& u, double t_max, int skip_shape, int reach = kUnknown);
  // Moves the ball for `duration` seconds, colliding; with gravity (a step) or without (the
  // zero-time flight of a struck ball while the flipper finishes its sweep).
  void advance(double duration, bool gravity);
  enum class Slide : std::uint8_t { kNone, kMoved, kHit };
  // One inscribed chord along the inside of arc shape `k`, gravity (0, gravity_y); see
  // world.cpp. (A scalar, not a Vec2 by reference: that kept advance's gravity in memory,
  // written in halves and read whole, a store-forwarding stall in every step.)
  Slide slide_along(int k, double& remaining, double gravity_y, Found& found);
  // Applies a contact to the ball's velocity; true for a bounce, false for a resting contact.
  bool resolve(const Hit& hit, int body, const Vec2& surface_velocity);
  // Turns flipper `side` from `from` towards `to`, striking the ball; returns where it stopped
  // (`to`, or short of it where it pinned the ball).
  double sweep_flipper(int side, double from, double to);
  void strike(int side, double omega);
  // Turns flipper `side` from `from` to `to` (sweep_flipper), counting the energy it gave, and
  // ends the ball if the struck ball's flight took it off the table; pushes it out otherwise.
  void turn_flipper(int side, double from, double to);
  // Whether flipper `side` stands short of where it is meant to be (up or at rest): stopped by
  // a pinned ball. resume_flipper turns it on from there.
  bool flipper_short(int side) const;
  void resume_flipper(int side);
  bool ball_clear_of_flipper(int side) const;
  // The drain and escape tests (step() and a flipper's move): true if the ball ended.
  bool ended_off_table();
  // After a strike at angle `at`: the ball is given at least the speed that keeps it clear of
  // flipper `side` when that has turned on to `next` (the flipper's surface speed where it
  // pushes), so that a flipper always moves a free ball, wherever it touches it.
  void carry(int side, double at, double next);
  double energy() const { return 0.5 * v_.squaredNorm() + spec_.gravity * p_.y(); }
  void set_angle(int side, double angle);
  void push_out_of_everything();
  void end_ball(BallEnd why);
  void note(bool start = false) {
    if (!sensors_.empty()) sense(start);
    if (path_) path_->push_back(PathPoint{p_, angle_, start});
  }
  // Rollovers entered on the way from the last noted position to the ball's position now.
  void sense(bool start);

  TableSpec spec_;
  Rng rng_;
  std::vector<Body> bodies_;
  std::vector<Shape> shapes_;
  std::array<int, 2> flipper_body_{};

  // Broad phase: a uniform grid over the table; each cell lists the static shapes whose
  // bounds (grown by the ball radius) touch it.
  double cell_ = 0.04;
  Vec2 grid_origin_{0, 0};
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<std::uint32_t> cell_start_;  // size grid_w_ * grid_h_ + 1
  std::vector<std::uint32_t> cell_items_;
  std::vector<std::uint32_t> stamp_;
  struct Box {
    double x0, y0, x1, y1;
    // Whether two boxes overlap (touching counts).
    bool meets(const Box& o) const { return !(x0 > o.x1 || x1 < o.x0 || y0 > o.y1 || y1 < o.y0); }
  };
  // The box of the path p + u t, t in [0, t_max].
  Box path_box(const Vec2& u, double t_max) const;
  std::vector<Box> boxes_;  // per static shape: its bounds grown by the ball's radius
  double inv_cell_ = 25;
  std::uint32_t stamp_now_ = 0;
  // Clearance grid: per fine cell (clear_cell_ wide) a lower bound, over every point of the
  // cell, on how far the ball's surface is from the nearest static shape (capped; see
  // build_clearance). A path shorter than its start cell's bound meets no static shape, so
  // find_hit skips the broad phase for it: a ball in open flight costs a lookup, not a query.
  void build_clearance();
  // Which static shapes the path can meet: none (kNone), only shape k (k >= 0: the ball is
  // near one shape and clear of the others, as when it slides along a wall), or maybe any
  // (kAny: search in full).
  static constexpr int kUnknown = -3, kNone = -2, kAny = -1;
  int static_reach(const Vec2& u, double t_max) const {
    if (!open_flight_) return kAny;
    const double fx = (p_.x() - clear_origin_.x()) * inv_clear_cell_;
    const double fy = (p_.y() - clear_origin_.y()) * inv_clear_cell_;
    // Outside the grid (or not a number): no bound, search in full.
    if (!(fx >= 0 && fy >= 0 && fx < clear_wd_ && fy < clear_rowsd_)) return kAny;
    const std::size_t j =
        static_cast<std::size_t>(static_cast<int>(fy)) * static_cast<std::size_t>(clear_w_) +
        static_cast<std::size_t>(static_cast<int>(fx));
    const double len2 = u.squaredNorm() * (t_max * t_max);
    const double all = clear_all_[j];
    if (len2 < all * all) return kNone;
    const ClearRest& c = clear_rest_[j];
    if (len2 < static_cast<double>(c.others) * c.others) return c.nearest;
    return kAny;
  }
  // True when the path p + u t, t in [0, t_max], meets nothing for certain: clear of the static
  // shapes, and its box apart from both flippers' and every standing drop target's. Then
  // find_hit would find no contact; advance() moves such a ball without asking it. `reach` is
  // set to static_reach(u, t_max), for find_hit when the path is not clear.
  // Defined inline in world.cpp, its only user (advance asks it once a step).
  inline bool path_clear(const Vec2& u, double t_max, int& reach) const;
  double clear_cell_ = 0.0025, inv_clear_cell_ = 400;
  Vec2 clear_origin_{0, 0};
  int clear_w_ = 0, clear_rows_ = 0;
  double clear_wd_ = 0, clear_rowsd_ = 0;  // the same, as doubles for the range test
  // Per cell, the bound over every static shape (`all`, read every step) in one array, and
  // the rest (read only when that bound is too short) in another: the first is a third of
  // the size, so more of it stays in the cache (about 470 KB on a paper table, not 1.4 MB).
  struct ClearRest {
    float others;          // the bound over every static shape but `nearest`
    std::int32_t nearest;  // the shape of the smallest bound, or -1 (none within the cap)
  };
  struct ClearGrid {
    std::vector<float> all;
    std::vector<ClearRest> rest;
  };
  std::shared_ptr<const ClearGrid> clear_;  // shared by Worlds of the same table
  const float* clear_all_ = nullptr;        // clear_'s arrays
  const ClearRest* clear_rest_ = nullptr;
  bool open_flight_ = true;
  std::uint64_t open_moves_ = 0;

  bool has_ball_ = false;
  BallEnd end_ = BallEnd::kInPlay;
  Vec2 p_{0, 0}, v_{0, 0};
  double ball_time_ = 0;
  Vec2 stuck_anchor_{0, 0};
  double stuck_since_ = 0;
  std::array<bool, 2> up_{false, false};
  std::array<double, 2> angle_{0, 0};
  // Whether either flipper stands short (flipper_short): set where an angle changes, read by
  // step(). Derived from up_ and angle_, so not in a snapshot (restore() recomputes it).
  bool any_short_ = false;
  // A flipper's outline at one angle: its axis (cos, sin), the four shapes and their box
  // (grown by the ball's radius).
  struct FlipperPose {
    Vec2 axis{1, 0};
    std::array<Shape, 4> shapes{};
    Box box{};
  };
  std::array<FlipperPose, 2> pose_{};  // each flipper as it stands (at angle_), by build_flipper
  // Each flipper's poses at rest and up, made once: the angles a flipper stands at almost
  // always (the same values build_flipper would compute each time, without the work).
  std::array<FlipperPose, 2> rest_pose_{}, up_pose_{};
  FlipperPose scratch_pose_{};
  const FlipperPose& make_flipper_pose(int side, double angle, FlipperPose& out) const;
  // The same double bit for bit (== would take -0 for +0, whose sine differs in sign).
  static bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
  Vec2 flipper_axis(int side, double angle) const {
    const FlipperSpec& f = spec_.flippers[side];
    if (same_bits(angle, f.rest_angle)) return rest_pose_[side].axis;
    if (same_bits(angle, f.up_angle)) return up_pose_[side].axis;
    return vec2(std::cos(angle), std::sin(angle));
  }
  // Per flipper, flipper_reach_radius (geometry.hpp) for the table's ball: see flipper_beyond.
  std::array<double, 2> flipper_grown_{0, 0};
  // True when no path p + u t, t in [0, t_max], can meet flipper `side` as it stands
  // (flipper_out_of_reach): its four time-of-impact queries would find nothing.
  bool flipper_beyond(int side, const Vec2& u, double t_max) const {
    const FlipperSpec& f = spec_.flippers[side];
    return flipper_out_of_reach(p_, u, t_max, f.pivot, pose_[side].axis, f.length,
                                flipper_grown_[side]);
  }
  std::uint64_t flipper_skips_ = 0;  // by find_hit (a counter in path_clear cost a few %)
  std::vector<Contact> contacts_;
  std::uint64_t steps_ = 0;
  std::uint64_t capped_steps_ = 0;
  std::uint64_t energy_inputs_ = 0;
  double energy_supplied_ = 0;
  std::uint64_t push_outs_ = 0;
  double longest_push_ = 0;
  std::vector<PathPoint>* path_ = nullptr;
  double time_limit_ = 0;
  std::vector<Shape> drop_shapes_;
  std::vector<std::uint8_t> drop_up_;
  std::vector<Box> drop_boxes_;  // grown by the ball's radius
  struct Sensor {
    Vec2 centre{0, 0};
    double radius = 0;
    bool inside = false;
  };
  std::vector<Sensor> sensors_;
  Vec2 last_noted_{0, 0};
  std::vector<int> rollovers_hit_;
};

}  // namespace pinball
