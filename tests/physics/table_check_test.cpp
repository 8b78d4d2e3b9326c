// The loader's geometric check (src/physics/table_check.cpp): each table it must refuse, with
// the place it blames and what it says; each warning; and the tables that must load clean.
// Every bad table is tables/single.toml with one thing changed, written out in the test, and
// every expected position is computed from the edited text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace {

const std::string kName = "bad.toml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test setup: cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string single_text() {
  return read_text(std::string(PINBALL_TABLES_DIR) + "/single.toml");
}

// The offset of the `nth` (from 0) occurrence of `needle`; throws if there is none, so a
// change to the table that breaks an edit fails loudly instead of testing the wrong table.
std::size_t offset_of(const std::string& text, std::string_view needle, int nth = 0) {
  std::size_t at = text.find(needle);
  for (int k = 0; k < nth && at != std::string::npos; ++k) at = text.find(needle, at + 1);
  if (at == std::string::npos) {
    throw std::logic_error("test setup: '" + std::string(needle) + "' is not in the text");
  }
  return at;
}

// "bad.toml:LINE:COLUMN" of a byte offset.
std::string position(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return kName + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// Where the `nth` [[header]] of the text begins (a header starts a line).
std::string header(const std::string& text, const std::string& name, int nth = 0) {
  std::string line = "\n[[";  // built in steps: GCC 12 warns falsely on "lit" + string
  line.append(name).append("]]\n");
  return position(text, offset_of(text, line, nth) + 1);
}

// Replaces the one line that starts with `start` by `line`.
std::string replace_line(std::string text, const std::string& start, const std::string& line) {
  const std::size_t at = offset_of(text, "\n" + start) + 1;
  text.replace(at, text.find('\n', at) - at, line);
  return text;
}

std::string with_launcher_at(const std::string& text, const std::string& point) {
  return replace_line(text, "position = ", "position = " + point);
}

// Where the loader blames the launcher: the value of [launcher].position.
std::string launcher_at(const std::string& text) {
  return position(text, offset_of(text, "\nposition = ") + 12);
}

std::string refusal(const std::string& text) {
  try {
    parse_table(text, kName);
  } catch (const TableError& e) {
    return e.what();
  }
  return "(no error)";
}

testing::AssertionResult refuses(const std::string& text, const std::string& at,
                                 std::initializer_list<std::string_view> words) {
  const std::string msg = refusal(text);
  if (msg.rfind(at + ": ", 0) != 0) {
    return testing::AssertionFailure() << "'" << msg << "' does not start with '" << at << ": '";
  }
  for (auto w : words) {
    if (msg.find(w) == std::string::npos) {
      return testing::AssertionFailure() << "'" << msg << "' does not mention '" << w << "'";
    }
  }
  return testing::AssertionSuccess() << msg;
}

// Loads `text` and checks that it gives exactly one warning, at `at`, naming each of `words`.
testing::AssertionResult warns_once(const std::string& text, const std::string& at,
                                    std::initializer_list<std::string_view> words) {
  const TableSpec t = parse_table(text, kName);
  if (t.warnings.size() != 1) {
    auto f = testing::AssertionFailure() << t.warnings.size() << " warnings, not 1:";
    for (const auto& w : t.warnings) f << "\n  " << w;
    return f;
  }
  const std::string& w = t.warnings[0];
  if (w.rfind(at + ": warning: ", 0) != 0) {
    return testing::AssertionFailure()
           << "'" << w << "' does not start with '" << at << ": warning: '";
  }
  for (auto word : words) {
    if (w.find(word) == std::string::npos) {
      return testing::AssertionFailure() << "'" << w << "' does not mention '" << word << "'";
    }
  }
  return testing::AssertionSuccess() << w;
}

// ---- the tables that must load clean ---------------------------------------------------------

TEST(TableCheck, ShippedAndHostileTablesLoadWithoutWarnings) {
  int tables = 0;
  for (const char* dir : {PINBALL_TABLES_DIR, PINBALL_HOSTILE_DIR}) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() != ".toml") continue;
      SCOPED_TRACE(e.path().string());
      const TableSpec t = load_table(e.path().string());
      EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
      ++tables;
    }
  }
  EXPECT_GE(tables, 12);
}

TEST(TableCheck, WarningsAreNotPartOfTheFingerprint) {
  const std::string text = single_text() + "\n[[post]]\ncentre = [0.02, 0.6]\nradius = 0.03\n";
  TableSpec t = parse_table(text, kName);
  ASSERT_FALSE(t.warnings.empty());
  const auto before = t.fingerprint();
  t.warnings.clear();
  EXPECT_EQ(t.fingerprint(), before);
}

// ---- errors: the ball would start inside a solid ---------------------------------------------

TEST(TableCheck, LauncherInsideAWallIsRefused) {
  // On the shooter lane's inner wall, wall[1] (x = 0.476).
  const std::string text = with_launcher_at(single_text(), "[0.476, 0.3]");
  EXPECT_TRUE(refuses(text, launcher_at(text),
                      {"[launcher].position (0.476, 0.3)", "13.5 mm inside",
                       "wall[1] (" + header(text, "wall", 1) + ")"}));
}

TEST(TableCheck, LauncherInsideAnObstacleIsRefused) {
  const std::string text = with_launcher_at(single_text(), "[0.238, 0.62]");
  EXPECT_TRUE(
      refuses(text, launcher_at(text),
              {"33.5 mm inside", "obstacle[0] 'target' (" + header(text, "obstacle") + ")"}));
}

TEST(TableCheck, LauncherInsideAPostNamesThePostNotAnObstacle) {
  // Posts follow the obstacles in memory; the message must count them as posts.
  std::string text = single_text() + "\n[[post]]\ncentre = [0.1, 0.5]\nradius = 0.01\n";
  text += "\n[[post]]\ncentre = [0.4, 0.5]\nradius = 0.01\n";
  text = with_launcher_at(text, "[0.4, 0.51]");
  EXPECT_TRUE(refuses(text, launcher_at(text), {"inside post[1] (" + header(text, "post", 1)}));
}

TEST(TableCheck, LauncherInsideAFlipperAtRestOrUpIsRefused) {
  // Along the left flipper's axis, 40 mm from the pivot (0.135, 0.16), at -28 and +28 degrees.
  const std::string rest = with_launcher_at(single_text(), "[0.17, 0.141]");
  EXPECT_TRUE(refuses(rest, launcher_at(rest),
                      {"inside flipper[0] (left) (" + header(rest, "flipper") + ") at rest"}));
  const std::string up = with_launcher_at(single_text(), "[0.17, 0.179]");
  EXPECT_TRUE(refuses(up, launcher_at(up), {"flipper[0] (left)", "when it is up"}));
}

TEST(TableCheck, FlipperIsNamedInFileOrderWhateverItsSide) {
  // The right flipper first in the file: in memory it is second, in messages flipper[0].
  std::string text = single_text();
  const std::size_t left = offset_of(text, "[[flipper]]\nside = \"left\"");
  const std::size_t right = offset_of(text, "[[flipper]]\nside = \"right\"");
  const std::string left_block = text.substr(left, right - left);
  text.erase(left, right - left);
  text.insert(offset_of(text, "[launcher]"), left_block);
  // Along the right flipper's axis at rest (208 degrees), 40 mm from its pivot (0.341, 0.16).
  text = with_launcher_at(text, "[0.3057, 0.1412]");
  EXPECT_TRUE(refuses(text, launcher_at(text),
                      {"inside flipper[0] (right) (" + header(text, "flipper") + ") at rest"}));
}

TEST(TableCheck, LauncherOverlappingAGateCountsOnlyOnItsSolidSide) {
  // The gate wall[2] runs from (0.476, 0.76) to (0.514, 0.79): solid from above (its left).
  const std::string behind = with_launcher_at(single_text(), "[0.495, 0.765]");
  EXPECT_NO_THROW(parse_table(behind, kName));
  const std::string front = with_launcher_at(single_text(), "[0.495, 0.785]");
  EXPECT_TRUE(refuses(front, launcher_at(front), {"inside wall[2]"}));
}

// ---- errors: no ball can reach the drain ------------------------------------------------------

TEST(TableCheck, PostBlockingTheShooterLaneIsRefused) {
  // The lane is 38 mm wide and the ball 27 mm: a 10 mm post leaves 14 mm on each side.
  const std::string text = single_text() + "\n[[post]]\ncentre = [0.495, 0.4]\nradius = 0.005\n";
  EXPECT_TRUE(refuses(text, launcher_at(text),
                      {"no ball can reach the drain from the launcher at (0.495, 0.05)",
                       "post[0] (" + header(text, "post") + ")", "wall[1]", "27.0 mm across"}));
}

TEST(TableCheck, BallTooBigForTheFlipperGapIsRefused) {
  // A ball in the playfield; the flippers' tips at rest leave 64.9 mm between them.
  const std::string text = with_launcher_at(single_text(), "[0.26, 0.5]");
  const std::string big = replace_line(text, "radius = 0.0135", "radius = 0.034");
  EXPECT_TRUE(refuses(big, launcher_at(big),
                      {"no ball can reach the drain", "held in by flipper[",
                       "flipper[0] (left) (" + header(big, "flipper") + ")", "flipper[1] (right)",
                       "68.0 mm across"}));
  // Just under the gap passes; just over it, past the fill's tolerance (1.4 mm at 1 mm
  // cells), is refused.
  EXPECT_NO_THROW(parse_table(replace_line(text, "radius = 0.0135", "radius = 0.0322"), kName));
  const std::string over = replace_line(text, "radius = 0.0135", "radius = 0.0333");
  EXPECT_TRUE(refuses(over, launcher_at(over), {"no ball can reach the drain"}));
}

TEST(TableCheck, TableClosedAtTheBottomIsRefused) {
  const std::string text = single_text() + "\n[[wall]]\npoints = [[0.0, 0.1], [0.476, 0.1]]\n";
  EXPECT_TRUE(refuses(text, launcher_at(text),
                      {"no ball can reach the drain", "wall[5] (" + header(text, "wall", 5) + ")",
                       "never gets below y = 0.04", "[drain].y = 0.02"}));
}

TEST(TableCheck, GateTheWrongWayRoundTrapsTheBallInTheLane) {
  // Reversed, the gate is solid from below: the launched ball can never leave the lane.
  const std::string text = replace_line(single_text(), "points = [[0.476, 0.76], [0.514, 0.79]]",
                                        "points = [[0.514, 0.79], [0.476, 0.76]]");
  EXPECT_TRUE(
      refuses(text, launcher_at(text), {"no ball can reach the drain", "wall[2]", "wall[1]"}));
}

TEST(TableCheck, DrainBelowThePlayfieldIsReachedThroughTheOpenBottom) {
  const std::string text = replace_line(single_text(), "y = 0.02", "y = -0.5");
  EXPECT_TRUE(parse_table(text, kName).warnings.empty());
}

// ---- warnings --------------------------------------------------------------------------------

TEST(TableCheck, PostOverlappingAWallWarns) {
  const std::string text = single_text() + "\n[[post]]\ncentre = [0.02, 0.6]\nradius = 0.03\n";
  EXPECT_TRUE(warns_once(text, header(text, "post"),
                         {"post[0] overlaps wall[0] (" + header(text, "wall") + ") by 10.0 mm"}));
}

TEST(TableCheck, ObstaclesOverlappingEachOtherWarnAtTheLaterOne) {
  const std::string text = single_text() + "\n[[post]]\ncentre = [0.25, 0.62]\nradius = 0.02\n";
  EXPECT_TRUE(warns_once(
      text, header(text, "post"),
      {"post[0] overlaps obstacle[0] 'target' (" + header(text, "obstacle") + ") by 28.0 mm"}));
}

TEST(TableCheck, PostsCappingAWallsEndOrCornerDoNotWarn) {
  // On the end of the left inlane guide, and on the corner at the foot of the shooter lane.
  std::string text = single_text() + "\n[[post]]\ncentre = [0.123, 0.175]\nradius = 0.004\n";
  text += "\n[[post]]\ncentre = [0.476, 0.03]\nradius = 0.004\n";
  const TableSpec t = parse_table(text, kName);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
}

TEST(TableCheck, FlipperSweepingThroughAWallWarns) {
  // Between the left flipper's rest (-28) and up (+28) positions.
  const std::string text = single_text() + "\n[[wall]]\npoints = [[0.16, 0.17], [0.21, 0.17]]\n";
  EXPECT_TRUE(
      warns_once(text, header(text, "flipper"),
                 {"flipper[0] (left) sweeps through wall[5] (" + header(text, "wall", 5) + ")"}));
}

TEST(TableCheck, FlipperSweepingThroughAPostWarns) {
  // 41 mm left of the right flipper's pivot: inside its sweep from 208 to 152 degrees.
  const std::string text = single_text() + "\n[[post]]\ncentre = [0.30, 0.16]\nradius = 0.004\n";
  EXPECT_TRUE(
      warns_once(text, header(text, "flipper", 1), {"flipper[1] (right) sweeps through post[0]"}));
}

TEST(TableCheck, WallEndingOnAFlippersBaseDoesNotWarn) {
  // The base circle turns in place: a guide that ends on it is how tables are built.
  const std::string text = replace_line(single_text(), "points = [[0.0, 0.30], [0.123, 0.175]]",
                                        "points = [[0.0, 0.30], [0.128, 0.166]]");
  const TableSpec t = parse_table(text, kName);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
}

TEST(TableCheck, ControlRegionNoBallCanEnterWarns) {
  // Above the top arc's right end, outside the playfield's wall.
  const std::string text =
      replace_line(single_text(), "region = ", "region = [0.49, 0.95, 0.51, 1.0]");
  EXPECT_TRUE(warns_once(text, position(text, offset_of(text, "region = ") + 9),
                         {"[control].region", "no ball"}));
}

TEST(TableCheck, ManyWarningsAreCappedWithACount) {
  // 30 posts along the left wall, each 10 mm into it.
  std::string text = single_text();
  for (int k = 0; k < 30; ++k) {
    text +=
        "\n[[post]]\ncentre = [0.02, " + std::to_string(0.35 + 0.015 * k) + "]\nradius = 0.03\n";
  }
  const TableSpec t = parse_table(text, kName);
  ASSERT_EQ(t.warnings.size(), 21u);
  EXPECT_NE(t.warnings.back().find("more warnings like these are not shown"), std::string::npos)
      << t.warnings.back();
}

TEST(TableCheck, TableWithThousandsOfShapesLoadsWithinTheBudget) {
  // 2,025 posts: every pair cannot be tested within the check's budget. It says so, and the
  // table loads (the fill and the other checks are done).
  std::string text = single_text();
  for (int i = 0; i < 45; ++i) {
    for (int j = 0; j < 45; ++j) {
      std::ostringstream os;
      os << "\n[[post]]\ncentre = [" << 0.05 + 0.0025 * i << ", " << 0.45 + 0.0025 * j
         << "]\nradius = 0.001\n";
      text += os.str();
    }
  }
  const TableSpec t = parse_table(text, kName);
  bool said = false;
  for (const auto& w : t.warnings) {
    said = said || (w.rfind(kName + ":1:1: warning: check-table's budget", 0) == 0 &&
                    w.find("not tested: whether the obstacles overlap") != std::string::npos);
  }
  EXPECT_TRUE(said) << t.warnings.size() << " warnings";
}

}  // namespace
}  // namespace pinball
