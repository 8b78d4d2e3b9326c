// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The table simulation: one ball (or up to kMaxBalls, multiball), static walls and obstacles, two
// instant flippers, a fixed launcher and a drain. Fixed time step, swept (continuous) collision,
// seeded jitter. Deterministic: the same table, seed and inputs give bit-identical states.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "pinball/core/enum_names.hpp"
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

// The most balls a World holds on the table at once (held in saucers or moving).
inline constexpr int kMaxBalls = 4;

// One point of the ball's path: where the ball was and how the flippers stood. With a path
// log attached (World::set_path_log), every move of the ball or of a flipper appends one, so
// a checker can test each straight piece of the path against every shape (InvariantChecker).
struct PathPoint {
  Vec2 p{0, 0};
  std::array<double, 2> angle{0, 0};
  bool start = false;  // a ball was put in play here: no path leads to this point
  int ball = 0;        // which ball (World::ball_position(i)) moved; the flippers are shared
  // Ball `ball` was taken off the table here (lost while others play on): the balls after it
  // are numbered one less from this point on.
  bool gone = false;
};

struct StaticScene;   // the table as made once (src/physics/scene.hpp)
struct FlipperTurn;   // one turn of a flipper (src/physics/scene.hpp)
struct ClearRest;     // a cell of its clearance grid
struct WorldTesting;  // the physics tests' hooks (src/physics/scene.hpp)

// An axis-aligned box (touching counts as meeting).
struct Box {
  double x0, y0, x1, y1;
  bool meets(const Box& o) const { return !(x0 > o.x1 || x1 < o.x0 || y0 > o.y1 || y1 < o.y0); }
};

// A flipper at one angle, as a value: its axis (cos, sin), its outline of four shapes (two
// caps and two flanks: a capsule whose ends differ in radius) and their box grown by the
// ball's radius (make_flipper_pose, src/physics/scene.hpp).
struct FlipperPose {
  Vec2 axis{1, 0};
  std::array<Shape, 4> shapes{};
  Box box{};
};

// The input of a swept query: the ball's path from where it is, p + u t for t in [0, t_max].
struct Sweep {
  Vec2 u{0, 0};
  double t_max = 0;
};

// A World is a shared, immutable StaticScene (the table's shapes and grids, made once and
// shared by copies) plus one State value (everything that changes). Copying a World is cheap;
// save and restore are assignments of the State.
class World {
 public:
  World(const TableSpec& spec, std::uint64_t seed);
  ~World();
  World(const World&) = default;
  World& operator=(const World&) = default;

  const TableSpec& table() const { return *spec_; }
  const std::vector<Body>& bodies() const;
  const std::vector<Shape>& static_shapes() const;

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
  void set_time_limit(double seconds) { s_.time_limit = seconds; }
  double time_limit() const { return s_.time_limit; }
  // Puts the ball anywhere, in play (tests and tools). Its ball clock restarts. Removes any
  // other balls (as launch() does).
  void place_ball(const Vec2& position, const Vec2& velocity);
  // Sets ball `ball`'s velocity to `v` (m/s) at once: a kickback. Counted as an energy input,
  // like a nudge. No-op on a held ball (in a saucer) or without a ball in play; throws
  // UserError for a ball index not on the table.
  void kick(int ball, const Vec2& v);

  // Multiball. Ball 0 is the ball of the one-ball API above and below (ball_position() and so
  // on); the others are numbered in the order they came, and a lost ball's successors move
  // down one. With several balls: each moves in turn within a step, the others standing as
  // solid circles (docs/physics.md, "Multiball"); the time limit is for the whole time balls
  // are in play (ball_time() runs from the launch or place_ball, not from add_ball); the
  // stuck rule is per moving ball; a ball that drains, sticks or escapes while others are in
  // play is taken off and counted (lost_balls()), and only the last ball's end ends the ball
  // in play (ball_end()).
  // Balls on the table, held or moving (0 once remove_ball() or reset() took them off; after
  // the ball in play ended, the ones still on the table).
  int ball_count() const { return s_.has_ball ? 1 + static_cast<int>(s_.others.size()) : 0; }
  // Ball i's position, velocity (m/s) and whether a saucer holds it; i in [0, ball_count()).
  const Vec2& ball_position(int i) const { return i == 0 ? s_.p : other(i).p; }
  const Vec2& ball_velocity(int i) const { return i == 0 ? s_.v : other(i).v; }
  bool ball_held(int i) const { return (i == 0 ? s_.held : other(i).held) >= 0; }
  // Another ball from the trough, auto-plunged as launch(strength) does, while a ball is in
  // play. Returns false and adds nothing when kMaxBalls are on the table already, no ball is
  // in play, or a ball lies within two radii of the launcher (the caller tries again later,
  // as a real trough waits for the shooter lane to clear); a refusal draws nothing from the
  // RNG.
  bool add_ball(double strength = 1.0);
  // Puts another ball at `position` with `velocity` (tests and tools), as place_ball does for
  // the first. Throws UserError with no ball in play, beyond kMaxBalls, or where it would
  // overlap another ball.
  void add_ball_at(const Vec2& position, const Vec2& velocity);
  // How balls left the table while others played on, since clear_contacts() (the last ball's
  // end is ball_end(), not here).
  const std::vector<BallEnd>& lost_balls() const { return s_.lost; }
  int balls_lost() const { return static_cast<int>(s_.lost.size()); }

  // Saucers (TableSpec::saucers). A ball whose centre comes within a saucer's radius at under
  // its max_speed is held at its centre, at rest (no gravity, no stuck rule, no drain), until
  // eject(); it is still in play, and other balls bounce off it. A saucer holds one ball.
  // Saucers that captured a ball since clear_contacts() (indices into the spec's saucers).
  const std::vector<int>& saucers_entered() const { return s_.saucers_hit; }
  bool saucer_holding(int saucer) const;
  // Kicks the ball saucer `saucer` holds out at its eject_speed along eject_angle (turned by
  // U(-jitter, jitter), the table's jitter), counted as an energy input like a kicker. The
  // ball is not captured again before its centre has left the circle. No-op if the saucer
  // holds no ball; throws UserError for an index out of range.
  void eject(int saucer);

  // Presses (up = true) or releases a flipper. Instant, as in the paper: on a press, if the
  // ball is in the swept sector the flipper strikes it where they first touch, then stands
  // fully extended; on a release it sweeps back to rest the same way. Never leaves the ball
  // inside the flipper. Throws UserError for a side other than kLeft or kRight.
  void set_flipper(int side, bool up);
  bool flipper_up(int side) const { return s_.up[side]; }
  // A flipper that met a ball it could not move (pinned against a wall) stops where it met it:
  // its angle is then short of up_angle (or rest_angle) until the next press or release.
  double flipper_angle(int side) const { return s_.angle[side]; }

  // Advances one fixed time step (table().time_step seconds). No-op without a ball in play.
  void step();

  bool ball_in_play() const { return s_.end == BallEnd::kInPlay && s_.has_ball; }
  bool has_ball() const { return s_.has_ball; }
  BallEnd ball_end() const { return s_.end; }
  const Vec2& ball_position() const { return s_.p; }
  const Vec2& ball_velocity() const { return s_.v; }
  double ball_time() const { return s_.ball_time; }  // seconds since this ball was put in play

  // Bouncing contacts with table bodies, from any ball, since the last clear_contacts().
  const std::vector<Contact>& contacts() const { return s_.contacts; }
  // Bouncing contacts of two balls (body -1, the point where they touched) since then.
  const std::vector<Contact>& ball_contacts() const { return s_.ball_hits; }
  // Rollovers (indices into the spec's rollovers) the ball entered since clear_contacts().
  const std::vector<int>& rollovers_entered() const { return s_.rollovers_hit; }
  void clear_contacts() {
    s_.contacts.clear();
    s_.rollovers_hit.clear();
    s_.saucers_hit.clear();
    s_.ball_hits.clear();
    s_.lost.clear();
  }

  // Drop targets: standing (solid) or down. All stand when the world is reset.
  int drop_target_count() const { return static_cast<int>(s_.drop_up.size()); }
  bool drop_target_up(int i) const { return s_.drop_up[static_cast<std::size_t>(i)] != 0; }
  void set_drop_target(int i, bool up) { s_.drop_up[static_cast<std::size_t>(i)] = up ? 1 : 0; }
  // The drop targets' shapes (index i is drop target i), solid only while standing.
  const std::vector<Shape>& drop_shapes() const;

  std::uint64_t steps() const { return s_.steps; }
  // Times something gave the ball energy: a launch or placement, a flipper strike, a kicker.
  std::uint64_t energy_inputs() const { return s_.energy_inputs; }
  // The energy per unit mass (J/kg, signed) those sources gave the ball in all: each launch or
  // placement, nudge and kicker's bounce adds the change it made to v^2/2 + g y, each press or
  // release the change its sweep made (strikes and the struck ball's flight while the flipper
  // finishes). Nothing else may add energy (InvariantChecker checks it): a bounce, a rest, a
  // slide, a push out of a solid.
  double energy_supplied() const { return s_.energy_supplied; }
  // Times the ball was pushed out of a solid it was found inside (after a flipper's move), and
  // the longest such push (m). Not in a snapshot: diagnostics for tests.
  std::uint64_t push_outs() const { return push_outs_; }
  double longest_push_out() const { return longest_push_; }
  // Steps whose collision loop hit its iteration cap (the ball then waits out the step).
  std::uint64_t capped_steps() const { return s_.capped_steps; }
  // Hash of the state that decides what happens next: ball, flippers, ball clock, end reason,
  // RNG and drop targets, bit for bit (not the stuck detector, sensors or counters).
  std::uint64_t state_hash() const;
  Rng& rng() { return s_.rng; }

  // The state: everything that decides what happens next (ball, ball clock, flippers, drop
  // targets, sensors, RNG, time limit, stuck detector) and the counters and the contacts not
  // yet cleared, bit for bit. Restoring it into a World built from the same table (its
  // jitter may differ: Cheat's model has none) makes that World continue exactly as this one
  // would (physics tests). Not in it: the path log and the broad phase's scratch marks,
  // which never change an outcome. Copyable and comparable (==), like OpenSpiel's
  // State::Clone or ALE's cloneState.
  // One ball other than ball 0 (whose fields are State's own p, v, ...): where it is and what
  // the World keeps per ball (the stuck rule's anchor, sensors, saucer).
  struct Ball {
    Vec2 p{0, 0}, v{0, 0};
    Vec2 stuck_anchor{0, 0};
    double stuck_since = 0;
    std::vector<std::uint8_t> sensor_inside;
    Vec2 last_noted{0, 0};
    int held = -1;     // the saucer holding it, or -1
    int leaving = -1;  // the saucer it was ejected from and has not yet left, or -1
    bool operator==(const Ball&) const = default;
  };
  struct State {
    Rng rng{0};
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
    // Multiball and saucers (empty, -1 on a one-ball table).
    int held = -1, leaving = -1;  // ball 0's saucer (Ball::held, Ball::leaving)
    std::vector<Ball> others;     // balls 1, 2, ...
    std::vector<int> saucers_hit;
    std::vector<Contact> ball_hits;
    std::vector<BallEnd> lost;
    bool operator==(const State&) const = default;
  };
  State snapshot() const { return s_; }
  // snapshot() into an existing State, reusing its buffers (no allocation once warm).
  void save(State& out) const { out = s_; }
  // Puts this World in state `s`. Throws UserError if `s` is of a table with other counts
  // of drop targets or rollovers.
  void restore(const State& s);

  // Appends every move of the ball and of the flippers to `log` (nullptr: off, the default).
  // For checkers and tests; the simulation is the same with it on or off.
  void set_path_log(std::vector<PathPoint>* log) { path_ = log; }

 private:
  friend struct WorldTesting;
  // The earliest contact along a sweep from the ball's position, with the static shapes
  // (except `skip_shape`), the standing drop targets and the flippers at their current angles.
  struct Found {
    std::optional<Hit> hit;
    int body = -1;
    int shape = -1;  // index into the static shapes, or -1 for a flipper or drop target
    int ball = -1;   // the other ball met (index into s_.others), or -1
  };
  // `reach`: static_reach(sw) when the caller has it already (kUnknown: not yet asked).
  // kMulti: other balls may be on the table (s_.others), each a solid circle; false is the
  // one-ball path, exactly as before multiball.
  template <bool kMulti = false>
  Found find_hit(const Sweep& sw, int skip_shape, int reach = kUnknown);
  // The other balls (multiball) met along the sweep before f's contact, into f.
  void hit_balls(const Sweep& sw, const Box& path, Found& f) const;
  // Moves the ball for `duration` seconds, colliding; with gravity (a step) or without (the
  // zero-time flight of a struck ball while the flipper finishes its sweep).
  void advance(double duration, bool gravity) { advance_impl<false>(duration, gravity); }
  // kKeepDeep: a contact found overlapping by more than rounding keeps the ball's place
  // (unpushed): the multiball rule, and step_lone's (one ball on a table with saucers, whose
  // move is the multiball one without other balls: <false, true>).
  template <bool kMulti, bool kKeepDeep = kMulti>
  void advance_impl(double duration, bool gravity);
  enum class Slide : std::uint8_t { kNone, kMoved, kHit };
  // One inscribed chord along the inside of arc shape `k`, gravity (0, gravity_y); see
  // world.cpp. (A scalar, not a Vec2 by reference: that kept advance's gravity in memory,
  // written in halves and read whole, a store-forwarding stall in every step.)
  template <bool kMulti>
  Slide slide_along(int k, double& remaining, double gravity_y, Found& found);
  // Applies a contact to the ball's velocity; true for a bounce, false for a resting contact.
  bool resolve(const Hit& hit, int body, const Vec2& surface_velocity);
  // Turns flipper `side` from `from` towards `to`, striking the ball; returns where it stopped
  // (`to`, or short of it where it pinned the ball).
  double sweep_flipper(int side, double from, double to);
  // Whether `turn` of flipper `side` goes on (sweep_flipper, sweep_balls); within a nanoradian
  // of its end after a touch, the flipper is set at the end and it does not.
  bool turning(int side, FlipperTurn& turn);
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
  double energy() const;
  void set_angle(int side, double angle);
  void build_flipper(int side);
  void push_out_of_everything();
  // Multiball (world_balls.cpp). The moving ball is always the one in State's own fields
  // (p, v, ...): select(i) swaps ball i into them (and the ball there back into s_.others), so
  // every one-ball routine works on whichever ball is selected, and s_.others holds exactly the
  // others. Every public entry point leaves ball 0 selected.
  const Ball& other(int i) const;
  void select(int i);
  void swap_ball(Ball& b);
  int ball_of_other(int k) const { return cur_ > 0 && k == cur_ - 1 ? 0 : k + 1; }
  void update_plain();
  void nudge_balls(const Vec2& dv);
  void add_other(const Vec2& position, const Vec2& velocity);
  void step_balls();
  // step_balls for one ball, moving, on a table with saucers: the same move bit for bit,
  // without the loops over balls (the arcade's one-ball step).
  void step_lone();
  void flip_balls(int side, double from, double to);
  double sweep_balls(int side, double from, double to);
  void end_or_lose(int i, BallEnd why);
  std::optional<BallEnd> off_table() const;
  bool resolve_ball(const Hit& hit, int other_ball);
  void capture(const Vec2& from);
  double total_energy();
  bool clear_of_balls(const Vec2& p) const;
  // No ball but the selected one within two radii of p.
  bool others_clear_of(const Vec2& p) const;
  // The contact h, or (in scratch) h without its push out of an overlap (world_balls.cpp).
  const Hit& unpushed(const Hit& h, Hit& scratch) const;
  Vec2 launch_velocity(double strength);
  void end_ball(BallEnd why) { s_.end = why; }
  void note(bool start = false);
  // Rollovers entered on the way from the last noted position to the ball's position now.
  void sense(bool start);

  // Which static shapes a sweep can meet: none (kNone), only shape k (k >= 0: the ball is near
  // one shape and clear of the others, as when it slides along a wall), or maybe any (kAny:
  // search in full). Defined inline in world.cpp.
  static constexpr int kUnknown = -3, kNone = -2, kAny = -1;
  inline int static_reach(const Sweep& sw) const;
  // True when the sweep meets nothing for certain: clear of the static shapes, and its box
  // apart from both flippers' and every standing drop target's. Then find_hit would find no
  // contact; advance() moves such a ball without asking it. `reach` is set to static_reach(sw),
  // for find_hit when the path is not clear. Defined inline in world.cpp, its only user.
  template <bool kMulti>
  inline bool path_clear(const Sweep& sw, int& reach) const;
  // True when no sweep can meet flipper `side` as it stands (flipper_out_of_reach).
  inline bool flipper_beyond(int side, const Sweep& sw) const;
  inline Vec2 flipper_axis(int side, double angle) const;

  // Takes `scene` as this World's, and what it keeps of it by value (spec_, k_): the one place
  // they are set (the constructor, and the tests' hooks that swap the scene).
  void use_scene(std::shared_ptr<const StaticScene> scene);
  std::shared_ptr<const StaticScene> scene_;
  const TableSpec* spec_ = nullptr;  // scene_'s table (copies of a World share the scene)
  // The table's few numbers that every step reads, copied here once from the scene: read
  // through scene_ each costs a load more than a member does (about 1.5% of a step's
  // instructions, BM_PhysicsStep). Never written after construction.
  struct StepConstants {
    double time_step, gravity, ball_radius, rest_speed, jitter;
    double drain_y, width, height, stuck_distance, stuck_time;
    bool sensors, drops;  // whether the table has any rollover sensors, any drop targets
    // The clearance grid (static_reach, every step), as the scene has it.
    Vec2 clear_origin;
    double inv_clear_cell, clear_wd, clear_rowsd;
    int clear_w;
    const float* clear_all;
    const ClearRest* clear_rest;
  };
  StepConstants k_{};
  State s_;
  // Derived from the state (restore() recomputes them). Each flipper's pose as it stands (at
  // s_.angle), and whether either stands short (flipper_short: set where an angle changes,
  // read by step()).
  std::array<FlipperPose, 2> pose_{};
  bool any_short_ = false;
  // One ball in play, not held, and no saucers: step() and the flippers take the one-ball
  // path, as before multiball (set where balls come, go, are held or let go).
  bool plain_ = true;
  int cur_ = 0;                          // the ball in State's own fields (select)
  bool in_sweep_ = false;                // a flipper's sweep is running (sweep_balls)
  std::array<bool, kMaxBalls> swept_{};  // balls set moving by the running sweep
  // Scratch and diagnostics: never change an outcome, not in the state.
  std::vector<std::uint32_t> stamp_;  // the broad phase's marks, per static shape
  std::uint32_t stamp_now_ = 0;
  bool open_flight_ = true;
  std::uint64_t open_moves_ = 0;
  std::uint64_t flipper_skips_ = 0;  // by find_hit (a counter in path_clear cost a few %)
  std::uint64_t push_outs_ = 0;
  double longest_push_ = 0;
  std::vector<PathPoint>* path_ = nullptr;
};

}  // namespace pinball
