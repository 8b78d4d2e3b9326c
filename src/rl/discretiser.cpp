// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#include "pinball/rl/discretiser.hpp"

#include <cmath>

namespace pinball {

Discretiser::Discretiser(const Rect& region, const DiscretiserConfig& config)
    : region_(region),
      c_(config),
      size_(static_cast<std::size_t>(config.nx) * static_cast<std::size_t>(config.ny) *
            static_cast<std::size_t>(config.nvx) * static_cast<std::size_t>(config.nvy)) {}

int Discretiser::cell(double value, double lo, double hi, int n) {
  const double f = (value - lo) / (hi - lo) * n;
  if (!(f >= 0)) return 0;  // below range, or NaN
  if (f >= n) return n - 1;
  return static_cast<int>(f);
}

std::size_t Discretiser::index_of(int ix, int iy, int ivx, int ivy) const {
  return ((static_cast<std::size_t>(ix) * static_cast<std::size_t>(c_.ny) +
           static_cast<std::size_t>(iy)) *
              static_cast<std::size_t>(c_.nvx) +
          static_cast<std::size_t>(ivx)) *
             static_cast<std::size_t>(c_.nvy) +
         static_cast<std::size_t>(ivy);
}

std::size_t Discretiser::index(const Observation& o) const {
  return index_of(cell_x(o.position.x()), cell_y(o.position.y()), cell_vx(o.velocity.x()),
                  cell_vy(o.velocity.y()));
}

}  // namespace pinball
