#include "core/geometry/segment_index2.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "core/geometry/polyline2.h"

namespace sketchlift::geometry {
namespace {

constexpr int kMaxCellsPerAxis = 2048;

double clamp_unit(double u) { return std::clamp(u, 0.0, 1.0); }

}  // namespace

SegmentIndex2::SegmentIndex2(const std::vector<Polyline2>& lines, const std::vector<bool>& closed)
    : lines_(lines), closed_(closed) {
  closed_.resize(lines_.size(), false);
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  double total = 0;
  std::size_t segments = 0;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    arcs_.push_back(arc_lengths(lines_[i], closed_[i]));
    for (const Vec2& p : lines_[i]) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (lines_[i].size() >= 2) {
      total += arcs_.back().back();
      segments += closed_[i] ? lines_[i].size() : lines_[i].size() - 1;
    }
  }
  if (segments == 0) {
    cells_.resize(1);
    return;
  }
  const Vec2 extent = (hi - lo).cwiseMax(Vec2::Constant(1e-12));
  const double mean = total / static_cast<double>(segments);
  // Cells about twice the mean segment, but never more than kMaxCellsPerAxis^2 of them or
  // ~4 per segment, so memory stays O(segments).
  const double by_count = std::sqrt(extent.x() * extent.y() / (4.0 * static_cast<double>(segments)));
  cell_ = std::max({2.0 * mean, by_count, extent.maxCoeff() / kMaxCellsPerAxis, 1e-12});
  origin_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)) + 1);
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const auto& line = lines_[i];
    if (line.size() < 2) continue;
    const std::size_t count = closed_[i] ? line.size() : line.size() - 1;
    for (std::size_t k = 0; k < count; ++k) {
      const SegmentRef ref{static_cast<int>(i), static_cast<int>(k)};
      const Vec2 a = seg_a(ref), b = seg_b(ref);
      int i0, j0, i1, j1;
      cell_range(a.cwiseMin(b), a.cwiseMax(b), i0, j0, i1, j1);
      for (int cj = j0; cj <= j1; ++cj)
        for (int ci = i0; ci <= i1; ++ci)
          cells_[static_cast<std::size_t>(cj) * nx_ + ci].push_back(ref);
    }
  }
}

Vec2 SegmentIndex2::seg_a(const SegmentRef& r) const {
  return lines_[r.polyline][static_cast<std::size_t>(r.segment)];
}

Vec2 SegmentIndex2::seg_b(const SegmentRef& r) const {
  const auto& line = lines_[r.polyline];
  return line[(static_cast<std::size_t>(r.segment) + 1) % line.size()];
}

void SegmentIndex2::cell_range(const Vec2& lo, const Vec2& hi, int& i0, int& j0, int& i1,
                               int& j1) const {
  auto cx = [&](double x) { return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_)), 0, nx_ - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_)), 0, ny_ - 1); };
  i0 = cx(lo.x());
  i1 = cx(hi.x());
  j0 = cy(lo.y());
  j1 = cy(hi.y());
}

PolylineHit SegmentIndex2::hit_on(const SegmentRef& ref, double u, double t) const {
  const Vec2 a = seg_a(ref), b = seg_b(ref);
  const auto& arc = arcs_[ref.polyline];
  const double seg_len = arc[static_cast<std::size_t>(ref.segment) + 1] - arc[static_cast<std::size_t>(ref.segment)];
  return {ref.polyline, ref.segment, arc[static_cast<std::size_t>(ref.segment)] + u * seg_len, t, a + u * (b - a)};
}

template <class Visit>
bool SegmentIndex2::march_ray(const Vec2& o, const Vec2& d, double max_t, Visit&& visit) const {
  if (!(max_t > 0)) return false;
  // Clip the ray to the grid's box (slabs), then march it in half-cell steps.
  const Vec2 lo = origin_, hi = origin_ + Vec2(nx_ * cell_, ny_ * cell_);
  double t0 = 0.0, t1 = max_t;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-300) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return false;
      continue;
    }
    double a = (lo[axis] - o[axis]) / d[axis], b = (hi[axis] - o[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return false;
  const double step = cell_ * 0.5;
  int last_i0 = -1, last_j0 = -1;
  for (double t = t0;; t = std::min(t + step, t1)) {
    const Vec2 p = o + t * d;
    int i0, j0, i1, j1;
    cell_range(p - Vec2::Constant(step), p + Vec2::Constant(step), i0, j0, i1, j1);
    if (i0 != last_i0 || j0 != last_j0) {
      last_i0 = i0;
      last_j0 = j0;
      for (int cj = j0; cj <= j1; ++cj)
        for (int ci = i0; ci <= i1; ++ci)
          for (const SegmentRef& ref : cells_[static_cast<std::size_t>(cj) * nx_ + ci])
            if (visit(ref)) return true;
    }
    if (t >= t1) break;
  }
  return false;
}

std::vector<PolylineHit> SegmentIndex2::ray_hits(const Vec2& o, const Vec2& d, double max_t) const {
  std::vector<PolylineHit> hits;
  std::set<std::pair<int, int>> seen;
  march_ray(o, d, max_t, [&](const SegmentRef& ref) {
    if (!seen.insert({ref.polyline, ref.segment}).second) return false;
    if (auto h = ray_segment(o, d, seg_a(ref), seg_b(ref)); h && h->t <= max_t) hits.push_back(hit_on(ref, h->u, h->t));
    return false;
  });
  std::sort(hits.begin(), hits.end(), [](const PolylineHit& a, const PolylineHit& b) {
    return std::tie(a.t, a.polyline, a.segment) < std::tie(b.t, b.polyline, b.segment);
  });
  return hits;
}

bool SegmentIndex2::ray_crosses(const Vec2& o, const Vec2& d, double max_t) const {
  return march_ray(o, d, max_t, [&](const SegmentRef& ref) {
    const auto h = ray_segment(o, d, seg_a(ref), seg_b(ref));
    return h && h->t <= max_t;
  });
}

std::vector<PolylineHit> SegmentIndex2::within(const Vec2& p, double radius) const {
  std::vector<PolylineHit> hits;
  if (!(radius >= 0)) return hits;
  int i0, j0, i1, j1;
  cell_range(p - Vec2::Constant(radius), p + Vec2::Constant(radius), i0, j0, i1, j1);
  std::set<std::pair<int, int>> seen;
  for (int cj = j0; cj <= j1; ++cj)
    for (int ci = i0; ci <= i1; ++ci)
      for (const SegmentRef& ref : cells_[static_cast<std::size_t>(cj) * nx_ + ci]) {
        if (!seen.insert({ref.polyline, ref.segment}).second) continue;
        const Vec2 a = seg_a(ref), b = seg_b(ref), ab = b - a;
        const double l2 = ab.squaredNorm();
        const double u = l2 > 0 ? clamp_unit((p - a).dot(ab) / l2) : 0.0;
        const double dist = (a + u * ab - p).norm();
        if (dist <= radius) hits.push_back(hit_on(ref, u, dist));
      }
  std::sort(hits.begin(), hits.end(), [](const PolylineHit& a, const PolylineHit& b) {
    return std::tie(a.t, a.polyline, a.segment) < std::tie(b.t, b.polyline, b.segment);
  });
  return hits;
}

PolylineHit SegmentIndex2::nearest(const Vec2& p, double radius) const {
  auto hits = within(p, radius);
  return hits.empty() ? PolylineHit{} : hits.front();
}

}  // namespace sketchlift::geometry
