#include "core/quad/overtraced_strokes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace sketchlift::quad {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// A stroke runs alongside itself only where the two stretches are this many tolerances
/// apart along it (nearer ones are neighbouring samples, or the turn of a hairpin).
constexpr double kSelfSeparation = 4.0;

/// Per curve: arc length and local sample spacing (mean of the adjacent segment lengths)
/// at every sample.
struct Sampling {
  std::vector<std::vector<double>> arc, spacing;
};

Sampling sampling_of(const CurveNetwork& net) {
  Sampling s;
  for (const Curve& c : net.curves) {
    const Polyline3& p = c.points;
    std::vector<double> arc(p.size(), 0), sp(p.size(), 0);
    for (std::size_t i = 1; i < p.size(); ++i) arc[i] = arc[i - 1] + (p[i] - p[i - 1]).norm();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, p.size() - 1);
      sp[i] = (arc[b] - arc[a]) / static_cast<double>(std::max<std::size_t>(1, b - a));
    }
    s.arc.push_back(std::move(arc));
    s.spacing.push_back(std::move(sp));
  }
  return s;
}

/// Segments of every curve, hashed by the cells of points spaced half a cell along them, so
/// a point within `cell` / 1.5 of a segment finds it among the 27 cells around it.
class SegmentGrid {
 public:
  SegmentGrid(const CurveNetwork& net, double cell) : cell_(cell) {
    for (std::size_t c = 0; c < net.curves.size(); ++c) {
      const Polyline3& p = net.curves[c].points;
      for (std::size_t j = 0; j + 1 < p.size(); ++j) {
        const int steps = std::max(1, static_cast<int>(std::ceil((p[j + 1] - p[j]).norm() / (0.5 * cell))));
        long long last = std::numeric_limits<long long>::min();
        for (int k = 0; k <= steps; ++k) {
          const long long key = pack(p[j] + (p[j + 1] - p[j]) * (static_cast<double>(k) / steps));
          if (key == last) continue;
          last = key;
          cells_[key].push_back({static_cast<int>(c), static_cast<int>(j)});
        }
      }
    }
  }
  /// Calls f(curve, segment) for the segments hashed in the 27 cells around p (a segment
  /// may come more than once).
  template <class F>
  void near(const Vec3& p, F&& f) const {
    const long long x = coord(p.x()), y = coord(p.y()), z = coord(p.z());
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(x + dx, y + dy, z + dz));
          if (it == cells_.end()) continue;
          for (const auto& [c, j] : it->second) f(c, j);
        }
  }

 private:
  long long coord(double v) const { return static_cast<long long>(std::floor(v / cell_)); }
  static long long pack(long long x, long long y, long long z) {
    return (x & 0x1fffff) | ((y & 0x1fffff) << 21) | ((z & 0x1fffff) << 42);
  }
  long long pack(const Vec3& p) const { return pack(coord(p.x()), coord(p.y()), coord(p.z())); }
  double cell_;
  std::unordered_map<long long, std::vector<std::pair<int, int>>> cells_;
};

/// The closest point of another curve that runs alongside sample i of curve a.
struct Near {
  int curve = -1;
  double distance = std::numeric_limits<double>::infinity();
  double radius = 0;  ///< the tolerance that applied
  double s = 0;       ///< arc length of the closest point on that curve
  Vec3 point = Vec3::Zero();
};

/// One run of curve `a` alongside curve `b`: samples i0..i1 of a.
struct Run {
  int a = -1, b = -1;
  int i0 = 0, i1 = 0;
  double length = 0;  ///< along a
  double distance = 0;  ///< mean distance between the strokes
  double radius = 0;    ///< mean tolerance that applied
};

std::vector<Near> alongside(const CurveNetwork& net, const Sampling& smp, const SegmentGrid& grid, int a,
                            const OvertraceOptions& o) {
  const Polyline3& p = net.curves[static_cast<std::size_t>(a)].points;
  const std::size_t n = p.size();
  const double cos_max = std::cos(o.max_angle_degrees * kPi / 180);
  const bool closed = p.front() == p.back();
  std::vector<Near> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 t = p[std::min(i + 1, n - 1)] - p[i == 0 ? 0 : i - 1];
    if (t.norm() <= 0) continue;
    const Vec3 ta = t.normalized();
    grid.near(p[i], [&](int c, int j) {
      if (c == a && closed) return;
      const Polyline3& q = net.curves[static_cast<std::size_t>(c)].points;
      const Vec3 d = q[static_cast<std::size_t>(j) + 1] - q[static_cast<std::size_t>(j)];
      const double l2 = d.squaredNorm();
      if (l2 <= 0) return;
      const double u = std::clamp((p[i] - q[static_cast<std::size_t>(j)]).dot(d) / l2, 0.0, 1.0);
      const Vec3 x = q[static_cast<std::size_t>(j)] + u * d;
      const double dist = (x - p[i]).norm();
      double radius = o.spacings * std::max(smp.spacing[static_cast<std::size_t>(a)][i], std::sqrt(l2));
      if (o.max_distance > 0) radius = std::min(radius, o.max_distance);
      if (dist > radius || dist >= out[i].distance) return;
      if (std::abs(ta.dot(d) / std::sqrt(l2)) < cos_max) return;
      const auto& arc = smp.arc[static_cast<std::size_t>(c)];
      const double at = arc[static_cast<std::size_t>(j)] + u * (arc[static_cast<std::size_t>(j) + 1] - arc[static_cast<std::size_t>(j)]);
      if (c == a && std::abs(at - smp.arc[static_cast<std::size_t>(a)][i]) < kSelfSeparation * radius) return;
      out[i] = {c, dist, radius, at, x};
    });
  }
  return out;
}

/// Maximal runs of consecutive samples of `a` alongside one curve, long enough and matched
/// by a stretch of that curve of similar length.
std::vector<Run> runs_of(const CurveNetwork& net, const Sampling& smp, int a, const std::vector<Near>& near,
                         const OvertraceOptions& o) {
  std::vector<Run> out;
  const auto& arc = smp.arc[static_cast<std::size_t>(a)];
  const std::size_t n = near.size();
  for (std::size_t i = 0; i < n;) {
    if (near[i].curve < 0) { ++i; continue; }
    std::size_t k = i;
    double radius = 0, dist = 0;
    while (k < n && near[k].curve == near[i].curve) {
      radius += near[k].radius;
      dist += near[k].distance;
      ++k;
    }
    const int m = static_cast<int>(k - i);
    Run r{a, near[i].curve, static_cast<int>(i), static_cast<int>(k - 1), arc[k - 1] - arc[i], dist / m, radius / m};
    const double along_b = std::abs(near[k - 1].s - near[i].s);
    const bool b_closed = net.curves[static_cast<std::size_t>(r.b)].points.front() ==
                          net.curves[static_cast<std::size_t>(r.b)].points.back();
    const double b_length = smp.arc[static_cast<std::size_t>(r.b)].back();
    const bool wraps = b_closed && along_b > 0.5 * b_length;  // crosses b's closure: left alone
    const double lo = std::min(near[i].s, near[k - 1].s), hi = std::max(near[i].s, near[k - 1].s);
    const bool overlaps = r.b == a && !(arc[k - 1] < lo || arc[i] > hi);
    if (m >= 3 && r.length >= o.min_length * r.radius && !wraps && !overlaps && along_b >= 0.5 * r.length &&
        along_b <= 2 * r.length)
      out.push_back(r);
    i = k;
  }
  return out;
}

double length_of(const Polyline3& q) {
  double len = 0;
  for (std::size_t i = 1; i < q.size(); ++i) len += (q[i] - q[i - 1]).norm();
  return len;
}

/// What is left of curve b once its stretch [lo, hi] (arc length) is taken by the run: up to
/// two pieces, the first ending at `at_lo`, the second starting at `at_hi`; pieces not longer
/// than `min_piece` are dropped.
std::vector<Polyline3> remainder(const Polyline3& p, const std::vector<double>& arc, double lo, double hi,
                                 const Vec3& at_lo, const Vec3& at_hi, double min_piece) {
  Polyline3 before, after;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (arc[i] < lo) before.push_back(p[i]);
    if (arc[i] > hi) after.push_back(p[i]);
  }
  before.push_back(at_lo);
  after.insert(after.begin(), at_hi);
  std::vector<Polyline3> pieces;
  const bool closed = p.front() == p.back();
  if (closed) {  // one piece from at_hi round the closure to at_lo
    Polyline3 loop = after;
    loop.insert(loop.end(), before.begin() + (before.size() > 1 ? 1 : 0), before.end());
    pieces.push_back(std::move(loop));
  } else {
    pieces.push_back(std::move(before));
    pieces.push_back(std::move(after));
  }
  std::vector<Polyline3> out;
  for (Polyline3& q : pieces)
    if (q.size() >= 2 && length_of(q) > min_piece) out.push_back(std::move(q));
  return out;
}

/// What is left of an open stroke `p` that runs alongside itself: its run r (samples, already
/// on the midline) stays, its stretch [lo, hi] (arc length) that the run matched goes. The
/// pieces between, in stroke order, end on the run's ends. A short turn of a hairpin (the
/// stretch from the run's end back to it, `forward` false) keeps only its half out to the tip,
/// joined to the run. Pieces not longer than the tolerance are dropped.
std::vector<Polyline3> self_remainder(const Polyline3& p, const std::vector<double>& arc, const Run& r,
                                      double lo, double hi, bool forward) {
  const std::size_t i0 = static_cast<std::size_t>(r.i0), i1 = static_cast<std::size_t>(r.i1);
  const Vec3 start = p[i0], end = p[i1];
  const Vec3 at_lo = forward ? start : end, at_hi = forward ? end : start;
  std::vector<Polyline3> pieces(3);
  std::size_t turn = 1;  // index of the piece between the run and its match
  if (arc[i1] < lo) {    // the run, the turn, then the rest after the match
    for (std::size_t k = 0; k <= i1; ++k) pieces[0].push_back(p[k]);
    pieces[1].push_back(end);
    for (std::size_t k = i1 + 1; k < p.size() && arc[k] < lo; ++k) pieces[1].push_back(p[k]);
    pieces[1].push_back(at_lo);
    pieces[2].push_back(at_hi);
    for (std::size_t k = 0; k < p.size(); ++k)
      if (arc[k] > hi) pieces[2].push_back(p[k]);
  } else {  // the part before the match, the turn, then the run and what follows it
    for (std::size_t k = 0; k < p.size() && arc[k] < lo; ++k) pieces[0].push_back(p[k]);
    pieces[0].push_back(at_lo);
    pieces[1].push_back(at_hi);
    for (std::size_t k = 0; k < i0; ++k)
      if (arc[k] > hi) pieces[1].push_back(p[k]);
    pieces[1].push_back(start);
    for (std::size_t k = i0; k < p.size(); ++k) pieces[2].push_back(p[k]);
  }
  if (!forward && length_of(pieces[turn]) < 3 * kSelfSeparation * r.radius) {
    // A hairpin's turn: its half out to the tip continues the run, the way back goes.
    const Polyline3& t = pieces[turn];
    const bool run_first = arc[i1] < lo;
    const Vec3 from = run_first ? t.front() : t.back();
    std::size_t tip = 0;
    for (std::size_t k = 1; k < t.size(); ++k)
      if ((t[k] - from).squaredNorm() > (t[tip] - from).squaredNorm()) tip = k;
    if (run_first) {
      pieces[0].insert(pieces[0].end(), t.begin() + 1, t.begin() + static_cast<std::ptrdiff_t>(tip) + 1);
    } else {
      pieces[2].insert(pieces[2].begin(), t.begin() + static_cast<std::ptrdiff_t>(tip), t.end() - 1);
    }
    pieces[turn].clear();
  }
  std::vector<Polyline3> out;
  for (Polyline3& q : pieces)
    if (q.size() >= 2 && length_of(q) > r.radius) out.push_back(std::move(q));
  return out;
}

/// One pass: every run found, the longest first, each curve changed at most once. Returns
/// the distances of the runs merged.
std::vector<double> consolidate_pass(CurveNetwork& net, const OvertraceOptions& o) {
  const Sampling smp = sampling_of(net);
  double max_radius = 0;  // the largest tolerance alongside() can apply
  for (const Curve& c : net.curves)
    for (std::size_t i = 1; i < c.points.size(); ++i)
      max_radius = std::max(max_radius, o.spacings * (c.points[i] - c.points[i - 1]).norm());
  if (o.max_distance > 0) max_radius = std::min(max_radius, o.max_distance);
  if (max_radius <= 0) return {};
  const SegmentGrid grid(net, 1.5 * max_radius);
  std::vector<Run> runs;
  std::vector<std::vector<Near>> near(net.curves.size());
  for (std::size_t a = 0; a < net.curves.size(); ++a) {
    near[a] = alongside(net, smp, grid, static_cast<int>(a), o);
    for (const Run& r : runs_of(net, smp, static_cast<int>(a), near[a], o)) runs.push_back(r);
  }
  std::stable_sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) { return x.length > y.length; });
  std::vector<char> touched(net.curves.size(), 0);
  std::vector<std::vector<Polyline3>> replaced(net.curves.size());
  std::vector<char> is_replaced(net.curves.size(), 0);
  std::vector<double> merged;
  for (const Run& r : runs) {
    const std::size_t a = static_cast<std::size_t>(r.a), b = static_cast<std::size_t>(r.b);
    if (touched[a] || touched[b]) continue;
    touched[a] = touched[b] = 1;
    Polyline3& pa = net.curves[a].points;
    const bool a_closed = pa.front() == pa.back();
    for (int i = r.i0; i <= r.i1; ++i) {
      const Near& x = near[a][static_cast<std::size_t>(i)];
      pa[static_cast<std::size_t>(i)] = 0.5 * (pa[static_cast<std::size_t>(i)] + x.point);
    }
    if (a_closed) {  // keep the closure exact
      if (r.i0 == 0) pa.back() = pa.front();
      if (r.i1 == static_cast<int>(pa.size()) - 1) pa.front() = pa.back();
    }
    const Near& first = near[a][static_cast<std::size_t>(r.i0)];
    const Near& last = near[a][static_cast<std::size_t>(r.i1)];
    const bool forward = last.s >= first.s;
    const Vec3 start = pa[static_cast<std::size_t>(r.i0)], end = pa[static_cast<std::size_t>(r.i1)];
    const double lo = std::min(first.s, last.s), hi = std::max(first.s, last.s);
    replaced[b] = a == b ? self_remainder(pa, smp.arc[a], r, lo, hi, forward)
                         : remainder(net.curves[b].points, smp.arc[b], lo, hi, forward ? start : end,
                                     forward ? end : start, r.radius);
    is_replaced[b] = 1;
    merged.push_back(r.distance);
  }
  if (merged.empty()) return merged;
  std::vector<Curve> curves;
  std::vector<std::string> ids;
  for (const Curve& c : net.curves) ids.push_back(c.id);
  auto unique_id = [&](std::string id) {
    while (std::find(ids.begin(), ids.end(), id) != ids.end()) id += "'";
    ids.push_back(id);
    return id;
  };
  for (std::size_t c = 0; c < net.curves.size(); ++c) {
    if (!is_replaced[c]) {
      curves.push_back(std::move(net.curves[c]));
      continue;
    }
    for (std::size_t k = 0; k < replaced[c].size(); ++k)
      curves.push_back({k == 0 ? net.curves[c].id : unique_id(net.curves[c].id), std::move(replaced[c][k])});
  }
  net.curves = std::move(curves);
  return merged;
}

}  // namespace

OvertraceResult consolidate_overtraced_strokes(CurveNetwork& network, const OvertraceOptions& options) {
  OvertraceResult out;
  if (!(options.spacings > 0)) return out;
  std::vector<double> distances;
  for (int pass = 0; pass < 64; ++pass) {
    const std::vector<double> merged = consolidate_pass(network, options);
    if (merged.empty()) break;
    distances.insert(distances.end(), merged.begin(), merged.end());
  }
  out.merged_runs = static_cast<int>(distances.size());
  if (!distances.empty()) {
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2), distances.end());
    out.distance = distances[distances.size() / 2];
  }
  return out;
}

}  // namespace sketchlift::quad
