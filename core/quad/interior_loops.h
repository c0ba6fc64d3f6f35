// core/quad/interior_loops.h — faces with holes: bridge interior loops into one cycle
// (thesis 3.4, "faces with interior loops").
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/deadline.h"
#include "core/mesh/poly_mesh.h"
#include "core/quad/curve_network.h"
#include "core/quad/cycle_boundary.h"
#include "core/quad/cycle_layout.h"
#include "core/quad/matching_cost.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct InteriorLoopOptions {
  SegmentationOptions segmentation;  ///< segments of each loop, among which pairs are sought
  MatchingCostOptions cost;          ///< c_ij of thesis 3.2.1 (core/quad/matching_cost.h)
  /// Spacing of the bridge samples; <= 0: the mean sample spacing of the outer loop. Ours.
  double bridge_step = 0;
  /// JSON pointer named by errors about hole h (default "/holes/<h>"); the network path
  /// names the request's "/holes/<k>/1".
  std::vector<std::string> hole_pointers;
};

/// One cycle made of an outer loop and its holes.
struct BridgedLoop {
  Polyline3 loop;          ///< closed implicitly; bridge samples appear twice (both sides)
  std::vector<int> joins;  ///< sample indices of every bridge end (corner candidates)
  /// Per hole, in input order: the two loop samples the bridge joins (outer side, hole side).
  std::vector<std::array<Vec3, 2>> bridges;
  /// Both sides of every bridge as sample ranges (from, to) of `loop`, walked forward.
  std::vector<std::array<int, 2>> bridge_sides;
  /// Per sample of `loop`: {0 outer or 1 + hole index, index into that input polyline},
  /// {-1, -1} for a bridge's inner samples.
  std::vector<std::array<int, 2>> origin;
  /// Per hole: the origins (as above) of its bridge's two ends.
  std::vector<std::array<std::array<int, 2>, 2>> bridge_origins;
};

/// Thesis 3.4: for each hole (input order) the pair of segments, one on the loop built so
/// far (outer loop or an already bridged hole, bridge samples excluded) and one on the hole,
/// with the least matching cost c_ij is located, and the shortest straight segment between
/// their samples (never at one of the hole's corners) becomes a bridge. Pairs on the outer loop are tried first (each hole then
/// gets a ring of its own; docs/design/quad_holes.md), an earlier hole only when no bridge
/// to the outer loop crosses no loop. The cycle is walked outer -> bridge -> hole (in the
/// opposite orientation of the outer loop; holes are reversed if needed) -> bridge back.
/// `outer` and `holes`: closed implicitly, >= 3 points each. The bridge is not checked for
/// crossing other loops. Throws InvalidInput (at "/holes") for degenerate loops.
BridgedLoop bridge_interior_loops(const Polyline3& outer, const std::vector<Polyline3>& holes,
                                  const InteriorLoopOptions& options = {});

struct HoledMesh {
  BridgedLoop bridged;
  CycleLayout layout;
  PolyMesh mesh;  ///< welded across the bridges
};

/// Quadrangulates a face with holes: bridges (above), lays out the single cycle as usual
/// (cycle_layout, thesis 3.2) with the bridge sides locked and pinned to each other, pairs
/// through a hole and pairs of two outer segments ranked last, a hole without corners
/// given the outer loop's breaks by polar angle and, with several holes, the outer loop cut
/// where its nearest hole changes (ring layouts, docs/design/quad_holes.md),
/// meshes it with `edge_length` and welds the two sides of every bridge (vertices within
/// 1e-7 of the loop's diagonal). Unsolvable at "/holes" when
/// the layout fails (no perfect matching), or the mesh is not watertight with 1 + holes
/// boundary loops, or a quad is folded (scaled Jacobian <= 0). Deterministic.
HoledMesh quadrangulate_with_holes(const Polyline3& outer, const std::vector<Polyline3>& holes,
                                   double edge_length, const InteriorLoopOptions& options,
                                   const Deadline& deadline);

/// A curve network whose faces with holes (CurveNetwork::holes) became ordinary cycles.
struct BridgedNetwork {
  /// The input with every curve that a bridge ends inside cut there (its first piece keeps
  /// the curve's index, later pieces are appended, every cycle walks the pieces), one
  /// straight curve appended per bridge, and every outer cycle of `holes` replaced by its
  /// bridged cycle: outer from the bridge end -> bridge -> hole -> bridge back, per hole.
  /// Left empty when the input has no holes (nothing to rewrite).
  CurveNetwork network;
  std::vector<char> is_hole;    ///< per cycle: a hole (a boundary only, not surfaced)
  std::vector<char> has_holes;  ///< per cycle: replaced by its bridged cycle
  std::vector<char> is_bridge;  ///< per curve of `network`: a bridge
  /// Per cycle with holes: its bridges (outer-side end, hole-side end), its holes' samples
  /// and its outer loop's length (for the corner window) and samples (whose corners a hole
  /// without corners takes, radial_hole_segments in interior_loops.cpp).
  std::vector<std::vector<std::array<Vec3, 2>>> bridges;
  std::vector<std::vector<Polyline3>> hole_points;
  std::vector<double> outer_length;
  std::vector<Polyline3> outer_points;  ///< per cycle with holes: its outer loop's samples
};

/// Thesis 3.4 inside a network: validates `network.holes` (InvalidInput at "/holes/<k>/0"
/// or "/holes/<k>/1": unknown cycle, a cycle as its own hole, a hole listed twice, a hole
/// that has holes, a hole sharing a curve with its outer, a hole not inside its outer face
/// or inside another hole), bridges each outer cycle's holes (bridge_interior_loops on the
/// cycles' boundaries, `boundary[c]` = cycle_boundary of cycle c) and rewrites the network.
/// Deterministic.
BridgedNetwork bridge_network_holes(const CurveNetwork& network, const std::vector<CycleBoundary>& boundary,
                                    const InteriorLoopOptions& options = {});

/// Layout options for bridged cycle `cycle` of `bridged`, walked as `boundary`: every bridge
/// step one locked segment, the bridge sides pinned to each other, pairs across a hole and
/// pairs of two outer segments penalised, cornerless holes given the outer loop's breaks
/// (all as in quadrangulate_with_holes), the corner window scaled back to the outer loop's
/// length.
void add_hole_layout_options(const BridgedNetwork& bridged, int cycle, const CycleBoundary& boundary,
                             CycleLayoutOptions& options);

/// The forward sample range of `boundary` that a piece of it (`length` long) runs along,
/// given samples `from` and `to` at its ends. A bridged cycle visits each bridge end twice;
/// among the samples at those positions the pair whose forward arc length is nearest
/// `length` is returned. O(samples).
std::array<int, 2> boundary_piece_range(const CycleBoundary& boundary, int from, int to, double length);

}  // namespace sketchlift::quad
