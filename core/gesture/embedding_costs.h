// core/gesture/embedding_costs.h — the costs of placing joints on a drawing (thesis 5.5.2
// unary circle-contour alignment, 5.5.3 bone and joint-triplet compatibility, eq. 5.1–5.4).
#pragma once
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/geometry/types.h"
#include "core/gesture/contour_samples.h"
#include "core/sketch/drawing.h"

namespace sketchlift::gesture {

struct CostOptions {
  double alpha_degrees = 15.0;     ///< alpha, eq. 5.1 (thesis 5.5.2)
  int circle_samples = 32;         ///< N, samples on a joint's circle. Ours.
  double terminal_fraction = 0.15; ///< terminals need 15% of their circle matched (5.5.2)
  double sigma_fraction = 0.04;    ///< sigma = 4% of the bbox diagonal (5.5.3 conformity, lengths)
  double consistency_weight = 0.9; ///< W_c, eq. 5.3
  /// true: a bone's contours (5.5.3 "Bone Contours") come from the matched samples of its
  /// end-joints (Candidate::aligned plus the originating sample): C_c is 0 when some pair of
  /// matched samples, one per end-joint, lies on one chain, and C_cf is the lowest over the
  /// trimmed same-stroke segments (the pair closest along the stroke). false: the
  /// originating samples alone decide both.
  bool matched_contours = false;
  /// true: without matched_contours, C_c's "same contour" test (5.5.3) passes when some
  /// matched sample of each end-joint (Candidate::chains) lies on one chain, not only the
  /// two originating samples. Ours (the thesis' bone contours come from the matched
  /// samples; its C_c from the originating ones).
  bool matched_chains = true;
  /// With matched_contours, C_c's crossing test: false, the bone's 2D segment against its
  /// own contour segments (thesis 5.5.3: "intersects any of its associated contour
  /// segments"); true, against every stroke (a bone passing under an occluding outline
  /// or across the outline where a limb meets the torso pays too).
  bool cross_any_stroke = false;
  /// With matched_contours: trimmed segments shorter than this many epsilon are too short
  /// to orient a bone (orientation_violated). Ours.
  double orientation_min_arc = 2.0;
  /// true: E(i, j) = [1 - (1 - C_cf)(1 - W_c C_c)] + C_l, the length preference added to the
  /// contour terms; false: eq. 5.3's product, where a bone whose end-joints share no
  /// contour costs 1 whatever its drawn length. Ours: on drawings whose contours break at
  /// every visibility change most bones share none, and the product let the skeleton
  /// collapse; the sum keeps the length preference in force.
  bool additive_length = true;
  /// With additive_length, C_l = min(cap, (l' - l)^2 / 2 s^2): when stretched s = sigma / 3
  /// and cap = stretch_cap (thesis eq. 5.2 saturates at 1: stretch comes from artist error
  /// and from the epsilon-discrete locations, which are up to 2-4% of the height off);
  /// when foreshortened s = foreshortening_sigma * sigma and cap = max_length_cost (ours:
  /// a C_l of at most 1 ties a collapsed bone with a correct bone that shares no contour).
  double foreshortening_sigma = 2.0;
  /// Weight of the upright prior: a bone drawn pointing up where its bind bone points down
  /// (or the reverse) pays upright_weight * |cos| of the reversal times the bind bone's
  /// vertical share. Ours: drawings are upright, and nothing else in eq. 5.4 tells a spine
  /// from a leg at the root, whose sibling triplets the exact DP does not score.
  double upright_weight = 1.0;
  double max_length_cost = 9.0;
  double stretch_cap = 1.0;
  double angle_sigma_shared = M_PI / 3;  ///< sigma_a when the three joints share a contour (5.5.3)
  double angle_sigma_other = M_PI / 6;   ///< sigma_a otherwise
};

/// One potential location of one joint (thesis 5.5.1).
struct Candidate {
  Vec2 position = Vec2::Zero();
  double radius = 0.0;      ///< drawing units
  int sample = -1;          ///< originating contour sample, -1 for a grid location
  int side = 0;             ///< +1 left / -1 right of the sample's oriented contour, 0 grid
  int contour = -1;         ///< bridged contour of the originating sample, -1 grid
  int chain = -1;           ///< chain of the originating sample (ContourSample::chain), -1 grid
  double unary = 1.0;       ///< C(i, P), eq. 5.1 (1 for grid locations)
  std::vector<int> aligned; ///< contour samples aligned with the circle (the set S of 5.5.2)
  /// Chains of the matched samples (aligned plus the originating one), sorted, unique:
  /// set by set_matched_chains.
  std::vector<int> chains;
};

/// Fills c.chains from c.aligned and c.sample.
void set_matched_chains(const ContourSamples& samples, Candidate& c);

/// Everything the costs read from the drawing.
struct CostContext {
  const Drawing* drawing = nullptr;
  const ContourSamples* samples = nullptr;
  const geometry::PointGrid2* sample_grid = nullptr;  ///< over samples->points
  const geometry::SegmentIndex2* strokes = nullptr;   ///< over the drawing's strokes
  CostOptions options;
  double sigma() const { return options.sigma_fraction * samples->diagonal; }
};

/// Eq. 5.1: the fraction of the circle (centre, r) whose samples s_c have a contour sample s
/// closer than min(epsilon, r/2) with |angle(s_c - centre, n_s)| < alpha (normals compared
/// as lines). cost = 1 - fraction; for a terminal below terminal_fraction the cost is 1.
/// `aligned` receives the matched contour samples (sorted, unique).
double circle_alignment(const CostContext& c, const Vec2& centre, double r, bool terminal,
                        std::vector<int>* aligned = nullptr);

/// True when the bone's end-joints lie on opposite sides of a contour they share (5.5.3
/// "Consistency": prohibited), judged at their originating samples (the rule without
/// CostOptions::matched_contours).
bool orientation_violated(const Candidate& a, const Candidate& b);

/// E(i, j) of eq. 5.3 for a bone of drawn length `length` (bone length * camera scale):
/// 1 - (1 - C_l)(1 - C_cf)(1 - W_c C_c). +infinity when the orientation constraint fails
/// (orientation_violated; with matched_contours its matched-sample form).
///  - C_l (eq. 5.2): 1 - exp(-(l' - l)^2 / 2 s^2), s = sigma when foreshortened (l' < l),
///    sigma / 3 when stretched.
///  - C_cf: conformity of the contour between the originating samples when they lie on one
///    stroke, 1 - exp(-(L_c - L)^2 / 2 sigma^2) (arc length vs chord); 0 across a bridge
///    (the bridge is straight); 1 without a shared contour.
///  - C_c: 1 when the bone crosses a stroke or its end-joints share no contour (with
///    CostOptions::matched_chains: no chain holds a matched sample of each).
/// With CostOptions::matched_contours "shared contour" and the conformity segment come from
/// the matched samples (bone_contour); otherwise from the two originating samples.
double bone_cost(const CostContext& c, const Candidate& a, const Candidate& b, double length);

/// The contours a bone's end-joints share through their matched samples (5.5.3 "Bone
/// Contours"; the matched set of a location is Candidate::aligned plus its originating
/// sample). `chained`: some pair of matched samples, one per end-joint, lies on one chain.
/// `excess`: over the strokes holding matched samples of both, the least arc - chord of the
/// trimmed segment (the pair closest along the stroke); +infinity when no stroke is shared.
struct BoneContour {
  bool chained = false;
  double excess = std::numeric_limits<double>::infinity();
  /// The trimmed same-stroke segments: stroke, arc interval [lo, hi], and whether the
  /// segment is the closed stroke's wrap-around part (outside [lo, hi]).
  struct Segment {
    int stroke = -1;
    double lo = 0.0, hi = 0.0;
    bool wraps = false;
    int end_a = -1, end_b = -1;  ///< the trimming samples: a's and b's
    double arc = 0.0;            ///< arc length between them
  };
  std::vector<Segment> segments;
};
BoneContour bone_contour(const ContourSamples& samples, const Candidate& a, const Candidate& b);

/// The orientation constraint of 5.5.3 on the bone's own contour: true when, at the ends of
/// one of the trimmed segments of `contour` (the samples closest along the stroke) at least
/// CostOptions::orientation_min_arc * epsilon long, the two end-joints lie on opposite sides
/// of the stroke; for end-joints originating on different strokes of one bridged contour,
/// when their originating sides differ (bridges orient the sides, orientation_violated).
/// Circles touching one short stretch of a stroke from opposite sides are a bone crossing
/// an occluding outline (the neck under the chin), which C_c penalises instead
/// (crosses_own_contour).
bool orientation_violated(const CostContext& c, const Candidate& a, const Candidate& b,
                          const BoneContour& contour);
/// True when a trimmed segment of `contour` shorter than orientation_min_arc * epsilon has
/// the end-joints on opposite sides.
bool crosses_own_contour(const CostContext& c, const Candidate& a, const Candidate& b,
                         const BoneContour& contour);

/// The parts of bone_cost, for diagnostics: C_l, C_cf, C_c and their combination E(i, j).
struct BoneTerms {
  double length = 0.0;       ///< C_l
  double conformity = 0.0;   ///< C_cf
  double consistency = 0.0;  ///< C_c (0 or 1)
  double total = 0.0;        ///< E(i, j) = bone_cost; +infinity when orientation_violated
};
BoneTerms bone_terms(const CostContext& c, const Candidate& a, const Candidate& b, double length);

/// The upright prior of CostOptions::upright_weight for the bone a -> b whose bind vector's
/// vertical share (model up, unit bone) is `bind_up` in [-1, 1].
double upright_cost(const CostOptions& o, const Candidate& a, const Candidate& b, double bind_up);

/// C_n of 5.5.3: 1 - exp(-(gamma - gamma')^2 / 2 sigma_a^2) for the 2D angle gamma at
/// `centre` between the bones to `a` and `b`, and the bind angle gamma'.
inline double angle_cost(double gamma, double bind_gamma, bool shared_contour,
                         const CostOptions& o) {
  const double s = shared_contour ? o.angle_sigma_shared : o.angle_sigma_other;
  const double d = gamma - bind_gamma;
  return 1.0 - std::exp(-d * d / (2 * s * s));
}

/// Unsigned angle in [0, pi] between the directions a - centre and b - centre (0 when degenerate).
double angle_at(const Vec2& centre, const Vec2& a, const Vec2& b);

}  // namespace sketchlift::gesture
