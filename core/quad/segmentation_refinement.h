// core/quad/segmentation_refinement.h — interleaved segmentation and matching (thesis 3.2.1).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/deadline.h"
#include "core/quad/closed_curve.h"
#include "core/quad/matching_cost.h"
#include "core/quad/segmentation.h"
#include "core/quad/stable_matching.h"

namespace sketchlift::quad {

struct RefinementOptions {
  MatchingCostOptions cost;
  StableMatchingOptions matching;
  /// Stop when the average cost falls by less than this factor (thesis 3.2.1).
  double drop = 1.25;
  /// Never refine beyond this many segments (ours: the thesis' cycles stay far below).
  int max_segments = 24;
  /// Segments are never cut shorter than this fraction of the loop's length.
  double min_segment_fraction = 0.02;
  /// Dominant-pair direction updates per evaluated segmentation (thesis: one per iteration).
  int direction_updates = 1;
  /// false: an even segmentation whose poly-chord graph is disconnected is never kept as
  /// the answer; refinement goes on (ours: a connected graph needs no temporary segments,
  /// which the thesis adds only as a fallback, Fig. 3.8).
  bool allow_disconnected = false;
  /// Targeted cuts of segment i consider only this many k (those preferring i most); the
  /// thesis tries all, which is quadratic in the segment count per iteration. Ours.
  int targeted_per_segment = 2;
  /// Called on every cost matrix before it is matched (after matching_costs and after each
  /// direction update). Faces with holes use it to pin the two sides of a bridge to each
  /// other (core/quad/interior_loops.h). Unset: costs as computed. Ours.
  std::function<void(const std::vector<SegmentShape>&, Eigen::MatrixXd&)> adjust_costs;
  /// Refinement also tries the cuts where a concave corner's sides, carried on into the
  /// region, meet the boundary; a corner is concave when its interior angle exceeds
  /// pi + this (radians; 0.35 = 20 deg). Ours: docs/design/quad_matching.md.
  double reflex_margin = 0.35;
  /// Stop at an even, connected segmentation whose every matched cost is below
  /// cost.dominant_cost: all pairs are dominant, none is poor. Without it a regular planar
  /// hexagon (opposite sides, c = 0.087) is halved into 6 patches round a valence-6 vertex
  /// only because halves are closer together (the distance term). Ours, after thesis 3.2.1.
  bool stop_when_all_dominant = true;
};

/// A segmentation with its bridge directions, costs and stable matching.
struct MatchedSegmentation {
  Segmentation segmentation;
  std::vector<SegmentShape> shapes;
  std::vector<Vec3> directions;
  Eigen::MatrixXd cost;
  std::vector<int> partner;   ///< -1: unmatched (odd count, or an unresolved odd party)
  double average = 0;         ///< cost(M, sigma): mean squared matched cost (thesis 3.2.1)
  double worst = 0;           ///< largest matched cost
  int size() const { return segmentation.size(); }
};

/// Shapes, initial bridge directions, costs and stable matching of `seg`, then
/// `direction_updates` rounds of dominant-pair direction updates, each re-matched. An odd
/// party is resolved by splitting each of its (unlocked) segments in two and matching again
/// (thesis 3.2.1, "Stable matching of segment pairs").
MatchedSegmentation match_segmentation(const ClosedCurve& curve, const Segmentation& seg,
                                       double diameter, const RefinementOptions& options = {});

struct Refinement {
  MatchedSegmentation result;  ///< the last even segmentation worth having
  int iterations = 0;          ///< refinement steps taken
  int evaluated = 0;           ///< segmentations matched along the way
};

/// The loop of thesis 3.2.1: from `initial`, repeatedly pick the refinement that lowers the
/// average matching cost most (each unlocked segment halved; then, for every matched
/// segment i and every k that is unmatched or prefers i to its mate, i cut in the length
/// ratios l_j/l_k and l_k/l_j; the cuts continuing the sides of concave corners, each and
/// all at once (cycles without locked segments); when no single cut helps, every segment
/// halved), until an
/// even segmentation no longer drops the average by `drop` or raises the worst match, and
/// roll back to the last even one. Checks `deadline` every evaluation. Deterministic.
Refinement refine_segmentation(const ClosedCurve& curve, const Segmentation& initial,
                               const RefinementOptions& options, const Deadline& deadline);

}  // namespace sketchlift::quad
