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
};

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
/// "Consistency": prohibited).
bool orientation_violated(const Candidate& a, const Candidate& b);

/// E(i, j) of eq. 5.3 for a bone of drawn length `length` (bone length * camera scale):
/// 1 - (1 - C_l)(1 - C_cf)(1 - W_c C_c). +infinity when orientation_violated.
///  - C_l (eq. 5.2): 1 - exp(-(l' - l)^2 / 2 s^2), s = sigma when foreshortened (l' < l),
///    sigma / 3 when stretched.
///  - C_cf: conformity of the contour between the originating samples when they lie on one
///    stroke, 1 - exp(-(L_c - L)^2 / 2 sigma^2) (arc length vs chord); 0 across a bridge
///    (the bridge is straight); 1 without a shared contour.
///  - C_c: 1 when the bone crosses a stroke or the two originating contours differ.
double bone_cost(const CostContext& c, const Candidate& a, const Candidate& b, double length);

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
