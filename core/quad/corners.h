// core/quad/corners.h — corners of a closed boundary: where its direction jumps.
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad {

/// Thesis 3.2.1 "Initial Segmentation" asks for "any robust corner finding technique, such as
/// discontinuities of discrete curvature"; these are the knobs of ours.
struct CornerOptions {
  /// A sample is a corner where the boundary turns by more than this (degrees). 35 sits
  /// between the turn of a coarse smooth curve (a circle turns 7.2 deg per window) and the
  /// 60-120 deg corners of design cycles.
  double angle_threshold_deg = 35;
  /// Half-width of the arc-length window the turn is measured over, as a fraction of the
  /// loop's length. Wide enough to average out sketching noise, narrow enough to separate
  /// corners: two corners closer than this are merged (non-maximum suppression).
  double window = 0.02;
  /// Lower bound of that half-width in median sample spacings of the loop. Ours: a short
  /// loop of a densely sketched network holds only ~10-20 samples, so 2% of its length is
  /// less than one spacing; the turn is then the bare vertex angle and neighbouring samples
  /// of one corner escape the suppression, giving segments shorter than a sample (the
  /// shared car/boat networks; docs/design/networks.md).
  double min_window_spacings = 2;
  /// Window at curve joins, as a fraction of `window` (and at most half of either curve
  /// meeting there): joins are where designers put corners, so they are tested with a tighter
  /// window, win over nearby non-join candidates, and two turning joins suppress each other
  /// only within half of this (so thin cycles keep both corners of a short side).
  double join_window = 0.25;
};

/// The corners found, in loop order.
struct Corners {
  std::vector<int> samples;     ///< indices into the loop's points, increasing
  std::vector<double> turn_deg; ///< turning angle measured at each corner
};

/// Turning angle (degrees, 0..180) at every sample of the closed polyline `loop` (the last
/// point connects back to the first, no repeat): the angle between the chord from the point
/// `window` arc length behind to the sample and the chord from the sample to the point
/// `window` ahead. O(n log n).
std::vector<double> turning_angles(const Polyline3& loop, double window);

/// Corners of the closed polyline `loop`: samples turning by more than the threshold, plus
/// the curve joins in `joins` (sample indices) whose tangents turn by more than it, after
/// non-maximum suppression within the window (joins first, then larger turns, then lower
/// index). The window is options.window x the loop length, at least
/// options.min_window_spacings median sample spacings (but at most a tenth of the
/// loop). Thesis 3.2.1, initial segmentation.
/// Deterministic.
Corners find_corners(const Polyline3& loop, const std::vector<int>& joins,
                     const CornerOptions& options);

}  // namespace sketchlift::quad
