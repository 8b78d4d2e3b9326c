// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Draws a Session with cairo into an image surface: the cached static table layer (walls,
// arcs, obstacles, lane, drain, and on tables with toys the playfield art of table_art.cpp;
// rebuilt when the size or the table changes), then the moving parts (lamps, targets and
// flashes that changed, flippers as they swing, the ball and its trail), the HUD, messages
// and overlays.
// Knows nothing about X11: the window blits the surface, the screenshot mode saves it.
#include <cairo.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/draw_types.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/palette.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

namespace effects {
struct Shift;  // the shake's displacement in pixels (src/view/effects.hpp)
}
class TableArt;  // the playfield art of the tables with toys (src/view/table_art.hpp)

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the frame into `target`, an RGB24 or ARGB32 image surface of any size. Only the
  // parts that can have changed since the previous draw() into the same target are redrawn
  // (the HUD, the flippers' sweep, the ball's old and new places, obstacles, popups, prompts);
  // the result is the same, pixel for pixel, as a full redraw.
  void draw(cairo_surface_t* target, const Session& s, const FrameStats& stats);
  // The boxes the last draw() changed: the window copies only these to the screen. The whole
  // target after a resize, a new table or target, and while an overlay covers the table.
  const std::vector<IntBox>& damage() const { return damage_; }
  // Redraw every frame in full (tests compare the two ways).
  void set_full_redraw(bool on) { full_redraw_ = on; }
  // Draw the table alone: no HUD strip, no key footer, none of the texts over the playfield
  // (messages, prompts, the bonus count, pause, panels, help); the playfield and its margin
  // fill the target (compute_layout's table_only). For the Python module's pixels.
  void set_table_only(bool on) { table_only_ = on; }
  // The layout of the last frame drawn.
  const Layout& layout() const { return layout_; }
  // How many times the static layer was (re)built: once per size, table and footer.
  int static_builds() const { return static_builds_; }
  // The texts of the HUD, footer, prompts, panels and help as last drawn (tests check that
  // none runs out of its box or into another).
  std::vector<DrawnText> texts() const;
  // The session wall time at which the picture next changes by itself (a blinking lamp) even
  // though the session is not animating(); a huge number if never. The window wakes then to
  // draw it, a few frames a second, instead of drawing at the frame rate.
  double next_change(const Session& s) const;

 private:
  void build_static(const Session& s, int w, int h);
  // Adds to the damage the whole box of every art part and flipper it reaches.
  void grow_to_whole_parts(const TableSpec& t);
  // Everything over the restored static layer, clipped to the damage: the moving parts of the
  // table (drawn displaced while it shakes), then the texts over it.
  void paint_over_static(cairo_surface_t* target, const Session& s, const HudText& hud,
                         bool hud_changed, const effects::Shift& shift);
  void draw_table(cairo_t* cr, const Session& s, const OverlayInfo& info);
  void draw_texts(cairo_t* cr, const Session& s, const HudText& hud, bool hud_changed,
                  const OverlayInfo& info);

  std::vector<PixelBox> dynamic_boxes(const Session& s) const;

  SurfacePtr static_;
  const void* last_target_ = nullptr;
  std::vector<PixelBox> prev_boxes_;
  bool prev_full_ = true, full_redraw_ = false;
  bool table_only_ = false, static_table_only_ = false;
  std::vector<IntBox> damage_;
  HudText prev_hud_;
  int static_w_ = 0, static_h_ = 0, static_gen_ = -1, static_footer_ = -1;
  std::vector<DrawnText> footer_texts_, hud_texts_, frame_texts_;
  int static_builds_ = 0;
  Layout layout_;
  std::unique_ptr<TableArt> art_;         // null on the paper's tables
  std::vector<std::uint32_t> art_state_;  // its parts' states in the last frame drawn
  double prev_flipper_[2] = {0, 0};       // the flippers' drawn angles in the last frame
};

}  // namespace pinball::view
