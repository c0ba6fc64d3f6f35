// core/quad/closed_curve.h — a closed polyline parametrised by arc length.
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad {

/// A closed loop (the last point connects back to the first, no repeat) with its arc-length
/// table: arc[k] is the length from point 0 to point k, arc[n] the total length.
struct ClosedCurve {
  Polyline3 points;
  std::vector<double> arc;

  double length() const { return arc.empty() ? 0 : arc.back(); }
  int size() const { return static_cast<int>(points.size()); }
  /// Wraps s into [0, length()).
  double wrap(double s) const;
  /// Point at arc length s (taken modulo the length). O(log n).
  Vec3 at(double s) const;
  /// `count` >= 2 points equally spaced in arc length from s0 to s1 (s1 > s0; s1 - s0 may
  /// be the whole length). O(count log n).
  Polyline3 sample(double s0, double s1, int count) const;
  /// The loop from s0 to s1 (s1 > s0): both end points plus every input point strictly
  /// inside, so the piece lies exactly on the input. O(n).
  Polyline3 piece(double s0, double s1) const;
  /// Arc-length positions of the points returned by piece(s0, s1), unwrapped (s0..s1).
  std::vector<double> piece_params(double s0, double s1) const;
  /// Largest distance between two points of the loop (its "diameter", thesis 3.2.1). O(n^2)
  /// on at most 400 arc-length samples.
  double diameter() const;
  /// Unit vector-area normal (sum of p_k x p_k+1): the loop runs counter-clockwise about it.
  Vec3 area_normal() const;
};

/// Builds the arc-length table; drops repeated consecutive points and a repeated closing
/// point. Throws InvalidInput("/cycles", ...) when fewer than 3 distinct points remain.
ClosedCurve make_closed_curve(const Polyline3& loop);

}  // namespace sketchlift::quad
