// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The key table (key_bindings.hpp) and the key handler (key_input.hpp) without a window: every
// action has a key and a help line, the footers and the F1 help drawn are the table's, and key
// presses and releases reach the session as the window hands them over.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/view/key_bindings.hpp"
#include "pinball/view/key_input.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace keys_testing {

using testing_support::shipped;

// Every action a key can have: what people do in play (the F1 help lists them all) and the
// initials' keys.
const std::vector<KeyAction> kPlayActions = {
    KeyAction::kLeft,       KeyAction::kRight,      KeyAction::kLaunch, KeyAction::kNudgeLeft,
    KeyAction::kNudgeRight, KeyAction::kNudgeUp,    KeyAction::kPause,  KeyAction::kNewGame,
    KeyAction::kNextTable,  KeyAction::kNextPlayer, KeyAction::kFaster, KeyAction::kSlower,
    KeyAction::kOverlay,    KeyAction::kHelp,       KeyAction::kMute,   KeyAction::kVersus,
    KeyAction::kQuit};
const std::vector<KeyAction> kInitialsActions = {
    KeyAction::kInitialsErase, KeyAction::kInitialsDone, KeyAction::kInitialsNone,
    KeyAction::kInitialsPrev,  KeyAction::kInitialsNext, KeyAction::kInitialsTake};

bool has_key(const KeyBinding& b) {
  for (const std::uint32_t k : b.keys) {
    if (k != 0) return true;
  }
  return false;
}

TEST(KeyTable, EveryActionHasAKeyAndAHelpLine) {
  for (const KeyAction a : kPlayActions) {
    bool key = false;
    // The help line that says it: its own, or the one of the binding above it that it shares.
    const KeyBinding* line = nullptr;
    const KeyBinding* above = nullptr;
    for (const KeyBinding& b : key_bindings()) {
      if (b.help_keys) above = &b;
      if (b.action != a) continue;
      key = key || has_key(b);
      if (!line) line = b.help_keys ? &b : above;
    }
    EXPECT_TRUE(key) << "action " << static_cast<int>(a) << " has no key";
    ASSERT_NE(line, nullptr) << "action " << static_cast<int>(a) << " has no help line";
    // The help of a table with a plunger and a nudge, or of one with neither, shows that line.
    bool shown = false;
    for (const bool full : {true, false}) {
      for (const auto& [keys, text] : help_lines(full, full)) {
        shown = shown || (keys == line->help_keys && text == line->help);
      }
    }
    EXPECT_TRUE(shown) << line->help_keys;
  }
  // The initials' keys have a key and are named in the initials' footer.
  const std::string footer = footer_variants(KeyFooter::kInitials, true, true)[0];
  for (const KeyAction a : kInitialsActions) {
    bool key = false;
    for (const KeyBinding& b : key_bindings()) {
      if (b.action != a) continue;
      key = key || has_key(b);
      EXPECT_NE(footer.find(b.footer_key), std::string::npos) << b.footer_key << ": " << footer;
    }
    EXPECT_TRUE(key) << "initials action " << static_cast<int>(a);
  }
}

TEST(KeyTable, EachKeyLeadsToItsBindingsAction) {
  for (const KeyBinding& b : key_bindings()) {
    const bool initials = b.offer == KeyOffer::kInitials;
    for (const std::uint32_t k : b.keys) {
      if (k == 0) continue;
      EXPECT_EQ(action_for(k, "", initials), b.action) << "keysym " << std::hex << k;
      EXPECT_NE(action_for(k, "", !initials), b.action)
          << "keysym " << std::hex << k << " does the same in the other mode";
    }
    if (b.typed != 0) {
      EXPECT_EQ(action_for(0, std::string(1, b.typed)), b.action) << b.typed;
    }
  }
  EXPECT_EQ(action_for(keysym::kZ, ""), KeyAction::kLeft);
  EXPECT_EQ(action_for(keysym::kReturn, ""), KeyAction::kLaunch);
  EXPECT_EQ(action_for(keysym::kReturn, "", true), KeyAction::kInitialsDone);
  EXPECT_EQ(action_for(0x71 /* q */, "q"), KeyAction::kNone) << "an unbound key does nothing";
  EXPECT_EQ(action_for(0, "+"), KeyAction::kFaster) << "+ typed on any layout";
}

// The apron card's key lines come from the table: each names its binding's keys (as the footer
// names them, in capitals), only on a table that has what they work.
TEST(KeyTable, TheApronCardNamesTheKeysOfItsBindings) {
  EXPECT_EQ(apron_lines(true, true),
            (std::vector<std::string>{"HOLD SPACE: PLUNGE", "NUDGE  X  .  UP"}));
  EXPECT_EQ(apron_lines(true, false), std::vector<std::string>{"HOLD SPACE: PLUNGE"});
  EXPECT_EQ(apron_lines(false, true), std::vector<std::string>{"NUDGE  X  .  UP"});
  EXPECT_TRUE(apron_lines(false, false).empty());
  auto squeezed_upper = [](std::string s) {
    std::erase(s, ' ');
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
  };
  int named = 0;
  for (const KeyBinding& b : key_bindings()) {
    if (!b.apron) continue;
    ASSERT_NE(b.footer_key, nullptr) << b.apron;
    EXPECT_NE(squeezed_upper(b.apron).find(squeezed_upper(b.footer_key)), std::string::npos)
        << b.apron << " does not name " << b.footer_key;
    ++named;
  }
  EXPECT_EQ(named, 2);
}

// The footers word for word, in plain words (issue 29: no "Z ⇧ flippers ⇧ /"; a change to a
// key or its words shows here, and in what people read).
TEST(KeyTable, TheFootersSayWhatTheySay) {
  struct Expected {
    KeyFooter mode;
    bool plunger, nudge;
    std::vector<std::string> variants;
  };
  const Expected kExpected[] = {
      {KeyFooter::kPerson,
       true,
       true,
       {"Z and / flippers    hold Space to launch    X, period, Up: nudge    "
        "P pause    V versus    A player    F1 help    Esc quit",
        "Z and / flippers   Space plunger   X . Up nudge   F1 help", "F1 help   Esc quit"}},
      {KeyFooter::kPerson,
       false,
       false,
       {"Z and / flippers    Space launch    P pause    V versus    A player    F1 help    "
        "Esc quit",
        "Z and / flippers   Space launch   F1 help", "F1 help   Esc quit"}},
      {KeyFooter::kVersusPerson,
       true,
       true,
       {"Z and / flippers    hold Space to launch    X, period, Up: nudge    "
        "P pause    V leave versus    F1 help    Esc quit",
        "Z and / flippers   Space plunger   X . Up nudge   F1 help", "F1 help   Esc quit"}},
      {KeyFooter::kInitials,
       true,
       true,
       {"Z and / letter    Space take it    or type them    Backspace    Enter done    Esc none",
        "Z and / letter   Space take it   Enter done", "Enter"}},
      {KeyFooter::kReplay,
       true,
       true,
       {"Space restart    + - speed    P pause    F1 help    Esc quit", "Space restart   Esc quit",
        "Esc quit"}},
      {KeyFooter::kVersusAgent,
       true,
       true,
       {"Space skip the agent's ball    + - speed    P pause    V leave versus    F1 help"
        "    Esc quit",
        "Space skip   + - speed   F1 help", "F1 help   Esc quit"}},
      {KeyFooter::kVersusResult,
       false,
       false,
       {"Space next ball    V leave versus    F1 help    Esc quit", "Space next ball   Esc quit",
        "Esc quit"}},
      {KeyFooter::kVersusFinal,
       true,
       true,
       {"Space new match    V free play    F1 help    Esc quit", "Space new match   Esc quit",
        "Esc quit"}},
      {KeyFooter::kWatch,
       true,
       true,
       {"A player    + - speed    H overlay    P pause    V versus    M sound    F1 help    "
        "Esc quit",
        "A player   + - speed   F1 help   Esc quit", "F1 help   Esc quit"}},
  };
  for (const Expected& e : kExpected) {
    EXPECT_EQ(footer_variants(e.mode, e.plunger, e.nudge), e.variants)
        << "footer " << static_cast<int>(e.mode) << ", plunger " << e.plunger << ", nudge "
        << e.nudge;
  }
  // The help's lines as they were, on the people's table (plunger, nudge) and a paper one.
  const auto full = help_lines(true, true), plain = help_lines(false, false);
  ASSERT_EQ(full.size(), 15u);
  EXPECT_EQ(full[2][0], "Space (hold)");
  EXPECT_EQ(full[3][1], "launch, as Space");
  EXPECT_EQ(full[4][0], "X / . / Up");
  EXPECT_EQ(full[14][1], "quit (closes this help first)");
  ASSERT_EQ(plain.size(), 13u);
  EXPECT_EQ(plain[2][0], "Space / Enter");
  EXPECT_EQ(plain[2][1], "launch the ball");
  EXPECT_EQ(plain[3][0], "P");
}

SessionOptions options(const std::string& dir) {
  return view_testing::idle_options({shipped("single"), shipped("arcade")}, dir);
}

std::vector<DrawnText> drawn(const Session& s) {
  return view_testing::texts_drawn(s, 900, 1000);
}

// The footer drawn is one of the table's variants for the mode, and the help panel's lines are
// the table's lines, in its order, on both kinds of table.
TEST(KeyTable, TheFooterAndTheHelpDrawnAreTheTables) {
  const std::string dir = view_testing::fresh_dir("keys", "drawn");
  for (const int table : {0, 1}) {
    SessionOptions o = options(dir);
    o.table_index = table;
    Session s(o);
    const TableSpec& t = s.table();
    const bool plunger = t.launcher.min_speed<t.launcher.speed, nudge = t.nudge.speed> 0;
    ASSERT_EQ(plunger, table == 1) << "single has none, arcade has both";
    // The footer's lines hold its items four spaces apart.
    std::vector<std::string> items;
    std::string footer;
    for (const DrawnText& d : drawn(s)) {
      if (d.where != "footer") continue;
      footer += d.text + "\n";
      for (std::size_t at = 0;;) {
        const std::size_t gap = d.text.find("    ", at);
        items.push_back(d.text.substr(at, gap == std::string::npos ? gap : gap - at));
        if (gap == std::string::npos) break;
        at = gap + 4;
      }
    }
    const auto variants = footer_item_variants(KeyFooter::kPerson, plunger, nudge);
    EXPECT_NE(std::find(variants.begin(), variants.end(), items), variants.end()) << footer;
    EXPECT_EQ(items, variants.front()) << "900 px wide: every key fits: " << footer;
    s.toggle_help();
    std::vector<std::string> help;
    for (const DrawnText& d : drawn(s)) {
      if (d.where == "help") help.push_back(d.text);
    }
    const auto lines = help_lines(plunger, nudge);
    ASSERT_EQ(help.size(), 1 + 2 * lines.size()) << "the title, then two columns a line";
    EXPECT_EQ(help[0], "KEYS");
    for (std::size_t i = 0; i < lines.size(); ++i) {
      EXPECT_EQ(help[1 + 2 * i], lines[i][0]);
      EXPECT_EQ(help[2 + 2 * i], lines[i][1]);
    }
  }
}

// ---- The key handler --------------------------------------------------------------------------

// A key as X11 would hand it over: the physical key, its keysym unshifted and shifted, its text.
KeyEvent key(unsigned code, std::uint32_t base, const std::string& text = "",
             std::uint32_t sym = 0) {
  return KeyEvent{code, base, sym != 0 ? sym : base, text};
}
const KeyEvent kZKey = key(52, keysym::kZ, "z"), kShiftL = key(50, keysym::kShiftL);
const KeyEvent kSlashKey = key(61, keysym::kSlash, "/"), kSpaceKey = key(65, keysym::kSpace, " ");

TEST(KeyInput, FlipperKeysHoldTheFlipperUntilTheLastOneIsLetGo) {
  Session s(options(view_testing::fresh_dir("keys", "flippers")));
  KeyInput keys(s);
  const World& w = s.game().world();
  EXPECT_EQ(keys.press(kZKey), KeyInput::Effect::kActed);
  EXPECT_TRUE(w.flipper_up(kLeft));
  EXPECT_FALSE(w.flipper_up(kRight));
  EXPECT_EQ(keys.press(kZKey), KeyInput::Effect::kNone) << "autorepeat: the key is down";
  EXPECT_EQ(keys.press(kShiftL), KeyInput::Effect::kActed);
  EXPECT_FALSE(keys.release(kZKey.code)) << "Left Shift still holds the flipper";
  EXPECT_TRUE(w.flipper_up(kLeft));
  EXPECT_TRUE(keys.release(kShiftL.code));
  EXPECT_FALSE(w.flipper_up(kLeft));
  keys.press(kSlashKey);
  EXPECT_TRUE(w.flipper_up(kRight));
  EXPECT_TRUE(keys.held(kSlashKey.code));
  keys.focus_lost();  // no release will come
  EXPECT_FALSE(keys.held(kSlashKey.code));
  EXPECT_FALSE(w.flipper_up(kRight));
}

TEST(KeyInput, SpaceLaunchesAndF1PauseAndEscDoWhatTheHelpSays) {
  Session s(options(view_testing::fresh_dir("keys", "space")));
  KeyInput keys(s);
  keys.press(kSpaceKey);  // single: no plunger, the ball goes at once
  keys.release(kSpaceKey.code);
  EXPECT_TRUE(s.game().ball_in_play());
  const KeyEvent f1 = key(67, keysym::kF1), p = key(33, keysym::kP, "p");
  const KeyEvent esc = key(9, keysym::kEscape, "\x1b");
  keys.press(f1);
  EXPECT_TRUE(s.help());
  EXPECT_TRUE(s.paused()) << "the help pauses the game";
  keys.release(f1.code);
  keys.press(esc);
  keys.release(esc.code);
  EXPECT_FALSE(s.help()) << "Esc closes the help first";
  EXPECT_FALSE(s.quit_requested());
  keys.press(p);
  keys.release(p.code);
  EXPECT_TRUE(s.paused());
  keys.press(p);
  keys.release(p.code);
  EXPECT_FALSE(s.paused());
  keys.press(esc);
  EXPECT_TRUE(s.quit_requested());
}

// "?" is Shift+slash on many layouts: the right flipper's chord while a ball is in play, the
// help otherwise.
TEST(KeyInput, QuestionMarkIsTheHelpUnlessABallIsInPlay) {
  Session s(options(view_testing::fresh_dir("keys", "question")));
  KeyInput keys(s);
  const KeyEvent question = key(61, keysym::kSlash, "?", keysym::kQuestion);
  keys.press(question);
  EXPECT_TRUE(s.help());
  keys.release(question.code);
  keys.press(question);  // closes it
  keys.release(question.code);
  ASSERT_FALSE(s.help());
  keys.press(kSpaceKey);
  keys.release(kSpaceKey.code);
  ASSERT_TRUE(s.game().ball_in_play());
  keys.press(question);
  EXPECT_FALSE(s.help());
  EXPECT_TRUE(s.game().world().flipper_up(kRight));
}

// N, T and A during a person's game under way: the first press warns, a second one does it.
TEST(KeyInput, NewGameNextTableAndNextPlayerAskTwiceDuringAGame) {
  Session s(options(view_testing::fresh_dir("keys", "twice")));
  KeyInput keys(s);
  auto tap = [&](const KeyEvent& k) {
    keys.press(k);
    keys.release(k.code);
  };
  const KeyEvent n = key(57, keysym::kN, "n"), t = key(28, keysym::kT, "t");
  const KeyEvent a = key(38, keysym::kA, "a");
  tap(kSpaceKey);
  ASSERT_TRUE(s.game().ball_in_play());
  tap(n);
  EXPECT_TRUE(s.game().ball_in_play()) << "the first N only warns";
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().text.find("N again"), std::string::npos);
  tap(n);
  EXPECT_FALSE(s.game().ball_in_play()) << "a new game";
  tap(kSpaceKey);
  ASSERT_TRUE(s.game().ball_in_play());
  tap(t);
  EXPECT_EQ(s.table().name, "single") << "the first T only warns";
  tap(t);
  EXPECT_EQ(s.table().name, "arcade");
  keys.press(kSpaceKey);  // arcade: hold to pull the plunger, release to launch
  s.advance(1.05);
  keys.release(kSpaceKey.code);
  ASSERT_TRUE(s.game().ball_in_play());
  tap(a);
  EXPECT_TRUE(s.person_playing()) << "the first A only warns";
  tap(a);
  EXPECT_FALSE(s.person_playing()) << "the agent plays";
  EXPECT_EQ(s.player_name(), "idle");
}

// The plunger follows Space: held, it pulls; let go, it fires. Enter holds it as Space does.
TEST(KeyInput, ThePlungerIsLetGoWhenTheLastLaunchKeyComesUp) {
  SessionOptions o = options(view_testing::fresh_dir("keys", "plunger"));
  o.table_index = 1;  // arcade
  Session s(o);
  KeyInput keys(s);
  const KeyEvent enter = key(36, keysym::kReturn, "\r");
  keys.press(kSpaceKey);
  keys.press(enter);
  s.advance(0.5);
  EXPECT_GT(s.plunger_pull(), 0.3);
  EXPECT_FALSE(keys.release(kSpaceKey.code)) << "Enter still holds the plunger";
  EXPECT_FALSE(s.game().ball_in_play());
  EXPECT_TRUE(keys.release(enter.code));
  EXPECT_TRUE(s.game().ball_in_play());
}

// Typing the initials of a new high game: letters (the key's text, or its keysym), Backspace,
// Enter; the other keys do nothing then.
TEST(KeyInput, InitialsAreTypedWithLettersBackspaceAndEnter) {
  SessionOptions o = options(view_testing::fresh_dir("keys", "initials"));
  o.tables = {shipped("arcade")};
  o.balls = 1;
  Session s(o);
  KeyInput keys(s);
  keys.press(kSpaceKey);
  s.advance(1.05);
  keys.release(kSpaceKey.code);
  for (int f = 0; f < 600 * 60 && !s.game().game_over(); ++f) s.advance(1.0 / 60);
  ASSERT_TRUE(s.entering_initials()) << "this seed's ball scores without flipping";
  s.advance(kInitialsGraceSeconds + 0.1);
  auto tap = [&](const KeyEvent& k) {
    EXPECT_EQ(keys.press(k), KeyInput::Effect::kRedraw);
    keys.release(k.code);
  };
  tap(key(38, keysym::kA, "a"));
  tap(key(56, 0x62 /* b */, ""));  // no text: the keysym's letter
  tap(key(53, keysym::kX, "x"));
  tap(key(22, keysym::kBackSpace, "\b"));
  tap(key(33, keysym::kP, "p"));  // P types a letter, it does not pause
  EXPECT_FALSE(s.paused());
  EXPECT_EQ(s.initials(), "ABP");
  tap(key(36, keysym::kReturn, "\r"));
  EXPECT_FALSE(s.entering_initials());
  ASSERT_TRUE(s.bests().game.has_value());
  EXPECT_EQ(s.bests().game->shown_name(), "ABP");
}

}  // namespace keys_testing
}  // namespace pinball::view
