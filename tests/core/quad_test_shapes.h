// tests/core/quad_test_shapes.h — closed test curves built in code for the quad tests.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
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

// --- Known-surface cycles (bench/quad_vs_fair_bench.cpp, engineer `baseline`) -------------
// Boundaries cut from surfaces whose intended shape is known, so a filling can be measured
// against the surface itself. Each surface is parametrised over the unit square.

struct KnownSurface {
  const char* name;
  std::function<Vec3(double, double)> f;
};

/// Bilinear patch, bicubic height field, saddle, cylinder, sphere and torus pieces (the same
/// parametrisations as tests/core/cycle_layout_test.cpp).
inline std::vector<KnownSurface> known_surfaces() {
  return {
      {"bilinear",
       [](double u, double v) {
         const Vec3 a(0, 0, 0), b(2, 0, 0.5), c(2.2, 1.5, 0), d(0, 1.2, 0.8);
         return Vec3((1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d);
       }},
      {"bicubic",
       [](double u, double v) {
         return Vec3(2 * u, 2 * v, 0.3 * u * u * u - 0.4 * v * v * u + 0.2 * v * v * v);
       }},
      {"saddle", [](double u, double v) { return Vec3(u, v, (u - 0.5) * (v - 0.5)); }},
      {"cylinder",
       [](double u, double v) {
         const double a = (u - 0.5) * 2.0;
         return Vec3(std::sin(a), 1.5 * v, std::cos(a));
       }},
      {"sphere",
       [](double u, double v) {
         const double th = (u - 0.5) * 1.2, ph = (v - 0.5) * 1.2;
         return Vec3(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
       }},
      {"torus",
       [](double u, double v) {
         const double a = (u - 0.5) * 1.5, b = (v - 0.5) * 1.5;
         const double R = 2, r = 0.7;
         return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                     r * std::sin(b));
       }},
  };
}

/// Parameter-domain polygon with `sides` corners, counter-clockwise: the whole unit square
/// for 4 (the patch's own boundary, thesis Fig. 2.4), otherwise the regular polygon inscribed
/// in the circle of radius 0.48 about (0.5, 0.5) with a horizontal bottom side.
inline std::vector<std::array<double, 2>> known_domain(int sides) {
  if (sides == 4) return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<std::array<double, 2>> uv;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides - std::numbers::pi / 2 - std::numbers::pi / sides;
    uv.push_back({0.5 + 0.48 * std::cos(a), 0.5 + 0.48 * std::sin(a)});
  }
  return uv;
}

/// The closed boundary of known_domain(sides) mapped onto `s`, sampled every `step` in the
/// parameter domain.
inline Polyline3 known_surface_cycle(const KnownSurface& s, int sides, double step = 0.02) {
  return mapped_polygon(known_domain(sides), s.f, step);
}

/// Distance from p to the surface f(u, v) over the bounding box of the parameter points
/// `domain` (a 30 x 30 grid, then pattern search). The box is a superset of the region, so
/// this is a lower bound of the distance to the region; for the suites' shapes the nearest
/// surface point lies inside the region anyway.
inline double distance_to_surface(const Vec3& p, const std::function<Vec3(double, double)>& f,
                                  const std::vector<std::array<double, 2>>& domain) {
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const auto& q : domain) {
    u0 = std::min(u0, q[0]); u1 = std::max(u1, q[0]);
    v0 = std::min(v0, q[1]); v1 = std::max(v1, q[1]);
  }
  const int g = 30;
  double bu = u0, bv = v0, best = 1e300;
  for (int i = 0; i <= g; ++i)
    for (int j = 0; j <= g; ++j) {
      const double u = u0 + (u1 - u0) * i / g, v = v0 + (v1 - v0) * j / g;
      const double d = (f(u, v) - p).squaredNorm();
      if (d < best) { best = d; bu = u; bv = v; }
    }
  double hu = (u1 - u0) / g, hv = (v1 - v0) / g;
  for (int it = 0; it < 80 && hu > 1e-12; ++it) {
    bool moved = false;
    for (auto [du, dv] : std::array<std::pair<double, double>, 4>{{{hu, 0}, {-hu, 0}, {0, hv}, {0, -hv}}}) {
      const double u = std::clamp(bu + du, u0, u1), v = std::clamp(bv + dv, v0, v1);
      const double d = (f(u, v) - p).squaredNorm();
      if (d < best) { best = d; bu = u; bv = v; moved = true; }
    }
    if (!moved) { hu /= 2; hv /= 2; }
  }
  return std::sqrt(best);
}

}  // namespace sketchlift::quad::test
