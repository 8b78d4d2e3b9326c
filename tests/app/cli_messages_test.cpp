// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Issue 30's CLI messages through the real binary: "did you mean" for agents in every command
// that takes one, a plain message for a number that is not one on every numeric option, and
// experiment's progress on stderr (a line per interval when piped, a bar on a terminal).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "pinball/core/text.hpp"

namespace cli_messages_test {
namespace {

using pinball_test::Result;
using pinball_test::run;
using pinball_test::run_cmd;
using pinball_test::slurp;

std::string fresh_dir(const std::string& name) {
  return pinball_test::fresh_dir("cli_messages_" + name);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(NearestName, TheOneRuleForTablesAndAgents) {
  const std::vector<std::string> agents = {"do-nothing", "flail", "cheat", "q", "dqn", "tile-q"};
  EXPECT_EQ(pinball::nearest_name("flial", agents), "flail");
  EXPECT_EQ(pinball::nearest_name("cheet", agents), "cheat");
  EXPECT_EQ(pinball::nearest_name("dqm", agents), "dqn");
  EXPECT_EQ(pinball::nearest_name("tileq", agents), "tile-q");
  EXPECT_EQ(pinball::nearest_name("nobody", agents), "") << "too far from every name";
  EXPECT_EQ(pinball::nearest_name("z", agents), "") << "a one-letter name is no typo of 'q'";
  EXPECT_EQ(pinball::nearest_name("composit", {"arcade", "composite", "single"}), "composite");
  EXPECT_EQ(pinball::nearest_name("anything", {}), "");
}

TEST(CliMessages, AMistypedAgentGetsADidYouMeanInEveryCommandThatTakesOne) {
  const std::string d = fresh_dir("agents");
  // No display: the name is checked before any window would open.
  const std::string nodisplay = "env -u DISPLAY " + std::string(PINBALL_BINARY) + " ";
  const std::vector<std::string> cmds = {
      "eval --agent flial --balls 1",
      "train --agent flial --balls 10 --save " + d + "/x.agent",
      "compare --agents do-nothing,flial --no-human --balls 1",
      "experiment --table single --agents flial --seeds 1 --out " + d + "/exp",
      "soak --balls 1 --agents flial",
  };
  for (const std::string& c : cmds) {
    const Result r = run(c);
    EXPECT_EQ(r.code, 2) << c << "\n" << r.out;
    EXPECT_NE(r.out.find("pinball: error: unknown agent 'flial'; did you mean flail? (the agents: "
                         "do-nothing, flail, cheat,"),
              std::string::npos)
        << c << "\n"
        << r.out;
  }
  for (const char* c : {"watch --agent flial", "versus --agent flial"}) {
    const Result r = run_cmd(nodisplay + c);
    EXPECT_EQ(r.code, 2) << c << "\n" << r.out;
    EXPECT_NE(r.out.find("unknown agent 'flial'; did you mean flail?"), std::string::npos)
        << c << "\n"
        << r.out;
  }
  // A name near none: the list alone.
  const Result far = run("eval --agent nobody --balls 1");
  EXPECT_EQ(far.code, 2) << far.out;
  EXPECT_NE(far.out.find("unknown agent 'nobody' (the agents: do-nothing,"), std::string::npos)
      << far.out;
  EXPECT_EQ(far.out.find("did you mean"), std::string::npos) << far.out;
  // Tables keep their message, from the same rule.
  const Result table = run("eval --table singel --balls 1");
  EXPECT_NE(table.out.find("did you mean single?"), std::string::npos) << table.out;
}

TEST(CliMessages, ANonNumberIsSaidPlainlyOnEveryNumericOption) {
  const std::string d = fresh_dir("numbers");
  const std::string save = " --save " + d + "/x.agent";
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"eval --balls abc", "--balls: 'abc' is not a whole number"},
      {"eval --balls 1.5", "--balls: '1.5' is not a whole number"},
      {"eval --balls 1e3", "--balls: '1e3' is not a whole number"},
      {"eval --balls 0x10", "--balls: '0x10' is not a whole number"},
      {"eval --balls ' 5'", "--balls: ' 5' is not a whole number"},
      {"eval --balls 99999999999999999999", "--balls: '99999999999999999999' is too large"},
      {"eval --balls -99999999999999999999", "is too small a number"},
      {"train --agent q --balls many" + save, "--balls: 'many' is not a whole number"},
      {"train --agent q --balls 10 --block x" + save, "--block: 'x' is not a whole number"},
      {"train --agent q --balls 10 --checkpoint-every often" + save,
       "--checkpoint-every: 'often' is not a whole number"},
      {"compare --balls lots --no-human", "--balls: 'lots' is not a whole number"},
      {"experiment --jobs x --out " + d, "--jobs: 'x' is not a whole number"},
      {"experiment --eval-balls 2k --out " + d, "--eval-balls: '2k' is not a whole number"},
      {"experiment --stats-seed -1 --out " + d,
       "--stats-seed: '-1' is not a whole number (0 or more)"},
      {"experiment --progress-every soon --out " + d, "--progress-every: 'soon' is not a number"},
      {"soak --balls x", "--balls: 'x' is not a whole number"},
      {"soak --max-reports many", "--max-reports: 'many' is not a whole number"},
      {"play --speed fast --screenshot x.png", "--speed: 'fast' is not a number"},
      {"play --speed inf --screenshot x.png", "--speed: 'inf' is not a finite number"},
      {"play --speed nan --screenshot x.png", "--speed: 'nan' is not a finite number"},
      {"play --volume loud --screenshot x.png", "--volume: 'loud' is not a whole number"},
      {"play --frames 1.5 --screenshot x.png", "--frames: '1.5' is not a whole number"},
      {"plot " + d + "/c.csv --out x.png --y-max high", "--y-max: 'high' is not a number"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_TRUE(pinball_test::exits_saying(
        r, 2, {"pinball: error: " + c.says.substr(0, c.says.find(':') + 1), c.says}))
        << c.args;
    EXPECT_EQ(r.out.find("not in range"), std::string::npos) << c.args << "\n" << r.out;
  }
  // A number out of range still gets its range.
  const Result range = run("eval --balls 0");
  EXPECT_NE(range.out.find("--balls: Value 0 not in range 1 to 1000000000"), std::string::npos)
      << range.out;
}

TEST(CliMessages, AWholeNumberIsReadAsDecimal) {
  // CLI11 alone reads "010" as octal (8) and takes "+5" and "-0" its own way.
  for (const auto& [text, balls] : std::vector<std::pair<std::string, std::string>>{
           {"010", "10"}, {"+7", "7"}, {"0003", "3"}}) {
    const Result r = run("eval --agent do-nothing --table single --seed 1 --json --balls " + text);
    ASSERT_EQ(r.code, 0) << text << "\n" << r.out;
    EXPECT_NE(r.out.find("\"balls\": " + balls + ","), std::string::npos) << text << "\n" << r.out;
  }
}

// A tiny experiment (two eval-only runs): its stderr, where the progress goes.
struct ExperimentRun {
  Result result;
  std::string err;
};
ExperimentRun tiny_experiment(const std::string& name, const std::string& extra) {
  const std::string d = fresh_dir(name);
  const std::string err = d + "/stderr.txt";
  ExperimentRun e;
  e.result = run_cmd(std::string(PINBALL_BINARY) +
                         " experiment --table single --agents do-nothing,flail --seeds 1 "
                         "--eval-balls 20 --bootstrap 100 --jobs 1 --out " +
                         d + "/exp " + extra + " 2>" + err,
                     false);
  e.err = slurp(err);
  // Under the sanitizers LeakSanitizer appends its list of the suppressions used (fontconfig's,
  // tests/lsan.supp) at exit: not the program's output.
  const auto report =
      e.err.find("-----------------------------------------------------\nSuppressions used:");
  if (report != std::string::npos) e.err.erase(report);
  return e;
}

TEST(CliMessages, ExperimentPipedPrintsAProgressLineFirstAndLast) {
  const ExperimentRun e = tiny_experiment("piped", "--progress-every 0.1");
  ASSERT_EQ(e.result.code, 0) << e.result.out << e.err;
  const std::vector<std::string> lines = lines_of(e.err);
  ASSERT_GE(lines.size(), 2u) << e.err;
  EXPECT_EQ(lines.front().rfind("experiment: 0/2 runs done (0%), 1 running, elapsed ", 0), 0u)
      << e.err;
  EXPECT_NE(lines.front().find(", ETA "), std::string::npos) << e.err;
  EXPECT_EQ(lines.back().rfind("experiment: 2/2 runs done (100%), elapsed ", 0), 0u) << e.err;
  EXPECT_NE(lines.back().find(", ETA 0s"), std::string::npos) << e.err;
  for (const std::string& l : lines) {
    EXPECT_EQ(l.rfind("experiment: ", 0), 0u) << "only progress lines on stderr: " << e.err;
    EXPECT_EQ(l.find('\r'), std::string::npos) << "no bar when piped: " << e.err;
  }
  // stdout keeps the line per finished run.
  EXPECT_NE(e.result.out.find("[2/2] flail seed 1: done"), std::string::npos) << e.result.out;
  // The default interval is a minute: a run this short gets only its first and last lines.
  const ExperimentRun m = tiny_experiment("minute", "");
  ASSERT_EQ(m.result.code, 0) << m.result.out << m.err;
  EXPECT_EQ(lines_of(m.err).size(), 2u) << m.err;
  // A dry run starts nothing and shows no progress.
  const ExperimentRun dry = tiny_experiment("dry", "--dry-run");
  ASSERT_EQ(dry.result.code, 0) << dry.result.out << dry.err;
  EXPECT_EQ(dry.err, "");
}

TEST(CliMessages, ExperimentOnATerminalDrawsABar) {
  if (access("/usr/bin/script", X_OK) != 0) GTEST_SKIP() << "no script(1) to give a terminal";
  const std::string d = fresh_dir("tty");
  // script(1) runs the command on a pseudo-terminal: stdout and stderr are both that terminal.
  const Result r = run_cmd("/usr/bin/script -qec \"" + std::string(PINBALL_BINARY) +
                           " experiment --table single --agents do-nothing,flail --seeds 1 "
                           "--eval-balls 20 --bootstrap 100 --jobs 1 --out " +
                           d + "/exp\" /dev/null");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\r[..............................] 0/2 runs  0%  elapsed "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\r[##############################] 2/2 runs  100%  elapsed "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("experiment: 0/2 runs done"), std::string::npos) << "a bar, not lines";
  // Each run's line is printed where the bar was (wiped first), never after it on its line.
  EXPECT_EQ(r.out.find("running  [1/2]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\r  [1/2] do-nothing seed 1: done"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace cli_messages_test
