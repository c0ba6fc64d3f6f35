// core/eval/fair_hole_filling.h — the fairing baseline the thesis argues against (thesis 2.3,
// Fig. 2.4 (b)/(c)): fill one closed 3D boundary with CGAL's triangulate-refine-and-fair hole
// filling (Liepa 2003 refinement, Botsch et al. 2008 linear variational fairing).
#pragma once
#include <cmath>

#include "core/mesh/triangle_mesh.h"

namespace sketchlift::eval {

/// How the boundary was triangulated before refinement (CGAL tries them in this order).
enum class HoleTriangulation {
  planar_cdt,   ///< 2D constrained Delaunay in the boundary's fitting plane
  delaunay_3d,  ///< Liepa's dynamic programme over the faces of the 3D Delaunay triangulation
  cubic,        ///< Liepa's dynamic programme over all O(n^3) triangles (fallback)
};

struct FairHoleFillingOptions {
  /// Refinement density (CGAL's `density_control_factor`, default sqrt(2)): larger is denser;
  /// new interior edges are about as long as the nearby boundary edges at sqrt(2).
  double density_control_factor = std::sqrt(2.0);
  /// Fairing order (CGAL's `fairing_continuity`, default 1): 0 solves the Laplace equation
  /// (membrane, thesis Fig. 2.4 (b) "Laplacian diffusion"), 1 the bi-Laplace equation
  /// (thin plate, Fig. 2.4 (c)), 2 the tri-Laplace equation. Only the boundary is fixed: with a
  /// bare boundary there is no surrounding mesh to be tangent to, so orders >= 1 get no
  /// tangent constraint (the discrete operator at a boundary vertex uses the patch side only).
  unsigned fairing_continuity = 1;
  /// Try CGAL's 2D constrained Delaunay triangulation in the least-squares plane first
  /// (`use_2d_constrained_delaunay_triangulation`; CGAL 5.5's code defaults to false, its
  /// docs say true). On by default: flat and thin cycles then get a triangulation that lies in
  /// their plane instead of the 3D search, which degenerates for coplanar points and falls back
  /// to the cubic search. Non-planar or non-simple projections fall back to the 3D search.
  bool try_planar_cdt = true;
  /// Planarity test of that first step, as a fraction of the boundary's bounding-box diagonal:
  /// CGAL compares the mean squared distance of the boundary to its fitting plane with the
  /// square of this distance. CGAL's own default (a quarter of the box's z extent) depends on
  /// the axes, so it is not used.
  double planar_tolerance = 0.01;
  /// Use the 3D Delaunay search space first (`use_delaunay_triangulation`; CGAL's default is
  /// true). Off here: with it, CGAL 5.5's result depends on heap addresses (the same boundary
  /// gave 1500 or 1501 vertices depending on earlier calls in the process), and on finely
  /// sampled boundaries its triangulation made the bi-Laplace fairing diverge (the unit
  /// saddle square with 50 samples a side ended 16 units away). The cubic search it falls
  /// back to is Liepa's exact optimum, deterministic, and fast enough for a baseline
  /// (measured 0.2 s for 145 points, 0.35 s for 200).
  bool use_delaunay_3d = false;
  /// Divergence guard: the fill is refused (Unsolvable) when a vertex lies farther than this
  /// many boundary bounding-box diagonals outside the boundary's box; CGAL reports success
  /// in that case (see use_delaunay_3d). Not a CGAL option.
  double max_excursion = 0.5;
};

/// The filled hole: `mesh` holds the boundary points first (same order and coordinates as
/// the input, so the fill interpolates them), then the refined interior vertices; triangles
/// are counter-clockwise about the boundary's direction (right-hand rule on the loop).
struct FairHoleFilling {
  TriangleMesh mesh;
  bool faired = false;  ///< CGAL's fairing solve succeeded (else: refined, unfaired patch)
  HoleTriangulation triangulation = HoleTriangulation::delaunay_3d;
  /// Largest distance of a vertex outside the boundary's bounding box / its diagonal.
  double excursion = 0.0;
};

/// Fills the closed polyline `boundary` (closed implicitly; a repeated first point at the end
/// is dropped) as a hole: builds a CGAL Surface_mesh made only of the boundary edges and calls
/// CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole on it. Boundary edges are
/// never split. Fairing fixes the boundary positions only (no surrounding mesh, no normals).
/// Throws InvalidInput (pointer "/boundary[/i]") for fewer than 3 points,
/// non-finite or repeated consecutive points, or a bad option; Unsolvable when CGAL finds no
/// triangulation (e.g. all points collinear) or the fairing diverged (max_excursion).
/// Deterministic.
FairHoleFilling fair_hole_filling(const Polyline3& boundary,
                                  const FairHoleFillingOptions& options = {});

}  // namespace sketchlift::eval
