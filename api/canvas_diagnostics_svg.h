// api/canvas_diagnostics_svg.h — the part segmentation drawn over the drawing in bone
// colours (?diagnostics=svg on POST /v1/build-canvas; thesis Fig. 4.9).
#pragma once
#include <string>

#include "core/canvas/build_canvas.h"

namespace sketchlift::api {

/// An SVG in the drawing's own coordinates: every contour piece as a polyline in its bone's
/// colour (class "piece", data-bone = "parent>child", data-side), the projected skeleton on
/// top (class "bone", same colours, joints as dots), and the curve skeleton (class
/// "curve-skeleton"). Colours are fixed per bone index; numbers have two decimals, so the same
/// canvas gives the same bytes.
std::string canvas_diagnostics_svg(const Drawing& drawing, const canvas::Skeleton& skeleton,
                                   const canvas::Canvas& canvas);

}  // namespace sketchlift::api
