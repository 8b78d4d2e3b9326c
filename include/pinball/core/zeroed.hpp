// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// A vector of numbers that starts all zero without writing them: its storage comes from
// calloc, which hands large blocks over as untouched zero pages, so making a big table costs
// nothing until its entries are used. CQ-L's bias table on the arcade table is 100 million
// entries (800 MB): zero-filled, it took 3 s to make, which froze `watch` when A chose it.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace pinball {

template <class T>
struct CallocAllocator {
  using value_type = T;
  CallocAllocator() = default;
  template <class U>
  CallocAllocator(const CallocAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    void* p = std::calloc(n, sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  // Default-initialisation: a number made in calloc's storage is the zero it finds there.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const CallocAllocator<U>&) const noexcept {
    return true;
  }
};

// Make one with ZeroedVector(n): n zeros. (Only a fresh one is all zero: resize() within its
// capacity after a shrink would keep old values, so the tables are always made anew.)
using ZeroedVector = std::vector<double, CallocAllocator<double>>;

}  // namespace pinball
