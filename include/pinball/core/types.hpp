#pragma once
// Basic vector types shared by every layer. SI units throughout (metres, seconds, radians).
#include <Eigen/Core>

namespace pinball {

using Vec2 = Eigen::Vector2d;

// 2D cross product (z component of a x b).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
// a rotated by +90 degrees.
inline Vec2 perp(const Vec2& a) {
  return Vec2(-a.y(), a.x());
}
// a rotated by `angle` radians counter-clockwise.
Vec2 rotate(const Vec2& a, double angle);

inline constexpr double kPi = 3.14159265358979323846;
inline double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
inline double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace pinball
