// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The loader's reading of a table file (internal to src/physics/table_*.cpp): the Reader of
// typed, range-checked values that reports every problem at its file position, the Section
// that reads one section's keys by their specs in the key table (table_keys.cpp), and the
// section readers (table_sections.cpp) that parse_table (table_loader.cpp) calls in order.
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pinball/core/enum_names.hpp"
#include "pinball/physics/table.hpp"
#include "pinball/physics/table_keys.hpp"
#include "pinball/physics/table_loader.hpp"

namespace pinball::table_file {

using Ref = KeyBound::Ref;
using Kind = KeyDefault::Kind;

struct Pos {
  std::uint32_t line = 1, column = 1;
};

inline Pos pos_of(const toml::source_region& r) {
  if (r.begin.line == 0) return {};
  return {r.begin.line, r.begin.column};
}

// Reads typed, range-checked values and reports every problem at its file position.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(Pos p, const std::string& what) const {
    std::ostringstream os;
    os << file_ << ":" << p.line << ":" << p.column << ": " << what;
    throw TableError(os.str());
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& what) const {
    fail(pos_of(n.source()), what);
  }

  const toml::table& table_at(const toml::node& n, const std::string& where) const {
    if (!n.is_table()) fail(n, where + " must be a table");
    return *n.as_table();
  }

  void check_keys(const toml::table& t, const std::vector<std::string_view>& allowed,
                  const std::string& where) const {
    for (auto&& [k, v] : t) {
      bool ok = false;
      for (auto a : allowed) ok = ok || k.str() == a;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        const bool section = v.is_table() || v.is_array_of_tables();
        fail(pos_of(k.source()), std::string(section ? "unknown section '" : "unknown key '") +
                                     std::string(k.str()) + "' in " + where + " (allowed: " + list +
                                     ")");
      }
    }
  }

  const toml::node* need(const toml::table& t, std::string_view key,
                         const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) fail(pos_of(t.source()), "missing required key '" + std::string(key) + "' in " + where);
    return n;
  }

  double to_number(const toml::node& n, const std::string& what, double lo, double hi) const {
    double x;
    if (n.is_integer()) {
      x = static_cast<double>(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      x = n.as_floating_point()->get();
    } else {
      fail(n, what + " must be a number, not " + type_name(n));
    }
    if (!std::isfinite(x)) fail(n, what + " must be finite, not " + std::to_string(x));
    if (x < lo || x > hi) {
      std::ostringstream os;
      os << what << " = " << x << " is out of range [" << lo << ", " << hi << "]";
      fail(n, os.str());
    }
    return x;
  }

  double number(const toml::table& t, std::string_view key, const std::string& where, double lo,
                double hi) const {
    return to_number(*need(t, key, where), where + "." + std::string(key), lo, hi);
  }

  std::string string_or(const toml::table& t, std::string_view key, const std::string& where,
                        const std::string& def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_string()) {
      fail(*n, where + "." + std::string(key) + " must be a string, not " + type_name(*n));
    }
    return n->as_string()->get();
  }

  bool bool_or(const toml::table& t, std::string_view key, const std::string& where,
               bool def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_boolean()) {
      fail(*n, where + "." + std::string(key) + " must be true or false, not " + type_name(*n));
    }
    return n->as_boolean()->get();
  }

  Vec2 to_point(const toml::node& n, const std::string& what, double lo, double hi) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2) fail(n, what + " must be a point [x, y] (metres)");
    return Vec2(to_number(*a->get(0), what + "[0]", lo, hi),
                to_number(*a->get(1), what + "[1]", lo, hi));
  }
  Vec2 point(const toml::table& t, std::string_view key, const std::string& where, double lo,
             double hi) const {
    return to_point(*need(t, key, where), where + "." + std::string(key), lo, hi);
  }

  static std::string type_name(const toml::node& n) {
    // (none is a node_view's, never a node's.)
    static constexpr auto kNames = enum_names<toml::node_type::date_time>(
        {"nothing", "a table", "an array", "a string", "an integer", "a float", "a boolean",
         "a date or time", "a date or time", "a date or time"});
    return kNames[n.type()];
  }

  // Calls f(table, where) for each entry of an array of tables [[key]].
  template <typename F>
  void each_table(const toml::table& root, std::string_view key, F&& f) const {
    const toml::node* n = root.get(key);
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr)
      fail(*n,
           "'" + std::string(key) + "' must be an array of tables [[" + std::string(key) + "]]");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
      f(table_at(*arr->get(i), where), where);
    }
  }

 private:
  std::string file_;
};

// What the bounds of a key refer to: the table's size and step, read first.
struct Context {
  double width = 0, height = 0, time_step = 0;
  bool inside(const Vec2& p, double tol) const {
    return p.x() >= -tol && p.x() <= width + tol && p.y() >= -tol && p.y() <= height + tol;
  }
  void require_inside(const Reader& rd, const toml::node& n, const Vec2& p,
                      const std::string& what) const {
    if (!inside(p, 1e-9)) {
      std::ostringstream os;
      os << what << " (" << p.x() << ", " << p.y() << ") is outside the playfield [0, " << width
         << "] x [0, " << height << "]";
      rd.fail(n, os.str());
    }
  }
};

// One section's table, read by its keys' specs: each read takes the key's type, range and
// default from the spec, so a reader names a key and never its range or default.
class Section {
 public:
  Section(const Reader& rd, const toml::table& s, std::string where, const TableSection& spec,
          const Context& ctx)
      : rd_(rd), s_(s), where_(std::move(where)), spec_(spec), ctx_(ctx) {
    std::vector<std::string_view> allowed;
    for (const TableKey& k : spec.keys) allowed.push_back(k.name);
    rd.check_keys(s, allowed, where_);
  }

  const std::string& where() const { return where_; }
  // A polyline key: an array of at least two points [[x, y], ...] (`two` says what for), each
  // inside the playfield and none repeating the one before it (a zero-length segment).
  std::vector<Vec2> points(std::string_view key, const std::string& two = "") const {
    const TableKey& k = spec(key, KeyType::kPoints);
    const toml::node& n = at(key);
    const toml::array* a = n.as_array();
    if (!a) rd_.fail(n, what(key) + " must be an array of points [[x, y], ...]");
    if (a->size() < 2) rd_.fail(n, what(key) + " needs at least two points" + two);
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = what(key) + "[" + std::to_string(i) + "]";
      const Vec2 p = rd_.to_point(*a->get(i), w, bound(k.lo), bound(k.hi));
      ctx_.require_inside(rd_, *a->get(i), p, w);
      if (!out.empty() && (p - out.back()).norm() < 1e-6) {
        rd_.fail(*a->get(i), w + " repeats the previous point: a zero-length segment");
      }
      out.push_back(p);
    }
    return out;
  }
  const toml::table& table() const { return s_; }
  const Reader& reader() const { return rd_; }
  bool given(std::string_view key) const { return s_.get(key) != nullptr; }
  // The value of a key that is given (to blame it), or the required key's absence.
  const toml::node& at(std::string_view key) const { return *rd_.need(s_, key, where_); }
  const TableKey& spec(std::string_view key, KeyType type) const {
    const TableKey* k = find_key(spec_, key);
    if (!k || k->type != type) {
      throw std::logic_error("table loader: no key " + where_ + "." + std::string(key) +
                             " of this type in the key table");
    }
    return *k;
  }

  double bound(const KeyBound& b) const {
    switch (b.ref) {
      case Ref::kNone:
        return b.k;
      case Ref::kMinSide:
        return b.k * std::min(ctx_.width, ctx_.height);
      case Ref::kMaxSide:
        return b.k * std::max(ctx_.width, ctx_.height);
      case Ref::kHeight:
        return b.k * ctx_.height;
      case Ref::kTimeStep:
        return b.k * ctx_.time_step;
      case Ref::kKey:
        return b.k * earlier(b.key);
    }
    return b.k;
  }

  double number(std::string_view key) {
    const TableKey& k = spec(key, KeyType::kNumber);
    const toml::node* n = s_.get(key);
    const double x = n ? rd_.to_number(*n, what(key), bound(k.lo), bound(k.hi)) : fallback(k);
    read_.emplace_back(key, x);
    return x;
  }

  int integer(std::string_view key) {
    const TableKey& k = spec(key, KeyType::kInteger);
    const toml::node* n = s_.get(key);
    if (!n) return static_cast<int>(fallback(k));
    if (!n->is_integer())
      rd_.fail(*n, what(key) + " must be an integer, not " + Reader::type_name(*n));
    const auto x = n->as_integer()->get();
    const auto lo = static_cast<int>(bound(k.lo)), hi = static_cast<int>(bound(k.hi));
    if (x < lo || x > hi) {
      rd_.fail(*n, what(key) + " = " + std::to_string(x) + " is out of range [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(x);
  }

  std::string string(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kString);
    std::string s;
    if (k.def.kind == Kind::kEntryName) {
      s = rd_.string_or(s_, key, where_, where_);
    } else {
      s = rd_.string_or(s_, key, where_, std::string(k.def.text));
      if (k.def.kind == Kind::kRequired) at(key);
    }
    if (k.non_empty && s.empty()) rd_.fail(at(key), what(key) + " is empty");
    if (!k.choices.empty()) {
      bool ok = false;
      for (std::string_view c : split_choices(k.choices)) ok = ok || s == c;
      if (!ok) rd_.fail(at(key), what(key) + " must be " + describe_choices(k.choices));
    }
    return s;
  }

  bool boolean(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kBoolean);
    return rd_.bool_or(s_, key, where_, k.def.value != 0);
  }

  Vec2 point(std::string_view key) const {
    const TableKey& k = spec(key, KeyType::kPoint);
    const Vec2 p = rd_.to_point(at(key), what(key), bound(k.lo), bound(k.hi));
    if (k.inside) ctx_.require_inside(rd_, at(key), p, what(key));
    return p;
  }

  // An array of strings, each with its node (to blame it); empty if the key is not given.
  std::vector<std::pair<std::string, const toml::node*>> strings(std::string_view key) const {
    spec(key, KeyType::kStrings);
    std::vector<std::pair<std::string, const toml::node*>> out;
    const toml::node* n = s_.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) rd_.fail(*n, what(key) + " must be an array of strings, not " + Reader::type_name(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      if (!e.is_string()) {
        rd_.fail(e, what(key) + "[" + std::to_string(i) + "] must be a string, not " +
                        Reader::type_name(e));
      }
      out.emplace_back(e.as_string()->get(), &e);
    }
    return out;
  }

 private:
  std::string what(std::string_view key) const { return where_ + "." + std::string(key); }

  double earlier(std::string_view key) const {
    for (const auto& [k, v] : read_) {
      if (k == key) return v;
    }
    throw std::logic_error("table loader: " + what(key) + " is used before it is read");
  }

  // The value of a key that is not given: its default, or the error that it is required.
  double fallback(const TableKey& k) const {
    switch (k.def.kind) {
      case Kind::kRequired:
        at(k.name);  // fails: it is not given
        break;
      case Kind::kValue:
        return k.def.value;
      case Kind::kKey:
        return earlier(k.def.text);
      default:
        break;
    }
    throw std::logic_error("table loader: " + what(k.name) + " has no numeric default");
  }

  const Reader& rd_;
  const toml::table& s_;
  std::string where_;
  const TableSection& spec_;
  const Context& ctx_;
  std::vector<std::pair<std::string_view, double>> read_;  // numbers read so far, for bounds
};

// "; did you mean 'NAME'?" for the candidate nearest `name`, if it is a near miss (at most two
// edits, and fewer than the name's length), else "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

// The key table's entry for section `name` (a logic error if there is none).
const TableSection& section_spec(std::string_view name);
// A required [section] (missing: an error at 1:1) or an optional one (nullptr if absent).
const toml::table* single_section(const toml::table& root, const Reader& rd, std::string_view key,
                                  bool required);

// Calls f(section) for [key] if the file has it (it must, if the key table says required).
template <typename F>
void read_single(const toml::table& root, const Reader& rd, const Context& c, std::string_view key,
                 F&& f) {
  const TableSection& spec = section_spec(key);
  if (const toml::table* s = single_section(root, rd, key, spec.required)) {
    std::string where = "[";
    where.append(key).append("]");
    Section sec(rd, *s, where, spec, c);
    f(sec);
  }
}

// Calls f(section) for each entry of [[key]].
template <typename F>
void read_each(const toml::table& root, const Reader& rd, const Context& c, std::string_view key,
               F&& f) {
  const TableSection& spec = section_spec(key);
  rd.each_table(root, key, [&](const toml::table& s, const std::string& w) {
    Section sec(rd, s, w, spec, c);
    f(sec);
  });
}

// Refuse what toml++ must not see (table_reader.cpp): binary or empty text, and any byte that
// is not ASCII (the ASCII rule).
void refuse_binary_or_empty(std::string_view text, const Reader& rd);
void refuse_non_ascii(std::string_view text, const Reader& rd);

// The section readers, in the order parse_table calls them (table_sections.cpp). Each reads
// its sections into `t`; read_table also sets the context the others' ranges refer to.
void read_table(const toml::table& root, const Reader& rd, TableSpec& t, Context& c);
void read_walls(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_obstacles(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_flippers(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_play(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_toys(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_bonuses(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void read_rules(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
// [[ramp]] and [[orbit]] (table_shots.cpp): last, and check_shots after resolve_spec.
void read_shots(const toml::table& root, const Reader& rd, TableSpec& t, const Context& c);
void check_shots(const toml::table& root, const Reader& rd, const TableSpec& t);

}  // namespace pinball::table_file
