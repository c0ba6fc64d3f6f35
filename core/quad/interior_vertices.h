// core/quad/interior_vertices.h — geometry of the interior of a quad layout (thesis 3.2.2).
#pragma once
#include <vector>

#include "core/deadline.h"
#include "core/geometry/types.h"
#include "core/quad/polychord_layout.h"

namespace sketchlift::quad {

struct InteriorVertexOptions {
  int max_iterations = 500;   ///< fixed-point sweeps of eq. 3.1 (ours)
  double tolerance = 1e-10;   ///< stop when no vertex moves more than this times the size
};

/// Positions of all layout vertices: the first `layout.segments` are `boundary` (the
/// corners), interior ones solve eq. 3.1 globally,
///   G = sum_i (E_i + E_{i+1} - C_i) / a_i  /  sum_i 1 / a_i,   a_i = |E_i - C_i| |C_i - E_{i+1}|,
/// over the quads around G (E: neighbours along edges, C: the diagonal corner), by
/// fixed-point iteration from a uniform (Tutte) placement. Thesis 3.2.2 after Nasri et al.
std::vector<Vec3> interior_vertex_positions(const PolychordLayout& layout,
                                            const std::vector<Vec3>& boundary,
                                            const InteriorVertexOptions& options,
                                            const Deadline& deadline);

/// One polyline per layout edge, walking edge.from -> edge.to. Boundary edges are
/// `segment_curves[edge.segment]` (corner k -> k+1). Each interior edge is the u-isoline of
/// the discrete Coons patch spanned by the chain of quads of its poly-chord: the two end
/// segments, and as rails the chains of sides next to the chord in the straight-line network
/// through `vertices`. The isoline runs from u_L to u_R, the edge ends' arc-length fractions
/// along the two rails (distance-based weighting, thesis Fig. 3.11). `samples` >= 2 points.
std::vector<Polyline3> interior_edge_curves(const PolychordLayout& layout,
                                            const std::vector<Vec3>& vertices,
                                            const std::vector<Polyline3>& segment_curves,
                                            int samples);

/// Point at arc-length fraction t in [0, 1] of a polyline (its first point when degenerate).
Vec3 polyline_at(const Polyline3& line, double t);

}  // namespace sketchlift::quad
