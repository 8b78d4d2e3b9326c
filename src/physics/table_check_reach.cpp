// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The geometric check's flood fill (table_checker.hpp): no way from the launcher to the drain,
// a control region no ball can enter, a pocket that a drop target closes.
#include "table_checker.hpp"

namespace pinball::table_check {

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
    if (t_.drop_targets[d].member.group >= 0) bank.push_back(k);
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

}  // namespace pinball::table_check
