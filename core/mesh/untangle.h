// core/mesh/untangle.h — local repair of folded quads by smoothing free vertices.
#pragma once
#include <vector>

#include "core/mesh/poly_mesh.h"

namespace sketchlift {

struct UntangleOptions {
  /// Neighbourhoods tried round the folded faces, in vertex rings; each is smoothed for up to
  /// `sweeps` Gauss-Seidel sweeps before the next, larger one is tried. Ours.
  std::vector<int> rings{1, 2, 4, 8};
  int sweeps = 10;
  /// When the neighbour means fail: the same neighbourhoods again from the original
  /// positions, with the Winslow update at vertices with four quads round them (an elliptic
  /// grid smoother that keeps grids inside concave boundaries), for up to `winslow_sweeps`
  /// sweeps each. 0 turns it off. Ours.
  std::vector<int> winslow_rings{2, 8, 32};
  int winslow_sweeps = 60;
};

struct UntangleResult {
  int folded_before = 0;  ///< faces folded on entry (folded_faces, core/mesh/quad_quality.h)
  int folded_after = 0;   ///< faces still folded (in groups the repair could not fix)
  int moved = 0;          ///< vertices moved
};

/// Removes folds (a scaled Jacobian <= 0, or same-group neighbours facing opposite ways) by
/// moving free vertices near them to the mean of their edge neighbours: first within
/// `rings` of the folded faces, then in larger neighbourhoods, until no face folds. `fixed`
/// (one entry per vertex; e.g. vertices on input curves, which must stay interpolated) are
/// never moved; `group` as in folded_faces (one entry per face). All or nothing per group:
/// if a group still folds after the largest neighbourhood, its vertices are put back.
/// Deterministic.
/// Not in the thesis (3.2.2 ranks layouts by the scaled Jacobian but does not repair them).
UntangleResult untangle_folds(PolyMesh& mesh, const std::vector<char>& fixed, const std::vector<int>& group,
                              const UntangleOptions& options = {});

}  // namespace sketchlift
