// core/quad/closed_curve.cpp
#include "core/quad/closed_curve.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace sketchlift::quad {

double ClosedCurve::wrap(double s) const {
  const double len = length();
  if (!(len > 0)) return 0;
  s = std::fmod(s, len);
  if (s < 0) s += len;
  if (s >= len) s = 0;
  return s;
}

Vec3 ClosedCurve::at(double s) const {
  s = wrap(s);
  const size_t n = points.size();
  size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  k = std::clamp<size_t>(k, 1, n) - 1;
  const double seg = arc[k + 1] - arc[k];
  const double t = seg > 0 ? std::clamp((s - arc[k]) / seg, 0.0, 1.0) : 0.0;
  return (1 - t) * points[k] + t * points[(k + 1) % n];
}

Polyline3 ClosedCurve::sample(double s0, double s1, int count) const {
  count = std::max(count, 2);
  Polyline3 out(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) out[k] = at(s0 + (s1 - s0) * k / (count - 1));
  return out;
}

std::vector<double> ClosedCurve::piece_params(double s0, double s1) const {
  std::vector<double> out{s0};
  const double len = length();
  const int n = size();
  // Input points with unwrapped arc position in (s0, s1).
  const double eps = 1e-12 * len;
  const double base = std::floor(s0 / len) * len;
  for (double offset = base; offset < s1; offset += len) {
    for (int k = 0; k < n; ++k) {
      const double s = offset + arc[k];
      if (s > s0 + eps && s < s1 - eps) out.push_back(s);
    }
  }
  out.push_back(s1);
  return out;
}

Polyline3 ClosedCurve::piece(double s0, double s1) const {
  const std::vector<double> params = piece_params(s0, s1);
  Polyline3 out;
  out.reserve(params.size());
  for (double s : params) out.push_back(at(s));
  return out;
}

double ClosedCurve::diameter() const {
  const int m = std::min(400, std::max(size(), 3));
  const Polyline3 pts = sample(0, length(), m + 1);
  double best = 0;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) best = std::max(best, (pts[a] - pts[b]).squaredNorm());
  for (const Vec3& p : points)
    for (const Vec3& q : points) {
      if (points.size() > 400) break;
      best = std::max(best, (p - q).squaredNorm());
    }
  return std::sqrt(best);
}

Vec3 ClosedCurve::area_normal() const {
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Vec3 a = Vec3::Zero();
  for (size_t k = 0; k < points.size(); ++k)
    a += (points[k] - centre).cross(points[(k + 1) % points.size()] - centre);
  const double norm = a.norm();
  return norm > 0 ? Vec3(a / norm) : Vec3(0, 0, 1);
}

ClosedCurve make_closed_curve(const Polyline3& loop) {
  ClosedCurve c;
  double scale = 0;
  for (const Vec3& p : loop) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(scale, 1e-300);
  for (const Vec3& p : loop)
    if (c.points.empty() || (p - c.points.back()).norm() > eps) c.points.push_back(p);
  while (c.points.size() > 1 && (c.points.back() - c.points.front()).norm() <= eps)
    c.points.pop_back();
  if (c.points.size() < 3)
    throw InvalidInput("/cycles", "a cycle needs at least 3 distinct boundary points");
  c.arc.assign(c.points.size() + 1, 0.0);
  for (size_t k = 0; k < c.points.size(); ++k)
    c.arc[k + 1] = c.arc[k] + (c.points[(k + 1) % c.points.size()] - c.points[k]).norm();
  return c;
}

}  // namespace sketchlift::quad
