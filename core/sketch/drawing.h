// core/sketch/drawing.h — a 2D line drawing as the solvers see it: strokes in the drawing frame.
#pragma once
#include <cstddef>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift {

/// Axis-aligned rectangle in the drawing frame (x right, y down).
struct Rect2 {
  double x = 0, y = 0, width = 0, height = 0;
};

/// A vector drawing flattened to polylines in the drawing frame (API.md "Drawing frame":
/// x right, y down, SVG user units after viewBox and transforms).
///
/// Invariants kept by every reader (api/svg_reader.h, api/strokes_json.h):
///  - strokes.size() == closed.size();
///  - every stroke has at least 2 points, all finite, no two consecutive points equal;
///  - a closed stroke does NOT repeat its first point at the end: closed[i] means the edge
///    from the last point back to the first belongs to the stroke.
struct Drawing {
  std::vector<Polyline2> strokes;
  std::vector<bool> closed;
  /// The drawing's viewport in the drawing frame: (0, 0, width, height) of the outermost
  /// <svg> in CSS px. Empty (all 0) when the source gave no size (strokes JSON).
  Rect2 viewport;
};

/// Total number of points over all strokes.
inline std::size_t point_count(const Drawing& drawing) {
  std::size_t n = 0;
  for (const auto& s : drawing.strokes) n += s.size();
  return n;
}

/// Bounding box of every stroke point; all 0 for a drawing without strokes.
inline Rect2 bounding_box(const Drawing& drawing) {
  bool any = false;
  Vec2 lo(0, 0), hi(0, 0);
  for (const auto& s : drawing.strokes)
    for (const Vec2& p : s) {
      if (!any) { lo = hi = p; any = true; }
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  return {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
}

}  // namespace sketchlift
