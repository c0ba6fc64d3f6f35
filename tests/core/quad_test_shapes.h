// tests/core/quad_test_shapes.h — closed test curves built in code for the quad tests.
#pragma once
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad::test {

/// Open polyline from a to b with `samples` evenly spaced points (both ends included).
inline Polyline3 line(const Vec3& a, const Vec3& b, int samples) {
  Polyline3 p;
  for (int k = 0; k < samples; ++k) p.push_back(a + (b - a) * (static_cast<double>(k) / (samples - 1)));
  return p;
}

/// Closed polygon through `corners` (z = 0 unless given), each side sampled every `step`.
inline Polyline3 polygon(const std::vector<Vec3>& corners, double step = 0.05) {
  Polyline3 out;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % corners.size()];
    const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i < m; ++i) out.push_back(a + (b - a) * (double(i) / m));
  }
  return out;
}

inline Polyline3 polygon2(const std::vector<std::array<double, 2>>& xy, double step = 0.05) {
  std::vector<Vec3> c;
  for (const auto& p : xy) c.emplace_back(p[0], p[1], 0);
  return polygon(c, step);
}

/// Boundary of the unit parameter square mapped by f, `per_side` samples per side.
inline Polyline3 mapped_square(const std::function<Vec3(double, double)>& f, int per_side = 20) {
  Polyline3 out;
  for (int i = 0; i < per_side; ++i) out.push_back(f(double(i) / per_side, 0));
  for (int i = 0; i < per_side; ++i) out.push_back(f(1, double(i) / per_side));
  for (int i = 0; i < per_side; ++i) out.push_back(f(1 - double(i) / per_side, 1));
  for (int i = 0; i < per_side; ++i) out.push_back(f(0, 1 - double(i) / per_side));
  return out;
}

/// Boundary of a 2D polygon (parameter domain, counter-clockwise) mapped by f.
inline Polyline3 mapped_polygon(const std::vector<std::array<double, 2>>& uv,
                                const std::function<Vec3(double, double)>& f, double step = 0.05) {
  Polyline3 flat = polygon2(uv, step);
  for (Vec3& p : flat) p = f(p.x(), p.y());
  return flat;
}

inline Polyline3 circle(int n = 120, double r = 1) {
  Polyline3 out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a), 0);
  }
  return out;
}

inline Polyline3 regular_polygon(int sides, double step = 0.05) {
  std::vector<Vec3> c;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides - std::numbers::pi / 2 + std::numbers::pi / sides;
    c.emplace_back(std::cos(a), std::sin(a), 0);
  }
  return polygon(c, step);
}

}  // namespace sketchlift::quad::test
