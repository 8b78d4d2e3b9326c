// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The attract mode (issue 29): idle at the start or after GAME OVER, the demo agent plays a
// game (nothing recorded), the lamps chase, the high scores show in turn; any key leaves it
// for a fresh game of the person's, and does nothing more.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../test_tables.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/view/key_bindings.hpp"
#include "pinball/view/key_input.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace attract_test {

using testing_support::shipped;

SessionOptions idle_after(const std::string& name, double seconds) {
  SessionOptions o =
      view_testing::idle_options({shipped("arcade")}, view_testing::fresh_dir("attract", name));
  o.attract_after = seconds;
  return o;
}

void run(Session& s, double seconds) {
  for (int f = 0; f < seconds * 60; ++f) s.advance(1.0 / 60);
}

int lines_in(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string l; std::getline(in, l);) n += l.empty() ? 0 : 1;
  return n;
}

std::string panel_text(const Session& s) {
  std::string out;
  for (const DrawnText& t : view_testing::texts_drawn(s, 419, 960)) {
    if (t.where == "panel" || t.where == "footer") out += t.text + "\n";
  }
  return out;
}

TEST(Attract, IdleAtTheStartTheDemoPlaysTheScoresShowAndAKeyGivesAFreshGame) {
  SessionOptions o = idle_after("start", 2);
  Session s(o);
  KeyInput keys(s);
  run(s, 1.5);
  EXPECT_FALSE(s.attract()) << "not yet";
  EXPECT_EQ(s.attract_due(), 2.0);
  run(s, 0.6);
  ASSERT_TRUE(s.attract()) << s.status();
  EXPECT_FALSE(s.person_playing()) << "the demo agent plays";
  EXPECT_NE(s.status().find(" attract=1"), std::string::npos);
  EXPECT_EQ(s.music_theme(), kThemeAttract);
  EXPECT_NE(panel_text(s).find("press any key to play"), std::string::npos) << panel_text(s);
  // The demo's ball is launched and moves.
  run(s, 1.0);
  ASSERT_TRUE(s.game().ball_in_play()) << s.status();
  const Vec2 a = s.game().world().ball_position();
  run(s, 0.3);
  EXPECT_GT((s.game().world().ball_position() - a).norm(), 0.01) << "the demo ball moves";
  // In turn, the high scores.
  run(s, kAttractDemoSeconds - 1.2);
  ASSERT_TRUE(s.attract_scores()) << s.status();
  EXPECT_NE(s.status().find(" attract=2"), std::string::npos);
  const std::string shown = panel_text(s);
  EXPECT_NE(shown.find("HIGH SCORES  ARCADE"), std::string::npos) << shown;
  run(s, kAttractScoresSeconds);
  EXPECT_FALSE(s.attract_scores()) << "then the demo again";
  EXPECT_TRUE(s.attract());
  // The demo plays on through its balls; none is recorded.
  for (int k = 0; k < 10 && s.game().ball_scores().empty(); ++k) run(s, 30);
  EXPECT_GT(s.game().ball_scores().size(), 0u) << s.status();
  EXPECT_EQ(lines_in(o.scores_path), 0) << "the demo never records scores";
  // Any key (Space here) leaves it for a new game of the person's, and does nothing more: the
  // plunger is not pulled, and its release launches nothing.
  const KeyEvent space{65, keysym::kSpace, keysym::kSpace, " "};
  EXPECT_EQ(keys.press(space), KeyInput::Effect::kActed);
  EXPECT_FALSE(s.attract());
  EXPECT_TRUE(s.person_playing());
  EXPECT_EQ(s.plunger_pull(), 0.0);
  s.advance(0.5);
  EXPECT_FALSE(keys.release(space.code));
  EXPECT_TRUE(s.game().waiting_for_launch());
  EXPECT_EQ(s.game().score(), 0);
  EXPECT_EQ(s.game().ball_number(), 1);
  EXPECT_FALSE(s.game().game_over());
  EXPECT_NE(s.music_theme(), kThemeAttract);
  // The next Space is the person's: it pulls the plunger.
  keys.press(space);
  s.advance(0.3);
  EXPECT_GT(s.plunger_pull(), 0.2);
}

TEST(Attract, AfterGameOverIdleAndNeverDuringAGameOrWhenOff) {
  SessionOptions o = idle_after("over", 3);
  o.balls = 1;
  Session s(o);
  KeyInput keys(s);
  const KeyEvent space{65, keysym::kSpace, keysym::kSpace, " "};
  keys.press(space);
  s.advance(1.05);
  keys.release(space.code);
  ASSERT_TRUE(s.game().ball_in_play());
  // A ball in play is never left for the demo, however long no key comes.
  for (int f = 0; f < 600 * 60 && !s.game().game_over(); ++f) {
    s.advance(1.0 / 60);
    ASSERT_FALSE(s.attract()) << s.status();
  }
  ASSERT_TRUE(s.game().game_over());
  const double over = s.wall_time();
  if (s.entering_initials()) s.initials_done(true);
  EXPECT_EQ(lines_in(o.scores_path), 2) << "the header and the person's ball";
  while (!s.attract() && s.wall_time() < over + 10) s.advance(1.0 / 60);
  EXPECT_TRUE(s.attract());
  EXPECT_GE(s.wall_time(), over + 3 - 0.02) << "about 3 s of no key after GAME OVER";
  // Off (the default, and --no-attract): never.
  SessionOptions off =
      view_testing::idle_options({shipped("arcade")}, view_testing::fresh_dir("attract", "off"));
  Session quiet(off);
  run(quiet, 60);
  EXPECT_FALSE(quiet.attract());
}

}  // namespace attract_test
}  // namespace pinball::view
