// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Owning handles for cairo's reference-counted objects (the view's only): a unique_ptr
// that drops its reference when it goes out of scope, so no path (an early return, an
// exception) leaks a context, a surface or a pattern. get() hands the raw pointer to cairo.
#include <cairo.h>

#include <memory>

namespace pinball::view {

struct CairoRelease {
  void operator()(cairo_t* p) const noexcept { cairo_destroy(p); }
  void operator()(cairo_surface_t* p) const noexcept { cairo_surface_destroy(p); }
  void operator()(cairo_pattern_t* p) const noexcept { cairo_pattern_destroy(p); }
};

using CairoPtr = std::unique_ptr<cairo_t, CairoRelease>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoRelease>;
using PatternPtr = std::unique_ptr<cairo_pattern_t, CairoRelease>;

}  // namespace pinball::view
