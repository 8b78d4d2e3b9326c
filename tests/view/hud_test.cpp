// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The HUD, footer, prompts, help and versus panels as drawn: every text inside its box and
// clear of the others at every window size, the footer naming only keys that work, the
// scores file's failure said in the window, incremental drawing still exact in a match.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../test_tables.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/renderer.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace {

using testing_support::shipped;

std::string fresh_dir(const std::string& name) {
  return view_testing::fresh_dir("hud", name);
}

SessionOptions options(const std::string& dir) {
  return view_testing::idle_options({shipped("arcade"), shipped("single")}, dir,
                                    "Maximiliana-Longname");
}

template <typename F>
void run_until(Session& s, F done, double max_s) {
  for (int f = 0; f < max_s * 60 && !done(); ++f) s.advance(1.0 / 60);
}

void full_plunge(Session& s) {
  s.launch_key();
  s.advance(1.05);
  s.launch_release();
}

bool inside(const PixelBox& a, const PixelBox& b) {
  const double e = 0.5;  // rounding of the baseline to whole pixels
  return a.x >= b.x - e && a.y >= b.y - e && a.x + a.w <= b.x + b.w + e &&
         a.y + a.h <= b.y + b.h + e;
}

bool overlap(const PixelBox& a, const PixelBox& b) {
  const double e = 0.25;
  return a.x + e < b.x + b.w && b.x + e < a.x + a.w && a.y + e < b.y + b.h && b.y + e < a.y + a.h;
}

// Draws `s` at w x h and checks every logged text: inside its box, apart from the others of
// its kind (table cells of one row and key/description pairs share a line, never a box).
void check_texts(Session& s, int w, int h, const std::string& what) {
  const std::vector<DrawnText> texts = view_testing::texts_drawn(s, w, h, FrameStats{60, 1});
  ASSERT_FALSE(texts.empty());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const DrawnText& a = texts[i];
    EXPECT_TRUE(inside(a.box, a.within))
        << what << " " << w << "x" << h << ": " << a.where << " text '" << a.text << "' at "
        << a.box.x << "," << a.box.y << " " << a.box.w << "x" << a.box.h << " runs out of "
        << a.within.x << "," << a.within.y << " " << a.within.w << "x" << a.within.h;
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      const DrawnText& b = texts[j];
      if (a.where != b.where) continue;
      EXPECT_FALSE(overlap(a.box, b.box))
          << what << " " << w << "x" << h << ": '" << a.text << "' runs into '" << b.text << "'";
    }
  }
}

const std::vector<std::pair<int, int>> kSizes = {
    // The screenshot's default (natural width at 960 high) and the window's (at most 1000).
    {424, 960}, {442, 1000}, {160, 240},  {300, 300},  {400, 300},   {640, 480},   {800, 600},
    {900, 600}, {480, 960},  {540, 1080}, {1280, 720}, {1920, 1080}, {1000, 1000}, {250, 400}};

TEST(Hud, TextsStayInTheirBoxesAndApartAtEverySize) {
  const std::string dir = fresh_dir("sizes");
  const TableSpec arcade = load_table(shipped("arcade"));
  ScoreRecord r{"2026-01-01T00:00:00Z", "Bartholomew-the-Magnificent", "arcade", 1234567};
  r.fingerprint = arcade.fingerprint();
  r.game = std::string(40, 'g');  // (a short literal: GCC 12's -Wrestrict misfires)
  r.ball = 1;
  r.balls = 3;
  r.speed = 1;
  r.game_score = 12345678;
  append_score(dir + "/scores.csv", r);
  SessionOptions o = options(dir);
  Session play(o);
  play.slower();  // a note in row 2: "not 1x"
  for (const auto& [w, h] : kSizes) check_texts(play, w, h, "play");
  SessionOptions wo = options(dir);
  wo.first_agent = "idle";
  Session watch(wo);
  for (const auto& [w, h] : kSizes) check_texts(watch, w, h, "watch");
  play.toggle_help();
  for (const auto& [w, h] : kSizes) check_texts(play, w, h, "help");
  play.toggle_help();
  play.toggle_pause();
  for (const auto& [w, h] : kSizes) check_texts(play, w, h, "paused");
}

std::vector<std::string> texts_of(Session& s, const std::string& where) {
  std::vector<std::string> out;
  for (const DrawnText& t : view_testing::texts_drawn(s, 442, 1000, FrameStats{60, 1})) {
    if (t.where == where) out.push_back(t.text);
  }
  return out;
}

// The high game is people's: watching an agent, the HUD says whose it is.
TEST(Hud, WatchingAnAgentTheHighGameIsSaidToBePeoples) {
  const auto has = [](const std::vector<std::string>& texts, const std::string& prefix) {
    for (const std::string& t : texts) {
      if (t.rfind(prefix, 0) == 0) return true;
    }
    return false;
  };
  SessionOptions o = options(fresh_dir("peoples"));
  Session play(o);
  EXPECT_TRUE(has(texts_of(play, "hud"), "HIGH GAME"));
  o.first_agent = "idle";
  Session watch(o);
  EXPECT_TRUE(has(texts_of(watch, "hud"), "PEOPLE'S HIGH GAME"));
}

// The pause veil says PAUSED, but not under the help panel, through which it would show.
TEST(Hud, PausedIsWrittenOnTheVeilButNotUnderTheHelpPanel) {
  Session s(options(fresh_dir("paused")));
  s.toggle_pause();
  EXPECT_EQ(texts_of(s, "pause"), (std::vector<std::string>{"PAUSED", "P to resume"}));
  s.toggle_help();
  ASSERT_TRUE(s.paused());
  EXPECT_TRUE(texts_of(s, "pause").empty());
  EXPECT_FALSE(texts_of(s, "help").empty());
  s.toggle_help();
  EXPECT_EQ(texts_of(s, "pause").size(), 2u) << "closed, the help leaves the pause as it was";
}

TEST(Hud, VersusPanelsFitAtEverySize) {
  SessionOptions o = options(fresh_dir("versus"));
  o.versus = "idle";
  o.balls = 2;
  Session s(o);
  for (const auto& [w, h] : kSizes) check_texts(s, w, h, "versus, ball 1");
  // At the window's and the screenshot's usual sizes the first ball's prompts are whole.
  for (const auto& [w, h] : {std::pair{442, 1000}, std::pair{424, 960}}) {
    int prompts = 0;
    for (const DrawnText& t : view_testing::texts_drawn(s, w, h, FrameStats{60, 1})) {
      if (t.where != "prompt") continue;
      ++prompts;
      EXPECT_EQ(t.text.find("…"), std::string::npos) << w << "x" << h << ": cut: " << t.text;
    }
    EXPECT_GE(prompts, 4) << w << "x" << h;
  }
  for (int ball = 0; ball < 2; ++ball) {
    full_plunge(s);
    run_until(
        s, [&] { return s.match()->phase == Match::Phase::kAgent; }, 600);
    s.advance(kVersusHurrySeconds);
    s.launch_key();  // skip the agent's ball
    ASSERT_EQ(s.match()->phase, Match::Phase::kResult);
    if (ball == 0) {
      for (const auto& [w, h] : kSizes) check_texts(s, w, h, "versus result");
    }
    s.advance(kVersusHurrySeconds);
    s.launch_key();
  }
  ASSERT_EQ(s.match()->phase, Match::Phase::kFinal);
  ASSERT_TRUE(s.entering_initials()) << "a first versus game is a new high game";
  for (const auto& [w, h] : kSizes) check_texts(s, w, h, "initials");
  s.initials_done(false);
  for (const auto& [w, h] : kSizes) check_texts(s, w, h, "versus final");
  // The final panel says who won, with the paired difference's CI and the warning about it.
  std::string all;
  for (const DrawnText& t : view_testing::texts_drawn(s, 540, 1080)) all += t.text + "\n";
  EXPECT_NE(all.find("MATCH OVER"), std::string::npos) << all;
  EXPECT_NE(all.find("A DRAW"), std::string::npos) << "idle and a person who does nothing: " << all;
  EXPECT_NE(all.find("95% CI 0.0 to 0.0"), std::string::npos) << all;
  EXPECT_NE(all.find("a handful of balls gives a wide CI"), std::string::npos) << all;
  EXPECT_NE(all.find("never nudge"), std::string::npos) << "the asymmetry is said: " << all;
}

std::string footer_of(Session& s) {
  std::string f;
  for (const DrawnText& t : view_testing::texts_drawn(s, 900, 1000)) {
    if (t.where == "footer") f += t.text;
  }
  return f;
}

TEST(Hud, TheFooterListsOnlyKeysThatWorkNow) {
  SessionOptions o = options(fresh_dir("footer"));
  Session play(o);
  const std::string p = footer_of(play);
  EXPECT_NE(p.find("flippers"), std::string::npos) << p;
  EXPECT_NE(p.find("hold Space to launch"), std::string::npos) << p;
  o.first_agent = "idle";
  Session watch(o);
  const std::string w = footer_of(watch);
  EXPECT_EQ(w.find("flippers"), std::string::npos) << "an agent owns the flippers: " << w;
  EXPECT_EQ(w.find("plunger"), std::string::npos) << w;
  EXPECT_EQ(w.find("launch"), std::string::npos) << w;
  EXPECT_NE(w.find("A player"), std::string::npos) << w;
  watch.next_player();  // the person again: the footer follows
  EXPECT_NE(footer_of(watch).find("flippers"), std::string::npos);
}

// Issue 29, bug 3: a table without a plunger or a nudge (the paper's) is not offered those keys,
// in the footer or in the F1 help; the people's table is offered both.
TEST(Hud, TheKeysOfferedAreTheTablesOwn) {
  SessionOptions o = options(fresh_dir("table-keys"));
  o.table_index = 1;  // single: a fixed launcher, no nudge
  Session single(o);
  ASSERT_EQ(single.table().name, "single");
  const std::string f = footer_of(single);
  EXPECT_NE(f.find("flippers"), std::string::npos) << f;
  EXPECT_NE(f.find("Space launch"), std::string::npos) << f;
  EXPECT_EQ(f.find("plunger"), std::string::npos) << f;
  EXPECT_EQ(f.find("nudge"), std::string::npos) << f;
  single.toggle_help();
  std::string help;
  for (const std::string& t : texts_of(single, "help")) help += t + "\n";
  EXPECT_NE(help.find("launch the ball"), std::string::npos) << help;
  EXPECT_EQ(help.find("plunger"), std::string::npos) << help;
  EXPECT_EQ(help.find("nudge"), std::string::npos) << help;
  o.table_index = 0;
  Session arcade(o);
  const std::string a = footer_of(arcade);
  EXPECT_NE(a.find("hold Space to launch"), std::string::npos) << a;
  EXPECT_NE(a.find("nudge"), std::string::npos) << a;
  arcade.toggle_help();
  help.clear();
  for (const std::string& t : texts_of(arcade, "help")) help += t + "\n";
  EXPECT_NE(help.find("plunger: pull"), std::string::npos) << help;
  EXPECT_NE(help.find("nudge: push"), std::string::npos) << help;
}

// A wide window (1280x720, a maximised laptop window) letterboxes the table to about 320 px;
// the footer spans the window, so the whole key line fits in readable type, not a short cut.
TEST(Hud, AWideWindowsFooterShowsEveryKey) {
  SessionOptions o = options(fresh_dir("wide"));
  Session play(o);
  const Layout l = compute_layout(play.table(), 1280, 720);
  ASSERT_LT(l.content.w, 400) << "the table is letterboxed";
  std::string f;
  for (const DrawnText& t : view_testing::texts_drawn(play, 1280, 720)) {
    if (t.where != "footer") continue;
    f += t.text;
    EXPECT_GE(t.box.h, 8.0) << "readable type: " << t.text;
    EXPECT_GT(t.box.w, l.content.w) << "wider than the table: " << t.text;
  }
  for (const char* key : {"P pause", "V versus", "A player", "Esc quit", "nudge", "hold Space"}) {
    EXPECT_NE(f.find(key), std::string::npos) << key << " missing from: " << f;
  }
  check_texts(play, 1280, 720, "wide window");
}

// Issue 29: the footer is readable at the default window size (the screenshot's 960 px high
// and the window's at most 1000, each at the table's natural width): type of 11 px or more, on
// every shipped table, in play, watch and versus, with every key of the mode's widest footer.
TEST(Hud, TheFooterIsElevenPixelsOrMoreAtTheDefaultSize) {
  const std::string dir = fresh_dir("footer-size");
  for (const std::string& path : {shipped("single"), shipped("composite"), shipped("arcade")}) {
    for (const int mode : {0, 1, 2}) {
      SessionOptions o = view_testing::idle_options({path}, dir);
      if (mode == 1) o.first_agent = "idle";
      if (mode == 2) o.versus = "idle";
      Session s(o);
      for (const int h : {960, 1000}) {
        const int w = natural_width(s.table(), h);
        int lines = 0;
        std::string shown;
        for (const DrawnText& t : view_testing::texts_drawn(s, w, h)) {
          if (t.where != "footer") continue;
          ++lines;
          shown += t.text + " | ";
          EXPECT_GE(t.size, 11.0) << path << " mode " << mode << " " << w << "x" << h << ": "
                                  << t.text;
          EXPECT_GE(t.box.h, 11.0) << t.text;
        }
        EXPECT_GE(lines, 1) << path;
        EXPECT_LE(lines, 2) << path << ": " << shown;
        // Plain words: no arrows or shift signs, and the person's widest footer in full.
        EXPECT_EQ(shown.find("\u21e7"), std::string::npos) << shown;
        EXPECT_EQ(shown.find("\u2191"), std::string::npos) << shown;
        if (mode == 0) {
          EXPECT_NE(shown.find("Z and / flippers"), std::string::npos) << shown;
          EXPECT_NE(shown.find("Esc quit"), std::string::npos) << shown;
          if (s.table().nudge.enabled()) {
            EXPECT_NE(shown.find("X, period, Up: nudge"), std::string::npos) << shown;
          }
        }
      }
    }
  }
}

TEST(Hud, AScoresFileThatCannotBeWrittenIsSaidInTheWindow) {
  const std::string dir = fresh_dir("unwritable");
  std::ofstream(dir + "/file") << "x";
  SessionOptions o = options(dir);
  o.scores_path = dir + "/file/scores.csv";
  o.warn = [](const std::string&) {};
  Session s(o);
  full_plunge(s);
  run_until(
      s, [&] { return !s.game().ball_scores().empty(); }, 600);
  ASSERT_FALSE(s.save_error().empty());
  for (const auto& [w, h] : kSizes) check_texts(s, w, h, "alert");
  bool shown = false;
  for (const DrawnText& t : view_testing::texts_drawn(s, 540, 1080)) {
    shown = shown || (t.where == "hud" && t.text.find("scores not saved") == 0);
  }
  EXPECT_TRUE(shown) << s.save_error();
}

TEST(Hud, IncrementalDrawingMatchesAFullRedrawThroughAVersusMatch) {
  SessionOptions o = options(fresh_dir("incremental"));
  o.versus = "idle";
  o.balls = 2;
  Session s(o);
  view_testing::TwoWayDrawing two(360, 720);
  int phases = 0;
  Match::Phase last = s.match()->phase;
  for (int frame = 0; frame < 3000 && s.match()->phase != Match::Phase::kFinal; ++frame) {
    if (s.match()->phase == Match::Phase::kPerson && s.game().waiting_for_launch() &&
        frame % 90 == 10) {
      s.launch_key();
    }
    if (s.match()->phase == Match::Phase::kPerson && frame % 90 == 40) s.launch_release();
    s.advance(1.0 / 60);
    if (s.match()->phase != last) ++phases, last = s.match()->phase;
    two.draw(s);
    ASSERT_EQ(two.differing_pixels(), 0) << "frame " << frame << ": " << s.status();
  }
  EXPECT_GE(phases, 4) << "person, agent, result, person, ...";
}

}  // namespace
}  // namespace pinball::view
