// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The keys of every table-file section: the one place where each key's name, type, unit,
// range, default and meaning are written. The loader's section readers take ranges and
// defaults from here (src/physics/table_sections.cpp) and never restate them, and a test
// (TableKeys.TheReferenceTablesInTheDocsAreTheLoadersKeys) checks docs/tables.md's reference
// tables against this data, so the three cannot drift apart.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pinball {

enum class KeyType {
  kString,
  kNumber,
  kInteger,
  kBoolean,
  kPoint,     // [x, y]
  kPoints,    // [[x0, y0], [x1, y1], ...]
  kNumbers4,  // [a, b, c, d]
  kStrings    // ["a", "b", ...]
};

// A range limit: k, or k times something the table already has.
struct KeyBound {
  enum class Ref {
    kNone,      // the number k
    kMinSide,   // k * min(width, height)
    kMaxSide,   // k * max(width, height)
    kHeight,    // k * height
    kTimeStep,  // k * [table].time_step
    kKey        // k * the value of the earlier key `key` of the same section
  };
  double k = 0;
  Ref ref = Ref::kNone;
  std::string_view key = {};
};

struct KeyDefault {
  enum class Kind {
    kRequired,   // no default: the key must be given
    kValue,      // the number (or 0/1 for a boolean) `value`
    kString,     // the string `text`
    kEntryName,  // the entry's own name, "wall[3]"
    kKey,        // the value of the earlier key `text` of the same section
    kComputed    // the reader computes it from other keys; `text` says how, for people
  };
  Kind kind = Kind::kRequired;
  double value = 0;
  std::string_view text = {};
  std::string_view shown = {};  // if not empty, how the docs show it (a conditional rule)
};

struct TableKey {
  std::string_view name;
  KeyType type = KeyType::kNumber;
  std::string_view unit;  // "m", "s", "m/s", "degrees", ... or empty
  KeyDefault def;
  KeyBound lo, hi;           // numbers, integers and point coordinates
  bool inside = false;       // a point (or points) inside the playfield
  bool non_empty = false;    // a string that may not be ""
  std::string_view choices;  // a string that must be one of these, separated by '|'
  std::string_view range;    // if not empty: the range as the docs give it (a rule in prose)
  std::string_view meaning;  // one line
};

struct TableSection {
  std::string_view name;  // "table", "wall", ...
  bool array = false;     // [[name]] (else [name])
  bool required = false;
  std::span<const TableKey> keys;
};

// Every section the loader reads, in the order its messages list them.
std::span<const TableSection> table_sections();
// The section or key by name; nullptr if there is none.
const TableSection* find_section(std::string_view name);
const TableKey* find_key(const TableSection& s, std::string_view name);

// As docs/tables.md writes them: "number", "array of points", ...; "0.001 .. min(W, H)/4",
// "inside the playfield", "\"left\" or \"right\""; "required", "0.5", "\"circle\"",
// "wall[i]".
std::string describe_type(KeyType t);
std::string describe_range(const TableKey& k);
std::string describe_default(const TableKey& k, const TableSection& s);
// The choices as a message or the docs give them: "\"left\" or \"right\"".
std::string describe_choices(std::string_view choices);
// The choices of TableKey::choices one by one: "left|right" gives "left", "right".
std::vector<std::string_view> split_choices(std::string_view choices);

}  // namespace pinball
