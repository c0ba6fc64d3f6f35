// core/gesture/contour_samples.cpp
#include "core/gesture/contour_samples.h"

#include <cmath>
#include <deque>

#include "core/geometry/polyline2.h"
#include "core/sketch/gestalt_continuity.h"
#include "core/union_find.h"

namespace sketchlift::gesture {

double ContourSamples::arc_between(int a, int b) const {
  const ContourSample& sa = samples[a];
  const ContourSample& sb = samples[b];
  const double d = std::abs(sa.s - sb.s);
  if (!closed[sa.stroke]) return d;
  return std::min(d, stroke_length[sa.stroke] - d);
}

ContourSamples contour_samples(const Drawing& drawing, const ContourSampleOptions& options) {
  ContourSamples out;
  out.bbox = bounding_box(drawing);
  out.diagonal = std::hypot(out.bbox.width, out.bbox.height);
  out.epsilon = options.epsilon_fraction * out.diagonal;
  const int n = static_cast<int>(drawing.strokes.size());
  out.closed = drawing.closed;

  // Bridged contours: strokes joined by Gestalt bridges; orientation signs by BFS (a bridge
  // from an end to a start keeps the direction, end-end or start-start reverses it).
  sketch::GestaltOptions g;
  g.max_angle_degrees = options.gestalt_degrees;
  const auto bridges = sketch::gestalt_bridges(drawing, g);
  out.bridges = static_cast<int>(bridges.size());
  UnionFind uf(n);
  std::vector<std::vector<std::pair<int, int>>> adjacent(n);  // (other stroke, relative sign)
  for (const auto& b : bridges) {
    if (b.a.stroke == b.b.stroke) continue;
    uf.unite(b.a.stroke, b.b.stroke);
    const int sign = b.a.at_end != b.b.at_end ? 1 : -1;
    adjacent[b.a.stroke].emplace_back(b.b.stroke, sign);
    adjacent[b.b.stroke].emplace_back(b.a.stroke, sign);
  }
  std::vector<int> orientation(n, 0);
  for (int s = 0; s < n; ++s) {
    if (orientation[s] != 0) continue;
    orientation[s] = 1;
    std::deque<int> queue{s};
    while (!queue.empty()) {
      const int a = queue.front();
      queue.pop_front();
      for (auto [b, sign] : adjacent[a])
        if (orientation[b] == 0) {
          orientation[b] = orientation[a] * sign;
          queue.push_back(b);
        }
    }
  }
  out.stroke_contour.resize(n);
  for (int s = 0; s < n; ++s) out.stroke_contour[s] = uf.find(s);
  const double touch = options.touch_fraction * out.epsilon;
  if (touch > 0)
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (drawing.closed[a] || drawing.closed[b] || drawing.strokes[a].empty() ||
            drawing.strokes[b].empty())
          continue;
        for (const Vec2& p : {drawing.strokes[a].front(), drawing.strokes[a].back()})
          for (const Vec2& q : {drawing.strokes[b].front(), drawing.strokes[b].back()})
            if ((p - q).norm() <= touch) uf.unite(a, b);
      }
  out.stroke_chain.resize(n);
  for (int s = 0; s < n; ++s) out.stroke_chain[s] = uf.find(s);

  out.stroke_samples.resize(n);
  out.stroke_length.resize(n);
  for (int s = 0; s < n; ++s) {
    const bool closed = drawing.closed[s];
    out.stroke_length[s] = geometry::length(drawing.strokes[s], closed);
    const geometry::Sampled sampled = geometry::resample(drawing.strokes[s], out.epsilon, closed);
    for (size_t k = 0; k < sampled.points.size(); ++k) {
      ContourSample c;
      c.point = sampled.points[k];
      const Vec2 t = sampled.tangents[k] * orientation[s];
      c.normal = Vec2(t.y(), -t.x());  // left of travel in x-right / y-down
      c.stroke = s;
      c.s = sampled.s[k];
      c.contour = out.stroke_contour[s];
      c.chain = out.stroke_chain[s];
      out.stroke_samples[s].push_back(static_cast<int>(out.samples.size()));
      out.samples.push_back(c);
      out.points.push_back(c.point);
    }
  }
  return out;
}

}  // namespace sketchlift::gesture
