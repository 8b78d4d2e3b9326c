// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/view/key_input.hpp"

#include <cctype>

namespace pinball::view {

bool KeyInput::held(unsigned code) const {
  for (const auto& [c, a] : held_) {
    if (c == code) return true;
  }
  return false;
}

bool KeyInput::side_held(KeyAction side) const {
  for (const auto& [code, act] : held_) {
    if (act == side) return true;
  }
  return false;
}

KeyInput::Effect KeyInput::press(const KeyEvent& key) {
  if (held(key.code)) return Effect::kNone;  // autorepeat (detectable): the key is already down
  if (s_.any_key()) {
    // It left the attract mode for a new game: it does nothing more, nor does its release.
    held_.insert({key.code, KeyAction::kNone});
    return Effect::kActed;
  }
  if (s_.entering_initials()) {
    initials(key);
    held_.insert({key.code, KeyAction::kNone});
    return Effect::kRedraw;
  }
  KeyAction a = action_for(key.base, "");
  // "?" is Shift+slash on many layouts: a flipper chord during play, help otherwise.
  if (key.text == "?" && !s_.game().ball_in_play()) a = KeyAction::kHelp;
  if (a == KeyAction::kNone) a = action_for(key.sym, key.text);
  held_.insert({key.code, a});
  act(a);
  return Effect::kActed;
}

// A key while the initials of a new high game are typed: letters, Backspace, Enter; Esc
// leaves them out.
void KeyInput::initials(const KeyEvent& key) {
  switch (action_for(key.base, "", true)) {
    case KeyAction::kInitialsErase:
      s_.initials_backspace();
      return;
    case KeyAction::kInitialsDone:
      s_.initials_done(true);
      return;
    case KeyAction::kInitialsNone:
      s_.initials_done(false);
      return;
    case KeyAction::kInitialsPrev:
      s_.initials_cycle(-1);
      return;
    case KeyAction::kInitialsNext:
      s_.initials_cycle(1);
      return;
    case KeyAction::kInitialsTake:
      s_.initials_take();
      return;
    default:
      break;
  }
  if (key.text.size() == 1 && std::isalpha(static_cast<unsigned char>(key.text[0]))) {
    s_.initials_key(key.text[0]);
  } else if (key.base >= keysym::kA && key.base <= keysym::kZ) {
    s_.initials_key(static_cast<char>('a' + (key.base - keysym::kA)));
  }
}

void KeyInput::act(KeyAction a) {
  switch (a) {
    case KeyAction::kLeft:
      s_.flipper_key(kLeft, true);
      break;
    case KeyAction::kRight:
      s_.flipper_key(kRight, true);
      break;
    case KeyAction::kLaunch:
      s_.launch_key();
      break;
    case KeyAction::kNudgeLeft:
      s_.nudge_key(0);
      break;
    case KeyAction::kNudgeRight:
      s_.nudge_key(1);
      break;
    case KeyAction::kNudgeUp:
      s_.nudge_key(2);
      break;
    case KeyAction::kPause:
      s_.toggle_pause();
      break;
    case KeyAction::kNewGame:
      s_.new_game();
      break;
    case KeyAction::kNextTable:
      s_.next_table();
      break;
    case KeyAction::kNextPlayer:
      s_.next_player();
      break;
    case KeyAction::kFaster:
      s_.faster();
      break;
    case KeyAction::kSlower:
      s_.slower();
      break;
    case KeyAction::kOverlay:
      s_.toggle_overlay();
      break;
    case KeyAction::kHelp:
      s_.toggle_help();
      break;
    case KeyAction::kMute:
      s_.toggle_mute();
      break;
    case KeyAction::kVersus:
      s_.toggle_versus();
      break;
    case KeyAction::kQuit:
      s_.quit_key();
      break;
    default:  // kNone, and the initials' keys (handled by initials())
      break;
  }
}

bool KeyInput::release(unsigned code) {
  KeyAction released = KeyAction::kNone;
  for (auto it = held_.begin(); it != held_.end();) {
    if (it->first == code) {
      released = it->second;
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  bool changed = false;
  if (released == KeyAction::kLaunch && !side_held(KeyAction::kLaunch)) {
    s_.launch_release();
    changed = true;
  }
  if (released == KeyAction::kLeft && !side_held(KeyAction::kLeft)) {
    s_.flipper_key(kLeft, false);
    changed = true;
  }
  if (released == KeyAction::kRight && !side_held(KeyAction::kRight)) {
    s_.flipper_key(kRight, false);
    changed = true;
  }
  return changed;
}

void KeyInput::focus_lost() {
  held_.clear();
  s_.focus_lost();
}

}  // namespace pinball::view
