// core/quad/cycle_boundary.h — one cycle of curves as a single closed boundary polyline.
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/quad/curve_network.h"

namespace sketchlift::quad {

struct CycleBoundaryOptions {
  /// Consecutive curves must meet end to end within this distance (absolute, same units as
  /// the points). quadrangulate() passes join_tolerance * bounding-box diagonal.
  double join_tolerance = 0;
};

/// A cycle walked as one closed polyline, every sample remembering where it came from.
/// The loop is closed implicitly: the last sample connects back to the first (no repeat).
struct CycleBoundary {
  Polyline3 points;
  std::vector<int> step;         ///< step[k]: index into the cycle of the curve sample k is on
  std::vector<int> curve;        ///< curve[k]: index into CurveNetwork::curves
  std::vector<int> curve_point;  ///< curve_point[k]: index of sample k in that curve's points
  std::vector<int> step_start;   ///< step_start[s]: first sample of cycle step s (a curve join)
  std::vector<double> arc;       ///< arc[k]: arc length from sample 0 to sample k along the loop
  double length = 0;             ///< total arc length of the closed loop
};

/// Walks `network.cycles[cycle_index]` and concatenates its curves (reversed ones backwards),
/// dropping each curve's last point, which is the next curve's first within the tolerance.
/// Throws InvalidInput at "/cycles/<i>" (empty cycle), "/cycles/<i>/<k>" (unknown curve, or
/// curve k does not start where curve k-1 ends: the message gives the gap), or when the loop
/// has zero length. Curves themselves are validated by validate_curves().
CycleBoundary cycle_boundary(const CurveNetwork& network, int cycle_index,
                             const CycleBoundaryOptions& options);

/// Checks every curve: >= 2 points ("/curves/<c>/points"), finite coordinates
/// ("/curves/<c>/points/<p>"), non-zero length ("/curves/<c>"). Returns the bounding-box
/// diagonal of all curve points; throws InvalidInput("/curves", ...) when it is zero or
/// there are no curves.
double validate_curves(const CurveNetwork& network);

/// True when every step of the closed loop `points` is walked again the other way (the
/// same two points, reversed): a curve drawn out and back bounds no surface. A tube's seam
/// walked both ways is a few steps of many, so a band still counts. Exact comparison: run it
/// before any resampling.
bool walks_back_along_itself(const Polyline3& points);

}  // namespace sketchlift::quad
