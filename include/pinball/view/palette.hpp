// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The view's colours, in one place: the renderer's plain drawing, the HUD's texts and panels
// and the playfield art of the tables with toys (table_art.cpp) take theirs from here. Public,
// so tests can look for things by colour.

namespace pinball::view {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

inline constexpr Rgb kFlipperColour{1.0, 0.54, 0.24};    // solid fill of the flippers
inline constexpr Rgb kFieldTop{0.086, 0.133, 0.239};     // playfield gradient, top ...
inline constexpr Rgb kFieldBottom{0.047, 0.078, 0.149};  // ... and bottom

namespace palette {

// Texts (the HUD, footer, prompts, panels, messages).
inline constexpr Rgb kText{0.91, 0.93, 0.99};
inline constexpr Rgb kLabel{0.5, 0.56, 0.7};
inline constexpr Rgb kAccent{1.0, 0.85, 0.3};
inline constexpr Rgb kAlert{1.0, 0.38, 0.33};
inline constexpr Rgb kAgent{0.5, 0.84, 1.0};  // an agent's name and score; panels' borders
inline constexpr Rgb kLit{0.45, 1.0, 0.55};   // a win; a bonus group member struck
// The window round the table and the HUD strip's and footer's backgrounds.
inline constexpr Rgb kLetterbox{0.02, 0.027, 0.047};
inline constexpr Rgb kHudBg{0.043, 0.063, 0.125};
// The paper's tables (the renderer's plain drawing).
inline constexpr Rgb kWall{0.66, 0.76, 0.91};
inline constexpr Rgb kGuard = kAgent;  // guard arcs
inline constexpr Rgb kGate{0.39, 0.9, 0.75};
inline constexpr Rgb kTarget{1.0, 0.36, 0.66};
inline constexpr Rgb kTargetDark{0.64, 0.1, 0.36};
inline constexpr Rgb kPost{0.54, 0.58, 0.66};
inline constexpr Rgb kDrain{1.0, 0.3, 0.3};
inline constexpr Rgb kOverlay{1.0, 0.62, 0.2};  // the H overlay's control region and texts
// The playfield art (table_art.cpp).
inline constexpr Rgb kFieldHigh{0.13, 0.10, 0.33};  // playfield paint, top ...
inline constexpr Rgb kFieldLow{0.035, 0.05, 0.15};  // ... and bottom
inline constexpr Rgb kNebula{0.78, 0.16, 0.58};     // the glow round the bumpers
inline constexpr Rgb kLaneTeal{0.10, 0.62, 0.72};   // top-lane strips
inline constexpr Rgb kCabinet{0.035, 0.03, 0.055};  // outside the playfield
inline constexpr Rgb kRail{0.66, 0.70, 0.78};       // chrome
inline constexpr Rgb kRubber{0.07, 0.07, 0.09};
inline constexpr Rgb kSlingLow{0.86, 0.12, 0.22}, kSlingHigh{1.0, 0.56, 0.16};
inline constexpr Rgb kBumperCap{0.93, 0.16, 0.28}, kBumperSkirt{0.98, 0.78, 0.12};
inline constexpr Rgb kDropFace{1.0, 0.80, 0.16};
inline constexpr Rgb kAmber{1.0, 0.72, 0.16};  // lane letters, drop numbers
inline constexpr Rgb kSkill{0.25, 1.0, 0.45};
inline constexpr Rgb kApron{0.11, 0.12, 0.19}, kApronRim{0.55, 0.58, 0.68};
inline constexpr Rgb kInk{0.93, 0.94, 1.0};

}  // namespace palette
}  // namespace pinball::view
