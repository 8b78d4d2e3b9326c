// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The geometric check of a parsed table. It builds the World from the table, so it tests the
// very shapes the simulation collides with (drop targets standing, as at every launch):
//   - errors: a ball that would start inside a solid; a launcher from which no ball can reach
//     the drain (a flood fill of the positions the ball's centre can take); a launch at full
//     strength that cannot leave the shooter lane (the simulation itself, run from the
//     launcher); a nudge window that can never give a tilt warning;
//   - warnings: obstacles and drop targets overlapping other shapes, flippers sweeping through
//     shapes, a control region no ball can enter.
// Every loop is bounded (kMaxCells, kMaxEvaluations, kMaxSamples, kMaxPlungeSteps), so any
// accepted input is checked in a few tens of milliseconds at most.
#include "table_check.hpp"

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

namespace pinball {

namespace {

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

std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
std::string point_text(const Vec2& p) {
  std::ostringstream os;  // not "(" + string: GCC 12 warns falsely on it (PR105329)
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}
std::string mm(double metres) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(metres < 1e-3 ? 2 : 1) << metres * 1e3 << " mm";
  return os.str();
}

const toml::node* nth(const toml::table& root, std::string_view key, std::size_t i) {
  const toml::node* n = root.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  return a && i < a->size() ? a->get(i) : nullptr;
}
std::size_t count(const toml::table& root, std::string_view key) {
  const toml::node* n = root.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  return a ? a->size() : 0;
}
const toml::node* key_in(const toml::table& root, std::string_view section, std::string_view key) {
  const toml::node* s = root.get(section);
  const toml::table* t = s ? s->as_table() : nullptr;
  return t ? t->get(key) : nullptr;
}

// Distance from p to the segment [a, b].
double segment_point_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + d * u)).norm();
}
// Distance between the segments [a0, a1] and [b0, b1]: 0 when they cross.
double segments_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const double d0 = cross(a1 - a0, b0 - a0), d1 = cross(a1 - a0, b1 - a0);
  const double e0 = cross(b1 - b0, a0 - b0), e1 = cross(b1 - b0, a1 - b0);
  if ((d0 < 0) != (d1 < 0) && (e0 < 0) != (e1 < 0)) return 0;
  return std::min({segment_point_distance(a0, b0, b1), segment_point_distance(a1, b0, b1),
                   segment_point_distance(b0, a0, a1), segment_point_distance(b1, a0, a1)});
}

// The flipper's solid at `angle`: signed distance from p (negative inside).
double flipper_solid(const Vec2& p, const FlipperSpec& f, double angle) {
  return flipper_distance(p, f.pivot, f.length, f.base_radius, f.tip_radius, angle, nullptr);
}

// Signed distance (up to the inside, which only needs to be negative) from p to the region a
// flipper covers while it turns between rest and up: the union of the capsules at the two
// ends of the sweep and the sector of radius length + tip_radius between them (every capsule
// on the way lies in that union, and the sector's points lie in the capsule along their ray).
double sweep_distance(const Vec2& p, const FlipperSpec& f) {
  const double lo = std::min(f.rest_angle, f.up_angle), hi = std::max(f.rest_angle, f.up_angle);
  double d = std::min(flipper_solid(p, f, lo), flipper_solid(p, f, hi));
  const Vec2 q = p - f.pivot;
  double from_lo = std::fmod(std::atan2(q.y(), q.x()) - lo, 2 * kPi);
  if (from_lo < 0) from_lo += 2 * kPi;
  if (from_lo <= hi - lo) d = std::min(d, q.norm() - (f.length + f.tip_radius));
  return d;
}

}  // namespace

ElementRef element_of(const Body& b, const TableSpec& t, const toml::table& root) {
  const auto i = static_cast<std::size_t>(b.index);
  const std::string n = std::to_string(i);
  switch (b.kind) {
    case Body::Kind::kWall:
      return {"wall[" + n + "]", nth(root, "wall", i)};
    case Body::Kind::kArc:
      return {"arc[" + n + "]", nth(root, "arc", i)};
    case Body::Kind::kObstacle: {
      // The loader reads every [[obstacle]], then every [[post]], into t.obstacles.
      const std::size_t obstacles = count(root, "obstacle");
      ElementRef e = i < obstacles ? ElementRef{"obstacle[" + n + "]", nth(root, "obstacle", i)}
                                   : ElementRef{"post[" + std::to_string(i - obstacles) + "]",
                                                nth(root, "post", i - obstacles)};
      if (i < t.obstacles.size() && t.obstacles[i].name != e.name) {
        e.name += " '" + t.obstacles[i].name + "'";
      }
      return e;
    }
    case Body::Kind::kDropTarget: {
      ElementRef e{"drop_target[" + n + "]", nth(root, "drop_target", i)};
      if (i < t.drop_targets.size() && t.drop_targets[i].name != e.name) {
        e.name += " '" + t.drop_targets[i].name + "'";
      }
      return e;
    }
    case Body::Kind::kFlipper: {
      // t.flippers holds the left one first; the file may hold them either way round.
      const std::string& side = t.flippers.at(i).side;
      for (std::size_t k = 0; k < count(root, "flipper"); ++k) {
        const toml::node* f = nth(root, "flipper", k);
        const toml::node* s = f->as_table() ? f->as_table()->get("side") : nullptr;
        if (s && s->as_string() && s->as_string()->get() == side) {
          return {"flipper[" + std::to_string(k) + "] (" + side + ")", f};
        }
      }
      return {"the " + side + " flipper", nullptr};
    }
  }
  return {"an element", nullptr};
}

namespace {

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
    check_launcher();
    Grid g;
    const bool filled = check_reachability(g);
    check_plunge(filled ? &g : nullptr);
    check_nudge();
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

// ---- errors: a ball that starts inside a solid ------------------------------------------------

void Checker::fail_launcher(const ElementRef& e, double depth, const char* how) const {
  fail(key_in(root_, "launcher", "position"),
       "[launcher].position " + point_text(t_.launcher.position) + ": the ball would start " +
           mm(depth) + " inside " + described(e) + how +
           "; move the launcher or the element so that the ball starts clear of every solid");
}

void Checker::check_launcher() const {
  const Vec2& p = t_.launcher.position;
  const double r = t_.ball_radius;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    if (!solid(s)) continue;
    // A gate is solid only from its left side (WallSpec::one_way); from behind it is open.
    if (s.one_way && cross(s.b - s.a, p - s.a) < 0) continue;
    const double depth = r - signed_distance(p, s);
    if (depth > kLaunchTolerance) {
      fail_launcher(element(s.body), depth, is_target(k) ? ", which stands at every launch" : "");
    }
  }
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
    for (const bool up : {false, true}) {
      const double depth = r - flipper_solid(p, f, up ? f.up_angle : f.rest_angle);
      if (depth > kLaunchTolerance) {
        fail_launcher(element(flipper_body_[static_cast<std::size_t>(side)]), depth,
                      up ? " when it is up" : " at rest");
      }
    }
  }
}

// ---- errors: no way from the launcher to the drain --------------------------------------------

// The grid over every position the ball's centre may take without escaping: x in
// [-r, width + r], y from just below the drain to height + r.
bool Checker::make_grid(Grid& g) {
  const double r = t_.ball_radius;
  const double w = t_.width + 2 * r, top = t_.height + r;
  double h = std::min(kFinestCell, r / 2);
  h = std::max(h, std::sqrt(w * (top - t_.drain_y) / static_cast<double>(kMaxCells)));
  for (;;) {  // the 2 h below the drain and the rounding up may still need a little more
    g.h = h;
    g.x0 = -r;
    g.y0 = t_.drain_y - 2 * h;
    g.nx = static_cast<int>(std::ceil(w / h));
    g.ny = static_cast<int>(std::ceil((top - g.y0) / h));
    if (static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) <= kMaxCells) break;
    h *= 1.05;
  }
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  g.state.assign(cells, 0);
  return spend(static_cast<std::int64_t>(cells / 16));
}

// Calls mark(cell) for every cell of [i0, i1) x [j0, j1) whose centre c has dist(c) < thr.
// `dist` changes by at most the distance moved (a distance function), so one evaluation at a
// block's middle settles the whole block when it is far from thr. False once over budget.
template <typename Dist, typename Mark>
bool Checker::cover(const Grid& g, int i0, int i1, int j0, int j1, double thr, Dist&& dist,
                    Mark&& mark) {
  if (i0 >= i1 || j0 >= j1) return true;
  if (!spend(1)) return false;
  const Vec2 mid(g.x0 + 0.5 * (i0 + i1) * g.h, g.y0 + 0.5 * (j0 + j1) * g.h);
  const double di = i1 - i0 - 1, dj = j1 - j0 - 1;
  const double reach = 0.5 * g.h * std::sqrt(di * di + dj * dj);
  const double d = dist(mid);
  if (d - reach >= thr) return true;
  if (d + reach < thr) {
    if (!spend(static_cast<std::int64_t>(i1 - i0) * (j1 - j0) / 16)) return false;
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) mark(static_cast<std::uint32_t>(j * g.nx + i));
    }
    return true;
  }
  if (i1 - i0 >= j1 - j0) {
    const int m = (i0 + i1) / 2;
    return cover(g, i0, m, j0, j1, thr, dist, mark) && cover(g, m, i1, j0, j1, thr, dist, mark);
  }
  const int m = (j0 + j1) / 2;
  return cover(g, i0, i1, j0, m, thr, dist, mark) && cover(g, i0, i1, m, j1, thr, dist, mark);
}

// A move between neighbouring cells that crosses a gate from its left (solid) side to its
// right. A centre on the line counts as on the left, as in toi_segment.
bool Checker::gate_blocks(const Grid& g, std::uint32_t from, std::uint32_t to) const {
  const Vec2 a = g.centre(from), b = g.centre(to);
  auto it = std::lower_bound(g.gates.begin(), g.gates.end(), std::make_pair(from, 0u));
  for (; it != g.gates.end() && it->first == from; ++it) {
    const Shape& s = shapes_[it->second];
    const Vec2 ab = s.b - s.a;
    const double da = cross(ab, a - s.a), db = cross(ab, b - s.a);
    if (da < 0 || db >= 0) continue;
    const Vec2 x = a + (b - a) * (da / (da - db));
    const double along = (x - s.a).dot(ab) / ab.squaredNorm();
    if (along >= 0 && along <= 1) return true;
  }
  return false;
}

// A scanline fill over the cells free of f.solid, through the moves gates allow (taken
// backwards for a backward fill), marking them f.seen: from the launcher's cell, or from
// `seeds` if there are any.
Checker::Reach Checker::flood(Grid& g, const Fill& f, std::vector<std::uint32_t> seeds) const {
  Reach r;
  if (seeds.empty()) {
    const Vec2& p = t_.launcher.position;
    const auto ci = std::clamp(static_cast<int>((p.x() - g.x0) / g.h), 0, g.nx - 1);
    const auto cj = std::clamp(static_cast<int>((p.y() - g.y0) / g.h), 0, g.ny - 1);
    const auto start = static_cast<std::uint32_t>(cj * g.nx + ci);
    // The launcher is clear of every solid, so its cell is free (were it marked by rounding).
    g.state[start] &= static_cast<std::uint8_t>(~kSolid);
    seeds.push_back(start);
  }
  r.lo = r.hi = g.centre(seeds.front());
  const std::uint8_t closed = f.solid | f.seen;
  auto open = [&](std::uint32_t c) { return !(g.state[c] & closed); };
  // Whether the fill goes on from cell `from` to its neighbour `to`.
  auto move = [&](std::uint32_t from, std::uint32_t to) {
    return f.backward ? passes(g, to, from) : passes(g, from, to);
  };
  while (!seeds.empty()) {
    const std::uint32_t s = seeds.back();
    seeds.pop_back();
    if (g.state[s] & closed) continue;
    g.state[s] |= f.seen;
    // The span of the seed's row that moves to the left and to the right reach.
    const std::uint32_t row = s - s % g.nx;
    std::uint32_t a = s, b = s;
    while (a > row && open(a - 1) && move(a, a - 1)) g.state[--a] |= f.seen;
    while (b + 1 < row + g.nx && open(b + 1) && move(b, b + 1)) g.state[++b] |= f.seen;
    const Vec2 lo = g.centre(a), hi = g.centre(b);
    r.lo = r.lo.cwiseMin(lo);
    r.hi = r.hi.cwiseMax(hi);
    r.drain = r.drain || lo.y() < t_.drain_y;
    if (!r.control && t_.control.y0 <= lo.y() && lo.y() <= t_.control.y1 &&
        lo.x() <= t_.control.x1 && hi.x() >= t_.control.x0) {
      r.control = true;
    }
    if ((f.until == Until::kDrain && r.drain) ||
        (f.until == Until::kDrainAndControl && r.drain && r.control)) {
      return r;
    }
    // Seeds in the rows above and below: the first cell of each run that a move up (down)
    // from the span enters, and any cell the run's previous one cannot move on to.
    for (const int dj : {-1, 1}) {
      const int j = static_cast<int>(row / g.nx) + dj;
      if (j < 0 || j >= g.ny) continue;
      bool prev = false;
      for (std::uint32_t c = a; c <= b; ++c) {
        const auto n = static_cast<std::uint32_t>(static_cast<int>(c) + dj * g.nx);
        const bool ok = open(n) && move(c, n);
        if (ok && !(prev && move(n - 1, n))) seeds.push_back(n);
        prev = ok;
      }
    }
  }
  r.complete = true;
  return r;
}

// What blocks cell c (a cell the fill could not enter): the first element whose solid comes
// within the fill's threshold of its centre, or -1.
int Checker::blocker(const Grid& g, std::uint32_t c, double thr) {
  const Vec2 x = g.centre(c);
  const double r = t_.ball_radius;
  const auto& shapes = shapes_;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (!spend(1)) return -1;
    const auto& [lo, hi] = bounds_[k];
    if (!solid(shapes[k]) || shapes[k].one_way || x.x() < lo.x() - r || x.x() > hi.x() + r ||
        x.y() < lo.y() - r || x.y() > hi.y() + r) {
      continue;
    }
    if (signed_distance(x, shapes[k]) < thr) return shapes[k].body;
  }
  for (std::size_t side = 0; side < 2; ++side) {
    const FlipperSpec& f = t_.flippers[side];
    if (flipper_solid(x, f, f.rest_angle) < thr) return flipper_body_[side];
  }
  return -1;
}

// The elements that bound the region a fill reached, for the message: those that hold the
// ball up lowest first (for a table that does not drain, they are where to look).
std::string Checker::boundary(const Grid& g, double thr) {
  const double none = std::numeric_limits<double>::infinity();
  std::vector<double> lowest(world_.bodies().size(), none);  // of the cells each one blocks
  for (std::uint32_t c = 0; c < g.state.size(); ++c) {
    if (!(g.state[c] & kSeen)) continue;
    const int i = static_cast<int>(c % g.nx), j = static_cast<int>(c / g.nx);
    const double y = g.y0 + (j + 0.5) * g.h;
    const std::array<std::pair<int, int>, 4> next{{{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}}};
    for (const auto& [ni, nj] : next) {
      if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
      const auto n = static_cast<std::uint32_t>(nj * g.nx + ni);
      if (g.state[n] & kSeen) continue;
      if (g.state[n] & kSolid) {
        const int b = blocker(g, n, thr);
        if (b >= 0) lowest[static_cast<std::size_t>(b)] = std::min(lowest[b], y);
      } else if ((g.state[c] & kNearGate) && gate_blocks(g, c, n)) {
        auto it = std::lower_bound(g.gates.begin(), g.gates.end(), std::make_pair(c, 0u));
        for (; it != g.gates.end() && it->first == c; ++it) {
          const auto b = static_cast<std::size_t>(shapes_[it->second].body);
          lowest[b] = std::min(lowest[b], y);
        }
      }
    }
  }
  std::vector<std::size_t> order;
  for (std::size_t b = 0; b < lowest.size(); ++b) {
    if (lowest[b] < none) order.push_back(b);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return lowest[a] < lowest[b]; });
  std::string out;
  for (std::size_t k = 0; k < order.size() && k < 6; ++k) {
    out += (k ? ", " : "") + described(element(static_cast<int>(order[k])));
  }
  if (order.size() > 6) out += " and " + std::to_string(order.size() - 6) + " more";
  return out.empty() ? "the edges of the playfield" : out;
}

// The drop targets that close the region the fill with them standing reached (kSeen): those
// next to a cell it reached, for the message ("drop_target[0] (file:line:column), ...").
std::string Checker::lids(const Grid& g, double thr) {
  std::vector<bool> named(shapes_.size(), false);
  for (std::uint32_t c = 0; c < g.state.size(); ++c) {
    if (!(g.state[c] & kSeen)) continue;
    const int i = static_cast<int>(c % g.nx), j = static_cast<int>(c / g.nx);
    const std::array<std::pair<int, int>, 4> next{{{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}}};
    for (const auto& [ni, nj] : next) {
      if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
      const auto n = static_cast<std::uint32_t>(nj * g.nx + ni);
      if (!(g.state[n] & kTarget) || (g.state[n] & kSeen)) continue;
      for (std::size_t k = statics_; k < shapes_.size(); ++k) {
        if (!named[k] && spend(1) && signed_distance(g.centre(n), shapes_[k]) < thr) {
          named[k] = true;
        }
      }
    }
  }
  std::string out;
  int listed = 0;
  for (std::size_t k = statics_; k < shapes_.size(); ++k) {
    if (named[k]) out += (listed++ ? ", " : "") + described(element(shapes_[k].body));
  }
  return listed == 0   ? "the standing drop targets close the way"
         : listed == 1 ? out + " closes the way while it stands"
                       : out + " close the way while they stand";
}

// Fills `g` and refuses the table if no ball from the launcher can reach the drain. False when
// the budget ran out before the grid was made (then `g` is not to be used).
bool Checker::check_reachability(Grid& g) {
  bool within_budget = make_grid(g);
  const double r = t_.ball_radius;
  // A cell is blocked only if no point of it is a free centre: its centre is closer than
  // r - (half its diagonal) to a solid. So a path of free centres always runs through free
  // cells, and the fill never refuses a table on which a ball can pass.
  const double thr = r - g.h * std::sqrt(0.5) - 2 * kLaunchTolerance;
  const auto& shapes = shapes_;
  auto range = [&](const Vec2& lo, const Vec2& hi, int& i0, int& i1, int& j0, int& j1) {
    g.range(lo, hi, i0, i1, j0, j1);
  };
  for (std::size_t k = 0; k < shapes.size() && within_budget; ++k) {
    const Shape& s = shapes[k];
    if (!solid(s)) continue;
    Vec2 lo, hi;
    int i0, i1, j0, j1;
    if (s.one_way) {
      // A gate blocks no cell: it blocks the moves that cross it from its left (gate_blocks),
      // which can only start from a cell within one cell of it.
      shape_bounds(s, g.h, lo, hi);
      range(lo, hi, i0, i1, j0, j1);
      within_budget = cover(
          g, i0, i1, j0, j1, g.h * (1 + 1e-9),
          [&](const Vec2& x) { return signed_distance(x, s) + s.half_thickness; },
          [&](std::uint32_t c) {
            g.state[c] |= kNearGate;
            g.gates.emplace_back(c, static_cast<std::uint32_t>(k));
            spend(4);  // pairs are memory and a sort: at most about 2^20 of them
          });
      continue;
    }
    shape_bounds(s, r, lo, hi);
    range(lo, hi, i0, i1, j0, j1);
    const std::uint8_t bit = is_target(k) ? kTarget : kBlocked;
    within_budget = cover(
        g, i0, i1, j0, j1, thr, [&](const Vec2& x) { return signed_distance(x, s); },
        [&](std::uint32_t c) { g.state[c] |= bit; });
  }
  for (int side = 0; side < 2 && within_budget; ++side) {
    const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
    const double reach = std::max(f.base_radius, f.length + f.tip_radius) + r;
    int i0, i1, j0, j1;
    range(f.pivot - Vec2(reach, reach), f.pivot + Vec2(reach, reach), i0, i1, j0, j1);
    within_budget = cover(
        g, i0, i1, j0, j1, thr, [&](const Vec2& x) { return flipper_solid(x, f, f.rest_angle); },
        [&](std::uint32_t c) { g.state[c] |= kFlipper; });
  }
  if (!within_budget) {
    out_of_budget("whether a ball can reach the drain");
    return false;
  }
  std::sort(g.gates.begin(), g.gates.end());
  // The drop targets standing, as they all do at every launch (all of it, for warn_pockets).
  const bool targets = statics_ < shapes_.size();
  const Reach reach =
      flood(g, Fill{kSolid, kSeen, false, targets ? Until::kDone : Until::kDrainAndControl});
  if (!reach.drain) {
    // With the targets down a ball would get there: name the ones that close the way.
    const bool lidded =
        targets && flood(g, Fill{kBlocked | kFlipper, kSeenDown, false, Until::kDrain}).drain;
    fail(key_in(root_, "launcher", "position"),
         "no ball can reach the drain from the launcher at " + point_text(t_.launcher.position) +
             ": the ball's centre can reach only [" + num(reach.lo.x()) + ", " + num(reach.hi.x()) +
             "] x [" + num(reach.lo.y()) + ", " + num(reach.hi.y()) + "], held in by " +
             boundary(g, thr) + ", and never gets below y = " + num(reach.lo.y()) +
             " ([drain].y = " + num(t_.drain_y) + "); " +
             (lidded ? lids(g, thr) +
                           ", and every drop target stands at each launch (with the drop targets "
                           "down a ball could reach the drain)"
                     : "somewhere on the way a passage is narrower than the ball (" + mm(2 * r) +
                           " across) or closed"));
  }
  if (reach.complete && !reach.control) {
    warn(key_in(root_, "control", "region"),
         "[control].region: no ball from the launcher can get into it, so agents are never "
         "asked to decide");
  }
  if (targets) warn_pockets(g, thr);
  return true;
}

// ---- errors: a pocket that a drop target closes -------------------------------------------------

// A target of a bank stands up again while the ball is in play (when its bank is complete), so
// a ball that got behind it while it was down may find the way out closed for the rest of the
// ball. Such a pocket is found from the cells the fill with the targets standing reached
// (kSeen, all of them): a fill from the bank targets next to them, through the targets but not
// back into those cells (kSeenDown), gives the cells a ball gets to only through a target that
// is down; those from which no way leads to the drain with the targets standing (a backward
// fill from the cells below the drain, kOut, made only if there are any) are the pocket. Each
// bank target next to one refuses the table (issue 28: such a cup held 95 of 300 balls; a
// target never stands up onto a ball, and this is the trap that rule cannot prevent). (A lone
// target stays down until the next ball, so a pocket behind it alone stays open.)
void Checker::warn_pockets(Grid& g, double thr) {
  const double r = t_.ball_radius;
  std::vector<std::size_t> bank;  // the bank targets, as indices into shapes_
  for (std::size_t k = statics_; k < shapes_.size(); ++k) {
    const auto d = static_cast<std::size_t>(world_.bodies()[shapes_[k].body].index);
    if (!t_.drop_targets[d].group.empty()) bank.push_back(k);
  }
  // Calls f(cell, its neighbours) for each cell near bank target k (none once over budget).
  auto near = [&](std::size_t k, auto&& f) {
    int i0, i1, j0, j1;
    g.range(bounds_[k].first - Vec2(r, r), bounds_[k].second + Vec2(r, r), i0, i1, j0, j1);
    if (i0 >= i1 || j0 >= j1 || !spend(static_cast<std::int64_t>(i1 - i0) * (j1 - j0) / 16)) {
      return;
    }
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        std::array<std::int64_t, 4> next{-1, -1, -1, -1};
        if (i > 0) next[0] = j * g.nx + i - 1;
        if (i + 1 < g.nx) next[1] = j * g.nx + i + 1;
        if (j > 0) next[2] = (j - 1) * g.nx + i;
        if (j + 1 < g.ny) next[3] = (j + 1) * g.nx + i;
        f(static_cast<std::uint32_t>(j * g.nx + i), next);
      }
    }
  };
  std::vector<std::uint32_t> seeds;  // bank targets' cells a ball can move into from kSeen
  auto over = [&] {
    if (evaluations_ <= kMaxEvaluations) return false;
    out_of_budget("whether a drop target closes a pocket");
    return true;
  };
  for (const std::size_t k : bank) {
    near(k, [&](std::uint32_t c, const auto& next) {
      if ((g.state[c] & (kSolid | kSeen)) != kTarget) return;
      for (const std::int64_t n : next) {
        if (n >= 0 && (g.state[n] & kSeen) && passes(g, static_cast<std::uint32_t>(n), c)) {
          seeds.push_back(c);
          return;
        }
      }
    });
  }
  if (over() || seeds.empty()) return;
  flood(g, Fill{kBlocked | kFlipper | kSeen, kSeenDown, false, Until::kDone}, std::move(seeds));
  // The cells beside a target that the ball gets to only through a target: none, no pocket.
  auto behind = [&](std::uint32_t c) { return (g.state[c] & (kSeenDown | kTarget)) == kSeenDown; };
  bool any = false;
  for (const std::size_t k : bank) {
    near(k, [&](std::uint32_t c, const auto&) { any = any || behind(c); });
  }
  if (over() || !any) return;
  std::vector<std::uint32_t> drains;
  for (int j = 0; j < g.ny && g.y0 + (j + 0.5) * g.h < t_.drain_y; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const auto c = static_cast<std::uint32_t>(j * g.nx + i);
      if (!(g.state[c] & kSolid)) drains.push_back(c);
    }
  }
  if (!drains.empty()) flood(g, Fill{kSolid, kOut, true, Until::kDone}, std::move(drains));
  for (const std::size_t k : bank) {
    std::int64_t pocket = -1;  // a cell of the pocket beside target k
    near(k, [&](std::uint32_t c, const auto& next) {
      if (pocket >= 0 || !behind(c) || (g.state[c] & kOut)) return;
      for (const std::int64_t n : next) {
        if (n >= 0 && (g.state[n] & kTarget) && spend(1) &&
            signed_distance(g.centre(static_cast<std::size_t>(n)), shapes_[k]) < thr) {
          pocket = c;
          return;
        }
      }
    });
    if (over()) return;
    if (pocket < 0 || full()) continue;
    const ElementRef e = element(shapes_[k].body);
    fail(e.node, e.name + " closes a pocket: while it is down a ball can get behind it (to " +
                     point_text(g.centre(static_cast<std::size_t>(pocket))) +
                     ", for one), and once its bank stands it up again no way leads from there "
                     "to the drain, so the ball would be held there until it is stuck; open the "
                     "pocket, or take the target out of its bank");
  }
}

// ---- errors: a launch that cannot leave the shooter lane ---------------------------------------

// The game rolls a ball back when it lies still at the launcher after its launch
// (launch_rolled_back, table.hpp): it is taken off and waits to be launched again. If no launch
// at full strength leaves the shooter lane, every ball is rolled back for ever and no ball is
// ever played (eval never ends). So the simulation itself is run from the launcher, at full
// strength and the low end of [launcher].random, flippers at rest and drop targets standing,
// until the game's rule would roll the ball back (refused), its ball ends, or it has left the
// lane: got to a cell from which no way leads back to the launcher (a backward fill over the
// grid, drop targets and flippers left out, so that it holds every way back, however the
// targets and flippers stand). Only a bounce draws jitter, so a run with one is repeated from
// other seeds; without the grid (over budget) only the roll-back or the ball's end decide.
void Checker::check_plunge(Grid* g) {
  const LauncherSpec& l = t_.launcher;
  // A lane: the cells from which a ball can get back to the launcher, when no ball can get
  // there from the drain (a gate closes it, as on the shipped tables). A ball whose ball ends
  // in it, stuck or on timeout, never left it either.
  const bool lane = g && !flood(*g, Fill{kBlocked, kLane, true, Until::kDone}).drain;
  // Out of the lane: in a free cell (not one marked by rounding) from which the backward fill
  // found no way to the launcher.
  auto left_lane = [&](const Vec2& p) {
    const std::int64_t c = g ? g->cell(p) : -1;
    return c >= 0 && !(g->state[static_cast<std::size_t>(c)] & (kLane | kBlocked));
  };
  const Vec2 dir(std::cos(l.direction), std::sin(l.direction));
  const double speed = l.speed * (1 - l.random);
  std::int64_t steps = 0;
  for (std::uint64_t seed = 0; seed < kPlungeSeeds; ++seed) {
    world_.reset(seed);
    world_.place_ball(l.position, dir * speed);
    bool bounced = false;
    double farthest = 0;
    while (world_.ball_in_play()) {
      if (++steps > kMaxPlungeSteps) {
        warn(nullptr, "check-table's budget of " + std::to_string(kMaxPlungeSteps) +
                          " simulation steps ran out before the launched ball left the shooter "
                          "lane; not tested: whether a launch at full strength leaves it");
        return;
      }
      world_.step();
      bounced = bounced || !world_.contacts().empty();
      world_.clear_contacts();
      if (!world_.ball_in_play()) {
        const BallEnd end = world_.ball_end();
        if (lane && (end == BallEnd::kStuck || end == BallEnd::kTimeout)) {
          fail_plunge(speed, farthest, world_.ball_time(), to_string(end));
        }
        break;  // drained (or escaped, which the soak's tests look for): it was played
      }
      const Vec2& p = world_.ball_position();
      farthest = std::max(farthest, (p - l.position).norm());
      if (launch_rolled_back(t_, p, world_.ball_velocity(), world_.ball_time())) {
        fail_plunge(speed, farthest, world_.ball_time(), nullptr);
      }
      if (left_lane(p)) break;
    }
    if (!bounced || t_.jitter <= 0) break;  // no jitter drawn: every seed would do the same
  }
  world_.reset(0);
}

void Checker::fail_plunge(double speed, double farthest, double when, const char* end) const {
  const LauncherSpec& l = t_.launcher;
  std::ostringstream os;
  os << std::setprecision(4);
  os << "[launcher].speed = " << l.speed << ": even the strongest "
     << (l.min_speed < l.speed ? "plunge" : "launch")
     << " cannot get the ball out of the shooter lane: launched at " << speed << " m/s";
  if (l.random > 0) os << " ([launcher].speed x (1 - random), random = " << l.random << ")";
  os << ", it gets " << mm(farthest) << " from the launcher and ";
  if (end) {
    os << "is still in the lane when its ball ends (" << end << ") after " << when << " s";
  } else {
    os << "comes back to rest there after " << when
       << " s, where the game rolls it back to be launched again";
  }
  os << ", so no ball is ever played; raise [launcher].speed";
  if (l.min_speed < l.speed)
    os << " (the plunger launches at min_speed = " << l.min_speed << " to speed)";
  os << ", lower the slope (g = " << t_.gravity
     << " m/s^2 along the table, from [table].slope_deg or gravity) or clear the lane";
  fail(key_in(root_, "launcher", "speed"), os.str());
}

// ---- errors: a nudge that can never tilt -------------------------------------------------------

// Game::nudge makes a nudge a tilt warning when it comes less than [nudge].window seconds after
// the previous one, and tilts at the warning after [nudge].warnings. The ball's clock never runs
// back, so with a window of 0 no nudge is ever a warning and the table can never tilt: nudges
// could push the ball on without limit. Any window above 0 can warn (two nudges in one step
// come 0 s apart), so 0 is the one value refused.
void Checker::check_nudge() const {
  const NudgeSpec& n = t_.nudge;
  if (n.speed <= 0 || n.window > 0) return;
  fail(key_in(root_, "nudge", "window"),
       "[nudge].window = " + num(n.window) +
           ": no nudge is ever a tilt warning (a nudge is one when it comes less than window "
           "seconds after the previous one), so the table can never tilt and nudges can push the "
           "ball on without limit; give the window a length above 0 s (the shipped arcade table "
           "has 1.5 s)");
}

// ---- warnings: overlapping shapes --------------------------------------------------------------

// Each obstacle (a round body) against every other shape. A wall's or an arc's end (or a
// polyline's corner) inside an obstacle is a post capping it, as tables do: no warning. A
// guard arc round an obstacle does not touch it: no warning.
void Checker::warn_obstacle_overlaps() {
  const auto& shapes = world_.static_shapes();  // an obstacle and a drop target: below
  const auto& bodies = world_.bodies();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& o = shapes[k];
    if (o.kind != ShapeKind::kCircle ||
        bodies[static_cast<std::size_t>(o.body)].kind != Body::Kind::kObstacle) {
      continue;
    }
    for (std::size_t m = 0; m < shapes.size(); ++m) {
      if (!spend(1)) {
        out_of_budget("whether the obstacles overlap other shapes (some were)");
        return;
      }
      const Shape& s = shapes[m];
      // Two obstacles are tested once, and blamed on the later one in the file.
      if (s.body == o.body || (s.kind == ShapeKind::kCircle && m > k) || !solid(s)) continue;
      const auto& [lo, hi] = bounds_[m];
      const double R = o.radius;
      if (o.a.x() + R < lo.x() || o.a.x() - R > hi.x() || o.a.y() + R < lo.y() ||
          o.a.y() - R > hi.y()) {
        continue;
      }
      const double depth = R - signed_distance(o.a, s);
      if (depth <= kOverlapTolerance) continue;
      auto inside = [&](const Vec2& e) { return (e - o.a).norm() < R + s.half_thickness; };
      if (s.kind == ShapeKind::kSegment && (inside(s.a) || inside(s.b))) continue;
      if (s.kind == ShapeKind::kArc && (inside(s.e0) || inside(s.e1))) continue;
      if (full()) continue;
      warn(element(o.body).node, element(o.body).name + " overlaps " + described(element(s.body)) +
                                     " by " + mm(depth) + " (is it where it was meant to be?)");
    }
  }
}

// Each drop target (a thick segment, standing) against every other solid: the static shapes,
// the drop targets before it in the file (two targets are blamed on the later one) and the
// flippers at rest; the target is blamed. As for an obstacle, an end inside the other shape
// (a wall or guide ending on the target, a target butting into a wall or capped by a post) is
// how tables are built: no warning. Arcs and flippers are measured at samples along the
// target's face line, every kOverlapTolerance / 2 (at most kMaxSamples), so an overlap is
// underestimated by at most a quarter of the tolerance.
void Checker::warn_drop_target_overlaps() {
  for (std::size_t k = statics_; k < shapes_.size(); ++k) {
    const Shape& d = shapes_[k];
    const double h = d.half_thickness;
    const auto& [dlo, dhi] = bounds_[k];
    const int n = std::clamp(
        static_cast<int>(std::ceil((d.b - d.a).norm() / (kOverlapTolerance / 2))), 1, kMaxSamples);
    // The least of dist(q) over the samples q; +infinity once over budget.
    auto least = [&](auto&& dist) {
      double m = std::numeric_limits<double>::infinity();
      if (!spend(n + 1)) return m;
      for (int i = 0; i <= n; ++i) {
        m = std::min(m, dist(Vec2(d.a + (d.b - d.a) * (static_cast<double>(i) / n))));
      }
      return m;
    };
    auto over = [&] {
      if (evaluations_ <= kMaxEvaluations) return false;
      out_of_budget("whether the drop targets overlap other shapes (some were)");
      return true;
    };
    for (std::size_t m = 0; m < k; ++m) {
      if (!spend(1)) {
        over();
        return;
      }
      const Shape& s = shapes_[m];
      const auto& [lo, hi] = bounds_[m];
      if (!solid(s) || dhi.x() < lo.x() || dlo.x() > hi.x() || dhi.y() < lo.y() ||
          dlo.y() > hi.y()) {
        continue;
      }
      const double reach = h + (s.kind == ShapeKind::kCircle ? s.radius : s.half_thickness);
      auto on_target = [&](const Vec2& e) { return segment_point_distance(e, d.a, d.b) < reach; };
      double depth = 0;
      bool end_inside = false;
      switch (s.kind) {
        case ShapeKind::kCircle:
          depth = reach - segment_point_distance(s.a, d.a, d.b);
          end_inside = (d.a - s.a).norm() < reach || (d.b - s.a).norm() < reach;
          break;
        case ShapeKind::kSegment:
          depth = reach - segments_distance(d.a, d.b, s.a, s.b);
          end_inside = on_target(s.a) || on_target(s.b) ||
                       segment_point_distance(d.a, s.a, s.b) < reach ||
                       segment_point_distance(d.b, s.a, s.b) < reach;
          break;
        case ShapeKind::kArc:
          depth = h - least([&](const Vec2& q) { return signed_distance(q, s); });
          if (over()) return;
          end_inside = on_target(s.e0) || on_target(s.e1) || signed_distance(d.a, s) < h ||
                       signed_distance(d.b, s) < h;
          break;
      }
      if (depth <= kOverlapTolerance || end_inside || full()) continue;
      warn(element(d.body).node, element(d.body).name + " overlaps " + described(element(s.body)) +
                                     " by " + mm(depth) + " (is it where it was meant to be?)");
    }
    for (std::size_t side = 0; side < 2; ++side) {
      const FlipperSpec& f = t_.flippers[side];
      const double reach = std::max(f.base_radius, f.length + f.tip_radius) + h;
      if (f.pivot.x() + reach < dlo.x() || f.pivot.x() - reach > dhi.x() ||
          f.pivot.y() + reach < dlo.y() || f.pivot.y() - reach > dhi.y()) {
        continue;
      }
      const double depth =
          h - least([&](const Vec2& q) { return flipper_solid(q, f, f.rest_angle); });
      if (over()) return;
      if (depth <= kOverlapTolerance) continue;
      rest_overlap_[k - statics_][side] = true;  // the sweep check says no more of it
      if (full()) continue;
      const ElementRef fl = element(flipper_body_[side]);
      warn(element(d.body).node, element(d.body).name + " overlaps " + described(fl) +
                                     " at rest by " + mm(depth) +
                                     " (is it where it was meant to be?)");
    }
  }
}

// ---- warnings: a flipper sweeping through a shape ----------------------------------------------

// True when part of `s` (more than kOverlapTolerance deep) lies in the region flipper `f`
// covers between rest and up, away from its base circle (which turns in place, so a wall
// ending on it is normal). Segments and arcs are sampled along their centre line, a circle
// along its outline and at its centre, within the flipper's reach: at most kMaxSamples
// points, every reach / 256 or 0.25 mm (so an intrusion is missed by at most half that).
bool Checker::sweep_hits(const FlipperSpec& f, const Shape& s) {
  const double reach = std::max(f.base_radius, f.length + f.tip_radius);
  double h = s.kind == ShapeKind::kCircle ? 0.0 : s.half_thickness;
  const double far = reach + h + kOverlapTolerance;
  const double step = std::min(2.5e-4, reach / 256);
  // The solid within h of q reaches into the sweep, clear of the base circle.
  auto hit = [&](const Vec2& q) {
    return (q - f.pivot).norm() > f.base_radius + h + kOverlapTolerance &&
           h - sweep_distance(q, f) > kOverlapTolerance;
  };
  // Samples p(u) for u in [u0, u1] at spacing `step` along a curve of the given length scale.
  auto sample = [&](double u0, double u1, double scale, auto&& p) {
    if (u1 < u0) return false;
    const int n = std::min(kMaxSamples, static_cast<int>(std::ceil((u1 - u0) * scale / step)));
    if (!spend(n + 1)) return false;
    for (int k = 0; k <= n; ++k) {
      if (hit(p(n > 0 ? u0 + (u1 - u0) * k / n : u0))) return true;
    }
    return false;
  };
  // The points of the circle (centre c, radius R) within `far` of the pivot, sampled.
  auto on_circle = [&](const Vec2& c, double R, double start, double span) {
    const Vec2 w = f.pivot - c;
    const double D = w.norm();
    const double cos_a = D > 0 ? (D * D + R * R - far * far) / (2 * D * R) : (R <= far ? -1 : 2);
    if (cos_a >= 1) return false;
    auto at = [&](double u) { return Vec2(c + R * Vec2(std::cos(u), std::sin(u))); };
    if (cos_a <= -1) return sample(start, start + span, R, at);
    const double half = std::acos(cos_a);
    double u0 = std::fmod(std::atan2(w.y(), w.x()) - half - start, 2 * kPi);
    if (u0 < 0) u0 += 2 * kPi;
    // The window [u0, u0 + 2 half] (and its turn back by 2 pi) within [0, span].
    for (const double base : {u0, u0 - 2 * kPi}) {
      const double a = std::max(0.0, base), b = std::min(span, base + 2 * half);
      if (sample(start + a, start + b, R, at)) return true;
    }
    return false;
  };
  switch (s.kind) {
    case ShapeKind::kCircle:
      if (on_circle(s.a, s.radius, 0, 2 * kPi)) return true;
      h = s.radius;  // the whole disc inside the sweep
      return spend(1) && hit(s.a);
    case ShapeKind::kSegment: {
      // The part of the segment within `far` of the pivot: |a + u (b - a) - pivot| <= far.
      const Vec2 d = s.b - s.a, w = s.a - f.pivot;
      const double A = d.squaredNorm(), B = w.dot(d), C = w.squaredNorm() - far * far;
      const double disc = B * B - A * C;
      if (disc < 0) return false;
      const double u0 = std::max(0.0, (-B - std::sqrt(disc)) / A);
      const double u1 = std::min(1.0, (-B + std::sqrt(disc)) / A);
      return sample(u0, u1, std::sqrt(A), [&](double u) { return Vec2(s.a + d * u); });
    }
    case ShapeKind::kArc:
      return on_circle(s.a, s.radius, s.start, s.span);
  }
  return false;
}

void Checker::warn_flipper_sweep(int side) {
  const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
  const double reach = std::max(f.base_radius, f.length + f.tip_radius) + kOverlapTolerance;
  const auto& shapes = shapes_;
  int last_body = -1;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    if (s.body == last_body || !solid(s)) continue;  // one warning per element
    // A drop target through the flipper at rest has had its warning (it overlaps it).
    if (is_target(k) && rest_overlap_[k - statics_][static_cast<std::size_t>(side)]) continue;
    const auto& [lo, hi] = bounds_[k];
    if (f.pivot.x() + reach < lo.x() || f.pivot.x() - reach > hi.x() ||
        f.pivot.y() + reach < lo.y() || f.pivot.y() - reach > hi.y()) {
      continue;
    }
    if (!sweep_hits(f, s)) {
      if (evaluations_ > kMaxEvaluations) {
        out_of_budget("whether " + element(flipper_body_[static_cast<std::size_t>(side)]).name +
                      " sweeps through a shape (some were)");
        return;
      }
      continue;
    }
    last_body = s.body;
    if (full()) continue;
    const ElementRef fl = element(flipper_body_[static_cast<std::size_t>(side)]);
    warn(fl.node, fl.name + " sweeps through " + described(element(s.body)) +
                      ": part of it lies where the flipper passes between rest_deg and up_deg, "
                      "and the flipper would go through it");
  }
}

}  // namespace

void check_table_geometry(TableSpec& t, const toml::table& root) {
  Checker(t, root).run();
}

}  // namespace pinball
