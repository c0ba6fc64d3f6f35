// api/quad_diagnostics_svg.h — a drawing of how each cycle was quadrangulated
// (?diagnostics=svg on POST /v1/quadrangulate; thesis 3.2, Fig. 3.5 / 3.10).
#pragma once
#include <string>

#include "core/quad/quadrangulation.h"

namespace sketchlift::api {

struct QuadDiagnosticsSvgOptions {
  double panel_size = 400;  ///< width and height of one cycle's panel, in SVG user units
  double margin = 24;       ///< blank border inside a panel
};

/// One SVG document with a panel per cycle (left to right, in cycle order), each projected
/// onto the cycle's best-fit plane (PCA of its boundary samples; seen from the side where
/// the walk is counter-clockwise). Per panel, bottom to top: the dense mesh edges of the
/// cycle's patches (light), the coarse layout (every patch's border, iso-lines of the mesh),
/// each boundary segment coloured by its matched pair, a line between the midpoints of the
/// two segments of every pair (same colour), the boundary polyline, and a dot with the
/// segment index at every segment start. Elements carry classes (cycle, mesh, patch,
/// segment, pair, boundary, break, label) for tools and tests. Numbers are printed with two
/// decimals: the same Quadrangulation gives the same bytes.
std::string quad_diagnostics_svg(const quad::Quadrangulation& q,
                                 const QuadDiagnosticsSvgOptions& options = {});

}  // namespace sketchlift::api
