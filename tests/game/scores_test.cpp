// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The human scores file: appends only, survives damage, finds the high score per table.
#include "pinball/game/scores.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_files.hpp"

namespace pinball {
namespace {

using pinball_test::slurp;

std::string fresh_dir(const std::string& name) {
  return pinball_test::fresh_dir("scores_" + name);
}

// A scores file holding `text`, in a fresh folder of its own.
std::string scores_file(const std::string& name, const std::string& text) {
  const std::string path = fresh_dir(name) + "/s.csv";
  std::ofstream(path) << text;
  return path;
}

ScoreRecord rec(const std::string& player, const std::string& table, std::int64_t s) {
  return ScoreRecord{"2026-12-12T10:00:00Z", player, table, s};
}

// A ball as the front end records it: every field filled in.
ScoreRecord full(const std::string& player, std::int64_t ball_score, std::int64_t game_score,
                 const std::string& game, int ball, double speed = 1,
                 PlayerKind kind = PlayerKind::kPerson) {
  ScoreRecord r = rec(player, "arcade", ball_score);
  r.kind = kind;
  r.fingerprint = 0x00c0ffee12345678ull;
  r.game = game;
  r.ball = ball;
  r.balls = 3;
  r.speed = speed;
  r.game_score = game_score;
  return r;
}
constexpr std::uint64_t kFp = 0x00c0ffee12345678ull;

TEST(Scores, FirstAppendCreatesDirectoriesAndHeaderLaterAppendsOnlyAddLines) {
  const std::string path = fresh_dir("create") + "/deep/er/scores.csv";
  append_score(path, full("ann", 12, 12, "g1", 1));
  EXPECT_EQ(slurp(path),
            "time,player,kind,table,fingerprint,game,ball,balls,speed,ball_score,game_score,"
            "initials\n"
            "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g1,1,3,1,12,12,\n");
  const std::string before = slurp(path);
  ScoreRecord r = full("bob", 104, 130, "g2", 2, 0.25);
  r.initials = "BOB";
  append_score(path, r);
  const std::string after = slurp(path);
  ASSERT_EQ(after.substr(0, before.size()), before) << "earlier lines are never rewritten";
  EXPECT_EQ(after.substr(before.size()),
            "2026-12-12T10:00:00Z,bob,person,arcade,00c0ffee12345678,g2,2,3,0.25,104,130,BOB\n");
}

TEST(Scores, EveryFieldOfTheNewFormatRoundTrips) {
  ScoreRecord r = full("cheat", 7, 19, "20261212T100000Z-42-1", 3, 64, PlayerKind::kAgent);
  r.initials = "AB";
  const auto back = parse_score_line(format_score_line(r));
  ASSERT_TRUE(back.has_value()) << format_score_line(r);
  EXPECT_EQ(back->player, "cheat");
  EXPECT_EQ(back->kind, PlayerKind::kAgent);
  EXPECT_EQ(back->table, "arcade");
  EXPECT_EQ(back->fingerprint, kFp);
  EXPECT_EQ(back->game, r.game);
  EXPECT_EQ(back->ball, 3);
  EXPECT_EQ(back->balls, 3);
  EXPECT_EQ(back->speed, 64);
  EXPECT_EQ(back->ball_score, 7);
  EXPECT_EQ(back->game_score, 19);
  EXPECT_EQ(back->initials, "AB");
  EXPECT_FALSE(back->old_format());
  // What was not recorded stays so: empty fields, read back as such.
  const std::string line = format_score_line(rec("ann", "single", 5));
  EXPECT_EQ(line, "2026-12-12T10:00:00Z,ann,person,single,,,,,,5,,");
  const auto unknown = parse_score_line(line);
  ASSERT_TRUE(unknown.has_value());
  EXPECT_FALSE(unknown->fingerprint.has_value());
  EXPECT_FALSE(unknown->game_score.has_value());
  EXPECT_TRUE(unknown->old_format());
}

TEST(Scores, AnOldFileIsReadAndNewLinesAreAppendedUnderItsHeader) {
  const std::string path = scores_file("old",
                                       "time,player,table,ball_score\n"
                                       "2026-12-12T10:00:00Z,ann,single,12\n"
                                       "2026-12-12T10:01:00Z,bob,arcade,30\n");
  append_score(path, full("cat", 40, 40, "g", 1));
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("time,player,table,ball_score\n2026-12-12T10:00:00Z,ann,single,12\n", 0), 0u)
      << "the old lines and header are left as they were";
  const auto rs = read_scores(path, [](const std::string& w) { ADD_FAILURE() << w; });
  ASSERT_EQ(rs.size(), 3u);
  EXPECT_EQ(rs[0].player, "ann");
  EXPECT_EQ(rs[0].ball_score, 12);
  EXPECT_EQ(rs[0].kind, PlayerKind::kPerson) << "the old format recorded people only";
  EXPECT_TRUE(rs[0].old_format());
  EXPECT_EQ(rs[1].table, "arcade");
  EXPECT_FALSE(rs[2].old_format());
  EXPECT_EQ(rs[2].game_score, 40);
}

TEST(Scores, DamagedNewFormatLinesAreSkipped) {
  const std::string good = "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,1,12,12,";
  ASSERT_TRUE(parse_score_line(good).has_value());
  for (const std::string bad : {
           "2026-12-12T10:00:00Z,ann,robot,arcade,00c0ffee12345678,g,1,3,1,12,12,",      // kind
           "2026-12-12T10:00:00Z,ann,person,arcade,c0ffee,g,1,3,1,12,12,",               // short fp
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee1234567z,g,1,3,1,12,12,",     // hex
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,0,3,1,12,12,",     // ball 0
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,fast,12,12,",  // speed
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,-1,12,12,",    // speed
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,1,12,-4,",     // total
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,1,12,12,abc",  // case
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,1,12,12,ABCD",
           "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3,1,12,12",  // 11 fields
           "2026-12-12T10:00:00Z,,person,arcade,00c0ffee12345678,g,1,3,1,12,12,",    // player
       }) {
    EXPECT_FALSE(parse_score_line(bad).has_value()) << bad;
  }
}

TEST(Scores, ANewFormatLineTornAfterEightFieldsStillCannotParseOnceEnded) {
  // The one cut that the four closing fields bring back to twelve: "torn" lands in the
  // speed field, which must be a number.
  const std::string path =
      scores_file("torn8", std::string(kScoresHeader) + "\n" +
                               "2026-12-12T10:00:00Z,ann,person,arcade,00c0ffee12345678,g,1,3");
  append_score(path, full("eve", 9, 9, "h", 1));
  int warnings = 0;
  const auto rs = read_scores(path, [&](const std::string&) { ++warnings; });
  ASSERT_EQ(rs.size(), 1u) << slurp(path);
  EXPECT_EQ(rs[0].player, "eve");
  EXPECT_EQ(warnings, 1);
}

TEST(Scores, RoundTripsAwkwardNames) {
  const std::string path = fresh_dir("names") + "/s.csv";
  for (const char* name : {"plain", "with, comma", "say \"hi\"", "new\nline"}) {
    append_score(path, rec(name, "single", 7));
  }
  const auto rs = read_scores(path, [](const std::string& w) { ADD_FAILURE() << w; });
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_EQ(rs[0].player, "plain");
  EXPECT_EQ(rs[1].player, "with, comma");
  EXPECT_EQ(rs[2].player, "say \"hi\"");
  EXPECT_EQ(rs[3].player, "new line") << "control characters become spaces";
}

TEST(Scores, DamagedLinesAreSkippedWithAWarningNamingTheLine) {
  const std::string path = scores_file("damaged",
                                       "time,player,table,ball_score\n"
                                       "2026-12-12T10:00:00Z,ann,single,12\n"
                                       "garbage\n"
                                       "2026-12-12T10:00:00Z,bob,single,notanumber\n"
                                       "yesterday,bob,single,5\n"
                                       "2026-12-12T10:00:00Z,\"open quote,single,5\n"
                                       "2026-12-12T10:00:00Z,cat,single,30\n"
                                       "2026-12-12T10:00:00Z,dan,sing");  // torn last write
  std::vector<std::string> warnings;
  auto rs = read_scores(path, [&](const std::string& w) { warnings.push_back(w); });
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[1].player, "cat");
  ASSERT_EQ(warnings.size(), 5u);
  EXPECT_EQ(warnings[0], path + ":3: damaged line skipped");

  // Appending after a torn line starts a new line, so the new record is intact.
  append_score(path, rec("eve", "single", 9));
  rs = read_scores(path);
  ASSERT_EQ(rs.size(), 3u);
  EXPECT_EQ(rs[2].player, "eve");
  EXPECT_EQ(rs[2].ball_score, 9);
}

TEST(Scores, MissingFileIsNoRecords) {
  EXPECT_TRUE(read_scores(fresh_dir("missing") + "/nope.csv").empty());
}

TEST(Scores, HighGameIsTheBestGameTotalAndBestBallTheBestSingleBall) {
  // ann's game: 18 + 6 = 24 (the bug this replaced showed "HIGH 18" for it); bob: one ball of
  // 20 in a game of 20.
  std::vector<ScoreRecord> rs = {full("ann", 18, 18, "g1", 1), full("ann", 6, 24, "g1", 2),
                                 full("ann", 0, 24, "g1", 3),  full("bob", 20, 20, "g2", 1),
                                 full("bob", 0, 20, "g2", 2),  full("bob", 0, 20, "g2", 3)};
  rs.back().initials = "BOB";
  BestScores b = best_scores(rs, "arcade", kFp, 3);
  ASSERT_TRUE(b.game.has_value());
  EXPECT_EQ(b.game->score, 24);
  EXPECT_EQ(b.game->player, "ann");
  EXPECT_EQ(b.game->shown_name(), "ann");
  ASSERT_TRUE(b.ball.has_value());
  EXPECT_EQ(b.ball->score, 20);
  EXPECT_EQ(b.ball->player, "bob");
  // Other tables, versions and game lengths have their own.
  EXPECT_FALSE(best_scores(rs, "single", kFp, 3).game.has_value());
  EXPECT_FALSE(best_scores(rs, "arcade", kFp + 1, 3).ball.has_value());
  EXPECT_FALSE(best_scores(rs, "arcade", kFp, 5).game.has_value());
  EXPECT_EQ(best_scores(rs, "arcade", kFp, 5).ball->score, 20) << "a ball is a ball";
  // A game with one ball in slow motion does not count, nor its balls; nor an agent's.
  rs.push_back(full("cat", 50, 50, "g3", 1));
  rs.push_back(full("cat", 45, 95, "g3", 2, 0.25));
  rs.push_back(full("cheat", 500, 500, "g4", 1, 1, PlayerKind::kAgent));
  rs.push_back(rec("old", "arcade", 900));  // old format: speed not recorded
  b = best_scores(rs, "arcade", kFp, 3);
  EXPECT_EQ(b.game->score, 24);
  EXPECT_EQ(b.ball->score, 50) << "cat's first ball was at 1x";
  EXPECT_EQ(b.ball->player, "cat");
  // Initials entered for a game are shown instead of the name.
  rs.push_back(full("dee", 30, 30, "g5", 1));
  rs.push_back(full("dee", 0, 30, "g5", 2));
  rs.push_back(full("dee", 1, 31, "g5", 3));
  rs.back().initials = "DEE";
  b = best_scores(rs, "arcade", kFp, 3);
  EXPECT_EQ(b.game->score, 31);
  EXPECT_EQ(b.game->shown_name(), "DEE");
}

// A game or a ball of no points is nobody's best: no "HIGH GAME 0".
TEST(Scores, AGameOfNoPointsIsNoHighGame) {
  std::vector<ScoreRecord> rs = {full("ann", 0, 0, "g1", 1), full("ann", 0, 0, "g1", 2),
                                 full("ann", 0, 0, "g1", 3)};
  BestScores b = best_scores(rs, "arcade", kFp, 3);
  EXPECT_FALSE(b.game.has_value());
  EXPECT_FALSE(b.ball.has_value());
  rs.push_back(full("bob", 0, 0, "g2", 1));
  rs.push_back(full("bob", 7, 7, "g2", 2));
  rs.push_back(full("bob", 0, 7, "g2", 3));
  b = best_scores(rs, "arcade", kFp, 3);
  ASSERT_TRUE(b.game && b.ball);
  EXPECT_EQ(b.game->player, "bob");
  EXPECT_EQ(b.ball->score, 7);
}

// Issue 29: the high-score table, a table's top ten games with initials, best first.
TEST(Scores, TheTopTenRanksGamesBestFirstWithTheirInitials) {
  std::vector<ScoreRecord> rs;
  // Twelve one-ball games of 10, 20, ... 120 points, in a shuffled order; every third with
  // initials.
  const int order[] = {5, 11, 0, 7, 3, 9, 1, 10, 4, 8, 2, 6};
  for (const int k : order) {
    const std::string g = "g" + std::to_string(10 + k);
    rs.push_back(full("p" + std::to_string(k), 10 * (k + 1), 10 * (k + 1), g, 1));
    rs.back().balls = 1;
    if (k % 3 == 0) rs.back().initials = "I" + std::string(1, static_cast<char>('A' + k));
  }
  // What does not count is not ranked: an agent's, slow motion, another table, the old format.
  rs.push_back(full("cheat", 5000, 5000, "ga", 1, 1, PlayerKind::kAgent));
  rs.push_back(full("slow", 4000, 4000, "gb", 1, 0.5));
  rs.push_back(rec("old", "arcade", 3000));
  for (ScoreRecord& r : rs) r.balls = 1;
  const std::vector<HighScore> top = top_games(rs, "arcade", kFp, 1);
  ASSERT_EQ(top.size(), kTopGames) << "ten of the twelve";
  for (std::size_t i = 0; i < top.size(); ++i) {
    const int k = 11 - static_cast<int>(i);
    EXPECT_EQ(top[i].score, 10 * (k + 1)) << i;
    EXPECT_EQ(top[i].player, "p" + std::to_string(k)) << i;
    EXPECT_EQ(top[i].shown_name(),
              k % 3 == 0 ? "I" + std::string(1, static_cast<char>('A' + k)) : top[i].player)
        << i;
  }
  // The first is the HUD's high game.
  ASSERT_TRUE(best_scores(rs, "arcade", kFp, 1).game.has_value());
  EXPECT_EQ(best_scores(rs, "arcade", kFp, 1).game->game, top[0].game);
  EXPECT_EQ(top_games(rs, "arcade", kFp, 1, 3).size(), 3u);
  EXPECT_TRUE(top_games(rs, "single", kFp, 1).empty());
  // A new game's place: above the ones it beats, below those it ties.
  EXPECT_EQ(rank_among(1000, top), 1);
  EXPECT_EQ(rank_among(120, top), 2) << "a tie goes below";
  EXPECT_EQ(rank_among(35, top), 10);
  EXPECT_EQ(rank_among(30, top), 0) << "below the tenth";
  EXPECT_EQ(rank_among(0, {}), 0) << "no points, no place";
  EXPECT_EQ(rank_among(1, {}), 1) << "the first game of a table";
  // Equal totals: the earlier game (by id) first, as the high game always was.
  std::vector<ScoreRecord> tie = {full("zed", 50, 50, "g1", 1), full("amy", 50, 50, "g2", 1)};
  for (ScoreRecord& r : tie) r.balls = 1;
  const std::vector<HighScore> t = top_games(tie, "arcade", kFp, 1);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].player, "zed");
  EXPECT_EQ(best_scores(tie, "arcade", kFp, 1).game->player, "zed");
}

TEST(Scores, HumanUseSaysWhyALineIsLeftOut) {
  EXPECT_EQ(human_use(full("a", 1, 1, "g", 1), "arcade", kFp), HumanUse::kCounts);
  EXPECT_EQ(human_use(full("a", 1, 1, "g", 1), "single", kFp), HumanUse::kOtherTable);
  EXPECT_EQ(human_use(full("a", 1, 1, "g", 1), "arcade", 7), HumanUse::kOtherVersion);
  EXPECT_EQ(human_use(full("a", 1, 1, "g", 1, 2), "arcade", kFp), HumanUse::kOtherSpeed);
  EXPECT_EQ(human_use(full("a", 1, 1, "g", 1, 1, PlayerKind::kAgent), "arcade", kFp),
            HumanUse::kAgent);
  EXPECT_EQ(human_use(rec("a", "arcade", 1), "arcade", kFp), HumanUse::kSpeedUnknown);
}

TEST(Scores, DefaultPathFollowsXdgDataHomeThenHome) {
  const char* old_xdg = std::getenv("XDG_DATA_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  const char* old_home = std::getenv("HOME");
  const std::string saved_home = old_home ? old_home : "";
  setenv("XDG_DATA_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(default_scores_path(), "/tmp/xdg/pinball/scores.csv");
  setenv("XDG_DATA_HOME", "relative/ignored", 1);
  setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(default_scores_path(), "/home/someone/.local/share/pinball/scores.csv");
  if (old_xdg)
    setenv("XDG_DATA_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_DATA_HOME");
  if (old_home)
    setenv("HOME", saved_home.c_str(), 1);
  else
    unsetenv("HOME");
}

TEST(Scores, TimeIsIso8601Utc) {
  const std::string t = iso8601_utc_now();
  EXPECT_TRUE(parse_score_line(t + ",x,y,1").has_value()) << t;
  EXPECT_EQ(t.size(), 20u);
  EXPECT_EQ(t.back(), 'Z');
}

TEST(Scores, AppendToAnUnwritablePlaceThrowsNamingThePath) {
  const std::string dir = fresh_dir("ro");
  const std::string path = dir + "/file_not_dir/s.csv";
  std::ofstream(dir + "/file_not_dir") << "x";
  try {
    append_score(path, rec("ann", "single", 1));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("file_not_dir"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pinball
