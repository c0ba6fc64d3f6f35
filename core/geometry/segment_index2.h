// core/geometry/segment_index2.h — a uniform grid over the segments of many 2D polylines,
// for ray casts (joint bisector rays, thesis 4.3; contour matching, 4.4.1) and nearest-stroke
// queries (5.5.1) in time proportional to the cells a query visits, not to the drawing size.
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::geometry {

/// One segment of one polyline: points `polyline`[segment] -> [segment + 1] (or the closing one).
struct SegmentRef {
  int polyline = 0;
  int segment = 0;
};

/// A hit of a ray or a nearest-point query on an indexed polyline.
struct PolylineHit {
  int polyline = -1;
  int segment = -1;
  double s = 0.0;      ///< arc length along the polyline
  double t = 0.0;      ///< ray parameter (distance when the direction is unit); distance for nearest()
  Vec2 point = Vec2::Zero();
};

class SegmentIndex2 {
 public:
  /// Indexes every segment of `lines` (closed[i]: the closing segment too). Cell size is
  /// chosen from the mean segment length and the extent; memory O(segments).
  SegmentIndex2(const std::vector<Polyline2>& lines, const std::vector<bool>& closed);

  /// Every intersection of the ray o + t d, 0 < t <= max_t, sorted by t. d must be unit.
  std::vector<PolylineHit> ray_hits(const Vec2& o, const Vec2& d, double max_t) const;

  /// !ray_hits(o, d, max_t).empty(), stopping at the first hit found.
  bool ray_crosses(const Vec2& o, const Vec2& d, double max_t) const;

  /// The nearest point on any polyline within `radius` of p, or polyline = -1.
  PolylineHit nearest(const Vec2& p, double radius) const;

  /// Every polyline point within `radius` of p, one hit per (polyline, segment) touched.
  std::vector<PolylineHit> within(const Vec2& p, double radius) const;

  const std::vector<Polyline2>& lines() const { return lines_; }
  const std::vector<std::vector<double>>& arcs() const { return arcs_; }
  const std::vector<bool>& closed() const { return closed_; }

 private:
  void cell_range(const Vec2& lo, const Vec2& hi, int& i0, int& j0, int& i1, int& j1) const;
  PolylineHit hit_on(const SegmentRef& ref, double u, double t) const;
  /// Marches the ray o + t d, 0 <= t <= max_t, through the grid and calls visit(ref) for the
  /// segments of the cells around it (a segment may be visited more than once); stops and
  /// returns true as soon as visit returns true.
  template <class Visit>
  bool march_ray(const Vec2& o, const Vec2& d, double max_t, Visit&& visit) const;
  Vec2 seg_a(const SegmentRef& r) const;
  Vec2 seg_b(const SegmentRef& r) const;

  std::vector<Polyline2> lines_;
  std::vector<bool> closed_;
  std::vector<std::vector<double>> arcs_;
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<SegmentRef>> cells_;
};

}  // namespace sketchlift::geometry
