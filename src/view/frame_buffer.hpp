// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The window's frame buffer (internal to src/view, X11): an XImage and a cairo surface over the
// same pixels, in MIT-SHM shared memory where the server allows it (XShmPutImage), else in our
// memory (XPutImage).
// Our headers (Eigen) first: X.h defines macros such as Success that Eigen uses as names.
#include "pinball/view/draw_types.hpp"
// clang-format off
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
// clang-format on
#include <cairo.h>

#include <vector>

#include "pinball/view/cairo_ptr.hpp"

namespace pinball::view {

class FrameBuffer {
 public:
  // A w x h buffer for `visual`; in shared memory if `try_shm` and the server takes it.
  FrameBuffer(Display* dpy, Visual* visual, int depth, bool try_shm, int w, int h);
  ~FrameBuffer();
  FrameBuffer(const FrameBuffer&) = delete;
  FrameBuffer& operator=(const FrameBuffer&) = delete;

  cairo_surface_t* surface() const { return surface_.get(); }
  int width() const { return w_; }
  int height() const { return h_; }
  bool shm() const { return shm_; }

  // Sends the boxes of the image to the window. With shared memory the server reads our
  // pixels later, so the last request asks for a completion event and wait_idle() must be
  // called before drawing into the image again; XPutImage copies at once.
  void put(::Window win, GC gc, const std::vector<IntBox>& boxes);
  // The server reported that it has read the image (an XShmCompletionEvent).
  void completed() { pending_ = false; }
  // Waits (up to 0.2 s, then a round trip) until the server is done reading our pixels.
  void wait_idle(int completion_type);

 private:
  void create_shm(Visual* visual, int depth);
  void create_plain(Visual* visual, int depth);

  Display* dpy_;
  int w_, h_;
  XImage* image_ = nullptr;
  XShmSegmentInfo info_{};
  bool shm_ = false, pending_ = false;
  SurfacePtr surface_;
};

}  // namespace pinball::view
