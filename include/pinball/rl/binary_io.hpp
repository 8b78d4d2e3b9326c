// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Little-endian binary encoding for agent files: numbers are copied in the machine's byte
// order, which the static_assert below pins to little-endian (x86-64, arm64), so a file is the
// same bytes everywhere it builds. The reader checks every bound and throws
// UserError("... truncated ...") instead of reading past the end.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "pinball/core/check.hpp"

namespace pinball {

static_assert(std::endian::native == std::endian::little,
              "agent files are little-endian; a big-endian build needs byte swaps here");

class BinaryWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    u64(s.size());
    out_.append(s);
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    if (!v.empty()) raw(v.data(), v.size() * 8);
  }
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return out_; }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  BinaryReader(const std::string& bytes, std::string what)
      : data_(bytes.data()), size_(bytes.size()), what_(std::move(what)) {}
  BinaryReader(const char* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}

  std::uint8_t u8() { return number<std::uint8_t>(); }
  std::uint32_t u32() { return number<std::uint32_t>(); }
  std::uint64_t u64() { return number<std::uint64_t>(); }
  std::int64_t i64() { return number<std::int64_t>(); }
  double f64() { return number<double>(); }
  std::string str(std::size_t max = 1 << 20) {
    const std::uint64_t n = u64();
    if (n > max || n > remaining()) fail("string length " + std::to_string(n));
    std::string s(data_ + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<double> f64s(std::size_t max) {
    const std::uint64_t n = u64();
    if (n > max || n * 8 > remaining()) fail("array length " + std::to_string(n));
    std::vector<double> v(n);
    if (n) raw(v.data(), n * 8);
    return v;
  }
  void raw(void* p, std::size_t n) {
    if (n > remaining()) fail("truncated");
    std::memcpy(p, data_ + pos_, n);
    pos_ += n;
  }
  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }
  const std::string& name() const { return what_; }  // what is read (a file's path), for messages
  [[noreturn]] void fail(const std::string& why) const {
    throw UserError(what_ + ": " + why + " at byte " + std::to_string(pos_) +
                    " (the file is damaged or truncated)");
  }

 private:
  // A number of type T, in the file's (little-endian) byte order.
  template <class T>
  T number() {
    T v;
    raw(&v, sizeof v);
    return v;
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace pinball
