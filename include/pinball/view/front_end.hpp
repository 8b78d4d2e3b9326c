// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The front end's entry points: an X11 window running a Session (play, watch), or the same
// Session drawn offscreen on a virtual clock for --screenshot, or heard offscreen for --wav
// (no display or sound card needed).
#include <functional>
#include <stdexcept>
#include <string>

#include "pinball/view/session.hpp"

namespace pinball::view {

// There is no X display to open: DISPLAY is unset, or the server is unreachable. what()
// says which, in one line without a trailing newline.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrontEndOptions {
  SessionOptions session;
  int width = 0, height = 0;      // window / image size in pixels; 0 = fit the screen (window)
                                  // or kScreenshotHeight (screenshot), keeping the table's aspect
  std::string screenshot;         // non-empty: render offscreen, write this PNG, exit
  int frames = 1;                 // screenshot: frames rendered (1/60 s apart); the last is saved
  bool stats = false;             // on exit, print frame-time statistics to stderr
  bool status = false;            // print "window 0x..." once mapped and one status line per
                                  // frame to stdout (tests and tools)
  std::string wav;                // non-empty: render the sound offscreen, write this WAV, exit
  int volume = 70;                // sound volume 0..100 (mute: SessionOptions::muted)
  int music_volume = 0;           // music volume 0..100 (the CLI's default: kMusicVolume)
  std::function<void()> on_open;  // run_window: called once the window exists (a banner)
};

inline constexpr int kScreenshotHeight = 960;
inline constexpr int kMusicVolume = 50;     // --music-volume's default
inline constexpr double kFrameRate = 60.0;  // frames per second the window aims for

// Opens the window and runs the session until Esc, the window manager's close, the window's
// destruction by another client or the loss of the X connection (each of which ends it as a
// close: the session finishes and saves); returns the process exit code (0, or 128 + the
// signal that stopped it). Throws NoDisplayError when there is no display.
int run_window(Session& session, const FrontEndOptions& options);

// Runs the session for options.frames frames of 1/kFrameRate s each on a virtual clock,
// drawing every frame as the window would, and writes the last one to options.screenshot.
// Returns 0; throws std::runtime_error if the PNG cannot be written.
int run_screenshot(Session& session, const FrontEndOptions& options);

// Runs the session like run_screenshot, without drawing, and writes the sound of those
// options.frames frames (options.frames / 60 s, through the live path's mixer) to
// options.wav. Returns 0; throws UserError if the WAV cannot be written.
int run_wav(Session& session, const FrontEndOptions& options);

}  // namespace pinball::view
