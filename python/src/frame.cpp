// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "frame.hpp"

#include <string>

#include "pinball/core/check.hpp"
#include "pinball/view/layout.hpp"

namespace pinball::python {

namespace {

// Names the player in the HUD ("agent: python"); never asked to act, since the session's
// clock never runs: the environment steps the game.
class PythonPlayer : public Controller {
 public:
  std::string name() const override { return "python"; }
  void before_step(Game&) override {}
};

constexpr int kMaxSide = 8192;

}  // namespace

FrameRenderer::FrameRenderer(const TableSpec& table, int width, int height, bool hud) {
  if (height < 1 || height > kMaxSide || width < 0 || width > kMaxSide) {
    throw UserError("render size must be 1.." + std::to_string(kMaxSide) +
                    " pixels high and 0 (natural) .." + std::to_string(kMaxSide) + " wide, got " +
                    std::to_string(width) + "x" + std::to_string(height));
  }
  view::SessionOptions o;
  o.tables = {table.source_path};
  o.balls = 1;
  o.first_agent = "python";
  o.make_controller = [](const std::string&, const TableSpec&) {
    return std::make_unique<PythonPlayer>();
  };
  session_ = std::make_unique<view::Session>(std::move(o));
  renderer_.set_full_redraw(true);  // the game jumps between frames: no incremental drawing
  renderer_.set_table_only(!hud);
  height_ = height;
  width_ = width > 0 ? width : view::natural_width(table, height, !hud);
  surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_));
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    throw UserError("cannot create a " + std::to_string(width_) + "x" + std::to_string(height_) +
                    " image");
  }
}

void FrameRenderer::draw(const Game& game, std::uint8_t* out) {
  session_->show_game(game);
  renderer_.draw(surface_.get(), *session_, view::FrameStats{});
  const unsigned char* data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  for (int y = 0; y < height_; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    std::uint8_t* o = out + static_cast<std::ptrdiff_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t p = row[x];  // RGB24: 0x00RRGGBB in native byte order
      o[3 * x] = static_cast<std::uint8_t>(p >> 16);
      o[3 * x + 1] = static_cast<std::uint8_t>(p >> 8);
      o[3 * x + 2] = static_cast<std::uint8_t>(p);
    }
  }
}

}  // namespace pinball::python
