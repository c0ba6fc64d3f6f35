// core/quad/polychord_merge.cpp — merging of smooth adjacent poly-chords (thesis 3.2.2).
#include "core/quad/polychord_merge.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace sketchlift::quad {
namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  if (!(a.norm() > 0) || !(b.norm() > 0)) return 0;
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

/// Turn of the loop at arc position s: angle between the chords s-w -> s and s -> s+w.
double turn_at(const ClosedCurve& c, double s, double w) {
  const Vec3 p = c.at(s);
  return angle_deg(p - c.at(s - w), c.at(s + w) - p);
}

struct Candidate {
  int i = -1, j = -1;  ///< merge i with i+1 and j-1 with j (partner[i] == j)
  double turn = 0;     ///< the larger of the two joins' turns
};

}  // namespace

PolychordMerge merge_smooth_polychords(const ClosedCurve& curve, const Segmentation& seg,
                                       const std::vector<int>& partner,
                                       const std::vector<Vec3>& corners,
                                       const PolychordMergeOptions& options) {
  PolychordMerge out;
  out.segmentation = seg;
  out.partner = partner;
  out.segment_of.resize(static_cast<size_t>(seg.size()));
  std::iota(out.segment_of.begin(), out.segment_of.end(), 0);
  if (!options.enabled || static_cast<int>(partner.size()) != seg.size()) return out;
  for (int p : partner)
    if (p < 0) return out;
  const double len = curve.length();
  const double tol = 1e-9 * len;
  const Vec3 normal = curve.area_normal();
  auto locked = [&](int k) {
    return !out.segmentation.locked.empty() && out.segmentation.locked[static_cast<size_t>(k)];
  };
  auto is_corner = [&](double s) {
    const Vec3 p = curve.at(s);
    for (const Vec3& c : corners)
      if ((c - p).norm() <= tol) return true;
    return false;
  };
  for (;;) {
    const Segmentation& cur = out.segmentation;
    const std::vector<int>& part = out.partner;
    const int n = cur.size();
    if (n < 6) break;
    // Turn at the join where segment k ends and k+1 starts.
    auto join_turn = [&](int k) {
      const int k1 = (k + 1) % n;
      const double w = std::min({options.window * len, 0.5 * cur.length_of(k, len),
                                 0.5 * cur.length_of(k1, len)});
      return turn_at(curve, cur.start(k1), w);
    };
    auto near_linear = [&](int k) {  // segments k and k+1 together
      const double s0 = cur.start(k);
      const double s1 = s0 + cur.length_of(k, len) + cur.length_of((k + 1) % n, len);
      return chord_deviation(curve, normal, s0, s1).ratio <= options.max_chord_deviation;
    };
    Candidate best;
    for (int i = 0; i < n; ++i) {
      const int j = part[static_cast<size_t>(i)];
      const int i1 = (i + 1) % n, j1 = (j + n - 1) % n;
      if (i1 == j || part[static_cast<size_t>(i1)] != j1) continue;
      if (locked(i) || locked(i1) || locked(j1) || locked(j)) continue;
      if (is_corner(cur.start(i1)) || is_corner(cur.start(j))) continue;
      const double turn = std::max(join_turn(i), join_turn(j1));
      if (!(turn < options.max_turn_deg)) continue;
      if (best.i >= 0 && !(turn < best.turn)) continue;
      if (!near_linear(i) || !near_linear(j1)) continue;
      best = {i, j, turn};
    }
    if (best.i < 0) break;
    // Drop the breaks starting i+1 and j; every segment joins the one whose start is the
    // last kept break at or before its own.
    const int drop_a = (best.i + 1) % n, drop_b = best.j;
    Segmentation next;
    std::vector<int> new_index(static_cast<size_t>(n), -1);
    for (int k = 0; k < n; ++k) {
      if (k == drop_a || k == drop_b) continue;
      new_index[static_cast<size_t>(k)] = next.size();
      next.breaks.push_back(cur.start(k));
      next.locked.push_back(locked(k) ? 1 : 0);
    }
    std::vector<int> map(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      int b = k;
      while (new_index[static_cast<size_t>(b)] < 0) b = (b + n - 1) % n;
      map[static_cast<size_t>(k)] = new_index[static_cast<size_t>(b)];
    }
    std::vector<int> np(static_cast<size_t>(next.size()), -1);
    for (int k = 0; k < n; ++k) np[static_cast<size_t>(map[static_cast<size_t>(k)])] = map[static_cast<size_t>(part[static_cast<size_t>(k)])];
    for (int& s : out.segment_of) s = map[static_cast<size_t>(s)];
    out.segmentation = std::move(next);
    out.partner = std::move(np);
    ++out.merges;
  }
  return out;
}

}  // namespace sketchlift::quad
