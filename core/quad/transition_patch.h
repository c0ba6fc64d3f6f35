// core/quad/transition_patch.h — one four-sided patch whose opposite sides differ in count.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/quad/coons_patch.h"

namespace sketchlift::quad {

/// A conforming quad mesh of one four-sided patch that keeps the boundary samples given.
struct TransitionMesh {
  /// Number of boundary samples: local vertex k < boundary_count is boundary sample k in loop
  /// order (side 0's samples from corner 0, then side 1's from corner 1, and so on, each
  /// side without its last sample, which is the next side's first).
  int boundary_count = 0;
  /// Interior points: local vertex boundary_count + k is interior[k].
  std::vector<Vec3> interior;
  /// Quads in local vertex indices, counter-clockwise in (u, v) like coons_patch()'s grid.
  std::vector<std::array<int, 4>> faces;
  /// Interior vertices of valence 3: two per transition template.
  int irregular_vertices = 0;
};

/// Meshes a patch whose sides 1 and 3 have equal interval counts while sides 0 and 2 differ
/// by an even number 2k (or the same with the pairs swapped), without a T-junction: the
/// second stage of the thesis' T-junction removal (3.3) for a pair of opposite sides the
/// network's interval assignment could not equalise. Rows of the Coons grid nearest the finer
/// side each absorb up to a third of their intervals: a row with t intervals on its upper
/// level and t + 2q on its lower one holds q 1-to-3 templates (four quads round two interior
/// vertices of valence 3, at mid-row below the template's upper edge ends... ) spread evenly
/// along it, and t - q plain quads. Interior points are placed by the patch's Coons map
/// (core/quad/coons_patch.h) at parameters inherited column by column from the finer side
/// and blended towards the coarser one. Ours: the thesis relaxes watertightness there.
/// Returns nullopt when the counts do not fit: both pairs differ, the difference is odd
/// (a quad mesh of a disc has an even boundary count), or the patch has too few rows.
/// O(number of quads). Deterministic.
std::optional<TransitionMesh> transition_patch(const CoonsBoundary& boundary);

}  // namespace sketchlift::quad
