// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// train / eval --load / agents / plot / compare as a user runs them: real processes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"

namespace {

using pinball_test::Result;
using pinball_test::run;
using pinball_test::scratch_dir;
using pinball_test::slurp;

const std::string kSmall = " --set nvx=5 --set nvy=5";

TEST(TrainCli, TrainsSavesCurveAndEvalLoadsIt) {
  const std::string agent = scratch_dir() + "/q.agent", curve = scratch_dir() + "/q.csv";
  const Result t = run("train --agent q --table single --balls 300 --seed 4 --block 100 --save " +
                       agent + " --curve " + curve + kSmall);
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("seed 4"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("balls/s"), std::string::npos) << t.out;
  const std::string csv = slurp(curve);
  EXPECT_EQ(csv.rfind("balls,mean_score\n100,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  const Result e = run("eval --load " + agent + " --table single --balls 50 --seed 2 --json");
  ASSERT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("\"agent\": \"q\""), std::string::npos) << e.out;
  // The wrong table, the wrong kind, and a damaged file are clear errors.
  const Result wt = run("eval --load " + agent + " --table composite --balls 5");
  EXPECT_EQ(wt.code, 2);
  EXPECT_NE(wt.out.find("was trained on table 'single'"), std::string::npos) << wt.out;
  const Result wk = run("eval --agent switched-q --load " + agent + " --table single --balls 5");
  EXPECT_EQ(wk.code, 2);
  EXPECT_NE(wk.out.find("holds a 'q' agent"), std::string::npos) << wk.out;
  std::string bytes = slurp(agent);
  bytes.resize(bytes.size() - 100);
  std::ofstream(scratch_dir() + "/cut.agent", std::ios::binary) << bytes;
  const Result cut = run("eval --load " + scratch_dir() + "/cut.agent --table single --balls 5");
  EXPECT_EQ(cut.code, 2);
  EXPECT_NE(cut.out.find("checksum"), std::string::npos) << cut.out;
}

TEST(TrainCli, ResumedRunEqualsTheUninterruptedRunByteForByte) {
  const std::string whole = scratch_dir() + "/whole.agent", part = scratch_dir() + "/part.agent";
  const std::string base = " --agent switched-q --table composite --seed 9 --block 50" + kSmall;
  ASSERT_EQ(run("train --balls 200 --save " + whole + base).code, 0);
  ASSERT_EQ(run("train --balls 120 --save " + part + base).code, 0);
  const Result r = run("train --balls 200 --resume --table composite --save " + part);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("balls 120..200"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(whole), slurp(part));
  // Resuming with another seed is refused.
  EXPECT_EQ(run("train --balls 300 --resume --seed 1 --table composite --save " + part).code, 2);
  // So is another block, even the default's value given explicitly (the run's block is 50).
  const Result b = run("train --balls 300 --resume --block 1000 --table composite --save " + part);
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(b.out.find("block of 50"), std::string::npos) << b.out;
  EXPECT_EQ(run("train --balls 250 --resume --block 50 --table composite --save " + part).code, 0);
}

TEST(TrainCli, GreedyCurveLeavesTheAgentUnchangedAndResumesToTheSameFile) {
  const std::string base = " --agent q --table single --seed 2 --block 20" + kSmall;
  const std::string plain = scratch_dir() + "/g_plain.agent",
                    whole = scratch_dir() + "/g_whole.agent",
                    part = scratch_dir() + "/g_part.agent";
  const std::string gw = scratch_dir() + "/g_whole.csv", gp = scratch_dir() + "/g_part.csv";
  ASSERT_EQ(run("train --balls 100 --save " + plain + base).code, 0);
  const std::string greedy = " --greedy-every 40 --greedy-balls 10 --greedy-curve ";
  const Result w = run("train --balls 100 --save " + whole + base + greedy + gw);
  ASSERT_EQ(w.code, 0) << w.out;
  EXPECT_NE(w.out.find("10 held-out balls"), std::string::npos) << w.out;
  // The greedy points change nothing in the agent: byte for byte the file of a plain run.
  EXPECT_EQ(slurp(whole), slurp(plain));
  const std::string csv = slurp(gw);
  EXPECT_EQ(csv.rfind("balls,greedy_mean_score,held_out_balls\n0,", 0), 0u) << csv;
  for (const char* row : {"\n40,", "\n80,"})
    EXPECT_NE(csv.find(row), std::string::npos) << row << csv;
  EXPECT_EQ(csv.find("\n100,"), std::string::npos) << csv;  // not a multiple of 40
  // Stopped at 60 balls and continued to 100: the same curve and the same agent.
  ASSERT_EQ(run("train --balls 60 --save " + part + base + greedy + gp).code, 0);
  ASSERT_EQ(run("train --balls 100 --resume --table single --save " + part + greedy + gp).code, 0);
  EXPECT_EQ(slurp(gp), csv);
  EXPECT_EQ(slurp(part), slurp(whole));
  // Resuming with another number of held-out balls is refused; so is no --greedy-curve.
  const Result other = run("train --balls 120 --resume --table single --save " + part +
                           " --greedy-every 40 --greedy-balls 11 --greedy-curve " + gp);
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("10 held-out balls"), std::string::npos) << other.out;
  const Result none = run("train --balls 10 --save " + scratch_dir() + "/g_none.agent" + base +
                          " --greedy-every 5");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("--greedy-curve"), std::string::npos) << none.out;
}

// --best keeps the agent of the best greedy point: a small file (dqn: no replay) whose balls
// trained are those of the curve's best row, and the run's own --save is not changed by it.
TEST(TrainCli, BestKeepsTheAgentOfTheBestGreedyPoint) {
  const std::string save = scratch_dir() + "/b_run.agent", best = scratch_dir() + "/b_best.agent",
                    curve = scratch_dir() + "/b_greedy.csv",
                    plain = scratch_dir() + "/b_plain.agent";
  const std::string base =
      " --agent dqn --table single --seed 3 --set learn_start=64 --set batch=16"
      " --set hidden=16 --set replay=2000";
  const std::string greedy = " --greedy-every 30 --greedy-balls 20 --greedy-curve " + curve;
  ASSERT_EQ(run("train --balls 120 --save " + plain + base).code, 0);
  const Result r = run("train --balls 120 --save " + save + base + greedy + " --best " + best);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(save), slurp(plain));  // choosing a best point changes nothing in the run
  // The best row of the curve (the first of equal ones).
  std::istringstream rows(slurp(curve));
  std::string line;
  std::getline(rows, line);  // header
  long best_balls = -1;
  double best_mean = -1;
  int points = 0;
  while (std::getline(rows, line)) {
    const auto c1 = line.find(',');
    const long balls = std::stol(line.substr(0, c1));
    const double mean = std::stod(line.substr(c1 + 1));
    ++points;
    if (mean > best_mean) best_mean = mean, best_balls = balls;
  }
  EXPECT_EQ(points, 5);  // 0, 30, 60, 90, 120
  EXPECT_NE(r.out.find("best greedy point of this run: " + std::to_string(best_balls) + " balls"),
            std::string::npos)
      << r.out;
  const pinball::TableSpec t =
      pinball::load_table(std::string(PINBALL_TABLES_DIR) + "/single.toml");
  const pinball::LoadedAgent a = pinball::load_agent(best, t, "dqn");
  EXPECT_EQ(a.train.balls_done, best_balls);
  EXPECT_LT(slurp(best).size(), slurp(save).size());  // small: the replay is not in it
  // The best agent plays the held-out balls as the curve says.
  const Result e =
      run("eval --load " + best + " --table single --balls 20 --seed 29395908910085492");
  ASSERT_EQ(e.code, 0) << e.out;
  char want[64];
  std::snprintf(want, sizeof want, "mean score per ball  %.3f", best_mean);
  EXPECT_NE(e.out.find(want), std::string::npos) << want << "\n" << e.out;
  // Without greedy points there is nothing to choose among.
  const Result none =
      run("train --balls 10 --save " + scratch_dir() + "/b_none.agent" + base + " --best " + best);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("--best needs --greedy-every"), std::string::npos) << none.out;
}

TEST(TrainCli, NamesEveryLearningAgentWhenGivenOneThatDoesNotLearn) {
  const Result r = run("train --agent cheat --balls 10 --save " + scratch_dir() + "/c.agent");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("q, directed-q, switched-q, cq-l, tile-q or dqn"), std::string::npos)
      << r.out;
}

TEST(TrainCli, SigintSavesACheckpointThatResumes) {
  const std::string agent = scratch_dir() + "/int.agent";
  const std::string cmd = std::string(PINBALL_BINARY) +
                          " train --agent q --table single --balls 100000000 --seed 1 --save " +
                          agent + " --checkpoint-every 20" + kSmall;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The known point: its checkpoint at ball 20 is on disk (SIGINT is handled from before the
  // first save, at ball 0). There it is stopped, sent SIGINT and continued.
  const pinball::TableSpec table =
      pinball::load_table(std::string(PINBALL_TABLES_DIR) + "/single.toml");
  const bool reached =
      pinball_test::wait_until([&] { return pinball_test::checkpoint_at(agent, table, 20); }, 120);
  int status = 0;
  if (!reached || !pinball_test::signal_at_stop(pid, SIGINT, &status)) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << (reached ? "the run ended before the signal" : "no checkpoint at ball 20 in 120 s");
  }
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of exiting cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  pinball::LoadedAgent stopped;
  ASSERT_NO_THROW(stopped = pinball::load_agent(agent, table));
  EXPECT_GE(stopped.train.balls_done, 20);  // saved at the ball it stopped after
  const Result e = run("eval --load " + agent + " --table single --balls 5 --json");
  ASSERT_EQ(e.code, 0) << e.out;
  const Result r = run("train --balls 10 --resume --table single --save " + agent);
  EXPECT_EQ(r.code, 2) << "fewer balls than already trained";
  EXPECT_NE(r.out.find("fewer than"), std::string::npos) << r.out;
}

TEST(TrainCli, BadArgumentsExitTwo) {
  EXPECT_EQ(run("train --agent flail --balls 10 --save " + scratch_dir() + "/f.agent").code, 2);
  EXPECT_EQ(run("train --agent q --balls 10 --save /nonexistent-dir/x.agent").code, 2);
  EXPECT_EQ(
      run("train --agent q --balls 10 --save " + scratch_dir() + "/x.agent --set bogus=1").code, 2);
  EXPECT_EQ(run("train --agent q --balls -1 --save " + scratch_dir() + "/x.agent").code, 2);
  EXPECT_EQ(run("train --agent q --balls 10").code, 2);  // --save is required
  EXPECT_EQ(run("train --balls 10 --resume --save " + scratch_dir() + "/missing.agent").code, 2);
}

TEST(AgentsCli, ListsEveryAgentAndItsParameters) {
  const Result r = run("agents");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* s : {"do-nothing", "flail", "cheat", "q ", "directed-q", "switched-q", "alpha",
                        "gamma", "epsilon", "random_fraction", "switch_lr", "temperature"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
}

TEST(PlotCli, WritesAPngOfTheCurves) {
  const std::string a = scratch_dir() + "/a.csv", b = scratch_dir() + "/b.csv",
                    png = scratch_dir() + "/curves.png";
  std::ofstream(a) << "balls,mean_score\n100,1.5\n200,2.5\n300,3\n";
  std::ofstream(b) << "balls,mean_score\n100,0.5\n200,4\n";
  const Result r = run("plot " + a + " " + b + " --out " + png + " --labels one,two");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  std::ofstream(b) << "balls,mean_score\n100,zero\n";
  const Result bad = run("plot " + b + " --out " + png);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find(b + ":2: 'zero' is not a number"), std::string::npos) << bad.out;
  EXPECT_EQ(run("plot " + a + " --out /nonexistent-dir/x.png").code, 2);
}

TEST(CompareCli, AgentsAndHumansWithConfidenceIntervals) {
  const std::string scores = scratch_dir() + "/scores.csv", png = scratch_dir() + "/fig4.png";
  std::ofstream(scores) << "time,player,table,ball_score\n"
                        << "2026-12-12T10:00:00Z,ann,single,6\n"
                        << "2026-12-12T10:01:00Z,ann,single,0\n"
                        << "this line is damaged\n"
                        << "2026-12-12T10:02:00Z,bob,single,12\n"
                        << "2026-12-12T10:03:00Z,bob,composite,104\n";
  // Old-format lines (the speed was not recorded) count only when asked to.
  const Result r = run("compare --table single --balls 100 --old-lines --scores " + scores +
                       " --plot " + png + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"ann\", \"n\": 2, \"mean_score\": 3,"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"bob\", \"n\": 1, \"mean_score\": 12,"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"name\": \"cheat\", \"n\": 100"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
  const Result learner = run("compare --agents q --balls 10 --no-human");
  EXPECT_EQ(learner.code, 2);
  EXPECT_NE(learner.out.find("--load q=FILE"), std::string::npos) << learner.out;
}

// A shipped table's fingerprint as `check-table` prints it, in 16 hex digits as the front end
// records it in the scores file; empty (and a failure) if check-table does not print one.
std::string fingerprint_of(const std::string& table) {
  const Result check =
      run("check-table " + std::string(PINBALL_TABLES_DIR) + "/" + table + ".toml");
  const auto at = check.out.find("fingerprint ");
  EXPECT_NE(at, std::string::npos) << check.out;
  if (at == std::string::npos) return "";
  std::string fp = check.out.substr(at + 12, 16);
  fp.erase(fp.find_last_not_of(" \n)") + 1);
  while (fp.size() < 16) fp = "0" + fp;
  return fp;
}

// A scores file `name` in scratch_dir(): the header, then `lines`.
std::string scores_file(const std::string& name, const std::string& lines) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream(path)
      << "time,player,kind,table,fingerprint,game,ball,balls,speed,ball_score,game_score,initials\n"
      << lines;
  return path;
}

TEST(CompareCli, APersonsLineLeavesOutSlowBallsAndPairsVersusBalls) {
  // The shipped single table's fingerprint, as the front end records it.
  const std::string fp = fingerprint_of("single");
  ASSERT_FALSE(fp.empty());
  std::ostringstream f;
  auto line = [&](const std::string& who, const std::string& kind, const std::string& game,
                  int ball, const std::string& speed, int score) {
    f << "2026-12-12T10:00:00Z," << who << "," << kind << ",single," << fp << "," << game << ","
      << ball << ",3," << speed << "," << score << "," << score << ",\n";
  };
  line("ann", "person", "v1", 1, "1", 10);
  line("flail", "agent", "v1", 1, "1", 4);
  line("ann", "person", "v1", 2, "1", 6);
  line("flail", "agent", "v1", 2, "1", 6);
  line("ann", "person", "v1", 3, "1", 14);
  line("flail", "agent", "v1", 3, "1", 2);
  line("ann", "person", "g2", 1, "0.25", 90);  // slow motion: left out
  line("bob", "person", "g3", 1, "1", 3);
  const std::string scores = scores_file("scores_new.csv", f.str());
  const Result r =
      run("compare --table single --balls 20 --agents do-nothing --player ann "
          "--scores " +
          scores);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("  ann                   3     10.000"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("bob"), std::string::npos) << "--player picks: " << r.out;
  EXPECT_NE(r.out.find("left out of the people's figures: 1 ball played at a speed other than 1x"),
            std::string::npos)
      << r.out;
  // ann - flail on the same three balls: 6, 0, 12; mean 6, sd 6, t(2) = 4.303.
  EXPECT_NE(r.out.find("versus, on the same balls: ann - flail = 6.000 per ball, 95% CI -8.906 .. "
                       "20.906 (3 balls: few balls, a wide CI)"),
            std::string::npos)
      << r.out;
  const Result both =
      run("compare --table single --balls 20 --agents do-nothing --player ann "
          "--player bob --scores " +
          scores);
  EXPECT_NE(both.out.find("  bob                   1"), std::string::npos) << both.out;
  // Issue 29, bug 2: with no --table, compare takes the table of the last person's ball (here
  // single, where ann played), and says so; with nothing recorded, the paper's single table.
  const Result guess = run("compare --balls 5 --agents do-nothing --player ann --scores " + scores);
  ASSERT_EQ(guess.code, 0) << guess.out;
  EXPECT_NE(guess.out.find("no --table given: 'single', the table of the last person's ball"),
            std::string::npos)
      << guess.out;
  EXPECT_NE(guess.out.find("  ann                   3     10.000"), std::string::npos) << guess.out;
}

TEST(CompareCli, WithNoTableItUsesTheTableThePersonLastPlayed) {
  const std::string fp = fingerprint_of("arcade");
  ASSERT_FALSE(fp.empty());
  std::ostringstream lines;
  lines << "2026-12-12T10:00:00Z,cy,person,single,0000000000000001,g1,1,3,1,7,7,\n";
  lines << "2026-12-12T11:00:00Z,cy,person,arcade," << fp << ",g2,1,3,1,4200,4200,\n";
  lines << "2026-12-12T11:01:00Z,flail,agent,single,0000000000000001,g3,1,3,1,5,5,\n";
  const std::string scores = scores_file("scores_arcade.csv", lines.str());
  const Result r = run("compare --balls 5 --agents do-nothing --player cy --scores " + scores);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("no --table given: 'arcade'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("table 'arcade'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4200.000"), std::string::npos) << "cy's arcade ball is found: " << r.out;
  const Result none = run("compare --balls 5 --agents do-nothing --no-human");
  ASSERT_EQ(none.code, 0) << none.out;
  EXPECT_NE(none.out.find("no --table given: 'single', the paper's table"), std::string::npos)
      << none.out;
}

}  // namespace

namespace {

TEST(WatchCli, LearnsLiveIntoItsFileAndLoadsItBack) {
  // Offscreen (--screenshot), so no display is needed: 600 frames at 16x is 160 s of play.
  const std::string agent = scratch_dir() + "/live.agent";
  const Result w = run("watch --table single --agent q --learn --load " + agent +
                       " --speed 16 --frames 600 "
                       "--screenshot " +
                       scratch_dir() + "/live.png");
  ASSERT_EQ(w.code, 0) << w.out;
  const Result e = run("eval --load " + agent + " --table single --balls 5 --json");
  ASSERT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("\"agent\": \"q\""), std::string::npos) << e.out;
  // Watching a trained file without --learn leaves it untouched.
  const std::string before = slurp(agent);
  ASSERT_EQ(run("watch --table single --agent q --load " + agent + " --frames 60 --screenshot " +
                scratch_dir() + "/w.png")
                .code,
            0);
  EXPECT_EQ(slurp(agent), before);
  EXPECT_EQ(run("watch --agent q --learn --frames 1 --screenshot " + scratch_dir() + "/w.png").code,
            2);
  EXPECT_EQ(run("watch --agent flail --learn --load " + scratch_dir() +
                "/f.agent --frames 1 --screenshot " + scratch_dir() + "/w.png")
                .code,
            2);
}

}  // namespace
