// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/key_bindings.hpp"

namespace pinball::view {

namespace {

using A = KeyAction;
using O = KeyOffer;
namespace k = keysym;

// The table. The F1 help lists the lines in this order; a key's action is the first binding's
// that holds its keysym (the same key is only ever bound to one action).
constexpr KeyBinding kBindings[] = {
    {.action = A::kLeft,
     .keys = {k::kShiftL, k::kZ},
     .help_keys = "Left Shift / Z",
     .help = "left flipper (hold)",
     .footer_key = "Z and /",
     .footer = "flippers"},
    {.action = A::kRight,
     .keys = {k::kShiftR, k::kSlash},
     .help_keys = "Right Shift / slash",
     .help = "right flipper (hold)"},
    {.action = A::kLaunch,
     .keys = {k::kSpace},
     .offer = O::kPlunger,
     .help_keys = "Space (hold)",
     .help = "plunger: pull, release to launch",
     .footer_key = "Space",
     .footer = "plunger",
     .footer_long = "hold Space to launch",
     .apron = "HOLD SPACE: PLUNGE"},
    {.action = A::kLaunch,
     .keys = {k::kReturn, k::kKpEnter},
     .offer = O::kPlunger,
     .help_keys = "Enter",
     .help = "launch, as Space"},
    {.action = A::kLaunch,
     .keys = {k::kSpace, k::kReturn, k::kKpEnter},
     .offer = O::kNoPlunger,
     .help_keys = "Space / Enter",
     .help = "launch the ball",
     .footer_key = "Space",
     .footer = "launch"},
    {.action = A::kNudgeLeft,
     .keys = {k::kX},
     .offer = O::kNudge,
     .help_keys = "X / . / Up",
     .help = "nudge: push the ball right, left, up (too many: tilt)",
     .footer_key = "X . Up",
     .footer = "nudge",
     .footer_long = "X, period, Up: nudge",
     .apron = "NUDGE  X  .  UP"},
    {.action = A::kNudgeRight, .keys = {k::kPeriod}, .offer = O::kNudge},
    {.action = A::kNudgeUp, .keys = {k::kUp}, .offer = O::kNudge},
    {.action = A::kPause,
     .keys = {k::kP},
     .help_keys = "P",
     .help = "pause / resume",
     .footer_key = "P",
     .footer = "pause"},
    {.action = A::kNewGame,
     .keys = {k::kN},
     .help_keys = "N",
     .help = "new game (in versus: a new match)"},
    {.action = A::kVersus,
     .keys = {k::kV},
     .help_keys = "V",
     .help = "versus: you and an agent, same balls",
     .footer_key = "V",
     .footer = "versus"},
    {.action = A::kNextTable, .keys = {k::kT}, .help_keys = "T", .help = "next table"},
    {.action = A::kNextPlayer,
     .keys = {k::kA},
     .help_keys = "A",
     .help = "next player: you, then each agent (twice in a game)",
     .footer_key = "A",
     .footer = "player"},
    {.action = A::kFaster,
     .keys = {k::kPlus, k::kEqual, k::kKpAdd},
     .typed = '+',
     .help_keys = "+ / -",
     .help = "speed 1/4x .. 64x (not 1x: no high score)",
     .footer_key = "+ -",
     .footer = "speed"},
    {.action = A::kSlower, .keys = {k::kMinus, k::kUnderscore, k::kKpSubtract}, .typed = '-'},
    {.action = A::kOverlay,
     .keys = {k::kH},
     .help_keys = "H",
     .help = "overlay: control region, decisions",
     .footer_key = "H",
     .footer = "overlay"},
    {.action = A::kMute,
     .keys = {k::kM},
     .help_keys = "M",
     .help = "sound off / on",
     .footer_key = "M",
     .footer = "sound"},
    {.action = A::kHelp,
     .keys = {k::kF1, k::kQuestion},
     .typed = '?',
     .help_keys = "F1 / ?",
     .help = "this help (it pauses the game)",
     .footer_key = "F1",
     .footer = "help"},
    {.action = A::kQuit,
     .keys = {k::kEscape},
     .help_keys = "Esc",
     .help = "quit (closes this help first)",
     .footer_key = "Esc",
     .footer = "quit"},
    {.action = A::kInitialsPrev,
     .keys = {k::kShiftL, k::kZ},
     .offer = O::kInitials,
     .footer_key = "Z and /",
     .footer = "letter"},
    {.action = A::kInitialsNext,
     .keys = {k::kShiftR, k::kSlash},
     .offer = O::kInitials,
     .footer_key = "/"},
    {.action = A::kInitialsTake,
     .keys = {k::kSpace},
     .offer = O::kInitials,
     .footer_key = "Space",
     .footer = "take it"},
    {.action = A::kInitialsErase,
     .keys = {k::kBackSpace},
     .offer = O::kInitials,
     .footer_key = "Backspace",
     .footer = ""},
    {.action = A::kInitialsDone,
     .keys = {k::kReturn, k::kKpEnter},
     .offer = O::kInitials,
     .footer_key = "Enter",
     .footer = "done"},
    {.action = A::kInitialsNone,
     .keys = {k::kEscape},
     .offer = O::kInitials,
     .footer_key = "Esc",
     .footer = "none"},
};

bool offered(KeyOffer o, bool plunger, bool nudge) {
  switch (o) {
    case O::kPlunger:
      return plunger;
    case O::kNoPlunger:
      return !plunger;
    case O::kNudge:
      return nudge;
    case O::kAlways:
    case O::kInitials:
      break;
  }
  return true;
}

// A footer item: a binding's key and what it does in this mode (`does`; null: the binding's
// own words), or a text of its own (`text`).
struct Item {
  KeyAction action = A::kNone;
  const char* does = nullptr;
  const char* text = nullptr;
};
using Variant = std::vector<Item>;

Item words(const char* text) {
  return Item{A::kNone, nullptr, text};
}

// The footers' items, longest variant first.
std::vector<Variant> footer_items(KeyFooter mode) {
  const Item help{A::kHelp}, quit{A::kQuit}, speed{A::kFaster}, pause{A::kPause};
  switch (mode) {
    case KeyFooter::kInitials:
      return {{{A::kInitialsPrev},
               {A::kInitialsTake},
               words("or type them"),
               {A::kInitialsErase},
               {A::kInitialsDone},
               {A::kInitialsNone}},
              {{A::kInitialsPrev}, {A::kInitialsTake}, {A::kInitialsDone}},
              {{A::kInitialsDone, ""}}};
    case KeyFooter::kReplay:
      return {{{A::kLaunch, "restart"}, speed, pause, help, quit},
              {{A::kLaunch, "restart"}, quit},
              {quit}};
    case KeyFooter::kVersusPerson:
    case KeyFooter::kPerson: {
      Variant widest{{A::kLeft}, {A::kLaunch}, {A::kNudgeLeft}, pause};
      if (mode == KeyFooter::kVersusPerson) {
        widest.push_back({A::kVersus, "leave versus"});
      } else {
        widest.insert(widest.end(), {{A::kVersus}, {A::kNextPlayer}});
      }
      widest.insert(widest.end(), {help, quit});
      return {widest, {{A::kLeft}, {A::kLaunch}, {A::kNudgeLeft}, help}, {help, quit}};
    }
    case KeyFooter::kVersusAgent:
      return {{{A::kLaunch, "skip the agent's ball"},
               speed,
               pause,
               {A::kVersus, "leave versus"},
               help,
               quit},
              {{A::kLaunch, "skip"}, speed, help},
              {help, quit}};
    case KeyFooter::kVersusResult:
      return {{{A::kLaunch, "next ball"}, {A::kVersus, "leave versus"}, help, quit},
              {{A::kLaunch, "next ball"}, quit},
              {quit}};
    case KeyFooter::kVersusFinal:
      return {{{A::kLaunch, "new match"}, {A::kVersus, "free play"}, help, quit},
              {{A::kLaunch, "new match"}, quit},
              {quit}};
    case KeyFooter::kAttract:
      return {{words("DEMO: press any key to play")}, {words("any key: play")}};
    case KeyFooter::kWatch:
      break;
  }
  return {{{A::kNextPlayer}, speed, {A::kOverlay}, pause, {A::kVersus}, {A::kMute}, help, quit},
          {{A::kNextPlayer}, speed, help, quit},
          {help, quit}};
}

// The item's text on this table; empty when its binding is not offered there.
std::string item_text(const Item& item, bool widest, bool plunger, bool nudge) {
  if (item.text) return item.text;
  for (const KeyBinding& b : kBindings) {
    if (b.action != item.action || !b.footer || !offered(b.offer, plunger, nudge)) continue;
    if (!item.does && widest && b.footer_long) return b.footer_long;
    const std::string does = item.does ? item.does : b.footer;
    return does.empty() ? std::string(b.footer_key) : std::string(b.footer_key) + " " + does;
  }
  return "";
}

}  // namespace

std::span<const KeyBinding> key_bindings() {
  return kBindings;
}

KeyAction action_for(std::uint32_t sym, const std::string& text, bool initials) {
  for (const KeyBinding& b : kBindings) {
    if ((b.offer == O::kInitials) != initials) continue;
    for (const std::uint32_t key : b.keys) {
      if (key != 0 && key == sym) return b.action;
    }
  }
  for (const KeyBinding& b : kBindings) {
    if ((b.offer == O::kInitials) != initials) continue;
    if (b.typed != 0 && text.size() == 1 && text[0] == b.typed) return b.action;
  }
  return A::kNone;
}

std::vector<std::vector<std::string>> footer_item_variants(KeyFooter mode, bool plunger,
                                                           bool nudge) {
  std::vector<std::vector<std::string>> out;
  for (const Variant& v : footer_items(mode)) {
    const bool widest = out.empty();
    std::vector<std::string> items;
    for (const Item& item : v) {
      std::string t = item_text(item, widest, plunger, nudge);
      if (!t.empty()) items.push_back(std::move(t));
    }
    out.push_back(std::move(items));
  }
  return out;
}

std::vector<std::string> footer_variants(KeyFooter mode, bool plunger, bool nudge) {
  std::vector<std::string> out;
  for (const std::vector<std::string>& items : footer_item_variants(mode, plunger, nudge)) {
    const bool widest = out.empty();
    std::string line;
    for (const std::string& t : items) {
      if (!line.empty()) line += widest ? "    " : "   ";
      line += t;
    }
    out.push_back(line);
  }
  return out;
}

std::vector<std::array<std::string, 2>> help_lines(bool plunger, bool nudge) {
  std::vector<std::array<std::string, 2>> out;
  for (const KeyBinding& b : kBindings) {
    if (b.help_keys && b.offer != O::kInitials && offered(b.offer, plunger, nudge)) {
      out.push_back({b.help_keys, b.help});
    }
  }
  return out;
}

std::vector<std::string> apron_lines(bool plunger, bool nudge) {
  std::vector<std::string> out;
  for (const KeyBinding& b : kBindings) {
    if (b.apron && offered(b.offer, plunger, nudge)) out.emplace_back(b.apron);
  }
  return out;
}

}  // namespace pinball::view
