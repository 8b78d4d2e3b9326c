// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Maps a continuous observation to a table index: x, y over the control region and vx, vy
// over [-vmax, vmax], each into equal cells (the paper: 50 x 25 and 50 x 25). Values out of
// range clamp to the edge cells. Cell i of n over [lo, hi) covers
// [lo + i (hi - lo) / n, lo + (i + 1) (hi - lo) / n).
#include <cstddef>

#include "pinball/physics/table.hpp"
#include "pinball/rl/environment.hpp"

namespace pinball {

struct DiscretiserConfig {
  int nx = 50, ny = 25, nvx = 50, nvy = 25;
  double vmax = 4.0;  // m/s
};

class Discretiser {
 public:
  Discretiser(const Rect& region, const DiscretiserConfig& config);

  static int cell(double value, double lo, double hi, int n);
  std::size_t index(const Observation& o) const;
  std::size_t size() const { return size_; }
  int cell_x(double x) const { return cell(x, region_.x0, region_.x1, c_.nx); }
  int cell_y(double y) const { return cell(y, region_.y0, region_.y1, c_.ny); }
  int cell_vx(double vx) const { return cell(vx, -c_.vmax, c_.vmax, c_.nvx); }
  int cell_vy(double vy) const { return cell(vy, -c_.vmax, c_.vmax, c_.nvy); }
  // The index of position cell (ix, iy) with velocity cell (ivx, ivy).
  std::size_t index_of(int ix, int iy, int ivx, int ivy) const;
  const DiscretiserConfig& config() const { return c_; }
  const Rect& region() const { return region_; }

 private:
  Rect region_;
  DiscretiserConfig c_;
  std::size_t size_;
};

}  // namespace pinball
