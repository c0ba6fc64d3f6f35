// core/quad/interior_vertices.h — geometry of the interior of a quad layout (thesis 3.2.2).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/deadline.h"
#include "core/geometry/types.h"
#include "core/quad/polychord_layout.h"

namespace sketchlift::quad {

struct InteriorVertexOptions {
  int max_iterations = 500;   ///< fixed-point sweeps of eq. 3.1 (ours)
  double tolerance = 1e-10;   ///< stop when no vertex moves more than this times the size
  /// Put interior vertices and curves on the quadric the boundary lies on, when it lies on
  /// exactly one (ours, beyond the thesis: docs/design/quad_interior_geometry.md).
  bool follow_boundary_quadric = true;
  /// The boundary lies on a quadric when no boundary sample is farther from it than this
  /// times the boundary's radius (ours: far below the sagitta of any surface worth
  /// following, far above the rounding of samples taken on one).
  double quadric_tolerance = 1e-4;
  /// ... and on only one when every quadric that fits nearly as well is within this many
  /// radii of it: residual / runner_up (BoundaryQuadric) at most this (ours; planar curves
  /// lie on many quadrics, runner_up ~ residual ~ 0).
  double quadric_uncertainty = 0.01;
  /// A point whose nearest quadric point is farther than this times the boundary's radius
  /// is not near the boundary's surface: the quadric is then not used (ours; a cap's
  /// height over its boundary's plane stays below its radius up to a hemisphere).
  double quadric_max_move = 1.0;
  /// Sketched boundaries (ours): a least-squares quadric is also used when its RMS
  /// distance from the samples is at most this fraction of their RMS distance from their
  /// best-fit plane (it explains the boundary's curvature up to noise), ...
  double quadric_noise_ratio = 0.1;
  /// ... no sample is farther from it than this many radii, ...
  double quadric_noise_tolerance = 0.02;
  /// ... and the best quadric orthogonal to it is much farther (RMS ratio at most this).
  double quadric_noise_uncertainty = 0.1;
  /// Gradient-weighted refits of the least-squares quadric (ours; 0: the algebraic fit).
  int quadric_reweightings = 4;
  /// An approximate fit is used only when it moves some interior point more than this
  /// many times its largest boundary residual (ours: a smaller correction is within noise).
  double quadric_noise_significance = 3.0;
  /// ... and when the coarse layout's min scaled Jacobian keeps at least this fraction of
  /// the thesis' (ours: a fit that only approximates the boundary must not trade the
  /// layout's shape for height).
  double quadric_noise_quality = 0.5;
};

/// Positions of all layout vertices: the first `layout.segments` are `boundary` (the
/// corners), interior ones solve eq. 3.1 globally,
///   G = sum_i (E_i + E_{i+1} - C_i) / a_i  /  sum_i 1 / a_i,   a_i = |E_i - C_i| |C_i - E_{i+1}|,
/// over the quads around G (E: neighbours along edges, C: the diagonal corner), by
/// fixed-point iteration from a uniform (Tutte) placement. Thesis 3.2.2 after Nasri et al.
std::vector<Vec3> interior_vertex_positions(const PolychordLayout& layout,
                                            const std::vector<Vec3>& boundary,
                                            const InteriorVertexOptions& options,
                                            const Deadline& deadline);

/// One polyline per layout edge, walking edge.from -> edge.to. Boundary edges are
/// `segment_curves[edge.segment]` (corner k -> k+1). Each interior edge is the u-isoline of
/// the discrete Coons patch spanned by the chain of quads of its poly-chord: the two end
/// segments, and as rails the chains of sides next to the chord in the straight-line network
/// through `vertices`. The isoline runs from u_L to u_R, the edge ends' arc-length fractions
/// along the two rails (distance-based weighting, thesis Fig. 3.11). `samples` >= 2 points.
std::vector<Polyline3> interior_edge_curves(const PolychordLayout& layout,
                                            const std::vector<Vec3>& vertices,
                                            const std::vector<Polyline3>& segment_curves,
                                            int samples);

/// The quadric Q(x) = 0 that closed boundary curves lie on, Q(x) = q^T m(y) with
/// y = (x - centre) / radius and m(y) = (y1^2, y2^2, y3^2, y1 y2, y1 y3, y2 y3, y1, y2, y3, 1).
/// Spheres, cylinders, cones, hyperbolic paraboloids (bilinear patches, saddles) and other
/// quadrics are reproduced exactly.
struct BoundaryQuadric {
  bool found = false;        ///< the samples lie on, or up to noise near, one quadric only
  Eigen::Matrix<double, 10, 1> q = Eigen::Matrix<double, 10, 1>::Zero();
  Vec3 centre = Vec3::Zero();
  double radius = 1;         ///< largest distance of a sample from `centre`
  double residual = 0;       ///< largest first-order distance |Q| / |grad Q| of a sample, / radius
  double runner_up = 0;      ///< the same for the best quadric orthogonal to q
  double rms = 0;            ///< root mean square first-order distance of the samples, / radius
  double runner_up_rms = 0;  ///< the same for the best quadric orthogonal to q
  double plane_rms = 0;      ///< RMS distance of the samples from their best-fit plane, / radius
  bool exact = false;        ///< found by the exact test (quadric_tolerance, quadric_uncertainty)
  double value(const Vec3& x) const;
  Vec3 gradient(const Vec3& x) const;  ///< of Q in y coordinates
};

/// Algebraic least-squares quadric through all samples of `curves` (the smallest right
/// singular vector of the samples' monomial matrix). Found exactly when it passes
/// `quadric_tolerance` / `quadric_uncertainty`; otherwise refitted with gradient weights
/// (`quadric_reweightings`), among all quadrics and then among spheres, and found
/// approximately when a refit passes `quadric_noise_ratio`, `quadric_noise_tolerance` and
/// `quadric_noise_uncertainty` (sketched boundaries; the fields then describe that refit,
/// runner-up within its family). Ours, beyond thesis 3.2.2.
BoundaryQuadric boundary_quadric(const std::vector<Polyline3>& curves, const InteriorVertexOptions& options);

/// The point of the quadric reached from p by Newton steps along grad Q (a first-order
/// closest point), or nullopt when they do not converge within `max_move` x radius of p.
std::optional<Vec3> project_to_quadric(const BoundaryQuadric& quadric, const Vec3& p, double max_move);

/// Interior vertices and curves of a layout together.
struct InteriorGeometry {
  std::vector<Vec3> vertices;     ///< corners first, then interior vertices
  std::vector<Polyline3> curves;  ///< one per layout edge, from -> to
  bool on_quadric = false;        ///< interior vertices and curves lie on the boundary's quadric
};

/// The layout's interior geometry (thesis 3.2.2): `vertices` (the corners and eq. 3.1's
/// interior vertices, interior_vertex_positions) and the Coons u-isolines through them
/// (interior_edge_curves). When the boundary curves lie on one quadric
/// (boundary_quadric), each interior vertex is first moved onto it (project_to_quadric:
/// eq. 3.1 keeps its place along the surface, the quadric gives its height), the
/// isolines are built through the moved vertices and their samples are moved onto it too.
/// Any point that does not reach the quadric, or a coarse quad whose scaled Jacobian drops
/// to <= 0 where it was > 0, keeps the thesis geometry for the whole layout. An
/// approximate (noisy) fit is also refused when it moves no point more than
/// `quadric_noise_significance` residuals or the coarse min scaled Jacobian falls below
/// `quadric_noise_quality` of the thesis'; curves then take their corners' offsets from the
/// quadric, fading along them. Planar boundaries lie on many quadrics, so their geometry
/// is exactly the thesis'.
InteriorGeometry interior_geometry(const PolychordLayout& layout, const std::vector<Vec3>& vertices,
                                   const std::vector<Polyline3>& segment_curves,
                                   const InteriorVertexOptions& options, int samples);

/// Point at arc-length fraction t in [0, 1] of a polyline (its first point when degenerate).
Vec3 polyline_at(const Polyline3& line, double t);

}  // namespace sketchlift::quad
