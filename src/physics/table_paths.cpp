// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/physics/table_paths.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "pinball/core/check.hpp"
#include "pinball/core/text.hpp"

// Where an installed tree keeps the tables, from CMakeLists.txt (GNUInstallDirs): the path
// from the executable's folder to them (bin/ to share/pinball/tables by default; games/ to
// share/games/pinball-rl/tables in the Debian package; a full path when CMAKE_INSTALL_DATADIR
// is one), and the folder name under each XDG data directory.
#ifndef PINBALL_INSTALL_TABLES_REL
#define PINBALL_INSTALL_TABLES_REL "../share/pinball/tables"
#endif
#ifndef PINBALL_DATA_NAME
#define PINBALL_DATA_NAME "pinball"
#endif

namespace pinball {

namespace fs = std::filesystem;

namespace {

void add_place(std::vector<std::string>& places, const std::string& p) {
  if (!p.empty() && std::find(places.begin(), places.end(), p) == places.end()) {
    places.push_back(p);
  }
}

// The folders of the files this code runs from: the executable, and the shared object this
// code is linked into when that is another file (the Python module).
std::vector<fs::path> program_dirs() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path());
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&program_dirs), &info) != 0 && info.dli_fname != nullptr) {
    const fs::path self = fs::weakly_canonical(fs::path(info.dli_fname), ec);
    if (!ec && (dirs.empty() || fs::weakly_canonical(exe, ec) != self)) {
      dirs.push_back(self.parent_path());
    }
  }
  return dirs;
}

}  // namespace

std::string tables_dir(std::vector<std::string>* searched) {
  std::vector<std::string> places;
  if (const char* env = std::getenv("PINBALL_TABLES_DIR"); env && *env) places.emplace_back(env);
  for (const fs::path& dir : program_dirs()) {
    add_place(places, (dir / PINBALL_INSTALL_TABLES_REL).lexically_normal().string());
    add_place(places, (dir.parent_path() / "share/pinball/tables").string());
    add_place(places, (dir / "tables").string());
  }
  // The XDG folders: under the installed name (pinball-rl in the Debian package), then pinball.
  std::vector<std::string> names{PINBALL_DATA_NAME};
  if (names.front() != "pinball") names.emplace_back("pinball");
  const char* home = std::getenv("HOME");
  const char* data_home = std::getenv("XDG_DATA_HOME");
  for (const std::string& name : names) {
    if (data_home && *data_home) {
      add_place(places, std::string(data_home) + "/" + name + "/tables");
    } else if (home && *home) {
      add_place(places, std::string(home) + "/.local/share/" + name + "/tables");
    }
  }
  const char* dirs = std::getenv("XDG_DATA_DIRS");
  for (const std::string& name : names) {
    std::stringstream list(dirs && *dirs ? dirs : "/usr/local/share:/usr/share");
    for (std::string d; std::getline(list, d, ':');) {
      if (!d.empty()) add_place(places, d + "/" + name + "/tables");
    }
  }
  if (searched) *searched = places;
  std::error_code ec;
  for (const std::string& dir : places) {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".toml") return fs::path(dir).lexically_normal().string();
    }
  }
  return "";
}

std::vector<std::string> shipped_table_paths() {
  std::vector<std::string> searched;
  const std::string dir = tables_dir(&searched);
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir.empty() ? fs::path() : fs::path(dir), ec)) {
    if (e.path().extension() == ".toml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) {
    std::string where;
    for (const std::string& p : searched) where += (where.empty() ? "" : ", ") + p;
    throw UserError("no shipped tables found (looked in " + where +
                    "; set PINBALL_TABLES_DIR to the folder of the *.toml tables)");
  }
  return out;
}

std::vector<std::string> shipped_tables() {
  std::vector<std::string> names;
  for (const std::string& p : shipped_table_paths()) names.push_back(fs::path(p).stem().string());
  return names;
}

std::string resolve_table(const std::string& arg) {
  if (arg.empty()) throw UserError("a table is a shipped table's name or a file, not ''");
  if (fs::exists(arg)) return arg;
  const bool looks_like_path = arg.find('/') != std::string::npos ||
                               (arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".toml") == 0);
  if (looks_like_path) return arg;  // load_table reports the missing file
  const std::string dir = tables_dir();
  for (const std::string& cand : {dir + "/" + arg + ".toml", dir + "/" + arg}) {
    if (!dir.empty() && fs::exists(cand)) return cand;
  }
  // A name that is neither a file nor a shipped table: a typo, most likely.
  const std::vector<std::string> names = shipped_tables();
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string msg = "no table '" + arg + "': not a file, nor a shipped table (" + list + ")";
  const std::string near = nearest_name(arg, names);
  if (!near.empty()) msg += "; did you mean " + near + "?";
  throw UserError(msg);
}

}  // namespace pinball
