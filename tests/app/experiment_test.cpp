// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The experiment runner on a tiny configuration, as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

using pinball_test::Result;
using pinball_test::run;
using pinball_test::slurp;

namespace fs = std::filesystem;

// Field `col` of data row `row` of a CSV file.
double csv_field(const fs::path& path, int row, int col) {
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i <= row; ++i) std::getline(in, line);
  std::stringstream ss(line);
  std::string f;
  for (int i = 0; i <= col; ++i) std::getline(ss, f, ',');
  return std::stod(f);
}

const std::string kArgs =
    " --table single --agents q,flail --seeds 1-2 --balls 200 --block 50 --eval-balls 100"
    " --jobs 2 --set q:nvx=3 --set q:nvy=3";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  return d;
}

TEST(Experiment, WritesEveryRunAndAnAggregateThatAgreesWithThem) {
  const fs::path d = fresh_dir("exp_a");
  const Result r = run("experiment --out " + d.string() + kArgs);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* agent : {"q", "flail"}) {
    for (const char* seed : {"seed-1", "seed-2"}) {
      EXPECT_TRUE(fs::exists(d / agent / seed / "eval.csv")) << agent << seed;
      EXPECT_TRUE(fs::exists(d / agent / seed / "summary.json")) << agent << seed;
    }
  }
  EXPECT_TRUE(fs::exists(d / "q" / "seed-1" / "agent.agent"));
  EXPECT_TRUE(fs::exists(d / "q" / "seed-1" / "curve.csv"));
  for (const char* f :
       {"aggregate.csv", "aggregate.json", "final.png", "curves.png", "q/curve_mean.csv"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  // aggregate.csv row 1 is q: its mean is the mean of the two runs' greedy means.
  const double m1 = csv_field(d / "q/seed-1/eval.csv", 1, 1);
  const double m2 = csv_field(d / "q/seed-2/eval.csv", 1, 1);
  EXPECT_NEAR(csv_field(d / "aggregate.csv", 1, 3), (m1 + m2) / 2, 1e-9);
  const double f1 = csv_field(d / "flail/seed-1/eval.csv", 1, 1);
  const double f2 = csv_field(d / "flail/seed-2/eval.csv", 1, 1);
  EXPECT_NEAR(csv_field(d / "aggregate.csv", 2, 3), (f1 + f2) / 2, 1e-9);
  // The mean curve's first point is the mean of the runs' first points.
  EXPECT_NEAR(
      csv_field(d / "q/curve_mean.csv", 1, 1),
      (csv_field(d / "q/seed-1/curve.csv", 1, 1) + csv_field(d / "q/seed-2/curve.csv", 1, 1)) / 2,
      1e-6);
}

TEST(Experiment, GreedyCurvesAddFilesAndChangeNoTrainingResult) {
  const fs::path plain = fresh_dir("exp_g0"), g = fresh_dir("exp_g1");
  ASSERT_EQ(run("experiment --out " + plain.string() + kArgs).code, 0);
  const Result r =
      run("experiment --out " + g.string() + kArgs + " --greedy-every 100 --greedy-balls 20");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("20 held-out balls"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bootstrap, 10000 resamples, seed 1"), std::string::npos) << r.out;
  for (const char* f : {"q/seed-1/curve.csv", "q/seed-2/curve.csv", "q/seed-1/eval.csv",
                        "q/seed-2/agent.agent", "flail/seed-1/eval.csv", "q/curve_mean.csv"}) {
    EXPECT_EQ(slurp(g / f), slurp(plain / f)) << f;
  }
  for (const char* f : {"greedy.png", "greedy.csv", "curves.csv", "final.csv", "comparisons.csv",
                        "q/seed-1/greedy.csv"}) {
    EXPECT_TRUE(fs::exists(g / f)) << f;
  }
  EXPECT_FALSE(fs::exists(plain / "greedy.csv"));
  // greedy.csv: q's points 0, 100, 200, each the mean of the two seeds' points.
  for (int row = 1; row <= 3; ++row) {
    EXPECT_EQ(csv_field(g / "greedy.csv", row, 1), 100.0 * (row - 1));
    EXPECT_NEAR(csv_field(g / "greedy.csv", row, 3),
                (csv_field(g / "q/seed-1/greedy.csv", row, 1) +
                 csv_field(g / "q/seed-2/greedy.csv", row, 1)) /
                    2,
                1e-9);
  }
  // The held-out balls are the same for every seed: before training both seeds' q play them
  // as Flail does (ties flip), so their first points are equal.
  EXPECT_EQ(csv_field(g / "q/seed-1/greedy.csv", 1, 1), csv_field(g / "q/seed-2/greedy.csv", 1, 1));
  // comparisons.csv row 1: flail - q on the eval balls, the mean of the per-seed differences.
  const std::string cmp = slurp(g / "comparisons.csv");
  EXPECT_NE(cmp.find("\nflail,q,eval,2,"), std::string::npos) << cmp;
  const double d =
      (csv_field(g / "flail/seed-1/eval.csv", 1, 1) - csv_field(g / "q/seed-1/eval.csv", 1, 1) +
       csv_field(g / "flail/seed-2/eval.csv", 1, 1) - csv_field(g / "q/seed-2/eval.csv", 1, 1)) /
      2;
  EXPECT_NEAR(csv_field(g / "comparisons.csv", 1, 6), d, 1e-9);
  EXPECT_NE(r.out.find("P(flail > q)"), std::string::npos) << r.out;
  // Re-aggregating gives the same statistics, bit for bit (the bootstrap is seeded).
  const std::string agg = slurp(g / "aggregate.json");
  ASSERT_EQ(run("experiment --aggregate-only --out " + g.string() + kArgs +
                " --greedy-every 100 --greedy-balls 20")
                .code,
            0);
  EXPECT_EQ(slurp(g / "aggregate.json"), agg);
  // The last greedy point must be the end of training.
  EXPECT_EQ(
      run("experiment --out " + fresh_dir("exp_g2").string() + kArgs + " --greedy-every 30").code,
      2);
  // The folder knows it was made with greedy curves: without them it is refused.
  EXPECT_EQ(run("experiment --aggregate-only --out " + g.string() + kArgs).code, 2);
}

TEST(Experiment, ReRunChangesNothingAndAHalfFinishedFolderResumesToTheSameFiles) {
  const fs::path a = fresh_dir("exp_b"), b = fresh_dir("exp_c");
  ASSERT_EQ(run("experiment --out " + a.string() + kArgs).code, 0);
  const std::string agg = slurp(a / "aggregate.json");
  const auto log_time = fs::last_write_time(a / "q/seed-1/log.txt");
  // Re-run: every run is finished, so nothing runs again and the aggregate is the same.
  const Result again = run("experiment --out " + a.string() + kArgs);
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("(0 to do)"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(a / "q/seed-1/log.txt"), log_time);
  EXPECT_EQ(slurp(a / "aggregate.json"), agg);
  // A half-finished folder: one run trained but not evaluated, one not started at all.
  ASSERT_EQ(run("experiment --out " + b.string() + kArgs).code, 0);
  fs::remove(b / "q/seed-2/eval.csv");
  fs::remove_all(b / "flail/seed-1");
  const Result resumed = run("experiment --out " + b.string() + kArgs);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("(2 to do)"), std::string::npos) << resumed.out;
  for (const char* f : {"aggregate.csv", "aggregate.json", "q/curve_mean.csv", "q/seed-2/eval.csv",
                        "q/seed-2/agent.agent", "flail/seed-1/summary.json"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
}

TEST(Experiment, DryRunPrintsOneCommandPerRunForAnExternalScheduler) {
  const fs::path d = fresh_dir("exp_d");
  const Result r = run("experiment --dry-run --out " + d.string() + kArgs);
  ASSERT_EQ(r.code, 0) << r.out;
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 4);
  EXPECT_NE(r.out.find(" train --agent q "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" eval --agent flail "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d));
  // Running the printed commands by hand, then aggregating, gives a finished experiment.
  std::istringstream lines_in(r.out);
  std::string line;
  while (std::getline(lines_in, line)) ASSERT_EQ(std::system(line.c_str()), 0) << line;
  const Result agg = run("experiment --aggregate-only --out " + d.string() + kArgs);
  EXPECT_EQ(agg.code, 0) << agg.out;
  EXPECT_TRUE(fs::exists(d / "aggregate.csv"));
}

// Every file under `root` (relative paths), but the logs and the wall-time record, which
// hold timings.
std::vector<std::string> result_files(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == "log.txt" || name == "timing.json") continue;
    out.push_back(fs::relative(e.path(), root).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Beyond one machine (docs/results.md, "Running an experiment elsewhere"): the --dry-run lines
// through GNU parallel, then --aggregate-only, give the same folder as a plain run, file for
// file and byte for byte (PNG charts included).
TEST(Experiment, GnuParallelRunningTheDryRunLinesGivesThePlainRunsFiles) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null 2>&1"), 0)
      << "GNU parallel is missing: apt-get install parallel (./build.sh installs it)";
  const fs::path plain = fresh_dir("exp_par_plain"), par = fresh_dir("exp_par");
  const Result p =
      run("experiment --out " + plain.string() + kArgs + " --greedy-every 100 --greedy-balls 20");
  ASSERT_EQ(p.code, 0) << p.out;
  const Result dry = run("experiment --dry-run --out " + par.string() + kArgs +
                         " --greedy-every 100 --greedy-balls 20");
  ASSERT_EQ(dry.code, 0) << dry.out;
  const fs::path lines = fs::path(::testing::TempDir()) / "exp_par_commands.txt";
  {
    std::ofstream f(lines);
    f << dry.out;
  }
  const std::string cmd = "parallel --will-cite --halt now,fail=1 --jobs 2 < " + lines.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Result agg = run("experiment --aggregate-only --out " + par.string() + kArgs +
                         " --greedy-every 100 --greedy-balls 20");
  ASSERT_EQ(agg.code, 0) << agg.out;
  const std::vector<std::string> files = result_files(plain);
  EXPECT_EQ(result_files(par), files);
  EXPECT_GT(files.size(), 20u);
  for (const std::string& f : files) EXPECT_EQ(slurp(par / f), slurp(plain / f)) << f;
  // The lines record what each run was made with: other settings are refused, as for a
  // plain run's folder.
  std::string other_args = kArgs;
  other_args.replace(other_args.find("--eval-balls 100"), 16, "--eval-balls 99");
  const Result other = run("experiment --aggregate-only --out " + par.string() + other_args +
                           " --greedy-every 100 --greedy-balls 20");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("made with other settings"), std::string::npos) << other.out;
}

// `pinball paired`: comparisons across experiment folders. Within one folder it must give
// exactly the experiment's own comparisons.csv and comparisons.md (the same rule, the same
// bootstrap); across folders it pairs what was made on the same balls and refuses the rest.
TEST(Paired, WithinOneFolderGivesTheExperimentsOwnComparisons) {
  const std::string args =
      " --table single --agents q,switched-q --seeds 1-3 --balls 200 --block 50"
      " --eval-balls 100 --greedy-every 100 --greedy-balls 20 --jobs 2"
      " --set all:nvx=3 --set all:nvy=3";
  const fs::path d = fresh_dir("paired_one");
  ASSERT_EQ(run("experiment --out " + d.string() + args).code, 0);
  const fs::path csv = d / "paired.csv", md = d / "paired.md";
  const Result r = run("paired " + (d / "switched-q").string() + " " + (d / "q").string() +
                       " --names switched-q,q --csv " + csv.string() + " --md " + md.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(csv), slurp(d / "comparisons.csv"));
  EXPECT_EQ(slurp(md), slurp(d / "comparisons.md"));
  EXPECT_NE(slurp(csv).find("held-out"), std::string::npos);
  // Other bootstrap settings give other intervals (the options reach the statistics).
  const Result other =
      run("paired " + (d / "switched-q").string() + " " + (d / "q").string() +
          " --names switched-q,q --bootstrap 100 --stats-seed 7 --csv " + csv.string());
  ASSERT_EQ(other.code, 0) << other.out;
  EXPECT_NE(slurp(csv), slurp(d / "comparisons.csv"));
  // Greedy curves made differently in one seed only: no held-out row, the eval row stays.
  const fs::path other_dir = fresh_dir("paired_one_copy");
  fs::create_directories(other_dir);
  fs::copy(d / "q", other_dir / "q", fs::copy_options::recursive);
  const fs::path txt = other_dir / "q" / "seed-2" / "run.txt";
  std::string made = slurp(txt);
  made.replace(made.find("over 20 held-out"), 16, "over 19 held-out");
  std::ofstream(txt, std::ios::trunc) << made;
  const Result mixed = run("paired " + (d / "switched-q").string() + " " +
                           (other_dir / "q").string() + " --csv " + csv.string());
  ASSERT_EQ(mixed.code, 0) << mixed.out;
  EXPECT_NE(mixed.out.find("no held-out row"), std::string::npos) << mixed.out;
  EXPECT_EQ(slurp(csv).find("held-out"), std::string::npos) << slurp(csv);
  EXPECT_NE(slurp(csv).find(",eval,3,"), std::string::npos) << slurp(csv);
}

TEST(Paired, PairsFoldersMadeOnTheSameBallsAndRefusesTheRest) {
  const std::string base = " --seeds 1-3 --balls 200 --block 50 --jobs 2";
  const fs::path a = fresh_dir("paired_a"), b = fresh_dir("paired_b"),
                 seeds = fresh_dir("paired_seeds"), eval = fresh_dir("paired_eval"),
                 table = fresh_dir("paired_table");
  ASSERT_EQ(run("experiment --table single --agents q --eval-balls 100 --set q:nvx=3 --out " +
                a.string() + base)
                .code,
            0);
  // b trains five times as long: after 200 balls two q settings may still play alike (ties
  // broken as Flail's flips are), and the pairing must then show a difference.
  ASSERT_EQ(run("experiment --table single --agents q --eval-balls 100 --set q:nvx=4 --out " +
                b.string() + " --seeds 1-3 --balls 1000 --block 50 --jobs 2")
                .code,
            0);
  ASSERT_EQ(run("experiment --table single --agents flail --eval-balls 100 --seeds 1-2 --out " +
                seeds.string())
                .code,
            0);
  ASSERT_EQ(run("experiment --table single --agents flail --eval-balls 50 --seeds 1-3 --out " +
                eval.string())
                .code,
            0);
  ASSERT_EQ(run("experiment --table composite --agents flail --eval-balls 100 --seeds 1-3 "
                "--out " +
                table.string())
                .code,
            0);
  const fs::path csv = a / "p.csv";
  const Result ok =
      run("paired " + (b / "q").string() + " " + (a / "q").string() + " --csv " + csv.string());
  ASSERT_EQ(ok.code, 0) << ok.out;
  const std::string rows = slurp(csv);
  EXPECT_NE(rows.find("paired_b/q,paired_a/q,eval,3,"), std::string::npos) << rows;
  // The difference is the difference of the two folders' own per-seed means.
  EXPECT_NEAR(csv_field(csv, 1, 6), csv_field(csv, 1, 4) - csv_field(csv, 1, 5), 1e-6);
  EXPECT_NEAR(csv_field(csv, 1, 4), csv_field(b / "aggregate.csv", 1, 3), 1e-6);
  EXPECT_NEAR(csv_field(csv, 1, 5), csv_field(a / "aggregate.csv", 1, 3), 1e-6);
  EXPECT_NE(csv_field(csv, 1, 6), 0.0);
  struct Bad {
    fs::path x;
    const char* why;
  };
  for (const Bad& bad : {Bad{seeds / "flail", "the seeds differ"},
                         Bad{eval / "flail", "eval balls"}, Bad{table / "flail", "tables"}}) {
    const Result r = run("paired " + bad.x.string() + " " + (a / "q").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(bad.why), std::string::npos) << r.out;
  }
  // A copy of a's q with its seeds' folders swapped is refused (run.txt says which seed a run
  // is); a stray folder beside the runs is skipped, not read.
  const fs::path swapped = fresh_dir("paired_swapped");
  fs::create_directories(swapped);
  fs::copy(a / "q", swapped / "q", fs::copy_options::recursive);
  fs::rename(swapped / "q" / "seed-1", swapped / "q" / "tmp");
  fs::rename(swapped / "q" / "seed-2", swapped / "q" / "seed-1");
  fs::rename(swapped / "q" / "tmp", swapped / "q" / "seed-2");
  const Result sw = run("paired " + (swapped / "q").string() + " " + (a / "q").string());
  EXPECT_EQ(sw.code, 2) << sw.out;
  EXPECT_NE(sw.out.find("a moved or copied run"), std::string::npos) << sw.out;
  const fs::path stray = fresh_dir("paired_stray");
  fs::create_directories(stray);
  fs::copy(b / "q", stray / "q", fs::copy_options::recursive);
  fs::copy(stray / "q" / "seed-1", stray / "q" / "seed-1.old", fs::copy_options::recursive);
  const fs::path csv2 = a / "p2.csv";
  const Result st = run("paired " + (stray / "q").string() + " " + (a / "q").string() +
                        " --names paired_b/q,paired_a/q --csv " + csv2.string());
  ASSERT_EQ(st.code, 0) << st.out;
  EXPECT_NE(st.out.find("skipped"), std::string::npos) << st.out;
  EXPECT_EQ(slurp(csv2), rows);
  EXPECT_EQ(run("paired " + (a / "q").string()).code, 2);                     // not a pair
  EXPECT_EQ(run("paired " + a.string() + " " + (b / "q").string()).code, 2);  // not DIR/AGENT
  EXPECT_EQ(run("paired " + (a / "q").string() + " " + (b / "q").string() + " --names x").code, 2);
}

TEST(Experiment, SetReachesTheAgentItNamesLearnerOrNotAndAllOnlyTheLearners) {
  const fs::path d = fresh_dir("exp_s");
  const Result r = run("experiment --dry-run --out " + d.string() +
                       " --table composite --agents q,cheat --seeds 1 --balls 10 "
                       "--set cheat:composite_state=0 --set all:nvx=3");
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream lines(r.out);
  std::string q_line, cheat_line;
  std::getline(lines, q_line);
  std::getline(lines, cheat_line);
  // The commands, after what they write into run.txt (which lists every parameter).
  q_line = q_line.substr(q_line.find("run.txt"));
  cheat_line = cheat_line.substr(cheat_line.find("run.txt"));
  ASSERT_NE(cheat_line.find(" eval --agent cheat"), std::string::npos) << r.out;
  EXPECT_NE(cheat_line.find("--set 'composite_state=0'"), std::string::npos) << cheat_line;
  EXPECT_EQ(cheat_line.find("nvx"), std::string::npos) << cheat_line;
  EXPECT_NE(q_line.find("--set 'nvx=3'"), std::string::npos) << q_line;
  EXPECT_EQ(q_line.find("composite_state"), std::string::npos) << q_line;
  // The setting changes what the run does: Cheat with and without the composite state.
  const Result one = run("experiment --out " + d.string() +
                         " --table composite --agents cheat --seeds 1 --eval-balls 50 "
                         "--set cheat:composite_state=0");
  ASSERT_EQ(one.code, 0) << one.out;
  const Result ev =
      run("eval --agent cheat --table composite --balls 50 --seed 1000001 "
          "--set composite_state=0 --json");
  ASSERT_EQ(ev.code, 0) << ev.out;
  const std::string summary = slurp(d / "cheat" / "seed-1" / "summary.json");
  const auto field = [](const std::string& json) {
    const auto at = json.find("\"mean_score\"");
    return at == std::string::npos ? std::string("?") : json.substr(at, json.find(',', at) - at);
  };
  EXPECT_EQ(field(summary), field(ev.out)) << summary << "\n" << ev.out;
}

TEST(Experiment, AFolderMadeWithOtherSettingsIsRefusedNotMixed) {
  const fs::path d = fresh_dir("exp_m");
  const std::string base =
      "experiment --table single --agents q --seeds 1 --eval-balls 20 --jobs 1 --out " + d.string();
  const Result first = run(base + " --balls 50 --set q:nvx=3");
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_NE(slurp(d / "q" / "seed-1" / "run.txt").find("settings: --set 'nvx=3'"),
            std::string::npos);
  const std::string agg = slurp(d / "aggregate.json");
  for (const std::string other :
       {" --balls 50 --set q:nvx=4", " --balls 60 --set q:nvx=3", " --balls 50"}) {
    const Result again = run(base + other);
    EXPECT_EQ(again.code, 2) << other << "\n" << again.out;
    EXPECT_NE(again.out.find("this run was made with other settings"), std::string::npos)
        << again.out;
  }
  EXPECT_EQ(slurp(d / "aggregate.json"), agg) << "a refused run changed the folder";
  EXPECT_EQ(run(base + " --balls 50 --set q:nvx=3").code, 0);  // the same: resumes (done)
}

// run.txt's second line: the table's fingerprint and the agent's parameters as resolved
// (defaults included). A table edited under the same name is refused, not mixed in; a folder
// from before the second line existed (its first line only) still resumes.
TEST(Experiment, AFolderMadeOnAnEditedTableOfTheSameNameIsRefused) {
  const fs::path d = fresh_dir("exp_fp"), tables = fresh_dir("exp_fp_tables");
  const fs::path table = tables / "mine.toml";
  fs::create_directories(tables);
  fs::copy_file(std::string(PINBALL_TABLES_DIR) + "/single.toml", table);
  const std::string base = "experiment --table " + table.string() +
                           " --agents q --seeds 1 --eval-balls 20 --jobs 1 --balls 50 --out " +
                           d.string();
  const Result first = run(base);
  ASSERT_EQ(first.code, 0) << first.out;
  const fs::path txt = d / "q" / "seed-1" / "run.txt";
  const std::string made = slurp(txt);
  const auto nl = made.find('\n');
  ASSERT_NE(nl, std::string::npos);
  const std::string second = made.substr(nl + 1);
  EXPECT_EQ(second.rfind("table fingerprint ", 0), 0u) << made;
  EXPECT_NE(second.find("alpha="), std::string::npos) << "the defaults too: " << made;
  EXPECT_EQ(run(base).code, 0);  // the same table: resumes (done)
  // The same name, one number changed.
  std::string text = slurp(table);
  text.replace(text.find("jitter_deg = 1.0"), 16, "jitter_deg = 1.5");
  std::ofstream(table, std::ios::trunc) << text;
  const Result edited = run(base);
  EXPECT_EQ(edited.code, 2) << edited.out;
  EXPECT_NE(edited.out.find("with another table of that name"), std::string::npos) << edited.out;
  // Runs on the edited table, in a folder of their own, are not paired with the first.
  const fs::path d2 = fresh_dir("exp_fp_edited");
  std::string base2 = base;
  base2.replace(base2.rfind(d.string()), d.string().size(), d2.string());  // the --out
  ASSERT_EQ(run(base2).code, 0);
  const Result pair = run("paired " + (d / "q").string() + " " + (d2 / "q").string());
  EXPECT_EQ(pair.code, 2) << pair.out;
  EXPECT_NE(pair.out.find("that differ"), std::string::npos) << pair.out;
  // A folder of an older build (one line): accepted on its first line alone.
  std::ofstream(txt, std::ios::trunc) << made.substr(0, nl + 1);
  EXPECT_EQ(run(base).code, 0) << "a one-line run.txt of the same options resumes";
}

TEST(Experiment, BadArgumentsExitTwo) {
  const std::string d = (fs::path(::testing::TempDir()) / "exp_e").string();
  EXPECT_EQ(run("experiment --out " + d).code, 2);
  EXPECT_EQ(run("experiment --figure 7 --out " + d).code, 2);
  EXPECT_EQ(run("experiment --table single --agents q --seeds 1-2 --out " + d).code, 2);  // balls
  EXPECT_EQ(run("experiment --table single --agents bogus --seeds 1 --balls 5 --out " + d).code, 2);
  EXPECT_EQ(run("experiment --table single --agents q --seeds 2-1 --balls 5 --out " + d).code, 2);
  EXPECT_EQ(
      run("experiment --table single --agents q --seeds 1 --balls 5 --set nvx=3 --out " + d).code,
      2);
  // A --set for an agent that is not in the experiment (a typo) is refused, not ignored.
  EXPECT_EQ(
      run("experiment --table single --agents q --seeds 1 --balls 5 --set qq:nvx=3 --out " + d)
          .code,
      2);
  EXPECT_EQ(
      run("experiment --table single --agents q --seeds 1 --balls 5 --aggregate-only --out " + d)
          .code,
      2);
}

}  // namespace
