// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The table loader: the shipped tables load with their key facts, and every kind of bad table
// is a TableError whose message names file:line:column and the problem. Each bad table is a
// shipped table with one thing changed (found by key, not by value), so these tests follow the
// tables when they change slightly; the expected position is computed from the edited text.
#include "pinball/physics/table_loader.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <regex>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/physics/table_keys.hpp"

namespace pinball {
namespace {

const std::string kName = "bad.toml";  // the file name parse_table is told, for messages

using testing_support::read_text;

std::string shipped_path(const std::string& table) {
  return testing_support::shipped(table);
}
std::string single_text() {
  return testing_support::shipped_text("single");
}
std::string composite_text() {
  return testing_support::shipped_text("composite");
}

// The offset of `needle` at or after `from`. Throws if absent, so a table change that breaks
// an edit fails the test loudly instead of testing an unchanged table.
std::size_t offset_of(const std::string& text, std::string_view needle, std::size_t from = 0) {
  const std::size_t i = text.find(needle, from);
  if (i == std::string::npos) {
    throw std::logic_error("test setup: '" + std::string(needle) + "' is not in the table text");
  }
  return i;
}

// The offset of `anchor`. A section header ("[table]", "[[flipper]]...") must start a line, so
// a header mentioned in a comment is never taken for the section.
std::size_t anchor_at(const std::string& text, std::string_view anchor) {
  if (anchor.empty() || anchor[0] != '[') return offset_of(text, anchor);
  if (text.rfind(anchor, 0) == 0) return 0;
  std::string line_start = "\n";  // built in steps: GCC 12 warns falsely on "lit" + string
  line_start.append(anchor);
  return offset_of(text, line_start) + 1;
}

// "name:LINE:COLUMN: " of a byte offset into `text` (lines and columns count from 1).
std::string position(const std::string& text, std::size_t offset, const std::string& name = kName) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// "name:LINE:" of a byte offset, for errors whose column belongs to the TOML parser.
std::string line_of(const std::string& text, std::size_t offset) {
  const std::string p = position(text, offset);
  return p.substr(0, p.find(':', kName.size() + 1) + 1);
}

struct Edit {
  std::string text;  // the edited table
  std::string at;    // "bad.toml:LINE:COLUMN: ", the place the loader should blame
};

// The offset of the start of the first line "key = ..." after `anchor`.
std::size_t key_line(const std::string& text, std::string_view anchor, std::string_view key) {
  std::string line_start = "\n";  // built in steps: GCC 12 warns falsely on "lit" + string
  line_start.append(key).append(" = ");
  return offset_of(text, line_start, anchor_at(text, anchor)) + 1;
}

// Sets the value of the first `key` after `anchor` to `value`; the loader should blame it.
Edit set_value(std::string text, std::string_view anchor, std::string_view key,
               std::string_view value) {
  const std::size_t v = key_line(text, anchor, key) + key.size() + 3;
  std::size_t eol = text.find('\n', v);
  if (eol == std::string::npos) eol = text.size();
  text.replace(v, eol - v, value);
  return {text, position(text, v)};
}

// Removes the first `key` line after `anchor`; the loader should blame the section header
// `anchor`.
Edit remove_key(std::string text, std::string_view anchor, std::string_view key) {
  const std::size_t line = key_line(text, anchor, key);
  text.erase(line, offset_of(text, "\n", line) + 1 - line);
  return {text, position(text, anchor_at(text, anchor))};
}

// Inserts `line` after the line holding `anchor`; blames column `column` (from 0) of it.
Edit insert_after(std::string text, std::string_view anchor, std::string_view line,
                  std::size_t column = 0) {
  const std::size_t at = offset_of(text, "\n", anchor_at(text, anchor)) + 1;
  text.insert(at, std::string(line) + "\n");
  return {text, position(text, at + column)};
}

// Inserts `line` before the line holding `anchor` (which must start a line).
Edit insert_before(std::string text, std::string_view anchor, std::string_view line,
                   std::size_t column = 0) {
  const std::size_t at = anchor_at(text, anchor);
  text.insert(at, std::string(line) + "\n");
  return {text, position(text, at + column)};
}

// The [header] or [[header]] block starting at `from`: up to the next header or the end.
std::string block_at(const std::string& text, std::size_t from) {
  const std::size_t next = text.find("\n[", from + 1);
  return text.substr(from, next == std::string::npos ? std::string::npos : next + 1 - from);
}

// `text` with its first `header` block written again at its end.
std::string with_block_again(const std::string& text, std::string_view header) {
  return text + "\n" + block_at(text, offset_of(text, header));
}

// The place of the value of `key` in the last `header` block of `text`.
std::string last_value_at(const std::string& text, std::string_view header, std::string_view key) {
  std::string key_eq(key);  // built in steps: GCC 12 warns falsely on "lit" + string
  key_eq.append(" = ");
  return position(text, offset_of(text, key_eq, text.rfind(header)) + key_eq.size());
}

std::string remove_block(std::string text, std::string_view header) {
  const std::size_t at = anchor_at(text, header);
  return text.erase(at, block_at(text, at).size());
}

// Checks that `f` throws a TableError (never another exception) whose message starts with
// `prefix` and contains each of `words`.
template <typename F>
testing::AssertionResult throws_table_error(F&& f, const std::string& prefix,
                                            const std::vector<std::string_view>& words) {
  std::string msg;
  try {
    f();
    return testing::AssertionFailure() << "no error; expected one starting with '" << prefix << "'";
  } catch (const TableError& e) {
    msg = e.what();
  } catch (const std::exception& e) {
    return testing::AssertionFailure() << "threw a non-TableError: " << e.what();
  }
  if (msg.rfind(prefix, 0) != 0) {
    return testing::AssertionFailure()
           << "message '" << msg << "' does not start with '" << prefix << "'";
  }
  for (auto w : words) {
    if (msg.find(w) == std::string::npos) {
      return testing::AssertionFailure()
             << "message '" << msg << "' does not mention '" << w << "'";
    }
  }
  return testing::AssertionSuccess() << msg;
}

testing::AssertionResult rejects(const std::string& text, const std::string& prefix,
                                 const std::vector<std::string_view>& words) {
  return throws_table_error([&] { parse_table(text, kName); }, prefix, words);
}

// Parses `text`; passes if it loads, or fails with a TableError of the form
// "bad.toml:LINE:COLUMN: what" with LINE inside the text. Anything else fails.
testing::AssertionResult loads_or_fails_cleanly(const std::string& text) {
  static const std::regex kForm("^bad\\.toml:([0-9]+):([0-9]+): .+");
  try {
    parse_table(text, kName);
    return testing::AssertionSuccess();
  } catch (const TableError& e) {
    std::cmatch m;
    if (!std::regex_search(e.what(), m, kForm)) {
      return testing::AssertionFailure() << "badly formed message: " << e.what();
    }
    const long line = std::stol(m[1].str());
    long lines = 1;
    for (char c : text) lines += c == '\n';
    if (line < 1 || line > lines) {
      return testing::AssertionFailure() << "line " << line << " is not in the text: " << e.what();
    }
    return testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return testing::AssertionFailure() << "threw a non-TableError: " << e.what();
  }
}

int scoring_obstacles(const TableSpec& t) {
  int n = 0;
  for (const auto& o : t.obstacles) n += o.points > 0;
  return n;
}

// ---- the shipped tables ---------------------------------------------------------------------

TEST(TableLoader, ShippedSingleTableHasOneScoringObstacleWorthSixPoints) {
  const std::string path = shipped_path("single");
  const TableSpec t = load_table(path);
  EXPECT_EQ(t.name, "single");
  EXPECT_EQ(t.source_path, path);
  EXPECT_EQ(scoring_obstacles(t), 1);
  for (const auto& o : t.obstacles) {
    if (o.points > 0) {
      EXPECT_EQ(o.points, 6) << o.name;
      EXPECT_TRUE(o.group.empty()) << o.name;
    }
  }
  EXPECT_TRUE(t.bonuses.empty());
  const std::string summary = table_summary(t);
  EXPECT_EQ(summary.rfind(path + ": ok: table 'single'", 0), 0u) << summary;
  EXPECT_NE(summary.find("1 scoring obstacles"), std::string::npos) << summary;
}

TEST(TableLoader, ShippedCompositeTableHasThreeTwoPointObstaclesInOneHundredPointGroup) {
  const std::string path = shipped_path("composite");
  const TableSpec t = load_table(path);
  EXPECT_EQ(t.name, "composite");
  ASSERT_EQ(scoring_obstacles(t), 3);
  std::string group;
  for (const auto& o : t.obstacles) {
    if (o.points == 0) continue;
    EXPECT_EQ(o.points, 2) << o.name;
    EXPECT_FALSE(o.group.empty()) << o.name;
    if (group.empty()) group = o.group;
    EXPECT_EQ(o.group, group) << o.name;
  }
  ASSERT_EQ(t.bonuses.size(), 1u);
  EXPECT_EQ(t.bonuses[0].group, group);
  EXPECT_EQ(t.bonuses[0].points, 100);
  const std::string summary = table_summary(t);
  EXPECT_EQ(summary.rfind(path + ": ok: table 'composite'", 0), 0u) << summary;
  EXPECT_NE(summary.find("3 scoring obstacles"), std::string::npos) << summary;
  EXPECT_NE(summary.find("1 bonus groups"), std::string::npos) << summary;
}

TEST(TableLoader, ShippedTablesAreConsistentAndAgreeWithParseTable) {
  for (const char* name : {"single", "composite"}) {
    SCOPED_TRACE(name);
    const TableSpec t = load_table(shipped_path(name));
    ASSERT_EQ(t.flippers.size(), 2u);
    EXPECT_EQ(t.flippers[0].side, "left");
    EXPECT_EQ(t.flippers[1].side, "right");
    EXPECT_FALSE(t.walls.empty());
    EXPECT_GT(t.gravity, 0.0);
    EXPECT_LT(t.gravity, 9.81);
    EXPECT_TRUE((Rect{0, 0, t.width, t.height}.contains(t.launcher.position)));
    EXPECT_GT(t.launcher.position.y(), t.drain_y);
    EXPECT_LT(t.control.x0, t.control.x1);
    EXPECT_LT(t.control.y0, t.control.y1);
    EXPECT_GE(t.decision_interval, t.time_step);
    for (const auto& o : t.obstacles) {
      EXPECT_TRUE((Rect{0, 0, t.width, t.height}.contains(o.centre))) << o.name;
    }
    const TableSpec p = parse_table(read_text(shipped_path(name)), "x.toml");
    EXPECT_EQ(p.fingerprint(), t.fingerprint());
    EXPECT_EQ(p.source_path, "x.toml");
  }
  EXPECT_NE(load_table(shipped_path("single")).fingerprint(),
            load_table(shipped_path("composite")).fingerprint());
}

TEST(TableLoader, AnglesInTheFileAreDegreesCounterClockwise) {
  Edit e = set_value(single_text(), "[[flipper]]", "rest_deg", "-30.0");
  e = set_value(e.text, "[[flipper]]", "up_deg", "30.0");
  e = set_value(e.text, "[launcher]", "direction_deg", "45.0");
  const TableSpec t = parse_table(e.text, kName);
  EXPECT_NEAR(t.flippers[0].rest_angle, -kPi / 6, 1e-12);
  EXPECT_NEAR(t.flippers[0].up_angle, kPi / 6, 1e-12);
  EXPECT_NEAR(t.launcher.direction, kPi / 4, 1e-12);
}

TEST(TableLoader, GravityComesFromSlopeOrIsGivenDirectly) {
  // At 30 degrees (g = 4.9 m/s^2) the shipped 2.2 m/s launch no longer climbs the shooter
  // lane, which the table check refuses; 5 m/s does.
  const Edit slope = set_value(set_value(single_text(), "[launcher]", "speed", "5.0").text,
                               "[table]", "slope_deg", "30.0");
  EXPECT_NEAR(parse_table(slope.text, kName).gravity, 9.80665 * 0.5, 1e-9);
  std::string text = single_text();
  const std::size_t line = key_line(text, "[table]", "slope_deg");
  text.replace(line, offset_of(text, "\n", line) - line, "gravity = 2.5");
  EXPECT_DOUBLE_EQ(parse_table(text, kName).gravity, 2.5);
}

TEST(TableLoader, OptionalSectionsAndKeysTakeTheirDefaults) {
  std::string text = remove_block(single_text(), "[stuck]");
  text = remove_block(text, "[ball]");
  text = remove_key(text, "[[flipper]]", "omega").text;
  const TableSpec t = parse_table(text, kName);
  EXPECT_DOUBLE_EQ(t.stuck_time, 3.0);
  EXPECT_DOUBLE_EQ(t.stuck_distance, 0.005);
  EXPECT_DOUBLE_EQ(t.ball_radius, 0.0135);
  EXPECT_DOUBLE_EQ(t.flippers[0].omega, 75.0);
}

// ---- syntax, unknown and missing keys -------------------------------------------------------

TEST(TableLoader, SyntaxErrorNamesFileLineAndColumn) {
  const Edit e = set_value(single_text(), "[table]", "width", "= 0.5");
  EXPECT_TRUE(rejects(e.text, e.at, {"syntax error"}));
  const std::string text = single_text();
  std::string unclosed = text;
  const std::size_t h = offset_of(unclosed, "[launcher]");
  unclosed.erase(h + std::string("[launcher").size(), 1);  // "[launcher" then the newline
  EXPECT_TRUE(rejects(unclosed, position(unclosed, h + std::string("[launcher").size()),
                      {"syntax error", "table header"}));
}

TEST(TableLoader, DuplicateKeyIsASyntaxError) {
  const std::string text = single_text();
  const std::size_t at = key_line(text, "[table]", "height");
  const std::string line = text.substr(at, offset_of(text, "\n", at) + 1 - at);
  std::string dup = text;
  dup.insert(at + line.size(), line);
  EXPECT_TRUE(rejects(dup, line_of(dup, at + line.size()), {"syntax error", "height"}));
}

TEST(TableLoader, IntegerTooBigForSixtyFourBitsIsASyntaxError) {
  const Edit e = set_value(single_text(), "[[obstacle]]", "points", "99999999999999999999999");
  // The parser blames the end of the number; the line is what matters.
  const std::size_t at = offset_of(e.text, "99999999999999999999999");
  EXPECT_TRUE(rejects(e.text, line_of(e.text, at), {"syntax error", "64 bits"}));
}

TEST(TableLoader, UnknownTopLevelKeyNamesFileLineAndColumn) {
  const Edit e = insert_before(single_text(), "[table]", "colour = \"red\"");
  EXPECT_TRUE(rejects(e.text, e.at, {"unknown key 'colour'", "the file"}));
}

TEST(TableLoader, UnknownTopLevelSectionNamesFileLineAndColumn) {
  const std::string text = single_text() + "\n[lights]\nbrightness = 1\n";
  // toml++ places a header's key just inside the bracket.
  EXPECT_TRUE(
      rejects(text, position(text, offset_of(text, "[lights]") + 1), {"unknown section 'lights'"}));
}

TEST(TableLoader, UnknownKeyInsideSectionNamesFileLineAndColumn) {
  const Edit e = insert_after(single_text(), "[table]", "colour = 3");
  EXPECT_TRUE(rejects(e.text, e.at, {"unknown key 'colour'", "[table]", "allowed:", "width"}));
}

TEST(TableLoader, UnknownKeyInsideArrayOfTablesNamesTheEntry) {
  const Edit e = insert_after(single_text(), "[[flipper]]", "omgea = 75.0");
  EXPECT_TRUE(rejects(e.text, e.at, {"unknown key 'omgea'", "flipper[0]", "omega"}));
}

TEST(TableLoader, PostThatScoresIsAnUnknownKey) {
  const std::string text = single_text();
  std::string post = text;
  post.replace(offset_of(post, "[[obstacle]]"), std::string("[[obstacle]]").size(), "[[post]]");
  const std::size_t at = key_line(post, "[[post]]", "points");
  EXPECT_TRUE(rejects(post, position(post, at), {"unknown key 'points'", "post[0]"}));
}

TEST(TableLoader, MissingRequiredKeyPointsAtItsSection) {
  const Edit table = remove_key(single_text(), "[table]", "width");
  EXPECT_TRUE(rejects(table.text, table.at, {"missing required key 'width'", "[table]"}));
  const Edit flipper = remove_key(single_text(), "[[flipper]]", "length");
  EXPECT_TRUE(rejects(flipper.text, flipper.at, {"missing required key 'length'", "flipper[0]"}));
  const Edit launcher = remove_key(single_text(), "[launcher]", "speed");
  EXPECT_TRUE(rejects(launcher.text, launcher.at, {"missing required key 'speed'", "[launcher]"}));
  const Edit name = remove_key(single_text(), "[table]", "name");
  EXPECT_TRUE(rejects(name.text, name.at, {"missing required key 'name'"}));
}

TEST(TableLoader, MissingRequiredSectionIsNamedAtTheStartOfTheFile) {
  for (const char* header : {"[table]", "[launcher]", "[drain]", "[control]"}) {
    SCOPED_TRACE(header);
    const std::string text = remove_block(single_text(), header);
    EXPECT_TRUE(
        rejects(text, kName + ":1:1: ", {"missing required section", std::string_view(header)}));
  }
  std::string no_flippers = remove_block(single_text(), "[[flipper]]");
  no_flippers = remove_block(no_flippers, "[[flipper]]");
  EXPECT_TRUE(rejects(no_flippers, kName + ":1:1: ", {"missing required section [[flipper]]"}));
}

TEST(TableLoader, CommentOnlyFileIsMissingTheTableSection) {
  EXPECT_TRUE(
      rejects("# just a comment\n", kName + ":1:1: ", {"missing required section [table]"}));
}

// ---- a value set wrong: refused where it is, saying why -------------------------------------

// A value set wrong in a table ({anchor, key, value}, as set_value takes them), and the words
// of the loader's message refusing it, " | " between them.
struct BadValue {
  const char* anchor;
  const char* key;
  const char* value;
  std::string_view says;
};

// "a | b | c": {"a", "b", "c"}.
std::vector<std::string_view> words_of(std::string_view says) {
  std::vector<std::string_view> words;
  for (std::size_t bar; (bar = says.find(" | ")) != std::string_view::npos;) {
    words.push_back(says.substr(0, bar));
    says.remove_prefix(bar + 3);
  }
  words.push_back(says);
  return words;
}

// Each of `bad` set alone in the table `text`: refused at the value, with a message holding
// each of its words.
void expect_each_refused(const std::string& text, std::span<const BadValue> bad) {
  for (const BadValue& b : bad) {
    SCOPED_TRACE(std::string(b.anchor) + " " + b.key + " = " + b.value);
    const Edit e = set_value(text, b.anchor, b.key, b.value);
    EXPECT_TRUE(rejects(e.text, e.at, words_of(b.says)));
  }
}
void expect_each_refused(const std::string& text, std::initializer_list<BadValue> bad) {
  expect_each_refused(text, std::span<const BadValue>(bad.begin(), bad.size()));
}

TEST(TableLoader, AValueSetWrongIsRefusedWhereItIsSayingWhy) {
  const BadValue in_single[] = {
      // The wrong type for its key: the key, the type it must be and, where TOML says, the
      // type it is.
      {"[table]", "width", "\"wide\"", "[table].width | must be a number | not a string"},
      {"[[obstacle]]", "radius", "true", "obstacle[0].radius | must be a number | not a boolean"},
      {"[table]", "height", "1979-05-27", "[table].height | must be a number | date"},
      {"[[flipper]]", "side", "1", "flipper[0].side | must be a string | not an integer"},
      {"[[wall]]", "one_way", "1", "one_way | must be true or false | not an integer"},
      {"[[obstacle]]", "points", "6.5", "obstacle[0].points | must be an integer | not a float"},
      {"[[obstacle]]", "centre", "0.25", "obstacle[0].centre | must be a point [x, y]"},
      {"[launcher]", "position", "[0.1, 0.2, 0.3]", "[launcher].position | must be a point"},
      {"[control]", "region", "[0.05, 0.06, 0.43]", "[control].region | [x0, y0, x1, y1]"},
      // A string the loader does not take.
      {"[[flipper]]", "side", "\"middle\"", "flipper[0].side | \"left\" or \"right\""},
      {"[table]", "name", "\"\"", "[table].name is empty"},
      // Not finite.
      {"[table]", "width", "nan", "[table].width | must be finite | nan"},
      {"[launcher]", "speed", "inf", "[launcher].speed | must be finite | inf"},
      {"[[flipper]]", "rest_deg", "-inf", "flipper[0].rest_deg | must be finite | -inf"},
      {"[drain]", "y", "+inf", "[drain].y | must be finite"},
      // Out of range: huge, negative or zero, over one.
      {"[table]", "height", "1e300", "[table].height | 1e+300 | out of range"},
      {"[launcher]", "speed", "1e300", "[launcher].speed | out of range"},
      {"[[obstacle]]", "points", "99999999999", "obstacle[0].points | out of range"},
      {"[[obstacle]]", "points", "1e300", "obstacle[0].points | must be an integer"},
      {"[table]", "width", "0", "[table].width | out of range"},
      {"[table]", "height", "-1.0", "[table].height | out of range"},
      {"[ball]", "radius", "-0.0135", "[ball].radius | out of range"},
      {"[ball]", "radius", "0.0", "[ball].radius | out of range"},
      {"[[obstacle]]", "radius", "-0.02", "obstacle[0].radius | out of range"},
      {"[[obstacle]]", "radius", "0.0", "obstacle[0].radius | out of range"},
      {"[[obstacle]]", "radius", "0", "obstacle[0].radius | out of range"},
      {"[[arc]]", "radius", "0.0", "arc[0].radius | out of range"},
      {"[[arc]]", "radius", "-0.2", "arc[0].radius | out of range"},
      {"[[flipper]]", "length", "-0.072", "flipper[0].length | out of range"},
      {"[[flipper]]", "length", "0", "flipper[0].length | out of range"},
      {"[[flipper]]", "base_radius", "0", "flipper[0].base_radius | out of range"},
      {"[[flipper]]", "tip_radius", "-0.007", "flipper[0].tip_radius | out of range"},
      {"[launcher]", "speed", "0", "[launcher].speed | out of range"},
      {"[launcher]", "speed", "-2.0", "[launcher].speed | out of range"},
      {"[table]", "time_step", "0", "[table].time_step | out of range"},
      {"[stuck]", "time", "-1", "[stuck].time | out of range"},
      {"[[obstacle]]", "restitution", "1.5", "obstacle[0].restitution | out of range [0, 1]"},
      // Geometry that cannot be built.
      {"[[wall]]", "points", "[[0.1, 0.2]]", "wall[0].points | at least two points"},
      {"[control]", "region", "[0.4, 0.06, 0.1, 0.3]", "[control].region | x0 < x1"},
      {"[launcher]", "position", "[5.0, 0.05]", "[launcher].position | outside the playfield"},
      {"[launcher]", "position", "[-0.2, 0.05]", "[launcher].position | outside the playfield"},
      {"[launcher]", "position", "[0.2, 5.0]", "[launcher].position | outside the playfield"},
      {"[launcher]", "position", "[0.2, -0.05]", "[launcher].position | outside the playfield"},
      // Its centre inside the playfield, but the ball (radius 0.0135 or so) would cross x = 0.
      {"[launcher]", "position", "[0.001, 0.5]", "[launcher].position | outside the playfield"},
  };
  expect_each_refused(single_text(), in_single);
}

// ---- wrong types ----------------------------------------------------------------------------

TEST(TableLoader, SectionThatIsNotATableIsRejected) {
  std::string text = remove_block(single_text(), "[ball]");
  const Edit e = insert_before(text, "[table]", "ball = 0.0135", 7);
  EXPECT_TRUE(rejects(e.text, e.at, {"[ball] must be a table"}));
}

TEST(TableLoader, ScalarWhereAnArrayOfTablesBelongsIsRejected) {
  const Edit e = insert_before(single_text(), "[table]", "post = 3", 7);
  EXPECT_TRUE(rejects(e.text, e.at, {"'post' must be an array of tables [[post]]"}));
}

// ---- non-finite, huge, negative and zero values ---------------------------------------------

TEST(TableLoader, NanInsideAPointIsNotFinite) {
  const Edit e = set_value(single_text(), "[[obstacle]]", "centre", "[0.2, nan]");
  const std::string at = position(e.text, offset_of(e.text, "[0.2, nan]") + 6);
  EXPECT_TRUE(rejects(e.text, at, {"obstacle[0].centre[1]", "must be finite"}));
}

TEST(TableLoader, AHugeValueInsideAPointIsOutOfRange) {
  const Edit c = set_value(single_text(), "[[obstacle]]", "centre", "[1e300, 0.5]");
  EXPECT_TRUE(rejects(c.text, position(c.text, offset_of(c.text, "[1e300") + 1),
                      {"obstacle[0].centre[0]", "out of range"}));
}

TEST(TableLoader, NegativeWallThicknessIsOutOfRange) {
  const Edit e = insert_after(single_text(), "[[wall]]", "thickness = -0.01", 12);
  EXPECT_TRUE(rejects(e.text, e.at, {"wall[0].thickness", "out of range"}));
}

// ---- geometry that cannot be built ----------------------------------------------------------

TEST(TableLoader, RepeatedWallPointIsAZeroLengthSegment) {
  const Edit e = set_value(single_text(), "[[wall]]", "points", "[[0.1, 0.2], [0.1, 0.2]]");
  const std::string second = position(e.text, offset_of(e.text, "[[0.1, 0.2], [0.1, 0.2]]") + 13);
  EXPECT_TRUE(rejects(e.text, second, {"wall[0].points[1]", "zero-length segment"}));
  const Edit mid =
      set_value(single_text(), "[[wall]]", "points", "[[0.1, 0.2], [0.3, 0.2], [0.3, 0.2]]");
  const std::string third = position(mid.text, offset_of(mid.text, ", [0.3, 0.2]]") + 2);
  EXPECT_TRUE(rejects(mid.text, third, {"wall[0].points[2]", "zero-length segment"}));
}

TEST(TableLoader, WallPointOutsideThePlayfieldIsRejected) {
  const Edit e = set_value(single_text(), "[[wall]]", "points", "[[0.1, 0.2], [0.1, 5.0]]");
  EXPECT_TRUE(rejects(e.text, position(e.text, offset_of(e.text, "[0.1, 5.0]")),
                      {"wall[0].points[1]", "outside the playfield"}));
}

TEST(TableLoader, ArcRunningClockwiseIsRejected) {
  Edit e = set_value(single_text(), "[[arc]]", "start_deg", "90.0");
  e = set_value(e.text, "[[arc]]", "end_deg", "10.0");
  EXPECT_TRUE(rejects(e.text, e.at, {"arc[0]", "end_deg must be greater than start_deg"}));
}

// A flipper's rest_deg set (the left's, or the one after `anchor`), then its up_deg: a sweep
// of under a degree, or over half a turn, is refused at up_deg.
TEST(TableLoader, FlipperWithoutASweepOrSweepingOverHalfATurnIsRejected) {
  struct Sweep {
    const char* anchor;
    const char* rest_deg;
    BadValue up_deg;
  };
  const Sweep sweeps[] = {
      {"[[flipper]]", "10.0", {"[[flipper]]", "up_deg", "10.0", "flipper[0] | no sweep"}},
      {"side = \"right\"",
       "200.0",
       {"side = \"right\"", "up_deg", "199.5", "flipper[1] | no sweep"}},
      {"[[flipper]]",
       "-100.0",
       {"[[flipper]]", "up_deg", "100.0", "flipper[0] | sweep over 180 degrees"}},
  };
  for (const Sweep& w : sweeps) {
    expect_each_refused(set_value(single_text(), w.anchor, "rest_deg", w.rest_deg).text,
                        {w.up_deg});
  }
}

TEST(TableLoader, DrainAboveTheLauncherIsRejected) {
  Edit e = set_value(single_text(), "[launcher]", "position", "[0.3, 0.1]");
  e = set_value(e.text, "[drain]", "y", "0.2");
  EXPECT_TRUE(rejects(e.text, e.at, {"[drain].y", "above the launcher"}));
}

TEST(TableLoader, SlopeAndGravityTogetherAreRejected) {
  const Edit e = insert_after(single_text(), "[table]", "gravity = 1.1", 10);
  EXPECT_TRUE(rejects(e.text, e.at, {"slope_deg or gravity, not both"}));
}

// ---- flippers: exactly one left and one right -----------------------------------------------

TEST(TableLoader, ThirdFlipperIsRejected) {
  const std::string three = with_block_again(single_text(), "[[flipper]]");
  EXPECT_TRUE(rejects(three, last_value_at(three, "[[flipper]]", "side"), {"second left flipper"}));
}

TEST(TableLoader, TwoLeftFlippersAreRejected) {
  std::string text = single_text();
  const std::size_t right = offset_of(text, "side = \"right\"");
  text.replace(right, std::string("side = \"right\"").size(), "side = \"left\"");
  EXPECT_TRUE(rejects(text, position(text, right + 7), {"second left flipper"}));
}

TEST(TableLoader, SingleFlipperIsRejected) {
  const std::string text = single_text();
  const std::string one = remove_block(text, "[[flipper]]\nside = \"right\"");
  EXPECT_TRUE(rejects(one, position(one, offset_of(one, "[[flipper]]")), {"exactly two flippers"}));
}

// ---- bonus groups ---------------------------------------------------------------------------

TEST(TableLoader, BonusForAGroupWithNoMembersIsRejected) {
  const std::string text = single_text() + "\n[[bonus]]\ngroup = \"nobody\"\npoints = 100\n";
  EXPECT_TRUE(rejects(text, position(text, offset_of(text, "\"nobody\"")),
                      {"bonus[0]", "drop target or rollover is in group 'nobody'"}));
  const Edit e = set_value(composite_text(), "[[bonus]]", "group", "\"xyz\"");
  EXPECT_TRUE(rejects(e.text, e.at, {"bonus[0]", "drop target or rollover is in group 'xyz'"}));
}

TEST(TableLoader, SecondBonusForTheSameGroupIsRejected) {
  const std::string twice = with_block_again(composite_text(), "[[bonus]]");
  EXPECT_TRUE(
      rejects(twice, last_value_at(twice, "[[bonus]]", "group"), {"bonus[1]", "second bonus"}));
}

TEST(TableLoader, BonusWithoutPointsIsRejected) {
  const Edit e = remove_key(composite_text(), "[[bonus]]", "points");
  EXPECT_TRUE(rejects(e.text, e.at, {"missing required key 'points'", "bonus[0]"}));
}

// `n` copies of the single table's scoring obstacle, all in `group`, and a bonus for it.
std::string with_group(std::string text, const std::string& group, int n) {
  const std::string block = block_at(text, anchor_at(text, "[[obstacle]]"));
  const std::string member = insert_after(block, "[[obstacle]]", "group = \"" + group + "\"").text;
  for (int i = 0; i < n; ++i) text += "\n" + member;
  return text + "\n[[bonus]]\ngroup = \"" + group + "\"\npoints = 10\n";
}

TEST(TableLoader, BonusGroupsMayHoldTheCompositeStatesMembersInAll) {
  const TableSpec t = parse_table(with_group(single_text(), "big", kMaxCompositeMembers), kName);
  ASSERT_EQ(t.bonuses.size(), 1u);
  int members = 0;
  for (const auto& o : t.obstacles) members += o.group == "big";
  EXPECT_EQ(members, 12);
  EXPECT_EQ(composite_members(t), 12);
}

TEST(TableLoader, BonusGroupsOverTheCompositeStatesMembersAreRejected) {
  // Agents index 2^members composite states (kMaxCompositeMembers, 12 members), so
  // check-table must refuse more, counting every group's obstacles, drop targets and
  // rollovers together.
  const std::string one = with_group(single_text(), "big", 13);
  EXPECT_TRUE(rejects(one, last_value_at(one, "[[bonus]]", "group"),
                      {"bonus[0]", "too many", "12", "hold 13"}));
  const std::string two = with_group(with_group(single_text(), "a", 8), "b", 5);
  EXPECT_TRUE(rejects(two, last_value_at(two, "[[bonus]]", "group"),
                      {"bonus[1]", "too many", "'b'", "hold 13"}));
  // The arcade's 3 drop targets and 3 rollovers in groups, and 6 more obstacles: 12 load;
  // 7 more obstacles are 13, refused at the last group's [[bonus]].
  const std::string arcade = read_text(shipped_path("arcade"));
  EXPECT_EQ(composite_members(parse_table(arcade, kName)), 6);
  EXPECT_EQ(composite_members(parse_table(with_group(arcade, "more", 6), kName)), 12);
  const std::string over = with_group(arcade, "more", 7);
  EXPECT_TRUE(rejects(over, last_value_at(over, "[[bonus]]", "group"),
                      {"bonus[2]", "too many", "'more'", "hold 13"}));
}

// ---- empty and binary text ------------------------------------------------------------------

TEST(TableLoader, EmptyTextIsRejected) {
  EXPECT_TRUE(rejects("", kName + ":1:1: ", {"empty table file"}));
}

TEST(TableLoader, WhitespaceOnlyTextIsRejected) {
  EXPECT_TRUE(rejects("  \n\t\n   \r\n\n", kName + ":1:1: ", {"empty table file"}));
}

TEST(TableLoader, NulByteMakesTextBinary) {
  std::string text = single_text();
  const std::size_t at = offset_of(text, "[launcher]") + 3;
  text[at] = '\0';
  EXPECT_TRUE(rejects(text, position(text, at), {"binary file"}));
  EXPECT_TRUE(rejects(std::string("\0\0\0\0", 4), kName + ":1:1: ", {"binary file"}));
}

TEST(TableLoader, InvalidUtf8IsRefusedAtItsFirstByte) {
  // Before the ASCII rule this reached toml++ and was a syntax error on its line.
  const Edit e = set_value(single_text(), "[table]", "description", "\"caf\xff\xfe\"");
  EXPECT_TRUE(rejects(e.text, position(e.text, offset_of(e.text, "\xff")),
                      {"a byte 0xFF that is neither ASCII nor UTF-8", "\\uXXXX"}));
}

TEST(TableLoader, NonAsciiTextIsRefusedWhereItIsAndItsEscapeIsRead) {
  const Edit e = set_value(single_text(), "[table]", "description", "\"caf\xc3\xa9\"");
  EXPECT_TRUE(rejects(e.text, position(e.text, offset_of(e.text, "\xc3")),
                      {"a non-ASCII character (U+00E9)", "\\u00E9", "names"}));
  const Edit c = insert_after(single_text(), "[table]", "# r\xc3\xa9sum\xc3\xa9", 3);
  EXPECT_TRUE(rejects(c.text, c.at, {"(U+00E9)", "comments"}));
  const Edit name = set_value(composite_text(), "[[obstacle]]", "name", "\"gauche \\u00e9\"");
  EXPECT_EQ(parse_table(name.text, kName).obstacles[0].name, "gauche \xc3\xa9");
}

// ---- robustness: no edit crashes, hangs or throws anything but a TableError -----------------

TEST(TableLoader, NanInPlaceOfAnyValueIsReportedAtThatValue) {
  for (const char* table : {"single", "composite"}) {
    const std::string text = read_text(shipped_path(table));
    std::size_t start = 0;
    int edited = 0;
    while (start < text.size()) {
      std::size_t eol = text.find('\n', start);
      if (eol == std::string::npos) eol = text.size();
      const std::string line = text.substr(start, eol - start);
      const std::size_t eq = line.find(" = ");
      if (!line.empty() && line[0] != '#' && line[0] != '[' && eq != std::string::npos) {
        const std::string key = line.substr(0, eq);
        SCOPED_TRACE(std::string(table) + ": " + line);
        std::string bad = text;
        bad.replace(start + eq + 3, eol - (start + eq + 3), "nan");
        EXPECT_TRUE(rejects(bad, position(bad, start + eq + 3), {key}));
        ++edited;
      }
      start = eol + 1;
    }
    EXPECT_GT(edited, 40) << table;
  }
}

TEST(TableLoader, EveryTruncationLoadsOrFailsCleanly) {
  for (const char* table : {"single", "composite"}) {
    const std::string text = read_text(shipped_path(table));
    for (std::size_t n = 0; n <= text.size(); ++n) {
      ASSERT_TRUE(loads_or_fails_cleanly(text.substr(0, n))) << table << " cut at byte " << n;
    }
  }
}

TEST(TableLoader, DeletingAnyLineLoadsOrFailsCleanly) {
  for (const char* table : {"single", "composite"}) {
    const std::string text = read_text(shipped_path(table));
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t eol = offset_of(text, "\n", start);
      std::string cut = text;
      cut.erase(start, eol + 1 - start);
      ASSERT_TRUE(loads_or_fails_cleanly(cut))
          << table << ": deleted '" << text.substr(start, eol - start) << "'";
      start = eol + 1;
    }
  }
}

TEST(TableLoader, OddValuesAnywhereLoadOrFailCleanly) {
  const char* values[] = {"-1",
                          "0",
                          "1e300",
                          "-1e300",
                          "\"x\"",
                          "true",
                          "[]",
                          "[[]]",
                          "{}",
                          "[1, 2]",
                          "[nan, inf]",
                          "1979-05-27T07:32:00Z",
                          "0x7fffffffffffffff"};
  for (const char* table : {"single", "composite"}) {
    const std::string text = read_text(shipped_path(table));
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t eol = offset_of(text, "\n", start);
      const std::size_t eq = text.find(" = ", start);
      if (text[start] != '#' && eq != std::string::npos && eq < eol) {
        for (const char* v : values) {
          std::string bad = text;
          bad.replace(eq + 3, eol - (eq + 3), v);
          ASSERT_TRUE(loads_or_fails_cleanly(bad))
              << table << ": '" << text.substr(start, eol - start) << "' -> " << v;
        }
      }
      start = eol + 1;
    }
  }
}

// ---- files ----------------------------------------------------------------------------------

class TableLoaderFile : public testing::Test {
 protected:
  void SetUp() override {
    std::string base = testing::TempDir();
    if (base.empty() || base.back() != '/') base += '/';
    std::string pattern = base + "pinball_table_loader_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << "mkdtemp " << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = dir_ + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    out.close();
    if (!out) throw std::runtime_error("test setup: cannot write " + path);
    return path;
  }
  testing::AssertionResult load_fails(const std::string& path, const std::string& prefix,
                                      std::initializer_list<std::string_view> words) const {
    return throws_table_error([&] { load_table(path); }, prefix, words);
  }

  std::string dir_;
};

TEST_F(TableLoaderFile, CopyOfAShippedTableLoads) {
  const std::string path = write("copy.toml", single_text());
  const TableSpec t = load_table(path);
  EXPECT_EQ(t.source_path, path);
  EXPECT_EQ(t.fingerprint(), load_table(shipped_path("single")).fingerprint());
}

TEST_F(TableLoaderFile, ErrorInAFileNamesThePathLineAndColumn) {
  const Edit e = insert_after(single_text(), "[[flipper]]", "colour = \"red\"");
  const std::string path = write("bad.toml", e.text);
  EXPECT_TRUE(load_fails(path, path + e.at.substr(kName.size()), {"unknown key 'colour'"}));
}

TEST_F(TableLoaderFile, MissingFileIsRejected) {
  const std::string path = dir_ + "/no_such_table.toml";
  EXPECT_TRUE(load_fails(path, path + ": ", {"cannot open", "no such file"}));
}

TEST_F(TableLoaderFile, DirectoryIsRejected) {
  EXPECT_TRUE(load_fails(dir_, dir_ + ": ", {"is a directory"}));
  std::filesystem::create_directory(dir_ + "/looks_like.toml");
  EXPECT_TRUE(load_fails(dir_ + "/looks_like.toml", dir_ + "/looks_like.toml: ", {"directory"}));
}

TEST_F(TableLoaderFile, EmptyFileIsRejected) {
  const std::string path = write("empty.toml", "");
  EXPECT_TRUE(load_fails(path, path + ":1:1: ", {"empty table file"}));
}

TEST_F(TableLoaderFile, WhitespaceOnlyFileIsRejected) {
  const std::string path = write("blank.toml", "\n\n    \n\t\n");
  EXPECT_TRUE(load_fails(path, path + ":1:1: ", {"empty table file"}));
}

TEST_F(TableLoaderFile, BinaryFileIsRejected) {
  const std::string elf(
      "\x7f"
      "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0>\0",
      20);
  const std::string path = write("a.out.toml", elf);
  EXPECT_TRUE(load_fails(path, path + ":1:8: ", {"binary file"}));
}

TEST_F(TableLoaderFile, FileLargerThanOneMebibyteIsRejected) {
  std::string text = single_text();
  const std::size_t limit = std::size_t{1} << 20;
  while (text.size() <= limit) text += "# padding padding padding padding padding padding\n";
  const std::string path = write("huge.toml", text);
  EXPECT_TRUE(load_fails(path, path + ": ", {"too large", "1 MiB"}));
}

TEST_F(TableLoaderFile, FileOfExactlyOneMebibyteIsRead) {
  std::string text = single_text();
  const std::size_t limit = std::size_t{1} << 20;
  const std::string line = "# padding padding padding padding padding padding\n";
  while (text.size() + line.size() + 2 <= limit) text += line;
  text += "#" + std::string(limit - text.size() - 2, 'x') + "\n";
  ASSERT_EQ(text.size(), limit);
  const std::string path = write("big_but_fine.toml", text);
  EXPECT_EQ(load_table(path).name, "single");
  ASSERT_EQ(std::filesystem::file_size(path), limit);
  write("one_byte_too_many.toml", text + "\n");
  EXPECT_TRUE(load_fails(dir_ + "/one_byte_too_many.toml",
                         dir_ + "/one_byte_too_many.toml: ", {"too large"}));
}

TEST_F(TableLoaderFile, DevZeroIsRejectedWithoutReadingForever) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  // A character device reports size 0 and never ends: refused before reading.
  EXPECT_TRUE(load_fails("/dev/zero", "/dev/zero", {"not a regular file"}));
}

}  // namespace
}  // namespace pinball

// ---- the people's table: its keys, and the errors they can have ---------------------------

namespace pinball {
namespace {

std::string arcade_text() {
  return read_text(shipped_path("arcade"));
}

TEST(TableLoader, ShippedArcadeTableHasEveryToy) {
  const TableSpec t = parse_table(arcade_text(), kName);
  EXPECT_EQ(t.name, "arcade");
  EXPECT_EQ(t.drop_targets.size(), 3u);
  EXPECT_EQ(t.rollovers.size(), 8u);  // lanes, in- and outlanes, the spinner
  EXPECT_GE(t.lamps.size(), 8u);
  EXPECT_EQ(t.saucers.size(), 1u);
  EXPECT_EQ(t.modes.size(), 4u);
  EXPECT_EQ(t.rules.mode_start, "scoop");
  EXPECT_EQ(t.rules.lock, "scoop");
  EXPECT_GT(t.rules.replay_score, 0);
  EXPECT_TRUE(t.rules.match);
  int slings = 0, bumpers = 0;
  for (const auto& w : t.walls) slings += w.kick > 0 && w.score > 0;
  for (const auto& o : t.obstacles) bumpers += o.kick > 0;
  EXPECT_EQ(slings, 2);
  EXPECT_EQ(bumpers, 3);
  EXPECT_LT(t.launcher.min_speed, t.launcher.speed);
  EXPECT_GT(t.rules.ball_save, 0);
  EXPECT_EQ(t.rules.skill_shot, "lanes");
  EXPECT_GT(t.nudge.speed, 0);
}

TEST(TableLoader, AGroupWithNoBonusIsRefusedWhereItIsNamed) {
  // A typo in a group name used to drop the bonus silently.
  const Edit e = set_value(composite_text(), "[[obstacle]]", "group", "\"abd\"");
  EXPECT_TRUE(rejects(e.text, e.at,
                      {"obstacle[0]", "group 'abd' has no [[bonus]]", "did you mean 'abc'?"}));
  const Edit d = set_value(arcade_text(), "[[drop_target]]", "group", "\"drop\"");
  EXPECT_TRUE(rejects(d.text, d.at, {"drop_target[0]", "'drop'", "did you mean 'drops'?"}));
  const Edit r = set_value(arcade_text(), "[[rollover]]", "group", "\"xyzzy\"");
  EXPECT_TRUE(rejects(r.text, r.at, {"rollover[0]", "'xyzzy' has no [[bonus]]"}));
  EXPECT_FALSE(rejects(r.text, r.at, {"did you mean"})) << "no near miss, no suggestion";
}

// [[bonus]].order: a sequential group. The members' names become their bits in that order.
TEST(TableLoader, ABonusOrderIsReadAsTheMembersBitsInThatOrder) {
  const Edit e = insert_after(composite_text(), "group = \"abc\"\npoints",
                              "order = [\"right\", \"left\", \"middle\"]");
  const TableSpec t = parse_table(e.text, kName);
  ASSERT_EQ(t.bonuses.size(), 1u);
  EXPECT_EQ(t.bonuses[0].order, (std::vector<int>{2, 0, 1}));
  const TableSpec plain = load_table(shipped_path("composite"));
  EXPECT_TRUE(plain.bonuses[0].order.empty()) << "no order: any order, as before";
  EXPECT_NE(t.fingerprint(), plain.fingerprint()) << "an agent file must not mix them up";
  const Edit f = insert_after(composite_text(), "group = \"abc\"\npoints",
                              "order = [\"left\", \"middle\", \"right\"]");
  EXPECT_NE(parse_table(f.text, kName).fingerprint(), t.fingerprint());
}

// Each bad order is refused where it is wrong: a misspelt or repeated name at that element
// (with the nearest member's name when there is a near miss), a member left out at the array.
TEST(TableLoader, ABadBonusOrderIsRefusedAtTheElementWithTheNearestName) {
  const std::string text = composite_text();
  const std::string after = "group = \"abc\"\npoints";
  auto edit = [&](const std::string& line, const std::string& blamed) {
    return insert_after(text, after, line, line.find(blamed));
  };
  const Edit typo = edit("order = [\"left\", \"midle\", \"right\"]", "\"midle\"");
  EXPECT_TRUE(rejects(typo.text, typo.at,
                      {"bonus[0].order[1]", "'midle' is not a member of group 'abc'",
                       "(left, middle, right)", "did you mean 'middle'?"}));
  const Edit far = edit("order = [\"left\", \"xyzzy\", \"right\"]", "\"xyzzy\"");
  EXPECT_TRUE(rejects(far.text, far.at, {"bonus[0].order[1]", "'xyzzy' is not a member"}));
  EXPECT_FALSE(rejects(far.text, far.at, {"did you mean"})) << "no near miss, no suggestion";
  const Edit twice = edit("order = [\"left\", \"right\", \"left\"]", "\"left\"]");
  EXPECT_TRUE(rejects(twice.text, twice.at, {"bonus[0].order[2]", "'left' is listed twice"}));
  const Edit missing = edit("order = [\"left\", \"right\"]", "[");
  EXPECT_TRUE(rejects(missing.text, missing.at,
                      {"bonus[0].order leaves out 'middle'", "exactly once: left, middle, right"}));
  const Edit empty = edit("order = []", "[");
  EXPECT_TRUE(rejects(empty.text, empty.at, {"leaves out 'left', 'middle', 'right'"}));
  const Edit scalar = edit("order = \"left\"", "\"");
  EXPECT_TRUE(rejects(scalar.text, scalar.at, {"bonus[0].order must be an array of strings"}));
  const Edit number = edit("order = [\"left\", 2, \"right\"]", "2");
  EXPECT_TRUE(rejects(number.text, number.at, {"bonus[0].order[1] must be a string"}));
}

// An order is refused where it cannot work: a bank of drop targets (a target down out of
// order could not be struck again this ball), the lane-change group (a lane change moves the
// marks), two members with one name.
TEST(TableLoader, AnOrderIsRefusedForDropTargetsLaneChangesAndTwinNames) {
  const std::string arcade = arcade_text();
  const std::string drops_line = "order = [\"drop 1\", \"drop 2\", \"drop 3\"]";
  const Edit drops =
      insert_after(arcade, "group = \"drops\"\npoints", drops_line, drops_line.find('['));
  EXPECT_TRUE(rejects(drops.text, drops.at, {"bonus[1].order", "drop target", "'drop 1'"}));
  const Edit lanes = insert_after(arcade, "group = \"lanes\"\npoints",
                                  "order = [\"lane A\", \"lane B\", \"lane C\"]");
  const std::size_t lc =
      offset_of(lanes.text, "lane_change = ") + std::string("lane_change = ").size();
  EXPECT_TRUE(rejects(lanes.text, position(lanes.text, lc),
                      {"[rules].lane_change", "'lanes' has an order"}));
  // Two members named alike: rename the middle obstacle "left".
  std::string twins = composite_text();
  twins.replace(offset_of(twins, "name = \"middle\""), std::string("name = \"middle\"").size(),
                "name = \"left\"");
  const std::string line = "order = [\"left\", \"left\", \"right\"]";
  const Edit t = insert_after(twins, "group = \"abc\"\npoints", line, line.find('['));
  EXPECT_TRUE(rejects(t.text, t.at, {"bonus[0].order", "two members named 'left'"}));
}

TEST(TableLoader, AValueSetWrongInTheArcadeIsRefusedWhereItIsSayingWhy) {
  expect_each_refused(
      arcade_text(),
      {
          // The arcade's new keys' ranges and types.
          {"[rules]", "ball_save", "\"long\"", "[rules].ball_save"},
          {"[nudge]", "speed", "5.0", "[nudge].speed | out of range"},
          {"[[drop_target]]", "b", "[0.052, 0.4785]", "drop_target[0] | less than 1 mm apart"},
          // Lamps must show something the game knows; the skill shot and the lane change need a
          // group of rollovers.
          {"[[lamp]]", "shows", "\"multiplier:9\"", "lamp[0].shows | max_multiplier"},
          {"[[lamp]]", "shows", "\"jackpot\"", "lamp[0].shows | 'jackpot'"},
          {"[[lamp]]", "shows", "\"member:nobody\"", "lamp[0].shows | 'nobody'"},
          {"[[lamp]]", "colour", "\"orange\"", "lamp[0].colour | #rrggbb"},
          {"[rules]", "skill_shot", "\"drops\"", "[rules].skill_shot | rollovers"},
          {"[rules]", "lane_change", "\"nowhere\"", "[rules].lane_change | 'nowhere'"},
      });
}

TEST(TableLoader, AGateCannotKickAndAPlungerCannotBeFasterThanTheLauncher) {
  const Edit e = insert_after(single_text(), "one_way = true", "kick = 1.0", 7);
  EXPECT_TRUE(rejects(e.text, e.at, {"a one-way gate cannot kick or score"}));
  const Edit f = insert_after(single_text(), "speed = 2.2", "min_speed = 3.0", 12);
  EXPECT_TRUE(rejects(f.text, f.at, {"[launcher].min_speed", "out of range"}));
}

// The progress rules ([rules] and [[mode]], issue 29): each name must be of an element, each
// rule must come with what it needs, each blamed where it is written.
TEST(TableLoader, TheProgressRulesNameRealElementsAndComeWithWhatTheyNeed) {
  const std::string base = testing_support::arcade_text_without_progress();
  ASSERT_NO_THROW(parse_table(base, kName));
  const Edit d = insert_after(base, "[rules]", "jackpot = 1", 10);
  EXPECT_TRUE(rejects(d.text, d.at, {"[rules].jackpot must be an array of strings"}));
  const Edit j = insert_after(base, "[rules]", "jackpot = [\"bumper 1\"]", 10);
  EXPECT_TRUE(rejects(j.text, j.at, {"[rules].jackpot needs a multiball"}));
  const Edit m = insert_after(base, "[rules]", "mode_start = \"lane A\"", 13);
  EXPECT_TRUE(rejects(m.text, m.at, {"[rules].mode_start: the table has no [[mode]]"}));
  const Edit n = insert_after(base, "[rules]", "mode_start = \"lane Z\"", 13);
  EXPECT_TRUE(rejects(n.text, n.at, {"no scoring obstacle", "named 'lane Z'"}));
  const Edit l = insert_after(base, "[rules]", "lock = \"lane A\"", 7);
  EXPECT_TRUE(rejects(l.text, l.at, {"[rules].lock needs locks"}));
  const Edit k = insert_after(base, "[rules]", "kickback = \"bumper 1\"", 11);
  EXPECT_TRUE(rejects(k.text, k.at, {"[rules].kickback: no rollover is named 'bumper 1'"}));
  const Edit g =
      insert_after(base, "[rules]", "kickback = \"lane A\"\nkickback_lit_by = \"nothing\"", 0);
  EXPECT_TRUE(rejects(g.text, "", {"[rules].kickback_lit_by: group 'nothing' has no [[bonus]]"}));
  std::string modes = base;
  modes += "\n[[mode]]\nname = \"m\"\nshots = [\"bumper 1\", \"bumper 9\"]\n";
  EXPECT_TRUE(rejects(modes, "", {"mode[0]: a [[mode]] needs [rules].mode_start"}));
  const Edit ms = insert_after(modes, "[rules]", "mode_start = \"lane A\"");
  EXPECT_TRUE(rejects(ms.text, "", {"mode[0].shots[1]: no scoring obstacle", "'bumper 9'"}));
  const Edit lamp = set_value(base, "[[lamp]]", "shows", "\"mode:1\"");
  EXPECT_TRUE(rejects(lamp.text, lamp.at, {"'mode:1' needs N from 1 to the number of [[mode]]s"}));
}

TEST(TableLoader, EveryTruncationAndDeletionOfTheArcadeLoadsOrFailsCleanly) {
  const std::string text = arcade_text();
  for (std::size_t n = 0; n < text.size(); n += 97) {
    EXPECT_TRUE(loads_or_fails_cleanly(text.substr(0, n))) << "first " << n << " bytes";
  }
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::size_t next = end == std::string::npos ? text.size() : end + 1;
    std::string cut = text;
    cut.erase(start, next - start);
    EXPECT_TRUE(loads_or_fails_cleanly(cut)) << "without the line at offset " << start;
    start = next;
  }
}

}  // namespace
}  // namespace pinball

// ---- one table of keys: the loader reads by it, docs/tables.md documents it -----------------

namespace pinball {
namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") + 1 - a);
}

// For comparing the docs' text with the key table's: no backticks, single spaces, and every
// number in one form (so "1.0" is "1" and "1e-5" is "1e-05").
std::string normalised(const std::string& s) {
  std::string plain;
  for (char c : s) {
    if (c == '`') continue;
    if (c == ' ' && (plain.empty() || plain.back() == ' ')) continue;
    plain += c;
  }
  plain = trim(plain);
  static const std::regex kNumber("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(plain.begin(), plain.end(), kNumber);
       it != std::sregex_iterator(); ++it) {
    out += plain.substr(last, static_cast<std::size_t>(it->position()) - last);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", std::strtod(it->str().c_str(), nullptr));
    out += buf;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + plain.substr(last);
}

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::size_t i = row.find('|');
  while (i != std::string::npos) {
    const std::size_t j = row.find('|', i + 1);
    if (j == std::string::npos) break;
    cells.push_back(trim(row.substr(i + 1, j - i - 1)));
    i = j;
  }
  return cells;
}

std::vector<std::string> backticked(const std::string& s) {
  std::vector<std::string> out;
  static const std::regex kTick("`([^`]*)`");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), kTick); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1].str());
  }
  return out;
}

// Every way docs/tables.md `doc` differs from the loader's key table, one line each: the
// "Layout of a file" table lists every section and whether it is required, and each
// section's reference table (the first table under its "###" heading) lists exactly its keys
// with their type, unit, default and range. The Meaning column is prose and is not checked.
std::vector<std::string> doc_differences(const std::string& doc) {
  std::vector<std::string> diffs;
  std::vector<std::string> lines;
  std::istringstream in(doc);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  static const std::regex kSection("^\\[\\[?([a-z_]+)\\]\\]?$");

  // The layout table.
  std::set<std::string> layout;
  bool in_layout = false;
  for (const std::string& l : lines) {
    if (l.rfind("## ", 0) == 0) in_layout = l == "## Layout of a file";
    if (!in_layout || l.rfind("| `", 0) != 0) continue;
    const auto cells = cells_of(l);
    std::smatch m;
    const auto names = backticked(cells[0]);
    if (names.empty() || !std::regex_match(names[0], m, kSection)) continue;
    const std::string name = m[1].str();
    layout.insert(name);
    const TableSection* s = find_section(name);
    if (!s) {
      diffs.push_back("layout: section [" + name + "] is not read by the loader");
    } else if ((cells[2] == "yes") != s->required) {
      diffs.push_back("layout: [" + name + "] required is '" + cells[2] + "'");
    }
  }
  for (const TableSection& s : table_sections()) {
    if (!layout.count(std::string(s.name))) {
      diffs.push_back("layout: section '" + std::string(s.name) + "' is missing");
    }
  }

  // The reference tables.
  std::set<std::string> documented;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("### ", 0) != 0) continue;
    std::vector<const TableSection*> sections;
    for (const std::string& tok : backticked(lines[i])) {
      std::smatch m;
      if (!std::regex_match(tok, m, kSection)) continue;
      const TableSection* s = find_section(m[1].str());
      if (!s) diffs.push_back(lines[i] + ": no section " + tok + " in the loader");
      if (s) sections.push_back(s);
    }
    if (sections.empty()) continue;
    std::size_t h = i + 1;
    while (h < lines.size() && lines[h].rfind("### ", 0) != 0 && lines[h].rfind("| Key", 0) != 0) {
      ++h;
    }
    if (h == lines.size() || lines[h].rfind("| Key", 0) != 0) {
      diffs.push_back(lines[i] + ": no table of keys");
      continue;
    }
    const auto header = cells_of(lines[h]);
    auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                      header.begin());
    };
    const std::size_t type_col = column("Type"), unit_col = column("Unit"),
                      def_col = column("Default"), range_col = column("Range");
    std::set<std::string> in_doc;
    for (std::size_t r = h + 2; r < lines.size() && lines[r].rfind("|", 0) == 0; ++r) {
      const auto cells = cells_of(lines[r]);
      for (const std::string& key : backticked(cells[0])) {
        in_doc.insert(key);
        const std::string where = lines[i].substr(4) + ", key '" + key + "'";
        std::vector<std::string> types, units, defaults, ranges;
        auto add = [](std::vector<std::string>& v, const std::string& s) {
          if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
        };
        for (const TableSection* s : sections) {
          const TableKey* k = find_key(*s, key);
          if (!k) continue;
          add(types, describe_type(k->type));
          add(units, std::string(k->unit));
          add(defaults, describe_default(*k, *s));
          add(ranges, describe_range(*k));
        }
        if (types.empty()) {
          diffs.push_back(where + ": the loader has no such key");
          continue;
        }
        auto joined = [](const std::vector<std::string>& v) {
          std::string s;
          for (const auto& x : v) s += (s.empty() ? "" : " / ") + x;
          return s;
        };
        auto compare = [&](const char* what, std::size_t col, const std::vector<std::string>& v,
                           bool annotated) {
          if (col >= cells.size()) return diffs.push_back(where + ": no " + what + " column");
          const std::string doc_cell = normalised(cells[col]), code = normalised(joined(v));
          // The docs may add a remark in parentheses after a default: "0 (off)".
          const bool same = doc_cell == code ||
                            (annotated && doc_cell.rfind(code + " (", 0) == 0 && !code.empty());
          if (!same) {
            diffs.push_back(where + ": " + what + " is '" + cells[col] + "', the loader's is '" +
                            joined(v) + "'");
          }
        };
        compare("type", type_col, types, false);
        compare("unit", unit_col, units, false);
        compare("default", def_col, defaults, true);
        compare("range", range_col, ranges, false);
      }
    }
    for (const TableSection* s : sections) {
      documented.insert(std::string(s->name));
      for (const TableKey& k : s->keys) {
        if (!in_doc.count(std::string(k.name))) {
          diffs.push_back(lines[i].substr(4) + ": key '" + std::string(k.name) + "' of [" +
                          std::string(s->name) + "] (" + std::string(k.meaning) +
                          ") is not in the table");
        }
      }
    }
  }
  for (const TableSection& s : table_sections()) {
    if (!documented.count(std::string(s.name))) {
      diffs.push_back("section '" + std::string(s.name) + "' has no ### heading with its keys");
    }
  }
  return diffs;
}

std::string tables_doc() {
  return read_text(std::string(PINBALL_TABLES_DIR) + "/../docs/tables.md");
}

TEST(TableKeys, TheReferenceTablesInTheDocsAreTheLoadersKeys) {
  const auto diffs = doc_differences(tables_doc());
  std::string all;
  for (const auto& d : diffs) all += "\n  " + d;
  EXPECT_TRUE(diffs.empty()) << "docs/tables.md differs from the loader's key table "
                             << "(src/physics/table_loader.cpp):" << all;
}

// The check above can fail: each kind of drift in the doc is caught.
TEST(TableKeys, ADocThatDriftsFromTheKeyTableIsCaught) {
  const std::string doc = tables_doc();
  auto replaced = [&](std::string_view from, std::string_view to) {
    std::string d = doc;
    const std::size_t at = offset_of(d, from);
    return d.replace(at, from.size(), to);
  };
  auto caught = [&](const std::string& d, const std::string& what) {
    for (const auto& x : doc_differences(d)) {
      if (x.find(what) != std::string::npos) return testing::AssertionSuccess() << x;
    }
    return testing::AssertionFailure() << "no difference mentioning '" << what << "'";
  };
  // A range, a default, a type and a unit changed; a key and a section left out; a key the
  // loader does not have.
  EXPECT_TRUE(
      caught(replaced("| 0.05 .. 10    | Playfield width", "| 0.05 .. 12    | Playfield width"),
             "key 'width': range is '0.05 .. 12'"));
  EXPECT_TRUE(caught(replaced("| 6.5     | 0.1 .. 89", "| 6.4     | 0.1 .. 89"),
                     "key 'slope_deg': default"));
  EXPECT_TRUE(caught(replaced("| `omega`       | number |", "| `omega`       | integer |"),
                     "key 'omega': type"));
  EXPECT_TRUE(
      caught(replaced("| `omega`       | number | rad/s", "| `omega`       | number | deg/s"),
             "key 'omega': unit"));
  EXPECT_TRUE(caught(replaced("| `min_speed`", "| `max_speed`"), "key 'min_speed' of [launcher]"));
  EXPECT_TRUE(caught(replaced("| `min_speed`", "| `max_speed`"), "'max_speed': the loader has no"));
  EXPECT_TRUE(caught(replaced("### `[stuck]`", "### `stuck`"), "section 'stuck' has no ###"));
  EXPECT_TRUE(caught(replaced("| `[nudge]`", "| `nudge`"), "layout: section 'nudge' is missing"));
}

// The readers take their ranges from the key table: in every single section of the arcade
// table, each number or integer key with a fixed range is refused just past either end, with
// the key table's range in the message.
TEST(TableKeys, TheReadersRefuseJustPastEachEndOfTheKeyTablesRanges) {
  const std::string text = read_text(shipped_path("arcade"));
  int checked = 0;
  for (const TableSection& s : table_sections()) {
    if (s.array) continue;
    const std::string header = "[" + std::string(s.name) + "]";
    const bool present =
        text.rfind(header + "\n", 0) == 0 || text.find("\n" + header + "\n") != std::string::npos;
    const std::string base = present ? text : text + "\n" + header + "\n";
    const std::size_t begin = anchor_at(base, header);
    const std::size_t end = std::min(base.find("\n[", begin + 1), base.size());
    for (const TableKey& k : s.keys) {
      const bool integer = k.type == KeyType::kInteger;
      if ((k.type != KeyType::kNumber && !integer) || k.lo.ref != KeyBound::Ref::kNone ||
          k.hi.ref != KeyBound::Ref::kNone || k.name == "gravity")
        continue;
      auto format = [&](double x) {
        std::ostringstream os;
        if (integer) return std::to_string(static_cast<long long>(x));
        os << x;
        return os.str();
      };
      const std::string range = "is out of range [" + format(k.lo.k) + ", " + format(k.hi.k) + "]";
      for (const double past : {k.lo.k - (integer ? 1 : 1e-9 * std::max(1.0, std::abs(k.lo.k))),
                                k.hi.k + (integer ? 1 : 1e-9 * std::max(1.0, std::abs(k.hi.k)))}) {
        std::ostringstream value;
        value.precision(17);
        value << (integer ? static_cast<double>(static_cast<long long>(past)) : past);
        const std::string line = std::string(k.name) + " = " + value.str();
        std::string edited = base;
        std::string needle = "\n";  // in steps: GCC 12 warns falsely on "lit" + string
        needle.append(k.name).append(" = ");
        const std::size_t at = base.find(needle, begin);
        if (at < end) {
          edited.replace(at + 1, base.find('\n', at + 1) - at - 1, line);
        } else {
          edited = insert_after(base, header, line).text;
        }
        EXPECT_TRUE(
            rejects(edited, kName + ":", {header + "." + std::string(k.name) + " = ", range}))
            << line;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 40);
}

}  // namespace
}  // namespace pinball

namespace pinball {
namespace {

// The typed fields of `t` cleared, as a TableSpec made in code has them.
TableSpec unresolved(TableSpec t) {
  for (auto& o : t.obstacles) o.member = {};
  for (auto& d : t.drop_targets) d.member = {};
  for (auto& r : t.rollovers) r.member = {};
  for (auto& l : t.lamps) l.outline = LampShape::kCircle, l.rgb = {}, l.lit_by = {};
  for (auto& f : t.flippers) f.hand = FlipperSide::kRight;
  t.rules.skill_group = t.rules.lane_group = 3;
  return t;
}

void expect_same_resolution(const TableSpec& a, const TableSpec& b) {
  ASSERT_EQ(a.rollovers.size(), b.rollovers.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].member, b.obstacles[i].member) << i;
  }
  for (std::size_t i = 0; i < a.drop_targets.size(); ++i) {
    EXPECT_EQ(a.drop_targets[i].member, b.drop_targets[i].member) << i;
  }
  for (std::size_t i = 0; i < a.rollovers.size(); ++i) {
    EXPECT_EQ(a.rollovers[i].member, b.rollovers[i].member) << i;
  }
  for (std::size_t i = 0; i < a.lamps.size(); ++i) {
    EXPECT_EQ(a.lamps[i].outline, b.lamps[i].outline) << i;
    EXPECT_EQ(a.lamps[i].rgb, b.lamps[i].rgb) << i;
    EXPECT_EQ(a.lamps[i].lit_by, b.lamps[i].lit_by) << i;
  }
  for (std::size_t i = 0; i < a.flippers.size(); ++i) {
    EXPECT_EQ(a.flippers[i].hand, b.flippers[i].hand) << i;
  }
  EXPECT_EQ(a.rules.skill_group, b.rules.skill_group);
  EXPECT_EQ(a.rules.lane_group, b.rules.lane_group);
}

TEST(ResolvedTable, TheLoaderTurnsEveryNameAndShowIntoIndices) {
  const TableSpec t = load_table(shipped_path("arcade"));
  auto bonus = [&](const std::string& g) {
    for (std::size_t i = 0; i < t.bonuses.size(); ++i) {
      if (t.bonuses[i].group == g) return static_cast<int>(i);
    }
    return -1;
  };
  const int lanes = bonus("lanes");
  ASSERT_GE(lanes, 0);
  EXPECT_EQ(t.rules.skill_group, lanes);
  EXPECT_EQ(t.rules.lane_group, lanes);
  int bit = 0;
  for (const RolloverSpec& r : t.rollovers) {
    if (r.group != "lanes") continue;
    EXPECT_EQ(r.member, (GroupRef{lanes, bit})) << r.name;
    ++bit;
  }
  for (const DropTargetSpec& d : t.drop_targets) EXPECT_EQ(d.member.group, bonus(d.group));
  EXPECT_EQ(t.flippers[0].hand, FlipperSide::kLeft);
  EXPECT_EQ(t.flippers[1].hand, FlipperSide::kRight);
  int multipliers = 0, skills = 0;
  for (const LampSpec& l : t.lamps) {
    if (l.shows.rfind("multiplier:", 0) == 0) {
      ++multipliers;
      EXPECT_EQ(l.lit_by.kind, LampShows::Kind::kMultiplier);
      EXPECT_EQ(l.lit_by.multiplier, std::stoi(l.shows.substr(11)));
    }
    if (l.shows.rfind("skill:", 0) == 0) {
      ++skills;
      ASSERT_EQ(l.lit_by.kind, LampShows::Kind::kSkill);
      ASSERT_GE(l.lit_by.rollover, 0);
      EXPECT_EQ("skill:" + t.rollovers[static_cast<std::size_t>(l.lit_by.rollover)].name, l.shows);
    }
    const unsigned v = static_cast<unsigned>(std::stoul(l.colour.substr(1), nullptr, 16));
    EXPECT_EQ(l.rgb, (Rgb24{static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
                            static_cast<std::uint8_t>(v)}))
        << l.name;
  }
  EXPECT_EQ(multipliers, 4);
  EXPECT_EQ(skills, 3);
}

TEST(ResolvedTable, ResolvingIsIdempotentAndAlsoResolvesASpecMadeInCode) {
  for (const char* name : {"single", "composite", "arcade"}) {
    SCOPED_TRACE(name);
    const TableSpec t = load_table(shipped_path(name));
    TableSpec again = t;
    resolve_spec(again);
    expect_same_resolution(again, t);
    TableSpec made = unresolved(t);
    resolve_spec(made);
    expect_same_resolution(made, t);
    EXPECT_EQ(made.fingerprint(), t.fingerprint());
    EXPECT_EQ(composite_members(made), composite_members(t));
  }
}

TEST(ResolvedTable, MemberShapeAndUnknownNamesResolveWithoutErrors) {
  TableSpec t = load_table(shipped_path("arcade"));
  t.lamps[0].shows = "member:lane B";
  t.lamps[0].shape = "rect";
  t.lamps[0].colour = "#0a0B0c";
  t.lamps[1].shows = "member:nobody";
  t.lamps[1].colour = "red";
  t.lamps[2].shows = "jackpot";
  t.lamps[3].shows = "multiplier:x";
  resolve_spec(t);
  GroupRef lane_b;
  for (const RolloverSpec& r : t.rollovers) {
    if (r.name == "lane B") lane_b = r.member;
  }
  ASSERT_GE(lane_b.group, 0);
  EXPECT_EQ(t.lamps[0].lit_by.kind, LampShows::Kind::kMember);
  EXPECT_EQ(t.lamps[0].lit_by.member, lane_b);
  EXPECT_EQ(t.lamps[0].outline, LampShape::kRect);
  EXPECT_EQ(t.lamps[0].rgb, (Rgb24{0x0a, 0x0b, 0x0c}));
  EXPECT_EQ(t.lamps[1].lit_by.kind, LampShows::Kind::kMember);
  EXPECT_EQ(t.lamps[1].lit_by.member, GroupRef{});
  EXPECT_EQ(t.lamps[1].rgb, (Rgb24{0xff, 0xcc, 0x33}));  // the default, as the view had it
  EXPECT_EQ(t.lamps[2].lit_by.kind, LampShows::Kind::kUnknown);
  EXPECT_EQ(t.lamps[3].lit_by.kind, LampShows::Kind::kMultiplier);
  EXPECT_EQ(t.lamps[3].lit_by.multiplier, 0);
}

}  // namespace
}  // namespace pinball
