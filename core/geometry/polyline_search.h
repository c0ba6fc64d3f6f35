// core/geometry/polyline_search.h — exact searches over a polyline's points: the closest
// segment (pruned by bounding balls of runs of segments) and the best-aligned direction
// (vectorised). Each returns the brute-force loop's number to the last bit.
#pragma once
#include <algorithm>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::geometry {

/// Runs of consecutive segments of a polyline, each under a bounding ball. Run r holds the
/// points begin(r) .. end(r) inclusive (neighbouring runs share their end point), so the
/// ball of a run holds every segment between them.
struct BallRuns {
  int run = 8;                  ///< segments per run (the last run may have fewer)
  int points = 0;               ///< points of the polyline
  std::vector<Vec3> centre;     ///< centre of the run's bounding box
  std::vector<double> radius;   ///< largest distance from the centre to a point of the run

  int size() const { return static_cast<int>(centre.size()); }
  int begin(int r) const { return r * run; }
  int end(int r) const { return std::min((r + 1) * run, points - 1); }
};

/// The runs of `points` with `run` segments each (run >= 1). O(n).
BallRuns ball_runs(const Polyline3& points, int run = 8);

/// Squared distance from `p` to the segment a-b (the closest point clamped to the segment;
/// a point segment is its end point).
[[gnu::always_inline]] inline double segment_distance_squared(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

/// Squared distance from `p` to the polyline `line` (infinity with fewer than two points):
/// the same number as the smallest segment_distance_squared over all segments; runs whose
/// ball is farther than the best segment so far are skipped. `hint` (in/out) is the segment
/// tried first and becomes the closest one, so a walk along nearby points stays O(runs).
double polyline_distance_squared(const Vec3& p, const Polyline3& line, const BallRuns& runs, int& hint);

/// The points of a polyline coordinate by coordinate, padded with NaN to a multiple of 4,
/// for best_alignment.
struct PointColumns {
  int points = 0;
  std::vector<double> x, y, z;
};

PointColumns point_columns(const Polyline3& points);

/// polyline_distance_squared with `columns` = point_columns(line): the same number and the
/// same hint, the segments of a run measured four at a time with AVX where the CPU has it
/// (segment_distance_squared's IEEE operations in its order; no fused multiply-add).
double polyline_distance_squared(const Vec3& p, const Polyline3& line, const PointColumns& columns,
                                 const BallRuns& runs, int& hint);

/// The largest t.(x - p) / |x - p| over the points x with |x - p| > eps, or -2 when there is
/// none: the number of the scalar loop (`d = x - p; nd = d.norm(); best = max(best,
/// t.dot(d) / nd)`), evaluated four points at a time with AVX where the CPU has it (the same
/// IEEE operations in the same order; no fused multiply-add). O(n).
double best_alignment(const Vec3& p, const Vec3& t, const PointColumns& points, double eps);

}  // namespace sketchlift::geometry
