// core/contour/contour_chains.h — visible contour pieces chained into polylines.
#pragma once
#include <vector>

#include "core/contour/contour_visibility.h"
#include "core/contour/occluding_contours.h"
#include "core/geometry/types.h"
#include "core/mesh/triangle_mesh.h"

namespace sketchlift::contour {

struct ChainOptions {
  /// Polylines whose 2D (x, y) length is below this are dropped (drawing units).
  double min_length = 0.0;
  /// Laplacian smoothing passes over interior points (ends stay put: they are T-junctions
  /// or contour ends). 0 keeps the exact polyhedral contour.
  int smoothing_iterations = 0;
  double smoothing_weight = 0.5;  ///< move this fraction toward the neighbours' midpoint
  /// A visible interval ending within this parameter distance of an edge end is taken to
  /// reach the mesh vertex (joins it to the next edge).
  double vertex_snap = 1e-9;
};

/// One drawn contour: points in the drawing frame (x, y, depth).
struct ContourPolyline {
  Polyline3 points;     ///< for a closed polyline the first point is not repeated at the end
  bool closed = false;
};

/// Joins the visible intervals of `edges` into maximal polylines: through mesh vertices
/// shared by exactly two visible pieces, breaking at ends, visibility changes (where a
/// contour passes behind a surface: the stem of a T-junction) and vertices of degree > 2.
/// Deterministic: open chains start at the lowest-numbered end vertex, then loops at the
/// lowest-numbered edge. Smoothing and the length filter of `options` apply last.
std::vector<ContourPolyline> chain_contours(const TriangleMesh& mesh,
                                            const std::vector<ContourEdge>& edges,
                                            const std::vector<EdgeVisibility>& visibility,
                                            const ChainOptions& options = {});

/// 2D (x, y) length of a polyline (closing segment included when closed).
double length_2d(const ContourPolyline& polyline);

}  // namespace sketchlift::contour
