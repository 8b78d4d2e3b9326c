// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "frame_buffer.hpp"

#include <poll.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace pinball::view {

namespace {

// XShmAttach fails with BadAccess on a remote server; catch that instead of dying.
bool g_x_error = false;
int trap_errors(Display*, XErrorEvent*) {
  g_x_error = true;
  return 0;
}

}  // namespace

FrameBuffer::FrameBuffer(Display* dpy, Visual* visual, int depth, bool try_shm, int w, int h)
    : dpy_(dpy), w_(w), h_(h) {
  if (try_shm) create_shm(visual, depth);
  if (!image_) create_plain(visual, depth);
  surface_.reset(cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(image_->data),
                                                     CAIRO_FORMAT_RGB24, w_, h_,
                                                     image_->bytes_per_line));
}

FrameBuffer::~FrameBuffer() {
  surface_.reset();
  XSync(dpy_, False);  // the server may still be reading the pixels
  if (shm_) {
    XShmDetach(dpy_, &info_);
    XSync(dpy_, False);
    image_->data = nullptr;
    XDestroyImage(image_);
    shmdt(info_.shmaddr);
  } else {
    std::free(image_->data);
    image_->data = nullptr;
    XDestroyImage(image_);
  }
}

void FrameBuffer::put(::Window win, GC gc, const std::vector<IntBox>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const IntBox& b = boxes[i];
    if (b.w <= 0 || b.h <= 0) continue;
    if (shm_) {
      const bool last = i + 1 == boxes.size();
      XShmPutImage(dpy_, win, gc, image_, b.x, b.y, b.x, b.y, static_cast<unsigned>(b.w),
                   static_cast<unsigned>(b.h), last ? True : False);
      pending_ = pending_ || last;
    } else {
      XPutImage(dpy_, win, gc, image_, b.x, b.y, b.x, b.y, static_cast<unsigned>(b.w),
                static_cast<unsigned>(b.h));
    }
  }
  XFlush(dpy_);
}

void FrameBuffer::wait_idle(int completion_type) {
  if (!pending_) return;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  XEvent ev;
  while (pending_ && std::chrono::duration<double>(Clock::now() - t0).count() < 0.2) {
    if (XCheckTypedEvent(dpy_, completion_type, &ev)) {
      pending_ = false;
      break;
    }
    pollfd p{ConnectionNumber(dpy_), POLLIN, 0};
    ::poll(&p, 1, 2);
    XEventsQueued(dpy_, QueuedAfterReading);
  }
  if (pending_) XSync(dpy_, False);  // lost event: a round trip guarantees it is done
  pending_ = false;
}

void FrameBuffer::create_shm(Visual* visual, int depth) {
  XImage* img = XShmCreateImage(dpy_, visual, static_cast<unsigned>(depth), ZPixmap, nullptr,
                                &info_, static_cast<unsigned>(w_), static_cast<unsigned>(h_));
  if (!img) return;
  if (img->bits_per_pixel != 32 ||
      img->bytes_per_line != cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, w_)) {
    XDestroyImage(img);
    return;
  }
  info_.shmid =
      shmget(IPC_PRIVATE, static_cast<std::size_t>(img->bytes_per_line) * h_, IPC_CREAT | 0600);
  if (info_.shmid < 0) {
    XDestroyImage(img);
    return;
  }
  info_.shmaddr = static_cast<char*>(shmat(info_.shmid, nullptr, 0));
  if (info_.shmaddr == reinterpret_cast<char*>(-1)) {
    shmctl(info_.shmid, IPC_RMID, nullptr);
    XDestroyImage(img);
    return;
  }
  img->data = info_.shmaddr;
  info_.readOnly = False;
  XSync(dpy_, False);
  g_x_error = false;
  auto* old = XSetErrorHandler(trap_errors);
  const Bool ok = XShmAttach(dpy_, &info_);
  XSync(dpy_, False);
  XSetErrorHandler(old);
  // Marked for removal now: it goes away when both sides detach, even if we crash.
  shmctl(info_.shmid, IPC_RMID, nullptr);
  if (!ok || g_x_error) {
    img->data = nullptr;
    XDestroyImage(img);
    shmdt(info_.shmaddr);
    return;
  }
  image_ = img;
  shm_ = true;
}

void FrameBuffer::create_plain(Visual* visual, int depth) {
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, w_);
  char* data = static_cast<char*>(std::calloc(static_cast<std::size_t>(stride) * h_, 1));
  if (!data) throw std::runtime_error("out of memory for the frame buffer");
  image_ = XCreateImage(dpy_, visual, static_cast<unsigned>(depth), ZPixmap, 0, data,
                        static_cast<unsigned>(w_), static_cast<unsigned>(h_), 32, stride);
  if (!image_) {
    std::free(data);
    throw std::runtime_error("XCreateImage failed");
  }
  // cairo's RGB24 is a native-endian 32-bit word; tell Xlib so it converts if needed.
  const std::uint32_t probe = 1;
  image_->byte_order = *reinterpret_cast<const unsigned char*>(&probe) == 1 ? LSBFirst : MSBFirst;
}

}  // namespace pinball::view
