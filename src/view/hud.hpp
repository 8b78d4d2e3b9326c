// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The renderer's text furniture (private to src/view): the HUD strip, the key footer, the
// prompts, the F1 help panel and the panels of versus matches and initials entry. Each text
// is fitted to its box (smaller type, then fewer items, then cut with an ellipsis) and logged
// with its box, so tests can check that nothing runs into anything at any window size.
#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "pinball/view/draw_types.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view::hud {

// The HUD's strings for this frame (the HUD is redrawn only when they change).
HudText hud_text(const Session& s, const FrameStats& stats);
// The HUD strip's texts, fitted into l.hud.
void draw_hud(cairo_t* cr, const Layout& l, const HudText& h, const Session& s,
              std::vector<DrawnText>* log);
// Which footer the session's mode shows (the keys that do something now); the renderer
// rebuilds its static layer, which holds the footer, when it changes.
int footer_mode(const Session& s);
void draw_footer(cairo_t* cr, const Layout& l, int mode, std::vector<DrawnText>* log);
// The lasting prompts in the table's prompt band ("Space to launch", game over, whose turn),
// centred at prompt_y of the table's height (the renderer's damage boxes use the same band).
void draw_prompts(cairo_t* cr, const Layout& l, const Session& s, double prompt_y,
                  std::vector<DrawnText>* log);
// A panel covers the table (versus results, initials entry): frames are then drawn whole.
bool panel_showing(const Session& s);
void draw_panels(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log);
// The pause veil over the table, and "PAUSED / P to resume" on it unless the help panel,
// which says the game waits, is shown over it (the words would show through the panel).
void draw_pause(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log);
// The F1 help panel: every key, fitted inside its border.
void draw_help(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log);

// The game's progress (hud_progress.cpp): the HUD's progress line (the mode running, its
// hits / count and seconds left, what is lit; the match number at game over), empty when there
// is none, and the big callout an event of progress makes (LOCK LIT, MULTIBALL, ...).
std::string progress_line(const Session& s);
struct Callout {
  std::string text;
  double seconds = 0;  // how long it stays up (wall s)
};
std::optional<Callout> progress_callout(const Event& e, const Game& g, const TableSpec& t);

}  // namespace pinball::view::hud
