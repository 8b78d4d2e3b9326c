// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The window's icon: the real `pinball play` window under a real X server (Xvfb in CI) carries
// _NET_WM_ICON, read back here from the server: the sizes a task bar asks for, each the
// picture of data/pinball.svg (transparent corners, the playfield, the ball). Skipped only
// when there is no DISPLAY at all.
// clang-format off
#include <gtest/gtest.h>
#include "child.hpp"
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include "x11_support.hpp"
// clang-format on
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <thread>
#include <vector>

namespace pinball::view {
namespace {

using testing_support::Child;

// One icon image of the property: its side and its ARGB pixels.
struct IconImage {
  int size = 0;
  std::vector<std::uint32_t> argb;
  std::uint32_t at(int x, int y) const { return argb[static_cast<std::size_t>(y * size + x)]; }
};

class WindowIcon : public x11_testing::X11Test {
 protected:
  void SetUp() override {
    X11Test::SetUp();
    if (!set_up()) return;
    dir_ = ::testing::TempDir() + "/window_icon_" + std::to_string(getpid());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    X11Test::TearDown();
    std::filesystem::remove_all(dir_);
  }

  // The icons of `pinball play`'s window, by size, read from the X server.
  std::map<int, IconImage> window_icons() {
    child_ = std::make_unique<Child>(
        std::vector<std::string>{"play", "--table", "single", "--seed", "1", "--size", "360x720",
                                 "--mute", "--status", "--scores", dir_ + "/scores.csv"});
    const auto l =
        child_->wait_line([](const std::string& s) { return s.rfind("window ", 0) == 0; }, 8);
    EXPECT_TRUE(l.has_value()) << "no window reported; stderr: " << child_->stderr_text();
    if (!l) return {};
    const ::Window win = std::stoul(l->substr(7), nullptr, 16);
    const Atom net_wm_icon = XInternAtom(dpy_, "_NET_WM_ICON", False);
    Atom type = None;
    int format = 0;
    unsigned long n = 0, after = 0;
    unsigned char* data = nullptr;
    const int rc = XGetWindowProperty(dpy_, win, net_wm_icon, 0, 1L << 24, False, XA_CARDINAL,
                                      &type, &format, &n, &after, &data);
    std::map<int, IconImage> icons;
    EXPECT_EQ(rc, Success);
    EXPECT_EQ(type, XA_CARDINAL) << "_NET_WM_ICON is not set, or not CARDINAL";
    EXPECT_EQ(format, 32);
    EXPECT_EQ(after, 0u);
    if (rc == Success && data && format == 32) {
      // Format-32 data comes back as longs: width, height, then width x height pixels, again.
      const auto* v = reinterpret_cast<const long*>(data);
      unsigned long i = 0;
      while (i + 2 <= n) {
        const long w = v[i], h = v[i + 1];
        EXPECT_EQ(w, h) << "icons are square";
        EXPECT_GT(w, 0);
        if (w <= 0 || w != h || i + 2 + static_cast<unsigned long>(w * h) > n) {
          ADD_FAILURE() << "malformed _NET_WM_ICON at item " << i;
          break;
        }
        IconImage img;
        img.size = static_cast<int>(w);
        for (long k = 0; k < w * h; ++k) {
          img.argb.push_back(static_cast<std::uint32_t>(v[i + 2 + static_cast<unsigned long>(k)]));
        }
        icons[img.size] = img;
        i += 2 + static_cast<unsigned long>(w * h);
      }
      EXPECT_EQ(i, n) << "trailing items in _NET_WM_ICON";
    }
    if (data) XFree(data);
    child_->wait_exit(0.1);
    return icons;
  }

  std::string dir_;
};

TEST_F(WindowIcon, TheWindowCarriesTheIconInTheSizesATaskBarAsksFor) {
  const std::map<int, IconImage> icons = window_icons();
  for (const int size : {16, 32, 48, 64, 128}) {
    EXPECT_EQ(icons.count(size), 1u) << "no " << size << "x" << size << " icon";
  }
}

TEST_F(WindowIcon, TheIconIsThePictureOfTheSvgIcon) {
  const std::map<int, IconImage> icons = window_icons();
  ASSERT_EQ(icons.count(128), 1u);
  const IconImage& img = icons.at(128);
  auto alpha = [](std::uint32_t p) { return p >> 24; };
  auto red = [](std::uint32_t p) { return (p >> 16) & 0xff; };
  auto green = [](std::uint32_t p) { return (p >> 8) & 0xff; };
  auto blue = [](std::uint32_t p) { return p & 0xff; };
  // Outside the playfield (the corners above its round top): transparent.
  EXPECT_EQ(alpha(img.at(2, 2)), 0u);
  EXPECT_EQ(alpha(img.at(125, 2)), 0u);
  EXPECT_EQ(alpha(img.at(125, 125)), 0u);
  // Inside, low on the playfield (navy, the gradient's dark end): opaque, blue above red.
  const std::uint32_t field = img.at(64, 116);
  EXPECT_EQ(alpha(field), 255u);
  EXPECT_GT(blue(field), red(field));
  EXPECT_LT(red(field) + green(field) + blue(field), 3 * 100u);
  // The bumper's middle is red; the ball's lit side near white; a flipper orange.
  const std::uint32_t bumper = img.at(64, 50);
  EXPECT_GT(red(bumper), 200u);
  EXPECT_LT(green(bumper), 100u);
  const std::uint32_t ball = img.at(80, 74);
  EXPECT_GT(red(ball), 200u);
  EXPECT_GT(green(ball), 200u);
  EXPECT_GT(blue(ball), 200u);
  const std::uint32_t flipper = img.at(43, 99);
  EXPECT_GT(red(flipper), 220u);
  EXPECT_GT(green(flipper), 100u);
  EXPECT_LT(blue(flipper), 90u);
  // The small icons are the same picture: transparent corner, opaque middle.
  for (const auto& [size, small] : icons) {
    EXPECT_EQ(alpha(small.at(0, 0)), 0u) << size;
    EXPECT_EQ(alpha(small.at(size / 2, size * 7 / 8)), 255u) << size;
  }
}

}  // namespace
}  // namespace pinball::view
