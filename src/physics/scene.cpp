// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>

#include "pinball/core/check.hpp"

namespace pinball {

namespace {

// The bodies and shapes of the walls, arcs and obstacles (the static shapes, in that order),
// then the drop targets' bodies and shapes (outside the grid), then the rollovers' circles.
void add_bodies(StaticScene& s) {
  const TableSpec& t = s.spec;
  for (std::size_t i = 0; i < t.walls.size(); ++i) {
    const auto& w = t.walls[i];
    const int body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(
        Body{Body::Kind::kWall, static_cast<int>(i), w.restitution, w.kick, w.score, -1, w.bonus});
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      s.shapes.push_back(
          make_segment(w.points[k], w.points[k + 1], w.thickness / 2, w.one_way, body));
    }
  }
  for (std::size_t i = 0; i < t.arcs.size(); ++i) {
    const auto& a = t.arcs[i];
    const int body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(Body{Body::Kind::kArc, static_cast<int>(i), a.restitution, 0, 0, -1, 0});
    s.shapes.push_back(
        make_arc(a.centre, a.radius, a.thickness / 2, a.start, a.end - a.start, body));
  }
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) {
    const auto& o = t.obstacles[i];
    const int body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(Body{Body::Kind::kObstacle, static_cast<int>(i), o.restitution, o.kick,
                            o.points, o.member.group, o.bonus});
    Shape c;
    c.kind = ShapeKind::kCircle;
    c.a = o.centre;
    c.radius = o.radius;
    c.body = body;
    s.shapes.push_back(c);
  }
  for (std::size_t i = 0; i < t.drop_targets.size(); ++i) {
    const auto& d = t.drop_targets[i];
    const int body = static_cast<int>(s.bodies.size());
    s.bodies.push_back(Body{Body::Kind::kDropTarget, static_cast<int>(i), d.restitution, 0,
                            d.points, d.member.group, d.bonus});
    const Shape seg = make_segment(d.a, d.b, d.thickness / 2, false, body);
    s.drop_shapes.push_back(seg);
    Vec2 lo, hi;
    shape_bounds(seg, t.ball_radius, lo, hi);
    s.drop_boxes.push_back(Box{lo.x(), lo.y(), hi.x(), hi.y()});
  }
  for (const auto& r : t.rollovers) {
    const double h = r.radius + kBoxSlack;
    s.sensors.push_back(StaticScene::Sensor{
        r.centre, r.radius,
        Box{r.centre.x() - h, r.centre.y() - h, r.centre.x() + h, r.centre.y() + h}});
  }
}

// The broad-phase grid over the playfield plus a margin, so a ball slightly outside still finds
// walls; and each static shape's box.
void build_grid(StaticScene& s) {
  const TableSpec& t = s.spec;
  const double margin = 4 * t.ball_radius;
  s.grid_origin = Vec2(-margin, std::min(0.0, t.drain_y) - margin);
  s.grid_w = static_cast<int>(std::ceil((t.width + 2 * margin) / s.cell));
  s.grid_h = static_cast<int>(std::ceil((t.height - s.grid_origin.y() + margin) / s.cell));
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(s.grid_w * s.grid_h));
  auto column = [&](double x) {
    return std::clamp(static_cast<int>((x - s.grid_origin.x()) / s.cell), 0, s.grid_w - 1);
  };
  auto row = [&](double y) {
    return std::clamp(static_cast<int>((y - s.grid_origin.y()) / s.cell), 0, s.grid_h - 1);
  };
  for (std::uint32_t i = 0; i < s.shapes.size(); ++i) {
    Vec2 lo, hi;
    shape_bounds(s.shapes[i], t.ball_radius + kBoxSlack, lo, hi);
    const int x0 = column(lo.x()), x1 = column(hi.x());
    const int y0 = row(lo.y()), y1 = row(hi.y());
    // A cell of the box lists the shape only if the shape, grown by the ball's radius, can reach
    // into it: the distance to the surface changes by at most the distance moved, so a cell
    // whose centre is further than that plus half its diagonal holds no point within reach
    // (a long diagonal wall's box covers many cells it never comes near).
    const double reach = t.ball_radius + kBoxSlack + 0.5 * std::sqrt(2.0) * s.cell + kCellSlack;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 centre = s.grid_origin + Vec2((x + 0.5) * s.cell, (y + 0.5) * s.cell);
        if (signed_distance(centre, s.shapes[i]) > reach) continue;
        cells[static_cast<std::size_t>(y * s.grid_w + x)].push_back(i);
      }
    }
  }
  s.cell_start.assign(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    s.cell_start[c + 1] = s.cell_start[c] + static_cast<std::uint32_t>(cells[c].size());
    s.cell_items.insert(s.cell_items.end(), cells[c].begin(), cells[c].end());
  }
  s.inv_cell = 1.0 / s.cell;
  for (const Shape& sh : s.shapes) {
    Vec2 lo, hi;
    shape_bounds(sh, t.ball_radius + kBoxSlack, lo, hi);
    s.boxes.push_back(Box{lo.x(), lo.y(), hi.x(), hi.y()});
  }
}

// The clearance of a point x is c(x) = min over the static shapes of signed_distance(x) - r:
// how far the ball centred at x is from touching any of them. It changes by at most the
// distance moved, so over a cell of side h it is at least c(centre) - h / sqrt(2), and along a
// path of length L from any point of the cell at least that bound minus L. A time-of-impact
// query reports a contact only within kContactSlop of touching, so a path shorter than its
// cell's bound (less a margin far above rounding) meets no static shape: find_hit may skip
// them and return exactly what the full search would. Bounds are capped at kClearCap, so only
// shapes within that reach of a cell are measured. The grid depends on the static shapes and
// the ball alone, so scenes of the same table in one process share one, made once (about 3
// million instructions on a shipped table, which would matter where a World is made per ball).
std::vector<double> clearance_key(const StaticScene& s) {
  std::vector<double> k{s.spec.ball_radius, s.clear_cell,      s.clear_origin.x(),
                        s.clear_origin.y(), double(s.clear_w), static_cast<double>(s.clear_rows)};
  for (const Shape& sh : s.shapes) {
    k.insert(k.end(), {static_cast<double>(sh.kind), sh.a.x(), sh.a.y(), sh.b.x(), sh.b.y(),
                       sh.radius, sh.half_thickness, sh.start, sh.span});
  }
  return k;
}

// Per cell: the smallest bound, its shape, and the smallest over the other shapes.
std::shared_ptr<const ClearGrid> make_clearance(const StaticScene& s) {
  const double r = s.spec.ball_radius;
  const std::size_t n = static_cast<std::size_t>(s.clear_w) * s.clear_rows;
  std::vector<double> c1(n, kClearCap), c2(n, kClearCap);
  std::vector<std::int32_t> k1(n, -1);
  const double half_diag = 0.5 * std::sqrt(2.0) * s.clear_cell;
  auto cell_of = [&](double v, double o, int m) {
    return std::clamp(static_cast<int>(std::floor((v - o) * s.inv_clear_cell)), 0, m - 1);
  };
  for (std::size_t i = 0; i < s.shapes.size(); ++i) {
    const Shape& sh = s.shapes[i];
    // Outside the shape's box grown by r + cap + a cell, every point of a cell is further
    // than the cap from the shape.
    Vec2 lo, hi;
    shape_bounds(sh, r + kClearCap + s.clear_cell, lo, hi);
    const int x0 = cell_of(lo.x(), s.clear_origin.x(), s.clear_w);
    const int x1 = cell_of(hi.x(), s.clear_origin.x(), s.clear_w);
    const int y0 = cell_of(lo.y(), s.clear_origin.y(), s.clear_rows);
    const int y1 = cell_of(hi.y(), s.clear_origin.y(), s.clear_rows);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 centre =
            s.clear_origin + Vec2((x + 0.5) * s.clear_cell, (y + 0.5) * s.clear_cell);
        const std::size_t j = static_cast<std::size_t>(y) * s.clear_w + x;
        const double v = signed_distance(centre, sh) - r;
        if (v < c1[j]) {
          c2[j] = c1[j];
          c1[j] = v;
          k1[j] = static_cast<std::int32_t>(i);
        } else if (v < c2[j]) {
          c2[j] = v;
        }
      }
    }
  }
  auto bound = [&](double v) {
    v -= half_diag + kClearMargin;
    float f = v > 0 ? static_cast<float>(v) : 0.0f;
    if (f > v) f = std::nextafter(f, 0.0f);  // round down: a bound must never grow
    return f;
  };
  auto grid = std::make_shared<ClearGrid>();
  grid->all.resize(n);
  grid->rest.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    grid->all[j] = bound(c1[j]);
    grid->rest[j] = ClearRest{bound(c2[j]), k1[j]};
  }
  return grid;
}

void build_clearance(StaticScene& s) {
  const TableSpec& t = s.spec;
  const double margin = 4 * t.ball_radius;
  s.clear_origin = Vec2(-margin, std::min(0.0, t.drain_y) - margin);
  const double w = t.width + 2 * margin, h = t.height - s.clear_origin.y() + margin;
  // 2.5 mm cells (5 mm left a ball in the shooter lane, 5.5 mm from each wall, with a bound
  // below its step), coarser on a very large table (at most about a million cells).
  s.clear_cell = std::max(0.0025, std::sqrt(w * h / 1e6));
  s.inv_clear_cell = 1.0 / s.clear_cell;
  s.clear_w = static_cast<int>(std::ceil(w / s.clear_cell));
  s.clear_rows = static_cast<int>(std::ceil(h / s.clear_cell));
  s.clear_wd = s.clear_w;
  s.clear_rowsd = s.clear_rows;

  // The last few grids made stay cached (a World made per ball would otherwise remake it).
  constexpr std::size_t kCached = 8;
  static std::mutex mu;
  static std::vector<std::pair<std::vector<double>, std::shared_ptr<const ClearGrid>>>
      made;  // most recently used last
  std::vector<double> key = clearance_key(s);
  std::lock_guard<std::mutex> lock(mu);
  for (std::size_t i = 0; i < made.size(); ++i) {
    if (made[i].first == key) {
      s.use_clearance(made[i].second);
      std::rotate(made.begin() + static_cast<std::ptrdiff_t>(i),
                  made.begin() + static_cast<std::ptrdiff_t>(i) + 1, made.end());
      return;
    }
  }
  if (made.size() >= kCached) made.erase(made.begin());
  s.use_clearance(make_clearance(s));
  made.emplace_back(std::move(key), s.clear);
}

}  // namespace

void make_flipper_pose(const FlipperSpec& f, int body, double ball_radius, double angle,
                       FlipperPose& out) {
  const Vec2 axis = vec2(std::cos(angle), std::sin(angle));
  out.axis = axis;
  flipper_outline(f.pivot, axis, f.length, f.base_radius, f.tip_radius, body, out.shapes);
  const Vec2 tip = f.pivot + axis * f.length;
  const double g = ball_radius + kBoxSlack;
  const Vec2 lo = f.pivot.cwiseMin(tip) - Vec2(1, 1) * (std::max(f.base_radius, f.tip_radius) + g);
  const Vec2 hi = f.pivot.cwiseMax(tip) + Vec2(1, 1) * (std::max(f.base_radius, f.tip_radius) + g);
  out.box = Box{lo.x(), lo.y(), hi.x(), hi.y()};
}

void StaticScene::use_clearance(std::shared_ptr<const ClearGrid> grid) {
  clear = std::move(grid);
  clear_all = clear->all.data();
  clear_rest = clear->rest.data();
}

std::shared_ptr<const StaticScene> StaticScene::make(const TableSpec& spec) {
  PINBALL_CHECK_EQ(spec.flippers.size(), 2u);
  auto s = std::make_shared<StaticScene>();
  s->spec = spec;
  resolve_spec(s->spec);  // a spec made in code has its names resolved too
  add_bodies(*s);
  build_grid(*s);
  build_clearance(*s);
  for (int side = 0; side < 2; ++side) {
    const FlipperSpec& f = s->spec.flippers[side];
    Body b;
    b.kind = Body::Kind::kFlipper;
    b.index = side;
    b.restitution = f.restitution;
    s->flipper_body[side] = static_cast<int>(s->bodies.size());
    s->bodies.push_back(b);
    const double r = s->spec.ball_radius;
    make_flipper_pose(f, s->flipper_body[side], r, f.rest_angle, s->rest_pose[side]);
    make_flipper_pose(f, s->flipper_body[side], r, f.up_angle, s->up_pose[side]);
    s->flipper_grown[side] = flipper_reach_radius(f.length, f.base_radius, f.tip_radius, r);
  }
  return s;
}

void WorldTesting::loosen_clearance(World& w, double metres) {
  auto scene = std::make_shared<StaticScene>(*w.scene_);
  auto grid = std::make_shared<ClearGrid>(*scene->clear);
  for (float& a : grid->all) a += static_cast<float>(metres);
  for (ClearRest& c : grid->rest) c.others += static_cast<float>(metres);
  scene->use_clearance(std::move(grid));
  w.use_scene(std::move(scene));
}

void WorldTesting::loosen_flipper_reach(World& w, double metres) {
  auto scene = std::make_shared<StaticScene>(*w.scene_);
  for (double& g : scene->flipper_grown) g -= metres;
  w.use_scene(std::move(scene));
}

}  // namespace pinball
