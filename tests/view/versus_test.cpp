// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The session's versus matches, replays, scores lines, high-game initials and the F1 pause,
// without a window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../test_tables.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/view/session.hpp"
#include "view_support.hpp"

namespace pinball::view {
namespace {

using testing_support::shipped;

using view_testing::Idle;

std::string fresh_dir(const std::string& name) {
  return view_testing::fresh_dir("versus", name);
}

// Seed 18: its first free ball, and its versus balls, score without a flip.
SessionOptions arcade(const std::string& dir) {
  SessionOptions o = view_testing::idle_options({shipped("arcade")}, dir);
  o.make_controller = [](const std::string& name, const TableSpec&) -> std::unique_ptr<Controller> {
    if (name != "idle") throw UserError("no agent '" + name + "'");
    return std::make_unique<Idle>();
  };
  o.replays_dir = dir + "/replays";
  return o;
}

template <typename F>
bool run_until(Session& s, F done, double max_s) {
  for (int f = 0; f < max_s * 60 && !done(); ++f) s.advance(1.0 / 60);
  return done();
}

// Holds Space a full second (the plunger all the way: strength 1, the agents' launch).
void full_plunge(Session& s) {
  s.launch_key();
  s.advance(1.05);
  s.launch_release();
}

// A game of one ball, its files in fresh_dir(name).
SessionOptions one_ball(const std::string& name) {
  SessionOptions o = arcade(fresh_dir(name));
  o.balls = 1;
  return o;
}

// Plays on (for up to 600 s) until the game is over, or until its first ball has ended;
// whether it got there.
bool until_game_over(Session& s) {
  return run_until(
      s, [&] { return s.game().game_over(); }, 600);
}
bool until_the_first_ball_ends(Session& s) {
  return run_until(
      s, [&] { return !s.game().ball_scores().empty(); }, 600);
}

TEST(Versus, ThePersonAndTheAgentPlayTheSameBallsAndBothAreRecorded) {
  const std::string dir = fresh_dir("same");
  SessionOptions o = arcade(dir);
  o.versus = "idle";
  Session s(o);
  ASSERT_NE(s.match(), nullptr);
  for (int ball = 0; ball < 3; ++ball) {
    ASSERT_EQ(s.match()->phase, Match::Phase::kPerson) << s.status();
    EXPECT_TRUE(s.person_playing());
    full_plunge(s);
    ASSERT_TRUE(s.game().ball_in_play());
    ASSERT_TRUE(run_until(
        s, [&] { return s.match()->phase == Match::Phase::kAgent; }, 300));
    EXPECT_FALSE(s.person_playing()) << "the agent's turn";
    ASSERT_TRUE(run_until(
        s, [&] { return s.match()->phase == Match::Phase::kResult; }, 300));
    // Neither flips, both launch at full strength from the same seed: the same ball.
    EXPECT_EQ(s.match()->person.back(), s.match()->agent_scores.back()) << "ball " << ball;
    ASSERT_TRUE(run_until(
        s, [&] { return s.match()->phase != Match::Phase::kResult; }, kVersusResultSeconds + 1));
  }
  ASSERT_EQ(s.match()->phase, Match::Phase::kFinal);
  const Match& m = *s.match();
  EXPECT_TRUE(m.person[0] != m.person[1] || m.person[1] != m.person[2])
      << "each ball is its own: " << m.person[0] << " " << m.person[1] << " " << m.person[2];
  const PairedDifference p = m.paired();
  EXPECT_EQ(p.n, 3);
  EXPECT_EQ(p.mean_diff, 0.0);
  s.finish();

  // Both sides are in the scores file under the match's id; the agent's lines say so.
  const auto recs = read_scores(o.scores_path, [](const std::string& w) { ADD_FAILURE() << w; });
  ASSERT_EQ(recs.size(), 6u);
  int people = 0, agents = 0;
  for (const ScoreRecord& r : recs) {
    EXPECT_EQ(r.game, m.id);
    EXPECT_EQ(r.balls, 3);
    EXPECT_EQ(r.table, "arcade");
    if (r.kind == PlayerKind::kAgent) {
      ++agents;
      EXPECT_EQ(r.player, "idle");
      EXPECT_EQ(r.ball_score, m.agent_scores[static_cast<std::size_t>(r.ball - 1)]);
    } else {
      ++people;
      EXPECT_EQ(r.player, "tester");
      EXPECT_EQ(r.speed, 1);
    }
  }
  EXPECT_EQ(people, 3);
  EXPECT_EQ(agents, 3);
}

TEST(Versus, SpaceSkipsTheAgentsBallAndTheMatchRestartsWithNewBalls) {
  SessionOptions o = one_ball("skip");
  o.versus = "idle";
  Session s(o);
  full_plunge(s);
  ASSERT_TRUE(run_until(
      s, [&] { return s.match()->phase == Match::Phase::kAgent; }, 300));
  s.launch_key();  // a hurried Space, as the person's ball drains: not a skip
  EXPECT_EQ(s.match()->phase, Match::Phase::kAgent);
  s.advance(kVersusHurrySeconds);
  (void)s.take_cues();
  s.launch_key();  // Space: skip to the agent's score
  ASSERT_EQ(s.match()->phase, Match::Phase::kResult) << s.status();
  EXPECT_EQ(s.match()->agent_scores.size(), 1u);
  // The skipped ball scored (arcade's bumpers score by themselves), but what it did in that
  // instant is neither shown behind the result nor heard at once.
  EXPECT_GT(s.match()->agent_scores[0], 0);
  EXPECT_TRUE(s.popups().empty()) << s.popups().size() << " popups";
  EXPECT_TRUE(s.messages().empty()) << s.messages().size() << " messages";
  EXPECT_TRUE(s.take_cues().empty());
  s.launch_key();  // at once: the result stays up
  EXPECT_EQ(s.match()->phase, Match::Phase::kResult);
  s.advance(kVersusHurrySeconds);
  s.launch_key();  // Space: on (the last ball: the final result)
  ASSERT_EQ(s.match()->phase, Match::Phase::kFinal);
  if (s.entering_initials()) s.initials_done(false);  // a first game is a new high game
  const std::uint64_t seed = s.match()->seed;
  const std::string id = s.match()->id;
  s.launch_key();  // at once: the final result stays up
  EXPECT_EQ(s.match()->phase, Match::Phase::kFinal);
  // A little more than the hurry time: the wall clock's sums are not exact (15.18 + 1 - 15.18
  // can be short of 1).
  s.advance(kVersusHurrySeconds + 1e-6);
  s.launch_key();  // Space: a new match
  ASSERT_EQ(s.match()->phase, Match::Phase::kPerson) << s.status();
  EXPECT_NE(s.match()->seed, seed);
  EXPECT_NE(s.match()->id, id);
  s.toggle_versus();  // V: back to free play
  EXPECT_EQ(s.match(), nullptr);
  EXPECT_TRUE(s.person_playing());
}

TEST(Versus, VInThePlayWindowPlaysTheAgentLastChosenWithA) {
  const std::string dir = fresh_dir("v");
  SessionOptions o = arcade(dir);
  o.opponent = "nobody";  // unknown: V says so and play goes on
  Session s(o);
  s.toggle_versus();
  EXPECT_EQ(s.match(), nullptr);
  ASSERT_FALSE(s.messages().empty());
  EXPECT_NE(s.messages().back().text.find("cannot play versus nobody"), std::string::npos);
  s.next_player();  // A: watch idle
  s.next_player();  // A: back to the person
  s.toggle_versus();
  ASSERT_NE(s.match(), nullptr);
  EXPECT_EQ(s.match()->agent, "idle");
  s.next_player();  // A is refused during a match
  EXPECT_NE(s.match(), nullptr);
}

TEST(Session, APersonsBallIsAReplayThatPlaysBackToTheSameScore) {
  const std::string dir = fresh_dir("replay");
  SessionOptions o = arcade(dir);
  Session s(o);
  s.launch_key();
  s.advance(0.5);
  s.launch_release();  // half a pull
  int frame = 0;
  ASSERT_TRUE(run_until(
      s,
      [&] {
        // Flip now and then and nudge once: inputs the replay must reproduce.
        ++frame;
        if (frame % 40 == 0) s.flipper_key(kLeft, true);
        if (frame % 40 == 12) s.flipper_key(kLeft, false);
        if (frame % 55 == 0) s.flipper_key(kRight, true);
        if (frame % 55 == 9) s.flipper_key(kRight, false);
        if (frame == 100) s.nudge_key(2);
        return !s.game().ball_scores().empty();
      },
      600));
  const std::int64_t score = s.game().ball_scores()[0];
  const auto entries = list_replays(o.replays_dir);
  ASSERT_EQ(entries.size(), 1u);
  const Replay r = load_replay(entries[0].path);
  EXPECT_EQ(r.score, score);
  EXPECT_EQ(r.player, "tester");
  EXPECT_EQ(r.ball, 1);
  EXPECT_EQ(r.time_limit, kPersonBallTime);
  EXPECT_LT(r.inputs.front().strength, 0.6);
  EXPECT_TRUE(run_replay(r, s.table()).same);

  // The scores line names the game, the ball, the speed and the table's version.
  const auto recs = read_scores(o.scores_path);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].ball, 1);
  EXPECT_EQ(recs[0].speed, 1);
  EXPECT_EQ(recs[0].fingerprint, s.table().fingerprint());
  EXPECT_EQ(recs[0].game, r.game);
  EXPECT_EQ(recs[0].game_score, score);

  // Replay mode shows the same ball to the same score.
  SessionOptions ro = arcade(dir);
  ro.scores_path.clear();
  ro.replay = r;
  Session rs(ro);
  EXPECT_FALSE(rs.person_playing());
  ASSERT_TRUE(run_until(
      rs, [&] { return rs.replay_done(); }, 600));
  EXPECT_EQ(rs.game().ball_scores().back(), score);
  EXPECT_EQ(rs.balls_recorded(), 0) << "a replay records nothing";
}

TEST(Session, AReplayOnAChangedTableIsRefused) {
  const std::string dir = fresh_dir("changed");
  Replay r;
  r.table = "arcade";
  r.fingerprint = 1;  // not the shipped arcade's
  r.time_limit = 1800;
  SessionOptions o = arcade(dir);
  o.replay = r;
  try {
    Session s(o);
    FAIL() << "accepted a replay of another version of the table";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("has changed since"), std::string::npos) << e.what();
  }
}

TEST(Session, ABallPlayedInSlowMotionIsMarkedAndMakesNoHighGame) {
  SessionOptions o = one_ball("slow");
  Session s(o);
  full_plunge(s);
  s.slower();  // 1/2x for a moment during the ball
  s.advance(0.2);
  s.faster();
  ASSERT_TRUE(until_game_over(s));
  EXPECT_FALSE(s.entering_initials()) << "slow motion makes no high score";
  const auto recs = read_scores(o.scores_path);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].speed, 0.5);
  EXPECT_FALSE(s.bests().game.has_value());
  EXPECT_FALSE(s.bests().ball.has_value());
}

TEST(Session, ANewHighGameAsksForInitialsAndTheLineCarriesThem) {
  SessionOptions o = one_ball("initials");
  Session s(o);
  full_plunge(s);
  ASSERT_TRUE(until_game_over(s));
  ASSERT_GT(s.game().score(), 0) << "this seed's ball scores without flipping";
  ASSERT_TRUE(s.entering_initials());
  EXPECT_EQ(s.balls_recorded(), 0) << "the line waits for the initials";
  s.launch_key();  // Space does not skip the entry
  EXPECT_TRUE(s.entering_initials());
  // The flipper keys a player is still hitting as the ball drains type nothing ('z' is Z).
  s.initials_key('z');
  s.advance(kInitialsGraceSeconds * 0.9);
  s.initials_key('z');
  EXPECT_EQ(s.initials(), "") << "letters within the grace are not taken";
  s.advance(kInitialsGraceSeconds * 0.1 + 1e-6);
  for (char c : {'a', 'b', 'x'}) s.initials_key(c);
  s.initials_backspace();
  s.initials_key('c');
  s.initials_key('d');  // three at most
  EXPECT_EQ(s.initials(), "ABC");
  s.initials_done(true);
  EXPECT_FALSE(s.entering_initials());
  EXPECT_EQ(s.balls_recorded(), 1);
  const auto recs = read_scores(o.scores_path);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].initials, "ABC");
  ASSERT_TRUE(s.bests().game.has_value());
  EXPECT_EQ(s.bests().game->shown_name(), "ABC");
  EXPECT_EQ(s.bests().game->score, s.game().score());
  // Another game: among the top ten, so it asks too.
  s.launch_key();  // a new game
  s.launch_key();
  s.advance(1.05);
  s.launch_release();
  // Played out: a ball it shoots again (an extra ball earned) is plunged again too.
  for (int k = 0; k < 10 && !s.game().game_over(); ++k) {
    run_until(
        s, [&] { return s.game().game_over() || s.game().waiting_for_launch(); }, 600);
    if (s.game().waiting_for_launch()) full_plunge(s);
  }
  ASSERT_TRUE(s.game().game_over());
  // Any game among the top ten asks (the table has one game before it): first, or second.
  EXPECT_EQ(s.entering_initials(), s.game().score() > 0);
  if (s.game().score() > 0) {
    EXPECT_EQ(s.initials_rank(), s.game().score() > s.bests().game->score ? 1 : 2);
  }
}

TEST(Session, TheGameInProgressIsNoHighGameYetItsBallsAreBestBalls) {
  const std::string dir = fresh_dir("progress");
  Session s(arcade(dir));  // 3 balls
  full_plunge(s);
  ASSERT_TRUE(until_the_first_ball_ends(s));
  ASSERT_GT(s.game().score(), 0);
  EXPECT_FALSE(s.bests().game.has_value()) << "one ball of three is not a game";
  ASSERT_TRUE(s.bests().ball.has_value());
  EXPECT_EQ(s.bests().ball->score, s.game().ball_scores()[0]);
}

TEST(Session, QuittingDuringTheInitialsStillSavesTheGame) {
  SessionOptions o = one_ball("quit");
  {
    Session s(o);
    full_plunge(s);
    ASSERT_TRUE(until_game_over(s));
    ASSERT_TRUE(s.entering_initials());
    s.advance(kInitialsGraceSeconds);
    s.initials_key('z');
  }  // the window closed: finish()
  const auto recs = read_scores(o.scores_path);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].initials, "Z");
}

TEST(Session, HelpPausesAPersonsBallAndClosingItResumes) {
  Session s(arcade(fresh_dir("help")));
  full_plunge(s);
  ASSERT_TRUE(s.game().ball_in_play());
  s.toggle_help();
  EXPECT_TRUE(s.paused());
  const auto steps = s.game().world().steps();
  EXPECT_EQ(s.advance(5.0), 0);
  EXPECT_EQ(s.game().world().steps(), steps) << "the ball does not drain behind the panel";
  s.toggle_help();
  EXPECT_FALSE(s.paused());
  // Paused by P first: closing the help leaves it paused.
  s.toggle_pause();
  s.toggle_help();
  s.toggle_help();
  EXPECT_TRUE(s.paused());
}

// The keys a player tries to leave the help with: P resumes and closes it (the ball never
// runs behind the panel), Esc closes it instead of quitting, and quits only once it is gone.
TEST(Session, PAndEscLeaveTheHelpPanelWithoutABallBehindItOrAQuit) {
  Session s(arcade(fresh_dir("help-keys")));
  full_plunge(s);
  ASSERT_TRUE(s.game().ball_in_play());
  s.toggle_help();
  ASSERT_TRUE(s.help() && s.paused());
  s.toggle_pause();
  EXPECT_FALSE(s.paused());
  EXPECT_FALSE(s.help()) << "resumed with the help still over the table";
  s.toggle_help();
  ASSERT_TRUE(s.help() && s.paused());
  s.quit_key();
  EXPECT_FALSE(s.help());
  EXPECT_FALSE(s.paused()) << "Esc closes the help as F1 does, resuming what it paused";
  EXPECT_FALSE(s.quit_requested());
  s.quit_key();
  EXPECT_TRUE(s.quit_requested());
}

TEST(Session, AScoresFileThatCannotBeWrittenIsSaidInTheSession) {
  const std::string dir = fresh_dir("unwritable");
  std::ofstream(dir + "/file") << "x";
  SessionOptions o = arcade(dir);
  o.scores_path = dir + "/file/scores.csv";  // under a file: cannot be created
  o.replays_dir.clear();
  std::vector<std::string> warnings;
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  Session s(o);
  full_plunge(s);
  ASSERT_TRUE(until_the_first_ball_ends(s));
  EXPECT_NE(s.save_error().find("scores not saved"), std::string::npos) << s.save_error();
  EXPECT_NE(s.save_error().find("file"), std::string::npos) << s.save_error();
  EXPECT_NE(s.status().find("save_error=1"), std::string::npos);
  EXPECT_FALSE(warnings.empty()) << "and on stderr";
}

}  // namespace
}  // namespace pinball::view
