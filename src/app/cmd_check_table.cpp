// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// `pinball check-table FILE [--strict]`: validate a table file.
#include <iostream>

#include "commands.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::app {

namespace {
// "file:line:col: warning: what" as "pinball: warning: file:line:col: what", like errors.
std::string warning_line(const std::string& w) {
  const std::string tag = ": warning: ";
  const auto at = w.find(tag);
  if (at == std::string::npos) return "pinball: warning: " + w;
  return "pinball: warning: " + w.substr(0, at) + ": " + w.substr(at + tag.size());
}

int run_check_table(const std::string& arg, bool strict) {
  const std::string path = resolve_table(arg);  // a file, or a shipped table's name
  const TableSpec t = load_table(path);
  for (const auto& w : t.warnings) std::cerr << warning_line(w) << "\n";
  if (strict && !t.warnings.empty()) {
    throw UserError(path + ": " + std::to_string(t.warnings.size()) +
                    (t.warnings.size() == 1 ? " warning" : " warnings") +
                    ", and --strict makes warnings errors");
  }
  std::cout << table_summary(t) << std::endl;
  return 0;
}

}  // namespace

void add_check_table_command(CLI::App& app, Registry& registry) {
  auto path = std::make_shared<std::string>();
  auto strict = std::make_shared<bool>(false);
  auto* check = app.add_subcommand("check-table",
                                   "Validate a table file; print a one-line "
                                   "summary, or the error with file:line:column");
  check->add_option("FILE", *path, "Table file (TOML), or the name of a shipped table")->required();
  check->add_flag("--strict", *strict,
                  "Treat warnings (suspicious but loadable geometry) as errors: exit 2");
  registry.push_back(Command{check, [path, strict] { return run_check_table(*path, *strict); }});
}

}  // namespace pinball::app
