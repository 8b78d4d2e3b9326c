// Helpers shared by the command files.
#include <charconv>
#include <filesystem>

#include "commands.hpp"
#include "pinball/core/check.hpp"

namespace pinball::app {

std::string resolve_table(const std::string& arg) {
  namespace fs = std::filesystem;
  if (fs::exists(arg)) return arg;
  if (arg.find('/') == std::string::npos) {
    for (const std::string& cand : {std::string(PINBALL_TABLES_DIR) + "/" + arg + ".toml",
                                    std::string(PINBALL_TABLES_DIR) + "/" + arg}) {
      if (fs::exists(cand)) return cand;
    }
  }
  return arg;  // load_table reports the missing file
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

}  // namespace pinball::app
