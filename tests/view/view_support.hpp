// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Helpers shared by the view tests that drive a Session without a window.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../test_files.hpp"
#include "pinball/game/controller.hpp"
#include "pinball/rl/agent.hpp"
#include "pinball/rl/agent_controller.hpp"
#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view::view_testing {

// Never flips: a person who does nothing plays the same ball.
class Idle : public Controller {
 public:
  std::string name() const override { return "idle"; }
  void before_step(Game&) override {}
};

// An empty directory of its own under the test's temporary folder.
inline std::string fresh_dir(const std::string& prefix, const std::string& name) {
  return pinball_test::fresh_dir(prefix + "_" + name);
}

// A session whose agents ("idle", or any name) never flip, on `tables` (shipped files), seed 18,
// its scores file in `dir`.
inline SessionOptions idle_options(std::vector<std::string> tables, const std::string& dir,
                                   const std::string& player = "tester") {
  SessionOptions o;
  o.tables = std::move(tables);
  o.player = player;
  o.seed = 18;
  o.agents = {"idle"};
  o.make_controller = [](const std::string&, const TableSpec&) -> std::unique_ptr<Controller> {
    return std::make_unique<Idle>();
  };
  o.scores_path = dir + "/scores.csv";
  return o;
}

// A fresh w x h image (RGB24), released when it goes out of scope.
inline SurfacePtr rgb_image(int w, int h) {
  return SurfacePtr(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
}

// The texts a fresh renderer draws of `s` at w x h (Renderer::texts).
inline std::vector<DrawnText> texts_drawn(const Session& s, int w, int h,
                                          const FrameStats& stats = FrameStats{}) {
  const SurfacePtr img = rgb_image(w, h);
  Renderer r;
  r.draw(img.get(), s, stats);
  return r.texts();
}

// Flail (an agent that flips at random) watched on `tables`, with this seed.
inline SessionOptions flail_options(std::vector<std::string> tables, std::uint64_t seed) {
  SessionOptions o;
  o.tables = std::move(tables);
  o.agents = {"flail"};
  o.first_agent = "flail";
  o.seed = seed;
  o.make_controller = [](const std::string& name,
                         const TableSpec& t) -> std::unique_ptr<Controller> {
    return std::make_unique<AgentController>(make_agent(name, t), t);
  };
  return o;
}

// A session drawn two ways each frame into two w x h images: incrementally, as the window
// draws, and in full (the reference). The incremental-drawing tests check that they agree.
class TwoWayDrawing {
 public:
  TwoWayDrawing(int w, int h, bool table_only = false)
      : w_(w), h_(h), inc_(rgb_image(w, h)), ref_(rgb_image(w, h)) {
    incremental_.set_table_only(table_only);
    full_.set_table_only(table_only);
    full_.set_full_redraw(true);
  }

  // Draws the frame both ways; a frame whose incremental drawing redrew less than the whole
  // image counts as partial.
  void draw(const Session& s, const FrameStats& stats = FrameStats{60, 1}) {
    incremental_.draw(inc_.get(), s, stats);
    full_.draw(ref_.get(), s, stats);
    std::size_t area = 0;
    for (const IntBox& b : incremental_.damage()) area += static_cast<std::size_t>(b.w) * b.h;
    if (area < static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_)) ++partial_frames_;
  }
  std::size_t partial_frames() const { return partial_frames_; }

  // How many pixels differ between the two pictures, and where ("x0,y0 .. x1,y1").
  int differing_pixels() const {
    int n = 0;
    each_difference([&](int, int) { ++n; });
    return n;
  }
  std::string where_they_differ() const {
    int x0 = w_, y0 = h_, x1 = -1, y1 = -1;
    each_difference([&](int x, int y) {
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    });
    return std::to_string(x0) + "," + std::to_string(y0) + " .. " + std::to_string(x1) + "," +
           std::to_string(y1);
  }

 private:
  template <typename F>
  void each_difference(F f) const {
    cairo_surface_flush(inc_.get());
    cairo_surface_flush(ref_.get());
    const int stride = cairo_image_surface_get_stride(inc_.get());
    for (int y = 0; y < h_; ++y) {
      const auto* a = reinterpret_cast<const std::uint32_t*>(
          cairo_image_surface_get_data(inc_.get()) + y * stride);
      const auto* b = reinterpret_cast<const std::uint32_t*>(
          cairo_image_surface_get_data(ref_.get()) + y * stride);
      for (int x = 0; x < w_; ++x) {
        if ((a[x] & 0xffffff) != (b[x] & 0xffffff)) f(x, y);
      }
    }
  }

  int w_, h_;
  SurfacePtr inc_, ref_;
  Renderer incremental_, full_;
  std::size_t partial_frames_ = 0;
};

// The colour of an RGB24 image at `p` (pixels), or -1, -1, -1 outside it.
struct Pixel {
  int r = 0, g = 0, b = 0;
};

inline Pixel pixel_at(const SurfacePtr& img, const Vec2& p) {
  cairo_surface_t* s = img.get();
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  if (x < 0 || y < 0 || x >= w || y >= h) return {-1, -1, -1};
  cairo_surface_flush(s);
  const unsigned char* row =
      cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
  const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(row)[x];
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
          static_cast<int>(v & 0xff)};
}

}  // namespace pinball::view::view_testing
