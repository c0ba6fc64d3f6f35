// core/quad/segmentation.cpp — initial segmentation (thesis 3.2.1).
#include "core/quad/segmentation.h"

#include <algorithm>
#include <cmath>

namespace sketchlift::quad {
namespace {

double distance_to_line(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  if (!(len2 > 0)) return (p - a).norm();
  return (p - a - d * ((p - a).dot(d) / len2)).norm();
}

}  // namespace

ChordDeviation chord_deviation(const ClosedCurve& c, const Vec3& normal, double s0, double s1) {
  // Measured in the loop's best-fit plane: bending that follows the surface out of that
  // plane (the sides of a cylinder piece) does not blur bridge directions.
  auto flat = [&](const Vec3& p) -> Vec3 { return p - p.dot(normal) * normal; };
  const Vec3 a = flat(c.at(s0)), b = flat(c.at(s1));
  const double chord = (b - a).norm();
  std::vector<double> params = c.piece_params(s0, s1);
  // Also look between sparse input points.
  for (int k = 1; k < 16; ++k) params.push_back(s0 + (s1 - s0) * k / 16.0);
  ChordDeviation best;
  double best_d = -1;
  for (double s : params) {
    if (s <= s0 || s >= s1) continue;
    const Vec3 p = flat(c.at(s));
    const double d = chord > 1e-12 * (s1 - s0) ? distance_to_line(p, a, b) : (p - a).norm();
    if (d > best_d + 1e-15) { best_d = d; best.at = s; }
  }
  best.ratio = chord > 1e-12 * (s1 - s0) ? best_d / chord : 1e300;
  return best;
}

double Segmentation::end(int k, double length) const {
  const size_t n = breaks.size();
  if (static_cast<size_t>(k) + 1 < n) return breaks[static_cast<size_t>(k) + 1];
  return breaks[0] + length;
}

Segmentation split_segment(const Segmentation& s, int k, double at, double length) {
  Segmentation out = s;
  const double wrapped = std::fmod(at, length);
  out.breaks.push_back(wrapped < 0 ? wrapped + length : wrapped);
  const char lock = s.locked.empty() ? 0 : s.locked[static_cast<size_t>(k)];
  std::vector<std::pair<double, char>> items;
  for (size_t i = 0; i < s.breaks.size(); ++i)
    items.push_back({s.breaks[i], s.locked.empty() ? char(0) : s.locked[i]});
  items.push_back({out.breaks.back(), lock});
  std::sort(items.begin(), items.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  out.breaks.clear();
  out.locked.clear();
  for (const auto& [b, l] : items) { out.breaks.push_back(b); out.locked.push_back(l); }
  return out;
}

Segmentation initial_segmentation(const ClosedCurve& curve, const std::vector<int>& joins,
                                  const SegmentationOptions& options) {
  const double len = curve.length();
  const Corners corners = find_corners(curve.points, joins, options.corners);
  Segmentation seg;
  for (int k : corners.samples) seg.breaks.push_back(curve.arc[static_cast<size_t>(k)]);
  if (seg.breaks.empty()) {
    // No corner: start at the curvature maximum (thesis 3.4), split half-way round below.
    const std::vector<double> turn = turning_angles(curve.points, options.corners.window * len);
    const int k = static_cast<int>(std::max_element(turn.begin(), turn.end()) - turn.begin());
    seg.breaks.push_back(curve.arc[static_cast<size_t>(k)]);
  }
  seg.locked.assign(seg.breaks.size(), 0);
  if (seg.size() == 1) seg = split_segment(seg, 0, seg.breaks[0] + len / 2, len);

  // Near-linear refinement: split at the farthest point until every chord fits.
  const double min_len = options.min_segment_fraction * len;
  const Vec3 normal = curve.area_normal();
  for (int guard = 0; guard < 64; ++guard) {
    int worst = -1;
    ChordDeviation worst_f;
    for (int k = 0; k < seg.size(); ++k) {
      const double s0 = seg.start(k), s1 = seg.end(k, len);
      if (s1 - s0 < 2 * min_len) continue;
      ChordDeviation f = chord_deviation(curve, normal, s0, s1);
      f.at = std::clamp(f.at, s0 + min_len, s1 - min_len);
      if (f.ratio > options.max_chord_deviation && (worst < 0 || f.ratio > worst_f.ratio)) {
        worst = k;
        worst_f = f;
      }
    }
    if (worst < 0) break;
    seg = split_segment(seg, worst, worst_f.at, len);
  }
  return seg;
}

}  // namespace sketchlift::quad
