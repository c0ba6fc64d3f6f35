// core/quad/segmentation.h — initial segmentation of a closed curve (thesis 3.2.1).
#pragma once
#include <vector>

#include "core/quad/closed_curve.h"
#include "core/quad/corners.h"

namespace sketchlift::quad {

/// A closed curve cut into segments. Segment k runs from breaks[k] to breaks[k+1] (the last
/// one to breaks[0] + length), arc-length positions increasing in [0, length).
struct Segmentation {
  std::vector<double> breaks;
  /// Per segment: never refined (temporary segments that split a cycle, thesis 3.2.2).
  std::vector<char> locked;

  int size() const { return static_cast<int>(breaks.size()); }
  double start(int k) const { return breaks[static_cast<size_t>(k)]; }
  /// Unwrapped end of segment k (> start(k)).
  double end(int k, double length) const;
  double length_of(int k, double length) const { return end(k, length) - start(k); }
};

struct SegmentationOptions {
  /// Corner finding (discrete-curvature discontinuities, thesis 3.2.1 / [87]); shared with
  /// the four-corner path (core/quad/corners.h).
  CornerOptions corners;
  /// A segment is "near linear" (thesis 3.2.1, technique of [88]) while its largest
  /// distance (in the loop's best-fit plane) from the chord between its end points stays below this fraction of the
  /// chord's length; otherwise it is split at the farthest point. 0.25 keeps a quarter of
  /// a circle (0.207) whole and splits a third of one (0.289). Ours.
  double max_chord_deviation = 0.25;
  /// Segments are never made shorter than this fraction of the loop's length.
  double min_segment_fraction = 0.02;
};

/// Initial segmentation (thesis 3.2.1): corners where the discrete curvature jumps (curve
/// joins in `joins`, sample indices into curve.points, are tested with a tighter window),
/// then segments split until each is near its end-to-end chord. A loop without corners
/// gets its first corner at its curvature maximum and its second half-way round in arc
/// length (thesis 3.4, "Failure cases"). Deterministic; O(n log n) per split.
Segmentation initial_segmentation(const ClosedCurve& curve, const std::vector<int>& joins,
                                  const SegmentationOptions& options = {});

/// How far the loop piece between arc positions s0 < s1 (unwrapped) is from straight: its
/// largest distance from the chord s0-s1, measured in the plane with normal `normal`, over
/// the chord's length (`ratio`, 1e300 for a degenerate chord), and the arc position in
/// (s0, s1) where it is reached (`at`). Input points and 15 even steps are tested. The
/// near-linear test of SegmentationOptions::max_chord_deviation.
struct ChordDeviation {
  double at = 0;
  double ratio = 0;
};
ChordDeviation chord_deviation(const ClosedCurve& curve, const Vec3& normal, double s0, double s1);

/// The segmentation with segment k cut at arc length `at` (strictly inside it); the two
/// halves inherit k's lock flag. Segment indices after k shift by one.
Segmentation split_segment(const Segmentation& s, int k, double at, double length);

}  // namespace sketchlift::quad
