#include "core/sketch/junctions.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/geometry/polyline2.h"
#include "core/geometry/segment_index2.h"

namespace sketchlift::sketch {
namespace {

struct Context {
  const Drawing& drawing;
  const geometry::SegmentIndex2& index;
  double tolerance;
  double end_zone;  // arc length
};

double stroke_length(const Context& c, int stroke) { return c.index.arcs()[stroke].back(); }

/// Distance (arc length) from s to the nearer end of an open stroke; infinite when closed.
double to_nearest_end(const Context& c, int stroke, double s) {
  if (c.drawing.closed[static_cast<std::size_t>(stroke)]) return std::numeric_limits<double>::infinity();
  return std::min(s, stroke_length(c, stroke) - s);
}

/// The touch of one end on the drawing: the closest hit on any stroke other than the end's
/// own neighbourhood, classified as an end join or a T-junction.
void classify_end(const Context& c, const StrokeEnd& end, Junctions& out) {
  const Polyline2& stroke = c.drawing.strokes[static_cast<std::size_t>(end.stroke)];
  const Vec2 p = end.at_end ? stroke.back() : stroke.front();
  const double own_s = end.at_end ? stroke_length(c, end.stroke) : 0.0;
  for (const geometry::PolylineHit& hit : c.index.within(p, c.tolerance)) {
    // Its own stroke near this end is not a touch; farther along (a loop closing on itself) is.
    if (hit.polyline == end.stroke && std::abs(hit.s - own_s) <= std::max(c.end_zone, 2 * c.tolerance))
      continue;
    const bool other_open = !c.drawing.closed[static_cast<std::size_t>(hit.polyline)];
    const double other_len = stroke_length(c, hit.polyline);
    if (other_open && hit.s <= c.end_zone) {
      out.end_joins.push_back({end, {hit.polyline, false}, (p - c.drawing.strokes[static_cast<std::size_t>(hit.polyline)].front()).norm()});
    } else if (other_open && other_len - hit.s <= c.end_zone) {
      out.end_joins.push_back({end, {hit.polyline, true}, (p - c.drawing.strokes[static_cast<std::size_t>(hit.polyline)].back()).norm()});
    } else {
      out.t_junctions.push_back({end, hit.polyline, hit.s, hit.point, hit.t});
    }
    return;  // the nearest touch decides
  }
}

bool end_less(const StrokeEnd& a, const StrokeEnd& b) {
  return std::tie(a.stroke, a.at_end) < std::tie(b.stroke, b.at_end);
}

/// Keeps one of each symmetric end join (a, b) / (b, a): the one with a < b.
void dedupe_end_joins(std::vector<EndJoin>& joins) {
  for (EndJoin& j : joins)
    if (end_less(j.b, j.a)) std::swap(j.a, j.b);
  std::sort(joins.begin(), joins.end(), [](const EndJoin& x, const EndJoin& y) {
    return std::tie(x.a.stroke, x.a.at_end, x.b.stroke, x.b.at_end) <
           std::tie(y.a.stroke, y.a.at_end, y.b.stroke, y.b.at_end);
  });
  joins.erase(std::unique(joins.begin(), joins.end(), [](const EndJoin& x, const EndJoin& y) {
                return x.a.stroke == y.a.stroke && x.a.at_end == y.a.at_end &&
                       x.b.stroke == y.b.stroke && x.b.at_end == y.b.at_end;
              }),
              joins.end());
}

/// Interior crossings: each segment is cast as a ray of its own length against the index.
void find_crossings(const Context& c, Junctions& out) {
  const auto& lines = c.drawing.strokes;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Polyline2& line = lines[i];
    const std::size_t count = c.drawing.closed[i] ? line.size() : line.size() - 1;
    const auto& arc = c.index.arcs()[i];
    for (std::size_t k = 0; k < count; ++k) {
      const Vec2 a = line[k], b = line[(k + 1) % line.size()];
      const double len = (b - a).norm();
      if (len <= 0) continue;
      for (const geometry::PolylineHit& hit : c.index.ray_hits(a, (b - a) / len, len)) {
        const int j = hit.polyline;
        if (std::make_pair(j, hit.segment) <= std::make_pair(static_cast<int>(i), static_cast<int>(k))) continue;
        const double s_here = arc[k] + hit.t;
        if (j == static_cast<int>(i)) {
          double ds = std::abs(hit.s - s_here);
          if (c.drawing.closed[i]) ds = std::min(ds, arc.back() - ds);
          if (ds <= 2 * c.tolerance) continue;  // neighbouring segments of one stroke
        }
        if (to_nearest_end(c, static_cast<int>(i), s_here) <= c.tolerance ||
            to_nearest_end(c, j, hit.s) <= c.tolerance)
          continue;  // an end on a stroke is a T or a join, found by classify_end
        out.crossings.push_back({static_cast<int>(i), j, s_here, hit.s, hit.point});
      }
    }
  }
}

}  // namespace

Junctions find_junctions(const Drawing& drawing, const JunctionOptions& options) {
  Junctions out;
  const Rect2 box = bounding_box(drawing);
  const double diag = std::hypot(box.width, box.height);
  out.tolerance = options.tolerance > 0 ? options.tolerance : 0.01 * diag;
  if (drawing.strokes.empty() || !(out.tolerance > 0)) return out;
  const geometry::SegmentIndex2 index(drawing.strokes, drawing.closed);
  const Context c{drawing, index, out.tolerance, options.end_zone * out.tolerance};
  for (std::size_t i = 0; i < drawing.strokes.size(); ++i) {
    if (drawing.closed[i]) continue;
    for (bool at_end : {false, true}) classify_end(c, {static_cast<int>(i), at_end}, out);
  }
  dedupe_end_joins(out.end_joins);
  find_crossings(c, out);
  return out;
}

}  // namespace sketchlift::sketch
