// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "window_icon.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <numbers>

#include "pinball/view/cairo_ptr.hpp"

namespace pinball::view {

namespace {

// The icon: a playfield with a bumper, two flippers and a ball, on a 128-unit square.
void draw_icon(cairo_t* cr, int size) {
  const double s = size / 128.0;
  cairo_scale(cr, s, s);
  auto rgb = [cr](unsigned v) {
    cairo_set_source_rgb(cr, ((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0,
                         (v & 0xff) / 255.0);
  };
  auto stop = [](const PatternPtr& p, double at, unsigned v) {
    cairo_pattern_add_color_stop_rgb(p.get(), at, ((v >> 16) & 0xff) / 255.0,
                                     ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0);
  };
  // The playfield: straight sides, a round top (radius 48 about (64, 48)), purple to navy.
  cairo_move_to(cr, 16, 120);
  cairo_line_to(cr, 16, 48);
  cairo_arc(cr, 64, 48, 48, std::numbers::pi, 2 * std::numbers::pi);
  cairo_line_to(cr, 112, 120);
  cairo_close_path(cr);
  const PatternPtr field(cairo_pattern_create_linear(0, 0, 0, 120));
  stop(field, 0, 0x4b2a86);
  stop(field, 1, 0x141a3c);
  cairo_set_source(cr, field.get());
  cairo_fill_preserve(cr);
  rgb(0xd8dce6);
  cairo_set_line_width(cr, 5);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
  // The bumper.
  cairo_arc(cr, 64, 50, 13, 0, 2 * std::numbers::pi);
  rgb(0xe8344a);
  cairo_fill_preserve(cr);
  rgb(0xf5c542);
  cairo_set_line_width(cr, 4);
  cairo_stroke(cr);
  // The flippers.
  rgb(0xff8a2a);
  cairo_set_line_width(cr, 9);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr, 30, 92);
  cairo_line_to(cr, 56, 106);
  cairo_move_to(cr, 98, 92);
  cairo_line_to(cr, 72, 106);
  cairo_stroke(cr);
  // The ball, lit from the upper left.
  const PatternPtr ball(cairo_pattern_create_radial(79.84, 73.12, 0, 79.84, 73.12, 12.6));
  stop(ball, 0, 0xffffff);
  stop(ball, 0.45, 0xc9ced8);
  stop(ball, 1, 0x596070);
  cairo_set_source(cr, ball.get());
  cairo_arc(cr, 82, 76, 9, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
}

}  // namespace

std::vector<long> icon_property(std::initializer_list<int> sizes) {
  std::vector<long> out;
  for (const int size : sizes) {
    const SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size, size));
    draw_icon(CairoPtr(cairo_create(surface.get())).get(), size);
    cairo_surface_flush(surface.get());
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    out.push_back(size);
    out.push_back(size);
    for (int y = 0; y < size; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (int x = 0; x < size; ++x) {
        const std::uint32_t p = row[x];  // cairo: premultiplied ARGB in a native word
        const std::uint32_t a = p >> 24;
        auto un = [a](std::uint32_t c) {
          return a == 0 ? 0u : std::min(255u, (c * 255 + a / 2) / a);
        };
        const std::uint32_t argb =
            (a << 24) | (un((p >> 16) & 0xff) << 16) | (un((p >> 8) & 0xff) << 8) | un(p & 0xff);
        out.push_back(static_cast<long>(argb));
      }
    }
  }
  return out;
}

}  // namespace pinball::view
