// What the front end draws, checked by its pixels: offscreen (no display needed), through the
// real `pinball ... --screenshot` and through the renderer on a live session.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../test_tables.hpp"
#include "child.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/game/game.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {
namespace {

using testing_support::Child;
using testing_support::field;
using testing_support::shipped;

struct Pixel {
  int r = 0, g = 0, b = 0;
};

Pixel pixel_at(cairo_surface_t* s, const Vec2& p) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  if (x < 0 || y < 0 || x >= w || y >= h) return {-1, -1, -1};
  cairo_surface_flush(s);
  const unsigned char* row =
      cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
  const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(row)[x];
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
          static_cast<int>(v & 0xff)};
}

bool is_flipper(const Pixel& p) {
  const Rgb c = kFlipperColour;
  return std::abs(p.r - c.r * 255) < 24 && std::abs(p.g - c.g * 255) < 24 &&
         std::abs(p.b - c.b * 255) < 24;
}
// The ball is a bright, nearly grey sphere; the playfield is dark blue.
bool is_ball(const Pixel& p) {
  return p.r > 150 && p.g > 150 && p.b > 150 &&
         std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) < 50;
}
bool is_dark(const Pixel& p) {
  return p.r < 90 && p.g < 90 && p.b < 110;
}

Vec2 along(const FlipperSpec& f, double angle, double t) {
  return f.pivot + t * f.length * Vec2(std::cos(angle), std::sin(angle));
}

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/render_" + std::to_string(getpid()) + "_" + name;
}

TEST(Layout, KeepsTheAspectAndCentresTheContent) {
  const TableSpec t = load_table(shipped("single"));
  for (auto [w, h] : {std::pair{540, 1080}, std::pair{1000, 600}, std::pair{300, 1200}}) {
    const Layout l = compute_layout(t, w, h);
    EXPECT_NEAR(l.field.w / l.field.h, t.width / t.height, 1e-9) << w << "x" << h;
    EXPECT_TRUE(std::abs(l.content.w - w) < 1e-6 || std::abs(l.content.h - h) < 1e-6)
        << "one side fills the window";
    EXPECT_NEAR(l.content.x * 2 + l.content.w, w, 1e-6) << "centred";
    EXPECT_NEAR(l.content.y * 2 + l.content.h, h, 1e-6);
    const Vec2 m(0.123, 0.456);
    EXPECT_NEAR((l.to_model(l.to_px(m)) - m).norm(), 0, 1e-12);
    EXPECT_NEAR(l.to_px(Vec2(0, t.height)).y(), l.field.y, 1e-9) << "y grows up the table";
  }
  EXPECT_NEAR(natural_width(t, 960) / 960.0, compute_layout(t, 1000, 960).content.w / 960.0, 0.01);
}

// The screenshot of a running game shows the ball where the simulation has it, and the
// flippers in their rest pose; the simulation itself is the deterministic one.
TEST(Screenshot, BallIsWhereTheSimulationSaysAndFlippersRest) {
  const std::string png = tmp("watch.png");
  Child c({"watch", "--agent", "do-nothing", "--table", "single", "--seed", "3", "--size",
           "540x1080", "--frames", "80", "--status", "--screenshot", png},
          {"DISPLAY"});  // no display: the screenshot is drawn offscreen
  const auto last =
      c.wait_line([](const std::string& l) { return l.rfind("frame 80 ", 0) == 0; }, 8);
  ASSERT_EQ(c.wait_exit(8), 0) << c.stderr_text();
  ASSERT_TRUE(last.has_value());
  ASSERT_EQ(field(*last, "ball"), "1") << *last;
  const Vec2 ball(std::stod(field(*last, "x")), std::stod(field(*last, "y")));
  const auto steps = std::stoull(field(*last, "steps"));
  ASSERT_GT(steps, 100u) << "the ball has been in play for a while";

  // The same ball, simulated here: the game's seed is derive_seed(seed, game 0).
  const TableSpec t = load_table(shipped("single"));
  Game g(t, derive_seed(3, 0), 3);
  g.launch();
  while (g.world().steps() < steps) g.step();
  EXPECT_NEAR((g.world().ball_position() - ball).norm(), 0, 1e-7);

  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(img), 540);
  const Layout l = compute_layout(t, 540, 1080);
  const double r = t.ball_radius;
  for (const Vec2& d : {Vec2(0, 0), Vec2(0.4 * r, 0), Vec2(-0.4 * r, 0), Vec2(0, 0.4 * r)}) {
    const Pixel p = pixel_at(img, l.to_px(ball + d));
    EXPECT_TRUE(is_ball(p)) << "at ball + (" << d.x() << ", " << d.y() << "): " << p.r << "," << p.g
                            << "," << p.b;
  }
  EXPECT_FALSE(is_ball(pixel_at(img, l.to_px(t.launcher.position)))) << "the ball left the lane";
  for (const FlipperSpec& f : t.flippers) {
    for (double u : {0.45, 0.6, 0.75}) {
      const Pixel rest = pixel_at(img, l.to_px(along(f, f.rest_angle, u)));
      EXPECT_TRUE(is_flipper(rest))
          << f.side << " rest " << u << ": " << rest.r << "," << rest.g << "," << rest.b;
    }
    const Pixel up = pixel_at(img, l.to_px(along(f, f.up_angle, 0.8)));
    EXPECT_TRUE(is_dark(up)) << f.side << " not up: " << up.r << "," << up.g << "," << up.b;
  }
  cairo_surface_destroy(img);
  std::filesystem::remove(png);
}

TEST(Screenshot, UnwritablePathIsAClearErrorExitTwo) {
  Child c({"play", "--screenshot", "/nonexistent/dir/x.png", "--seed", "1"}, {"DISPLAY"});
  EXPECT_EQ(c.wait_exit(8), 2);
  EXPECT_NE(c.stderr_text().find("/nonexistent/dir/x.png"), std::string::npos) << c.stderr_text();
}

// An overlay-capable controller: a 10 x 5 grid over the control region, ball in cell (3, 2).
class GridController : public Controller {
 public:
  std::string name() const override { return "grid"; }
  void before_step(Game&) override {}
  OverlayInfo overlay(const Game& g) const override {
    OverlayInfo o;
    o.has_grid = true;
    o.region = g.table().control;
    o.cells_x = 10;
    o.cells_y = 5;
    o.cell_x = 3;
    o.cell_y = 2;
    o.last_decision = "flip";
    for (int j = 0; j < 5; ++j) {
      for (int i = 0; i < 10; ++i) o.heat.push_back(i);  // better to the right
    }
    return o;
  }
};

TEST(Renderer, OverlayShowsTheControllersGridAndTheBallsCell) {
  SessionOptions o;
  o.tables = {shipped("single")};
  o.agents = {"grid"};
  o.first_agent = "grid";
  o.make_controller = [](const std::string&, const TableSpec&) {
    return std::make_unique<GridController>();
  };
  Session s(o);
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 540, 1080);
  Renderer r;
  r.draw(img, s, FrameStats{});
  const Rect reg = s.table().control;
  const double cw = (reg.x1 - reg.x0) / 10, ch = (reg.y1 - reg.y0) / 5;
  // Pick cells away from the flippers and walls: cell (3,2) lit, its neighbour (3,3) not.
  const Vec2 lit(reg.x0 + 3.5 * cw, reg.y0 + 2.5 * ch), unlit(reg.x0 + 3.5 * cw, reg.y0 + 3.5 * ch);
  const Pixel before_lit = pixel_at(img, r.layout().to_px(lit));
  s.toggle_overlay();
  r.draw(img, s, FrameStats{});
  const Pixel a = pixel_at(img, r.layout().to_px(lit)), b = pixel_at(img, r.layout().to_px(unlit));
  EXPECT_GT(a.r, before_lit.r + 60) << "the ball's cell is highlighted";
  EXPECT_GT(a.r, b.r + 60) << "only that cell";
  // The heat map: the best column glows, the worst hardly.
  const Pixel hot = pixel_at(img, r.layout().to_px(Vec2(reg.x0 + 9.5 * cw, reg.y0 + 4.5 * ch)));
  const Pixel cold = pixel_at(img, r.layout().to_px(Vec2(reg.x0 + 0.5 * cw, reg.y0 + 4.5 * ch)));
  EXPECT_GT(hot.g, cold.g + 60) << hot.g << " vs " << cold.g;
  cairo_surface_destroy(img);
}

TEST(Renderer, StaticLayerIsBuiltOncePerSizeAndTable) {
  SessionOptions o;
  o.tables = {shipped("single"), shipped("composite")};
  Session s(o);
  cairo_surface_t* a = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 800);
  cairo_surface_t* b = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 500, 700);
  Renderer r;
  for (int i = 0; i < 5; ++i) r.draw(a, s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 1);
  r.draw(b, s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 2) << "resized";
  s.next_table();
  r.draw(b, s, FrameStats{});
  r.draw(b, s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 3) << "new table";
  cairo_surface_destroy(a);
  cairo_surface_destroy(b);
}

// Counts pixels that differ between two same-sized RGB24 surfaces.
int differing_pixels(cairo_surface_t* a, cairo_surface_t* b) {
  cairo_surface_flush(a);
  cairo_surface_flush(b);
  const int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
  const int stride = cairo_image_surface_get_stride(a);
  int n = 0;
  for (int y = 0; y < h; ++y) {
    const auto* ra =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(a) + y * stride);
    const auto* rb =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(b) + y * stride);
    for (int x = 0; x < w; ++x) n += (ra[x] & 0xffffff) != (rb[x] & 0xffffff);
  }
  return n;
}

// Redrawing only the damaged boxes gives the same picture as redrawing everything, through
// hits, popups, messages, ball ends, a person's flippers, pause, help and overlay.
TEST(Renderer, IncrementalDrawingMatchesAFullRedrawPixelForPixel) {
  SessionOptions o;
  o.tables = {shipped("composite"), shipped("single")};
  o.agents = {"flail"};
  o.first_agent = "flail";
  o.seed = 4;
  o.make_controller = [](const std::string& name,
                         const TableSpec& t) -> std::unique_ptr<Controller> {
    return std::make_unique<AgentController>(make_agent(name, t), t);
  };
  Session s(o);
  cairo_surface_t* inc = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 800);
  cairo_surface_t* ref = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 400, 800);
  Renderer incremental, full;
  full.set_full_redraw(true);
  std::size_t partial_frames = 0, worst = 0;
  const FrameStats stats{60, 1};
  for (int frame = 0; frame < 2400; ++frame) {
    switch (frame) {
      case 700:
        s.toggle_help();
        break;
      case 705:
        s.toggle_help();
        break;
      case 800:
        s.toggle_overlay();
        break;
      case 810:
        s.toggle_overlay();
        break;
      case 900:
        s.toggle_pause();
        break;
      case 903:
        s.toggle_pause();
        break;
      case 1200:
        s.next_table();
        break;
      case 1500:
        s.next_player();
        break;  // the person: the ball waits for Space
      case 1540:
        s.launch_key();
        break;
      case 1560:
        s.flipper_key(kLeft, true);
        break;
      case 1600:
        s.flipper_key(kLeft, false);
        break;
      default:
        break;
    }
    s.advance(1.0 / 60);
    incremental.draw(inc, s, stats);
    full.draw(ref, s, stats);
    const auto& d = incremental.damage();
    std::size_t area = 0;
    for (const IntBox& b : d) area += static_cast<std::size_t>(b.w) * b.h;
    if (area < 400u * 800u) ++partial_frames;
    worst = std::max(worst, area);
    if (frame % 3 == 0 || frame > 1500) {
      ASSERT_EQ(differing_pixels(inc, ref), 0) << "frame " << frame << ": " << s.status();
    }
  }
  EXPECT_GT(partial_frames, 2000u) << "most frames redraw only part of the window";
  cairo_surface_destroy(inc);
  cairo_surface_destroy(ref);
}

TEST(Renderer, AHeldFlipperIsDrawnUp) {
  SessionOptions o;
  o.tables = {shipped("single")};
  Session s(o);
  s.flipper_key(kLeft, true);
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 540, 1080);
  Renderer r;
  r.draw(img, s, FrameStats{});
  const FlipperSpec& f = s.table().flippers[0];
  EXPECT_TRUE(is_flipper(pixel_at(img, r.layout().to_px(along(f, f.up_angle, 0.7)))));
  EXPECT_FALSE(is_flipper(pixel_at(img, r.layout().to_px(along(f, f.rest_angle, 0.8)))));
  cairo_surface_destroy(img);
}

TEST(NoDisplay, PlayExitsTwoWithOneLineNamingTheHeadlessCommands) {
  for (const std::vector<std::string>& env :
       {std::vector<std::string>{"DISPLAY"}, std::vector<std::string>{"DISPLAY=:9999"}}) {
    Child c({}, env);  // `pinball` alone is `pinball play`
    EXPECT_EQ(c.wait_exit(8), 2) << env[0];
    const std::string err = c.stderr_text();
    EXPECT_NE(err.find("display"), std::string::npos) << err;
    for (const char* cmd : {"eval", "check-table", "--screenshot"}) {
      EXPECT_NE(err.find(cmd), std::string::npos) << cmd << " in " << err;
    }
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
  }
  Child w({"watch", "--agent", "flail"}, {"DISPLAY"});
  EXPECT_EQ(w.wait_exit(8), 2);
}

}  // namespace
}  // namespace pinball::view
