// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The keys, in one table: what each key does, the F1 help's line for it, how the key footer
// names it and what the apron card says of it. The window looks actions up here (action_for),
// the HUD draws its footers (footer_variants) and the help panel (help_lines) from here, and
// the table art its apron card's keys (apron_lines); nothing else names a key. No
// X11: keys are X11 keysym numbers written as plain constants (x11_window.cpp checks them
// against <X11/keysym.h>).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pinball::view {

// What a key does (KeyInput carries it out on the Session).
enum class KeyAction : std::uint8_t {
  kNone,
  kLeft,
  kRight,
  kLaunch,
  kNudgeLeft,
  kNudgeRight,
  kNudgeUp,
  kPause,
  kNewGame,
  kNextTable,
  kNextPlayer,
  kFaster,
  kSlower,
  kOverlay,
  kHelp,
  kMute,
  kVersus,
  kQuit,
  // While the initials of a new high game are typed (letters type themselves):
  kInitialsErase,
  kInitialsDone,
  kInitialsNone,
  // ... and as on a real machine: the flippers step the letter, the launch key takes it.
  kInitialsPrev,
  kInitialsNext,
  kInitialsTake,
};

// X11 keysyms (X11/keysymdef.h) of the keys bound: a Latin-1 key's is its character.
namespace keysym {
inline constexpr std::uint32_t kSpace = 0x20, kPlus = 0x2b, kMinus = 0x2d, kPeriod = 0x2e,
                               kSlash = 0x2f, kEqual = 0x3d, kQuestion = 0x3f, kUnderscore = 0x5f,
                               kA = 0x61, kH = 0x68, kM = 0x6d, kN = 0x6e, kP = 0x70, kT = 0x74,
                               kV = 0x76, kX = 0x78, kZ = 0x7a;
inline constexpr std::uint32_t kBackSpace = 0xff08, kReturn = 0xff0d, kEscape = 0xff1b,
                               kUp = 0xff52, kKpEnter = 0xff8d, kKpAdd = 0xffab,
                               kKpSubtract = 0xffad, kF1 = 0xffbe, kShiftL = 0xffe1,
                               kShiftR = 0xffe2;
}  // namespace keysym

// When a binding is offered in the footer and the help: the keys work regardless.
enum class KeyOffer : std::uint8_t {
  kAlways,
  kPlunger,    // on a table with a plunger ([launcher].min_speed below speed)
  kNoPlunger,  // on a table whose launcher fires at once
  kNudge,      // on a table with a nudge ([nudge].speed > 0)
  kInitials,   // while initials are typed (their footer; not in the help)
};

struct KeyBinding {
  KeyAction action = KeyAction::kNone;
  std::array<std::uint32_t, 3> keys{};  // keysyms (0: none)
  char typed = 0;  // a character that means it however the layout types it ("+"), or 0
  KeyOffer offer = KeyOffer::kAlways;
  // The F1 help's line: the keys, and what they do. Null: the binding has no line of its own
  // (the line of the binding above says it: "+ / -", "X / . / Up"), or none (initials).
  const char* help_keys = nullptr;
  const char* help = nullptr;
  // The footer's item: the key as the footer names it and what it does ("P" "pause"), and the
  // item in the widest footer where that says more ("hold Space plunger"). A null `footer`:
  // named with the binding above ("Z and / flippers" names both flippers), or never.
  const char* footer_key = nullptr;
  const char* footer = nullptr;
  const char* footer_long = nullptr;
  // The line the table's apron card prints for it, in capitals ("HOLD SPACE: PLUNGE"), or null.
  const char* apron = nullptr;
};

// Every binding, in the F1 help's order.
std::span<const KeyBinding> key_bindings();

// The action of a key: by keysym, else by the character it types; kNone if unbound. While
// initials are typed only the initials' bindings count (`initials`), and only those then.
KeyAction action_for(std::uint32_t keysym, const std::string& text, bool initials = false);

// The footers: which keys work now, by the session's mode (hud::footer_mode).
enum class KeyFooter : std::uint8_t {
  kInitials = 1,  // typing the initials of a high game
  kReplay,        // a replay is shown
  kVersusPerson,  // versus: the person's ball
  kVersusAgent,   // versus: the agent's ball
  kVersusResult,  // versus: a ball's two scores
  kVersusFinal,   // versus: the match is over
  kPerson,        // a person plays
  kWatch,         // an agent plays
  kAttract,       // the attract mode's demo
};

// The footer of `mode` on a table with (or without) a plunger and a nudge, longest first (the
// HUD shows the first that fits): its items joined by four spaces in the first, by three in
// the shorter ones.
std::vector<std::string> footer_variants(KeyFooter mode, bool plunger, bool nudge);
// The same variants as their items, each a key and what it does ("P pause"): the HUD wraps
// them onto the footer's two lines.
std::vector<std::vector<std::string>> footer_item_variants(KeyFooter mode, bool plunger,
                                                           bool nudge);

// The F1 help's lines (keys, what they do) on a table with (or without) a plunger and a nudge.
std::vector<std::array<std::string, 2>> help_lines(bool plunger, bool nudge);

// The apron card's lines on a table with (or without) a plunger and a nudge, in the table's order.
std::vector<std::string> apron_lines(bool plunger, bool nudge);

}  // namespace pinball::view
