#include "core/sketch/curvature_extrema.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/polyline2.h"

namespace sketchlift::sketch {
namespace {

double stroke_diagonal(const Polyline2& stroke) {
  Vec2 lo = stroke.front(), hi = stroke.front();
  for (const Vec2& p : stroke) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

std::vector<double> turning(const Polyline2& stroke, bool closed, double window) {
  const std::size_t n = stroke.size();
  std::vector<double> out(n, 0.0);
  if (n < 3) return out;
  const auto arc = geometry::arc_lengths(stroke, closed);
  const double total = arc.back();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = arc[i];
    if (!closed && (s - window < 0 || s + window > total)) {
      // Near an open end the window is cut short; the turning there is measured over what is left.
      const double back = std::min(window, s), ahead = std::min(window, total - s);
      if (back <= 0 || ahead <= 0) continue;
      const Vec2 a = stroke[i] - geometry::point_at(stroke, arc, s - back);
      const Vec2 b = geometry::point_at(stroke, arc, s + ahead) - stroke[i];
      out[i] = geometry::turning_angle(a, b);
      continue;
    }
    const Vec2 a = stroke[i] - geometry::point_at(stroke, arc, s - window, closed);
    const Vec2 b = geometry::point_at(stroke, arc, s + window, closed) - stroke[i];
    if (a.norm() > 0 && b.norm() > 0) out[i] = geometry::turning_angle(a, b);
  }
  return out;
}

std::vector<CurvatureExtremum> curvature_extrema(const Polyline2& stroke, bool closed,
                                                 const CurvatureOptions& options) {
  std::vector<CurvatureExtremum> out;
  if (stroke.size() < 3) return out;
  const double window = options.window > 0 ? options.window : 0.01 * stroke_diagonal(stroke);
  if (!(window > 0)) return out;
  const auto arc = geometry::arc_lengths(stroke, closed);
  const double total = arc.back();
  const std::vector<double> turn = turning(stroke, closed, window);
  const double min_turn = options.min_turn_degrees * std::numbers::pi / 180.0;
  const std::size_t n = stroke.size();
  // Vertex i is an extremum when no vertex within +-window of arc turns more (ties: the first).
  for (std::size_t i = 0; i < n; ++i) {
    const double mag = std::abs(turn[i]);
    if (mag < min_turn) continue;
    bool is_max = true;
    for (int dir : {-1, 1}) {
      for (std::size_t k = 1; k < n && is_max; ++k) {
        const long j_raw = static_cast<long>(i) + dir * static_cast<long>(k);
        if (!closed && (j_raw < 0 || j_raw >= static_cast<long>(n))) break;
        const std::size_t j = static_cast<std::size_t>((j_raw % static_cast<long>(n) + static_cast<long>(n)) % static_cast<long>(n));
        double ds = std::abs(arc[j] - arc[i]);
        if (closed) ds = std::min(ds, total - ds);
        if (ds > window) break;
        const double other = std::abs(turn[j]);
        if (other > mag || (other == mag && j < i)) is_max = false;
      }
    }
    if (is_max) out.push_back({arc[i], static_cast<int>(i), turn[i]});
  }
  return out;
}

}  // namespace sketchlift::sketch
