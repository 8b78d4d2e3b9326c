// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Faults during work: `pinball train` killed with SIGKILL at random moments and resumed,
// stopped with SIGTERM / SIGINT; two processes appending to one scores file; a torn last line.
// What is guaranteed (docs/reliability.md): the agent file on disk is always the last complete
// checkpoint (written to a temporary file, fsynced, renamed); --resume continues from it, and
// since ball i is always played with seed derive_seed(S, i) and the agent's RNG state is in the
// checkpoint, the balls after it are replayed exactly: the finished file is byte for byte the
// uninterrupted run's.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../sanitized.hpp"
#include "cli_run.hpp"
#include "pinball/game/scores.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"

namespace {

namespace fs = std::filesystem;

using pinball_test::slurp;

// A fresh folder, removed when the test binary exits.
std::string temp_dir(const std::string& name) {
  struct Cleanup {
    std::vector<std::string> dirs;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  cleanup.dirs.push_back(pinball_test::make_temp_dir("pinball_fault_" + name, "/tmp"));
  return cleanup.dirs.back();
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Starts pinball with `args` (split on spaces), stdout and stderr to `log`; default signal
// dispositions (a shell would ignore SIGINT in a background child).
pid_t spawn(const std::string& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) dup2(fileno(stdout), fileno(stderr));
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    std::vector<std::string> words = split(args);
    std::vector<char*> argv;
    std::string bin = PINBALL_BINARY;
    argv.push_back(bin.data());
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(PINBALL_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to `seconds` for `pid`; kills it if it is still running (a hang is a failure).
int wait_for(pid_t pid, double seconds, bool* hung = nullptr) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      if (hung) *hung = true;
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (hung) *hung = false;
  return status;
}

bool wait_until_exists(const std::string& path, double seconds) {
  return pinball_test::wait_until([&] { return fs::exists(path); }, seconds);
}

pinball::ScoreRecord rec(const std::string& player, std::int64_t score) {
  return pinball::ScoreRecord{"2026-12-12T10:00:00Z", player, "single", score};
}

const std::string kRun =
    " --agent q --table single --seed 7 --block 500 --checkpoint-every 100 --set nvx=3 --set "
    "nvy=3 --set nx=5 --set ny=5";
// Short enough for the suite (about 0.4 s of training in the optimised build on the project's
// machine, 2 to 3 s under the sanitizers with a third of the balls); the kill moments are
// drawn within the time the whole run took here (whole_run_seconds).
const std::int64_t kBalls = pinball_test::cases(3000);

pinball::TableSpec single() {
  return pinball::load_table(std::string(PINBALL_TABLES_DIR) + "/single.toml");
}

// The uninterrupted run, once for the tests below, and how long it took (wall seconds).
double whole_seconds = 0;
const std::string& whole_run(std::string* curve = nullptr) {
  static std::string dir = temp_dir("whole");
  static std::string agent = [] {
    const std::string log = dir + "/whole.log";
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = spawn("train --balls " + std::to_string(kBalls) + " --save " + dir +
                                "/whole.agent --curve " + dir + "/whole.csv" + kRun,
                            log);
    const int status = wait_for(pid, 600);
    whole_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);
    return slurp(dir + "/whole.agent");
  }();
  static std::string csv = slurp(dir + "/whole.csv");
  if (curve) *curve = csv;
  return agent;
}

TEST(TrainFault, SigkillAtRandomMomentsLeavesTheLastCheckpointAndResumeEqualsTheWholeRun) {
  std::string whole_curve;
  const std::string& whole = whole_run(&whole_curve);
  ASSERT_FALSE(whole.empty());
  const pinball::TableSpec table = single();
  const std::string dir = temp_dir("kill");
  const std::string agent = dir + "/part.agent", curve = dir + "/part.csv";
  std::random_device rd;
  const unsigned seed = rd();
  std::mt19937 rng(seed);
  std::ostringstream story;
  story << "kill moments from seed " << seed << ":";
  std::int64_t last_done = 0;
  int kills = 0;
  for (int round = 0; round < 4; ++round) {
    const std::string args = round == 0 ? "train --balls " + std::to_string(kBalls) + " --save " +
                                              agent + " --curve " + curve + kRun
                                        : "train --balls " + std::to_string(kBalls) +
                                              " --resume --checkpoint-every 100 --table single "
                                              "--save " +
                                              agent + " --curve " + curve;
    const pid_t pid = spawn(args, dir + "/run.log");
    if (round == 0) {
      ASSERT_TRUE(wait_until_exists(agent, 60)) << slurp(dir + "/run.log");
    }
    // Within the first 60% of the time the whole run took (the first kill comes after the
    // first checkpoint, 100 balls of 3,000 in): it lands mid-run on a fast machine or a slow one.
    const int span = static_cast<int>(whole_seconds * 1000);
    const int ms =
        std::uniform_int_distribution<int>(std::max(2, span / 20), std::max(5, span * 3 / 5))(rng);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) {
      story << " finished before the kill;";
      break;  // the run finished before the kill
    }
    ++kills;
    // The file is always a complete checkpoint: it loads, and it is on a checkpoint boundary.
    pinball::LoadedAgent loaded;
    ASSERT_NO_THROW(loaded = pinball::load_agent(agent, table)) << story.str();
    const std::int64_t done = loaded.train.balls_done;
    story << " " << ms << " ms -> checkpoint at ball " << done << ";";
    EXPECT_EQ(done % 100, 0) << story.str();
    EXPECT_GE(done, last_done) << story.str();
    last_done = done;
    if (done == kBalls) {
      // Killed after the run's last save but before it exited (a loaded machine): that file is
      // the whole run's, as for a run that finished before the kill.
      story << " (after the last save);";
      break;
    }
  }
  // Finish the run.
  const pid_t pid = spawn("train --balls " + std::to_string(kBalls) +
                              " --resume --table single --save " + agent + " --curve " + curve,
                          dir + "/final.log");
  const int status = wait_for(pid, 600);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir + "/final.log");
  // The kill moments are random (the seed is in the story): at least the first kill lands
  // mid-run, or the test would prove nothing.
  EXPECT_GE(kills, 1) << story.str();
  EXPECT_EQ(slurp(agent), whole) << "resumed run differs from the uninterrupted one; "
                                 << story.str();
  EXPECT_EQ(slurp(curve), whole_curve) << story.str();
  // SIGKILL can leave the temporary file of a save in progress (FILE.tmp.PID, docs/
  // reliability.md), at most one a kill; never a damaged agent file, nor anything else.
  int left = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") == std::string::npos) continue;
    ++left;
    EXPECT_TRUE(name.rfind("part.agent.tmp.", 0) == 0 || name.rfind("part.csv.tmp.", 0) == 0)
        << name;
  }
  EXPECT_LE(left, kills) << story.str();
}

// Sends `sig` to the run `pid` where the test has seen it get to (signal_at_stop), and checks
// that it stops as a run must stop at a signal: within 30 s, exiting 128 + the signal (not
// finished, nor killed by it), saying so in `log`. Call it in ASSERT_NO_FATAL_FAILURE.
void expect_stopped_by(int sig, pid_t pid, const std::string& log) {
  int ended = 0;
  ASSERT_TRUE(pinball_test::signal_at_stop(pid, sig, &ended)) << slurp(log);
  bool hung = false;
  const int status = wait_for(pid, 30, &hung);
  ASSERT_FALSE(hung) << "no exit within 30 s of signal " << sig;
  const std::string said = slurp(log);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "the run finished instead of stopping at the signal: " << said;
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping: " << said;
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  EXPECT_NE(said.find("interrupted by signal " + std::to_string(sig)), std::string::npos) << said;
}

void stop_with(int sig) {
  const std::string& whole = whole_run();
  const pinball::TableSpec table = single();
  const std::string dir = temp_dir("stop");
  const std::string agent = dir + "/s.agent", log = dir + "/s.log";
  const pid_t pid =
      spawn("train --balls " + std::to_string(kBalls) + " --save " + agent + kRun, log);
  ASSERT_TRUE(wait_until_exists(agent, 60)) << slurp(log);
  // The signal lands mid-run however fast training is: the run is stopped as soon as its
  // first checkpoint (ball 100 of 3,000, or 1,000 under the sanitizers; the file first appears at
  // ball 0) is on disk, sent the signal, and continued, so it handles the signal long before it
  // could have finished.
  ASSERT_TRUE(
      pinball_test::wait_until([&] { return pinball_test::checkpoint_at(agent, table, 100); }, 60))
      << slurp(log);
  ASSERT_NO_FATAL_FAILURE(expect_stopped_by(sig, pid, log));
  const std::string out = slurp(log);
  EXPECT_NE(out.find("checkpoint saved to " + agent), std::string::npos) << out;
  // The stop saved the state at the ball it stopped after (not only at a checkpoint)...
  pinball::LoadedAgent loaded;
  ASSERT_NO_THROW(loaded = pinball::load_agent(agent, table));
  EXPECT_GT(loaded.train.balls_done, 0);
  // ... and resuming from there gives the uninterrupted run's file.
  const pid_t r =
      spawn("train --balls " + std::to_string(kBalls) + " --resume --table single --save " + agent,
            dir + "/r.log");
  const int rs = wait_for(r, 600);
  ASSERT_TRUE(WIFEXITED(rs) && WEXITSTATUS(rs) == 0) << slurp(dir + "/r.log");
  EXPECT_EQ(slurp(agent), whole);
}

TEST(TrainFault, SigtermSavesStateExitsWithAMessageAndResumesExactly) {
  stop_with(SIGTERM);
}

TEST(TrainFault, SigintSavesStateExitsWithAMessageAndResumesExactly) {
  stop_with(SIGINT);
}

TEST(SoakFault, SigintAndSigtermStopWithTheReportSoFarAndExit128PlusTheSignal) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string dir = temp_dir("soak");
    const std::string log = dir + "/s.log";
    const pid_t pid = spawn("soak --balls 100000000 --seed 1", log);
    // The known point: its first line is out (the signals are handled from before it, and
    // the balls start after it). There it is stopped, sent the signal and continued.
    ASSERT_TRUE(pinball_test::wait_until([&] { return !slurp(log).empty(); }, 30)) << sig;
    ASSERT_NO_FATAL_FAILURE(expect_stopped_by(sig, pid, log));
  }
}

TEST(ExperimentFault, SigtermStopsEveryRunWithItsCheckpointAndSaysHowToResume) {
  const std::string dir = temp_dir("experiment");
  const std::string out = dir + "/exp", log = dir + "/e.log";
  const pid_t pid = spawn(
      "experiment --table single --agents q --seeds 1-2 --balls 1000000 "
      "--eval-balls 10 --jobs 2 --set q:nvx=3 --set q:nvy=3 --greedy-every 1 --greedy-balls 1 "
      "--out " +
          out,
      log);
  const std::string a1 = out + "/q/seed-1/agent.agent", a2 = out + "/q/seed-2/agent.agent";
  // The known point: both runs have trained a ball (a greedy point after ball 1 is in each
  // greedy.csv). There the experiment is stopped, sent SIGTERM and continued.
  const auto trained_a_ball = [&](int seed) {
    return slurp(out + "/q/seed-" + std::to_string(seed) + "/greedy.csv").find("\n1,") !=
           std::string::npos;
  };
  ASSERT_TRUE(pinball_test::wait_until([&] { return trained_a_ball(1) && trained_a_ball(2); }, 60))
      << slurp(log);
  ASSERT_NO_FATAL_FAILURE(expect_stopped_by(SIGTERM, pid, log));
  const std::string said = slurp(log);
  EXPECT_NE(said.find("Run the same command again to resume"), std::string::npos) << said;
  // Each run stopped like `train` on SIGINT: a checkpoint at the ball it stopped after.
  for (const std::string& a : {a1, a2}) {
    pinball::LoadedAgent loaded;
    ASSERT_NO_THROW(loaded = pinball::load_agent(a, single())) << a;
    EXPECT_GT(loaded.train.balls_done, 0) << a;
    EXPECT_LT(loaded.train.balls_done, 1000000) << a;
  }
}

// --- play / watch (the front end): what exists --------------------------------------------------
// The front end installs no signal handlers (yet): SIGTERM and SIGINT end it at once, by the
// signal. What is saved is what was already on disk: every finished ball's line in the scores
// file, and a learning agent's file as of its last periodic save (every 50 balls).

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && d[0];
}

// Starts the window, waits until its status lines show `reached` (by default its first frame:
// mapped and running, its signals handled), sends `sig` there (stopped, signalled,
// continued); returns the exit status.
int signal_front_end(const std::string& args, int sig, const std::string& dir, bool* hung,
                     const std::string& reached = "frame 1 ") {
  const std::string log = dir + "/fe.log";
  const pid_t pid = spawn(args + " --status", log);
  const bool there =
      pinball_test::wait_until([&] { return slurp(log).find(reached) != std::string::npos; }, 30);
  int status = 0;
  if (!pinball_test::signal_at_stop(pid, sig, &status)) {
    *hung = false;
    return status;  // it ended first
  }
  if (!there) ADD_FAILURE() << "no '" << reached << "' in 30 s: " << slurp(log);
  return wait_for(pid, 30, hung);
}

TEST(FrontEndFault, SigtermAndSigintEndPlayAndWatchPromptlyKeepingTheScoresFile) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (CI starts Xvfb)";
  const std::string dir = temp_dir("fe");
  const std::string scores = dir + "/scores.csv";
  pinball::append_score(scores, rec("ann", 6));
  const std::string before = slurp(scores);
  for (int sig : {SIGTERM, SIGINT}) {
    for (const std::string cmd : {"play", "watch --agent flail"}) {
      bool hung = false;
      const int status = signal_front_end(cmd + " --speed 64 --scores " + scores, sig, dir, &hung);
      EXPECT_FALSE(hung) << cmd << ": still running 30 s after signal " << sig;
      EXPECT_TRUE(WIFSIGNALED(status) || WIFEXITED(status)) << cmd;
      const std::string after = slurp(scores);
      EXPECT_EQ(after.substr(0, before.size()), before) << cmd << ": earlier scores lost";
      int warnings = 0;
      pinball::read_scores(scores, [&](const std::string&) { ++warnings; });
      EXPECT_EQ(warnings, 0) << cmd << ": the scores file was damaged\n" << after;
    }
  }
}

// The promise of issue 6 for play and watch: on SIGTERM / SIGINT save what must be saved (a
// learning agent's file), say so, and exit 128 + signal, as `pinball train` does.
TEST(FrontEndFault, SigtermDuringWatchLearnSavesTheAgentAndSaysSo) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (CI starts Xvfb)";
  const std::string dir = temp_dir("fe_learn");
  const std::string agent = dir + "/w.agent";
  bool hung = false;
  const int status = signal_front_end("watch --table single --agent q --learn --load " + agent +
                                          " --speed 64 --scores " + dir + "/s.csv",
                                      SIGTERM, dir, &hung, "ball_n=2/");  // a ball learned
  ASSERT_FALSE(hung);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal: nothing saved since the last 50 balls";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_NE(slurp(dir + "/fe.log").find(agent), std::string::npos) << "no message naming the file";
  pinball::LoadedAgent loaded;
  ASSERT_NO_THROW(loaded = pinball::load_agent(agent, single()));
  EXPECT_GT(loaded.train.balls_done, 0);
}

// --- the scores file --------------------------------------------------------------------------

TEST(ScoresFault, TwoProcessesAppending500LinesEachLoseNone) {
  const std::string dir = temp_dir("scores");
  const std::string path = dir + "/deep/scores.csv";  // neither the folder nor the file exists
  const int kLines = 500;
  std::vector<pid_t> writers;
  for (const char* who : {"ann", "bob"}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        for (int i = 0; i < kLines; ++i) pinball::append_score(path, rec(who, i));
      } catch (...) {
        _exit(1);
      }
      _exit(0);
    }
    writers.push_back(pid);
  }
  for (pid_t pid : writers) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::vector<std::string> warnings;
  const auto records =
      pinball::read_scores(path, [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  ASSERT_EQ(records.size(), 2u * kLines);
  int next[2] = {0, 0};  // each writer's lines arrive whole and in its order
  for (const auto& r : records) {
    const int w = r.player == "ann" ? 0 : 1;
    EXPECT_EQ(r.ball_score, next[w]++) << r.player;
  }
  EXPECT_EQ(next[0], kLines);
  EXPECT_EQ(next[1], kLines);
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind(std::string(pinball::kScoresHeader) + "\n", 0), 0u) << "header first";
  EXPECT_EQ(text.find(pinball::kScoresHeader, 1), std::string::npos) << "one header only";
}

TEST(ScoresFault, RacingToCreateTheFileGivesOneHeaderFirst) {
  // The first append creates the file: two processes doing it at once must not let a line in
  // before the header (which would then read as a damaged line).
  const std::string dir = temp_dir("race");
  for (int round = 0; round < 40; ++round) {
    const std::string path = dir + "/s" + std::to_string(round) + ".csv";
    std::vector<pid_t> writers;
    for (int k = 0; k < 2; ++k) {
      const pid_t pid = fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        try {
          pinball::append_score(path, rec(k == 0 ? "ann" : "bob", round));
        } catch (...) {
          _exit(1);
        }
        _exit(0);
      }
      writers.push_back(pid);
    }
    for (pid_t pid : writers) waitpid(pid, nullptr, 0);
    int warnings = 0;
    const auto records = pinball::read_scores(path, [&](const std::string&) { ++warnings; });
    ASSERT_EQ(records.size(), 2u) << "round " << round << ":\n" << slurp(path);
    ASSERT_EQ(warnings, 0) << "round " << round << ":\n" << slurp(path);
  }
}

TEST(ScoresFault, TornLastLineIsSkippedWithAWarningEvenIfItParses) {
  const std::string dir = temp_dir("torn");
  const std::string path = dir + "/s.csv";
  // "12" torn after its first digit: the line would read as a score of 1.
  std::ofstream(path) << pinball::kScoresHeader << "\n2026-12-12T10:00:00Z,ann,single,30\n"
                      << "2026-12-12T10:01:00Z,dan,single,1";
  std::vector<std::string> warnings;
  auto records = pinball::read_scores(path, [&](const std::string& w) { warnings.push_back(w); });
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].player, "ann");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], path + ":3: torn last line skipped (no newline)");
  // The next append ends the torn line so that it still cannot parse, and adds its own.
  pinball::append_score(path, rec("eve", 9));
  warnings.clear();
  records = pinball::read_scores(path, [&](const std::string& w) { warnings.push_back(w); });
  ASSERT_EQ(records.size(), 2u) << slurp(path);
  EXPECT_EQ(records[1].player, "eve");
  ASSERT_EQ(warnings.size(), 1u) << slurp(path);
  EXPECT_EQ(warnings[0], path + ":3: damaged line skipped");
}

}  // namespace
