// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Replays: a person-like ball (held flipper at the launch, a plunge, flips, nudges) recorded
// and played again gives the same score and the same final state, bit for bit; through the
// file format too; on a changed table it is refused; the store keeps the best and latest.
#include "pinball/game/replay.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../test_tables.hpp"
#include "pinball/core/check.hpp"
#include "pinball/core/rng.hpp"

namespace pinball {
namespace {

using testing_support::shipped;

// Plays one ball the way a person might: flips when the ball comes down near the flippers
// and holds the flipper a while (cradling), nudges now and then. Returns the ball's score.
std::int64_t play_like_a_person(Game& g, BallRecorder& rec, std::uint64_t seed, double plunge) {
  const TableSpec& t = g.table();
  g.world().set_time_limit(1800);
  g.press(kLeft, true);  // held while launching: the replay must start with it up
  rec.begin(seed);
  g.launch(plunge);
  int hold = 0, step = 0;
  while (g.ball_in_play() && step < 400000) {
    ++step;
    if (step == 30) g.press(kLeft, false);
    const Vec2 p = g.world().ball_position(), v = g.world().ball_velocity();
    if (hold > 0 && --hold == 0) {
      g.press(kLeft, false);
      g.press(kRight, false);
    } else if (hold == 0 && v.y() < 0 && p.y() < t.flippers[0].pivot.y() + 0.08) {
      const int side = p.x() < t.width / 2 ? kLeft : kRight;
      g.press(side, true);
      hold = 45 + step % 90;
    }
    if (step % 2500 == 1200) g.nudge(step % 3);
    if (g.ball_in_play()) g.step();
  }
  return g.ball_scores().back();
}

TEST(Replay, APersonLikeBallReplaysToTheSameScoreAndFinalState) {
  const TableSpec table = load_table(shipped("arcade"));
  Game g(table, 7, 3);
  BallRecorder rec(g);
  // Ball 1 is played (and recorded) first, so ball 2 starts mid-game: its ticks are counted
  // from its own launch and its world from its own seed.
  play_like_a_person(g, rec, derive_seed(99, 0), 1.0);
  rec.cancel();
  const std::int64_t score = play_like_a_person(g, rec, derive_seed(99, 1), 0.63);
  const std::uint64_t hash = g.world().state_hash();
  const Replay r = rec.finish("tester", "2026-12-12T10:00:00Z", "g1", 2);
  EXPECT_EQ(r.score, score);
  EXPECT_EQ(r.final_hash, hash);
  EXPECT_TRUE(r.held[kLeft]);
  EXPECT_FALSE(r.held[kRight]);
  ASSERT_FALSE(r.inputs.empty());
  EXPECT_EQ(r.inputs.front().kind, Input::Kind::kLaunch);
  EXPECT_EQ(r.inputs.front().tick, 0u);
  EXPECT_EQ(r.inputs.front().strength, 0.63);
  int flips = 0, nudges = 0;
  for (const Input& in : r.inputs) {
    flips += in.kind == Input::Kind::kFlipper;
    nudges += in.kind == Input::Kind::kNudge;
  }
  EXPECT_GT(flips, 4) << "the scripted person flipped";
  EXPECT_GT(nudges, 0) << "and nudged";
  EXPECT_GT(r.ticks, 1000u);
  EXPECT_GT(r.score, 0) << "a ball that scored: the replay must hit the same targets";
  // The scripted person's ball, exactly (it is seeded).
  EXPECT_EQ(r.score, 1340);
  EXPECT_EQ(r.ticks, 12077u);
  EXPECT_EQ(r.inputs.size(), 23u);

  const ReplayResult again = run_replay(r, table);
  EXPECT_EQ(again.score, score);
  EXPECT_EQ(again.ticks, r.ticks);
  EXPECT_EQ(again.final_hash, hash);
  EXPECT_TRUE(again.same);

  // Through the file format: the plunge strength and time limit are kept bit for bit.
  const Replay back = parse_replay(format_replay(r), "r.replay");
  EXPECT_EQ(format_replay(back), format_replay(r));
  EXPECT_TRUE(run_replay(back, table).same);

  // A different input is a different ball: the check can fail.
  Replay changed = r;
  changed.inputs.front().strength = 0.62;
  EXPECT_FALSE(run_replay(changed, table).same);
}

TEST(Replay, ATableChangedSinceTheRecordingIsRefusedWithAClearMessage) {
  const TableSpec table = load_table(shipped("arcade"));
  Game g(table, 3, 1);
  BallRecorder rec(g);
  play_like_a_person(g, rec, 5, 1.0);
  const Replay r = rec.finish("tester", "2026-12-12T10:00:00Z", "g", 1);
  TableSpec edited = table;
  edited.obstacles[0].points += 10;
  try {
    run_replay(r, edited);
    FAIL() << "a replay on a changed table must be refused";
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("table 'arcade'"), std::string::npos) << m;
    EXPECT_NE(m.find("has changed since"), std::string::npos) << m;
  }
  try {
    run_replay(r, load_table(shipped("single")));
    FAIL() << "another table must be refused";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("not on 'single'"), std::string::npos) << e.what();
  }
}

TEST(Replay, DamagedFilesAreRefusedNamingTheLine) {
  Replay r;
  r.table = "arcade";
  r.time_limit = 1800;
  r.carry = {2, 0, 1, 1, 0, 1, 0, 0, 0, 0};
  r.inputs = {Input{0, Input::Kind::kLaunch, 0, false, 0.5},
              Input{9, Input::Kind::kFlipper, 1, true, 1}};
  const std::string good = format_replay(r);
  EXPECT_NO_THROW(parse_replay(good, "x"));
  auto fails = [](const std::string& text, const std::string& says) {
    try {
      parse_replay(text, "x.replay");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails("hello\n", "x.replay:1: not a pinball replay");
  fails("pinball replay 9\n", "x.replay:1: replay format ' 9'");
  // Files of versions 1 (before the tilt rule changed) and 2 (before the carry line) are still
  // read, with no carry.
  std::string v1 = good;
  v1.replace(0, v1.find('\n'), "pinball replay 1");
  v1.erase(v1.find("carry "), v1.find('\n', v1.find("carry ")) - v1.find("carry ") + 1);
  EXPECT_EQ(parse_replay(v1, "v1.replay").version, 1);
  std::string v2 = v1;
  v2.replace(0, v2.find('\n'), "pinball replay 2");
  EXPECT_EQ(parse_replay(v2, "v2.replay").version, 2);
  EXPECT_TRUE(parse_replay(v2, "v2.replay").carry.empty());
  EXPECT_EQ(parse_replay(good, "v3.replay").version, kReplayVersion);
  EXPECT_EQ(parse_replay(good, "v3.replay").carry, r.carry);
  std::string carry = good;
  carry.replace(carry.find("carry "), 8, "carry 99");
  fails(carry, "carry: expected a count (at most 64)");
  fails(good.substr(0, good.size() - 4), "ends early");
  std::string bad = good;
  bad.replace(bad.find("9 flip 1 1"), 10, "9 flip 3 1");
  fails(bad, "not an input");
  bad = good;
  bad.replace(bad.find("launch 0x1p-1"), 13, "launch 7");
  fails(bad, "launch strength '7'");
}

TEST(Replay, TheStoreKeepsEachPlayersBestAndLatestOnly) {
  const std::string dir = ::testing::TempDir() + "/replays_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  Replay r;
  r.table = "arcade";
  r.time_limit = 1800;
  const int n = kKeepBestReplays + kKeepLatestReplays + 15;
  for (int i = 0; i < n; ++i) {
    r.player = "ann";
    r.score = (i * 37) % 101;  // the best are spread over time
    r.seed = static_cast<std::uint64_t>(i);
    char t[32];
    std::snprintf(t, sizeof t, "2026-12-12T10:%02d:%02dZ", i / 60, i % 60);
    r.time = t;
    store_replay(dir, r);
  }
  r.player = "bob";
  r.score = 1;
  store_replay(dir, r);
  const auto all = list_replays(dir, [](const std::string& w) { ADD_FAILURE() << w; });
  int ann = 0;
  for (const auto& e : all) ann += e.header.player == "ann";
  EXPECT_LE(ann, kKeepBestReplays + kKeepLatestReplays);
  EXPECT_GE(ann, kKeepLatestReplays);
  EXPECT_EQ(all.size() - static_cast<std::size_t>(ann), 1u) << "bob's own one is kept";
  const ReplayEntry best = find_replay(all, "ann", "arcade", true);
  EXPECT_EQ(best.header.score, 100);
  const ReplayEntry latest = find_replay(all, "ann", "", false);
  EXPECT_EQ(latest.header.seed, static_cast<std::uint64_t>(n - 1));
  EXPECT_TRUE(find_replay(all, "cat", "", true).path.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pinball
