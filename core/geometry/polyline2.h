// core/geometry/polyline2.h — arc length, sampling, closest points and intersections of 2D
// polylines in the drawing frame. Every sketch and solver module uses these, none re-implements them.
#pragma once
#include <optional>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::geometry {

/// Cumulative arc length at each vertex (0 at the first); for a closed polyline one more
/// entry, the length including the closing edge. O(n).
std::vector<double> arc_lengths(const Polyline2& line, bool closed = false);

/// Total length (with the closing edge when closed).
double length(const Polyline2& line, bool closed = false);

/// The point at arc length s (clamped to [0, length]; wrapped when closed).
Vec2 point_at(const Polyline2& line, const std::vector<double>& arc, double s, bool closed = false);

/// Unit tangent at arc length s (direction of travel; the edge's direction, central at vertices).
Vec2 tangent_at(const Polyline2& line, const std::vector<double>& arc, double s, bool closed = false);

/// Samples every `spacing` of arc length (the last sample at the end for an open line;
/// evenly spread, never repeating the first, for a closed one). At least 2 samples open, 3 closed.
struct Sampled {
  Polyline2 points;
  std::vector<double> s;        ///< arc length of each sample on the source polyline
  std::vector<Vec2> tangents;   ///< unit tangents
};
Sampled resample(const Polyline2& line, double spacing, bool closed = false);

/// Closest point of `line` to p.
struct ClosestPoint {
  Vec2 point;
  double s = 0.0;        ///< arc length along the line
  double distance = 0.0;
  int segment = 0;       ///< index of the segment (i, i+1), or the closing segment (n-1, 0)
};
ClosestPoint closest_point(const Polyline2& line, const std::vector<double>& arc, const Vec2& p,
                           bool closed = false);

/// Intersection of the ray o + t d (t > 0) with segment [a, b]: t and the segment
/// fraction u in [0, 1], or nullopt. d need not be unit; t is in units of |d|.
struct RayHit {
  double t = 0.0;
  double u = 0.0;
};
std::optional<RayHit> ray_segment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b);

/// Proper or touching intersection of segments [a,b] and [c,d]: fractions along each.
std::optional<std::pair<double, double>> segment_segment(const Vec2& a, const Vec2& b,
                                                         const Vec2& c, const Vec2& d);

/// Signed angle (radians, in (-pi, pi]) that rotates direction a onto direction b:
/// atan2(a x b, a . b). Positive turns from +x towards +y, which on a y-down page is clockwise.
double turning_angle(const Vec2& a, const Vec2& b);

/// Unsigned angle between two directions, in [0, pi].
double angle_between(const Vec2& a, const Vec2& b);

}  // namespace sketchlift::geometry
