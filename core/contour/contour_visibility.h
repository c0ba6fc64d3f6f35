// core/contour/contour_visibility.h — exact (object-precision) visibility of contour edges.
#pragma once
#include <utility>
#include <vector>

#include "core/contour/occluding_contours.h"
#include "core/mesh/triangle_mesh.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::contour {

struct VisibilityOptions {
  /// A triangle hides a point only when it is nearer by more than this fraction of the
  /// bounding-box diagonal (absorbs round-off where surfaces touch).
  double depth_epsilon = 1e-6;
  /// For occluding (fold) edges, ignore triangles sharing a vertex with the edge. On a
  /// polyhedral mesh the contour generator zig-zags and neighbouring triangles overlap it
  /// by a fraction of an edge length; counting them would chop smooth silhouettes into
  /// dashes. Boundary edges always test every triangle but their own. Off: exact
  /// polyhedral visibility.
  bool skip_one_ring = true;
};

/// Visible parameter intervals [t0, t1] (0 = vertex a, 1 = vertex b) of one edge, sorted.
struct EdgeVisibility {
  std::vector<std::pair<double, double>> visible;
};

/// For every contour edge of `mesh` (drawing frame, orthographic along +z, welded), the
/// parts not hidden by any triangle. Exact: each candidate triangle's 2D projection clips
/// the edge to a parameter interval, inside which the depth difference is linear, so the
/// hidden part per triangle is one interval; their union is removed. Candidates come from
/// a uniform 2D grid over triangle bounding boxes. Hidden-line removal by object-space
/// clipping (Appel-style), used for the ground-truth drawings of thesis 4.5.2 / 5.8.
/// `deadline` (optional) is checked every few hundred edges.
std::vector<EdgeVisibility> contour_visibility(const TriangleMesh& mesh,
                                               const std::vector<ContourEdge>& edges,
                                               const VisibilityOptions& options = {},
                                               const Deadline* deadline = nullptr);

}  // namespace sketchlift::contour
