// core/quad/interior_loops.h — faces with holes: bridge interior loops into one cycle
// (thesis 3.4, "faces with interior loops").
#pragma once
#include <array>
#include <vector>

#include "core/deadline.h"
#include "core/mesh/poly_mesh.h"
#include "core/quad/cycle_layout.h"
#include "core/quad/matching_cost.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct InteriorLoopOptions {
  SegmentationOptions segmentation;  ///< segments of each loop, among which pairs are sought
  MatchingCostOptions cost;          ///< c_ij of thesis 3.2.1 (core/quad/matching_cost.h)
  /// Spacing of the bridge samples; <= 0: the mean sample spacing of the outer loop. Ours.
  double bridge_step = 0;
};

/// One cycle made of an outer loop and its holes.
struct BridgedLoop {
  Polyline3 loop;          ///< closed implicitly; bridge samples appear twice (both sides)
  std::vector<int> joins;  ///< sample indices of every bridge end (corner candidates)
  /// Per hole, in input order: the two loop samples the bridge joins (outer side, hole side).
  std::vector<std::array<Vec3, 2>> bridges;
  /// Both sides of every bridge as sample ranges (from, to) of `loop`, walked forward.
  std::vector<std::array<int, 2>> bridge_sides;
};

/// Thesis 3.4: for each hole (input order) the pair of segments, one on the loop built so
/// far (outer loop or an already bridged hole, bridge samples excluded) and one on the hole,
/// with the least matching cost c_ij is located, and the shortest straight segment between
/// their samples becomes a bridge. The cycle is walked outer -> bridge -> hole (in the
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
/// (cycle_layout, thesis 3.2), meshes it with `edge_length` and welds the two sides of
/// every bridge (vertices within 1e-7 of the loop's diagonal). Unsolvable at "/holes" when
/// the layout fails (no perfect matching), or the mesh is not watertight with 1 + holes
/// boundary loops, or a quad is folded (scaled Jacobian <= 0). Deterministic.
HoledMesh quadrangulate_with_holes(const Polyline3& outer, const std::vector<Polyline3>& holes,
                                   double edge_length, const InteriorLoopOptions& options,
                                   const Deadline& deadline);

}  // namespace sketchlift::quad
