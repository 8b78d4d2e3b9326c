// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball help [CMD]` and `pinball --version` / `-V` through the real binary (issue 30): the
// help of every command, exit 0; the version from CMakeLists.txt's project(), exit 0; a word
// that names no command, a clear error and exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

using pinball_test::Result;
using pinball_test::run;
using pinball_test::run_cmd;

// The command names `pinball --help` lists under Subcommands.
std::vector<std::string> listed_commands() {
  const Result r = run_cmd(std::string(PINBALL_BINARY) + " --help", false);
  std::vector<std::string> names;
  const auto at = r.out.find("Subcommands:\n");
  if (at == std::string::npos) return names;
  std::size_t pos = at + 13;
  while (pos < r.out.size() && r.out.compare(pos, 2, "  ") == 0) {
    const auto end = r.out.find_first_of(" \n", pos + 2);
    names.push_back(r.out.substr(pos + 2, end - pos - 2));
    pos = r.out.find('\n', pos);
    if (pos == std::string::npos) break;
    ++pos;
  }
  return names;
}

TEST(HelpCli, VersionAndItsShortFormPrintTheProjectVersionAndExitZero) {
  for (const char* flag : {"--version", "-V"}) {
    const Result r = run_cmd(std::string(PINBALL_BINARY) + " " + flag, false);
    EXPECT_EQ(r.code, 0) << flag << ": " << r.out;
    // First line: "<command> <version>", as help2man reads it for the man page.
    const std::string first = r.out.substr(0, r.out.find('\n'));
    EXPECT_EQ(first, std::string(PINBALL_EXE_NAME) + " " + PINBALL_VERSION) << flag;
    EXPECT_NE(r.out.find("Copyright (c) 2026 The pinball authors"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("MIT"), std::string::npos) << r.out;
  }
}

TEST(HelpCli, HelpAlonePrintsTheTopHelpAndExitsZero) {
  const Result help = run_cmd(std::string(PINBALL_BINARY) + " help", false);
  const Result flag = run_cmd(std::string(PINBALL_BINARY) + " --help", false);
  EXPECT_EQ(help.code, 0) << help.out;
  EXPECT_EQ(help.out, flag.out);
  EXPECT_NE(help.out.find("Subcommands:"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("Usage: " + std::string(PINBALL_EXE_NAME) + " "), std::string::npos)
      << "the usage names the command, not the path it was run by: " << help.out;
}

TEST(HelpCli, HelpOfEveryCommandIsThatCommandsHelp) {
  const std::vector<std::string> commands = listed_commands();
  ASSERT_GE(commands.size(), 14u);
  EXPECT_NE(std::find(commands.begin(), commands.end(), "help"), commands.end())
      << "help is listed among the commands";
  for (const std::string& c : commands) {
    const Result help = run_cmd(std::string(PINBALL_BINARY) + " help " + c, false);
    const Result flag = run_cmd(std::string(PINBALL_BINARY) + " " + c + " --help", false);
    EXPECT_EQ(help.code, 0) << c << ": " << help.out;
    EXPECT_EQ(flag.code, 0) << c << ": " << flag.out;
    EXPECT_EQ(help.out, flag.out) << c;
    EXPECT_NE(help.out.find("Usage: " + std::string(PINBALL_EXE_NAME) + " " + c), std::string::npos)
        << help.out;
  }
}

TEST(HelpCli, HelpOfNoCommandIsAClearErrorWithExitTwo) {
  const Result r = run("help nosuch");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out.rfind("pinball: error: no command 'nosuch'", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("eval, check-table"), std::string::npos) << "lists the commands: " << r.out;
  // A near miss gets a suggestion.
  const Result typo = run("help evl");
  EXPECT_EQ(typo.code, 2) << typo.out;
  EXPECT_NE(typo.out.find("did you mean eval?"), std::string::npos) << typo.out;
  // help takes one command.
  const Result two = run("help eval train");
  EXPECT_EQ(two.code, 2) << two.out;
  EXPECT_NE(two.out.find("help takes one command"), std::string::npos) << two.out;
}

TEST(HelpCli, HelpsOwnHelpNamesItsArgument) {
  const Result r = run_cmd(std::string(PINBALL_BINARY) + " help --help", false);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("help [OPTIONS] [command]"), std::string::npos) << r.out;
}

}  // namespace
