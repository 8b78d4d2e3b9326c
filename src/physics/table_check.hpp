// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The geometric check of a table that has been read in full (internal to the loader): refuses
// what cannot be simulated soundly and notes what looks like a mistake. docs/tables.md, "What
// check-table refuses and warns about", describes every check.
#include <toml++/toml.h>

#include <string>

#include "pinball/physics/table.hpp"
#include "pinball/physics/world.hpp"

namespace pinball {

// A table element as the file has it: its name in messages and its table in the file.
struct ElementRef {
  std::string name;                  // "wall[2]", "post[0]", "flipper[1]" (file order)
  const toml::node* node = nullptr;  // its [[...]] table; nullptr when it cannot be found
};

// The file element World body `b` was built from. A new Body::Kind needs a case here.
ElementRef element_of(const Body& b, const TableSpec& t, const toml::table& root);

// Checks the geometry of `t` (read from `root`) through the World built from it. Throws
// TableError ("file:line:column: ...") for a table that cannot be simulated soundly; appends
// "file:line:column: warning: ..." to t.warnings for one that is suspicious. Bounded: it
// never takes more than a few tens of milliseconds, whatever the input.
void check_table_geometry(TableSpec& t, const toml::table& root);

}  // namespace pinball
