// core/contour/contour_drawing.h — the contour drawing of a mesh: weld, find occluding and
// boundary contours, remove hidden parts, chain. Ground-truth input drawings of thesis
// 4.5.2 ("contour only renders") and 5.8 ("projected occlusion contours").
#pragma once
#include <vector>

#include "core/contour/contour_chains.h"
#include "core/contour/contour_visibility.h"
#include "core/mesh/triangle_mesh.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::contour {

struct ContourDrawingOptions {
  double weld_tolerance = 0.0;  ///< see weld_by_position (0: 1e-7 of the bbox diagonal)
  VisibilityOptions visibility;
  ChainOptions chains;
};

struct ContourDrawing {
  std::vector<ContourPolyline> polylines;  ///< drawing frame (x, y, depth)
  int contour_edges = 0;                   ///< occluding + boundary edges before visibility
  int boundary_edges = 0;
};

/// Contours of `mesh`, given in the drawing frame (use to_drawing() from view.h first),
/// seen orthographically along +z.
ContourDrawing draw_contours(const TriangleMesh& mesh, const ContourDrawingOptions& options = {},
                             const Deadline* deadline = nullptr);

}  // namespace sketchlift::contour
