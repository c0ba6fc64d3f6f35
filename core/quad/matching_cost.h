// core/quad/matching_cost.h — the cost of pairing two boundary segments (thesis 3.2.1).
#pragma once
#include <Eigen/Core>
#include <array>
#include <functional>
#include <unordered_map>
#include <vector>

#include "core/geometry/polyline_search.h"
#include "core/quad/closed_curve.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct MatchingCostOptions {
  double bridge_weight = 0.8;      ///< w_b, thesis 3.2.1
  double similarity_weight = 0.1;  ///< w_s
  double distance_weight = 0.1;    ///< w_d
  int samples = 50;                ///< arc-length samples per segment for the affine fit
  double sigma = 1.0 / 3.0;        ///< Gaussian fall-off of the shape term (three-sigma rule)
  double influence_length = 1.5;   ///< neighbour m influences i when 1.5 l_m > l_i
  double influence_angle_deg = 135;  ///< ... and the corner between them is <= 135 deg
  double dominant_cost = 0.15;     ///< "dom": pairs below this steer bridge directions
};

/// What the cost needs to know about one segment.
struct SegmentShape {
  Polyline3 samples;   ///< `samples` points equally spaced in arc length, ends included
  Vec3 start, end;     ///< end points
  Vec3 centre;         ///< mean of the samples
  Vec3 chord;          ///< unit direction start -> end (the flow direction f_i)
  Vec3 plane_normal;   ///< unit normal of the best-fit plane of the segment and its neighbours
  Vec3 normal;         ///< n_i: unit, perpendicular to the chord in that plane, pointing inside
  double length = 0;   ///< arc length
  double from = 0, to = 0;  ///< arc-length interval on the loop (identifies the segment)
  /// The samples column by column and in ball runs, for the searches of
  /// core/geometry/polyline_search.h (set by segment_shapes; recomputed when they do not
  /// match `samples`).
  geometry::PointColumns columns;
  geometry::BallRuns runs;
};

/// Memo of the direction-independent part of c_ij (similarity and distance terms) keyed by
/// the two segments' arc intervals; refinement re-evaluates the same pairs many times.
/// Bridge curvatures are memoised too, keyed by both intervals and both directions, and so
/// is each of their two one-way deviations, keyed by its own segment's interval and
/// direction and the other segment's interval (a pair whose one direction changed reuses
/// the other half).
struct PairTermCache {
  /// Hash of the keys' values (0 and -0 alike, as == has them).
  struct KeyHash {
    template <size_t N>
    size_t operator()(const std::array<double, N>& key) const noexcept {
      size_t h = 0;
      for (double v : key) h = h * 1000003u ^ std::hash<double>{}(v == 0 ? 0.0 : v);
      return h;
    }
  };
  std::unordered_map<std::array<double, 4>, double, KeyHash> rest;
  std::unordered_map<std::array<double, 10>, double, KeyHash> bridge;
  std::unordered_map<std::array<double, 7>, double, KeyHash> one_way;
  /// Segment shapes without their planes, keyed by the segment's interval, and the
  /// best-fit plane normals, keyed by the intervals of the segment, its next and its
  /// previous neighbour (segment_shapes with a cache; loops of 3 or more segments).
  std::unordered_map<std::array<double, 2>, SegmentShape, KeyHash> shape;
  std::unordered_map<std::array<double, 6>, Vec3, KeyHash> plane;
};

/// Shapes of every segment. The loop runs counter-clockwise about its vector-area normal,
/// which orients the local planes (thesis 3.2.1, "Bridge directions"). O(n samples).
/// `cache` (one per curve and options) serves the shapes and planes of segments seen before.
std::vector<SegmentShape> segment_shapes(const ClosedCurve& curve, const Segmentation& seg,
                                         const MatchingCostOptions& options = {},
                                         PairTermCache* cache = nullptr);

/// Angle (radians, 0..2pi) inside the region at the corner where segment `a` ends and the
/// next segment `b` starts: pi for a straight continuation, < pi convex, > pi reflex.
double interior_angle(const SegmentShape& a, const SegmentShape& b);

/// Initial bridge directions t_i (thesis 3.2.1, Fig. 3.7 a-c): the average flow direction of
/// the influential neighbours (1.5 l_m > l_i and corner <= 135 deg), each taken from the
/// shared corner away from i, or n_i when none qualifies.
std::vector<Vec3> initial_bridge_directions(const std::vector<SegmentShape>& shapes,
                                            const MatchingCostOptions& options = {});

/// One per-iteration update through dominant pairs (c_ij < dom; thesis 3.2.1, Fig. 3.7 d):
/// dominant partners share their averaged direction (t_j = -t_i); a segment with a dominant
/// neighbour m (the cheaper one if two) is set orthogonal to t_m in its plane when their
/// corner is below 135 deg, or to t_m when the corner is 135-225 deg (nearly straight).
std::vector<Vec3> update_bridge_directions(const std::vector<SegmentShape>& shapes,
                                           const std::vector<Vec3>& directions,
                                           const std::vector<int>& partner,
                                           const Eigen::MatrixXd& cost,
                                           const MatchingCostOptions& options = {});

/// Bridge curvature b_ij = max(a_i->j, a_j->i), a_i->j the mean over samples p of i of the
/// smallest angle between t_i and x - p over samples x of j (radians).
double bridge_curvature(const SegmentShape& i, const Vec3& ti, const SegmentShape& j,
                        const Vec3& tj);

/// Similarity s_ij = 0.5 |l_i - l_j| + 0.5 (1 - exp(-L_ij^2 / sigma^2)), lengths and the
/// closest-point distance L_ij after the least-squares affine fit of i onto j normalised by
/// `diameter`; L is symmetrised as the mean of both directions.
double segment_similarity(const SegmentShape& i, const SegmentShape& j, double diameter,
                          const MatchingCostOptions& options = {});

/// The symmetric n-by-n matrix c_ij = w_b b_ij + w_s s_ij + w_d d_ij (d: distance of the
/// centres over the diameter). Diagonal 0. O(n^2 samples^2).
Eigen::MatrixXd matching_costs(const std::vector<SegmentShape>& shapes,
                               const std::vector<Vec3>& directions, double diameter,
                               const MatchingCostOptions& options = {},
                               PairTermCache* cache = nullptr);

}  // namespace sketchlift::quad
