// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
// Helpers shared by the command files.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "pinball/core/check.hpp"
#include "pinball/core/file.hpp"

namespace pinball::app {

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
  // The header is checked before the rest is read: a large file of something else is refused
  // unread.
  auto check_header = [&](std::string_view head) {
    if (head.empty()) throw UserError(path + ": empty file (expected the header '" + header + "')");
    if (head != header) throw UserError(path + ":1: expected the header '" + header + "'");
  };
  std::istringstream in(
      read_small_file(path, std::size_t{256} << 20, "", header.size(), check_header));
  std::vector<std::vector<double>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) continue;  // the header, checked above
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

// ---- numbers on the command line ----------------------------------------------------------

namespace {

enum class NumberKind { kWhole, kWholeNonNegative, kReal };

// "" if `text` is a number of that kind (a whole number is rewritten in plain decimal), else
// what is wrong with it, after the option's name ("'abc' is not a whole number").
std::string check_number_text(std::string& text, NumberKind kind) {
  const std::string quoted = "'" + text + "'";
  if (kind == NumberKind::kReal) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double x = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
                         ? 0.0
                         : std::strtod(begin, &end);
    if (end == nullptr || end == begin || end != begin + text.size())
      return quoted + " is not a number";
    if (!std::isfinite(x) || (errno == ERANGE && std::fabs(x) > 1))
      return quoted + " is not a finite number";
    return "";
  }
  const bool non_negative = kind == NumberKind::kWholeNonNegative;
  const std::string whole =
      non_negative ? " is not a whole number (0 or more)" : " is not a whole number";
  std::size_t i = 0;
  bool minus = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) minus = text[i++] == '-';
  const std::size_t digits = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  if (i == digits || i != text.size()) return quoted + whole;
  // Plain decimal for CLI11, which reads "010" as octal and "0x10" as hex.
  std::size_t first = text.find_first_not_of('0', digits);
  std::string plain = first == std::string::npos ? "0" : text.substr(first);
  if (minus && plain == "0") minus = false;
  if (minus && non_negative) return quoted + whole;
  plain = (minus ? "-" : "") + plain;
  // Past 64 bits CLI11 would saturate without a word (2^64 read as 2^64 - 1).
  const char* b = plain.data();
  const char* e = b + plain.size();
  bool fits = false;
  if (non_negative) {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(b, e, v);
    fits = ec == std::errc() && ptr == e;
  } else {
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(b, e, v);
    fits = ec == std::errc() && ptr == e;
  }
  if (!fits) return quoted + (minus ? " is too small a number" : " is too large a number");
  text = plain;
  return "";
}

constexpr const char* kPlainNumber = "plain-number";

// INT, UINT or FLOAT: CLI11's type name of the option's value, before any check's ":...".
bool numeric_kind(const CLI::Option& o, NumberKind& kind) {
  if (o.get_expected_max() == 0) return false;  // a flag
  std::string t = o.get_type_name();
  t = t.substr(0, t.find(':'));
  if (t == "INT") {
    kind = NumberKind::kWhole;
  } else if (t == "UINT") {
    kind = NumberKind::kWholeNonNegative;
  } else if (t == "FLOAT") {
    kind = NumberKind::kReal;
  } else {
    return false;
  }
  return true;
}

bool has_plain_check(CLI::Option& o) {
  try {
    o.get_validator(kPlainNumber);
    return true;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

void install_number_checks(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    NumberKind kind{};
    if (!numeric_kind(*o, kind) || has_plain_check(*o)) continue;
    // transform() puts it first: it speaks before CLI::Range and the conversion.
    o->transform(CLI::Validator([kind](std::string& text) { return check_number_text(text, kind); },
                                "", kPlainNumber));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    install_number_checks(*sub);
  }
}

}  // namespace

void plain_number_messages(CLI::App& root) {
  install_number_checks(root);
}

// ---- progress --------------------------------------------------------------------------------

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::string duration_text(double s) {
  char buf[32];
  if (!(s >= 0)) s = 0;
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600,
                  static_cast<int>(s) % 3600 / 60);
  return buf;
}

std::string progress_bar(double fraction, int width) {
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  const int filled = static_cast<int>(f * width);
  std::string bar = "[";
  for (int i = 0; i < width; ++i) bar += i < filled ? '#' : '.';
  return bar + "]";
}

ProgressReport::ProgressReport(std::string what, std::string unit, double total, double line_every)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      line_every_(line_every),
      start_(now_seconds()),
      tty_(isatty(STDERR_FILENO) != 0) {}

bool ProgressReport::due() const {
  if (last_ < 0) return true;
  return now_seconds() - last_ >= (tty_ ? 0.25 : line_every_);
}

namespace {
// "3", "2.5": runs done, whole when whole.
std::string amount(double x) {
  char buf[32];
  if (std::fabs(x - std::round(x)) < 1e-9)
    std::snprintf(buf, sizeof buf, "%.0f", x);
  else
    std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}
}  // namespace

void ProgressReport::report(double done, const std::string& note) {
  last_ = now_seconds();
  const double el = last_ - start_;
  const double f = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const std::string eta = f >= 1 ? "0s" : f > 0 ? duration_text(el * (1 - f) / f) : "?";
  char pct[16];
  std::snprintf(pct, sizeof pct, "%.0f%%", 100 * f);
  const std::string counts = amount(std::floor(done + 1e-9)) + "/" + amount(total_) + " " + unit_;
  if (tty_) {
    std::string line = "\r" + progress_bar(f) + " " + counts + "  " + pct + "  elapsed " +
                       duration_text(el) + "  ETA " + eta + (note.empty() ? "" : "  " + note);
    const std::size_t len = line.size() - 1;
    if (len < drawn_) line += std::string(drawn_ - len, ' ');
    drawn_ = std::max(drawn_, len);
    std::fputs(line.c_str(), stderr);
  } else {
    std::fprintf(stderr, "%s: %s done (%s)%s, elapsed %s, ETA %s\n", what_.c_str(), counts.c_str(),
                 pct, note.empty() ? "" : (", " + note).c_str(), duration_text(el).c_str(),
                 eta.c_str());
  }
  std::fflush(stderr);
}

void ProgressReport::clear() {
  if (!tty_ || drawn_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(drawn_, ' ').c_str());
  std::fflush(stderr);
  drawn_ = 0;
  last_ = -1;  // the next report draws it again at once
}

void ProgressReport::finish(double done, const std::string& note) {
  report(done, note);
  if (tty_) {
    std::fputs("\n", stderr);
    std::fflush(stderr);
    drawn_ = 0;
  }
}

}  // namespace pinball::app
