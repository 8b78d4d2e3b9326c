// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Where things go in the window: the HUD strip on top, the playfield, the key footer, all
// scaled together to fit the window with the table's aspect kept (letterboxed; the footer's
// bar alone spans the window's width). Pure arithmetic, shared by the renderer and by tests
// that sample pixels at model positions.
#include "pinball/core/types.hpp"
#include "pinball/physics/table.hpp"

namespace pinball::view {

// An axis-aligned box in pixels (x right, y down).
struct PixelBox {
  double x = 0, y = 0, w = 0, h = 0;
};

struct Layout {
  int width = 0, height = 0;  // the window, pixels
  double scale = 1;           // pixels per metre
  double origin_x = 0;        // pixel x of model x = 0
  double origin_y = 0;        // pixel y of model y = 0 (model y grows upwards)
  PixelBox content;           // HUD + playfield + footer strip; outside it is letterbox
                              // (but for the footer's bar, which runs to the window's edges)
  PixelBox hud;               // score line(s)
  PixelBox field;             // the table's width x height rectangle
  PixelBox footer;            // the key line: the content's bottom strip, the window's width

  // Model point (metres) to pixel centre coordinates.
  Vec2 to_px(const Vec2& m) const {
    return Vec2(origin_x + m.x() * scale, origin_y - m.y() * scale);
  }
  // Pixel coordinates to the model point.
  Vec2 to_model(const Vec2& px) const {
    return Vec2((px.x() - origin_x) / scale, (origin_y - px.y()) / scale);
  }
};

// Margins, in metres of table scale, around the playfield and the heights of the HUD strip
// and footer; fixed so every window size looks the same, only bigger or smaller.
inline constexpr double kFieldMargin = 0.012;
inline constexpr double kHudHeight = 0.092;
inline constexpr double kFooterHeight = 0.05;  // two lines of keys

// The layout of `table` in a width x height pixel window (both >= 1). `table_only`: no HUD
// strip and no footer (their boxes are empty, at the content's top and bottom edges): the
// playfield and its margin fill the window, as the Python module's table-only frames draw it.
Layout compute_layout(const TableSpec& table, int width, int height, bool table_only = false);

// A window size (pixels) of the given height that the layout fills without letterbox.
int natural_width(const TableSpec& table, int height, bool table_only = false);

}  // namespace pinball::view
