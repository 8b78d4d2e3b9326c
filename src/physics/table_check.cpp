// The geometric check of a parsed table. It builds the World from the table, so it tests the
// very shapes the simulation collides with:
//   - errors: a ball that would start inside a solid; a launcher from which no ball can reach
//     the drain (a flood fill of the positions the ball's centre can take);
//   - warnings: obstacles overlapping other shapes, flippers sweeping through shapes, a
//     control region no ball can enter.
// Every loop is bounded (kMaxCells, kMaxEvaluations, kMaxSamples), so any accepted input is
// checked in a few tens of milliseconds at most.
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
    case Body::Kind::kDropTarget:
      return {"drop_target[" + n + "]", nth(root, "drop_target", i)};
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
    for (const Shape& s : world_.static_shapes()) {
      Vec2 lo, hi;
      shape_bounds(s, 0, lo, hi);
      bounds_.emplace_back(lo, hi);
    }
  }

  void run() {
    check_launcher();
    check_reachability();
    warn_obstacle_overlaps();
    for (int side = 0; side < 2; ++side) warn_flipper_sweep(side);
    if (suppressed_ > 0) {
      t_.warnings.push_back(at(nullptr) + ": warning: " + std::to_string(suppressed_) +
                            " more warnings like these are not shown");
    }
  }

 private:
  // Cells of the flood fill: bits of Grid::state.
  static constexpr std::uint8_t kBlocked = 1, kSeen = 2, kNearGate = 4;
  struct Grid {
    double x0 = 0, y0 = 0, h = 0;
    int nx = 0, ny = 0;
    std::vector<std::uint8_t> state;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> gates;  // (cell, gate shape), sorted
    Vec2 centre(std::size_t c) const {
      return Vec2(x0 + (static_cast<double>(c % nx) + 0.5) * h,
                  y0 + (static_cast<double>(c / nx) + 0.5) * h);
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
  // Whether the ball collides with static shape `s`: every shape the World builds today. A
  // shape it passes through (a rollover sensor, a drop target that is down) must return false
  // here, or the check would treat it as a wall.
  bool solid([[maybe_unused]] const Shape& s) const { return true; }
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
                      std::to_string(world_.static_shapes().size()) +
                      " shapes; not tested: " + untested);
  }
  // Counts `n` evaluations; false once the budget is spent.
  bool spend(std::int64_t n) {
    evaluations_ += n;
    return evaluations_ <= kMaxEvaluations;
  }

  void check_launcher() const;
  [[noreturn]] void fail_launcher(const ElementRef& e, double depth, const char* how) const;
  void check_reachability();
  bool make_grid(Grid& g);
  template <typename Dist, typename Mark>
  bool cover(const Grid& g, int i0, int i1, int j0, int j1, double thr, Dist&& dist, Mark&& mark);
  bool gate_blocks(const Grid& g, std::uint32_t from, std::uint32_t to) const;
  Reach flood(Grid& g) const;
  int blocker(const Grid& g, std::uint32_t c, double thr);
  std::string boundary(const Grid& g, double thr);
  void warn_obstacle_overlaps();
  void warn_flipper_sweep(int side);
  bool sweep_hits(const FlipperSpec& f, const Shape& s);

  TableSpec& t_;
  const toml::table& root_;
  World world_;
  std::array<int, 2> flipper_body_{0, 0};
  std::vector<std::pair<Vec2, Vec2>> bounds_;  // of each static shape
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
  for (const Shape& s : world_.static_shapes()) {
    if (!solid(s)) continue;
    // A gate is solid only from its left side (WallSpec::one_way); from behind it is open.
    if (s.one_way && cross(s.b - s.a, p - s.a) < 0) continue;
    const double depth = r - signed_distance(p, s);
    if (depth > kLaunchTolerance) fail_launcher(element(s.body), depth, "");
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
    const Shape& s = world_.static_shapes()[it->second];
    const Vec2 ab = s.b - s.a;
    const double da = cross(ab, a - s.a), db = cross(ab, b - s.a);
    if (da < 0 || db >= 0) continue;
    const Vec2 x = a + (b - a) * (da / (da - db));
    const double along = (x - s.a).dot(ab) / ab.squaredNorm();
    if (along >= 0 && along <= 1) return true;
  }
  return false;
}

// A scanline fill from the launcher's cell over free cells, through the moves gates allow.
Checker::Reach Checker::flood(Grid& g) const {
  Reach r;
  const Vec2& p = t_.launcher.position;
  const auto ci = std::clamp(static_cast<int>((p.x() - g.x0) / g.h), 0, g.nx - 1);
  const auto cj = std::clamp(static_cast<int>((p.y() - g.y0) / g.h), 0, g.ny - 1);
  const auto start = static_cast<std::uint32_t>(cj * g.nx + ci);
  // The launcher is clear of every solid, so its cell is free (were it marked by rounding).
  g.state[start] &= static_cast<std::uint8_t>(~kBlocked);
  r.lo = r.hi = g.centre(start);
  auto open = [&](std::uint32_t c) { return !(g.state[c] & (kBlocked | kSeen)); };
  auto move = [&](std::uint32_t from, std::uint32_t to) {
    return !(g.state[from] & kNearGate) || !gate_blocks(g, from, to);
  };
  std::vector<std::uint32_t> seeds{start};
  while (!seeds.empty()) {
    const std::uint32_t s = seeds.back();
    seeds.pop_back();
    if (g.state[s] & kSeen) continue;
    g.state[s] |= kSeen;
    // The span of the seed's row that moves to the left and to the right reach.
    const std::uint32_t row = s - s % g.nx;
    std::uint32_t a = s, b = s;
    while (a > row && open(a - 1) && move(a, a - 1)) g.state[--a] |= kSeen;
    while (b + 1 < row + g.nx && open(b + 1) && move(b, b + 1)) g.state[++b] |= kSeen;
    const Vec2 lo = g.centre(a), hi = g.centre(b);
    r.lo = r.lo.cwiseMin(lo);
    r.hi = r.hi.cwiseMax(hi);
    r.drain = r.drain || lo.y() < t_.drain_y;
    if (!r.control && t_.control.y0 <= lo.y() && lo.y() <= t_.control.y1 &&
        lo.x() <= t_.control.x1 && hi.x() >= t_.control.x0) {
      r.control = true;
    }
    if (r.drain && r.control) return r;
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
  const auto& shapes = world_.static_shapes();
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
      if (g.state[n] & kBlocked) {
        const int b = blocker(g, n, thr);
        if (b >= 0) lowest[static_cast<std::size_t>(b)] = std::min(lowest[b], y);
      } else if ((g.state[c] & kNearGate) && gate_blocks(g, c, n)) {
        auto it = std::lower_bound(g.gates.begin(), g.gates.end(), std::make_pair(c, 0u));
        for (; it != g.gates.end() && it->first == c; ++it) {
          const auto b = static_cast<std::size_t>(world_.static_shapes()[it->second].body);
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

void Checker::check_reachability() {
  Grid g;
  bool within_budget = make_grid(g);
  const double r = t_.ball_radius;
  // A cell is blocked only if no point of it is a free centre: its centre is closer than
  // r - (half its diagonal) to a solid. So a path of free centres always runs through free
  // cells, and the fill never refuses a table on which a ball can pass.
  const double thr = r - g.h * std::sqrt(0.5) - 2 * kLaunchTolerance;
  const auto& shapes = world_.static_shapes();
  auto range = [&](const Vec2& lo, const Vec2& hi, int& i0, int& i1, int& j0, int& j1) {
    auto cell = [&](double v, double o, int n) {
      return static_cast<int>(std::clamp(std::floor((v - o) / g.h), -1.0, static_cast<double>(n)));
    };
    i0 = std::max(0, cell(lo.x(), g.x0, g.nx));
    i1 = std::min(g.nx, cell(hi.x(), g.x0, g.nx) + 1);
    j0 = std::max(0, cell(lo.y(), g.y0, g.ny));
    j1 = std::min(g.ny, cell(hi.y(), g.y0, g.ny) + 1);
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
    within_budget = cover(
        g, i0, i1, j0, j1, thr, [&](const Vec2& x) { return signed_distance(x, s); },
        [&](std::uint32_t c) { g.state[c] |= kBlocked; });
  }
  for (int side = 0; side < 2 && within_budget; ++side) {
    const FlipperSpec& f = t_.flippers[static_cast<std::size_t>(side)];
    const double reach = std::max(f.base_radius, f.length + f.tip_radius) + r;
    int i0, i1, j0, j1;
    range(f.pivot - Vec2(reach, reach), f.pivot + Vec2(reach, reach), i0, i1, j0, j1);
    within_budget = cover(
        g, i0, i1, j0, j1, thr, [&](const Vec2& x) { return flipper_solid(x, f, f.rest_angle); },
        [&](std::uint32_t c) { g.state[c] |= kBlocked; });
  }
  if (!within_budget) {
    out_of_budget("whether a ball can reach the drain");
    return;
  }
  std::sort(g.gates.begin(), g.gates.end());
  const Reach reach = flood(g);
  if (!reach.drain) {
    fail(key_in(root_, "launcher", "position"),
         "no ball can reach the drain from the launcher at " + point_text(t_.launcher.position) +
             ": the ball's centre can reach only [" + num(reach.lo.x()) + ", " + num(reach.hi.x()) +
             "] x [" + num(reach.lo.y()) + ", " + num(reach.hi.y()) + "], held in by " +
             boundary(g, thr) + ", and never gets below y = " + num(reach.lo.y()) +
             " ([drain].y = " + num(t_.drain_y) +
             "); somewhere on the way a passage is narrower than the ball (" + mm(2 * r) +
             " across) or closed");
  }
  if (reach.complete && !reach.control) {
    warn(key_in(root_, "control", "region"),
         "[control].region: no ball from the launcher can get into it, so agents are never "
         "asked to decide");
  }
}

// ---- warnings: overlapping shapes --------------------------------------------------------------

// Each obstacle (a round body) against every other shape. A wall's or an arc's end (or a
// polyline's corner) inside an obstacle is a post capping it, as tables do: no warning. A
// guard arc round an obstacle does not touch it: no warning.
void Checker::warn_obstacle_overlaps() {
  const auto& shapes = world_.static_shapes();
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
  const auto& shapes = world_.static_shapes();
  int last_body = -1;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    if (s.body == last_body || !solid(s)) continue;  // one warning per element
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
