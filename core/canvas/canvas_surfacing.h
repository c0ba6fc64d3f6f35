// core/canvas/canvas_surfacing.h — ring vertex positions balancing part symmetry, contour
// conformity and persistence (thesis 4.4.3, eqs. 4.6–4.9), smoothing, and capped mesh
// assembly with per-vertex bone and (angle, axial) coordinates.
#pragma once
#include <vector>

#include "core/canvas/canvas_connectivity.h"
#include "core/canvas/curve_skeleton.h"
#include "core/canvas/skeleton.h"
#include "core/mesh/poly_mesh.h"
#include "core/solve/sparse_interior_point.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::canvas {

/// SparseInteriorPointOptions with gap_tolerance 1e-4 (SurfacingOptions::interior_point).
solve::SparseInteriorPointOptions surfacing_interior_point();

struct SurfacingOptions {
  double circularity_weight = 25.0;  ///< w(r) = 25 exp(-(r / 2 sigma)^2) (thesis 4.4.3)
  double sigma_fraction = 1.0 / 3;   ///< sigma = one third of the mean trajectory radius (4.4.3)
  /// Profile-slope range inequalities (Fig. 4.15) between consecutive rings of a part. Contour
  /// vertices are exempt: conformity pins them. Ours: the exemption.
  bool slope_constraints = true;
  /// Weight of a pull of every ring vertex toward its ideal circle, so the QP is strictly
  /// convex (the thesis fixes one depth instead; our origins are already fixed). Ours.
  double anchor_weight = 1e-2;
  /// Each slope range is at least +- this fraction of the profile step wide. Ours.
  double range_opening = 0.1;
  /// How the QP is solved: Mehrotra's method over one pre-analysed sparse LDLT (core/solve/
  /// sparse_interior_point.h), or constraint generation with Ipopt. Both reach the same
  /// optimum. Ours.
  enum class Solver { sparse_interior_point, ipopt };
  Solver solver = Solver::sparse_interior_point;
  /// Constraint-generation rounds after the first solve (without ranges); ranges still
  /// violated after them are reported (SurfacedRings::max_range_violation). Ours.
  int range_rounds = 1;
  /// The interior-point solver's settings: it stops at a duality gap of 1e-4 of the
  /// objective. On RiggedFigure standing that moves no vertex by more than 0.03 px from the
  /// answer at complementarity 1e-9, in 20 iterations instead of 26; run to 1e-9 on
  /// RiggedFigure crouching, the dual residual grew again as the complementarity vanished,
  /// the solver reached its iteration limit and Ipopt took over (69 iterations, 11 s of CPU,
  /// against 23 iterations now). Ours.
  solve::SparseInteriorPointOptions interior_point = surfacing_interior_point();
  int smoothing_iterations = 3;      ///< Laplacian passes after the QP. Ours.
  double smoothing_step = 0.5;       ///< lambda of each pass. Ours.
  double contour_hold = 0.5;         ///< contour vertices keep this share of their solved position. Ours.
  int cap_rings = 4;                 ///< rings of each dome cap before its tip vertex. Ours.
};

/// The solved rings: vertex k of trajectory t at rings[t * ring_vertices + k].
struct SurfacedRings {
  std::vector<Vec3> vertices;
  int variables = 0, equalities = 0;
  int inequalities = 0;          ///< profile-slope ranges of the program
  int active_ranges = 0;         ///< of those, handed to the solver (constraint generation)
  int solver_rounds = 0;         ///< QP solves
  int solver_iterations = 0;     ///< interior-point iterations over all rounds (1 per direct solve)
  double objective = 0.0;        ///< of the QP at its solution (before smoothing)
  double max_range_violation = 0.0;
  double solver_ms = 0.0;
};

/// One QP over every ring: planarity is exact by construction (each vertex is written in its
/// ring's plane, v = o + h n + a u + b w, h shared by the ring), w(r) Ec (4.6), Ep (4.7) along
/// parts and across both-sided fused joints, Ed (4.8) across one-sided fused joints,
/// conformity equalities at the two silhouette vertices (0 and ring_vertices / 2), and the
/// profile-slope inequalities (by constraint generation: only the ranges a solve violates
/// or nearly reaches join the next one); solved by core/solve (options.solver); then
/// Laplacian smoothing that holds contour vertices weakly. Throws Unsolvable, DeadlineExceeded.
SurfacedRings surface_rings(const CurveSkeleton& curve, const CanvasConnectivity& connectivity,
                            const Skeleton& skeleton, const SurfacingOptions& options = {},
                            const Deadline* deadline = nullptr);

/// The canvas mesh: quad strips along parts and across fused joints, a dome cap (tangent to
/// the part where it meets it) on every capped ring end. Faces counter-clockwise seen from
/// outside.
struct CanvasMesh {
  PolyMesh mesh;
  std::vector<int> bone;      ///< per vertex
  std::vector<Vec2> uv;       ///< per vertex: (angle / 2 pi, axial 0..1)
  std::vector<bool> contour;  ///< per vertex: a silhouette vertex matched to the drawing
};
CanvasMesh assemble_canvas_mesh(const CurveSkeleton& curve, const CanvasConnectivity& connectivity,
                                const Skeleton& skeleton, const SurfacedRings& rings,
                                const SurfacingOptions& options = {});

}  // namespace sketchlift::canvas
