// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The table alone (Renderer::set_table_only, compute_layout's table_only): the frame the Python
// module's render(hud=False) gives. No HUD strip, no key footer, no texts over the playfield;
// the playfield fills the height they took; incremental drawing still matches a full redraw.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "../test_tables.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace table_only_test {
namespace {

using namespace pinball;
using namespace pinball::view;
using testing_support::shipped;

SessionOptions flail_on(const std::string& table) {
  return view_testing::flail_options({shipped(table)}, 7);
}

TEST(TableOnly, TheLayoutHasNoHudNorFooterAndTheFieldFillsTheirHeight) {
  const TableSpec t = load_table(shipped("single"));
  const int h = 600;
  const int w = natural_width(t, h, true);
  EXPECT_GT(w, natural_width(t, h)) << "without the HUD and footer the table is relatively wider";
  const Layout window = compute_layout(t, natural_width(t, h), h);
  const Layout alone = compute_layout(t, w, h, true);
  EXPECT_EQ(alone.hud.h, 0);
  EXPECT_EQ(alone.footer.h, 0);
  EXPECT_GT(window.hud.h, 0);
  EXPECT_GT(window.footer.h, 0);
  // The playfield and its margin fill the frame: the field spans h less two margins.
  EXPECT_NEAR(alone.field.y, kFieldMargin * alone.scale, 1.0);
  EXPECT_NEAR(alone.field.y + alone.field.h, h - kFieldMargin * alone.scale, 1.0);
  EXPECT_GT(alone.field.h, window.field.h + 0.1 * h);
  // The default is the window's layout, unchanged.
  const Layout dflt = compute_layout(t, 400, 800);
  const Layout same = compute_layout(t, 400, 800, false);
  EXPECT_EQ(dflt.scale, same.scale);
  EXPECT_EQ(dflt.hud.h, same.hud.h);
}

TEST(TableOnly, TheRendererDrawsNoTextOfTheHudFooterOrPrompts) {
  for (const char* table : {"single", "arcade"}) {
    Session s(flail_on(table));
    const SurfacePtr img = view_testing::rgb_image(300, 600);
    Renderer window, alone;
    alone.set_table_only(true);
    s.advance(1.0 / 60);
    window.draw(img.get(), s, FrameStats{60, 1});
    bool hud = false, footer = false;
    for (const DrawnText& d : window.texts()) {
      hud = hud || d.where == "hud";
      footer = footer || d.where == "footer";
    }
    EXPECT_TRUE(hud && footer) << table << ": the window's frame has both";
    alone.draw(img.get(), s, FrameStats{60, 1});
    for (const DrawnText& d : alone.texts()) {
      EXPECT_NE(d.where, "hud") << table << ": " << d.text;
      EXPECT_NE(d.where, "footer") << table << ": " << d.text;
      EXPECT_NE(d.where, "prompt") << table << ": " << d.text;
      EXPECT_NE(d.where, "panel") << table << ": " << d.text;
    }
    EXPECT_EQ(alone.layout().hud.h, 0);
    // Switching back gives the window's frame again (the static layer is rebuilt).
    alone.set_table_only(false);
    alone.draw(img.get(), s, FrameStats{60, 1});
    EXPECT_GT(alone.layout().hud.h, 0);
  }
}

TEST(TableOnly, IncrementalDrawingMatchesAFullRedrawPixelForPixel) {
  for (const char* table : {"composite", "arcade"}) {
    Session s(flail_on(table));
    pinball::view::view_testing::TwoWayDrawing two(300, 600, true);
    for (int frame = 0; frame < 900; ++frame) {
      s.advance(1.0 / 60);
      two.draw(s);
      if (frame % 5 == 0) {
        ASSERT_EQ(two.differing_pixels(), 0) << table << ", frame " << frame;
      }
    }
    EXPECT_GT(two.partial_frames(), 600u) << table << ": most frames redraw only part of the frame";
  }
}

}  // namespace
}  // namespace table_only_test
