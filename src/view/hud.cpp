// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "hud.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "paint.hpp"
#include "pinball/view/key_bindings.hpp"
#include "pinball/view/palette.hpp"

namespace pinball::view::hud {

namespace {

using namespace palette;
using paint::Align;
using paint::font_px;
using paint::upper;

// Type smaller than this is not drawn at full length: items are dropped or cut instead.
constexpr double kMinText = 6.5;

std::string speed_text(double s) {
  char buf[32];
  if (s >= 1) {
    std::snprintf(buf, sizeof buf, "%gx", s);
  } else {
    std::snprintf(buf, sizeof buf, "1/%gx", 1 / s);
  }
  return buf;
}

// Text drawn with cairo's toy API and logged with its box.
class Painter {
 public:
  Painter(cairo_t* cr, std::vector<DrawnText>* log) : cr_(cr), log_(log) {}
  void font(double size, bool bold) { paint::select_font(cr_, size, bold); }
  double width(const std::string& s, double size, bool bold) {
    font(size, bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  // Ascent and descent of the font, per pixel of size.
  double ascent(double size) {
    font(size, true);
    cairo_font_extents_t fe;
    cairo_font_extents(cr_, &fe);
    return fe.ascent;
  }
  double descent(double size) {
    font(size, true);
    cairo_font_extents_t fe;
    cairo_font_extents(cr_, &fe);
    return fe.descent;
  }
  // `s` cut with an ellipsis to at most `w` pixels wide.
  std::string cut(const std::string& s, double size, bool bold, double w) {
    if (width(s, size, bold) <= w) return s;
    std::string t = s;
    while (!t.empty()) {
      t.pop_back();
      while (!t.empty() && (static_cast<unsigned char>(t.back()) & 0xc0) == 0x80) t.pop_back();
      if (!t.empty()) t.pop_back();  // the lead byte of a multi-byte character, or a char
      if (width(t + "…", size, bold) <= w) return t + "…";
    }
    return "";
  }
  // Draws `s` with its baseline at y; returns its width.
  double draw(const std::string& s, double x, double y, double size, const Rgb& c, Align a,
              bool bold, const PixelBox& within, const char* where, double alpha = 1.0) {
    if (s.empty()) return 0;
    const double w = width(s, size, bold);
    double x0 = x;
    if (a == Align::kCentre) x0 = x - w / 2;
    if (a == Align::kRight) x0 = x - w;
    x0 = std::round(x0);
    const double y0 = std::round(y);
    font(size, bold);
    cairo_move_to(cr_, x0, y0);
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
    cairo_show_text(cr_, s.c_str());
    if (log_) {
      const double asc = ascent(size), desc = descent(size);
      log_->push_back(DrawnText{s, PixelBox{x0, y0 - asc, w, asc + desc}, within, where, size});
    }
    return w;
  }
  cairo_t* cr() const { return cr_; }

 private:
  cairo_t* cr_;
  std::vector<DrawnText>* log_;
};

using paint::rounded_rect;

// The box of a panel over the table (the versus and initials panels, the F1 help).
void panel_box(cairo_t* cr, double x, double y, double w, double h, double radius) {
  rounded_rect(cr, x, y, w, h, radius);
  cairo_set_source_rgba(cr, 0.03, 0.05, 0.1, 0.97);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.5);
  cairo_set_source_rgba(cr, kAgent.r, kAgent.g, kAgent.b, 0.6);
  cairo_stroke(cr);
}

// One HUD row: at most one item per alignment, fitted between x0 and x1. Too wide, the row's
// type shrinks (not below kMinText); still too wide, the least important item goes; a lone
// item is cut.
struct Item {
  std::string text;
  double size = 10;
  bool bold = false;
  Rgb colour = kText;
  int priority = 0;
  Align align = Align::kLeft;
  double y = 0;  // baseline
};

void place_row(Painter& p, std::vector<Item> items, double x0, double x1, const PixelBox& within) {
  std::erase_if(items, [](const Item& i) { return i.text.empty(); });
  const double avail = x1 - x0;
  while (!items.empty()) {
    double smallest = 1e9, largest = 0;
    for (const Item& i : items)
      smallest = std::min(smallest, i.size), largest = std::max(largest, i.size);
    for (double k = 1.0;; k *= 0.93) {
      const bool last_try = smallest * k * 0.93 < kMinText;
      std::vector<double> w;
      double total = 0;
      for (const Item& i : items) total += w.emplace_back(p.width(i.text, i.size * k, i.bold));
      // The gap between items: a few characters of the row's smallest type.
      const double gap = std::max(6.0, 1.2 * smallest * k);
      total += gap * static_cast<double>(items.size() - 1);
      if (total <= avail || (items.size() == 1 && last_try)) {
        double left_end = x0, right_start = x1;
        for (std::size_t n = 0; n < items.size(); ++n) {
          if (items[n].align == Align::kLeft) left_end = x0 + w[n] + gap;
          if (items[n].align == Align::kRight) right_start = x1 - w[n] - gap;
        }
        for (std::size_t n = 0; n < items.size(); ++n) {
          const Item& i = items[n];
          const double size = i.size * k;
          std::string text = i.text;
          if (total > avail) text = p.cut(text, size, i.bold, avail);  // a lone item, cut
          if (i.align == Align::kLeft) {
            p.draw(text, x0, i.y, size, i.colour, Align::kLeft, i.bold, within, "hud");
          } else if (i.align == Align::kRight) {
            p.draw(text, x1, i.y, size, i.colour, Align::kRight, i.bold, within, "hud");
          } else {
            const double cx = std::clamp((x0 + x1) / 2 - w[n] / 2, left_end,
                                         std::max(left_end, right_start - w[n]));
            p.draw(text, cx, i.y, size, i.colour, Align::kLeft, i.bold, within, "hud");
          }
        }
        return;
      }
      if (last_try) break;
    }
    // Drop the least important item (the last of equals).
    auto drop = items.begin();
    for (auto it = items.begin(); it != items.end(); ++it) {
      if (it->priority <= drop->priority) drop = it;
    }
    items.erase(drop);
  }
}

// Lines of a centred panel, each fitted to the panel's width.
struct Line {
  std::string text;
  double size = 10;  // before the panel's fit
  Rgb colour = kText;
  bool bold = false;
  std::vector<std::string> cells;  // a table row instead of `text`: three columns
};

void draw_panel(Painter& p, const Layout& l, std::vector<Line> lines, const char* where) {
  const double pw = std::min(l.field.w * 0.94, l.content.w - 4);
  const double pad = std::max(6.0, lines.empty() ? 6.0 : lines[0].size * 0.6);
  const double room = l.field.h * 0.92 - 2 * pad;
  // A line's height: 1.5 times its type, or the font's own height where that is more.
  const auto line_h = [&](double size) {
    return std::max(size * 1.5, p.ascent(size) + p.descent(size) + 0.5);
  };
  double k = 1.0, total = 0;
  for (int i = 0; i < 60; ++i, k *= 0.95) {
    total = 0;
    for (const Line& ln : lines) total += line_h(std::max(4.0, ln.size * k));
    if (total <= room) break;
  }
  const double ph = total + 2 * pad;
  const double px = l.field.x + (l.field.w - pw) / 2, py = l.field.y + (l.field.h - ph) / 2;
  cairo_t* cr = p.cr();
  panel_box(cr, px, py, pw, ph, std::min(pad, 10.0));
  const PixelBox inside{px + pad * 0.5, py, pw - pad, ph};
  const double inner = pw - 2 * pad;
  double y = py + pad;
  for (const Line& ln : lines) {
    double size = std::max(4.0, ln.size * k);
    y += line_h(size);
    const double base = y - p.descent(size) - 0.25;
    if (ln.cells.empty()) {
      const double w = p.width(ln.text, size, ln.bold);
      if (w > inner) size = std::max(kMinText, size * inner / w);
      p.draw(p.cut(ln.text, size, ln.bold, inner), px + pw / 2, base, size, ln.colour,
             Align::kCentre, ln.bold, inside, where);
      continue;
    }
    const double col = inner / static_cast<double>(ln.cells.size());
    for (std::size_t c = 0; c < ln.cells.size(); ++c) {
      const double cx = px + pad + col * (static_cast<double>(c) + 0.5);
      p.draw(p.cut(ln.cells[c], size, ln.bold, col - 4), cx, base, size,
             c == 0 ? kLabel : ln.colour, Align::kCentre, ln.bold, inside, where);
    }
  }
}

std::string points(std::int64_t n) {
  return std::to_string(n);
}

std::string fixed(double v, int digits = 1) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// A mean of scores: whole points where the scores run into the hundreds (arcade), one decimal
// where they are small (the paper's tables).
std::string mean_points(double v) {
  return fixed(v, std::abs(v) >= 100 ? 0 : 1);
}

// The versus panel: the balls so far, and at the end the means, the paired difference with
// its 95% CI and who won.
std::vector<Line> versus_lines(const Session& s, double size) {
  const Match& m = *s.match();
  std::vector<Line> out;
  const bool final = m.phase == Match::Phase::kFinal;
  const std::string agent = m.agent;
  out.push_back({final ? "MATCH OVER"
                       : "BALL " + std::to_string(m.ball + 1) + " OF " + std::to_string(m.balls),
                 size * 1.5,
                 kAccent,
                 true,
                 {}});
  out.push_back({"", size, kLabel, true, {"ball", "you", agent}});
  const std::size_t n = m.agent_scores.size();
  const std::size_t first = n > 8 ? n - 8 : 0;
  for (std::size_t i = first; i < n; ++i) {
    out.push_back({"",
                   size,
                   kText,
                   false,
                   {std::to_string(i + 1), points(m.person[i]), points(m.agent_scores[i])}});
  }
  out.push_back(
      {"", size, kAccent, true, {"total", points(m.person_total()), points(m.agent_total())}});
  if (!final) {
    out.push_back({"next ball: Space (or wait)", size, kLabel, false, {}});
    return out;
  }
  const PairedDifference d = m.paired();
  out.push_back(
      {"mean per ball: you " + mean_points(d.mean_a) + ", " + agent + " " + mean_points(d.mean_b),
       size,
       kText,
       false,
       {}});
  // Two lines: the difference, then its interval (one line did not fit a narrow panel).
  if (d.has_ci) {
    out.push_back(
        {"you - " + agent + ": " + mean_points(d.mean_diff) + " per ball", size, kText, true, {}});
    out.push_back({"95% CI " + mean_points(d.low()) + " to " + mean_points(d.high()),
                   size,
                   kText,
                   false,
                   {}});
  } else {
    out.push_back({"you - " + agent + ": " + mean_points(d.mean_diff) + " (one ball: no CI)",
                   size,
                   kText,
                   true,
                   {}});
  }
  const std::int64_t a = m.person_total(), b = m.agent_total();
  out.push_back({a > b ? "YOU WIN" : (a < b ? upper(agent) + " WINS" : "A DRAW"),
                 size * 1.4,
                 a >= b ? kLit : kAlert,
                 true,
                 {}});
  out.push_back({d.excludes_zero()
                     ? "not luck: the whole CI is on one side of 0"
                     : "could be luck: the CI includes 0 (" + std::to_string(d.n) + " balls)",
                 size * 0.9,
                 kLabel,
                 false,
                 {}});
  out.push_back(
      {"a handful of balls gives a wide CI (--balls N for more)", size * 0.9, kLabel, false, {}});
  out.push_back(
      {"you had the plunger and nudges; agents launch at full", size * 0.9, kLabel, false, {}});
  out.push_back({"strength and never nudge (the game's rule)", size * 0.9, kLabel, false, {}});
  out.push_back({"Space: a new match    V: free play", size, kText, false, {}});
  return out;
}

std::vector<Line> initials_lines(const Session& s, double size) {
  // The letters taken, then the one the flippers offer (in brackets), then blanks.
  std::string slots;
  for (std::size_t i = 0; i < 3; ++i) {
    if (i) slots += ' ';
    if (i < s.initials().size()) {
      slots += s.initials()[i];
    } else if (i == s.initials().size()) {
      slots += std::string("[") + s.initials_letter() + "]";
    } else {
      slots += '_';
    }
  }
  const std::int64_t total = s.match() ? s.match()->person_total() : s.game().score();
  const int n = s.bests_balls();
  const int rank = s.initials_rank();
  return {{rank <= 1 ? "NEW HIGH GAME" : "HIGH SCORE #" + std::to_string(rank),
           size * 1.5,
           kAccent,
           true,
           {}},
          {points(total) + (n == 3 ? "" : "  (" + std::to_string(n) + " balls)"),
           size * 1.8,
           kText,
           true,
           {}},
          {"your initials", size, kLabel, false, {}},
          {slots, size * 2.0, kAccent, true, {}},
          {"flippers: letter    Space: take it", size * 0.9, kLabel, false, {}},
          {"or type them, Enter    Esc: none", size * 0.9, kLabel, false, {}}};
}

// The table's top ten, with initials (or the player's name), best first.
std::vector<Line> top_lines(const Session& s, double size, const std::string& head) {
  std::vector<Line> out;
  if (!head.empty()) out.push_back({head, size * 1.6, kAlert, true, {}});
  out.push_back({"HIGH SCORES  " + upper(s.table().name), size * 1.3, kAccent, true, {}});
  const std::vector<HighScore>& top = s.top_scores();
  for (std::size_t i = 0; i < kTopGames; ++i) {
    if (i < top.size()) {
      out.push_back({"",
                     size,
                     i == 0 ? kAccent : kText,
                     i == 0,
                     {std::to_string(i + 1), top[i].shown_name(), paint::grouped(top[i].score)}});
    } else {
      out.push_back({"", size, kLabel, false, {std::to_string(i + 1), "---", "0"}});
    }
  }
  return out;
}

}  // namespace

HudText hud_text(const Session& s, const FrameStats& stats) {
  const Game& game = s.game();
  HudText h;
  h.agent = !s.person_playing() && !s.replay();
  if (const Match* m = s.match()) {
    h.versus = true;
    h.score = "YOU " + points(m->person_total());
    h.ball = "BALL " + std::to_string(m->ball + 1) + " / " + std::to_string(m->balls);
    h.high = upper(m->agent) + " " + points(m->agent_total());
    switch (m->phase) {
      case Match::Phase::kPerson:
        h.who = "your ball";
        break;
      case Match::Phase::kAgent:
        h.who = m->agent + "'s ball (Space skips)";
        break;
      case Match::Phase::kResult:
        h.who = "ball " + std::to_string(m->ball + 1) + " done";
        break;
      case Match::Phase::kFinal:
        h.who = "match over";
        break;
    }
  } else if (const Replay* r = s.replay()) {
    h.score = points(game.score());
    h.ball = "REPLAY  ball " + std::to_string(r->ball);
    h.high = "played " + points(r->score);
    h.who = "replay: " + r->player + " " + r->time.substr(0, 10);
  } else {
    h.score = points(game.score());
    h.ball = game.game_over() ? "GAME OVER"
                              : "BALL " + std::to_string(game.ball_number()) + " / " +
                                    std::to_string(game.balls_per_game());
    const auto& hg = s.bests().game;
    // High games are kept per game length: one of another length than the usual 3 says so.
    const int n = s.bests_balls();
    std::string label = n == 3 ? "HIGH GAME" : "HIGH " + std::to_string(n) + "-BALL GAME";
    if (!s.person_playing() && !s.match()) label = "PEOPLE'S " + label;  // agents never count
    h.high = hg ? label + " " + points(hg->score) + " " + hg->shown_name() : label + " —";
    if (!s.keeps_scores() && !hg) h.high.clear();  // no scores file (a Python frame): no bests
    if (const auto& bb = s.bests().ball)
      h.best = "BEST BALL " + points(bb->score) + " " + bb->player;
    h.who = (s.person_playing() ? "you: " : "agent: ") + s.player_name();
    if (s.attract()) {
      h.ball = "DEMO";
      h.who = "demo: " + s.player_name() + " (any key: play)";
    }
  }
  h.progress = progress_line(s);
  char right[128];
  std::snprintf(right, sizeof right, "%s  speed %s  %s", s.table().name.c_str(),
                speed_text(s.speed()).c_str(),
                stats.fps > 0
                    ? (std::to_string(static_cast<int>(std::lround(stats.fps))) + " fps").c_str()
                    : "idle");
  h.right = right;
  if (stats.sim_rate > 0 && s.speed() > 1 && stats.sim_rate < s.speed() * 0.9) {
    h.slow = "(running at " + fixed(stats.sim_rate) + "x)";
  } else if (s.speed() != 1 && s.person_playing()) {
    h.slow = "not 1x: no high score";
  }
  h.alert = s.save_error();
  return h;
}

void draw_hud(cairo_t* cr, const Layout& l, const HudText& h, const Session&,
              std::vector<DrawnText>* log) {
  Painter p(cr, log);
  const PixelBox& b = l.hud;
  const double pad = std::max(1.0, b.h * 0.12);
  double big = font_px(l, 0.034, 14), mid = font_px(l, 0.016, 9), small = font_px(l, 0.0125, 8);
  // Two rows in the strip's height: the type shrinks with a small window (measured at each
  // size: hinted fonts are relatively taller when small).
  const double room = b.h - 2 * pad;
  for (int i = 0;
       i < 60 && p.ascent(big) + p.descent(big) + p.ascent(small) + p.descent(small) > room; ++i) {
    big *= 0.95;
    small *= 0.95;
  }
  mid = std::min(mid, big);
  const double y1 = b.y + pad + p.ascent(big);
  const double y2 = b.y + b.h - pad - p.descent(small);
  const double x0 = b.x + pad * 1.2, x1 = b.x + b.w - pad * 1.2;
  // The smaller row-1 items sit a little above the big score's baseline, still inside row 1.
  const double y1s = std::max(b.y + pad + p.ascent(mid), y1 - big * 0.22);
  place_row(
      p,
      {{h.score, big, true, kAccent, 5, Align::kLeft, y1},
       {h.ball, mid, true, kText, 4, Align::kCentre, y1s},
       {h.high, h.versus ? mid : small, true, h.versus ? kAgent : kLabel, 3, Align::kRight, y1s}},
      x0, x1, b);
  Item note{h.best, small, true, kLabel, 1, Align::kCentre, y2};
  if (!h.progress.empty()) note = Item{h.progress, small, true, kAccent, 4, Align::kCentre, y2};
  if (!h.slow.empty()) note = Item{h.slow, small, false, kAlert, 2, Align::kCentre, y2};
  if (!h.alert.empty()) note = Item{h.alert, small, true, kAlert, 6, Align::kCentre, y2};
  place_row(p,
            {{h.who, small, true, h.agent ? kAgent : kText, 3, Align::kLeft, y2},
             note,
             {h.right, small, false, kLabel, 2, Align::kRight, y2}},
            x0, x1, b);
}

namespace {
// footer_mode's bits above its KeyFooter (1..8): the keys the table has (a table without a
// plunger or a nudge is not offered those keys; issue 29, bug 3).
constexpr int kFooterPlunger = 16, kFooterNudge = 32;
// The footer's type: at least this many pixels where the window allows (issue 29), and this
// much of the table's scale (metres) in a larger window.
constexpr double kFooterText = 11.5, kFooterTextM = 0.0152;
constexpr double kFooterLead = 2;           // pixels between the footer's two lines
constexpr const char* kFooterGap = "    ";  // between its items

// The footer of the session's mode (key_bindings.cpp has what each one says).
KeyFooter footer_lines(const Session& s) {
  if (s.attract()) return KeyFooter::kAttract;
  if (s.entering_initials()) return KeyFooter::kInitials;
  if (s.replay()) return KeyFooter::kReplay;
  if (const Match* m = s.match()) {
    switch (m->phase) {
      case Match::Phase::kPerson:
        return KeyFooter::kVersusPerson;
      case Match::Phase::kAgent:
        return KeyFooter::kVersusAgent;
      case Match::Phase::kResult:
        return KeyFooter::kVersusResult;
      case Match::Phase::kFinal:
        return KeyFooter::kVersusFinal;
    }
  }
  return s.person_playing() ? KeyFooter::kPerson : KeyFooter::kWatch;
}
}  // namespace

int footer_mode(const Session& s) {
  const TableSpec& t = s.game().table();
  return static_cast<int>(footer_lines(s)) | (t.launcher.has_plunger() ? kFooterPlunger : 0) |
         (t.nudge.enabled() ? kFooterNudge : 0);
}

namespace {
// The items of a footer variant wrapped onto lines no wider than `avail` at `size` (greedy,
// the items joined by four spaces); empty if one item alone is wider.
std::vector<std::string> wrap_items(Painter& p, const std::vector<std::string>& items, double size,
                                    double avail) {
  std::vector<std::string> lines;
  for (const std::string& item : items) {
    if (p.width(item, size, false) > avail) return {};
    if (!lines.empty() && p.width(lines.back() + kFooterGap + item, size, false) <= avail) {
      lines.back() += kFooterGap + item;
    } else {
      lines.push_back(item);
    }
  }
  return lines;
}
}  // namespace

void draw_footer(cairo_t* cr, const Layout& l, int mode, std::vector<DrawnText>* log) {
  Painter p(cr, log);
  const PixelBox& b = l.footer;
  const double avail = b.w - 2 * std::max(4.0, b.h * 0.1);
  // The type: kFooterText at the default window size and larger, never taller than the
  // footer's lines allow.
  const double nominal = std::max(kFooterText, kFooterTextM * l.scale);
  const auto tall = [&](double size, int lines) {
    return (p.ascent(size) + p.descent(size)) * lines + kFooterLead * (lines - 1) > b.h - 1;
  };
  double one_line = nominal;  // the largest type one line allows
  while (one_line > 4 && tall(one_line, 1)) one_line *= 0.97;
  // Readable: kFooterText, or in a window too small for it nearly the largest type there is.
  const double readable = std::min(kFooterText, 0.9 * one_line);
  const std::vector<std::vector<std::string>> variants =
      footer_item_variants(static_cast<KeyFooter>(std::clamp(mode & 15, 1, 9)),
                           (mode & kFooterPlunger) != 0, (mode & kFooterNudge) != 0);
  // Longest first: the first that fits on one or two lines in readable type is shown, at the
  // largest size up to nominal at which it fits (hinted widths do not scale exactly).
  std::vector<std::string> shown;
  double size = 4;
  for (const std::vector<std::string>& v : variants) {
    std::vector<std::string> best;
    double best_size = 0;
    for (int n = 1; n <= 2; ++n) {
      for (double fit = nominal; fit >= 4; fit *= 0.97) {
        if (tall(fit, n)) continue;
        std::vector<std::string> lines = wrap_items(p, v, fit, avail);
        if (!lines.empty() && static_cast<int>(lines.size()) <= n) {
          if (fit > best_size) best = std::move(lines), best_size = fit;
          break;
        }
      }
    }
    if (!best.empty() && (best_size >= readable || &v == &variants.back())) {
      shown = std::move(best);
      size = best_size;
      break;
    }
    if (&v == &variants.back()) {  // a window too narrow for any: the last, cut
      std::string all;
      for (const std::string& item : v) all += (all.empty() ? "" : kFooterGap) + item;
      size = std::max(4.0, one_line);
      shown = {p.cut(all, size, false, avail)};
    }
  }
  const double line_h = p.ascent(size) + p.descent(size) + kFooterLead;
  const double top = b.y + (b.h - line_h * static_cast<double>(shown.size()) + kFooterLead) / 2;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const double base = top + line_h * static_cast<double>(i) + p.ascent(size);
    p.draw(shown[i], b.x + b.w / 2, base, size, kLabel, Align::kCentre, false, b, "footer");
  }
}

void draw_prompts(cairo_t* cr, const Layout& l, const Session& s, double prompt_y,
                  std::vector<DrawnText>* log) {
  const Game& game = s.game();
  if (panel_showing(s)) return;
  const bool waiting = game.waiting_for_launch() && s.person_playing();
  if (!game.game_over() && !waiting) return;
  Painter p(cr, log);
  const TableSpec& t = s.table();
  const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * prompt_y));
  const double size = font_px(l, 0.018, 10);
  // The band the renderer redraws for prompts: [c.y - 6 size, c.y + 2.5 size] over the field.
  const PixelBox band{l.field.x, c.y() - size * 6, l.field.w, size * 8.5};
  const double avail = l.field.w - 2 * size;
  // The lines are gathered, then drawn on a dark plate that covers them: they sit over the
  // table's own art (labels, lanes), which would otherwise run through them.
  struct PromptLine {
    std::string text;
    double y, size;
    Rgb colour;
    bool bold;
    double alpha;
  };
  std::vector<PromptLine> lines;
  auto line = [&](const std::string& text, double y, double sz, const Rgb& col, bool bold,
                  double alpha = 1.0) {
    const double w = p.width(text, sz, bold);
    if (w > avail) sz = std::max(kMinText, sz * avail / w);
    lines.push_back({p.cut(text, sz, bold, avail), y, sz, col, bold, alpha});
  };
  auto draw_all = [&] {
    if (lines.empty()) return;
    double x0 = c.x(), x1 = c.x(), y0 = lines[0].y, y1 = lines[0].y;
    for (const PromptLine& pl : lines) {
      const double w = p.width(pl.text, pl.size, pl.bold);
      x0 = std::min(x0, c.x() - w / 2);
      x1 = std::max(x1, c.x() + w / 2);
      y0 = std::min(y0, pl.y - p.ascent(pl.size));
      y1 = std::max(y1, pl.y + p.descent(pl.size));
    }
    const double pad = size * 0.5;
    x0 = std::max(band.x, x0 - pad);
    x1 = std::min(band.x + band.w, x1 + pad);
    y0 = std::max(band.y, y0 - pad);
    y1 = std::min(band.y + band.h, y1 + pad);
    cairo_save(cr);
    cairo_set_source_rgba(cr, 0.02, 0.03, 0.06, 0.72);
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_fill(cr);
    cairo_restore(cr);
    for (const PromptLine& pl : lines) {
      p.draw(pl.text, c.x(), pl.y, pl.size, pl.colour, Align::kCentre, pl.bold, band, "prompt",
             pl.alpha);
    }
  };
  if (game.game_over()) {
    line("GAME OVER", c.y() - size * 2.2, font_px(l, 0.04, 16), kAlert, true);
    line("score " + points(game.score()), c.y() - size * 0.6, size, kText, true);
    if (s.person_playing()) line("Space: play again", c.y() + size * 1.0, size, kLabel, false);
    draw_all();
    return;
  }
  const bool plunger = t.launcher.has_plunger();
  if (const Match* m = s.match()) {
    line("ball " + std::to_string(m->ball + 1) + " of " + std::to_string(m->balls) +
             ": your turn, then " + m->agent + "'s on the same ball",
         c.y() - size * 3.6, size * 0.85, kAccent, true);
    if (m->ball == 0) {  // two lines: one was cut short at the window's usual width
      line("you have the plunger and nudges;", c.y() - size * 2.35, size * 0.75, kLabel, false);
      line("agents launch at full strength, no nudges", c.y() - size * 1.35, size * 0.75, kLabel,
           false);
    }
  }
  const char* prompt = !plunger               ? "Space to launch"
                       : s.plunger_pull() > 0 ? "release Space to launch"
                                              : "hold Space, release to launch";
  line(prompt, c.y(), size, kText, true, 0.85);
  draw_all();
}

bool top_showing(const Session& s) {
  // After a person's game with a scores file, GAME OVER shows the table's top ten.
  return s.game().game_over() && s.person_playing() && s.keeps_scores() && !s.match() &&
         !s.entering_initials();
}

bool panel_showing(const Session& s) {
  if (s.entering_initials() || top_showing(s) || s.attract_scores()) return true;
  const Match* m = s.match();
  return m && (m->phase == Match::Phase::kResult || m->phase == Match::Phase::kFinal);
}

void draw_panels(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log) {
  if (!panel_showing(s)) return;
  Painter p(cr, log);
  const double size = font_px(l, 0.017, 9);
  if (s.entering_initials()) {
    draw_panel(p, l, initials_lines(s, size), "panel");
  } else if (s.attract_scores()) {
    std::vector<Line> lines = top_lines(s, size, "");
    lines.push_back({"press any key to play", size * 1.1, kText, true, {}});
    draw_panel(p, l, lines, "panel");
  } else if (top_showing(s)) {
    std::vector<Line> lines = top_lines(s, size, "GAME OVER");
    lines.insert(lines.begin() + 1,
                 Line{"score " + paint::grouped(s.game().score()), size * 1.2, kText, true, {}});
    lines.push_back({"Space: play again", size, kLabel, false, {}});
    draw_panel(p, l, lines, "panel");
  } else {
    draw_panel(p, l, versus_lines(s, size), "panel");
  }
}

void draw_pause(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log) {
  cairo_rectangle(cr, l.field.x, l.field.y, l.field.w, l.field.h);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
  cairo_fill(cr);
  if (s.help()) return;
  Painter p(cr, log);
  const TableSpec& t = s.table();
  const Vec2 c = l.to_px(Vec2(t.width / 2, t.height * 0.55));
  const double avail = l.field.w - 4;
  auto fit = [&](const std::string& text, double size, bool bold) {
    const double w = p.width(text, size, bold);
    return w > avail ? std::max(kMinText, size * avail / w) : size;
  };
  const double big = fit("PAUSED", font_px(l, 0.045, 18), true);
  const double small = fit("P to resume", font_px(l, 0.016, 9), false);
  // The second line's top clear of the first's descent, however small the window.
  const double y2 = c.y() + std::max(font_px(l, 0.03, 12), p.descent(big) + p.ascent(small) + 1);
  p.draw(p.cut("PAUSED", big, true, avail), c.x(), c.y(), big, kText, Align::kCentre, true, l.field,
         "pause");
  p.draw(p.cut("P to resume", small, false, avail), c.x(), y2, small, kLabel, Align::kCentre, false,
         l.field, "pause");
}

void draw_help(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log) {
  // Only the keys this table has: no plunger, Space launches; no nudge, no nudge line.
  const TableSpec& t = s.game().table();
  const std::vector<std::array<std::string, 2>> keys =
      help_lines(t.launcher.has_plunger(), t.nudge.enabled());
  Painter p(cr, log);
  std::string mode;
  if (s.replay()) mode = "a replay: Space restarts it";
  if (s.match()) mode = "versus: Space skips the agent's ball, then the next";
  const double n = static_cast<double>(keys.size()) + (mode.empty() ? 0 : 1);
  const double pw = std::min(l.field.w * 0.94, l.content.w - 4), ph = l.field.h * 0.9;
  const double px = l.field.x + (l.field.w - pw) / 2;
  double size = font_px(l, 0.0145, 9);
  // Fit the two columns across and the rows (title, keys, mode line) down; measured again at
  // the new size, since hinted widths do not scale exactly.
  double kw = 0, dw = 0, pad = 0, gap = 0;
  for (int pass = 0; pass < 8; ++pass) {
    kw = dw = 0;
    for (const auto& k : keys) {
      kw = std::max(kw, p.width(k[0], size, true));
      dw = std::max(dw, p.width(k[1], size, false));
    }
    pad = std::max(4.0, size * 0.9);
    gap = size * 0.9;
    const double rh = std::max(size * 1.55, p.ascent(size) + p.descent(size) + 0.5);
    const double across = (pw - 2 * pad - gap) / (kw + dw);
    const double down = ph / ((n + 2.6) * rh);
    const double k = std::min(across, down);
    if (k >= 1.0) break;
    size *= std::min(k, 0.98);
  }
  const double row = std::max(size * 1.55, p.ascent(size) + p.descent(size) + 0.5);
  const double height = row * (n + 2.6);
  const double py = l.field.y + (l.field.h - height) / 2;
  panel_box(cr, px, py, pw, height, std::min(size * 0.8, 10.0));
  const PixelBox inside{px + 1, py + 1, pw - 2, height - 2};
  double y = py + row * 1.3;
  p.draw("KEYS", px + pw / 2, y, size * 1.1, kAccent, Align::kCentre, true, inside, "help");
  y += row * 1.1;
  const double split = px + pad + kw;
  for (const auto& key : keys) {
    p.draw(key[0], split, y, size, kText, Align::kRight, true, inside, "help");
    p.draw(key[1], split + gap, y, size, kLabel, Align::kLeft, false, inside, "help");
    y += row;
  }
  if (!mode.empty()) {
    p.draw(p.cut(mode, size, false, pw - 2 * pad), px + pw / 2, y, size, kAccent, Align::kCentre,
           false, inside, "help");
  }
}

}  // namespace pinball::view::hud
