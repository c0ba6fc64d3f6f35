// core/gesture/solution_space.h — the discrete potential locations of every embedded joint
// (thesis 5.5.1): circles tangent to the contour samples on both sides, one radius along
// the normal, consolidated near curvature extrema, plus a regular grid for occluded joints.
#pragma once
#include <vector>

#include "core/gesture/embedding_costs.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/gesture/joint_radii.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

struct SolutionSpaceOptions {
  /// Radii tried per joint: from the PCA minimum to maximum in steps of epsilon (5.5),
  /// at most this many. Ours (the cap).
  int max_radii = 3;
  /// Tangent locations kept per joint, best unary cost first, after consolidation: the
  /// bound that keeps the dynamic program O(K^3) per bone. Ours: with 64 the true locations
  /// of joints whose circles match little (shoulders, hips, elbows, knees against the
  /// torso) fall below the cap (docs/design/gesture.md).
  int max_contour_candidates = 128;
  /// Grid locations per joint: the epsilon grid of 5.5.1, coarsened until at most this many.
  int max_grid_candidates = 40;
  /// Consolidation (5.5.1): of two tangent locations closer than this * epsilon on the same
  /// contour and side, the one whose sample lies nearer a curvature extremum is kept
  /// (cost decides first). Ours (the thesis compares aligned sets).
  double consolidate_fraction = 2.0;
  /// A tangent location from which more than this many of `enclosure_rays` rays reach the
  /// drawing's bounding box without crossing a stroke lies outside the drawn figure and is
  /// dropped before the cap; negative keeps every location. Ours: 5.5.3 expects bones
  /// inside the body parts they anchor, so their joints lie inside the figure; a location
  /// on the outer side of a silhouette only takes a place under max_contour_candidates.
  int max_escaping_rays = 2;
  int enclosure_rays = 16;
};

/// Number of the `rays` evenly spaced rays from `p` that leave the drawing's bounding box
/// (extended by epsilon) without crossing any stroke.
int escaping_rays(const CostContext& costs, const Vec2& p, int rays);

/// Potential locations of one embedded joint; tangent ones first, then the grid.
struct NodeCandidates {
  std::vector<Candidate> list;
  int grid_begin = 0;  ///< index of the first grid location
};

/// Per skeleton node: its candidates. `radii_px[node]` is the joint's radius range in
/// drawing units. Checks `deadline` per joint. O(nodes * samples * radii * N).
std::vector<NodeCandidates> solution_space(const CostContext& costs,
                                           const GestureSkeleton& skeleton,
                                           const std::vector<JointRadius>& radii_px,
                                           const SolutionSpaceOptions& options = {},
                                           const Deadline* deadline = nullptr);

}  // namespace sketchlift::gesture
