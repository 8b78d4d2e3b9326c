// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The small types the renderer's parts share (renderer.hpp, and inside src/view the HUD, the
// cairo helpers and the playfield art): frame statistics, whole-pixel boxes, the HUD's strings
// and the log of the texts drawn.
#include <string>

#include "pinball/view/layout.hpp"

namespace pinball::view {

// Measured by the window loop and shown in the HUD.
struct FrameStats {
  double fps = 0;       // frames drawn per wall second (recent)
  double sim_rate = 0;  // simulated seconds per wall second (recent), 0 if unknown
};

// A rectangle of whole pixels.
struct IntBox {
  int x = 0, y = 0, w = 0, h = 0;
};

// The HUD's strings; the HUD is redrawn only when they change. Row 1: score (big), ball,
// high (the high game, or the versus opponent's total); row 2: who, a note (alert first,
// then slow, then best ball), right (table, speed, frame rate).
struct HudText {
  std::string score, ball, high, who, right, slow, best, alert;
  std::string progress;  // the game's progress (hud_progress.cpp), in place of `best`
  bool versus = false;   // high is the opponent's total (drawn as a score, in its colour)
  bool agent = false;    // an agent plays (who in the agents' colour)
  bool operator==(const HudText&) const = default;
};

// A text the last draw() put in the HUD, the footer, a prompt or a panel: what, where it went
// (its advance width times the font's ascent + descent) and the box it must stay inside.
struct DrawnText {
  std::string text;
  PixelBox box, within;
  std::string where;  // "hud", "footer", "prompt", "panel", "help"
  double size = 0;    // the type's size, pixels (cairo's font size)
};

}  // namespace pinball::view
