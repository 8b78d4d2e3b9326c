// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// The loader's geometric check (src/physics/table_check.cpp): each table it must refuse, with
// the place it blames and what it says; each warning; and the tables that must load clean.
// Every bad table is a shipped table (tables/single.toml, or arcade.toml for the toys) with one
// thing changed, written out in the test, and every expected position is computed from the
// edited text.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../test_tables.hpp"
#include "pinball/game/game.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball {
namespace {

const std::string kName = "bad.toml";

using testing_support::read_text;

std::string single_text() {
  return testing_support::shipped_text("single");
}
std::string arcade_text() {
  return testing_support::shipped_text("arcade");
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

// The single table with drop targets added, each from a to b ({"x, y", "x, y"}).
std::string single_with_targets(
    std::initializer_list<std::pair<std::string_view, std::string_view>> targets) {
  std::string text = single_text();
  for (const auto& [a, b] : targets) {
    text.append("\n[[drop_target]]\na = [").append(a).append("]\nb = [").append(b).append("]\n");
  }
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

// The position of the value of the key on the line that starts with `start` ("speed = 1.62").
std::string value_at(const std::string& text, const std::string& start) {
  return position(text, offset_of(text, "\n" + start) + 1 + start.find('=') + 2);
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

TEST(TableCheck, LauncherInsideADropTargetIsRefused) {
  // Issue 28: a launch 18.5 mm inside a target was accepted (the soak saw the overlap at step
  // 0). A target across the foot of the shooter lane, its face through the launcher: the ball
  // (13.5 mm) starts 13.5 + 5 mm (half the target's 10 mm) inside it.
  const std::string text = single_with_targets({{"0.482, 0.05", "0.508, 0.05"}});
  EXPECT_TRUE(refuses(
      text, launcher_at(text),
      {"[launcher].position (0.495, 0.05)", "18.5 mm inside",
       "drop_target[0] (" + header(text, "drop_target") + ")", "which stands at every launch"}));
  // Moved 20 mm up the lane, the target is clear of the ball (1.5 mm): no error for the start,
  // but the target now closes the lane (below).
  const std::string clear = replace_line(replace_line(text, "a = [0.482", "a = [0.482, 0.07]"),
                                         "b = [0.508", "b = [0.508, 0.07]");
  EXPECT_TRUE(refuses(clear, launcher_at(clear), {"no ball can reach the drain"}));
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

TEST(TableCheck, DropTargetClosingTheShooterLaneIsRefused) {
  // Every target stands at each launch, so a target across the lane (5 mm from each wall, the
  // ball 27 mm across) is a lid no launched ball gets past: it bounces back down the lane.
  const std::string text = single_text() +
                           "\n[[drop_target]]\nname = \"lid\"\na = [0.486, 0.4]\nb = [0.504, "
                           "0.4]\n";
  EXPECT_TRUE(refuses(
      text, launcher_at(text),
      {"no ball can reach the drain from the launcher at (0.495, 0.05)", "held in by",
       "drop_target[0] 'lid' (" + header(text, "drop_target") + ") closes the way while it stands",
       "every drop target stands at each launch"}));
  // Two targets side by side: both are named.
  const std::string two =
      single_with_targets({{"0.480, 0.4", "0.492, 0.4"}, {"0.498, 0.4", "0.510, 0.4"}});
  EXPECT_TRUE(refuses(two, launcher_at(two),
                      {"drop_target[0] (" + header(two, "drop_target") + "), drop_target[1] (" +
                       header(two, "drop_target", 1) + ") close the way while they stand"}));
}

TEST(TableCheck, LauncherInACupWhoseLidIsADropTargetIsRefused) {
  // A box in the playfield, open at the top, and a target as its lid; the launcher inside.
  std::string text = single_text() +
                     "\n[[wall]]\npoints = [[0.20, 0.50], [0.20, 0.35], [0.32, 0.35], [0.32, "
                     "0.50]]\n\n[[drop_target]]\nname = \"lid\"\na = [0.20, 0.50]\nb = [0.32, "
                     "0.50]\n";
  text = with_launcher_at(text, "[0.26, 0.4]");
  EXPECT_TRUE(refuses(text, launcher_at(text),
                      {"no ball can reach the drain from the launcher at (0.26, 0.4)",
                       "wall[5] (" + header(text, "wall", 5) + ")",
                       "drop_target[0] 'lid' (" + header(text, "drop_target") +
                           ") closes the way while it stands"}));
  // Without the lid the ball gets out over the top: the table loads.
  std::string open = single_text() +
                     "\n[[wall]]\npoints = [[0.20, 0.50], [0.20, 0.35], [0.32, 0.35], [0.32, "
                     "0.50]]\n";
  EXPECT_NO_THROW(parse_table(with_launcher_at(open, "[0.26, 0.4]"), kName));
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

TEST(TableCheck, DropTargetThroughABumperWarns) {
  // Across the middle of the scoring obstacle (radius 20 mm), inside its guard.
  const std::string text = single_with_targets({{"0.20, 0.62", "0.28, 0.62"}});
  EXPECT_TRUE(warns_once(text, header(text, "drop_target"),
                         {"drop_target[0] overlaps obstacle[0] 'target' (" +
                          header(text, "obstacle") + ") by 25.0 mm"}));
}

TEST(TableCheck, DropTargetThroughAWallWarns) {
  // Square across the middle of the left inlane guide, wall[3] (0, 0.30) to (0.123, 0.175).
  const std::string text = single_with_targets({{"0.0472, 0.2235", "0.0758, 0.2515"}});
  EXPECT_TRUE(
      warns_once(text, header(text, "drop_target"),
                 {"drop_target[0] overlaps wall[3] (" + header(text, "wall", 3) + ") by 5.0 mm"}));
}

TEST(TableCheck, DropTargetThroughAFlipperAtRestWarnsOnce) {
  // Square across the left flipper at rest (-28 degrees), 36 mm from its pivot: one warning,
  // the overlap; the flipper's sweep through it is the same fault and is not said twice.
  const std::string text = single_with_targets({{"0.1574, 0.1254", "0.1762, 0.1608"}});
  EXPECT_TRUE(warns_once(text, header(text, "drop_target"),
                         {"drop_target[0] overlaps flipper[0] (left) (" + header(text, "flipper") +
                          ") at rest by 14.5 mm"}));
}

TEST(TableCheck, DropTargetInAFlippersSweepWarns) {
  // As the post of FlipperSweepingThroughAPostWarns: 36 to 46 mm left of the right flipper's
  // pivot, clear of it at rest and up, inside its sweep from 208 to 152 degrees.
  const std::string text = single_with_targets({{"0.295, 0.16", "0.305, 0.16"}});
  EXPECT_TRUE(warns_once(
      text, header(text, "flipper", 1),
      {"flipper[1] (right) sweeps through drop_target[0] (" + header(text, "drop_target") + ")"}));
}

// Two drop targets crossing each other warn at the later one; meeting end to end, or a guide
// ending on a target's face, they do not: a bank butting into the left wall is how tables are
// built (arcade's bank has a backstop behind it; ShippedAndHostile... covers it).
TEST(TableCheck, DropTargetsCrossingWarnAtTheLaterOneAndMeetingEndToEndDoNot) {
  const std::string crossing =
      single_with_targets({{"0.10, 0.45", "0.16, 0.45"}, {"0.13, 0.42", "0.13, 0.48"}});
  EXPECT_TRUE(warns_once(crossing, header(crossing, "drop_target", 1),
                         {"drop_target[1] overlaps drop_target[0] (" +
                          header(crossing, "drop_target") + ") by 10.0 mm"}));
  const std::string bank =
      single_with_targets({{"0.0, 0.45", "0.04, 0.45"}, {"0.04, 0.45", "0.08, 0.45"}}) +
      "\n[[wall]]\npoints = [[0.06, 0.40], [0.06, 0.45]]\n";
  const TableSpec t = parse_table(bank, kName);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
}

// The cup of LauncherInACupWhoseLidIsADropTargetIsRefused, the launcher outside it.
std::string with_cup(const std::string& lid_extra, const std::string& bonus) {
  return single_text() +
         "\n[[wall]]\npoints = [[0.20, 0.50], [0.20, 0.35], [0.32, 0.35], [0.32, 0.50]]\n"
         "\n[[drop_target]]\nname = \"lid\"\na = [0.20, 0.50]\nb = [0.32, 0.50]\n" +
         lid_extra + bonus;
}

TEST(TableCheck, ABankTargetClosingAPocketIsRefused) {
  // Issue 28: a target as the lid of a cup trapped 95 of 300 balls. Knocked down, the lid lets
  // the ball into the cup; its bank complete, it stands again over it, and no way leads out.
  const std::string text =
      with_cup("group = \"lid\"\n", "\n[[bonus]]\ngroup = \"lid\"\npoints = 100\n");
  EXPECT_TRUE(
      refuses(text, header(text, "drop_target"),
              {"drop_target[0] 'lid' closes a pocket", "no way leads from there", "to the drain"}));
  // Turned over, the cup opens downwards and its lid closes it from below: the same.
  std::string under = single_text() +
                      "\n[[wall]]\npoints = [[0.20, 0.35], [0.20, 0.50], [0.32, 0.50], [0.32, "
                      "0.35]]\n\n[[drop_target]]\na = [0.20, 0.35]\nb = [0.32, 0.35]\ngroup = "
                      "\"lid\"\n\n[[bonus]]\ngroup = \"lid\"\npoints = 100\n";
  EXPECT_TRUE(refuses(under, header(under, "drop_target"), {"drop_target[0] closes a pocket"}));
  // A second way out of the cup (a gap in its floor, wider than the ball): no pocket.
  std::string gap = replace_line(text, "points = [[0.20, 0.50], [0.20, 0.35]",
                                 "points = [[0.20, 0.50], [0.20, 0.35], [0.24, 0.35]]\n\n"
                                 "[[wall]]\npoints = [[0.28, 0.35], [0.32, 0.35], [0.32, 0.50]]");
  const TableSpec t = parse_table(gap, kName);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
}

TEST(TableCheck, ALoneTargetOverAPocketDoesNotWarn) {
  // A target with no bank stays down until the next ball, so the cup it covered stays open.
  const TableSpec t = parse_table(with_cup("", ""), kName);
  EXPECT_TRUE(t.warnings.empty()) << t.warnings.front();
}

TEST(TableCheck, ControlRegionNoBallCanEnterWarns) {
  // Above the top arc's right end, outside the playfield's wall.
  const std::string text =
      replace_line(single_text(), "region = ", "region = [0.49, 0.95, 0.51, 1.0]");
  EXPECT_TRUE(warns_once(text, position(text, offset_of(text, "region = ") + 9),
                         {"[control].region", "no ball"}));
}

// ---- errors: a launch that cannot leave the shooter lane, a nudge that can never tilt ---------

// Arcade with only slope_deg changed.
std::string arcade_at_slope(const std::string& degrees) {
  return replace_line(arcade_text(), "slope_deg = ", "slope_deg = " + degrees);
}

TEST(TableCheck, APlungerThatCannotLeaveTheLaneIsRefused) {
  // Issue 28: arcade at 60 degrees (g = 8.49 m/s^2). The strongest plunge, 1.62 m/s, climbs
  // 0.15 m of the 0.75 m lane and falls back; the game would roll it back for ever.
  const std::string text = arcade_at_slope("60");
  EXPECT_TRUE(refuses(text, value_at(text, "speed = 1.62"),
                      {"[launcher].speed = 1.62: even the strongest plunge cannot get the ball out "
                       "of the shooter lane",
                       "launched at 1.612 m/s", "comes back to rest there", "rolls it back",
                       "min_speed = 1.4", "g = 8.493 m/s^2"}));
  // At the shipped 6.5 degrees the same plunge leaves the lane; so it does at 9.
  EXPECT_NO_THROW(parse_table(arcade_at_slope("9"), kName));
}

TEST(TableCheck, ALaunchThatBouncesInTheLaneUntilItsTimeRunsOutIsRefused) {
  // hostile/heavy-elastic.toml (100 m/s^2, elastic) with the launch it had before this check:
  // 12 m/s climbs 0.68 m of the lane, short of the gate, and bounces there until max_ball_time.
  const std::string text =
      replace_line(read_text(std::string(PINBALL_HOSTILE_DIR) + "/heavy-elastic.toml"),
                   "speed = ", "speed = 12.0");
  EXPECT_TRUE(refuses(text, value_at(text, "speed = 12.0"),
                      {"[launcher].speed = 12: even the strongest launch cannot get the ball out",
                       "is still in the lane when its ball ends (timeout) after 600 s"}));
}

TEST(TableCheck, APlungeCheckOutOfStepsSaysSo) {
  // An elastic shooter lane, a 0.1 ms step and a launch too weak to climb it: the ball bounces
  // in the lane, never at rest, for far longer than the check's 100,000 steps. Not decided, so
  // the check says so, and the table loads.
  std::string text = replace_line(single_text(), "time_step = ", "time_step = 0.0001");
  text = replace_line(text, "speed = 2.2", "speed = 1.0");
  const std::string lane = "[0.476, 0.03], [0.476, 0.76]]\nrestitution = ";
  text.replace(offset_of(text, lane) + lane.size(), 3, "1.0");
  const TableSpec t = parse_table(text, kName);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0].rfind(kName + ":1:1: warning: check-table's budget of 100000 "
                                        "simulation steps ran out",
                                0),
            0u)
      << t.warnings[0];
  EXPECT_NE(t.warnings[0].find("not tested: whether a launch at full strength leaves it"),
            std::string::npos);
}

TEST(TableCheck, TheCheckRollsBackExactlyWhereTheGameDoes) {
  // The check decides with launch_rolled_back (table.hpp); the game rolls a ball back by its
  // own test (Game::rolled_back). Played in the game at 60 degrees, every plunge rolls back,
  // at the first step at which launch_rolled_back holds; at 6.5 degrees none does.
  TableSpec t = parse_table(arcade_text(), kName);
  for (const double slope : {60.0, 6.5}) {
    t.gravity = 9.80665 * std::sin(deg_to_rad(slope));
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      Game g(t, seed, 1);
      g.launch(1.0);
      int rearms = 0;
      bool said = false;  // launch_rolled_back held after some step
      for (int i = 0; i < 3000 && g.ball_in_play(); ++i) {
        g.step();
        const World& w = g.world();
        const bool rule =
            launch_rolled_back(t, w.ball_position(), w.ball_velocity(), w.ball_time());
        for (const Event& e : g.events()) rearms += e.kind == EventKind::kRearm;
        g.clear_events();
        ASSERT_EQ(rule, rearms > 0 && !said)
            << slope << " degrees, seed " << seed << ", step " << i;
        said = said || rule;
      }
      EXPECT_EQ(rearms, slope > 10 ? 1 : 0) << slope << " degrees, seed " << seed;
    }
  }
  EXPECT_THROW(parse_table(arcade_at_slope("60"), kName), TableError);
}

TEST(TableCheck, ANudgeWindowOfZeroIsRefused) {
  // Issue 28: with window = 0 no nudge is ever a warning, so the table can never tilt (and
  // nudges pumped a ball to 135 m/s).
  const std::string text = replace_line(arcade_text(), "window = ", "window = 0");
  EXPECT_TRUE(refuses(text, value_at(text, "window = 0"),
                      {"[nudge].window = 0", "no nudge is ever a tilt warning", "never tilt"}));
  // Any window above 0 can warn (two nudges in one step are 0 s apart).
  EXPECT_NO_THROW(parse_table(replace_line(arcade_text(), "window = ", "window = 0.001"), kName));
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
