// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The `pinball` command as a user runs it: real process, real exit codes, real output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

using pinball_test::exits_saying;
using pinball_test::Result;
using pinball_test::run;
using pinball_test::slurp;

std::string last_line(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto pos = t.rfind('\n');
  return pos == std::string::npos ? t : t.substr(pos + 1);
}

// Drops the fields that depend on the wall clock.
std::string without_wall_time(std::string json) {
  for (const char* key : {"\"wall_seconds\": ", "\"realtime_factor\": "}) {
    const auto a = json.find(key);
    if (a == std::string::npos) continue;
    const auto b = json.find_first_of(",}", a);
    json.erase(a, b - a);
  }
  return json;
}

const std::string kTables = PINBALL_TABLES_DIR;

// The single table with `extra` TOML after it, written to `file` in the temporary folder.
std::string single_table_with(const std::string& file, const std::string& extra) {
  const std::string path = ::testing::TempDir() + "/" + file;
  std::ofstream(path) << slurp(kTables + "/single.toml") << extra;
  return path;
}

TEST(Cli, EvalJsonHasEveryFieldOnTheLastLine) {
  const Result r =
      run("eval --agent flail --table " + kTables + "/single.toml --balls 50 --seed 3 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string j = last_line(r.out);
  ASSERT_EQ(j.front(), '{');
  ASSERT_EQ(j.back(), '}');
  for (const char* key : {"agent", "table", "seed", "balls", "mean_score", "std_score", "ci95",
                          "sim_seconds", "wall_seconds", "steps", "realtime_factor"}) {
    std::string quoted = "\"";  // built in steps: GCC 12 warns falsely on "lit" + string
    quoted.append(key).append("\": ");
    EXPECT_NE(j.find(quoted), std::string::npos) << key << " in " << j;
  }
  EXPECT_NE(j.find("\"agent\": \"flail\""), std::string::npos);
  EXPECT_NE(j.find("\"seed\": 3,"), std::string::npos);
  EXPECT_NE(j.find("\"balls\": 50,"), std::string::npos);
}

TEST(Cli, SameSeedSameNumbersDifferentSeedDifferentNumbers) {
  const std::string base = "eval --agent flail --table composite --balls 40 --json --seed ";
  const std::string a = without_wall_time(last_line(run(base + "11").out));
  const std::string b = without_wall_time(last_line(run(base + "11").out));
  const std::string c = without_wall_time(last_line(run(base + "12").out));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Cli, ReadableSummaryNamesAgentTableSeedAndSpeed) {
  const Result r = run("eval --agent do-nothing --table single --balls 20 --seed 5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("agent do-nothing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean score per ball"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("real time"), std::string::npos) << r.out;
}

TEST(Cli, BadArgumentsExitTwoWithAMessage) {
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"eval --balls -5", "balls"},
      {"eval --balls 0", "balls"},
      {"eval --balls many", "balls"},
      {"eval --agent bogus --balls 1", "unknown agent 'bogus'"},
      {"eval --seed abc --balls 1", "--seed 'abc'"},
      {"eval --seed 18446744073709551616 --balls 1", "--seed"},
      {"eval --seed -1 --balls 1", "--seed"},
      {"eval --table /nonexistent/t.toml --balls 1", "no such file"},
      {"eval --frobnicate", "frobnicate"},
      {"frobnicate", "unknown command 'frobnicate' (the commands: eval,"},
      // `pinball` alone is `pinball play`, and so are play's options without the word: the
      // table is looked up (and refused) before any window opens.
      {"--table nosuch", "no table 'nosuch'"},
      {"--size 0x0", "--size"},
      // CLI11's own errors are worded as ours are.
      {"play --speed 100", "pinball: error: --speed: Value 100 not in range"},
      {"eval --frobnicate", "pinball: error: The following argument was not expected"},
      {"check-table", "FILE"},
      {"check-table /nonexistent.toml", "no such file"},
  };
  for (const auto& c : cases) EXPECT_TRUE(exits_saying(run(c.args), 2, {c.expect})) << c.args;
}

TEST(Cli, CheckTableSummarisesGoodFilesAndLocatesErrors) {
  const Result good = run("check-table " + kTables + "/composite.toml");
  EXPECT_TRUE(exits_saying(good, 0, {"ok: table 'composite'"}));
  EXPECT_EQ(std::count(good.out.begin(), good.out.end(), '\n'), 1) << "one line";

  const std::string path = ::testing::TempDir() + "/bad_table.toml";
  std::ofstream(path) << "[table]\nname = \"x\"\nwidth = \"wide\"\n";
  EXPECT_TRUE(exits_saying(run("check-table " + path), 2, {path + ":3:9:", "must be a number"}));
}

TEST(Cli, CheckTableWarnsOnStderrAndStrictMakesWarningsAnError) {
  // The single table with a post 10 mm into the left wall: suspicious, but it loads.
  const std::string path =
      single_table_with("warning_table.toml", "\n[[post]]\ncentre = [0.02, 0.6]\nradius = 0.03\n");
  EXPECT_TRUE(exits_saying(run("check-table " + path), 0,
                           {"pinball: warning: " + path + ":", ": post[0] overlaps wall[0]"}));
  const Result out = pinball_test::run_cmd(
      std::string(PINBALL_BINARY) + " check-table " + path + " 2>/dev/null", false);
  EXPECT_TRUE(exits_saying(out, 0, {"ok: table 'single'"}));
  EXPECT_EQ(out.out.find("pinball: warning"), std::string::npos) << "stderr only: " << out.out;

  const Result strict = run("check-table --strict " + path);
  EXPECT_TRUE(exits_saying(
      strict, 2, {"pinball: warning: ", "pinball: error: " + path + ": 1 warning, and --strict"}));
  EXPECT_EQ(strict.out.find("ok: table"), std::string::npos) << strict.out;

  const Result clean = run("check-table --strict " + kTables + "/single.toml");
  EXPECT_TRUE(exits_saying(clean, 0, {}));
  EXPECT_EQ(clean.out.find("warning"), std::string::npos) << clean.out;
}

TEST(Cli, CheckTableRefusesATableOnWhichNoBallCanDrain) {
  // A post across the shooter lane: the launched ball can never leave it.
  const std::string path =
      single_table_with("blocked_lane.toml", "\n[[post]]\ncentre = [0.495, 0.4]\nradius = 0.005\n");
  EXPECT_TRUE(exits_saying(run("check-table " + path), 2,
                           {"pinball: error: " + path + ":",
                            "no ball can reach the drain from the launcher", "post[0]"}));
}

TEST(Cli, HelpDescribesEveryCommandAndOption) {
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  for (const char* s : {"eval", "check-table"}) EXPECT_NE(top.out.find(s), std::string::npos) << s;
  const Result eval = run("eval --help");
  EXPECT_EQ(eval.code, 0);
  for (const char* s : {"--agent", "--table", "--balls", "--seed", "--json"}) {
    EXPECT_NE(eval.out.find(s), std::string::npos) << s;
  }
}

TEST(Cli, DemoRunsTheHeadlessDemo) {
  const Result r = run("demo");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("mean score per ball"), std::string::npos) << r.out;
}

// No arguments is `pinball play` (a window); with no display it says so and exits 2. (The
// window itself is tested in tests/view/window_test.cpp.)
TEST(Cli, NoArgumentsPlaysAndWithoutADisplayExitsTwo) {
  const std::string cmd = "env -u DISPLAY " + std::string(PINBALL_BINARY) + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << r.out;
  EXPECT_NE(r.out.find("DISPLAY is not set"), std::string::npos) << r.out;
  // Only the error: the "F1 for the keys" banner waits for a window that never opened.
  EXPECT_EQ(r.out.find("F1 for the keys"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.rfind("pinball: ", 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

// The loader's rules as `pinball check-table FILE` reports them (issue 14): non-ASCII text
// is refused where it is with the escape to write, and the escape loads; a group with no
// [[bonus]] is refused with a suggestion; more bonus-group members than the composite state
// holds are refused at the [[bonus]] that goes over.
TEST(Cli, CheckTableRefusesNonAsciiOrphanGroupsAndTooManyGroupMembers) {
  const std::string composite = slurp(kTables + "/composite.toml");
  auto check = [&](const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + "/" + name + ".toml";
    std::ofstream(path) << text;
    return std::make_pair(path, run("check-table " + path));
  };
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = composite;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  const auto [accent, a] =
      check("accent", with("name = \"composite\"", "name = \"compos\xc3\xa9\""));
  EXPECT_EQ(a.code, 2) << a.out;
  EXPECT_NE(a.out.find(accent + ":5:15: a non-ASCII character (U+00E9)"), std::string::npos)
      << a.out;
  EXPECT_NE(a.out.find("\\u00E9"), std::string::npos) << a.out;
  const auto [escaped, e] =
      check("escaped", with("name = \"composite\"", "name = \"compos\\u00e9\""));
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("ok: table 'compos\xc3\xa9'"), std::string::npos) << e.out;

  const auto [orphan, o] = check("orphan", with("group = \"abc\"", "group = \"abd\""));
  EXPECT_EQ(o.code, 2) << o.out;
  EXPECT_NE(o.out.find(orphan + ":"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("obstacle[0]: group 'abd' has no [[bonus]]"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("did you mean 'abc'?"), std::string::npos) << o.out;

  std::string many = composite;
  for (int i = 0; i < 10; ++i) {
    many += "\n[[obstacle]]\ncentre = [" + std::to_string(0.1 + 0.03 * i) +
            ", 0.45]\nradius = 0.005\npoints = 1\ngroup = \"row\"\n";
  }
  const auto [over, m] = check("over", many + "\n[[bonus]]\ngroup = \"row\"\npoints = 5\n");
  EXPECT_EQ(m.code, 2) << m.out;
  EXPECT_NE(m.out.find("bonus[1]: too many bonus-group members"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("the groups hold 13"), std::string::npos) << m.out;
}

}  // namespace
