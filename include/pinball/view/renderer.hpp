#pragma once
// Draws a Session with cairo into an image surface: the cached static table layer (walls,
// arcs, obstacles, lane, drain; rebuilt when the size or the table changes), then the moving
// parts (flippers at their current angle, ball, flashes), the HUD, messages and overlays.
// Knows nothing about X11: the window blits the surface, the screenshot mode saves it.
#include <cairo.h>

#include <cstdint>

#include "pinball/view/layout.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

// The palette, public so tests can look for things by colour.
inline constexpr Rgb kFlipperColour{1.0, 0.54, 0.24};    // solid fill of the flippers
inline constexpr Rgb kFieldTop{0.086, 0.133, 0.239};     // playfield gradient, top ...
inline constexpr Rgb kFieldBottom{0.047, 0.078, 0.149};  // ... and bottom

// Measured by the window loop and shown in the HUD.
struct FrameStats {
  double fps = 0;       // frames drawn per wall second (recent)
  double sim_rate = 0;  // simulated seconds per wall second (recent), 0 if unknown
};

class Renderer {
 public:
  Renderer() = default;
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the whole frame into `target`, an RGB24 or ARGB32 image surface of any size.
  void draw(cairo_surface_t* target, const Session& s, const FrameStats& stats);
  // The layout of the last frame drawn.
  const Layout& layout() const { return layout_; }
  // How many times the static layer was (re)built: once per size and table.
  int static_builds() const { return static_builds_; }

 private:
  void build_static(const Session& s, int w, int h);

  cairo_surface_t* static_ = nullptr;
  int static_w_ = 0, static_h_ = 0, static_gen_ = -1;
  int static_builds_ = 0;
  Layout layout_;
};

}  // namespace pinball::view
