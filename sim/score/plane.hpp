// Plane geometry shared by the scorer and the behaviour metrics (world frame, double precision).
#pragma once

#include <algorithm>
#include <cstdint>

#include "sim/world/world.hpp"

namespace bevsim {

// Whether `p` is inside the polygon of the n vertices at `v` (even-odd rule, implicitly closed).
inline bool point_in_polygon(const Vec2& p, const Vec2* v, std::uint32_t n) {
  bool inside = false;
  for (std::uint32_t i = 0, j = n - 1; i < n; j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

// The squared distance from `p` to the segment [a, b].
inline double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).squaredNorm();
}

}  // namespace bevsim
