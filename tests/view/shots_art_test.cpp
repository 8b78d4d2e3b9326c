// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// A ramp drawn raised (docs/tables.md, [[ramp]]), checked by its pixels: on the test table
// tests/tables/shots.toml, the ramp's plastic and chrome rails differ from the bare playfield of
// the same table without the ramp, its entrance arrow is lit while what it lights is still to
// light and dark once it is, and its hidden sensors draw no rollover.
#include <cairo.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../../src/view/hud.hpp"
#include "../test_tables.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace shots_art_test {
namespace {

using view_testing::Pixel;
using view_testing::pixel_at;
using view_testing::rgb_image;

constexpr int kW = 540, kH = 1080;
const std::string kShots = std::string(PINBALL_TEST_TABLES_DIR) + "/shots.toml";

// The test table without its ramp (and the rules that name it), as a file.
std::string bare_table_file() {
  std::string t = testing_support::read_text(kShots);
  const std::size_t a = t.find("\n[[ramp]]\n");
  const std::size_t b = t.find("\n[[mode]]\n");
  t.erase(a, b - a);
  t.replace(t.find("shots = [\"centre ramp\", \"left orbit\"]"), 37, "shots = [\"left orbit\"]");
  t.erase(t.find("jackpot = [\"centre ramp\"]\n"), 26);
  const std::string path = view_testing::fresh_dir("shots_art", "table") + "/bare.toml";
  std::ofstream(path) << t;
  return path;
}

SessionOptions options(const std::string& table) {
  return view_testing::idle_options({table}, view_testing::fresh_dir("shots_art", "scores"));
}

int brightness(const Pixel& p) {
  return (p.r + p.g + p.b) / 3;
}
int difference(const Pixel& a, const Pixel& b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

SurfacePtr draw(const Session& s, Renderer& r) {
  SurfacePtr img = rgb_image(kW, kH);
  r.draw(img.get(), s, FrameStats{});
  return img;
}

TEST(ShotsArt, TheRampIsDrawnOverThePlayfieldItsSensorsAreNot) {
  Session with(options(kShots));
  Session bare(options(bare_table_file()));
  ASSERT_EQ(with.table().ramps.size(), 1u);
  ASSERT_TRUE(bare.table().ramps.empty());
  Renderer rw, rb;
  const SurfacePtr a = draw(with, rw), b = draw(bare, rb);
  const Layout& l = rw.layout();
  const RampSpec& r = with.table().ramps[0];
  const TableSpec& t = with.table();
  // Along the lane (its centreline, between the sensors), the plastic tints the playfield, and
  // on the rails the chrome is bright.
  int tinted = 0, chrome = 0, samples = 0;
  for (std::size_t k = 1; k + 1 < r.path.size(); ++k) {
    const Vec2 mid = r.path[k];
    tinted += difference(pixel_at(a, l.to_px(mid)), pixel_at(b, l.to_px(mid))) > 40;
    const Vec2 rail = t.walls[static_cast<std::size_t>(r.left_rail)].points[k];
    chrome += brightness(pixel_at(a, l.to_px(rail))) > 120;
    chrome -= brightness(pixel_at(b, l.to_px(rail))) > 120;  // not so without the ramp
    ++samples;
  }
  EXPECT_EQ(tinted, samples);
  EXPECT_EQ(chrome, samples);
  // Away from the ramp the two drawings agree (the same table otherwise).
  const Vec2 far(0.40, 0.40);
  EXPECT_LT(difference(pixel_at(a, l.to_px(far)), pixel_at(b, l.to_px(far))), 10);
  // A hidden sensor draws no rollover button: at the exit sensor's centre (on the plastic,
  // away from any insert) the pixel is the plastic's, as halfway along the lane's last piece.
  const Vec2 exit = t.rollovers[static_cast<std::size_t>(r.exit)].centre;
  const Pixel on_sensor = pixel_at(a, l.to_px(exit));
  EXPECT_LT(brightness(on_sensor), 160) << "no bright wire button";
}

TEST(ShotsArt, TheEntranceArrowIsLitWhileTheRampHasTheLockToLight) {
  Session s(options(kShots));
  Renderer r;
  const SurfacePtr lit = draw(s, r);
  const Layout& l = r.layout();
  const RampSpec& ramp = s.table().ramps[0];
  const Vec2 dir = (ramp.path[1] - ramp.path[0]).normalized();
  const Vec2 arrow = ramp.path[0] - dir * (0.011 * 2.2);
  const int on = brightness(pixel_at(lit, l.to_px(arrow)));
  // The ramp made: the lock is lit, nothing left for the ramp to light; its arrow goes dark.
  Game g(s.table(), 1, 1);
  g.launch();
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 2.5));
  for (int i = 0; i < 600 && !g.lock_lit(); ++i) g.step();
  ASSERT_TRUE(g.lock_lit());
  s.show_game(g);
  const SurfacePtr dark = draw(s, r);
  const int off = brightness(pixel_at(dark, l.to_px(arrow)));
  EXPECT_GT(on, 150);
  EXPECT_LT(off, 100);
}

TEST(ShotsArt, AMadeRampIsCalledOutByNameAndTheHudNamesTheLitRamp) {
  Session s(options(kShots));
  Game g(s.table(), 1, 1);
  g.launch();
  s.show_game(g);
  EXPECT_NE(hud::progress_line(s).find("CENTRE RAMP LIT"), std::string::npos)
      << hud::progress_line(s);
  g.world().place_ball(Vec2(0.08, 0.30), Vec2(0, 2.5));
  std::optional<hud::Callout> said;
  for (int i = 0; i < 600 && !said; ++i) {
    g.clear_events();
    g.step();
    for (const Event& e : g.events()) {
      if (e.kind == EventKind::kRampMade) said = hud::progress_callout(e, g, s.table());
    }
  }
  ASSERT_TRUE(said.has_value());
  EXPECT_EQ(said->text, "CENTRE RAMP +3,000");
  s.show_game(g);
  EXPECT_EQ(hud::progress_line(s).find("CENTRE RAMP LIT"), std::string::npos)
      << hud::progress_line(s);
}

}  // namespace
}  // namespace shots_art_test
}  // namespace pinball::view
