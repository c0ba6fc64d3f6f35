// api/contour_svg.h — contour polylines (drawing frame) -> an SVG document, deterministic.
#pragma once
#include <string>
#include <vector>

#include "core/contour/contour_chains.h"

namespace sketchlift::api {

struct ContourSvgOptions {
  double stroke_width = 1.5;  ///< in user units
  int decimals = 2;           ///< digits after the point for coordinates (trailing zeros cut)
};

/// `<svg width=W height=H viewBox="0 0 W H">` with one `<path d="M x y L ... [Z]">` per
/// polyline (black, unfilled, round caps), in the given order. x, y are the drawing frame's
/// (SVG user units, y down); depth is dropped. Same input, same bytes.
std::string contour_svg(const std::vector<contour::ContourPolyline>& polylines, double width,
                        double height, const ContourSvgOptions& options = {});

}  // namespace sketchlift::api
