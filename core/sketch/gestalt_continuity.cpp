#include "core/sketch/gestalt_continuity.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "core/geometry/polyline2.h"

namespace sketchlift::sketch {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

double diagonal(const Drawing& drawing) {
  const Rect2 box = bounding_box(drawing);
  return std::hypot(box.width, box.height);
}

}  // namespace

ContinuityAngles continuity_angles(const Vec2& a, const Vec2& out_a, const Vec2& b,
                                   const Vec2& out_b) {
  const Vec2 chord = b - a;
  if (chord.norm() <= 1e-12 * std::max({1.0, a.norm(), b.norm()}))
    return {0.0, degrees(geometry::angle_between(out_a, -out_b))};
  return {degrees(geometry::angle_between(out_a, chord)),
          degrees(geometry::angle_between(out_b, -chord))};
}

bool gestalt_continuous(const Vec2& a, const Vec2& out_a, const Vec2& b, const Vec2& out_b,
                        double max_angle_degrees) {
  const ContinuityAngles angles = continuity_angles(a, out_a, b, out_b);
  return angles.at_a < max_angle_degrees && angles.at_b < max_angle_degrees;
}

EndFrame end_frame(const Polyline2& stroke, bool at_end, double tangent_length) {
  EndFrame frame;
  if (stroke.empty()) return frame;
  const auto arc = geometry::arc_lengths(stroke);
  const double total = arc.back();
  const double reach = std::min(std::max(tangent_length, 0.0), total);
  frame.point = at_end ? stroke.back() : stroke.front();
  const Vec2 inner = geometry::point_at(stroke, arc, at_end ? total - reach : reach);
  Vec2 out = frame.point - inner;
  if (out.norm() <= 0 && stroke.size() >= 2)
    out = at_end ? Vec2(stroke.back() - stroke[stroke.size() - 2]) : Vec2(stroke[0] - stroke[1]);
  if (out.norm() > 0) frame.outward = out.normalized();
  return frame;
}

std::vector<GestaltBridge> gestalt_bridges(const Drawing& drawing, const GestaltOptions& options) {
  const double diag = diagonal(drawing);
  const double tangent = options.tangent_length > 0 ? options.tangent_length : 0.02 * diag;
  const double max_gap = options.max_gap_fraction * diag;
  std::vector<StrokeEnd> ends;
  std::vector<EndFrame> frames;
  for (std::size_t i = 0; i < drawing.strokes.size(); ++i) {
    if (drawing.closed[i]) continue;
    for (bool at_end : {false, true}) {
      ends.push_back({static_cast<int>(i), at_end});
      frames.push_back(end_frame(drawing.strokes[i], at_end, tangent));
    }
  }
  std::vector<GestaltBridge> candidates;
  for (std::size_t p = 0; p < ends.size(); ++p)
    for (std::size_t q = p + 1; q < ends.size(); ++q) {
      if (ends[p].stroke == ends[q].stroke &&
          geometry::length(drawing.strokes[static_cast<std::size_t>(ends[p].stroke)]) <= max_gap)
        continue;  // a short stroke "continuing into itself" is no bridge
      const double gap = (frames[p].point - frames[q].point).norm();
      if (gap > max_gap) continue;
      const ContinuityAngles angles =
          continuity_angles(frames[p].point, frames[p].outward, frames[q].point, frames[q].outward);
      if (angles.at_a < options.max_angle_degrees && angles.at_b < options.max_angle_degrees)
        candidates.push_back({ends[p], ends[q], gap, angles});
    }
  std::sort(candidates.begin(), candidates.end(), [](const GestaltBridge& x, const GestaltBridge& y) {
    const double mx = std::max(x.angles.at_a, x.angles.at_b), my = std::max(y.angles.at_a, y.angles.at_b);
    return std::tie(mx, x.gap, x.a.stroke, x.a.at_end, x.b.stroke, x.b.at_end) <
           std::tie(my, y.gap, y.a.stroke, y.a.at_end, y.b.stroke, y.b.at_end);
  });
  std::vector<GestaltBridge> chosen;
  std::vector<bool> used(ends.size() * 2, false);
  auto slot = [](const StrokeEnd& e) { return static_cast<std::size_t>(2 * e.stroke + (e.at_end ? 1 : 0)); };
  used.resize(2 * drawing.strokes.size(), false);
  for (const GestaltBridge& b : candidates) {
    if (used[slot(b.a)] || used[slot(b.b)]) continue;
    used[slot(b.a)] = used[slot(b.b)] = true;
    chosen.push_back(b);
  }
  return chosen;
}

}  // namespace sketchlift::sketch
