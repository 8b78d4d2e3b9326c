// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// render(): an environment's game drawn by the front end's own renderer (the one --screenshot
// uses), offscreen with cairo, into an RGB array. No X11.
#include <cairo.h>

#include <cstdint>
#include <memory>

#include "pinball/game/game.hpp"
#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"

namespace pinball::python {

class FrameRenderer {
 public:
  // height >= 1; width 0: the table's natural width at that height (of the frame with the
  // HUD, or of the table alone). `hud` false: the table alone, no HUD strip, key footer or
  // texts over the playfield (view::Renderer::set_table_only). Throws UserError.
  FrameRenderer(const TableSpec& table, int width, int height, bool hud = true);

  int width() const { return width_; }
  int height() const { return height_; }
  // Draws `game` (on this renderer's table) into out: height x width x 3 bytes, RGB.
  void draw(const Game& game, std::uint8_t* out);

 private:
  std::unique_ptr<view::Session> session_;
  view::Renderer renderer_;
  view::SurfacePtr surface_;
  int width_ = 0, height_ = 0;
};

}  // namespace pinball::python
