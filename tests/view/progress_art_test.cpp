// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The game's progress drawn (issue 29; docs/frontend.md, "Progress on screen"), checked by its
// pixels and the HUD's texts: on the arcade table with a saucer, a spinner, a lock, a jackpot,
// a [[mode]] and the match added as table text, every ball of a multiball is drawn, the
// saucer's hole, the spinner's blade turning after its event, the mode's name and seconds
// left, the MULTIBALL callout after kMultiball, and the match number at game over.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/game/game.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace progress_art_test {
namespace {

using testing_support::shipped_text;
using view_testing::rgb_image;

constexpr int kW = 540, kH = 1080;

// The arcade table (without its own progress rules) with progress rules, a mode, a second
// saucer and a spinner (lane A), as a file.
std::string progress_table_file() {
  std::string text = testing_support::arcade_text_without_progress();
  const std::string anchor = "name = \"lane A\"\n";
  text.insert(text.find(anchor) + anchor.size(), "spinner = true\n");
  text.insert(text.find("[rules]\n") + 8,
              "mode_start = \"lane B\"\nmatch = true\n"
              "lock = \"lane C\"\nlock_lit_by = \"drops\"\nlocks = 1\nmultiball_balls = 2\n"
              "jackpot = [\"lane A\"]\njackpot_points = 10000\njackpot_step = 5000\n");
  text +=
      "\n[[mode]]\nname = \"Bumpers\"\nshots = [\"bumper 1\", \"bumper 2\", \"bumper 3\"]\n"
      "count = 2\ntime = 20\npoints = 5000\n"
      "\n[[saucer]]\nname = \"scoop\"\ncentre = [0.25, 0.80]\nradius = 0.015\n"
      "max_speed = 2.0\neject_deg = 200\neject_speed = 1.2\n";
  const std::string path = view_testing::fresh_dir("progress_art", "table") + "/progress.toml";
  std::ofstream(path) << text;
  return path;
}

SessionOptions options() {
  static const std::string path = progress_table_file();
  return view_testing::idle_options({path}, view_testing::fresh_dir("progress_art", "scores"));
}

using view_testing::Pixel;
using view_testing::pixel_at;
bool is_ball(const Pixel& p) {
  return p.r > 150 && p.g > 150 && p.b > 150 &&
         std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) < 50;
}
int brightness(const Pixel& p) {
  return (p.r + p.g + p.b) / 3;
}

int rollover(const TableSpec& t, const std::string& name) {
  for (std::size_t i = 0; i < t.rollovers.size(); ++i) {
    if (t.rollovers[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no rollover " << name;
  return 0;
}

void steps(Game& g, int n) {
  for (int i = 0; i < n && g.ball_in_play(); ++i) {
    g.step();
    g.clear_events();
  }
}

// Puts the ball just below rollover `name`, rolling up through it.
void aim_at(Game& g, const std::string& name) {
  const RolloverSpec& r = g.table().rollovers[static_cast<std::size_t>(rollover(g.table(), name))];
  g.world().place_ball(r.centre + Vec2(0, r.radius + 0.01), Vec2(0, -0.3));
}

Game in_play(const TableSpec& t) {
  Game g(t, 7, 1);
  g.launch();
  steps(g, 1);
  return g;
}

// The drop bank lights the lock; a roll through lane C locks a ball (the next one, served from
// the launcher, is in play).
void light_the_lock(Game& g) {
  for (int k = 0; k < 3 && !g.lock_lit(); ++k) {
    for (const DropTargetSpec& d : g.table().drop_targets) {
      g.world().place_ball((d.a + d.b) / 2 + Vec2(0.03, 0), Vec2(-1.2, 0));
      steps(g, 80);
    }
    steps(g, 600);  // the bank resets
  }
  EXPECT_TRUE(g.lock_lit());
}

// The ball resting mid-table for `ticks` (no drain while time passes).
void hold(Game& g, int ticks) {
  for (int i = 0; i < ticks; i += 500) {
    g.world().place_ball(Vec2(0.3, 0.5), Vec2(0, 0));
    steps(g, std::min(500, ticks - i));
  }
}

// A ball locked and the lock lit again: the next roll through lane C starts multiball.
Game with_a_ball_locked(const TableSpec& t) {
  Game g = in_play(t);
  light_the_lock(g);
  aim_at(g, "lane C");
  steps(g, 120);
  EXPECT_EQ(g.balls_locked(), 1);
  light_the_lock(g);
  return g;
}

const DrawnText* find_text(const std::vector<DrawnText>& texts, const std::string& part) {
  for (const DrawnText& d : texts) {
    if (d.text.find(part) != std::string::npos) return &d;
  }
  return nullptr;
}

// Pixels inside `box` (px) that differ by more than 60 in brightness between a and b.
int changed_pixels(const SurfacePtr& a, const SurfacePtr& b, const PixelBox& box) {
  int n = 0;
  for (int y = static_cast<int>(box.y); y < static_cast<int>(box.y + box.h); ++y) {
    for (int x = static_cast<int>(box.x); x < static_cast<int>(box.x + box.w); ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      n += std::abs(brightness(pixel_at(a, p)) - brightness(pixel_at(b, p))) > 60;
    }
  }
  return n;
}

SurfacePtr draw(const Session& s, Renderer& r) {
  SurfacePtr img = rgb_image(kW, kH);
  r.draw(img.get(), s, FrameStats{});
  return img;
}

TEST(ProgressArt, EveryBallOfAMultiballIsDrawnAndAHeldBallSitsInItsSaucer) {
  Session s(options());
  Game g = with_a_ball_locked(s.table());
  aim_at(g, "lane C");  // the shot after the locks: multiball
  steps(g, 120);
  ASSERT_TRUE(g.multiball());
  for (int i = 0; i < 20 && g.world().ball_count() < 2; ++i) hold(g, 250);
  ASSERT_EQ(g.world().ball_count(), 2);
  s.show_game(g);
  Renderer r;
  const SurfacePtr img = draw(s, r);
  const Layout& l = r.layout();
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(is_ball(pixel_at(img, l.to_px(g.world().ball_position(i)))))
        << "ball " << i << " at " << g.world().ball_position(i).transpose();
  }
  // A ball held in the saucer is drawn at its centre, over the dark hole.
  const SaucerSpec& sc = s.table().saucers.at(0);
  Game h = in_play(s.table());
  h.world().place_ball(sc.centre + Vec2(0, 0.004), Vec2(0, 0));
  steps(h, 5);
  ASSERT_TRUE(h.world().ball_held(0));
  s.show_game(h);
  const SurfacePtr held = draw(s, r);
  EXPECT_TRUE(is_ball(pixel_at(held, l.to_px(sc.centre))));
}

TEST(ProgressArt, ASaucerIsADarkHoleWithAMetalRim) {
  Session s(options());
  Renderer r;
  const SurfacePtr img = draw(s, r);
  const Layout& l = r.layout();
  const SaucerSpec& sc = s.table().saucers.at(0);
  const double hole = std::max(sc.radius, s.table().ball_radius * 1.15);
  const Pixel middle = pixel_at(img, l.to_px(sc.centre));
  EXPECT_LT(brightness(middle), 20) << "the hole is dark";
  const Pixel rim = pixel_at(img, l.to_px(sc.centre + Vec2(-hole - 0.0015, 0.0005)));
  EXPECT_GT(brightness(rim), 110) << "the rim is metal";
  EXPECT_LT(std::max({rim.r, rim.g, rim.b}) - std::min({rim.r, rim.g, rim.b}), 60) << "grey";
}

TEST(ProgressArt, ASpinnersBladeTurnsForAMomentAfterItsEventAndComesToRest) {
  Session s(options());
  Game g = in_play(s.table());
  const int a = rollover(s.table(), "lane A");
  const RolloverSpec& r = s.table().rollovers[static_cast<std::size_t>(a)];
  g.world().place_ball(r.centre + Vec2(0, r.radius + 0.002), Vec2(0, -2.0));
  s.show_game(g);
  Renderer rd;
  const SurfacePtr rest = draw(s, rd);
  const Layout& l = rd.layout();
  // The blade's box, above the ball's way out (the ball leaves upwards).
  const Vec2 lo = l.to_px(r.centre + Vec2(-r.radius * 1.3, r.radius));
  const Vec2 hi = l.to_px(r.centre + Vec2(r.radius * 1.3, -r.radius));
  const PixelBox blade{lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
  bool turned = false;
  for (int f = 0; f < 6 && !turned; ++f) {
    s.advance(1.0 / 60);
    turned = s.spinning();
  }
  ASSERT_TRUE(turned) << "the kSpinner event set the blade turning";
  int most = 0;
  for (int f = 0; f < 20 && s.spinning(); ++f) {
    s.advance(1.0 / 120);
    Renderer fresh;
    most = std::max(most, changed_pixels(rest, draw(s, fresh), blade));
  }
  EXPECT_GT(most, 20) << "the blade looked turned in some frame";
  for (int f = 0; f < 200 && s.spinning(); ++f) s.advance(1.0 / 60);
  EXPECT_FALSE(s.spinning());
  EXPECT_NEAR(std::remainder(s.spinner_angle(a), kPi), 0, 1e-9) << "at rest, hanging down";
}

TEST(ProgressArt, TheHudShowsTheModeRunningWithItsSecondsLeft) {
  Session s(options());
  Game g = in_play(s.table());
  aim_at(g, "lane B");
  steps(g, 120);
  ASSERT_EQ(g.mode(), 0);
  s.show_game(g);
  const auto texts = view_testing::texts_drawn(s, kW, kH);
  const int left = static_cast<int>(std::ceil(g.mode_time_left() - 1e-9));
  const std::string want = "BUMPERS 0/2 " + std::to_string(left) + " s";
  const DrawnText* d = find_text(texts, want);
  ASSERT_NE(d, nullptr) << "no HUD text with " << want;
  EXPECT_EQ(d->where, "hud");
  EXPECT_GE(d->box.h, 11) << "readable";
  // The seconds count down.
  hold(g, static_cast<int>(std::lround(3 / s.table().time_step)));
  s.show_game(g);
  EXPECT_NE(find_text(view_testing::texts_drawn(s, kW, kH),
                      "BUMPERS 0/2 " + std::to_string(left - 3) + " s"),
            nullptr);
}

TEST(ProgressArt, AMultiballCalloutAppearsAfterTheMultiballStarts) {
  Session s(options());
  Game g = with_a_ball_locked(s.table());
  aim_at(g, "lane C");
  s.show_game(g);
  Renderer r;
  const SurfacePtr before = draw(s, r);
  bool callout = false;
  for (int f = 0; f < 60 && !callout; ++f) {
    s.advance(1.0 / 60);
    for (const Message& m : s.messages()) callout = callout || (m.big && m.text == "MULTIBALL");
  }
  ASSERT_TRUE(callout) << s.status();
  EXPECT_TRUE(s.game().multiball());
  Renderer fresh;
  const SurfacePtr after = draw(s, fresh);
  const Layout& l = fresh.layout();
  const Vec2 c = l.to_px(Vec2(s.table().width / 2, s.table().height * 0.545));
  // (0.545 of the height: TableArt::zones().big_y, where the art tables show big messages.)
  const PixelBox band{c.x() - l.field.w * 0.25, c.y() - 40, l.field.w * 0.5, 60};
  EXPECT_GT(changed_pixels(before, after, band), 150) << "the big callout is drawn mid-table";
}

TEST(ProgressArt, TheMatchNumberShowsAtGameOver) {
  Session s(options());
  Game g = in_play(s.table());
  for (int k = 0; k < 3 && !g.game_over(); ++k) {
    g.world().place_ball(Vec2(0.238, s.table().drain_y + 0.001), Vec2(0, -1));
    for (int i = 0; i < 4000 && g.ball_in_play(); ++i) g.step();
    if (g.waiting_for_launch()) {
      g.launch();
      steps(g, 1);
    }
  }
  ASSERT_TRUE(g.game_over());
  ASSERT_GE(g.match_number(), 0);
  s.show_game(g);
  char want[16];
  std::snprintf(want, sizeof want, "MATCH %02d", g.match_number());
  const std::vector<DrawnText> texts = view_testing::texts_drawn(s, kW, kH);  // d points into it
  const DrawnText* d = find_text(texts, want);
  ASSERT_NE(d, nullptr) << "no " << want;
  EXPECT_EQ(d->where, "hud");
}

// The new parts keep incremental drawing equal to a full redraw: a spinner turning, the
// multiball's balls and callouts, the mode's seconds counting down in the HUD.
TEST(ProgressArt, IncrementalDrawingMatchesAFullRedrawThroughSpinsAndMultiball) {
  Session s(options());
  view_testing::TwoWayDrawing two(400, 800);
  Game g = with_a_ball_locked(s.table());
  aim_at(g, "lane C");
  s.show_game(g);
  bool spun = false;
  for (int frame = 0; frame < 420; ++frame) {
    if (frame == 200) {
      Game h = s.game();
      const RolloverSpec& r =
          h.table().rollovers[static_cast<std::size_t>(rollover(h.table(), "lane A"))];
      h.world().place_ball(r.centre + Vec2(0, r.radius + 0.002), Vec2(0, -2.0));
      s.show_game(h);
    }
    s.advance(1.0 / 60);
    spun = spun || s.spinning();
    two.draw(s);
    ASSERT_EQ(two.differing_pixels(), 0) << "frame " << frame << ": " << two.where_they_differ();
  }
  EXPECT_TRUE(spun);
  EXPECT_GT(two.partial_frames(), 300u);
}

}  // namespace
}  // namespace progress_art_test
}  // namespace pinball::view
