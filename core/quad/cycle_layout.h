// core/quad/cycle_layout.h — one closed curve -> a layout of four-sided patches (thesis 3.2).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/deadline.h"
#include "core/mesh/poly_mesh.h"
#include "core/quad/flow_dislocation.h"
#include "core/quad/interior_vertices.h"
#include "core/quad/polychord_merge.h"
#include "core/quad/segmentation.h"
#include "core/quad/segmentation_refinement.h"

namespace sketchlift::quad {

struct CycleLayoutOptions {
  SegmentationOptions segmentation;
  RefinementOptions refinement;
  InteriorVertexOptions interior;
  /// Merging of smooth adjacent poly-chords before the layout (core/quad/polychord_merge.h).
  PolychordMergeOptions merge;
  /// Pair swaps that remove interior vertices after it (core/quad/flow_dislocation.h).
  FlowDislocationOptions dislocation;
  int curve_samples = 17;  ///< points per interior layout curve (the mesher resamples them)
  /// Move every segment break onto the nearest input sample after refinement, so that a
  /// network mesher can cut its curves at sample indices (quadrangulate() sets this).
  bool snap_to_samples = false;
  /// Sample ranges (from, to), walked forward and possibly wrapping, that must each be one
  /// segment that is never refined (bridges to interior loops, core/quad/interior_loops.h).
  std::vector<std::array<int, 2>> locked_segments;
  /// JSON pointer named by the Unsolvable errors (quadrangulate() passes "/cycles/<i>").
  std::string error_pointer = "/cycles";
  /// When the thesis' layout fails or folds, fall back to one patch on the four sharpest
  /// corners or to midpoint subdivision of the sides, whichever does not fold and has the
  /// better scaled Jacobian (cycles without locked segments only). Ours:
  /// docs/design/quad_fallback.md.
  bool fallback = true;
  /// Edge length the fold test of `fallback` meshes the layout at (0: the cycle's diameter
  /// / 40; never finer than the diameter / 100). quadrangulate() passes the network's edge
  /// length: folds are judged at the resolution that is served.
  double fold_check_edge_length = 0;
};

/// One four-sided patch: side k runs corners[k] -> corners[k+1] along curves[sides[k]]
/// (backwards when reversed[k]). Sides 0/2 are crossed by chords[0], 1/3 by chords[1], so
/// opposite sides take the same interval count.
struct LayoutPatch {
  std::array<int, 4> corners{};
  std::array<int, 4> sides{};
  std::array<char, 4> reversed{};
  std::array<int, 2> chords{};
};

/// The quad layout of one cycle plus what the solver decided (API cycles[i]).
struct CycleLayout {
  ClosedCurve boundary;
  Segmentation segmentation;
  std::vector<std::array<int, 2>> pairs;  ///< matched segments (i < j)
  double matching_cost = 0;               ///< mean c_ij over the pairs
  double matching_cost_squared = 0;       ///< the thesis' cost(M, sigma)
  std::vector<Vec3> vertices;             ///< corners (segment starts) first, then interior
  std::vector<Polyline3> curves;          ///< one per layout edge, from -> to
  std::vector<std::array<int, 2>> curve_ends;
  std::vector<int> curve_segment;         ///< boundary segment of the curve, or -1 inside
  std::vector<int> curve_chord;           ///< the poly-chord crossing the curve
  int chords = 0;
  std::vector<LayoutPatch> patches;
  int irregular_vertices = 0;             ///< interior vertices of valence != 4
  double min_scaled_jacobian = 0;         ///< of the coarse patches (corner positions)
  int merged_polychords = 0;              ///< smooth adjacent chord pairs merged (thesis 3.2.2)
  int dislocation_swaps = 0;              ///< pair swaps that removed an interior vertex
  bool fallback = false;                  ///< a fallback layout (CycleLayoutOptions::fallback)

  int segments() const { return segmentation.size(); }
  /// Side k of patch p walked corners[k] -> corners[k+1].
  Polyline3 side(int p, int k) const;
};

/// Quadrangulates the interior of one closed curve (`loop`: closed implicitly, no repeated
/// point; `joins`: indices of curve joins, corner candidates). Thesis 3.2: initial
/// segmentation, interleaved stable matching and refinement, merging of smooth adjacent
/// poly-chords, poly-chord layout (embed_polychords: fewest crossings, best scaled
/// Jacobian), flow-dislocation swaps that remove interior vertices, interior vertices by
/// eq. 3.1 and interior curves as Coons u-isolines. Real corners (find_corners on `loop`
/// and `joins`) are never merged away. A disconnected poly-chord graph is split into sub-cycles by
/// temporary straight segments that are never refined (thesis Fig. 3.8).
/// Throws InvalidInput for a degenerate loop, Unsolvable when no valid layout is found,
/// DeadlineExceeded when time runs out. Deterministic.
CycleLayout cycle_layout(const Polyline3& loop, const std::vector<int>& joins,
                         const CycleLayoutOptions& options, const Deadline& deadline);

/// Interval count per chord: the longest curve it crosses over `edge_length`, at least 1.
std::vector<int> chord_intervals(const CycleLayout& layout, double edge_length);

/// Samples every patch as a discrete Coons grid (core/quad/coons_patch.h) with the given
/// interval count per chord and welds the patches into one quad mesh. Boundary vertices
/// lie on the input loop. Faces counter-clockwise about the loop's vector-area normal.
PolyMesh mesh_cycle_layout(const CycleLayout& layout, const std::vector<int>& intervals);

}  // namespace sketchlift::quad
