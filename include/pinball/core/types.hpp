// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Basic vector types shared by every layer. SI units throughout (metres, seconds, radians).
#include <cmath>

#include <Eigen/Core>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pinball {

using Vec2 = Eigen::Vector2d;

// The vector (x, y), the same as Vec2(x, y), made in one register. Vec2(x, y) stores its two
// halves one at a time; when the vector is then read whole (Eigen's arithmetic reads both
// doubles at once) the read waits for both stores to reach the cache, a store-forwarding
// stall of a dozen or more cycles. In the simulation's hot paths that cost more than the
// arithmetic (docs/performance.md, item 9). The values are the same bit for bit.
inline Vec2 vec2(double x, double y) {
#if defined(__SSE2__)
  Vec2 v;
  Eigen::internal::pstore(v.data(), _mm_set_pd(y, x));
  return v;
#else
  return Vec2(x, y);
#endif
}

// 2D cross product (z component of a x b).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
// a rotated by +90 degrees.
inline Vec2 perp(const Vec2& a) {
  return vec2(-a.y(), a.x());
}
// a rotated by `angle` radians counter-clockwise.
inline Vec2 rotate(const Vec2& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return vec2(c * a.x() - s * a.y(), s * a.x() + c * a.y());
}

inline constexpr double kPi = 3.14159265358979323846;
inline double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
inline double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace pinball
