// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// What the front end draws, checked by its pixels: offscreen (no display needed), through the
// real `pinball ... --screenshot` and through the renderer on a live session.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>

#include "../test_tables.hpp"
#include "child.hpp"
#include "pinball/core/rng.hpp"
#include "pinball/game/game.hpp"
#include "pinball/view/key_bindings.hpp"
#include "pinball/view/key_input.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace {

using testing_support::Child;
using testing_support::field;
using testing_support::shipped;
using view_testing::rgb_image;

using view_testing::Pixel;
using view_testing::pixel_at;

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

  const SurfacePtr img(cairo_image_surface_create_from_png(png.c_str()));
  ASSERT_EQ(cairo_surface_status(img.get()), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(img.get()), 540);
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
  const SurfacePtr img = rgb_image(540, 1080);
  Renderer r;
  r.draw(img.get(), s, FrameStats{});
  const Rect reg = s.table().control;
  const double cw = (reg.x1 - reg.x0) / 10, ch = (reg.y1 - reg.y0) / 5;
  // Pick cells away from the flippers and walls: cell (3,2) lit, its neighbour (3,3) not.
  const Vec2 lit(reg.x0 + 3.5 * cw, reg.y0 + 2.5 * ch), unlit(reg.x0 + 3.5 * cw, reg.y0 + 3.5 * ch);
  const Pixel before_lit = pixel_at(img, r.layout().to_px(lit));
  s.toggle_overlay();
  r.draw(img.get(), s, FrameStats{});
  const Pixel a = pixel_at(img, r.layout().to_px(lit)), b = pixel_at(img, r.layout().to_px(unlit));
  EXPECT_GT(a.r, before_lit.r + 60) << "the ball's cell is highlighted";
  EXPECT_GT(a.r, b.r + 60) << "only that cell";
  // The heat map: the best column glows, the worst hardly.
  const Pixel hot = pixel_at(img, r.layout().to_px(Vec2(reg.x0 + 9.5 * cw, reg.y0 + 4.5 * ch)));
  const Pixel cold = pixel_at(img, r.layout().to_px(Vec2(reg.x0 + 0.5 * cw, reg.y0 + 4.5 * ch)));
  EXPECT_GT(hot.g, cold.g + 60) << hot.g << " vs " << cold.g;
}

TEST(Renderer, StaticLayerIsBuiltOncePerSizeAndTable) {
  SessionOptions o;
  o.tables = {shipped("single"), shipped("composite")};
  Session s(o);
  const SurfacePtr a = rgb_image(400, 800);
  const SurfacePtr b = rgb_image(500, 700);
  Renderer r;
  for (int i = 0; i < 5; ++i) r.draw(a.get(), s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 1);
  r.draw(b.get(), s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 2) << "resized";
  s.next_table();
  r.draw(b.get(), s, FrameStats{});
  r.draw(b.get(), s, FrameStats{});
  EXPECT_EQ(r.static_builds(), 3) << "new table";
}

// Flail watched on these tables, seed 4 (the incremental-drawing tests).
SessionOptions watching_flail(std::vector<std::string> tables) {
  return view_testing::flail_options(std::move(tables), 4);
}

// What an incremental-drawing test does to the session, by frame.
using Script = std::map<int, std::function<void(Session&)>>;

// Redrawing only the damaged boxes gives the same picture as redrawing everything, through
// hits, popups, messages, ball ends, a person's flippers, pause, help and overlay.
TEST(Renderer, IncrementalDrawingMatchesAFullRedrawPixelForPixel) {
  Session s(watching_flail({shipped("composite"), shipped("single")}));
  view_testing::TwoWayDrawing two(400, 800);
  const Script script = {
      {700, [](Session& s) { s.toggle_help(); }},
      {705, [](Session& s) { s.toggle_help(); }},
      {800, [](Session& s) { s.toggle_overlay(); }},
      {810, [](Session& s) { s.toggle_overlay(); }},
      {900, [](Session& s) { s.toggle_pause(); }},
      {903, [](Session& s) { s.toggle_pause(); }},
      {1200, [](Session& s) { s.next_table(); }},
      {1500, [](Session& s) { s.next_player(); }},  // the person: the ball waits for Space
      {1540, [](Session& s) { s.launch_key(); }},
      {1560, [](Session& s) { s.flipper_key(kLeft, true); }},
      {1600, [](Session& s) { s.flipper_key(kLeft, false); }},
  };
  for (int frame = 0; frame < 2400; ++frame) {
    if (const auto it = script.find(frame); it != script.end()) it->second(s);
    s.advance(1.0 / 60);
    two.draw(s);
    if (frame % 3 == 0 || frame > 1500) {
      ASSERT_EQ(two.differing_pixels(), 0) << "frame " << frame << ": " << s.status();
    }
  }
  EXPECT_GT(two.partial_frames(), 2000u) << "most frames redraw only part of the window";
}

TEST(Renderer, AHeldFlipperIsDrawnUp) {
  SessionOptions o;
  o.tables = {shipped("single")};
  Session s(o);
  s.flipper_key(kLeft, true);
  s.advance(0.1);  // the drawn flipper swings up over a few frames
  const SurfacePtr img = rgb_image(540, 1080);
  Renderer r;
  r.draw(img.get(), s, FrameStats{});
  const FlipperSpec& f = s.table().flippers[0];
  EXPECT_TRUE(is_flipper(pixel_at(img, r.layout().to_px(along(f, f.up_angle, 0.7)))));
  EXPECT_FALSE(is_flipper(pixel_at(img, r.layout().to_px(along(f, f.rest_angle, 0.8)))));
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

// ---- The arcade table's art ---------------------------------------------------------------

// A person's session on the arcade table (the ball waits in the lane).
// Paused, the messages wait: not drawn under PAUSED (where one ran into it: "SKILL PAUSED
// 2500"), and their time stands still, so they are seen once the game resumes.
TEST(Renderer, PausedTheMessagesWaitUndrawnAndAreSeenAfter) {
  SessionOptions o;
  o.tables = {shipped("single")};
  o.seed = 6;
  Session s(o);
  s.advance(3.0);  // the opening messages gone
  ASSERT_TRUE(s.messages().empty());
  s.toggle_pause();
  const SurfacePtr a = rgb_image(400, 800);
  const SurfacePtr b = rgb_image(400, 800);
  Renderer r;
  r.set_full_redraw(true);
  r.draw(a.get(), s, FrameStats{60, 1});
  s.toggle_mute();
  s.toggle_mute();  // "sound on": a message, and the sound as it was
  ASSERT_FALSE(s.messages().empty());
  r.draw(b.get(), s, FrameStats{60, 1});
  cairo_surface_flush(a.get());
  cairo_surface_flush(b.get());
  const int n = cairo_image_surface_get_stride(a.get()) * 800;
  EXPECT_EQ(std::memcmp(cairo_image_surface_get_data(a.get()),
                        cairo_image_surface_get_data(b.get()), static_cast<std::size_t>(n)),
            0)
      << "a message drawn under PAUSED";
  s.advance(3.0);
  EXPECT_FALSE(s.messages().empty()) << "it expired unseen while paused";
  s.toggle_pause();
  s.advance(0.5);
  EXPECT_FALSE(s.messages().empty());
  s.advance(1.0);
  EXPECT_TRUE(s.messages().empty()) << "resumed, its time runs again";
}

// Watched at 8x, hits on one thing while its popup is young add up in it: never two popups
// piled on one slingshot (the playtest saw an unreadable pile of "+10" there).
TEST(Session, PopupsAtOnePlaceAddUpInsteadOfPilingAtSpeed) {
  Session s(watching_flail({shipped("arcade")}));
  for (int i = 0; i < 3; ++i) s.faster();  // 2x, 4x, 8x
  ASSERT_GE(s.speed(), 8.0);
  int merged = 0;
  for (int frame = 0; frame < 60 * 20; ++frame) {
    s.advance(1.0 / 60);
    const auto& p = s.popups();
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (p[i].key == p[j].key) {
          ASSERT_GE(std::abs(p[i].born - p[j].born), 0.45)
              << "frame " << frame << ": " << p[i].text << " on " << p[j].text;
        }
      }
      merged += p[i].until - p[i].born > 0.9 + 1e-9;  // lasted past one popup's time: added to
    }
  }
  EXPECT_GT(merged, 0) << "no hits added up in 20 s at 8x";
}

SessionOptions arcade_options() {
  SessionOptions o;
  o.tables = {shipped("arcade")};
  o.seed = 5;
  return o;
}

int brightness(const Pixel& p) {
  return p.r + p.g + p.b;
}

bool same(const Pixel& a, const Pixel& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

// The mean brightness of the pixels within `radius` px of `c` (a lamp's middle, lettering
// and all).
double mean_brightness(const SurfacePtr& img, const Vec2& c, double radius) {
  double sum = 0;
  int n = 0;
  for (double dy = -radius; dy <= radius; dy += 1) {
    for (double dx = -radius; dx <= radius; dx += 1) {
      if (dx * dx + dy * dy > radius * radius) continue;
      sum += brightness(pixel_at(img, c + Vec2(dx, dy)));
      ++n;
    }
  }
  return n > 0 ? sum / n : 0;
}

int lamp_index(const TableSpec& t, const std::string& shows) {
  for (std::size_t i = 0; i < t.lamps.size(); ++i) {
    if (t.lamps[i].shows == shows) return static_cast<int>(i);
  }
  return -1;
}

// Draws `g` (a game on the session's table) in a fresh renderer and returns the image.
SurfacePtr render_game(Session& s, const Game& g, int w = 540, int h = 1080) {
  s.show_game(g);
  SurfacePtr img = rgb_image(w, h);
  Renderer r;
  r.draw(img.get(), s, FrameStats{});
  return img;
}

// A person's session on the arcade table, its layout at render_game's size, and a game on its
// table for a test to set up and draw (render_game).
class ArcadeArt : public ::testing::Test {
 protected:
  Session s{arcade_options()};
  const TableSpec& t = s.table();
  const Layout l = compute_layout(t, 540, 1080);
  Game g{t, 1, 3};
};

TEST_F(ArcadeArt, ADropTargetStandingLooksUnlikeItsSlotWhenDown) {
  ASSERT_FALSE(t.drop_targets.empty());
  const SurfacePtr up = render_game(s, g);
  for (int i = 0; i < g.world().drop_target_count(); ++i) g.world().set_drop_target(i, false);
  const SurfacePtr down = render_game(s, g);
  for (const DropTargetSpec& d : t.drop_targets) {
    const Vec2 face = d.a + 0.2 * (d.b - d.a);  // on the target, clear of its number
    const Pixel a = pixel_at(up, l.to_px(face)), b = pixel_at(down, l.to_px(face));
    EXPECT_GT(brightness(a), brightness(b) + 200)
        << d.name << ": standing " << a.r << "," << a.g << "," << a.b << " down " << b.r << ","
        << b.g << "," << b.b;
  }
}

TEST_F(ArcadeArt, ALitLampIsBrighterThanTheSameLampOff) {
  const int save = lamp_index(t, "ball_save"), tilt = lamp_index(t, "tilt");
  ASSERT_GE(save, 0);
  ASSERT_GE(tilt, 0);
  const double middle = 0.5 * t.lamps[static_cast<std::size_t>(save)].radius * l.scale;
  const SurfacePtr off = render_game(s, g);
  g.launch();                              // the ball saver is on for the first seconds of a ball
  for (int k = 0; k < 4; ++k) g.nudge(0);  // nudges in a row: warnings, then tilt
  ASSERT_TRUE(g.tilted());
  ASSERT_TRUE(g.lamp_lit(tilt));
  const SurfacePtr on = render_game(s, g);
  {
    const Vec2 c = l.to_px(t.lamps[static_cast<std::size_t>(tilt)].centre);
    EXPECT_GT(mean_brightness(on, c, middle), mean_brightness(off, c, middle) + 150) << "TILT";
  }
  // The ball saver's lamp (no tilt this time: a tilt switches the saver off).
  Game h(t, 1, 3);
  h.launch();
  ASSERT_TRUE(h.lamp_lit(save));
  const SurfacePtr saved = render_game(s, h);
  const Vec2 c = l.to_px(t.lamps[static_cast<std::size_t>(save)].centre);
  EXPECT_GT(mean_brightness(saved, c, middle), mean_brightness(off, c, middle) + 150) << "SAVE";
}

TEST_F(ArcadeArt, ALitRolloverLooksUnlikeAnUnlitOne) {
  g.launch();
  const SurfacePtr unlit = render_game(s, g);
  // Roll the ball down through lane A.
  const RolloverSpec& a = t.rollovers[0];
  ASSERT_EQ(a.label, "A");
  g.world().place_ball(a.centre + Vec2(0, 0.03), Vec2(0, -0.6));
  for (int k = 0; k < 80 && !g.rollover_lit(0); ++k) g.step();
  ASSERT_TRUE(g.rollover_lit(0));
  const SurfacePtr lit = render_game(s, g);
  const Vec2 ring = l.to_px(a.centre + Vec2(a.radius * 0.92, 0));         // its ring
  const Vec2 insert = l.to_px(a.centre + Vec2(0.006, a.radius + 0.017));  // its letter's lamp
  EXPECT_GT(brightness(pixel_at(lit, insert)), brightness(pixel_at(unlit, insert)) + 150);
  EXPECT_FALSE(same(pixel_at(lit, ring), pixel_at(unlit, ring)));
  // The other lanes stay unlit.
  const Vec2 other = l.to_px(t.rollovers[2].centre + Vec2(0.006, t.rollovers[2].radius + 0.017));
  EXPECT_TRUE(same(pixel_at(lit, other), pixel_at(unlit, other)));
}

// The topmost pixel row (from the ball down) of the plunger's red tip in the lane's middle.
int plunger_tip_row(const SurfacePtr& img, const Layout& l, const TableSpec& t) {
  const Vec2 top = l.to_px(t.launcher.position), bottom = l.to_px(Vec2(t.launcher.position.x(), 0));
  for (int y = static_cast<int>(top.y()); y <= static_cast<int>(bottom.y()); ++y) {
    const Pixel p = pixel_at(img, Vec2(top.x(), y + 0.5));
    if (p.r > 100 && p.r > 3 * p.g && p.r > 3 * p.b) return y;
  }
  return -1;
}

TEST_F(ArcadeArt, ThePlungerIsDrawnFurtherBackTheLongerSpaceIsHeld) {
  const SurfacePtr img = rgb_image(540, 1080);
  Renderer r;
  r.draw(img.get(), s, FrameStats{});
  const Layout drawn = r.layout();  // the renderer's own
  const int rest = plunger_tip_row(img, drawn, t);
  ASSERT_GE(rest, 0) << "the plunger's tip under the ball";
  EXPECT_TRUE(is_ball(pixel_at(img, drawn.to_px(t.launcher.position))));
  s.launch_key();  // Space held: the pull grows for a second
  s.advance(0.5);
  r.draw(img.get(), s, FrameStats{});
  const int half = plunger_tip_row(img, drawn, t);
  s.advance(1.0);
  ASSERT_DOUBLE_EQ(s.plunger_pull(), 1.0);
  r.draw(img.get(), s, FrameStats{});
  const int full = plunger_tip_row(img, drawn, t);
  EXPECT_GT(half, rest + 3);
  EXPECT_GT(full, half + 3);
  // The ball rests on the tip: it went back with it.
  EXPECT_FALSE(
      is_ball(pixel_at(img, drawn.to_px(t.launcher.position + Vec2(0, 0.8 * t.ball_radius)))));
  EXPECT_TRUE(is_ball(pixel_at(img, drawn.to_px(t.launcher.position - Vec2(0, 0.015)))));
  // The paper's tables have no plunger to pull: Space launches at once.
  SessionOptions o;
  o.tables = {shipped("single")};
  Session p(o);
  p.launch_key();
  EXPECT_TRUE(p.game().ball_in_play());
}

TEST(Renderer, AFastBallHasATrailBehindItAndASlowOneNone) {
  for (const char* table : {"arcade", "single"}) {
    SessionOptions o;
    o.tables = {shipped(table)};
    Session s(o);
    const TableSpec& t = s.table();
    const Layout l = compute_layout(t, 540, 1080);
    const double r = t.ball_radius;
    const Vec2 at(0.38, 0.58), away(0.38, 0.40);
    Game g(t, 1, 3);
    g.launch();
    g.world().place_ball(away, Vec2(0, -0.5));
    const SurfacePtr empty = render_game(s, g);
    g.world().place_ball(at, Vec2(0, -0.8));
    const SurfacePtr slow = render_game(s, g);
    g.world().place_ball(at, Vec2(0, -3.5));
    const SurfacePtr fast = render_game(s, g);
    // Behind the ball (it moves down the table, so above it), clear of its shadow.
    int trail = 0, ghost = 0;
    for (double k : {1.6, 2.2, 2.8}) {
      const Vec2 p = l.to_px(at + Vec2(0, k * r));
      trail += same(pixel_at(fast, p), pixel_at(empty, p)) ? 0 : 1;
      ghost += same(pixel_at(slow, p), pixel_at(empty, p)) ? 0 : 1;
    }
    EXPECT_EQ(trail, 3) << table << ": the fast ball's trail";
    EXPECT_EQ(ghost, 0) << table << ": a slow ball leaves none";
    // Ahead of it nothing either way.
    const Vec2 ahead = l.to_px(at - Vec2(0, 2.2 * r));
    EXPECT_TRUE(same(pixel_at(fast, ahead), pixel_at(empty, ahead))) << table;
  }
}

// Issue 29: the flipper is drawn where the physics has it, with no frames of lag: the frame
// after a key's press shows it up (World::flipper_angle), every frame while it is held too,
// and the frame after the release shows it down. A press and release within one frame (an
// agent's one-tick strike) is still seen: up for one frame.
TEST(Renderer, AFlipperIsDrawnWhereThePhysicsHasItTheFrameAfterItsKey) {
  for (const char* table : {"arcade", "single"}) {
    SessionOptions o;
    o.tables = {shipped(table)};
    Session s(o);
    KeyInput keys(s);
    const FlipperSpec& f = s.table().flippers[0];
    const SurfacePtr img = rgb_image(540, 1080);
    Renderer r;
    r.draw(img.get(), s, FrameStats{});
    const Layout& l = r.layout();
    auto drawn_up = [&] { return is_flipper(pixel_at(img, l.to_px(along(f, f.up_angle, 0.8)))); };
    auto drawn_down = [&] {
      return is_flipper(pixel_at(img, l.to_px(along(f, f.rest_angle, 0.8))));
    };
    ASSERT_TRUE(drawn_down() && !drawn_up()) << table;
    const KeyEvent z{52, keysym::kZ, keysym::kZ, "z"};
    keys.press(z);
    EXPECT_TRUE(s.game().world().flipper_up(kLeft)) << "the physics flipper is up at once";
    for (int frame = 0; frame < 8; ++frame) {
      s.advance(1.0 / 60);
      r.draw(img.get(), s, FrameStats{});
      EXPECT_EQ(s.flipper_visual_angle(kLeft), s.game().world().flipper_angle(kLeft))
          << table << " frame " << frame;
      EXPECT_TRUE(drawn_up()) << table << " frame " << frame << ": up from the first frame";
      EXPECT_FALSE(drawn_down()) << table << " frame " << frame;
    }
    keys.release(z.code);
    s.advance(1.0 / 60);
    r.draw(img.get(), s, FrameStats{});
    EXPECT_EQ(s.flipper_visual_angle(kLeft), f.rest_angle) << table;
    EXPECT_TRUE(drawn_down() && !drawn_up()) << table << ": down the frame after the release";
    // Pressed and released between two frames: that frame shows it up, the next one down.
    s.flipper_key(kLeft, true);
    s.flipper_key(kLeft, false);
    r.draw(img.get(), s, FrameStats{});
    EXPECT_TRUE(drawn_up()) << table << ": a one-frame strike is seen";
    s.advance(1.0 / 60);
    r.draw(img.get(), s, FrameStats{});
    EXPECT_TRUE(drawn_down() && !drawn_up()) << table;
    EXPECT_EQ(s.flipper_visual_angle(kLeft), s.game().world().flipper_angle(kLeft)) << table;
  }
}

// While a person's ball waits the lit skill lamp blinks, and the flipper buttons move it (the
// skill shot is aimed): the picture changes by itself a few times a second
// (Renderer::next_change tells the window when), and not at all when paused.
TEST_F(ArcadeArt, WaitingForTheLaunchTheAimedSkillLampBlinksAndTheFlippersMoveIt) {
  const SurfacePtr img = rgb_image(540, 1080);
  Renderer r;
  r.draw(img.get(), s, FrameStats{});
  EXPECT_FALSE(s.animating());
  const double next = r.next_change(s);
  EXPECT_GT(next, s.wall_time());
  EXPECT_LE(next, s.wall_time() + 0.5) << "a few changes a second";
  std::vector<int> lit_at;
  for (int step = 0; step < 6; ++step) {
    s.advance(r.next_change(s) - s.wall_time() + 1e-6);
    r.draw(img.get(), s, FrameStats{});
    int lit = -1, n = 0;
    for (std::size_t i = 0; i < t.lamps.size(); ++i) {
      if (t.lamps[i].shows.rfind("skill:", 0) != 0) continue;
      const Pixel p = pixel_at(img, r.layout().to_px(t.lamps[i].centre));
      if (p.g > 200) lit = static_cast<int>(i), ++n;
    }
    EXPECT_LE(n, 1) << "one skill lamp at a time";
    lit_at.push_back(lit);
    if (step == 2) {  // the right flipper button moves the lit lane on
      s.flipper_key(kRight, true);
      s.flipper_key(kRight, false);
    }
  }
  // Blinking (lit and dark in turn, one lamp), then another lamp after the button.
  const auto lamp_of = [&](int from) {
    int lamp = -1, dark = 0;
    for (int k = from; k < from + 3; ++k) {
      if (lit_at[static_cast<std::size_t>(k)] < 0) {
        ++dark;
      } else {
        EXPECT_TRUE(lamp < 0 || lamp == lit_at[static_cast<std::size_t>(k)]) << k;
        lamp = lit_at[static_cast<std::size_t>(k)];
      }
    }
    EXPECT_GE(dark, 1) << "it blinks";
    return lamp;
  };
  const int before = lamp_of(0), after = lamp_of(3);
  EXPECT_GE(before, 0);
  EXPECT_GE(after, 0);
  EXPECT_NE(before, after) << "the button moved it";
  s.toggle_pause();
  EXPECT_GT(r.next_change(s), s.wall_time() + 1e6) << "paused: nothing to draw";
}

// The arcade table's art redraws only what changed, and gives a full redraw's pixels: through
// bumper and slingshot flashes, targets, lanes, lamps, the plunger, nudges and tilt.
TEST_F(ArcadeArt, IncrementalDrawingMatchesAFullRedrawPixelForPixel) {
  Session watched(watching_flail({shipped("arcade")}));
  view_testing::TwoWayDrawing two(400, 800);
  bool saw_pull = false, saw_tilt = false, saw_bonus = false;
  const auto nudge = [](int side) { return [side](Session& s) { s.nudge_key(side); }; };
  const Script script = {
      {700, [](Session& s) { s.toggle_help(); }},
      {705, [](Session& s) { s.toggle_help(); }},
      {900, [](Session& s) { s.toggle_pause(); }},
      {903, [](Session& s) { s.toggle_pause(); }},
      // The person, in a new game: the ball waits for Space (the skill lamps chase) whether or
      // not the agent's ball had ended.
      {1400,
       [](Session& s) {
         s.next_player();
         s.new_game();
       }},
      {1500, [](Session& s) { s.launch_key(); }},      // pulling the plunger ...
      {1540, [](Session& s) { s.launch_release(); }},  // ... and letting go
      {1600, nudge(0)},                                // warnings, then tilt
      {1602, nudge(1)},
      {1604, nudge(0)},
      {1606, nudge(1)},
      {1700, [](Session& s) { s.flipper_key(kLeft, true); }},
      {1720, [](Session& s) { s.flipper_key(kLeft, false); }},
      // A last ball, not tilted, that drains with a bonus to count.
      {2400, [](Session& s) { s.new_game(); }},
      {2450, [](Session& s) { s.launch_key(); }},
      {2500, [](Session& s) { s.launch_release(); }},
  };
  for (int frame = 0; frame < 4200 && !(saw_bonus && frame > 2400); ++frame) {
    if (const auto it = script.find(frame); it != script.end()) it->second(watched);
    watched.advance(1.0 / 60);
    saw_pull = saw_pull || watched.plunger_pull() > 0;
    saw_tilt = saw_tilt || watched.game().tilted();
    saw_bonus = saw_bonus || watched.bonus_count().until > watched.wall_time();
    two.draw(watched);
    if (frame % 3 == 0 || frame > 1390) {
      ASSERT_EQ(two.differing_pixels(), 0)
          << "frame " << frame << " at " << two.where_they_differ() << ": " << watched.status();
    }
  }
  EXPECT_GT(two.partial_frames(), 2000u) << "most frames redraw only part of the window";
  EXPECT_TRUE(saw_pull && saw_tilt && saw_bonus)
      << "the plunger, a tilt and a bonus count seen: pull " << saw_pull << ", tilt " << saw_tilt
      << ", bonus " << saw_bonus;
}

}  // namespace
}  // namespace pinball::view
