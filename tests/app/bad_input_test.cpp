// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Bad input, tried as a new user would: every command with missing, unreadable, empty,
// directory, binary, truncated and huge (100 MB, sparse) files; out-of-range and malformed
// arguments; outputs in a missing or read-only folder, on a full disk and to /dev/full. Each
// case runs the real `pinball` and checks the exit code (2: bad input) and that the message
// names the problem. Tests run as root in CI, where permissions do not stop reads or writes:
// unreadable files are read as `nobody` (setpriv), read-only folders are a read-only tmpfs (or
// /sys), and a full disk is a 64 KiB tmpfs; a case skips when that is not possible here.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "pinball/game/scores.hpp"

namespace {

namespace fs = std::filesystem;

using pinball_test::Result;
using pinball_test::run;
using pinball_test::run_cmd;
using pinball_test::slurp;

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

const std::string kTables = PINBALL_TABLES_DIR;
const std::string kSmall = " --set nvx=3 --set nvy=3 --set nx=5 --set ny=5";

bool can_run_as_nobody() {
  return geteuid() != 0 ||
         run_cmd("setpriv --reuid=65534 --regid=65534 --clear-groups true").code == 0;
}

// Runs pinball with `args` as a user that permissions apply to.
Result run_unprivileged(const std::string& args) {
  if (geteuid() != 0) return run(args);
  return run_cmd("setpriv --reuid=65534 --regid=65534 --clear-groups " +
                 std::string(PINBALL_BINARY) + " " + args);
}

class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = pinball_test::make_temp_dir("pinball_bad_input", "/tmp");
    ::chmod(dir_.c_str(), 0755);  // `nobody` must reach the files it is refused
    const std::string single = slurp(kTables + "/single.toml");
    fs::create_directory(dir_ + "/dir");
    spit(dir_ + "/empty", "");
    std::string binary =
        "\x7f"
        "ELF\x02\x01\x01";
    for (int i = 0; i < 3000; ++i) binary.push_back(static_cast<char>((i * 131) % 256));
    spit(dir_ + "/binary", binary);
    // Cut inside a string, and cut at a line (a whole section lost).
    spit(dir_ + "/truncated.toml", single.substr(0, single.find("[[flipper]]") + 20));
    spit(dir_ + "/cut.toml", single.substr(0, single.find("[launcher]")));
    spit(dir_ + "/unreadable.toml", single);
    ::chmod((dir_ + "/unreadable.toml").c_str(), 0);
    // 100 MB, sparse: a file of zeros that takes no disk space.
    const int fd = ::open((dir_ + "/huge").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      EXPECT_EQ(::ftruncate(fd, 100 << 20), 0);
      ::close(fd);
    }
    spit(dir_ + "/a_file", "not a folder\n");
    // A real agent file, and one cut short.
    const Result t1 = run("train --agent q --table single --balls 20 --seed 2 --save " + dir_ +
                          "/good.agent" + kSmall);
    EXPECT_EQ(t1.code, 0) << t1.out;
    const std::string good = slurp(dir_ + "/good.agent");
    spit(dir_ + "/truncated.agent", good.substr(0, good.size() / 2));
    spit(dir_ + "/unreadable.agent", good);
    ::chmod((dir_ + "/unreadable.agent").c_str(), 0);
    spit(dir_ + "/good.csv", "balls,mean_score\n100,1.5\n200,2\n");
    spit(dir_ + "/truncated.csv", "balls,mean_sc");
    spit(dir_ + "/unreadable.csv", "balls,mean_score\n100,1.5\n");
    ::chmod((dir_ + "/unreadable.csv").c_str(), 0);
    spit(dir_ + "/unreadable.scores", std::string(pinball::kScoresHeader) + "\n");
    ::chmod((dir_ + "/unreadable.scores").c_str(), 0);
  }
  static void TearDownTestSuite() {
    // A failed test may have left its mounts behind.
    for (const char* m : {"/ro", "/full"}) ::umount((dir_ + m).c_str());
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  static std::string d(const std::string& name) { return dir_ + "/" + name; }

  static void expect_error(const std::string& args, const std::vector<std::string>& says,
                           int code = 2) {
    const Result r = run(args);
    EXPECT_TRUE(pinball_test::exits_saying(r, code, says)) << "pinball " << args;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  }

  static std::string dir_;
};
std::string BadInput::dir_;

// --- table files, through every command that takes one --------------------------------------

// A bad file, and what the error about it says.
struct FileCase {
  std::string file;
  std::string says;
};

const char* const kTableCommands[] = {
    "check-table ",
    "eval --balls 1 --table ",
    "train --agent q --balls 1 --save /tmp/pinball_bad_input_unused.agent --table ",
    "agents --table ",
    "compare --balls 1 --agents do-nothing --no-human --table ",
    "soak --balls 1 --table ",
    "play --screenshot /tmp/pinball_bad_input_unused.png --table ",
    "watch --agent flail --screenshot /tmp/pinball_bad_input_unused.png --table ",
};

TEST_F(BadInput, TableFilesThatAreNotTablesAreNamedByEveryCommand) {
  const std::vector<FileCase> cases = {
      {d("missing.toml"), "no such file"},
      {d("empty"), "empty table file"},
      {d("dir"), "is a directory"},
      {d("binary"), "binary file, not a TOML table"},
      {d("truncated.toml"), "encountered end-of-file"},
      {d("cut.toml"), "missing required section [launcher]"},
      {d("huge"), "too large"},
  };
  for (const char* cmd : kTableCommands) {
    for (const FileCase& c : cases) expect_error(cmd + c.file, {c.file, c.says});
  }
}

TEST_F(BadInput, UnreadableTableIsPermissionDenied) {
  if (!can_run_as_nobody()) GTEST_SKIP() << "root, and setpriv cannot drop to nobody here";
  for (const char* cmd : {"check-table ", "eval --balls 1 --table "}) {
    const Result r = run_unprivileged(cmd + d("unreadable.toml"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
  }
}

// --- agent files ------------------------------------------------------------------------------

TEST_F(BadInput, AgentFilesThatAreNotAgentsAreNamedByEveryCommand) {
  const std::vector<FileCase> cases = {
      {d("missing.agent"), "no such file"},
      {d("empty"), "not a pinball agent file (the file is empty)"},
      {d("dir"), "is not a regular file"},
      {d("binary"), "not a pinball agent file"},
      {d("truncated.agent"), "checksum mismatch"},
      {d("huge"), "not a pinball agent file"},
      {kTables + "/single.toml", "not a pinball agent file"},
  };
  for (const FileCase& c : cases) {
    expect_error("eval --balls 1 --table single --load " + c.file, {c.file, c.says});
    expect_error("compare --balls 1 --agents do-nothing --no-human --load q=" + c.file,
                 {c.file, c.says});
  }
  // --resume reads the file it will overwrite: a bad one is refused and left alone.
  for (const char* name : {"empty", "binary", "truncated.agent"}) {
    const std::string copy = d(std::string("resume-") + name);
    fs::copy_file(d(name), copy, fs::copy_options::overwrite_existing);
    const std::string before = slurp(copy);
    expect_error("train --balls 40 --table single --resume --save " + copy, {copy});
    EXPECT_EQ(slurp(copy), before) << "a refused --resume must not touch the file";
  }
  expect_error("train --balls 40 --table single --resume --save " + d("missing.agent"),
               {"no such file"});
  expect_error("train --balls 40 --table single --resume --save " + d("dir"),
               {"is not a regular file"});
}

TEST_F(BadInput, UnreadableAgentIsPermissionDenied) {
  if (!can_run_as_nobody()) GTEST_SKIP() << "root, and setpriv cannot drop to nobody here";
  const Result r = run_unprivileged("eval --balls 1 --table " + kTables + "/single.toml --load " +
                                    d("unreadable.agent"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
}

TEST_F(BadInput, AgentForAnotherTableOrKindIsRefused) {
  expect_error("eval --balls 1 --table composite --load " + d("good.agent"),
               {"was trained on table 'single'"});
  expect_error("eval --balls 1 --table single --agent switched-q --load " + d("good.agent"),
               {"holds a 'q' agent, not 'switched-q'"});
}

// --- curve CSVs (plot) and the scores file (compare) ------------------------------------------

TEST_F(BadInput, CurveFilesThatAreNotCurvesAreNamed) {
  const std::string out = " --out " + d("plot.png");
  expect_error("plot " + d("missing.csv") + out, {d("missing.csv"), "no such file"});
  expect_error("plot " + d("empty") + out, {d("empty"), "empty file"});
  expect_error("plot " + d("dir") + out, {d("dir"), "not a regular file"});
  expect_error("plot " + d("binary") + out, {d("binary") + ":1", "expected the header"});
  expect_error("plot " + d("truncated.csv") + out, {d("truncated.csv") + ":1", "header"});
  expect_error("plot " + d("huge") + out, {d("huge") + ":1", "expected the header"});
  if (can_run_as_nobody()) {
    const Result r = run_unprivileged("plot " + d("unreadable.csv") + " --out /tmp/x.png");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
  }
}

TEST_F(BadInput, ScoresFileThatCannotBeReadIsAnErrorDamagedLinesAreWarnings) {
  const std::string cmd = "compare --balls 1 --agents do-nothing --scores ";
  expect_error(cmd + d("dir"), {d("dir"), "not a regular file"});
  if (can_run_as_nobody()) {
    const Result r = run_unprivileged(cmd + d("unreadable.scores"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
  }
  // The scores file is read tolerantly (docs/reliability.md): damage is skipped with a
  // warning naming the file and line, and the comparison goes on.
  for (const char* name : {"empty", "binary", "huge", "truncated.csv"}) {
    const Result r = run(cmd + d(name));
    EXPECT_EQ(r.code, 0) << name << "\n" << r.out;
    if (std::string(name) != "empty") {
      EXPECT_NE(r.out.find("warning: " + d(name) + ":"), std::string::npos) << r.out;
    }
  }
  // A missing scores file is no games yet.
  const Result m = run(cmd + d("missing.scores"));
  EXPECT_EQ(m.code, 0) << m.out;
  EXPECT_NE(m.out.find("no balls recorded"), std::string::npos) << m.out;
}

// --- arguments --------------------------------------------------------------------------------

TEST_F(BadInput, OutOfRangeAndMalformedArgumentsAreNamed) {
  const std::string save = " --save " + d("arg.agent");
  struct Case {
    std::string args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"eval --balls -1", "--balls"},
      {"eval --balls 0", "--balls"},
      {"eval --balls lots", "--balls"},
      {"eval --balls 99999999999999999999", "--balls"},
      {"eval --seed 18446744073709551616", "--seed '18446744073709551616' is not an integer"},
      {"eval --seed -1", "--seed '-1' is not an integer"},
      {"eval --seed 1e3", "--seed '1e3' is not an integer"},
      {"eval --seed ''", "--seed '' is not an integer"},
      {"eval --agent nobody", "unknown agent 'nobody'"},
      {"eval --agent q --set bogus=1", "unknown parameter 'bogus'"},
      {"eval --agent q --set nx", "--set 'nx': expected key=value"},
      {"eval --agent q --set =3", "expected key=value"},
      {"eval --agent q --set nx=many", "'many' is not a number"},
      {"eval --agent q --set nx=0", "parameter nx = 0 is out of range"},
      {"eval --agent q --set nx=2.5", "parameter nx must be an integer"},
      {"eval --agent q --set gamma=nan", "gamma"},
      {"eval --agent flail --set nx=3", "agent 'flail' has no parameters"},
      {"eval --bogus", "--bogus"},
      {"frobnicate", "frobnicate"},
      {"train --agent q --balls -5" + save, "--balls"},
      {"train --agent q --balls 10 --block 0" + save, "--block"},
      {"train --agent q --balls 10 --checkpoint-every -1" + save, "--checkpoint-every"},
      {"train --agent q --balls 10 --seed 99999999999999999999" + save, "--seed"},
      {"train --agent nobody --balls 10" + save, "unknown agent 'nobody'"},
      {"train --agent flail --balls 10" + save, "does not learn"},
      {"train --agent q --balls 10 --set bogus=1" + save, "unknown parameter 'bogus'"},
      {"train --agent q --balls 10", "--save"},
      {"train --balls 10" + save, "--agent is required"},
      {"compare --agents nobody --no-human --balls 1", "unknown agent 'nobody'"},
      {"compare --load q --no-human --balls 1", "expected NAME=FILE"},
      {"compare --balls -1", "--balls"},
      {"compare --seed x", "--seed 'x' is not an integer"},
      {"soak --balls -1", "--balls"},
      {"soak --balls 1 --agents nobody", "unknown agent 'nobody'"},
      {"soak --balls 1 --seed 18446744073709551616", "--seed"},
      {"play --balls 0 --screenshot x.png", "--balls"},
      {"play --speed 100 --screenshot x.png", "--speed"},
      {"play --size 10x10 --screenshot x.png", "--size '10x10'"},
      {"play --size wide --screenshot x.png", "--size 'wide'"},
      {"play --seed -3 --screenshot x.png", "--seed '-3' is not an integer"},
      {"play --frames 0 --screenshot x.png", "--frames"},
      {"watch --agent nobody --screenshot x.png", "nobody"},
      {"watch --screenshot x.png", "--agent"},
      {"plot --out x.png", "CSV"},
      {"check-table", "FILE"},
  };
  for (const Case& c : cases) expect_error(c.args, {c.says});
}

// --- outputs ----------------------------------------------------------------------------------

TEST_F(BadInput, OutputsInAMissingFolderOrUnderAFileAreNamed) {
  const std::string missing = d("no/such/folder");
  const std::string under_file = d("a_file");  // a regular file where a folder should be
  for (const std::string& folder : {missing, under_file}) {
    const std::string why = folder == missing ? "No such file or directory" : "Not a directory";
    expect_error("train --agent q --balls 2 --save " + folder + "/x.agent" + kSmall,
                 {folder + "/x.agent", why});
    expect_error("train --agent q --balls 2 --save " + d("out.agent") + " --curve " + folder +
                     "/c.csv" + kSmall,
                 {folder + "/c.csv", why});
    expect_error("plot " + d("good.csv") + " --out " + folder + "/p.png", {folder + "/p.png"});
    expect_error("compare --balls 1 --agents do-nothing --no-human --plot " + folder + "/b.png",
                 {folder + "/b.png"});
    expect_error("play --screenshot " + folder + "/s.png", {folder + "/s.png"});
    expect_error("eval --balls 1 --summary " + folder + "/s.json", {folder + "/s.json", why});
  }
}

TEST_F(BadInput, OutputsInAReadOnlyFolderAreNamed) {
  // /sys is read-only even for root.
  expect_error("train --agent q --balls 2 --save /sys/x.agent" + kSmall,
               {"/sys/x.agent", "cannot create agent file"});
  expect_error("plot " + d("good.csv") + " --out /sys/p.png", {"/sys/p.png"});
  expect_error("eval --balls 1 --summary /sys/s.json", {"/sys/s.json", "cannot write"});
  // A read-only mount says so.
  const std::string ro = d("ro");
  fs::create_directory(ro);
  if (::mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a read-only tmpfs here (not root?)";
  }
  expect_error("train --agent q --balls 2 --save " + ro + "/x.agent" + kSmall,
               {ro + "/x.agent", "Read-only file system"});
  expect_error(
      "train --agent q --balls 2 --save " + d("out2.agent") + " --curve " + ro + "/c.csv" + kSmall,
      {ro + "/c.csv", "Read-only file system"});
  expect_error("plot " + d("good.csv") + " --out " + ro + "/p.png", {ro + "/p.png"});
  ::umount(ro.c_str());
}

TEST_F(BadInput, OutputsOntoDevicesAreRefusedNotReplaced) {
  // Agent and curve files are written to a temporary file and renamed over the old one; as
  // root that would turn /dev/null into a regular file. They refuse instead.
  struct stat before {};
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  expect_error("train --agent q --balls 2 --save /dev/null" + kSmall,
               {"/dev/null", "not a regular file"});
  expect_error(
      "train --agent q --balls 2 --save " + d("out3.agent") + " --curve /dev/null" + kSmall,
      {"/dev/null", "not a regular file"});
  expect_error("eval --balls 1 --summary /dev/null", {"/dev/null", "not a regular file"});
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode)) << "/dev/null is no longer a device";
  EXPECT_EQ(after.st_rdev, before.st_rdev);
  expect_error("train --agent q --balls 2 --save " + d("dir") + kSmall,
               {d("dir"), "not a regular file"});
}

TEST_F(BadInput, StandardOutputOnAFullDiskIsAnError) {
  for (const char* args :
       {"eval --balls 2", "eval --balls 2 --json", "check-table single", "agents",
        "compare --balls 1 --agents do-nothing --no-human --json", "soak --balls 2"}) {
    std::string a = args;
    if (a == "check-table single") a = "check-table " + kTables + "/single.toml";
    const Result r = run_cmd(std::string(PINBALL_BINARY) + " " + a + " 2>&1 >/dev/full", false);
    EXPECT_EQ(r.code, 2) << a << "\n" << r.out;
    EXPECT_NE(r.out.find("cannot write the standard output"), std::string::npos) << a << r.out;
  }
  // PNG outputs are written through a temporary file too: a device is refused, not replaced.
  expect_error("plot " + d("good.csv") + " --out /dev/full", {"/dev/full", "not a regular file"});
}

TEST_F(BadInput, FullDiskReportsTheWriteErrorAndKeepsTheEarlierFile) {
  const std::string m = d("full");
  fs::create_directory(m);
  if (::mount("tmpfs", m.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (not root?)";
  }
  // An earlier agent file and curve, then fill the disk.
  const std::string agent = m + "/q.agent", curve = m + "/q.csv";
  const Result first = run("train --agent q --table single --balls 20 --block 10 --seed 5 --save " +
                           agent + " --curve " + curve + kSmall);
  ASSERT_EQ(first.code, 0) << first.out;
  const std::string agent_before = slurp(agent), curve_before = slurp(curve);
  ASSERT_FALSE(agent_before.empty());
  const std::string png = m + "/p.png";
  const Result plotted = run("plot " + d("good.csv") + " --out " + png);
  ASSERT_EQ(plotted.code, 0) << plotted.out;
  const std::string png_before = slurp(png);
  {
    std::ofstream fill(m + "/filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 64 && fill; ++i) fill.write(block.data(), block.size()), fill.flush();
  }
  // Retraining into the same files: the first write already fails.
  const Result again = run("train --agent q --table single --balls 40 --seed 6 --save " + agent +
                           " --curve " + curve + kSmall);
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_NE(again.out.find(agent), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("No space left on device"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(agent), agent_before) << "the earlier agent file must be left intact";
  EXPECT_EQ(slurp(curve), curve_before) << "the earlier curve must be left intact";
  // --resume continues the run and saves: the same failure, the same intact file.
  const Result resumed = run("train --table single --balls 40 --resume --save " + agent);
  EXPECT_EQ(resumed.code, 2) << resumed.out;
  EXPECT_NE(resumed.out.find("No space left on device"), std::string::npos) << resumed.out;
  EXPECT_EQ(slurp(agent), agent_before);
  // The curve alone failing (agent written elsewhere) is reported too.
  fs::remove(m + "/filler");
  {
    std::ofstream fill(m + "/filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 64 && fill; ++i) fill.write(block.data(), block.size()), fill.flush();
  }
  const Result curve_only = run("train --agent q --table single --balls 20 --block 10 --save " +
                                d("elsewhere.agent") + " --curve " + curve + kSmall);
  EXPECT_EQ(curve_only.code, 2) << curve_only.out;
  EXPECT_NE(curve_only.out.find(curve), std::string::npos) << curve_only.out;
  EXPECT_EQ(slurp(curve), curve_before);
  // A PNG (plot) on the full disk: the error, and the earlier picture left whole.
  const Result replot = run("plot " + curve + " --out " + png);
  EXPECT_EQ(replot.code, 2) << replot.out;
  EXPECT_NE(replot.out.find(png + ": cannot write PNG: No space left on device"), std::string::npos)
      << replot.out;
  EXPECT_EQ(slurp(png), png_before) << "the earlier PNG must be left intact";
  // No temporary files are left behind.
  for (const auto& e : fs::directory_iterator(m)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  ::umount(m.c_str());
}

TEST_F(BadInput, ScoresAppendOnAFullDiskThrowsNamingTheFile) {
  try {
    pinball::append_score("/dev/full",
                          pinball::ScoreRecord{"2026-12-12T10:00:00Z", "ann", "single", 3});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
}

}  // namespace
