// Helpers shared by the command files.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "pinball/core/check.hpp"

namespace pinball::app {

namespace {

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string tables_dir(std::vector<std::string>* searched) {
  namespace fs = std::filesystem;
  std::vector<std::string> places;
  if (const char* env = std::getenv("PINBALL_TABLES_DIR"); env && *env) places.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    places.push_back((exe.parent_path().parent_path() / "share/pinball/tables").string());
    places.push_back((exe.parent_path() / "tables").string());
  }
  const char* home = std::getenv("HOME");
  const char* data_home = std::getenv("XDG_DATA_HOME");
  if (data_home && *data_home) {
    places.push_back(std::string(data_home) + "/pinball/tables");
  } else if (home && *home) {
    places.push_back(std::string(home) + "/.local/share/pinball/tables");
  }
  const char* dirs = std::getenv("XDG_DATA_DIRS");
  std::stringstream list(dirs && *dirs ? dirs : "/usr/local/share:/usr/share");
  for (std::string d; std::getline(list, d, ':');) {
    if (!d.empty()) places.push_back(d + "/pinball/tables");
  }
  if (searched) *searched = places;
  for (const std::string& dir : places) {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".toml") return fs::path(dir).lexically_normal().string();
    }
  }
  return "";
}

std::vector<std::string> shipped_table_paths() {
  namespace fs = std::filesystem;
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
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const std::string& p : shipped_table_paths()) names.push_back(fs::path(p).stem().string());
  return names;
}

std::string resolve_table(const std::string& arg) {
  namespace fs = std::filesystem;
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
  std::string list, best;
  std::size_t best_d = std::string::npos;
  for (const std::string& n : names) {
    list += (list.empty() ? "" : ", ") + n;
    const std::size_t d = edit_distance(arg, n);
    if (d < best_d) best_d = d, best = n;
  }
  std::string msg = "no table '" + arg + "': not a file, nor a shipped table (" + list + ")";
  if (!best.empty() && best_d <= std::max<std::size_t>(2, best.size() / 3)) {
    msg += "; did you mean " + best + "?";
  }
  throw UserError(msg);
}

std::uint64_t parse_seed(const std::string& s) {
  std::uint64_t v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end) {
    throw UserError("--seed '" + s + "' is not an integer in [0, 18446744073709551615]");
  }
  return v;
}

std::vector<std::vector<double>> read_numeric_csv(const std::string& path,
                                                  const std::string& header,
                                                  std::size_t min_fields) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw UserError(path + ": cannot open: " +
                    (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
  }
  if (!S_ISREG(st.st_mode)) throw UserError(path + ": is not a regular file (a directory?)");
  std::ifstream in(path);
  if (!in) throw UserError(path + ": cannot open: " + std::strerror(errno));
  std::vector<std::vector<double>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line.rfind(header, 0) != 0) {
        throw UserError(path + ":1: expected the header '" + header + "'");
      }
      continue;
    }
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) {
      char* end = nullptr;
      const double x = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(x)) {
        throw UserError(path + ":" + std::to_string(n) + ": '" + field + "' is not a number");
      }
      v.push_back(x);
    }
    if (v.size() < min_fields) {
      throw UserError(path + ":" + std::to_string(n) + ": expected " + std::to_string(min_fields) +
                      " fields, got " + std::to_string(v.size()));
    }
    rows.push_back(std::move(v));
  }
  if (n == 0) throw UserError(path + ": empty file (expected the header '" + header + "')");
  return rows;
}

}  // namespace pinball::app
