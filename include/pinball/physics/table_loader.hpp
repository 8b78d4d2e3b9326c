// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Reads and validates a table file. Every error is a TableError whose message starts with
// "file:line:column: " and says what is wrong; nothing is half-loaded.
#include <string>
#include <string_view>

#include "pinball/core/check.hpp"
#include "pinball/physics/table.hpp"

namespace pinball {

class TableError : public UserError {
 public:
  using UserError::UserError;
};

// Loads and validates `path`. Throws TableError.
TableSpec load_table(const std::string& path);
// Parses TOML text; `name` is used in messages as the file name. Throws TableError.
TableSpec parse_table(std::string_view text, const std::string& name);

// One-line summary of a valid table, for `pinball check-table`.
std::string table_summary(const TableSpec& t);

}  // namespace pinball
