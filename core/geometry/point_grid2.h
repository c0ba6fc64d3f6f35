// core/geometry/point_grid2.h — a uniform hash grid over 2D points for fixed-radius
// neighbour queries in time proportional to the points near the query.
#pragma once
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::geometry {

class PointGrid2 {
 public:
  /// Indexes `points` in square cells of side `cell` (> 0). Memory O(points).
  PointGrid2(const std::vector<Vec2>& points, double cell) : points_(&points), cell_(cell) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) cells_[key(points[i])].push_back(i);
  }

  /// Calls f(index) for every point within `radius` of p (ascending cell order, then index).
  template <class F>
  void for_each_within(const Vec2& p, double radius, F&& f) const {
    const long x0 = coord(p.x() - radius), x1 = coord(p.x() + radius);
    const long y0 = coord(p.y() - radius), y1 = coord(p.y() + radius);
    const double r2 = radius * radius;
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) {
        const auto it = cells_.find(pack(x, y));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if (((*points_)[i] - p).squaredNorm() <= r2) f(i);
      }
  }

 private:
  long coord(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long pack(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL); }
  long long key(const Vec2& p) const { return pack(coord(p.x()), coord(p.y())); }

  const std::vector<Vec2>* points_;
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace sketchlift::geometry
