// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Where the shipped tables are, and a table argument by name: one place for the CLI and the
// Python module.
#include <string>
#include <vector>

namespace pinball {

// Where the shipped tables are, found at run time, first match: $PINBALL_TABLES_DIR; beside
// the program (the `pinball` binary, or the Python module's shared object, whichever this
// code is linked into): the install's tables relative to it (<dir>/../share/pinball/tables by
// default; whatever CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR make it, such as
// <dir>/../share/games/pinball-rl/tables in the Debian package), <dir>/../share/pinball/tables,
// or <dir>/tables (a build tree, where CMake links it to the source's tables/); then
// <name>/tables in each XDG data directory ($XDG_DATA_HOME, default ~/.local/share, then
// $XDG_DATA_DIRS, default /usr/local/share:/usr/share), <name> being the installed data name
// and then pinball. Empty if none holds a table. `searched` (if given) gets the places looked
// at, for messages.
std::string tables_dir(std::vector<std::string>* searched = nullptr);
// The shipped tables' file paths (the *.toml files of tables_dir()), sorted by name. Throws
// UserError naming the places searched when there are none.
std::vector<std::string> shipped_table_paths();
// The same tables' names, sorted.
std::vector<std::string> shipped_tables();
// A table argument is a path, or the name of a shipped table ("arcade", "single",
// "composite"). A name that is neither throws UserError listing the shipped tables, with a
// "did you mean" for a near miss ("composit": composite); a path is returned as it is, for
// load_table to report.
std::string resolve_table(const std::string& arg);

}  // namespace pinball
