// `pinball check-table FILE`: validate a table file.
#include <iostream>

#include "commands.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::app {

namespace {
int run_check_table(const std::string& path) {
  const TableSpec t = load_table(path);
  std::cout << table_summary(t) << std::endl;
  return 0;
}

}  // namespace

void add_check_table_command(CLI::App& app, Registry& registry) {
  auto path = std::make_shared<std::string>();
  auto* check = app.add_subcommand("check-table",
                                   "Validate a table file; print a one-line "
                                   "summary, or the error with file:line:column");
  check->add_option("FILE", *path, "Table file (TOML)")->required();
  registry.push_back(Command{check, [path] { return run_check_table(*path); }});
}

}  // namespace pinball::app
