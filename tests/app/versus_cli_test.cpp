// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball versus` and `pinball replay` as a user runs them (no display needed: offscreen,
// headless --check, --list), and the table names a typo gets a suggestion for.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "../test_tables.hpp"
#include "cli_run.hpp"
#include "pinball/game/replay.hpp"
#include "pinball/physics/table_loader.hpp"

namespace {

using pinball_test::run;
using pinball_test::run_cmd;
using pinball_test::scratch_dir;
using pinball_test::slurp;

// A person-like ball on the arcade table, recorded as the front end records one.
pinball::Replay recorded_ball() {
  const pinball::TableSpec t = pinball::load_table(pinball::testing_support::shipped("arcade"));
  pinball::Game g(t, 1, 3);
  pinball::BallRecorder rec(g);
  g.world().set_time_limit(1800);
  rec.begin(12345);
  g.launch(0.8);
  for (int i = 0; g.ball_in_play() && i < 200000; ++i) {
    if (i % 700 == 300) g.press(pinball::kLeft, true);
    if (i % 700 == 380) g.press(pinball::kLeft, false);
    if (i == 2000) g.nudge(1);
    if (g.ball_in_play()) g.step();
  }
  return rec.finish("ann", "2026-12-12T10:00:00Z", "g1", 1);
}

TEST(TableNames, AMistypedTableNameGetsADidYouMean) {
  for (const char* cmd : {"eval --balls 1 --table composit", "play --table composit",
                          "versus --agent cheat --table arcad", "compare --table singel"}) {
    const auto r = run(std::string(cmd));
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("did you mean "), std::string::npos) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("arcade, comet, composite, single"), std::string::npos) << r.out;
  }
  const auto r = run("eval --balls 1 --table composit");
  EXPECT_NE(r.out.find("no table 'composit'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean composite?"), std::string::npos) << r.out;
  const auto far = run("eval --balls 1 --table xyzzyplugh");
  EXPECT_EQ(far.code, 2);
  EXPECT_EQ(far.out.find("did you mean"), std::string::npos) << "no near name: " << far.out;
}

TEST(ReplayCli, ARecordedBallReplaysHeadlessToTheSameBall) {
  const pinball::Replay r = recorded_ball();
  ASSERT_GT(r.ticks, 500u);
  const std::string file = scratch_dir() + "/ann.replay";
  pinball::save_replay(file, r);
  const auto ok = run("replay " + file + " --check");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(
      ok.out.find(std::to_string(r.score) + " points in " + std::to_string(r.ticks) + " steps"),
      std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("the same ball"), std::string::npos) << ok.out;
  // Offscreen, with no display: the replay drawn to a PNG.
  const auto shot =
      run_cmd("env -u DISPLAY " + std::string(PINBALL_BINARY) + " replay " + file +
              " --screenshot " + scratch_dir() + "/replay.png --frames 120 --size 300x600");
  EXPECT_EQ(shot.code, 0) << shot.out;
  EXPECT_EQ(slurp(scratch_dir() + "/replay.png").substr(1, 3), "PNG");
}

TEST(ReplayCli, AReplayOnAChangedTableIsRefusedWithAClearMessage) {
  pinball::Replay r = recorded_ball();
  // The arcade table as it was: a copy of its file with one bumper worth more.
  const std::string table = scratch_dir() + "/arcade.toml";
  std::string text = slurp(pinball::testing_support::shipped("arcade"));
  const auto at = text.find("points = 50\n");  // lane A's
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 9, "1");  // "points = 50" becomes "points = 150"
  std::ofstream(table) << text;
  const std::string file = scratch_dir() + "/changed.replay";
  pinball::save_replay(file, r);
  const auto refused = run("replay " + file + " --check --table " + table);
  EXPECT_EQ(refused.code, 2) << refused.out;
  EXPECT_NE(refused.out.find("the table has changed since"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("refused"), std::string::npos) << refused.out;
  const auto other = run("replay " + file + " --check --table single");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("not on 'single'"), std::string::npos) << other.out;
  std::ofstream(scratch_dir() + "/junk.replay") << "hello\n";
  const auto junk = run("replay " + scratch_dir() + "/junk.replay --check");
  EXPECT_EQ(junk.code, 2);
  EXPECT_NE(junk.out.find("junk.replay:1: not a pinball replay"), std::string::npos) << junk.out;
}

TEST(ReplayCli, BestAndLatestAreFoundBesideTheScoresFile) {
  const std::string scores = scratch_dir() + "/kept/scores.csv";
  pinball::Replay r = recorded_ball();
  const std::string replays = pinball::replay_dir_for(scores);
  EXPECT_EQ(replays, scratch_dir() + "/kept/replays");
  const std::int64_t best = r.score;
  pinball::store_replay(replays, r);
  pinball::Replay worse = r;  // a later, lower (made-up: --check would refuse it) entry
  worse.time = "2026-12-13T10:00:00Z";
  worse.score = best - 1;
  worse.final_hash ^= 1;
  pinball::store_replay(replays, worse);
  const auto list = run("replay --list --scores " + scores);
  EXPECT_EQ(list.code, 0) << list.out;
  EXPECT_NE(list.out.find("2026-12-12T10:00:00Z"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("2026-12-13T10:00:00Z"), std::string::npos) << list.out;
  const auto found = run("replay --player ann --check --scores " + scores);
  EXPECT_EQ(found.code, 0) << "the best is the real one: " << found.out;
  const auto latest = run("replay --player ann --latest --check --scores " + scores);
  EXPECT_EQ(latest.code, 1) << "the latest is the made-up one, which does not replay: "
                            << latest.out;
  EXPECT_NE(latest.out.find("NOT the same ball"), std::string::npos) << latest.out;
  const auto none = run("replay --player nobody --scores " + scores);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("no replay of nobody"), std::string::npos) << none.out;
}

TEST(VersusCli, OffscreenNoDisplayAndAnUntrainedLearner) {
  const auto shot = run_cmd("env -u DISPLAY " + std::string(PINBALL_BINARY) +
                            " versus --agent cheat --seed 2 --scores " + scratch_dir() + "/v.csv" +
                            " --screenshot " + scratch_dir() + "/versus.png --size 300x600");
  EXPECT_EQ(shot.code, 0) << shot.out;
  EXPECT_EQ(slurp(scratch_dir() + "/versus.png").substr(1, 3), "PNG");
  // In a window, without a display: the error alone, no banner first.
  const auto nodisplay = run_cmd("env -u DISPLAY " + std::string(PINBALL_BINARY) +
                                 " versus --agent cheat --scores " + scratch_dir() + "/v.csv");
  EXPECT_EQ(nodisplay.code, 2) << nodisplay.out;
  EXPECT_EQ(nodisplay.out.find("F1 for the keys"), std::string::npos) << nodisplay.out;
  EXPECT_NE(nodisplay.out.find("DISPLAY is not set"), std::string::npos) << nodisplay.out;
  const auto learner = run("versus --agent q --scores " + scratch_dir() + "/v.csv");
  EXPECT_EQ(learner.code, 2) << learner.out;
  EXPECT_NE(learner.out.find("--load FILE"), std::string::npos) << learner.out;
  const auto unknown = run("versus --agent nobody --scores " + scratch_dir() + "/v.csv");
  EXPECT_EQ(unknown.code, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("nobody"), std::string::npos) << unknown.out;
}

}  // namespace
