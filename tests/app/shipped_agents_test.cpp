// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The trained agents that ship (tables/agents/): they load for their tables, eval / compare
// use them for a learner given by name (and say so), --untrained does not, and they play well.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "pinball/core/check.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"
#include "pinball/rl/evaluate.hpp"

namespace shipped_agents_test {

using pinball_test::Result;
using pinball_test::run;
namespace fs = std::filesystem;

const std::string kTables = PINBALL_TABLES_DIR;

double mean_of(const std::string& out) {
  const auto at = out.find("\"mean_score\": ");
  EXPECT_NE(at, std::string::npos) << out;
  return at == std::string::npos ? -1 : std::stod(out.substr(at + 14));
}

TEST(ShippedAgents, EveryFileLoadsForItsTableAndIsSmall) {
  ::setenv("PINBALL_TABLES_DIR", kTables.c_str(), 1);  // where the binary finds them itself
  std::uintmax_t total = 0;
  int files = 0;
  for (const auto& e : fs::directory_iterator(kTables + "/agents")) {
    if (e.path().extension() != ".agent") continue;
    const std::string stem = e.path().stem().string();  // TABLE-KIND
    const auto dash = stem.find('-');
    ASSERT_NE(dash, std::string::npos) << stem;
    const std::string table = stem.substr(0, dash), kind = stem.substr(dash + 1);
    const pinball::TableSpec t = pinball::load_table(kTables + "/" + table + ".toml");
    total += fs::file_size(e.path());
    ++files;
    const pinball::LoadedAgent a = pinball::load_agent(e.path().string(), t, kind);
    EXPECT_EQ(a.agent->name(), kind);
    EXPECT_EQ(pinball::shipped_agent_path(kind, t), e.path().string());
  }
  EXPECT_GE(files, 3);
  EXPECT_LT(total, 8u << 20);  // a few MB in all
}

TEST(ShippedAgents, EvalByNameUsesTheShippedFileAndSaysSo) {
  const std::string base = "eval --agent dqn --table arcade --balls 30 --seed 5 --json";
  const Result shipped = run(base);
  ASSERT_EQ(shipped.code, 0) << shipped.out;
  EXPECT_NE(shipped.out.find("shipped trained agent"), std::string::npos) << shipped.out;
  const Result loaded = run("eval --load " + kTables +
                            "/agents/arcade-dqn.agent --table arcade --balls 30 --seed 5 --json");
  ASSERT_EQ(loaded.code, 0) << loaded.out;
  EXPECT_EQ(mean_of(shipped.out), mean_of(loaded.out));
  const Result fresh = run(base + " --untrained");
  ASSERT_EQ(fresh.code, 0) << fresh.out;
  EXPECT_NE(fresh.out.find("is untrained"), std::string::npos) << fresh.out;
  EXPECT_NE(mean_of(fresh.out), mean_of(shipped.out));
  // compare takes it too, with no --load.
  const Result c = run("compare --table arcade --agents dqn,flail --balls 20 --seed 5");
  EXPECT_EQ(c.code, 0) << c.out;
}

TEST(ShippedAgents, TheShippedDqnBeatsFlailAndCheatOnArcade) {
  // The same 300 balls (seed 77, not one the recipe or its tuning used) for each agent.
  const std::string tail = " --table arcade --balls 300 --seed 77 --json";
  const double dqn = mean_of(run("eval --agent dqn" + tail).out);
  const double flail = mean_of(run("eval --agent flail" + tail).out);
  const double cheat = mean_of(run("eval --agent cheat" + tail).out);
  EXPECT_GT(dqn, 1.3 * flail);
  EXPECT_GT(dqn, cheat);
}

TEST(ShippedAgents, ThePaperTablesShippedLearnersBeatCheat) {
  for (const char* table : {"single", "composite"}) {
    const std::string tail = std::string(" --table ") + table + " --balls 500 --seed 77 --json";
    const double dqn = mean_of(run("eval --agent dqn" + tail).out);
    const double cheat = mean_of(run("eval --agent cheat" + tail).out);
    EXPECT_GT(dqn, cheat) << table;
    // The shipped tile-q plays as trained: well above Flail (about level with Cheat on single,
    // below it on composite; on 5,000 balls 3.5 and 1.7 times Flail, docs/results.md).
    const double tile = mean_of(run("eval --agent tile-q" + tail).out);
    const double flail = mean_of(run("eval --agent flail" + tail).out);
    EXPECT_GT(tile, 1.25 * flail) << table;
  }
}

}  // namespace shipped_agents_test

namespace shipped_agents_test {

TEST(ShippedAgents, TheWindowPlaysTheShippedAgentsPlunge) {
  // watch --agent dqn: the shipped agent, under its window name, makes its own launch decision
  // as eval does (it plunges at 3/9 on this ball; Flail's launcher is always 1).
  const pinball_test::Result r = pinball_test::run(
      "watch --agent dqn --screenshot " + ::testing::TempDir() + "/w.png --frames 120 --status");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto line = r.out.rfind("frame 120 ");
  ASSERT_NE(line, std::string::npos) << r.out;
  const std::string last = r.out.substr(line);
  EXPECT_NE(last.find("player=dqn (trained)"), std::string::npos) << last;
  EXPECT_NE(last.find("launch=0.333"), std::string::npos) << last;
}

}  // namespace shipped_agents_test
