// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// --screenshot: the window's loop without the window. A virtual clock advances 1/60 s per
// frame, so the same seed gives the same picture on any machine, with or without X.
#include <cairo.h>

#include <cstdio>
#include <stdexcept>

#include "pinball/core/check.hpp"
#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/chart.hpp"
#include "pinball/view/front_end.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"

namespace pinball::view {

int run_screenshot(Session& session, const FrontEndOptions& o) {
  int h = o.height > 0 ? o.height : kScreenshotHeight;
  int w = o.width > 0 ? o.width : natural_width(session.table(), h);
  if (o.frames < 1) throw UserError("--frames must be at least 1");
  const SurfacePtr owned(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  cairo_surface_t* surface = owned.get();
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot create a " + std::to_string(w) + "x" + std::to_string(h) +
                             " image");
  }
  Renderer renderer;
  const FrameStats stats{kFrameRate, session.speed()};
  for (int f = 1; f <= o.frames; ++f) {
    if (f > 1) session.advance(1.0 / kFrameRate);
    renderer.draw(surface, session, stats);
    if (o.status) std::printf("frame %d %s\n", f, session.status().c_str());
  }
  std::fflush(stdout);
  session.finish();
  write_surface_png(surface, o.screenshot);
  return 0;
}

}  // namespace pinball::view
