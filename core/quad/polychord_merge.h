// core/quad/polychord_merge.h — merging of smooth adjacent poly-chords (thesis 3.2.2).
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/quad/closed_curve.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct PolychordMergeOptions {
  bool enabled = true;
  /// A join between two consecutive segments is smooth when the loop's tangent turns there
  /// by less than this (degrees). The thesis gives no number. Ours: well below the 35 deg of
  /// the corner finder (CornerOptions::angle_threshold_deg), so a kink it barely misses is
  /// still kept, and above the 7.2 deg a circle turns over the measuring window.
  double max_turn_deg = 20;
  /// Half-width of the window the turn is measured over, as a fraction of the loop's
  /// length (the corner finder's window), and at most half of either segment. Ours.
  double window = 0.02;
  /// A merged segment must stay near linear like every initial segment (thesis 3.2.1,
  /// SegmentationOptions::max_chord_deviation): its largest distance from its chord in the
  /// loop's plane at most this fraction of the chord. Keeps two halves of a half circle apart.
  double max_chord_deviation = 0.25;
};

/// The segmentation and matching after merging.
struct PolychordMerge {
  Segmentation segmentation;
  std::vector<int> partner;     ///< perfect matching of the merged segments
  std::vector<int> segment_of;  ///< per input segment: the merged segment containing it
  int merges = 0;               ///< chord pairs merged (each removes two segments)
};

/// Merges adjacent poly-chords (i, j) and (i+1, j-1) of the perfect matching `partner` of
/// `seg` (thesis 3.2.2: "when the transition between the consecutive segments is smooth"):
/// segments i, i+1 become one segment and j-1, j another, matched to each other, when both
/// joins i|i+1 and j-1|j are smooth, none of the four segments is locked, neither join lies
/// on a point of `corners` (within 1e-9 of the loop's length; the caller's real corners) and
/// both merged segments stay near linear. Smoothest candidate first (the larger of its two
/// turns; ties by lower i), repeated until none is left. The two chords cross exactly the
/// same chords, so the crossing graph stays connected. Deterministic; O(n^2) per merge.
PolychordMerge merge_smooth_polychords(const ClosedCurve& curve, const Segmentation& seg,
                                       const std::vector<int>& partner,
                                       const std::vector<Vec3>& corners,
                                       const PolychordMergeOptions& options = {});

}  // namespace sketchlift::quad
