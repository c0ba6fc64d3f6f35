#include "core/geometry/polyline2.h"

#include <algorithm>
#include <cmath>

namespace sketchlift::geometry {
namespace {

std::size_t vertex(std::size_t i, std::size_t n) { return i % n; }

/// The segment containing arc length s: index i with arc[i] <= s <= arc[i+1].
std::size_t segment_of(const std::vector<double>& arc, double s) {
  auto it = std::upper_bound(arc.begin(), arc.end(), s);
  std::size_t i = it == arc.begin() ? 0 : static_cast<std::size_t>(it - arc.begin()) - 1;
  return std::min(i, arc.size() >= 2 ? arc.size() - 2 : 0);
}

double wrap_or_clamp(double s, double total, bool closed) {
  if (total <= 0) return 0;
  if (closed) {
    s = std::fmod(s, total);
    return s < 0 ? s + total : s;
  }
  return std::clamp(s, 0.0, total);
}

}  // namespace

std::vector<double> arc_lengths(const Polyline2& line, bool closed) {
  std::vector<double> arc;
  arc.reserve(line.size() + 1);
  double s = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i > 0) s += (line[i] - line[i - 1]).norm();
    arc.push_back(s);
  }
  if (closed && line.size() >= 2) arc.push_back(s + (line.front() - line.back()).norm());
  return arc;
}

double length(const Polyline2& line, bool closed) {
  const auto arc = arc_lengths(line, closed);
  return arc.empty() ? 0.0 : arc.back();
}

Vec2 point_at(const Polyline2& line, const std::vector<double>& arc, double s, bool closed) {
  if (line.empty()) return Vec2::Zero();
  if (line.size() == 1) return line.front();
  s = wrap_or_clamp(s, arc.back(), closed);
  const std::size_t i = segment_of(arc, s);
  const double len = arc[i + 1] - arc[i];
  const double u = len > 0 ? (s - arc[i]) / len : 0.0;
  const Vec2& a = line[i];
  const Vec2& b = line[vertex(i + 1, line.size())];
  return a + u * (b - a);
}

Vec2 tangent_at(const Polyline2& line, const std::vector<double>& arc, double s, bool closed) {
  if (line.size() < 2) return Vec2::UnitX();
  s = wrap_or_clamp(s, arc.back(), closed);
  const std::size_t n = line.size();
  const std::size_t i = segment_of(arc, s);
  Vec2 d = line[vertex(i + 1, n)] - line[i];
  const bool at_vertex = std::abs(s - arc[i]) < 1e-12 * std::max(1.0, arc.back());
  if (at_vertex && (i > 0 || closed)) {
    const std::size_t prev = i > 0 ? i - 1 : n - 1;
    const Vec2 e = line[i] - line[prev];
    if (e.norm() > 0 && d.norm() > 0) d = d.normalized() + e.normalized();
  }
  const double len = d.norm();
  return len > 0 ? Vec2(d / len) : Vec2::UnitX();
}

Sampled resample(const Polyline2& line, double spacing, bool closed) {
  Sampled out;
  if (line.empty()) return out;
  const auto arc = arc_lengths(line, closed);
  const double total = arc.back();
  const int min_samples = closed ? 3 : 2;
  int count = spacing > 0 ? static_cast<int>(std::ceil(total / spacing - 1e-9)) : 1;
  count = std::max(count + (closed ? 0 : 1), min_samples);
  count = std::min(count, 1 << 24);
  const double step = closed ? total / count : total / (count - 1);
  for (int k = 0; k < count; ++k) {
    const double s = k * step;
    out.s.push_back(s);
    out.points.push_back(point_at(line, arc, s, closed));
    out.tangents.push_back(tangent_at(line, arc, s, closed));
  }
  return out;
}

ClosestPoint closest_point(const Polyline2& line, const std::vector<double>& arc, const Vec2& p,
                           bool closed) {
  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t n = line.size();
  if (n == 0) return best;
  if (n == 1) return {line[0], 0.0, (line[0] - p).norm(), 0};
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2& a = line[i];
    const Vec2& b = line[vertex(i + 1, n)];
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double u = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + u * ab;
    const double d = (q - p).norm();
    if (d < best.distance) best = {q, arc[i] + u * std::sqrt(l2), d, static_cast<int>(i)};
  }
  return best;
}

std::optional<RayHit> ray_segment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-300) return std::nullopt;
  const Vec2 w = a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (t <= 0 || u < 0 || u > 1) return std::nullopt;
  return RayHit{t, u};
}

std::optional<std::pair<double, double>> segment_segment(const Vec2& a, const Vec2& b,
                                                         const Vec2& c, const Vec2& d) {
  const Vec2 r = b - a, s = d - c;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) < 1e-300) return std::nullopt;
  const Vec2 w = c - a;
  const double t = (w.x() * s.y() - w.y() * s.x()) / denom;
  const double u = (w.x() * r.y() - w.y() * r.x()) / denom;
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  return std::make_pair(t, u);
}

double turning_angle(const Vec2& a, const Vec2& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

double angle_between(const Vec2& a, const Vec2& b) { return std::abs(turning_angle(a, b)); }

}  // namespace sketchlift::geometry
