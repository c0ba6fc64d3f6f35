// core/contour/contour_drawing.cpp
#include "core/contour/contour_drawing.h"

#include "core/contour/occluding_contours.h"

namespace sketchlift::contour {

ContourDrawing draw_contours(const TriangleMesh& mesh, const ContourDrawingOptions& options,
                             const Deadline* deadline) {
  const WeldedMesh welded = weld_by_position(mesh, options.weld_tolerance);
  const std::vector<ContourEdge> edges = occluding_contours(welded.mesh);
  const std::vector<EdgeVisibility> vis =
      contour_visibility(welded.mesh, edges, options.visibility, deadline);
  ContourDrawing out;
  out.contour_edges = static_cast<int>(edges.size());
  for (const auto& e : edges) out.boundary_edges += e.kind == ContourKind::Boundary;
  out.polylines = chain_contours(welded.mesh, edges, vis, options.chains);
  return out;
}

}  // namespace sketchlift::contour
