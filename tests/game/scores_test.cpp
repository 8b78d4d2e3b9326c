// The human scores file: appends only, survives damage, finds the high score per table.
#include "pinball/game/scores.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pinball {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/scores_" + name + "_" + std::to_string(getpid());
  std::filesystem::remove_all(d);
  return d;
}

ScoreRecord rec(const std::string& player, const std::string& table, std::int64_t s) {
  return ScoreRecord{"2026-12-12T10:00:00Z", player, table, s};
}

TEST(Scores, FirstAppendCreatesDirectoriesAndHeaderLaterAppendsOnlyAddLines) {
  const std::string path = fresh_dir("create") + "/deep/er/scores.csv";
  append_score(path, rec("ann", "single", 12));
  EXPECT_EQ(slurp(path), "time,player,table,ball_score\n2026-12-12T10:00:00Z,ann,single,12\n");
  const std::string before = slurp(path);
  append_score(path, rec("bob", "composite", 104));
  const std::string after = slurp(path);
  ASSERT_EQ(after.substr(0, before.size()), before) << "earlier lines are never rewritten";
  EXPECT_EQ(after.substr(before.size()), "2026-12-12T10:00:00Z,bob,composite,104\n");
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
  const std::string dir = fresh_dir("damaged");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/s.csv";
  std::ofstream(path) << "time,player,table,ball_score\n"
                         "2026-12-12T10:00:00Z,ann,single,12\n"
                         "garbage\n"
                         "2026-12-12T10:00:00Z,bob,single,notanumber\n"
                         "yesterday,bob,single,5\n"
                         "2026-12-12T10:00:00Z,\"open quote,single,5\n"
                         "2026-12-12T10:00:00Z,cat,single,30\n"
                         "2026-12-12T10:00:00Z,dan,sing";  // torn last write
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

TEST(Scores, HighScoreIsPerTable) {
  const std::vector<ScoreRecord> rs = {rec("ann", "single", 12), rec("bob", "single", 30),
                                       rec("cat", "composite", 200), rec("dan", "single", 18)};
  auto h = high_score(rs, "single");
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->score, 30);
  EXPECT_EQ(h->player, "bob");
  EXPECT_EQ(high_score(rs, "composite")->score, 200);
  EXPECT_FALSE(high_score(rs, "other").has_value());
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
  std::filesystem::create_directories(dir);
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
