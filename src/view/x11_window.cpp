// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The X11 window: Xlib for the window and input, cairo for drawing into the frame buffer
// (frame_buffer.cpp: an image in MIT-SHM shared memory where the server allows it, else in our
// memory); keys go to the display-free KeyInput (key_input.hpp). One loop: drain XPending, run
// the physics for the wall time that passed, render at about 60 Hz, then poll() on the X
// connection until the next frame is due (or forever when nothing moves).
// Our headers (Eigen) first: X.h defines macros such as Success that Eigen uses as names.
#include "pinball/core/check.hpp"
#include "pinball/core/stop_signals.hpp"
#include "pinball/view/front_end.hpp"
#include "pinball/view/key_input.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/sound_output.hpp"
// clang-format off
#include <X11/XKBlib.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <X11/keysym.h>
// clang-format on
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "frame_buffer.hpp"
#include "window_icon.hpp"

namespace pinball::view {

namespace {

// The key table's keysyms (key_bindings.hpp, written without X11) are X11's.
static_assert(keysym::kSpace == XK_space && keysym::kPlus == XK_plus &&
              keysym::kMinus == XK_minus && keysym::kPeriod == XK_period &&
              keysym::kSlash == XK_slash && keysym::kEqual == XK_equal &&
              keysym::kQuestion == XK_question && keysym::kUnderscore == XK_underscore &&
              keysym::kA == XK_a && keysym::kH == XK_h && keysym::kM == XK_m &&
              keysym::kN == XK_n && keysym::kP == XK_p && keysym::kT == XK_t &&
              keysym::kV == XK_v && keysym::kX == XK_x && keysym::kZ == XK_z);
static_assert(keysym::kBackSpace == XK_BackSpace && keysym::kReturn == XK_Return &&
              keysym::kEscape == XK_Escape && keysym::kUp == XK_Up &&
              keysym::kKpEnter == XK_KP_Enter && keysym::kKpAdd == XK_KP_Add &&
              keysym::kKpSubtract == XK_KP_Subtract && keysym::kF1 == XK_F1 &&
              keysym::kShiftL == XK_Shift_L && keysym::kShiftR == XK_Shift_R);

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The connection to the X server broke (the server went away, or a client killed ours with
// XKillClient). Xlib's default would print and exit(1) from inside the call that noticed,
// with no chance to save; instead the handlers note it and return, Xlib then ignores the
// dead connection, and the loop ends like a close: the session finishes and saves.
std::atomic<bool> g_x_lost{false};
int on_io_error(Display*) {
  g_x_lost = true;
  return 0;
}
void on_io_exit(Display*, void*) {
  g_x_lost = true;
}

// Another client may destroy our window while a frame is on its way to it: the server then
// answers that drawing with BadWindow / BadDrawable (or BadMatch) about the window, before its
// DestroyNotify reaches us. Xlib's default handler would exit(1) there, losing the game; these
// errors about our own (gone) window are ignored, the DestroyNotify that follows ends the game
// as on a close. Any other error goes to the handler that was there before (Xlib's default).
Window g_our_window = 0;
XErrorHandler g_prev_error_handler = nullptr;
int on_x_error(Display* d, XErrorEvent* e) {
  if (g_our_window != 0 && e->resourceid == g_our_window &&
      (e->error_code == BadWindow || e->error_code == BadDrawable || e->error_code == BadMatch)) {
    return 0;
  }
  return g_prev_error_handler ? g_prev_error_handler(d, e) : 0;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (idx - static_cast<double>(lo));
}

class X11FrontEnd {
 public:
  X11FrontEnd(Session& s, const FrontEndOptions& o) : s_(s), o_(o) {
    const char* name = std::getenv("DISPLAY");
    if (!name || !name[0]) throw NoDisplayError("no X display: DISPLAY is not set");
    dpy_ = XOpenDisplay(nullptr);
    if (!dpy_) throw NoDisplayError(std::string("cannot open X display '") + name + "'");
    g_x_lost = false;
    old_io_handler_ = XSetIOErrorHandler(on_io_error);
    g_prev_error_handler = XSetErrorHandler(on_x_error);
    XSetIOErrorExitHandler(dpy_, on_io_exit, nullptr);
    screen_ = DefaultScreen(dpy_);
    visual_ = DefaultVisual(dpy_, screen_);
    depth_ = DefaultDepth(dpy_, screen_);
    if (visual_->c_class != TrueColor || (depth_ != 24 && depth_ != 32) ||
        visual_->red_mask != 0xff0000 || visual_->green_mask != 0xff00 ||
        visual_->blue_mask != 0xff) {
      XCloseDisplay(dpy_);
      throw NoDisplayError("the X display has no 24-bit TrueColor default visual");
    }
    int major = 0, minor = 0;
    Bool pixmaps = False;
    shm_available_ = XShmQueryVersion(dpy_, &major, &minor, &pixmaps) == True &&
                     std::getenv("PINBALL_NO_SHM") == nullptr;
    if (shm_available_) shm_completion_ = XShmGetEventBase(dpy_) + ShmCompletion;
    create_window();
  }

  ~X11FrontEnd() {
    fb_.reset();
    if (gc_) XFreeGC(dpy_, gc_);
    if (win_ && !g_x_lost) XDestroyWindow(dpy_, win_);
    XCloseDisplay(dpy_);
    XSetIOErrorHandler(old_io_handler_);
    XSetErrorHandler(g_prev_error_handler);
    g_our_window = 0;
  }

  int run() {
    const auto t0 = Clock::now();
    last_ = Clock::now();
    double next_frame = 0;
    const double period = 1.0 / kFrameRate;
    const int fd = ConnectionNumber(dpy_);
    // SIGINT / SIGTERM end the loop like Esc: the session finishes (a learning agent saves
    // its file) and run_window returns 128 + the signal. The loop polls the guard's pipe
    // beside the X connection, so a signal between the check and the wait still wakes it at
    // once. A second signal (Ctrl-C again while an agent file is saved) takes the default
    // action.
    const StopSignals stop(
        StopSignals::Options{.restart_syscalls = false, .second_one_kills = true});
    // Sound: its own thread opens the device and mixes; this loop only hands it cues.
    sound_ = std::make_unique<SoundOutput>(
        sound_settings_from_env(o_.volume, s_.muted(), o_.music_volume),
        [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    if (o_.on_open) o_.on_open();
    while (!s_.quit_requested() && stop.signal() == 0 && !g_x_lost) {
      while (!g_x_lost && XPending(dpy_) > 0 && !s_.quit_requested()) {
        XEvent ev;
        XNextEvent(dpy_, &ev);
        handle(ev);
      }
      if (s_.quit_requested() || g_x_lost) break;
      sync_time();
      const double now = seconds_since(t0);
      const bool animating = s_.animating();
      // Nothing moves but a lamp may blink (the skill lamps chase while a ball waits): draw
      // at its changes only, a few frames a second.
      const bool blink_due = !animating && s_.wall_time() >= blink_at_;
      // The frame after the last moving one: it shows where things came to rest (a flipper at
      // the end of its swing).
      const bool settled = was_animating_ && !animating;
      was_animating_ = animating;
      if (mapped_ && (dirty_ || (animating && now >= next_frame) || blink_due || settled)) {
        render(now);
        dirty_ = false;
        next_frame = std::max(next_frame + period, now + period * 0.5);
        blink_at_ = std::min(renderer_.next_change(s_), s_.attract_due());
      }
      int timeout = -1;  // nothing moves: sleep until an event arrives
      if (dirty_ && mapped_) {
        timeout = 0;
      } else if (s_.animating() && mapped_) {
        timeout = std::max(0, static_cast<int>(std::ceil((next_frame - seconds_since(t0)) * 1000)));
      } else if (mapped_ && blink_at_ < s_.wall_time() + 3600) {
        timeout = std::max(0, static_cast<int>(std::ceil((blink_at_ - s_.wall_time()) * 1000)) + 1);
      } else if (s_.animating() && !s_.person_playing()) {
        // Iconified while an agent plays (or learns): the game goes on, undrawn, in steps
        // well under the catch-up cap.
        timeout = 50;
      }
      if (g_x_lost || XPending(dpy_) > 0) continue;
      pollfd p[2] = {{fd, POLLIN, 0}, {stop.wake_fd(), POLLIN, 0}};
      const int r = ::poll(p, 2, timeout);
      if (r < 0 && errno != EINTR) throw std::runtime_error("poll on the X connection failed");
    }
    if (g_x_lost) {
      std::fprintf(stderr,
                   "pinball: the connection to the X display was lost: quitting (every ball "
                   "finished is saved)\n");
    } else if (destroyed_) {
      std::fprintf(stderr,
                   "pinball: the window was destroyed by another program: quitting (every ball "
                   "finished is saved)\n");
    }
    s_.finish();
    if (o_.stats) print_stats();
    if (o_.stats) std::fprintf(stderr, "%s\n", sound_->report_line().c_str());
    sound_.reset();
    return stop.signal() != 0 ? 128 + stop.signal() : 0;
  }

 private:
  void create_window() {
    int h = o_.height, w = o_.width;
    const int sh = DisplayHeight(dpy_, screen_);
    if (h <= 0) h = std::clamp(sh - 96, 300, 1000);
    if (w <= 0) w = natural_width(s_.table(), h);
    XSetWindowAttributes a{};
    a.background_pixel = BlackPixel(dpy_, screen_);
    a.event_mask =
        ExposureMask | KeyPressMask | KeyReleaseMask | StructureNotifyMask | FocusChangeMask;
    a.bit_gravity = NorthWestGravity;
    win_ = XCreateWindow(dpy_, RootWindow(dpy_, screen_), 0, 0, static_cast<unsigned>(w),
                         static_cast<unsigned>(h), 0, depth_, InputOutput, visual_,
                         CWBackPixel | CWEventMask | CWBitGravity, &a);
    g_our_window = win_;
    width_ = w;
    height_ = h;
    set_title();
    XClassHint cls{const_cast<char*>("pinball"), const_cast<char*>("Pinball")};
    XSetClassHint(dpy_, win_, &cls);
    XSizeHints* hints = XAllocSizeHints();
    hints->flags = PMinSize | PSize;
    hints->min_width = 160;
    hints->min_height = 240;
    hints->width = w;
    hints->height = h;
    XSetWMNormalHints(dpy_, win_, hints);
    XFree(hints);
    XWMHints* wm = XAllocWMHints();
    wm->flags = InputHint;
    wm->input = True;
    XSetWMHints(dpy_, win_, wm);
    XFree(wm);
    // The icon a window manager, task bar or Alt-Tab switcher shows for the window.
    const std::vector<long> icon = icon_property({16, 32, 48, 64, 128});
    XChangeProperty(dpy_, win_, XInternAtom(dpy_, "_NET_WM_ICON", False), XA_CARDINAL, 32,
                    PropModeReplace, reinterpret_cast<const unsigned char*>(icon.data()),
                    static_cast<int>(icon.size()));
    const long pid = static_cast<long>(getpid());
    XChangeProperty(dpy_, win_, XInternAtom(dpy_, "_NET_WM_PID", False), XA_CARDINAL, 32,
                    PropModeReplace, reinterpret_cast<const unsigned char*>(&pid), 1);
    wm_protocols_ = XInternAtom(dpy_, "WM_PROTOCOLS", False);
    wm_delete_ = XInternAtom(dpy_, "WM_DELETE_WINDOW", False);
    XSetWMProtocols(dpy_, win_, &wm_delete_, 1);
    Bool supported = False;
    XkbSetDetectableAutoRepeat(dpy_, True, &supported);
    detectable_repeat_ = supported == True;
    gc_ = XCreateGC(dpy_, win_, 0, nullptr);
    XMapWindow(dpy_, win_);
    XFlush(dpy_);
  }

  void set_title() {
    std::string who = s_.person_playing() ? "you" : s_.player_name();
    if (s_.match()) who = "you vs " + s_.match()->agent;
    if (s_.replay()) who = "replay of " + s_.replay()->player;
    const std::string title = "pinball - " + s_.table().name + " - " + who;
    if (title == title_) return;
    title_ = title;
    XStoreName(dpy_, win_, title.c_str());
    const Atom utf8 = XInternAtom(dpy_, "UTF8_STRING", False);
    XChangeProperty(dpy_, win_, XInternAtom(dpy_, "_NET_WM_NAME", False), utf8, 8, PropModeReplace,
                    reinterpret_cast<const unsigned char*>(title.data()),
                    static_cast<int>(title.size()));
  }

  // Runs the simulation up to now, so input lands at the moment it arrived.
  void sync_time() {
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    const auto t = Clock::now();
    steps_ += s_.advance(dt);
    physics_seconds_ += seconds_since(t);
    push_sound(t);
  }

  // Hands the session's new sound cues, made no earlier than `made`, to the mixer thread.
  void push_sound(Clock::time_point made) {
    if (!sound_) return;
    sound_->set_muted(s_.muted());
    sound_->set_music(s_.music_theme());
    const std::vector<SoundCue> cues = s_.take_cues();
    sound_->push(cues, s_.wall_time(), made);
  }

  void handle(XEvent& ev) {
    switch (ev.type) {
      case Expose:
        exposed_ = true;
        if (ev.xexpose.count == 0) dirty_ = true;
        break;
      case MapNotify:
        mapped_ = true;
        dirty_ = true;
        if (o_.status) {
          std::printf("window 0x%lx mapped %dx%d\n", static_cast<unsigned long>(win_), width_,
                      height_);
          std::fflush(stdout);
        }
        break;
      case UnmapNotify:
        mapped_ = false;
        break;
      case DestroyNotify:
        // Another client destroyed the window (xdotool windowclose, a session ending): there
        // is nothing left to draw into or to wait on, so the game ends as on a close.
        if (ev.xdestroywindow.window == win_) {
          win_ = 0;
          mapped_ = false;
          destroyed_ = true;
          s_.request_quit();
        }
        break;
      case ConfigureNotify:
        if (ev.xconfigure.width != width_ || ev.xconfigure.height != height_) {
          width_ = ev.xconfigure.width;
          height_ = ev.xconfigure.height;
          dirty_ = true;
        }
        break;
      case FocusOut:
        if (ev.xfocus.detail != NotifyInferior && ev.xfocus.mode != NotifyGrab) {
          sync_time();
          keys_.focus_lost();
          dirty_ = true;
        }
        break;
      case KeyPress:
      case KeyRelease:
        key(ev);
        break;
      case ClientMessage:
        if (ev.xclient.message_type == wm_protocols_ &&
            static_cast<Atom>(ev.xclient.data.l[0]) == wm_delete_) {
          s_.request_quit();
        }
        break;
      case MappingNotify:
        XRefreshKeyboardMapping(&ev.xmapping);
        break;
      default:
        if (shm_completion_ >= 0 && ev.type == shm_completion_ && fb_) fb_->completed();
        break;
    }
  }
  // A key event, translated for the key handler (KeyInput): the keysyms and text Xlib reads.
  void key(XEvent& ev) {
    const bool press = ev.type == KeyPress;
    const unsigned code = ev.xkey.keycode;
    if (!press && !detectable_repeat_ && XEventsQueued(dpy_, QueuedAfterReading) > 0) {
      // Without detectable autorepeat a held key sends release+press pairs with one time
      // stamp: drop the pair so a held key stays one press.
      XEvent next;
      XPeekEvent(dpy_, &next);
      if (next.type == KeyPress && next.xkey.keycode == code && next.xkey.time == ev.xkey.time) {
        XNextEvent(dpy_, &next);
        return;
      }
    }
    sync_time();
    const auto made = Clock::now();
    if (!press) {
      if (keys_.release(code)) dirty_ = true;
      push_sound(made);
      return;
    }
    if (keys_.held(code)) return;  // autorepeat (detectable): the key is already down
    char text[8] = {0};
    KeySym sym = 0;
    XLookupString(&ev.xkey, text, sizeof text - 1, &sym, nullptr);
    const KeySym base = XLookupKeysym(&ev.xkey, 0);
    const KeyInput::Effect effect = keys_.press(
        KeyEvent{code, static_cast<std::uint32_t>(base), static_cast<std::uint32_t>(sym), text});
    if (effect == KeyInput::Effect::kNone) return;
    dirty_ = true;
    if (effect != KeyInput::Effect::kActed) return;
    set_title();
    push_sound(made);
  }

  void render(double now) {
    const auto t = Clock::now();
    if (fb_) fb_->wait_idle(shm_completion_);
    if (!fb_ || fb_->width() != width_ || fb_->height() != height_) {
      fb_.reset();
      fb_ = std::make_unique<FrameBuffer>(dpy_, visual_, depth_, shm_available_, width_, height_);
    }
    // Frame rate and simulation rate over the last second.
    frame_times_.push_back(now);
    frame_steps_.push_back(steps_);
    while (frame_times_.size() > 2 && frame_times_.front() < now - 1.0) {
      frame_times_.pop_front();
      frame_steps_.pop_front();
    }
    FrameStats st;
    if (s_.animating() && frame_times_.size() >= 2) {
      const double span = frame_times_.back() - frame_times_.front();
      if (span > 0.2) {
        st.fps = static_cast<double>(frame_times_.size() - 1) / span;
        st.sim_rate = static_cast<double>(frame_steps_.back() - frame_steps_.front()) *
                      s_.table().time_step / span;
      }
    }
    renderer_.draw(fb_->surface(), s_, st);
    const double draw_ms = seconds_since(t) * 1000;
    // After an Expose the window lost its contents: copy all of it, not just what changed.
    if (exposed_) {
      fb_->put(win_, gc_, {IntBox{0, 0, fb_->width(), fb_->height()}});
      exposed_ = false;
    } else {
      fb_->put(win_, gc_, renderer_.damage());
    }
    const double ms = seconds_since(t) * 1000;
    ++frames_;
    if (o_.stats && frame_ms_.size() < 1000000) {
      // Frames that (re)built the buffers and the static layer (the first, after a resize or
      // a new table) are counted apart: they are not the steady frame rate's cost.
      if (renderer_.static_builds() != builds_seen_) {
        builds_seen_ = renderer_.static_builds();
        rebuild_ms_ = std::max(rebuild_ms_, ms);
      } else {
        frame_ms_.push_back(ms);
        draw_ms_.push_back(draw_ms);
      }
    }
    if (o_.status) {
      std::printf("frame %llu %s\n", static_cast<unsigned long long>(frames_), s_.status().c_str());
      std::fflush(stdout);
    }
  }

  void print_stats() const {
    std::fprintf(stderr,
                 "pinball: %llu frames at %dx%d (%s); draw+blit median %.3f ms, p99 %.3f ms, "
                 "max %.3f ms; draw alone median %.3f ms, p99 %.3f ms; %llu physics steps in "
                 "%.3f s; static layer built %d times (slowest such frame %.3f ms)\n",
                 static_cast<unsigned long long>(frames_), width_, height_,
                 fb_ && fb_->shm() ? "XShmPutImage" : "XPutImage", percentile(frame_ms_, 0.5),
                 percentile(frame_ms_, 0.99),
                 frame_ms_.empty() ? 0.0 : *std::max_element(frame_ms_.begin(), frame_ms_.end()),
                 percentile(draw_ms_, 0.5), percentile(draw_ms_, 0.99),
                 static_cast<unsigned long long>(steps_), physics_seconds_,
                 renderer_.static_builds(), rebuild_ms_);
  }

  Session& s_;
  const FrontEndOptions& o_;
  Display* dpy_ = nullptr;
  int screen_ = 0;
  Visual* visual_ = nullptr;
  int depth_ = 24;
  bool shm_available_ = false;
  int shm_completion_ = -1;
  ::Window win_ = 0;
  GC gc_ = nullptr;
  Atom wm_protocols_ = 0, wm_delete_ = 0;
  bool detectable_repeat_ = false;
  bool mapped_ = false, dirty_ = true, exposed_ = true, destroyed_ = false;
  XIOErrorHandler old_io_handler_ = nullptr;
  // Session wall time of the next blink to draw while nothing animates (Renderer::next_change).
  double blink_at_ = std::numeric_limits<double>::max();
  bool was_animating_ = false;
  int width_ = 0, height_ = 0;
  std::string title_;
  std::unique_ptr<FrameBuffer> fb_;
  Renderer renderer_;
  std::unique_ptr<SoundOutput> sound_;
  KeyInput keys_{s_};
  Clock::time_point last_;
  std::uint64_t steps_ = 0, frames_ = 0;
  double physics_seconds_ = 0;
  std::deque<double> frame_times_;
  std::deque<std::uint64_t> frame_steps_;
  std::vector<double> frame_ms_, draw_ms_;
  int builds_seen_ = 0;
  double rebuild_ms_ = 0;
};

}  // namespace

int run_window(Session& session, const FrontEndOptions& options) {
  X11FrontEnd fe(session, options);
  return fe.run();
}

}  // namespace pinball::view
