// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The front end's session without a window: clock, speed, pause, players, tables, scores.
#include "pinball/view/session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "../test_tables.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::view {
namespace {

using testing_support::shipped;

// A controller that never presses anything, and records what the session called.
class IdleController : public Controller {
 public:
  explicit IdleController(std::string name, int* exits = nullptr)
      : name_(std::move(name)), exits_(exits) {}
  std::string name() const override { return name_; }
  void before_step(Game&) override { ++steps; }
  void on_exit() override {
    if (exits_) ++*exits_;
  }
  OverlayInfo overlay(const Game& g) const override {
    OverlayInfo o;
    o.region = g.table().control;
    o.last_decision = "wait";
    return o;
  }
  int steps = 0;

 private:
  std::string name_;
  int* exits_;
};

std::string temp_path(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/session_" + std::to_string(getpid());
  std::filesystem::create_directories(d);
  const std::string p = d + "/" + name;
  std::filesystem::remove(p);
  return p;
}

SessionOptions options() {
  SessionOptions o;
  o.tables = {shipped("single"), shipped("composite")};
  o.player = "tester";
  o.seed = 5;
  o.agents = {"idle", "broken"};
  o.make_controller = [](const std::string& name, const TableSpec&) -> std::unique_ptr<Controller> {
    if (name == "broken") throw std::runtime_error("broken agent file");
    return std::make_unique<IdleController>(name);
  };
  return o;
}

int count_lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  std::string l;
  while (std::getline(in, l)) ++n;
  return n;
}

// Advances in 60 Hz frames until `done` or `max_s` wall seconds; returns the frames used.
template <typename F>
int run_until(Session& s, F done, double max_s) {
  int frames = 0;
  while (!done() && frames < max_s * 60) {
    s.advance(1.0 / 60);
    ++frames;
  }
  return frames;
}

TEST(Session, StepsAreWholeTimeStepsOfTheWallTimeTimesSpeed) {
  Session s(options());
  std::int64_t steps = 0;
  for (int i = 0; i < 120; ++i) steps += s.advance(1.0 / 60);  // 2 s of wall time
  EXPECT_NEAR(static_cast<double>(steps), 2000, 1);
  s.faster();  // 2x
  s.faster();  // 4x
  EXPECT_EQ(s.speed(), 4);
  steps = 0;
  for (int i = 0; i < 60; ++i) steps += s.advance(1.0 / 60);
  EXPECT_NEAR(static_cast<double>(steps), 4000, 1) << "speed scales the physics, not the step";
}

TEST(Session, SpeedStaysBetweenAQuarterAndSixtyFour) {
  Session s(options());
  for (int i = 0; i < 20; ++i) s.faster();
  EXPECT_EQ(s.speed(), 64);
  for (int i = 0; i < 20; ++i) s.slower();
  EXPECT_EQ(s.speed(), 0.25);
  s.faster();
  EXPECT_EQ(s.speed(), 0.5);
}

TEST(Session, AStallIsNotCaughtUpBeyondTheCap) {
  Session s(options());
  const std::int64_t steps = s.advance(5.0);  // the process was stopped for 5 s
  EXPECT_NEAR(static_cast<double>(steps), kMaxCatchUp / s.table().time_step, 1);
}

TEST(Session, PausedRunsNoPhysicsAndResumesWithoutCatchingUp) {
  Session s(options());
  s.launch_key();
  s.toggle_pause();
  const auto before = s.game().world().steps();
  EXPECT_EQ(s.advance(1.0), 0);
  EXPECT_EQ(s.game().world().steps(), before);
  EXPECT_FALSE(s.animating()) << "paused, the window may sleep";
  s.toggle_pause();
  EXPECT_NEAR(static_cast<double>(s.advance(0.01)), 10, 1);
}

TEST(Session, PersonsBallIsAppendedToTheScoresFileAgentsBallIsNot) {
  SessionOptions o = options();
  o.scores_path = temp_path("scores.csv");
  Session s(o);
  s.launch_key();
  ASSERT_TRUE(s.game().ball_in_play());
  run_until(
      s, [&] { return !s.game().ball_scores().empty(); }, 120);
  ASSERT_EQ(s.game().ball_scores().size(), 1u);
  EXPECT_EQ(s.balls_recorded(), 1);
  const auto recs = read_scores(o.scores_path);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].player, "tester");
  EXPECT_EQ(recs[0].table, "single");
  EXPECT_EQ(recs[0].ball_score, s.game().ball_scores()[0]);
  EXPECT_EQ(count_lines(o.scores_path), 2) << "header and one line";

  s.next_player();  // the game is under way: this press only warns
  ASSERT_TRUE(s.person_playing());
  s.next_player();  // the second: the idle agent plays ball 2 on its own
  ASSERT_FALSE(s.person_playing());
  run_until(
      s, [&] { return s.game().ball_scores().size() == 2; }, 120);
  ASSERT_EQ(s.game().ball_scores().size(), 2u);
  EXPECT_EQ(count_lines(o.scores_path), 2) << "an agent's ball is not a person's";
}

// Issue 29, bug 4: N and T do not throw away a person's game under way on one press. The first
// says what a second within kConfirmSeconds would do; another key in between starts over.
TEST(Session, NAndTDuringAPersonsGameAskTwice) {
  Session s(options());
  s.launch_key();
  ASSERT_TRUE(s.game().ball_in_play());
  s.new_game();
  EXPECT_TRUE(s.game().ball_in_play()) << "one press of N loses the game";
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().text.find("N again"), std::string::npos);
  s.next_table();  // another key: it asks for itself
  EXPECT_EQ(s.table().name, "single");
  EXPECT_NE(s.messages().back().text.find("T again"), std::string::npos);
  s.new_game();  // N once more: the first N's window was left, so it asks again
  EXPECT_TRUE(s.game().ball_in_play());
  EXPECT_NE(s.messages().back().text.find("N again"), std::string::npos);
  s.new_game();
  EXPECT_FALSE(s.game().ball_in_play()) << "the second N within the window: a new game";
  EXPECT_EQ(s.game().ball_number(), 1);
  EXPECT_EQ(s.game().score(), 0);
  s.next_table();  // an untouched game: at once
  EXPECT_EQ(s.table().name, "composite");
  s.launch_key();
  s.next_table();
  EXPECT_EQ(s.table().name, "composite");
  s.advance(3.0);  // too late: it asks again
  s.next_table();
  EXPECT_EQ(s.table().name, "composite");
  s.next_table();
  EXPECT_EQ(s.table().name, "single");
}

// A sits next to Z: during a person's game the first press only says what a second would do;
// the second (within 2.5 s) hands the game on; coming back, the person gets a new game of
// their own, not the agent's game played on. An untouched game needs no second press.
TEST(Session, ADuringAPersonsGameAsksTwiceAndComingBackIsANewGame) {
  Session s(options());
  s.next_player();  // nothing played yet: at once
  EXPECT_FALSE(s.person_playing());
  s.next_player();  // idle -> broken (skipped) -> the person
  ASSERT_TRUE(s.person_playing());
  s.launch_key();
  ASSERT_TRUE(s.game().ball_in_play());
  s.next_player();
  EXPECT_TRUE(s.person_playing()) << "one press takes a person's ball away";
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().text.find("A again"), std::string::npos);
  s.advance(3.0);  // too late for a second press: it warns again
  s.next_player();
  EXPECT_TRUE(s.person_playing());
  s.advance(1.0);
  s.next_player();  // within the window
  EXPECT_FALSE(s.person_playing());
  EXPECT_EQ(s.player_name(), "idle");
  run_until(
      s, [&] { return s.game().score() > 0 || s.game().ball_number() > 1; }, 60);
  s.next_player();  // back to the person (the broken agent skipped): a new game
  ASSERT_TRUE(s.person_playing());
  EXPECT_EQ(s.game().ball_number(), 1);
  EXPECT_EQ(s.game().score(), 0);
  EXPECT_TRUE(s.game().waiting_for_launch());
}

// A twice when no agent can be loaded: round every agent and back to the person, whose game
// and ball go on untouched (not wiped for a new game).
TEST(Session, AWhenNoAgentLoadsLeavesThePersonsGameAsItWas) {
  SessionOptions o = options();
  o.agents = {"broken"};
  o.scores_path = temp_path("no-agent.csv");
  Session s(o);
  s.launch_key();
  ASSERT_TRUE(s.game().ball_in_play());
  s.advance(0.3);
  const auto steps = s.game().world().steps();
  s.next_player();
  s.next_player();
  EXPECT_TRUE(s.person_playing());
  EXPECT_TRUE(s.game().ball_in_play());
  EXPECT_EQ(s.game().world().steps(), steps);
  EXPECT_EQ(s.game().ball_number(), 1);
  run_until(
      s, [&] { return !s.game().ball_scores().empty(); }, 120);
  EXPECT_EQ(s.balls_recorded(), 1) << "the person's ball is still theirs, and recorded";
}

// Help up, then the window loses the focus: closing the help still resumes what it paused
// (a watched agent goes on).
TEST(Session, FocusLostUnderTheHelpStillResumesWhenItCloses) {
  SessionOptions o = options();
  o.first_agent = "idle";
  Session s(o);
  s.toggle_help();
  ASSERT_TRUE(s.paused());
  s.focus_lost();
  s.toggle_help();
  EXPECT_FALSE(s.paused());
}

TEST(Session, ABallAnAgentStartedIsNotRecordedWhenAPersonTakesOver) {
  SessionOptions o = options();
  o.scores_path = temp_path("takeover.csv");
  o.first_agent = "idle";
  Session s(o);
  run_until(
      s, [&] { return s.game().ball_in_play(); }, 5);
  ASSERT_TRUE(s.game().ball_in_play());
  s.next_player();  // idle -> broken (skipped) -> the person: a new game of their own
  ASSERT_TRUE(s.person_playing());
  EXPECT_TRUE(s.game().waiting_for_launch()) << "the agent's ball is not handed on";
  run_until(
      s, [&] { return !s.game().ball_scores().empty(); }, 120);
  EXPECT_EQ(count_lines(o.scores_path), 0);
}

// A flipper held while the ball ends is put down by the game without a press: the drawn
// flipper follows it down (it used to stay drawn raised until the next key).
TEST(Session, AFlipperHeldAtTheBallsEndIsDrawnDownWithIt) {
  Session s(options());
  s.launch_key();
  ASSERT_TRUE(s.game().ball_in_play());
  s.flipper_key(kLeft, true);
  s.advance(0.2);
  const FlipperSpec& f = s.table().flippers[kLeft];
  EXPECT_EQ(s.flipper_visual_angle(kLeft), f.up_angle);
  run_until(
      s, [&] { return !s.game().ball_in_play(); }, 120);
  ASSERT_FALSE(s.game().ball_in_play());
  s.advance(0.5);  // the key still held
  EXPECT_EQ(s.game().world().flipper_angle(kLeft), f.rest_angle);
  EXPECT_EQ(s.flipper_visual_angle(kLeft), f.rest_angle);
}

TEST(Session, FocusLossReleasesTheFlippersAndPausesAPerson) {
  Session s(options());
  s.flipper_key(kLeft, true);
  EXPECT_TRUE(s.game().world().flipper_up(kLeft));
  s.focus_lost();
  EXPECT_FALSE(s.game().world().flipper_up(kLeft));
  EXPECT_TRUE(s.paused());
}

TEST(Session, WhileAnAgentPlaysTheKeysDoNotMoveTheFlippers) {
  SessionOptions o = options();
  o.first_agent = "idle";
  Session s(o);
  s.flipper_key(kRight, true);
  EXPECT_FALSE(s.game().world().flipper_up(kRight));
  s.focus_lost();
  EXPECT_FALSE(s.paused()) << "watching goes on in the background";
}

TEST(Session, PlayersCycleAndABrokenAgentIsSkippedWithAWarning) {
  SessionOptions o = options();
  std::vector<std::string> warnings;
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  Session s(o);
  EXPECT_TRUE(s.person_playing());
  s.next_player();
  EXPECT_EQ(s.player_name(), "idle");
  s.next_player();  // "broken" throws: skipped, back to the person
  EXPECT_TRUE(s.person_playing());
  EXPECT_EQ(s.player_name(), "tester");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("broken agent file"), std::string::npos);
}

TEST(Session, AnUnknownStartingAgentIsAnError) {
  SessionOptions o = options();
  o.first_agent = "broken";
  EXPECT_THROW(Session s(o), std::runtime_error);
}

TEST(Session, NextTableCyclesAndRebuildsTheAgentForIt) {
  SessionOptions o = options();
  int exits = 0;
  int built = 0;
  o.make_controller = [&](const std::string& name, const TableSpec&) {
    ++built;
    return std::make_unique<IdleController>(name, &exits);
  };
  o.first_agent = "idle";
  Session s(o);
  const int gen = s.table_generation();
  s.next_table();
  EXPECT_EQ(s.table().name, "composite");
  EXPECT_NE(s.table_generation(), gen);
  EXPECT_EQ(built, 2);
  EXPECT_EQ(exits, 1) << "the old agent was told to save";
  s.next_table();
  EXPECT_EQ(s.table().name, "single");
  s.finish();
  EXPECT_EQ(exits, 3);
}

// A person's ball line as the session writes it.
ScoreRecord person_line(const std::string& player, const TableSpec& t, std::int64_t ball,
                        std::int64_t total, const std::string& game, int balls = 3) {
  ScoreRecord r{"2026-01-01T00:00:00Z", player, t.name, ball};
  r.fingerprint = t.fingerprint();
  r.game = game;
  r.ball = 1;
  r.balls = balls;
  r.speed = 1;
  r.game_score = total;
  return r;
}

TEST(Session, HighGameAndBestBallComeFromTheFileForThisTable) {
  SessionOptions o = options();
  o.scores_path = temp_path("high.csv");
  const TableSpec single = load_table(shipped("single"));
  const TableSpec composite = load_table(shipped("composite"));
  append_score(o.scores_path, person_line("ann", single, 42, 42, "a"));
  append_score(o.scores_path, person_line("ann", single, 8, 50, "a"));
  append_score(o.scores_path, person_line("bob", composite, 300, 300, "b"));
  append_score(o.scores_path, ScoreRecord{"2026-01-01T00:00:00Z", "old", "single", 99});
  Session s(o);
  ASSERT_TRUE(s.bests().game.has_value());
  EXPECT_EQ(s.bests().game->score, 50) << "the game's total, not its best ball";
  EXPECT_EQ(s.bests().game->player, "ann");
  ASSERT_TRUE(s.bests().ball.has_value());
  EXPECT_EQ(s.bests().ball->score, 42) << "an old line's speed is unknown: it is left out";
  s.next_table();
  EXPECT_EQ(s.bests().game->score, 300);
}

TEST(Session, AgentLaunchesOnItsOwnAndStartsANewGameAfterGameOver) {
  SessionOptions o = options();
  o.first_agent = "idle";
  o.balls = 1;
  Session s(o);
  EXPECT_TRUE(s.animating());
  run_until(
      s, [&] { return s.game().game_over(); }, 120);
  ASSERT_TRUE(s.game().game_over());
  run_until(
      s, [&] { return !s.game().game_over(); }, 10);
  EXPECT_FALSE(s.game().game_over());
}

TEST(Session, ShowGameCopiesAGameOfTheSameTableOnly) {
  Session s(options());  // starts on the single table
  Game g(s.table(), 9, 1);
  g.launch();
  for (int i = 0; i < 500; ++i) g.step();
  s.show_game(g);
  EXPECT_EQ(s.game().world().state_hash(), g.world().state_hash());
  EXPECT_EQ(s.game().score(), g.score());
  const TableSpec other = load_table(shipped("composite"));
  EXPECT_THROW(s.show_game(Game(other, 1, 1)), UserError);
}

}  // namespace
}  // namespace pinball::view
