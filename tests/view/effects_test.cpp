// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The nudge's and the tilt's effects as drawn (issue 29): the playfield shakes in the nudge's
// direction and settles, the tilt bob swings with WARNING and DANGER, TILT stays lit while
// the tilted ball rolls and is gone on the GAME OVER screen.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace effects_test {

using testing_support::shipped;
constexpr int kW = 419, kH = 960;  // the screenshot's default size on arcade

// A frame of `s` drawn by a fresh renderer, as 0xRRGGBB pixels row by row.
std::vector<std::uint32_t> frame(const Session& s) {
  const SurfacePtr img = view_testing::rgb_image(kW, kH);
  Renderer r;
  r.draw(img.get(), s, FrameStats{60, 1});
  cairo_surface_flush(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  std::vector<std::uint32_t> out(static_cast<std::size_t>(kW) * kH);
  for (int y = 0; y < kH; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(
        cairo_image_surface_get_data(img.get()) + y * stride);
    for (int x = 0; x < kW; ++x) out[static_cast<std::size_t>(y) * kW + x] = row[x] & 0xffffff;
  }
  return out;
}

// An arcade ball in play, plunged at full strength 1.2 s ago; `balls` per game.
std::unique_ptr<Session> ball_in_play(const std::string& dir, int balls = 3) {
  SessionOptions o = view_testing::idle_options({shipped("arcade")}, dir);
  o.balls = balls;
  auto made = std::make_unique<Session>(o);
  Session& s = *made;
  s.launch_key();
  s.advance(1.05);
  s.launch_release();
  for (int f = 0; f < 72; ++f) s.advance(1.0 / 60);
  return made;
}

struct Patch {
  int x0, y0, x1, y1;
};

// The shift (dx, dy) that makes `moved` equal `still` on the patch exactly, if one within
// 10 px does.
std::optional<std::pair<int, int>> shift_between(const std::vector<std::uint32_t>& moved,
                                                 const std::vector<std::uint32_t>& still,
                                                 const Patch& p) {
  for (int dy = -10; dy <= 10; ++dy) {
    for (int dx = -10; dx <= 10; ++dx) {
      bool same = true;
      for (int y = p.y0; y < p.y1 && same; ++y) {
        for (int x = p.x0; x < p.x1 && same; ++x) {
          same = moved[static_cast<std::size_t>(y + dy) * kW + (x + dx)] ==
                 still[static_cast<std::size_t>(y) * kW + x];
        }
      }
      if (same) return std::make_pair(dx, dy);
    }
  }
  return std::nullopt;
}

// A patch of the static playfield art clear of the ball now and in `later`: the bumpers' area
// or the lower left wall, whichever the ball is not near.
Patch clear_patch(const Session& now, const Layout& l, const Vec2& later) {
  const Patch a{60, 250, 180, 330}, b{20, 600, 90, 700};
  auto near = [&](const Patch& p, const Vec2& m) {
    const Vec2 px = l.to_px(m);
    return px.x() > p.x0 - 40 && px.x() < p.x1 + 40 && px.y() > p.y0 - 40 && px.y() < p.y1 + 40;
  };
  const Vec2 ball = now.game().world().ball_position();
  return near(a, ball) || near(a, later) ? b : a;
}

TEST(Effects, ANudgeShakesThePlayfieldItsWayAndItSettles) {
  const std::string dir = view_testing::fresh_dir("effects", "shake");
  // X pushes right, period left, Up up (Game::nudge): the playfield jolts that way.
  const struct { int direction, sx, sy; } kCases[] = {{0, 1, 0}, {1, -1, 0}, {2, 0, -1}};
  for (const auto& c : kCases) {
    const std::unique_ptr<Session> made = ball_in_play(dir);
    Session& s = *made;
    ASSERT_TRUE(s.game().ball_in_play()) << s.status();
    EXPECT_EQ(s.shake(), Vec2(0, 0));
    s.nudge_key(c.direction);
    const std::vector<std::uint32_t> jolted = frame(s);  // the window draws the key at once
    const Layout l = compute_layout(s.table(), kW, kH);
    std::vector<Vec2> shakes;
    for (int f = 0; f < 30; ++f) {
      s.advance(1.0 / 60);
      shakes.push_back(s.shake());
    }
    const std::vector<std::uint32_t> settled = frame(s);
    const Patch p = clear_patch(s, l, s.game().world().ball_position());
    const auto shift = shift_between(jolted, settled, p);
    ASSERT_TRUE(shift.has_value()) << "the jolted frame is the settled one displaced";
    const int along = c.sx != 0 ? shift->first * c.sx : shift->second * c.sy;
    const int across = c.sx != 0 ? shift->second : shift->first;
    EXPECT_GE(along, 3) << "direction " << c.direction << ": a few pixels the nudge's way";
    EXPECT_LE(along, 8) << "direction " << c.direction;
    EXPECT_EQ(across, 0) << "direction " << c.direction;
    // It rings down within kShakeSeconds and is gone: the settled frame is not displaced.
    EXPECT_EQ(shakes.back(), Vec2(0, 0));
    EXPECT_EQ(shakes[static_cast<std::size_t>(kShakeSeconds * 60) + 1], Vec2(0, 0));
    EXPECT_GT(shakes[0].norm(), 0);
  }
}

TEST(Effects, TheShakeIsTheSameForTheSameEventsAndClock) {
  const std::string dir = view_testing::fresh_dir("effects", "same");
  const std::unique_ptr<Session> pa = ball_in_play(dir), pb = ball_in_play(dir);
  Session &a = *pa, &b = *pb;
  a.nudge_key(0);
  b.nudge_key(0);
  for (int f = 0; f < 8; ++f) {
    a.advance(1.0 / 60);
    b.advance(1.0 / 60);
    EXPECT_EQ(a.shake(), b.shake()) << "frame " << f;
    EXPECT_EQ(frame(a), frame(b)) << "frame " << f;
  }
}

// The differing pixels of two frames inside a box.
int differing(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
              const PixelBox& box) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(box.y));
       y < std::min(kH, static_cast<int>(box.y + box.h)); ++y) {
    for (int x = std::max(0, static_cast<int>(box.x));
         x < std::min(kW, static_cast<int>(box.x + box.w)); ++x) {
      n += a[static_cast<std::size_t>(y) * kW + x] != b[static_cast<std::size_t>(y) * kW + x];
    }
  }
  return n;
}

std::string tilt_text(const Session& s) {
  std::string out;
  for (const DrawnText& t : view_testing::texts_drawn(s, kW, kH)) {
    if (t.where == "tilt") out += t.text;
  }
  return out;
}

TEST(Effects, TheTiltBobSwingsWithWarningThenDangerThenTiltNotOnGameOver) {
  const std::string dir = view_testing::fresh_dir("effects", "bob");
  const std::unique_ptr<Session> made = ball_in_play(dir, 1);
  Session& s = *made;
  const Layout l = compute_layout(s.table(), kW, kH);
  // The panel's box, shrunk by a few pixels: the part the panel covers whole.
  PixelBox box{};
  {
    const std::vector<DrawnText> none = view_testing::texts_drawn(s, kW, kH);
    for (const DrawnText& t : none) EXPECT_NE(t.where, "tilt") << t.text;
  }
  s.nudge_key(0);
  for (int f = 0; f < 12; ++f) s.advance(1.0 / 60);
  const std::vector<std::uint32_t> before = frame(s);
  s.nudge_key(1);  // within the table's 1.5 s window: a warning
  ASSERT_EQ(s.game().tilt_warnings(), 1) << s.status();
  EXPECT_EQ(s.tilt_bob(), Session::TiltBob::Level::kWarning);
  EXPECT_EQ(tilt_text(s), "WARNING");
  for (const DrawnText& t : view_testing::texts_drawn(s, kW, kH)) {
    if (t.where == "tilt") box = t.within;
  }
  ASSERT_GT(box.w, 40);
  // The bob swings: its panel differs from the table under it, and from itself a moment later.
  for (int f = 0; f < 15; ++f) s.advance(1.0 / 60);  // past the shake
  const std::vector<std::uint32_t> swing1 = frame(s);
  for (int f = 0; f < 9; ++f) s.advance(1.0 / 60);
  const std::vector<std::uint32_t> swing2 = frame(s);
  EXPECT_GT(differing(before, swing1, box), static_cast<int>(box.w * box.h / 3))
      << "the panel is drawn over the table";
  EXPECT_GT(differing(swing1, swing2, box), 30) << "the bob has moved";
  EXPECT_NE(s.tilt_bob_angle(), 0.0);
  // About a second, then gone.
  for (int f = 0; f < 60; ++f) s.advance(1.0 / 60);
  EXPECT_EQ(s.tilt_bob(), Session::TiltBob::Level::kNone);
  EXPECT_EQ(tilt_text(s), "");
  // The next nudges: the last warning is DANGER, then the tilt; TILT stays while the ball rolls.
  s.nudge_key(1);  // still within 1.5 s of the last one: the second warning
  ASSERT_EQ(s.game().tilt_warnings(), 2) << s.status();
  EXPECT_EQ(tilt_text(s), "DANGER");
  for (int f = 0; f < 12; ++f) s.advance(1.0 / 60);
  s.nudge_key(0);
  ASSERT_TRUE(s.game().tilted()) << s.status();
  EXPECT_EQ(tilt_text(s), "TILT");
  for (int f = 0; f < 120 && s.game().tilted() && !s.game().game_over(); ++f) {
    s.advance(1.0 / 60);
    if (f % 30 == 29 && s.game().tilted()) {
      EXPECT_EQ(tilt_text(s), "TILT") << "frame " << f;
    }
  }
  for (int f = 0; f < 60 * 120 && !s.game().game_over(); ++f) s.advance(1.0 / 60);
  ASSERT_TRUE(s.game().game_over()) << s.status();
  for (int f = 0; f < 200; ++f) s.advance(1.0 / 60);
  EXPECT_EQ(s.tilt_bob(), Session::TiltBob::Level::kNone) << "issue 29, bug 6";
  EXPECT_EQ(tilt_text(s), "") << "no TILT on the GAME OVER screen";
  (void)l;
}

}  // namespace effects_test
}  // namespace pinball::view
