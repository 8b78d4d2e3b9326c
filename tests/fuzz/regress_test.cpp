// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Replays every saved fuzzer input through the harnesses (harness.hpp): the crashing inputs the
// fuzzers found (tests/fuzz/regress/<target>/, kept after each fix) and the seed corpora
// (tests/fuzz/corpus/<target>/, and tables/*.toml for the table harness). Runs in the normal
// suite, with no fuzzer needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../test_files.hpp"
#include "harness.hpp"
#include "pinball/physics/table_loader.hpp"
#include "pinball/rl/agent_file.hpp"

namespace pinball::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  for (const char* kind : {"corpus", "regress"}) {
    const fs::path dir = fs::path(PINBALL_FUZZ_DIR) / kind / target;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
    }
  }
  if (target == "table") {  // the shipped tables seed the table fuzzer too
    for (const auto& e : fs::directory_iterator(PINBALL_TABLES_DIR)) {
      if (e.path().extension() == ".toml") out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

using pinball_test::slurp;

// How many of a target's inputs came from each place: its seed corpus, the fuzzers' findings
// (kept after each fix, never removed) and elsewhere (the shipped tables, for the table
// harness).
struct Replayed {
  int corpus = 0, regress = 0, other = 0;
};

void replay(const std::string& target, int (*one)(const std::uint8_t*, std::size_t),
            Replayed& replayed) {
  const auto files = inputs(target);
  ASSERT_FALSE(files.empty()) << "no inputs for " << target << " under " << PINBALL_FUZZ_DIR;
  for (const auto& f : files) {
    const std::string bytes = slurp(f);
    try {
      one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
    const fs::path kind = f.parent_path().parent_path();
    if (kind == fs::path(PINBALL_FUZZ_DIR) / "corpus") {
      ++replayed.corpus;
    } else if (kind == fs::path(PINBALL_FUZZ_DIR) / "regress") {
      ++replayed.regress;
    } else {
      ++replayed.other;
    }
  }
}

// Each test replays at least the inputs committed for its target (the findings are never
// removed), so a folder that went missing, or was not found, fails instead of replaying less.
TEST(FuzzRegress, TableInputsAreRejectedCleanlyOrSimulate) {
  Replayed r;
  ASSERT_NO_FATAL_FAILURE(replay("table", table_one, r));
  EXPECT_GE(r.regress, 11) << "the toml-unreachable-* findings (docs/reliability.md)";
  EXPECT_GE(r.corpus, 1);
  EXPECT_GE(r.other, 3) << "the shipped tables";
}

TEST(FuzzRegress, AgentFileInputsAreRejectedCleanlyOrRoundTrip) {
  Replayed r;
  ASSERT_NO_FATAL_FAILURE(replay("agent", agent_one, r));
  EXPECT_GE(r.regress, 1) << "param-error-without-file-name (docs/reliability.md)";
  EXPECT_GE(r.corpus, 1);
}

TEST(FuzzRegress, ScoresInputsGiveOnlyWellFormedRecords) {
  Replayed r;
  ASSERT_NO_FATAL_FAILURE(replay("scores", scores_one, r));
  EXPECT_GE(r.corpus, 1);
}

// The fix for the toml++ 3.3.0 finding (docs/reliability.md): a table file is ASCII, so no
// non-ASCII code point ever reaches toml++'s whitespace test (the argument is above
// refuse_non_ascii in table_loader.cpp). Every non-ASCII byte is refused at its position,
// wherever it is; non-ASCII text is written as \uXXXX escapes, which toml++ decodes without
// that test.
TEST(FuzzRegress, NonAsciiIsRefusedWhereItIsAndEscapesAreRead) {
  auto error_of = [](const std::string& text) {
    try {
      parse_table(text, "t.toml");
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto refused_at = [&](const std::string& text, const std::string& at) {
    const std::string e = error_of(text);
    if (e.rfind("t.toml:" + at + ": a non-ASCII character (U+", 0) == 0 &&
        e.find("\\u") != std::string::npos)
      return testing::AssertionSuccess();
    return testing::AssertionFailure() << text << " -> " << e;
  };
  // Each a past finding: what the shadow lexer refused before, and still refused; then what
  // it let through to toml++ (inside strings and comments, where toml++ 3.3.0 does not test
  // it), refused too now: one rule, with no lexer to get wrong. The text, and where it is
  // refused (line:column).
  const std::pair<const char*, const char*> findings[] = {
      {"caf\xc3\xa9 = 1\n", "1:4"},
      {"x = 1 \xc2\xa7\n", "1:7"},
      {"s = \"\"\"\\\n  \xc2\xa7\"\"\"\n", "2:3"},
      {"x = 1'\xc3\xa9'\n", "1:7"},
      {"x = 1.'\xc3\xa9'\n", "1:8"},
      {"a=+\'\'\'x=\'\'\'\xef\xbb\xbf\'\'\'\n", "1:12"},
      {"x = 1979-05-27 0=\"\xc3\xa9\"\n", "1:19"},
      {"x = 1979-05-27 0\n\"\xc3\xa9\" = 1\n", "2:2"},
      {"s = \"\"\"\\\xc3\xa9\"\"\"\n", "1:9"},
      {"s = \"\"\"\\ \t\xc3\xa9\"\"\"\n", "1:11"},
      {"\"\xc3\xa9\" = 1\n", "1:2"},
      {"x = [ # \xc3\xa9\n]\n", "1:9"},
      {"x = 1979-05-27 07:32:00 # \xc3\xa9\n", "1:27"},
  };
  for (const auto& [text, at] : findings) EXPECT_TRUE(refused_at(text, at));
  // A code point beyond U+FFFF is named with its \U escape; a byte that is not UTF-8 by its
  // value.
  const std::string emoji = error_of("# \xf0\x9f\x98\x80\n");
  EXPECT_EQ(emoji.rfind("t.toml:1:3: a non-ASCII character (U+1F600)", 0), 0u) << emoji;
  EXPECT_NE(emoji.find("\\U0001F600"), std::string::npos) << emoji;
  const std::string bad = error_of("x = 1 # \xff\n");
  EXPECT_EQ(bad.rfind("t.toml:1:9: a byte 0xFF that is neither ASCII nor UTF-8", 0), 0u) << bad;

  // Escapes in basic and multi-line basic strings (non-ASCII whitespace among them), after a
  // byte-order mark: read, and they arrive as UTF-8.
  std::ifstream in(std::string(PINBALL_TABLES_DIR) + "/single.toml");
  std::ostringstream os;
  os << in.rdbuf();
  const std::string single = os.str();
  const auto at = single.find("description = ");
  const auto eol = single.find('\n', at);
  auto with_description = [&](const std::string& value) {
    return "\xef\xbb\xbf# a comment\n" + single.substr(0, at) + "description = " + value +
           single.substr(eol);
  };
  const std::string basic = "\"Caf\\u00e9 \\u2013 \\U0001F600 'q' \\\" # not a comment\"";
  ASSERT_EQ(error_of(with_description(basic)), "accepted");
  EXPECT_EQ(parse_table(with_description(basic), "t.toml").description,
            "Caf\xc3\xa9 \xe2\x80\x93 \xf0\x9f\x98\x80 'q' \" # not a comment");
  EXPECT_EQ(
      parse_table(with_description("\"\"\"multi \\u00a0 \\u3000\"\"\""), "t.toml").description,
      "multi \xc2\xa0 \xe3\x80\x80");
  // ... but only a byte-order mark at the very start: anywhere else it is a character.
  EXPECT_TRUE(refused_at("\n\xef\xbb\xbf", "2:1"));
}

TEST(FuzzCorpus, SeedAgentFilesAreValidSoTheFuzzerStartsDeep) {
  // A seed that no longer loads (say, after a file-format change) would leave the fuzzer
  // mutating rejects only: regenerate them (docs/reliability.md says how).
  int loaded = 0;
  for (const auto& f : inputs("agent")) {
    if (f.parent_path().filename() != "agent" ||
        f.parent_path().parent_path().filename() != "corpus")
      continue;
    const std::string name = f.filename().string();
    const std::string table = name.find("composite") != std::string::npos ? "composite" : "single";
    const TableSpec t = load_table(std::string(PINBALL_TABLES_DIR) + "/" + table + ".toml");
    EXPECT_NO_THROW(load_agent(f.string(), t)) << f;
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

}  // namespace
}  // namespace pinball::fuzz
