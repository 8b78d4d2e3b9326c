// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/layout.hpp"

#include <algorithm>
#include <cmath>

namespace pinball::view {

namespace {
double total_w(const TableSpec& t) {
  return t.width + 2 * kFieldMargin;
}
double total_h(const TableSpec& t, bool table_only) {
  return t.height + 2 * kFieldMargin + (table_only ? 0.0 : kHudHeight + kFooterHeight);
}
}  // namespace

Layout compute_layout(const TableSpec& table, int width, int height, bool table_only) {
  Layout l;
  l.width = std::max(1, width);
  l.height = std::max(1, height);
  const double hud_h = table_only ? 0.0 : kHudHeight, footer_h = table_only ? 0.0 : kFooterHeight;
  const double tw = total_w(table), th = total_h(table, table_only);
  l.scale = std::min(l.width / tw, l.height / th);
  const double s = l.scale;
  l.content = PixelBox{(l.width - tw * s) / 2, (l.height - th * s) / 2, tw * s, th * s};
  l.hud = PixelBox{l.content.x, l.content.y, l.content.w, hud_h * s};
  l.field = PixelBox{l.content.x + kFieldMargin * s, l.content.y + (hud_h + kFieldMargin) * s,
                     table.width * s, table.height * s};
  // The footer is a status bar the width of the window: in a wide window (a maximised one,
  // 1280x720) the keys' full line fits there in readable type, where the table's width alone
  // would cut it to a few keys.
  l.footer = PixelBox{0, l.content.y + l.content.h - footer_h * s, static_cast<double>(l.width),
                      footer_h * s};
  l.origin_x = l.field.x;
  l.origin_y = l.field.y + l.field.h;
  return l;
}

int natural_width(const TableSpec& table, int height, bool table_only) {
  return std::max(
      1, static_cast<int>(std::lround(height * total_w(table) / total_h(table, table_only))));
}

}  // namespace pinball::view
