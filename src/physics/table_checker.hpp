// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The geometric check's Checker (internal to src/physics/table_check*.cpp): its limits, its
// helpers, and the class whose checks are spread over table_check.cpp (the launcher, the
// plunge, the nudge), table_check_reach.cpp (the flood fill from the launcher to the drain,
// and the pockets a drop target closes) and table_check_overlap.cpp (overlapping shapes, a
// flipper sweeping through a shape).
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "pinball/physics/geometry.hpp"
#include "pinball/physics/table_loader.hpp"
#include "table_check.hpp"

namespace pinball::table_check {

// A ball that would start more than this (m) inside a solid is refused; rounding is far less.
constexpr double kLaunchTolerance = 1e-6;
// Overlaps shallower than this (m) are taken for elements meant to touch: no warning.
constexpr double kOverlapTolerance = 1e-4;
// The flood fill's cells: 1 mm, or half the ball radius for a ball under 2 mm, and coarser
// where that would make more than kMaxCells cells.
constexpr double kFinestCell = 1e-3;
constexpr std::size_t kMaxCells = std::size_t{1} << 20;
// Distance evaluations (and pair tests) the whole check may spend. Real tables use a few
// tens of thousands; past this a check is skipped with a warning.
constexpr std::int64_t kMaxEvaluations = 4'000'000;
// Points sampled along one shape near one flipper, at most.
constexpr int kMaxSamples = 4096;
// Warnings kept per table; any more are counted in one last warning.
constexpr std::size_t kMaxWarnings = 20;
// The plunge check: runs of the simulation from the launcher, each from its own seed (a
// bounce's jitter differs), and the steps they may take in all. A shipped table's ball leaves
// its lane in under a thousand steps; past the budget the check is skipped with a warning.
constexpr std::uint64_t kPlungeSeeds = 3;
constexpr std::int64_t kMaxPlungeSteps = 100'000;

inline std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
inline std::string point_text(const Vec2& p) {
  std::ostringstream os;  // not "(" + string: GCC 12 warns falsely on it (PR105329)
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}
inline std::string mm(double metres) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(metres < 1e-3 ? 2 : 1) << metres * 1e3 << " mm";
  return os.str();
}

inline const toml::node* nth(const toml::table& root, std::string_view key, std::size_t i) {
  const toml::node* n = root.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  return a && i < a->size() ? a->get(i) : nullptr;
}
inline std::size_t count(const toml::table& root, std::string_view key) {
  const toml::node* n = root.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  return a ? a->size() : 0;
}
inline const toml::node* key_in(const toml::table& root, std::string_view section,
                                std::string_view key) {
  const toml::node* s = root.get(section);
  const toml::table* t = s ? s->as_table() : nullptr;
  return t ? t->get(key) : nullptr;
}

// Distance from p to the segment [a, b].
inline double segment_point_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + d * u)).norm();
}
// Distance between the segments [a0, a1] and [b0, b1]: 0 when they cross.
inline double segments_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const double d0 = cross(a1 - a0, b0 - a0), d1 = cross(a1 - a0, b1 - a0);
  const double e0 = cross(b1 - b0, a0 - b0), e1 = cross(b1 - b0, a1 - b0);
  if ((d0 < 0) != (d1 < 0) && (e0 < 0) != (e1 < 0)) return 0;
  return std::min({segment_point_distance(a0, b0, b1), segment_point_distance(a1, b0, b1),
                   segment_point_distance(b0, a0, a1), segment_point_distance(b1, a0, a1)});
}

// The flipper's solid at `angle`: signed distance from p (negative inside).
inline double flipper_solid(const Vec2& p, const FlipperSpec& f, double angle) {
  return flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius, angle, nullptr);
}

// Signed distance (up to the inside, which only needs to be negative) from p to the region a
// flipper covers while it turns between rest and up: the union of the capsules at the two
// ends of the sweep and the sector of radius length + tip_radius between them (every capsule
// on the way lies in that union, and the sector's points lie in the capsule along their ray).
inline double sweep_distance(const Vec2& p, const FlipperSpec& f) {
  const double lo = std::min(f.rest_angle, f.up_angle), hi = std::max(f.rest_angle, f.up_angle);
  double d = std::min(flipper_solid(p, f, lo), flipper_solid(p, f, hi));
  const Vec2 q = p - f.pivot;
  double from_lo = std::fmod(std::atan2(q.y(), q.x()) - lo, 2 * kPi);
  if (from_lo < 0) from_lo += 2 * kPi;
  if (from_lo <= hi - lo) d = std::min(d, q.norm() - (f.length + f.tip_radius));
  return d;
}

class Checker {
 public:
  Checker(TableSpec& t, const toml::table& root) : t_(t), root_(root), world_(t, 0) {
    for (std::size_t k = 0; k < world_.bodies().size(); ++k) {
      const Body& b = world_.bodies()[k];
      if (b.kind == Body::Kind::kFlipper) flipper_body_[b.index] = static_cast<int>(k);
    }
    // Every solid as it stands at a launch: the static shapes, then the drop targets (all
    // standing), so that each check over shapes_ treats a target as it treats a wall.
    shapes_ = world_.static_shapes();
    statics_ = shapes_.size();
    shapes_.insert(shapes_.end(), world_.drop_shapes().begin(), world_.drop_shapes().end());
    for (const Shape& s : shapes_) {
      Vec2 lo, hi;
      shape_bounds(s, 0, lo, hi);
      bounds_.emplace_back(lo, hi);
    }
    rest_overlap_.assign(shapes_.size() - statics_, {false, false});
  }

  void run() {
    check_ramps();
    check_launcher();
    Grid g;
    const bool filled = check_reachability(g);
    check_plunge(filled ? &g : nullptr);
    check_nudge();
    check_saucers();
    warn_obstacle_overlaps();
    warn_drop_target_overlaps();
    for (int side = 0; side < 2; ++side) warn_flipper_sweep(side);
    if (suppressed_ > 0) {
      t_.warnings.push_back(at(nullptr) + ": warning: " + std::to_string(suppressed_) +
                            " more warnings like these are not shown");
    }
  }

 private:
  // Cells of the flood fill: bits of Grid::state. A cell no ball's centre can take is marked
  // by what is in the way: a static shape (kBlocked), a standing drop target (kTarget) or a
  // flipper at rest (kFlipper). Each fill has its bit for the cells it reached.
  static constexpr std::uint8_t kBlocked = 1, kSeen = 2, kNearGate = 4, kTarget = 8, kFlipper = 16,
                                kSeenDown = 32, kLane = 64, kOut = 128;
  static constexpr std::uint8_t kSolid = kBlocked | kTarget | kFlipper;
  enum class Until : std::uint8_t { kDone, kDrain, kDrainAndControl };
  struct Fill {
    std::uint8_t solid;  // the bits of the cells it cannot enter
    std::uint8_t seen;   // the bit it marks the cells it reached with
    // false: the cells a ball from the launcher can get to; true: the cells from which a ball
    // can get to the launcher (each move is taken backwards, so a gate is passed from in front).
    bool backward;
    Until until;  // stop as soon as this is reached (kDone: fill everything)
  };
  struct Grid {
    double x0 = 0, y0 = 0, h = 0;
    int nx = 0, ny = 0;
    std::vector<std::uint8_t> state;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> gates;  // (cell, gate shape), sorted
    Vec2 centre(std::size_t c) const {
      return Vec2(x0 + (static_cast<double>(c % nx) + 0.5) * h,
                  y0 + (static_cast<double>(c / nx) + 0.5) * h);
    }
    // The cells [i0, i1) x [j0, j1) that the box [lo, hi] touches, within the grid.
    void range(const Vec2& lo, const Vec2& hi, int& i0, int& i1, int& j0, int& j1) const {
      auto at = [&](double v, double o, int n) {
        return static_cast<int>(std::clamp(std::floor((v - o) / h), -1.0, static_cast<double>(n)));
      };
      i0 = std::max(0, at(lo.x(), x0, nx));
      i1 = std::min(nx, at(hi.x(), x0, nx) + 1);
      j0 = std::max(0, at(lo.y(), y0, ny));
      j1 = std::min(ny, at(hi.y(), y0, ny) + 1);
    }
    // The cell holding p, or -1 outside the grid (or not a number).
    std::int64_t cell(const Vec2& p) const {
      const double fx = (p.x() - x0) / h, fy = (p.y() - y0) / h;
      if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) return -1;
      return static_cast<std::int64_t>(fy) * nx + static_cast<std::int64_t>(fx);
    }
  };
  struct Reach {
    bool drain = false, control = false, complete = false;
    Vec2 lo{0, 0}, hi{0, 0};  // the box of the centres of the cells reached
  };

  std::string at(const toml::node* n) const {
    std::uint32_t line = 1, column = 1;
    if (n && n->source().begin.line != 0) {
      line = n->source().begin.line;
      column = n->source().begin.column;
    }
    return t_.source_path + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
  std::string described(const ElementRef& e) const { return e.name + " (" + at(e.node) + ")"; }
  // Whether the ball collides with shape `s` of shapes_: every shape the World builds today,
  // drop targets standing. A shape it passes through (a rollover sensor) must return false
  // here, or the check would treat it as a wall.
  bool solid([[maybe_unused]] const Shape& s) const { return true; }
  bool is_target(std::size_t k) const { return k >= statics_; }
  ElementRef element(int body) const {
    return element_of(world_.bodies()[static_cast<std::size_t>(body)], t_, root_);
  }
  [[noreturn]] void fail(const toml::node* n, const std::string& what) const {
    throw TableError(at(n) + ": " + what);
  }
  void warn(const toml::node* n, const std::string& what) {
    if (t_.warnings.size() < kMaxWarnings) {
      t_.warnings.push_back(at(n) + ": warning: " + what);
    } else {
      ++suppressed_;
    }
  }
  // True (and counted) when no more warnings are kept: the caller need not build its message.
  bool full() {
    if (t_.warnings.size() < kMaxWarnings) return false;
    ++suppressed_;
    return true;
  }
  // The warning for a check cut short by the budget (once per check).
  void out_of_budget(const std::string& untested) {
    warn(nullptr, "check-table's budget of " + std::to_string(kMaxEvaluations) +
                      " distance evaluations ran out on this table's " +
                      std::to_string(shapes_.size()) + " shapes; not tested: " + untested);
  }
  // Counts `n` evaluations; false once the budget is spent.
  bool spend(std::int64_t n) {
    evaluations_ += n;
    return evaluations_ <= kMaxEvaluations;
  }

  void check_launcher() const;
  [[noreturn]] void fail_launcher(const ElementRef& e, double depth, const char* how) const;
  bool check_reachability(Grid& g);
  bool make_grid(Grid& g);
  template <typename Dist, typename Mark>
  bool cover(const Grid& g, int i0, int i1, int j0, int j1, double thr, Dist&& dist, Mark&& mark);
  bool gate_blocks(const Grid& g, std::uint32_t from, std::uint32_t to) const;
  // Whether a ball's centre may move from cell `from` to its neighbour `to` (no gate in the way).
  bool passes(const Grid& g, std::uint32_t from, std::uint32_t to) const {
    return !(g.state[from] & kNearGate) || !gate_blocks(g, from, to);
  }
  Reach flood(Grid& g, const Fill& f, std::vector<std::uint32_t> seeds = {}) const;
  int blocker(const Grid& g, std::uint32_t c, double thr);
  std::string boundary(const Grid& g, double thr);
  std::string lids(const Grid& g, double thr);
  void warn_pockets(Grid& g, double thr);
  void check_plunge(Grid* g);
  [[noreturn]] void fail_plunge(double speed, double farthest, double when, const char* end) const;
  void check_nudge() const;
  void check_saucers() const;
  // The ramps (table_check_ramps.cpp): a rail or exit gate across another solid is refused.
  void check_ramps();
  int ramp_of(const Shape& s) const;
  double rail_depth(const Shape& r, const Shape& s);
  void warn_obstacle_overlaps();
  void warn_drop_target_overlaps();
  void warn_flipper_sweep(int side);
  bool sweep_hits(const FlipperSpec& f, const Shape& s);

  TableSpec& t_;
  const toml::table& root_;
  World world_;
  std::array<int, 2> flipper_body_{0, 0};
  std::vector<Shape> shapes_;                  // the World's static shapes, then its drop targets
  std::size_t statics_ = 0;                    // how many of shapes_ are static shapes
  std::vector<std::pair<Vec2, Vec2>> bounds_;  // of each of shapes_
  // Per drop target and flipper: the target overlaps the flipper at rest (and was warned of).
  std::vector<std::array<bool, 2>> rest_overlap_;
  std::int64_t evaluations_ = 0;
  std::size_t suppressed_ = 0;
};

}  // namespace pinball::table_check
