#include "core/quad/corners.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sketchlift::quad {
namespace {

/// Arc-length table of a closed loop: arc[k] at sample k, total length at index n.
struct LoopArc {
  const Polyline3& pts;
  std::vector<double> arc;
  explicit LoopArc(const Polyline3& p) : pts(p), arc(p.size() + 1, 0.0) {
    const size_t n = p.size();
    for (size_t k = 0; k < n; ++k) arc[k + 1] = arc[k] + (p[(k + 1) % n] - p[k]).norm();
  }
  double length() const { return arc.back(); }
  /// Point at arc length s (taken modulo the length).
  Vec3 at(double s) const {
    const double len = length();
    s = std::fmod(s, len);
    if (s < 0) s += len;
    const size_t n = pts.size();
    size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    k = std::clamp<size_t>(k, 1, n) - 1;  // segment k .. k+1
    const double seg = arc[k + 1] - arc[k];
    const double t = seg > 0 ? (s - arc[k]) / seg : 0.0;
    return (1 - t) * pts[k] + t * pts[(k + 1) % n];
  }
};

double angle_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0) || !(nb > 0)) return 0;
  const double c = a.cross(b).norm(), d = a.dot(b);
  return std::atan2(c, d) * 180.0 / std::numbers::pi;
}

double turn_at(const LoopArc& la, size_t k, double window) {
  const double s = la.arc[k];
  const Vec3 behind = la.at(s - window), ahead = la.at(s + window);
  return angle_deg(la.pts[k] - behind, ahead - la.pts[k]);
}

/// Cyclic arc-length distance between two positions on a loop of length `len`.
double cyclic_distance(double a, double b, double len) {
  const double d = std::fabs(a - b);
  return std::min(d, len - d);
}

}  // namespace

std::vector<double> turning_angles(const Polyline3& loop, double window) {
  std::vector<double> out(loop.size(), 0.0);
  if (loop.size() < 3) return out;
  const LoopArc la(loop);
  for (size_t k = 0; k < loop.size(); ++k) out[k] = turn_at(la, k, window);
  return out;
}

Corners find_corners(const Polyline3& loop, const std::vector<int>& joins,
                     const CornerOptions& options) {
  Corners out;
  const size_t n = loop.size();
  if (n < 3) return out;
  const LoopArc la(loop);
  const double len = la.length();
  if (!(len > 0)) return out;
  std::vector<double> spacing;
  spacing.reserve(n);
  for (size_t k = 0; k < n; ++k) spacing.push_back(la.arc[k + 1] - la.arc[k]);
  std::nth_element(spacing.begin(), spacing.begin() + static_cast<std::ptrdiff_t>(n / 2), spacing.end());
  // Floored by the sample spacing, but never past a tenth of the loop (a coarse polygon's
  // corners are its vertices; a window of two sides would measure across the polygon).
  const double window =
      std::max(options.window * len, std::min(options.min_window_spacings * spacing[n / 2], 0.1 * len));
  const double join_window = options.join_window * window;

  struct Candidate {
    int sample;
    bool join;
    double turn;
  };
  std::vector<Candidate> candidates;
  std::vector<char> is_join(n, 0);
  for (int j : joins) {
    if (j >= 0 && static_cast<size_t>(j) < n) is_join[static_cast<size_t>(j)] = 1;
  }
  // Arc positions of the joins, so a join's window never reaches past half of either curve
  // meeting there (a thin cycle's short curves are shorter than the loop-relative window).
  std::vector<double> join_arc;
  for (size_t k = 0; k < n; ++k) {
    if (is_join[k]) join_arc.push_back(la.arc[k]);
  }
  auto local_join_window = [&](double s) {
    if (join_arc.size() < 2) return join_window;
    const auto it = std::lower_bound(join_arc.begin(), join_arc.end(), s);
    const size_t i = static_cast<size_t>(it - join_arc.begin());
    const double prev = join_arc[(i + join_arc.size() - 1) % join_arc.size()];
    const double next = join_arc[(i + 1) % join_arc.size()];
    const double back = std::fmod(s - prev + len, len), ahead = std::fmod(next - s + len, len);
    return std::min(join_window, 0.5 * std::min(back > 0 ? back : len, ahead > 0 ? ahead : len));
  };
  for (size_t k = 0; k < n; ++k) {
    if (is_join[k]) {
      const double t = turn_at(la, k, local_join_window(la.arc[k]));
      if (t > options.angle_threshold_deg) {
        candidates.push_back({static_cast<int>(k), true, t});
        continue;
      }
    }
    const double t = turn_at(la, k, window);
    if (t > options.angle_threshold_deg) candidates.push_back({static_cast<int>(k), false, t});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.join != b.join) return a.join;
    if (a.turn != b.turn) return a.turn > b.turn;
    return a.sample < b.sample;
  });
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates) {
    const double s = la.arc[static_cast<size_t>(c.sample)];
    bool suppressed = false;
    for (const Candidate& k : kept) {
      // Two turning joins are two curve ends: both kept unless closer than half the join
      // window; anything else is suppressed within the full window.
      const double radius = (c.join && k.join) ? 0.5 * join_window : window;
      if (cyclic_distance(s, la.arc[static_cast<size_t>(k.sample)], len) < radius) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(c);
  }
  std::sort(kept.begin(), kept.end(),
            [](const Candidate& a, const Candidate& b) { return a.sample < b.sample; });
  for (const Candidate& c : kept) {
    out.samples.push_back(c.sample);
    out.turn_deg.push_back(c.turn);
  }
  return out;
}

}  // namespace sketchlift::quad
