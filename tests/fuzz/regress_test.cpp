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

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void replay(const std::string& target, int (*one)(const std::uint8_t*, std::size_t)) {
  const auto files = inputs(target);
  ASSERT_FALSE(files.empty()) << "no inputs for " << target << " under " << PINBALL_FUZZ_DIR;
  for (const auto& f : files) {
    const std::string bytes = slurp(f);
    try {
      one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
  std::cout << "[ info ] " << target << ": " << files.size() << " inputs replayed\n";
}

TEST(FuzzRegress, TableInputsAreRejectedCleanlyOrSimulate) {
  replay("table", table_one);
}

TEST(FuzzRegress, AgentFileInputsAreRejectedCleanlyOrRoundTrip) {
  replay("agent", agent_one);
}

TEST(FuzzRegress, ScoresInputsGiveOnlyWellFormedRecords) {
  replay("scores", scores_one);
}

// The fix for the toml++ 3.3.0 finding (docs/reliability.md): non-ASCII outside strings and
// comments is refused with a position before toml++ sees it; inside them it is still fine.
TEST(FuzzRegress, NonAsciiOutsideStringsIsRefusedNonAsciiInsideIsRead) {
  auto error_of = [](const std::string& text) {
    try {
      parse_table(text, "t.toml");
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string cafe = error_of("caf\xc3\xa9 = 1\n");
  EXPECT_EQ(cafe.rfind("t.toml:1:4: a non-ASCII character outside", 0), 0u) << cafe;
  const std::string after = error_of("x = 1 \xc2\xa7\n");
  EXPECT_EQ(after.rfind("t.toml:1:7: a non-ASCII character outside", 0), 0u) << after;
  const std::string cont = error_of("s = \"\"\"\\\n  \xc2\xa7\"\"\"\n");
  EXPECT_EQ(cont.rfind("t.toml:2:3: a non-ASCII character right after", 0), 0u) << cont;
  // toml++ reads a quote inside a value as part of a malformed number, testing what follows.
  const std::string quote = error_of("x = 1'\xc3\xa9'\n");
  EXPECT_EQ(quote.rfind("t.toml:1:7: a non-ASCII character outside", 0), 0u) << quote;
  const std::string dot = error_of("x = 1.'\xc3\xa9'\n");
  EXPECT_EQ(dot.rfind("t.toml:1:8: a non-ASCII character outside", 0), 0u) << dot;
  // ... and reads such a value to the next whitespace, ',', ']', '}' or '#', '=' included.
  const std::string eq = error_of("a=+\'\'\'x=\'\'\'\xef\xbb\xbf\'\'\'\n");
  EXPECT_EQ(eq.rfind("t.toml:1:12: a non-ASCII character outside", 0), 0u) << eq;
  // ... and past a space after a date (a date-time), taking one character whatever it is.
  for (const std::string doc :
       {"x = 1979-05-27 0=\"\xc3\xa9\"\n", "x = 1979-05-27 0\n\"\xc3\xa9\" = 1\n",
        "x = 1979-05-27 0#\xc3\xa9\n", "x = 1979-05-27 0,\"\xc3\xa9\"\n",
        "x = [1979-05-27 0=\"\xc3\xa9\"]\n", "x = 1_979-05-27 0=\"\xc3\xa9\"\n",
        "x = 1979-05-27 0\xc3\xa9\n"}) {
    const std::string e = error_of(doc);
    EXPECT_NE(e.find("a non-ASCII character outside"), std::string::npos) << doc << " -> " << e;
  }
  // A real date-time followed by a comment is still read.
  EXPECT_EQ(error_of("x = 1979-05-27 07:32:00 # \xc3\xa9\n").find("non-ASCII"), std::string::npos);
  // ... and the character after every backslash in a multi-line basic string.
  for (const std::string escape : {"\\\xc3\xa9", "\\ \t\xc3\xa9"}) {
    const std::string e = error_of("s = \"\"\"" + escape + "\"\"\"\n");
    EXPECT_NE(e.find("a non-ASCII character after a backslash"), std::string::npos) << e;
  }
  // Strings where keys and values begin: quoted and dotted keys, headers, arrays, inline
  // tables. These reach toml++, which reports what the table lacks (not the non-ASCII text).
  for (const std::string doc :
       {"\"\xc3\xa9\" = 1\n", "a . '\xc3\xa9' . \"\xc3\xa9\" = 1\n", "[ \"\xc3\xa9\" ]\n",
        "[[ a.'\xc3\xa9' ]]\n",
        "x = [ # \xc3\xa9\n  '\xc3\xa9', [\"\xc3\xa9\"], { \"\xc3\xa9\" = '\xc3\xa9' },\n]\n",
        "t = { a = 1, '\xc3\xa9' = { b = [1, \"\xc3\xa9\"] } }\n"}) {
    const std::string e = error_of(doc);
    EXPECT_EQ(e.find("non-ASCII"), std::string::npos) << doc << " -> " << e;
    EXPECT_NE(e, "accepted") << doc;
  }
  // Inside strings (all four kinds), comments and after a byte-order mark: read as before.
  std::ifstream in(std::string(PINBALL_TABLES_DIR) + "/single.toml");
  std::ostringstream os;
  os << in.rdbuf();
  const std::string single = os.str();
  const auto at = single.find("description = ");
  const auto eol = single.find('\n', at);
  auto with_description = [&](const std::string& value) {
    return "\xef\xbb\xbf# \xc3\xa9t\xc3\xa9\n" + single.substr(0, at) + "description = " + value +
           " # a comment \xc3\xa9\n" + single.substr(eol + 1);
  };
  const std::string basic = "\"Caf\xc3\xa9 \xe2\x80\x93 'q' \\\" # not a comment \xc2\xa7\"";
  EXPECT_EQ(error_of(with_description(basic)), "accepted");
  EXPECT_EQ(parse_table(with_description(basic), "t.toml").description,
            "Caf\xc3\xa9 \xe2\x80\x93 'q' \" # not a comment \xc2\xa7");
  for (const std::string value : {"'lit\xc3\xa9ral'", "\"\"\"multi\n\xc3\xa9\"\"\"\"",
                                  "'''multi\n\xc3\xa9 '' '''", "\"\"\"ends with \\\n\"\"\""}) {
    EXPECT_EQ(error_of(with_description(value)), "accepted") << value;
  }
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
