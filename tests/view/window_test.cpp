// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The real window under a real X server (Xvfb in CI): it maps, real key events (XTest) move
// the flippers as its real pixels show, the window manager's close and Esc end it with exit 0,
// a finished ball lands in the scores file. Skipped only when there is no DISPLAY at all.
// clang-format off
#include <gtest/gtest.h>
#include "../test_tables.hpp"
#include "child.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/view/cairo_ptr.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "x11_support.hpp"
#include <cairo.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>
// clang-format on
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace pinball::view {
namespace {

using testing_support::Child;
using testing_support::field;
using testing_support::shipped;

double now() {
  return x11_testing::seconds_now();
}

class Window : public x11_testing::X11Test {
 protected:
  void SetUp() override {
    X11Test::SetUp();
    if (!set_up()) return;
    int ev, err, major, minor;
    ASSERT_TRUE(XTestQueryExtension(dpy_, &ev, &err, &major, &minor)) << "no XTest";
    dir_ = ::testing::TempDir() + "/window_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }

  // Starts pinball with `args` (plus --status and a private scores file) and waits for its
  // window to be viewable.
  void start(std::vector<std::string> args, const std::vector<std::string>& env = {}) {
    args.push_back("--status");
    args.push_back("--scores");
    args.push_back(dir_ + "/scores.csv");
    child_ = std::make_unique<Child>(args, env);
    const auto l =
        child_->wait_line([](const std::string& s) { return s.rfind("window ", 0) == 0; }, 8);
    ASSERT_TRUE(l.has_value()) << "no window reported; stderr: " << child_->stderr_text();
    win_ = std::stoul(l->substr(7), nullptr, 16);
    const double deadline = now() + 5;
    XWindowAttributes a{};
    while (now() < deadline) {
      if (XGetWindowAttributes(dpy_, win_, &a) && a.map_state == IsViewable) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(a.map_state, IsViewable);
    width_ = a.width;
    height_ = a.height;
    XSetInputFocus(dpy_, win_, RevertToPointerRoot, CurrentTime);
    XSync(dpy_, False);
  }

  void key(KeySym sym, bool down) {
    XTestFakeKeyEvent(dpy_, XKeysymToKeycode(dpy_, sym), down ? True : False, CurrentTime);
    XFlush(dpy_);
  }

  // The window's pixel at model point m, through the layout the window uses.
  unsigned long window_pixel(const Vec2& m) {
    const Layout l = compute_layout(table_, width_, height_);
    const Vec2 p = l.to_px(m);
    XImage* img = XGetImage(dpy_, win_, static_cast<int>(p.x()), static_cast<int>(p.y()), 1, 1,
                            AllPlanes, ZPixmap);
    if (!img) return ~0ul;
    const unsigned long v = XGetPixel(img, 0, 0);
    XDestroyImage(img);
    return v;
  }
  static bool flipper_colour(unsigned long v) {
    const int r = (v >> 16) & 0xff, g = (v >> 8) & 0xff, b = v & 0xff;
    return std::abs(r - kFlipperColour.r * 255) < 24 && std::abs(g - kFlipperColour.g * 255) < 24 &&
           std::abs(b - kFlipperColour.b * 255) < 24;
  }
  // Polls the window until `pred` holds for the pixel at m, draining the child's status.
  bool wait_pixel(const Vec2& m, bool (*pred)(unsigned long), double timeout) {
    const double deadline = now() + timeout;
    while (now() < deadline) {
      child_->drain();
      if (pred(window_pixel(m))) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  void close_via_wm() {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.window = win_;
    e.xclient.message_type = XInternAtom(dpy_, "WM_PROTOCOLS", False);
    e.xclient.format = 32;
    e.xclient.data.l[0] = static_cast<long>(XInternAtom(dpy_, "WM_DELETE_WINDOW", False));
    e.xclient.data.l[1] = CurrentTime;
    XSendEvent(dpy_, win_, False, NoEventMask, &e);
    XFlush(dpy_);
  }
  // Closes the window so (close_via_wm): whether the game then exited 0 within 5 s.
  testing::AssertionResult closed() {
    close_via_wm();
    const int code = child_->wait_exit(5);
    if (code == 0) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "exit " << code << ": " << child_->stderr_text();
  }
  // The status line that says a ball was recorded, waited for up to `seconds`.
  std::optional<std::string> wait_recorded(double seconds) {
    return child_->wait_line([](const std::string& s) { return field(s, "recorded") == "1"; },
                             seconds);
  }

  // Holds Space past the plunger's full pull (1 s of wall time): strength 1, as agents launch.
  void full_plunge() {
    key(XK_space, true);
    const double until = now() + 1.15;
    while (now() < until) {
      child_->drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    key(XK_space, false);
  }
  void tap(KeySym sym) {
    key(sym, true);
    key(sym, false);
  }
  // The window's pixels as a PNG (the docs' versus figure is made this way).
  void save_png(const std::string& path) {
    XImage* img = XGetImage(dpy_, win_, 0, 0, static_cast<unsigned>(width_),
                            static_cast<unsigned>(height_), AllPlanes, ZPixmap);
    ASSERT_NE(img, nullptr);
    const SurfacePtr out(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_));
    auto* data = cairo_image_surface_get_data(out.get());
    const int stride = cairo_image_surface_get_stride(out.get());
    for (int y = 0; y < height_; ++y) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + y * stride);
      for (int x = 0; x < width_; ++x) row[x] = static_cast<std::uint32_t>(XGetPixel(img, x, y));
    }
    cairo_surface_mark_dirty(out.get());
    EXPECT_EQ(cairo_surface_write_to_png(out.get(), path.c_str()), CAIRO_STATUS_SUCCESS) << path;
    XDestroyImage(img);
  }

  ::Window win_ = 0;
  int width_ = 0, height_ = 0;
  std::string dir_;
  TableSpec table_ = load_table(shipped("single"));
};

TEST_F(Window, MapsAndTheWindowManagersCloseEndsItWithExitZero) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  EXPECT_EQ(width_, 360);
  EXPECT_EQ(height_, 720);
  XTextProperty name;
  ASSERT_TRUE(XGetWMName(dpy_, win_, &name));
  EXPECT_NE(std::string(reinterpret_cast<char*>(name.value)).find("pinball"), std::string::npos);
  XFree(name.value);
  EXPECT_TRUE(closed());
}

TEST_F(Window, EscapeQuitsWithExitZero) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  key(XK_Escape, true);
  key(XK_Escape, false);
  EXPECT_EQ(child_->wait_exit(5), 0) << child_->stderr_text();
}

TEST_F(Window, AHeldKeyRaisesTheFlipperAndItsReleaseLowersIt) {
  start({"play", "--table", "single", "--seed", "1", "--size", "400x800"});
  const FlipperSpec& left = table_.flippers[0];
  const FlipperSpec& right = table_.flippers[1];
  auto at = [](const FlipperSpec& f, double a, double u) -> Vec2 {
    return f.pivot + u * f.length * Vec2(std::cos(a), std::sin(a));
  };
  const auto not_flipper = [](unsigned long v) { return !flipper_colour(v); };
  ASSERT_TRUE(wait_pixel(at(left, left.rest_angle, 0.7), flipper_colour, 3)) << "rest pose";
  ASSERT_TRUE(wait_pixel(at(left, left.up_angle, 0.7), not_flipper, 1));

  key(XK_Shift_L, true);
  EXPECT_TRUE(wait_pixel(at(left, left.up_angle, 0.7), flipper_colour, 2)) << "raised";
  EXPECT_TRUE(wait_pixel(at(left, left.rest_angle, 0.8), not_flipper, 1));
  EXPECT_TRUE(flipper_colour(window_pixel(at(right, right.rest_angle, 0.7))))
      << "the other flipper stays down";
  // Held past the usual autorepeat delay: still up, and still one press. (Xvfb does not
  // autorepeat XTest keys, so the repeats a server sends with detectable autorepeat, more
  // presses without releases, are sent here as synthetic events.)
  for (int i = 0; i < 5; ++i) {
    XEvent e{};
    e.xkey.type = KeyPress;
    e.xkey.display = dpy_;
    e.xkey.window = win_;
    e.xkey.root = DefaultRootWindow(dpy_);
    e.xkey.keycode = XKeysymToKeycode(dpy_, XK_Shift_L);
    e.xkey.same_screen = True;
    XSendEvent(dpy_, win_, False, KeyPressMask, &e);
  }
  XFlush(dpy_);
  const double held_until = now() + 1.2;
  while (now() < held_until) {
    child_->drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(flipper_colour(window_pixel(at(left, left.up_angle, 0.7))));
  const auto held = child_->newest_line(1);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(field(*held, "presses"), "1,0") << *held;
  key(XK_Shift_L, false);
  EXPECT_TRUE(wait_pixel(at(left, left.rest_angle, 0.7), flipper_colour, 2)) << "lowered";
  EXPECT_TRUE(wait_pixel(at(left, left.up_angle, 0.7), not_flipper, 1));

  // The status line agrees: slash holds the right flipper.
  key(XK_slash, true);
  EXPECT_TRUE(
      child_->wait_line([](const std::string& l) { return field(l, "flippers") == "0,1"; }, 2));
  key(XK_slash, false);
  EXPECT_TRUE(
      child_->wait_line([](const std::string& l) { return field(l, "flippers") == "0,0"; }, 2));
  EXPECT_TRUE(closed());
}

TEST_F(Window, AFinishedBallAddsOneLineToTheScoresFile) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720", "--balls", "3",
         "--player", "xtest", "--speed", "4"});
  const std::string path = dir_ + "/scores.csv";
  key(XK_space, true);
  key(XK_space, false);
  // Nobody flips: the ball drains after about 1.4 s of game time.
  const auto l = wait_recorded(8);
  ASSERT_TRUE(l.has_value()) << child_->stderr_text();
  EXPECT_TRUE(closed());
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string s; std::getline(in, s);) lines.push_back(s);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], kScoresHeader);
  EXPECT_NE(lines[1].find(",xtest,person,single,"), std::string::npos) << lines[1];
  // Ball 1 of a 3-ball game at 4x, 0 points, the game 0 so far: recorded as played at 4x.
  EXPECT_NE(lines[1].find(",1,3,4,0,0,"), std::string::npos) << lines[1];
}

TEST_F(Window, FocusLossPausesAndReleasesTheFlippers) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  key(XK_z, true);
  ASSERT_TRUE(
      child_->wait_line([](const std::string& l) { return field(l, "flippers") == "1,0"; }, 2));
  XSetInputFocus(dpy_, PointerRoot, RevertToPointerRoot, CurrentTime);
  XSync(dpy_, False);
  EXPECT_TRUE(child_->wait_line(
      [](const std::string& l) {
        return field(l, "paused") == "1" && field(l, "flippers") == "0,0";
      },
      2));
  key(XK_z, false);
  EXPECT_TRUE(closed());
}

TEST_F(Window, AResizedWindowKeepsTheTablesAspect) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  XResizeWindow(dpy_, win_, 900, 600);
  XSync(dpy_, False);
  const double deadline = now() + 3;
  XWindowAttributes a{};
  while (now() < deadline) {
    XGetWindowAttributes(dpy_, win_, &a);
    if (a.width == 900) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  width_ = a.width;
  height_ = a.height;
  ASSERT_EQ(width_, 900);
  // The waiting ball at the launcher and a flipper, where the letterboxed layout puts them.
  const auto bright = [](unsigned long v) {
    return ((v >> 16) & 0xff) > 150 && ((v >> 8) & 0xff) > 150 && (v & 0xff) > 150;
  };
  EXPECT_TRUE(wait_pixel(table_.launcher.position, bright, 2));
  const FlipperSpec& f = table_.flippers[1];
  EXPECT_TRUE(
      wait_pixel(f.pivot + 0.7 * f.length * Vec2(std::cos(f.rest_angle), std::sin(f.rest_angle)),
                 flipper_colour, 2));
  const Layout l = compute_layout(table_, 900, 600);
  EXPECT_GT(l.content.x, 100) << "letterboxed left and right";
  EXPECT_TRUE(closed());
}

// Without MIT-SHM (a remote display) the frames go by XPutImage and look the same.
TEST_F(Window, WithoutSharedMemoryPlainXPutImageDrawsTheSameTable) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720", "--stats"},
        {"PINBALL_NO_SHM=1"});
  const FlipperSpec& f = table_.flippers[0];
  EXPECT_TRUE(
      wait_pixel(f.pivot + 0.7 * f.length * Vec2(std::cos(f.rest_angle), std::sin(f.rest_angle)),
                 flipper_colour, 2));
  key(XK_z, true);
  EXPECT_TRUE(
      wait_pixel(f.pivot + 0.7 * f.length * Vec2(std::cos(f.up_angle), std::sin(f.up_angle)),
                 flipper_colour, 2));
  key(XK_z, false);
  EXPECT_TRUE(closed());
  EXPECT_NE(child_->stderr_text().find("(XPutImage)"), std::string::npos) << child_->stderr_text();
}

// Frames drawn (status lines) in the next `seconds`.
int frames_within(Child& c, double seconds) {
  const double deadline = now() + seconds;
  int n = 0;
  for (;;) {
    const double left = deadline - now();
    if (left <= 0) break;
    const auto l = c.line(left);
    if (!l) break;
    if (l->rfind("frame ", 0) == 0) ++n;
  }
  return n;
}

// On the arcade table a ball waiting for Space has its skill lamps chasing: the window draws
// a few frames a second for them, not 60; paused, it draws nothing.
TEST_F(Window, AWaitingBallsBlinkingLampsDrawAFewFramesASecondAndPausedNone) {
  start({"play", "--table", "arcade", "--seed", "1", "--size", "360x720"});
  frames_within(*child_, 0.5);
  const int waiting = frames_within(*child_, 2.0);
  EXPECT_GE(waiting, 4) << "the chase is drawn";
  EXPECT_LE(waiting, 24) << "but not at the frame rate";
  key(XK_p, true);
  key(XK_p, false);
  frames_within(*child_, 0.5);
  EXPECT_LE(frames_within(*child_, 1.5), 1) << "paused: nothing drawn";
  EXPECT_TRUE(closed());
}

TEST_F(Window, WatchingAnAgentPlaysOnItsOwn) {
  start({"watch", "--table", "single", "--agent", "flail", "--seed", "2", "--size", "360x720",
         "--speed", "8"});
  const auto l =
      child_->wait_line([](const std::string& s) { return field(s, "ball_n") == "2/3"; }, 8);
  ASSERT_TRUE(l.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*l, "player"), "flail");
  key(XK_a, true);  // A: the next agent / player
  key(XK_a, false);
  EXPECT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "player") != "flail"; }, 2));
  EXPECT_TRUE(closed());
}

// Sound. With no audio device (none here in CI; forced by a device name that does not exist,
// or by PINBALL_AUDIO=none) the game plays on, silent, says so in one line and exits 0.
TEST_F(Window, WithoutAnAudioDeviceTheGamePlaysSilentAndSaysSoOnce) {
  for (const std::string env : {"PINBALL_AUDIO=pinball_no_such_device", "PINBALL_AUDIO=none"}) {
    start({"watch", "--table", "single", "--agent", "flail", "--seed", "2", "--size", "360x720",
           "--speed", "4"},
          {env});
    const auto l = child_->wait_line(
        [](const std::string& s) {
          const std::string v = field(s, "steps");
          return !v.empty() && std::stoull(v) > 4000;
        },
        8);
    ASSERT_TRUE(l.has_value()) << env << ": the game runs; " << child_->stderr_text();
    key(XK_Escape, true);
    key(XK_Escape, false);
    EXPECT_EQ(child_->wait_exit(5), 0) << env;
    const std::string err = child_->stderr_text();
    std::vector<std::string> sound;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("sound") != std::string::npos) sound.push_back(line);
    }
    ASSERT_EQ(sound.size(), 1u) << env << ": " << err;
    EXPECT_EQ(sound[0].rfind("pinball: sound: no audio device (", 0), 0u) << sound[0];
    EXPECT_NE(sound[0].find(env == "PINBALL_AUDIO=none" ? "PINBALL_AUDIO=none"
                                                        : "'pinball_no_such_device'"),
              std::string::npos)
        << sound[0];
    EXPECT_NE(sound[0].find("); playing silent"), std::string::npos) << sound[0];
  }
}

TEST_F(Window, MTogglesTheSoundAndMuteStartsWithItOff) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720", "--mute"},
        {"PINBALL_AUDIO=null"});
  EXPECT_TRUE(child_->wait_line([](const std::string& l) { return field(l, "muted") == "1"; }, 2));
  key(XK_m, true);
  key(XK_m, false);
  EXPECT_TRUE(child_->wait_line([](const std::string& l) { return field(l, "muted") == "0"; }, 2));
  key(XK_m, true);
  key(XK_m, false);
  EXPECT_TRUE(child_->wait_line([](const std::string& l) { return field(l, "muted") == "1"; }, 2));
  EXPECT_TRUE(closed());
}

// The live path through the real binary, on ALSA's null device (no sound card needed; its
// DAC clock is emulated): an agent's game is mixed and each cue reaches the (emulated) DAC
// well under 30 ms after the event, as --stats reports.
TEST_F(Window, AnAgentsGameIsMixedLiveWithinThirtyMilliseconds) {
  start({"watch", "--table", "single", "--agent", "flail", "--seed", "2", "--size", "360x720",
         "--stats"},
        {"PINBALL_AUDIO=null"});
  const auto l = child_->wait_line(
      [](const std::string& s) {
        const std::string v = field(s, "t");
        return !v.empty() && std::stod(v) > 3.0;
      },
      8);
  ASSERT_TRUE(l.has_value()) << child_->stderr_text();
  key(XK_Escape, true);
  key(XK_Escape, false);
  ASSERT_EQ(child_->wait_exit(5), 0);
  const std::string err = child_->stderr_text();
  const auto at = err.find("pinball: sound: ");
  ASSERT_NE(at, std::string::npos) << err;
  const std::string line = err.substr(at, err.find('\n', at) - at);
  EXPECT_EQ(err.find("no audio device"), std::string::npos) << err;
  const auto m = line.find(" median ");
  ASSERT_NE(m, std::string::npos) << line;
  const double median = std::stod(line.substr(m + 8));
  const auto n = line.find(" measured");
  ASSERT_NE(n, std::string::npos) << line;
  const auto open = line.rfind('(', n);
  EXPECT_GT(std::stoi(line.substr(open + 1)), 5) << "flipper cues were played: " << line;
  EXPECT_GT(median, 0) << line;
  EXPECT_LT(median, 30) << line;
}

// --- the window's rough edges -------------------------------------------------------------------

// `xdotool windowclose` (XDestroyWindow from another client), which a window manager or a
// session ending can do: the process must not hang in its poll loop, and the finished balls
// must be in the scores file.
TEST_F(Window, AWindowDestroyedByAnotherClientEndsCleanlyWithTheBallsSaved) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720", "--speed", "4",
         "--player", "xtest"});
  tap(XK_space);
  ASSERT_TRUE(wait_recorded(8)) << child_->stderr_text();
  XDestroyWindow(dpy_, win_);
  XSync(dpy_, False);
  EXPECT_EQ(child_->wait_exit(5), 0) << "it hung, or failed: " << child_->stderr_text();
  EXPECT_NE(child_->stderr_text().find("the window was destroyed"), std::string::npos)
      << child_->stderr_text();
  const auto recs = read_scores(dir_ + "/scores.csv");
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].player, "xtest");
}

// The X connection itself lost (XKillClient, what xkill does; or the server going away):
// Xlib would exit(1) from inside a call; the game ends as on a close instead.
TEST_F(Window, ALostXConnectionEndsCleanlyWithTheBallsSaved) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720", "--speed", "4",
         "--player", "xtest"});
  tap(XK_space);
  ASSERT_TRUE(wait_recorded(8));
  XKillClient(dpy_, win_);
  XSync(dpy_, False);
  EXPECT_EQ(child_->wait_exit(5), 0) << child_->stderr_text();
  EXPECT_NE(child_->stderr_text().find("connection to the X display was lost"), std::string::npos)
      << child_->stderr_text();
  EXPECT_EQ(read_scores(dir_ + "/scores.csv").size(), 1u);
}

// Real key events: Esc with the help up closes it (the game goes on, the ball moving again);
// Esc again quits; P with the help up resumes and closes it.
TEST_F(Window, EscClosesTheHelpBeforeItQuitsAndPClosesItToo) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  tap(XK_space);
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "ball") == "1"; }, 3));
  tap(XK_F1);
  ASSERT_TRUE(child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "1" && field(s, "paused") == "1"; },
      2));
  tap(XK_p);
  ASSERT_TRUE(child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "0" && field(s, "paused") == "0"; }, 2))
      << "P resumes and closes the help";
  tap(XK_F1);
  ASSERT_TRUE(child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "1" && field(s, "paused") == "1"; },
      2));
  tap(XK_Escape);
  const auto closed = child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "0" && field(s, "paused") == "0"; }, 2);
  ASSERT_TRUE(closed.has_value()) << "Esc closes the help";
  // Still running: the ball moves on.
  ASSERT_TRUE(child_->wait_line(
      [&](const std::string& s) {
        return field(s, "help") == "0" &&
               (field(s, "y") != field(*closed, "y") || field(s, "ball") != field(*closed, "ball"));
      },
      3));
  tap(XK_Escape);
  EXPECT_EQ(child_->wait_exit(5), 0) << child_->stderr_text();
}

TEST_F(Window, F1PausesAPersonsBallAndF1AgainResumesIt) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  tap(XK_space);
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "ball") == "1"; }, 3));
  tap(XK_F1);
  const auto paused = child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "1" && field(s, "paused") == "1"; }, 2);
  ASSERT_TRUE(paused.has_value());
  // Two seconds behind the panel: the ball does not move (a drain takes about 1.4 s).
  const double until = now() + 2;
  while (now() < until) {
    child_->drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  tap(XK_F1);
  const auto resumed = child_->wait_line(
      [](const std::string& s) { return field(s, "help") == "0" && field(s, "paused") == "0"; }, 2);
  ASSERT_TRUE(resumed.has_value());
  EXPECT_EQ(field(*resumed, "x"), field(*paused, "x"));
  EXPECT_EQ(field(*resumed, "y"), field(*paused, "y")) << "the ball waited behind the panel";
  EXPECT_EQ(field(*resumed, "recorded"), "0");
  EXPECT_TRUE(closed());
}

// --- versus and replays, with real keys ------------------------------------------------------

// A whole match through the window: Space launches the person's ball (held: the plunger),
// Space skips the agent's ball, Space goes on; at the end the initials of the new high game
// are typed with letter keys and Enter, and the final panel covers the table.
TEST_F(Window, AVersusMatchIsPlayedWithRealKeysToItsResult) {
  table_ = load_table(shipped("arcade"));
  start({"versus", "--agent", "cheat", "--table", "arcade", "--balls", "2", "--seed", "1", "--size",
         "480x960", "--player", "xtest"});  // 1x: a high game counts
  const auto first =
      child_->wait_line([](const std::string& s) { return field(s, "vs_phase") == "person"; }, 3);
  ASSERT_TRUE(first.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*first, "versus"), "cheat");
  const Layout l = compute_layout(table_, width_, height_);
  const double panel_x = l.field.x + (l.field.w - std::min(l.field.w * 0.94, l.content.w - 4)) / 2;
  const Vec2 probe = l.to_model(Vec2(panel_x + 3, l.field.y + l.field.h * 0.5));
  const unsigned long before = window_pixel(probe);
  // Space skips only once the agent's ball (or the result) has been up a second: a hurried
  // Space as the person's ball drains is not a skip.
  const auto settle = [&] {
    const double until = now() + kVersusHurrySeconds + 0.1;
    while (now() < until) {
      child_->drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  for (int ball = 1; ball <= 2; ++ball) {
    const std::string n = std::to_string(ball) + "/2";
    ASSERT_TRUE(child_->wait_line(
        [&](const std::string& s) {
          return field(s, "vs_phase") == "person" && field(s, "vs_ball") == n;
        },
        5));
    full_plunge();
    ASSERT_TRUE(
        child_->wait_line([](const std::string& s) { return field(s, "vs_phase") == "agent"; }, 60))
        << child_->stderr_text();
    settle();
    tap(XK_space);  // skip the agent's ball
    ASSERT_TRUE(child_->wait_line(
        [](const std::string& s) { return field(s, "vs_phase") == "result"; }, 10));
    if (ball == 2) break;
    settle();
    tap(XK_space);  // on to the next ball
  }
  settle();
  tap(XK_space);
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "vs_phase") == "final"; }, 5));
  // The person's 1730 (this seed, a full plunge, no flips, at 1x) is the file's first game: a
  // new high game.
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "1:-"; }, 3));
  tap(XK_x);
  tap(XK_t);
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "1:XT"; }, 3));
  tap(XK_Return);
  const auto done =
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "0:-"; }, 3);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(field(*done, "vs_you"), "1730");
  // The final panel covers the middle of the table: its pixels are not the playfield's.
  const auto panel = [before](unsigned long v) { return v != before; };
  EXPECT_TRUE(wait_pixel(
      probe,
      +[](unsigned long v) {
        return ((v >> 16) & 0xff) < 14 && ((v >> 8) & 0xff) < 20 && (v & 0xff) < 34;
      },
      2))
      << "the panel's dark fill";
  EXPECT_TRUE(panel(window_pixel(probe)));
  if (const char* shots = std::getenv("PINBALL_SHOT_DIR"))
    save_png(std::string(shots) + "/versus.png");
  EXPECT_TRUE(closed());
  // Both sides in the scores file, the agent's lines marked; the initials on the last line.
  const auto recs =
      read_scores(dir_ + "/scores.csv", [](const std::string& w) { ADD_FAILURE() << w; });
  ASSERT_EQ(recs.size(), 4u);
  int agents = 0;
  for (const ScoreRecord& r : recs) agents += r.kind == PlayerKind::kAgent;
  EXPECT_EQ(agents, 2);
  const ScoreRecord* last_person = nullptr;
  for (const ScoreRecord& r : recs) {
    if (r.kind == PlayerKind::kPerson) last_person = &r;
  }
  ASSERT_NE(last_person, nullptr);
  EXPECT_EQ(last_person->initials, "XT");
  EXPECT_EQ(last_person->game_score, 1730);
}

// Issue 29: a game among the table's top ten asks for initials, entered as on a real machine
// with the flipper keys (they step the letter) and Space (it takes one; the third enters
// them), and the GAME OVER screen's top ten shows them.
TEST_F(Window, InitialsAreEnteredWithTheFlippersAndTheTopTenShowsThem) {
  table_ = load_table(shipped("arcade"));
  start({"play", "--table", "arcade", "--balls", "1", "--seed", "18", "--size", "480x960",
         "--player", "xtest"});
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "ball_n") == "1/1"; }, 3));
  full_plunge();  // this seed's ball scores without a flip
  const auto asked =
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "1:-"; }, 90);
  ASSERT_TRUE(asked.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*asked, "over"), "1");
  EXPECT_EQ(field(*asked, "top"), "-") << "the first game of the file";
  const std::string score = field(*asked, "score");
  // The flipper keys still being hit as the ball drained take nothing (the grace), then:
  // right flipper B, Space; left flipper twice back to Z, Space; right Shift on to A, Space.
  const double until = now() + kInitialsGraceSeconds + 0.2;
  while (now() < until) {
    child_->drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  tap(XK_slash);
  tap(XK_space);
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "1:B"; }, 3));
  tap(XK_z);
  tap(XK_Shift_L);
  tap(XK_space);
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "1:BZ"; }, 3));
  tap(XK_Shift_R);
  tap(XK_space);  // the third letter enters them
  const auto done =
      child_->wait_line([](const std::string& s) { return field(s, "initials") == "0:-"; }, 3);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(field(*done, "top"), "BZA:" + score) << "the top ten shows them";
  EXPECT_EQ(field(*done, "over"), "1") << "Space taking a letter starts no game";
  // The top ten's panel covers the middle of the table.
  const Layout l = compute_layout(table_, width_, height_);
  const double panel_x = l.field.x + (l.field.w - std::min(l.field.w * 0.94, l.content.w - 4)) / 2;
  EXPECT_TRUE(wait_pixel(
      l.to_model(Vec2(panel_x + 3, l.field.y + l.field.h * 0.5)),
      +[](unsigned long v) {
        return ((v >> 16) & 0xff) < 14 && ((v >> 8) & 0xff) < 20 && (v & 0xff) < 34;
      },
      2))
      << "the panel's dark fill";
  if (const char* shots = std::getenv("PINBALL_SHOT_DIR"))
    save_png(std::string(shots) + "/top-ten.png");
  EXPECT_TRUE(closed());
  const auto recs =
      read_scores(dir_ + "/scores.csv", [](const std::string& w) { ADD_FAILURE() << w; });
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].initials, "BZA");
}

// Issue 29: the attract mode in the window. Idle at the start, the demo plays (its ball
// moves) and the high scores show in turn; a real key leaves it for a fresh game of the
// person's and does nothing more; the demo recorded nothing.
TEST_F(Window, IdleTheAttractModeDemoPlaysAndAKeyStartsTheGame) {
  start({"play", "--table", "arcade", "--seed", "5", "--attract-after", "1", "--size", "480x960"});
  const auto demo =
      child_->wait_line([](const std::string& s) { return field(s, "attract") == "1"; }, 5);
  ASSERT_TRUE(demo.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*demo, "person"), "0");
  // The demo's ball moves.
  const auto in_play = child_->wait_line(
      [](const std::string& s) { return field(s, "ball") == "1" && field(s, "launch") != ""; }, 5);
  ASSERT_TRUE(in_play.has_value());
  std::string x0;
  const auto moved = child_->wait_line(
      [&](const std::string& s) {
        if (field(s, "attract") != "1") return false;
        if (x0.empty()) x0 = field(s, "x");
        return field(s, "x") != x0;
      },
      5);
  EXPECT_TRUE(moved.has_value()) << "the demo ball moves";
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "attract") == "2"; },
                                kAttractDemoSeconds + 3))
      << "the high scores in turn";
  tap(XK_space);  // any key: a new game of the person's, the key does nothing more
  const auto fresh =
      child_->wait_line([](const std::string& s) { return field(s, "attract") == "0"; }, 3);
  ASSERT_TRUE(fresh.has_value());
  EXPECT_EQ(field(*fresh, "person"), "1");
  EXPECT_EQ(field(*fresh, "score"), "0");
  EXPECT_EQ(field(*fresh, "ball_n"), "1/3");
  EXPECT_EQ(field(*fresh, "over"), "0");
  EXPECT_EQ(field(*fresh, "pull"), "0.000") << "the key did not pull the plunger";
  const auto later = child_->wait_line([](const std::string&) { return true; }, 1);
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(field(*later, "steps"), field(*fresh, "steps")) << "no ball was launched";
  EXPECT_TRUE(closed());
  EXPECT_TRUE(read_scores(dir_ + "/scores.csv").empty()) << "the demo records nothing";
}

// The way into versus from the play window: V plays the default opponent, V again leaves.
TEST_F(Window, VInThePlayWindowStartsAVersusMatchAndVLeavesIt) {
  start({"play", "--table", "single", "--seed", "1", "--size", "360x720"});
  tap(XK_v);
  const auto in =
      child_->wait_line([](const std::string& s) { return field(s, "versus") == "cheat"; }, 3);
  ASSERT_TRUE(in.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*in, "vs_phase"), "person");
  EXPECT_EQ(field(*in, "vs_ball"), "1/3") << "play's --balls: 3";
  tap(XK_v);
  EXPECT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "versus").empty(); }, 3));
  EXPECT_TRUE(closed());
}

// A ball played in the window is watched again with `pinball replay`: the same score; Space
// starts it over; Esc quits.
TEST_F(Window, AReplayOfABallPlayedInTheWindowShowsTheSameBall) {
  table_ = load_table(shipped("arcade"));
  start({"play", "--table", "arcade", "--seed", "18", "--size", "400x800", "--player", "xtest",
         "--speed", "2"});
  full_plunge();
  key(XK_z, true);  // a flip on the way: an input the replay must repeat
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  key(XK_z, false);
  const auto ended = wait_recorded(60);
  ASSERT_TRUE(ended.has_value()) << child_->stderr_text();
  ASSERT_TRUE(closed());
  const auto recs = read_scores(dir_ + "/scores.csv");
  ASSERT_EQ(recs.size(), 1u);
  const std::int64_t score = recs[0].ball_score;
  const auto replays = list_replays(dir_ + "/replays");
  ASSERT_EQ(replays.size(), 1u);
  EXPECT_EQ(replays[0].header.score, score);
  EXPECT_EQ(replays[0].header.speed, 2) << "played at 2x, and the replay says so";

  // `start` adds --scores DIR/scores.csv: replay finds the player's best ball beside it.
  start({"replay", "--player", "xtest", "--size", "400x800", "--speed", "8"});
  const std::string want = std::to_string(score);
  const auto over =
      child_->wait_line([](const std::string& s) { return field(s, "replay_done") == "1"; }, 60);
  ASSERT_TRUE(over.has_value()) << child_->stderr_text();
  EXPECT_EQ(field(*over, "score"), want);
  EXPECT_EQ(field(*over, "recorded"), "0") << "a replay records nothing";
  tap(XK_space);  // again from the start
  EXPECT_TRUE(
      child_->wait_line([](const std::string& s) { return field(s, "replay_done") == "0"; }, 3));
  tap(XK_Escape);
  EXPECT_EQ(child_->wait_exit(5), 0) << child_->stderr_text();
  EXPECT_EQ(read_scores(dir_ + "/scores.csv").size(), 1u);
}

}  // namespace
}  // namespace pinball::view

namespace pinball::view {
namespace {

// The people's table (arcade): the plunger is pulled by holding Space and fires on release
// with the strength the hold reached; the nudge keys push the ball and too many tilt it.
TEST_F(Window, HoldingSpacePullsThePlungerAndALongerHoldLaunchesHarder) {
  double got[2] = {0, 0};
  const double holds[2] = {0.25, 0.75};
  for (int k = 0; k < 2; ++k) {
    start({"play", "--table", "arcade", "--seed", "3", "--size", "360x720"});
    key(XK_space, true);
    // While held, the plunger is pulled further and further.
    const auto mid = child_->wait_line(
        [](const std::string& s) { return std::stod(field(s, "pull")) > 0.1; }, 3);
    ASSERT_TRUE(mid.has_value()) << "the plunger is never pulled";
    EXPECT_EQ(field(*mid, "ball"), "0") << "a plunger table must not launch on the press";
    std::this_thread::sleep_for(std::chrono::duration<double>(holds[k] - 0.1));
    key(XK_space, false);
    const auto l = child_->wait_line(
        [](const std::string& s) { return field(s, "ball") == "1" && field(s, "pull") == "0.000"; },
        3);
    ASSERT_TRUE(l.has_value()) << "no launch after the release";
    got[k] = std::stod(field(*l, "launch"));
    key(XK_Escape, true), key(XK_Escape, false);
    EXPECT_EQ(child_->wait_exit(5), 0);
    child_.reset();
  }
  // The strength is the hold (1 s pulls it all the way), give or take the X round trips.
  EXPECT_NEAR(got[0], holds[0], 0.12);
  EXPECT_NEAR(got[1], holds[1], 0.12);
  EXPECT_GT(got[1], got[0] + 0.3);
}

// Space on GAME OVER starts a new game and nothing more: the new ball waits at the plunger
// for a press of its own (it used to fire at once, at the strength of a tap).
TEST_F(Window, SpaceOnGameOverStartsAGameWhoseBallWaitsForItsOwnPlunge) {
  start({"play", "--table", "arcade", "--seed", "3", "--size", "360x720", "--balls", "1", "--speed",
         "4"});  // not 1x: no high game, so no initials to type
  full_plunge();
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "over") == "1"; }, 30))
      << child_->stderr_text();
  tap(XK_space);
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "over") == "0"; }, 3));
  EXPECT_FALSE(child_->wait_line([](const std::string& s) { return field(s, "ball") == "1"; }, 0.8))
      << "the press that started the game launched its ball";
  full_plunge();
  const auto l = child_->wait_line(
      [](const std::string& s) { return field(s, "ball") == "1" && field(s, "pull") == "0.000"; },
      3);
  ASSERT_TRUE(l.has_value()) << "no launch after a plunge of its own";
  EXPECT_GT(std::stod(field(*l, "launch")), 0.8);
  key(XK_Escape, true), key(XK_Escape, false);
  EXPECT_EQ(child_->wait_exit(5), 0);
}

TEST_F(Window, NudgeKeysWarnAndThreeQuickNudgesInARowTilt) {
  start({"play", "--table", "arcade", "--seed", "3", "--size", "360x720"});
  key(XK_space, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  key(XK_space, false);
  ASSERT_TRUE(child_->wait_line([](const std::string& s) { return field(s, "ball") == "1"; }, 3));
  // Wait until the ball is out on the playfield.
  ASSERT_TRUE(
      child_->wait_line([](const std::string& s) { return std::stod(field(s, "y")) > 0.9; }, 5));
  for (KeySym k : {XK_x, XK_period, XK_Up}) {
    key(k, true), key(k, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  const auto warned =
      child_->wait_line([](const std::string& s) { return field(s, "warnings") == "2"; }, 3);
  ASSERT_TRUE(warned.has_value()) << "three nudges within 1.5 s give two warnings";
  EXPECT_EQ(field(*warned, "tilted"), "0");
  key(XK_x, true), key(XK_x, false);
  const auto tilted =
      child_->wait_line([](const std::string& s) { return field(s, "tilted") == "1"; }, 3);
  ASSERT_TRUE(tilted.has_value()) << "the fourth tilts";
  // Tilted: the flipper keys do nothing.
  key(XK_z, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const auto l = child_->wait_line([](const std::string&) { return true; }, 2);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(field(*l, "flippers"), "0,0");
  key(XK_z, false);
}

}  // namespace
}  // namespace pinball::view
