// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The keyboard's side of a session, without a display: key presses and releases, as the window
// reads them, become the Session's inputs through the key table (key_bindings.hpp). It keeps
// which keys are down, so a held key's autorepeat is one press and a flipper (or the plunger)
// is let go only when the last key holding it comes up. The X11 window translates its key
// events into KeyEvents; tests drive a session with them directly.
#include <cstdint>
#include <set>
#include <string>
#include <utility>

#include "pinball/view/key_bindings.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

// A key as the window saw it: the physical key (its release finds its press by it), the
// keysym with no modifiers (the key's own), the one the modifiers held give, and the text it
// types ("?" for Shift+slash on many layouts; may be empty).
struct KeyEvent {
  unsigned code = 0;
  std::uint32_t base = 0;
  std::uint32_t sym = 0;
  std::string text;
};

class KeyInput {
 public:
  explicit KeyInput(Session& s) : s_(s) {}

  // What a press asks of the window.
  enum class Effect : std::uint8_t {
    kNone,    // nothing (the autorepeat of a key held down)
    kRedraw,  // draw again (a letter of the initials)
    kActed,   // draw again; the title and the sound may have changed
  };
  Effect press(const KeyEvent& key);
  // A key came up; true if the picture changes (a flipper or the plunger let go).
  bool release(unsigned code);
  // Whether the physical key is down (its presses since are autorepeat).
  bool held(unsigned code) const;
  // The window lost the keyboard: no release will come, so every key counts as up; the session
  // lets its flippers go (and pauses a person's game).
  void focus_lost();

 private:
  void initials(const KeyEvent& key);
  void act(KeyAction a);
  bool side_held(KeyAction a) const;

  Session& s_;
  std::set<std::pair<unsigned, KeyAction>> held_;
};

}  // namespace pinball::view
