// core/geometry/ball_runs.cpp — exact pruned closest-segment and best-direction searches.
#include "core/geometry/ball_runs.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace sketchlift::geometry {
namespace {

/// Relative slack on every ball: far above the rounding of the bounds and of the searched
/// numbers themselves, far below any gap that decides a search.
constexpr double kSlack = 1e-10;

}  // namespace

BallRuns ball_runs(const Polyline3& points, int run) {
  BallRuns out;
  out.run = std::max(1, run);
  out.points = static_cast<int>(points.size());
  if (points.empty()) return out;
  const int runs = std::max(1, (out.points - 1 + out.run - 1) / out.run);
  out.centre.resize(static_cast<size_t>(runs));
  out.radius.resize(static_cast<size_t>(runs));
  for (int r = 0; r < runs; ++r) {
    Vec3 lo = points[static_cast<size_t>(out.begin(r))], hi = lo;
    for (int k = out.begin(r); k <= out.end(r); ++k) {
      lo = lo.cwiseMin(points[static_cast<size_t>(k)]);
      hi = hi.cwiseMax(points[static_cast<size_t>(k)]);
    }
    const Vec3 c = 0.5 * (lo + hi);
    double r2 = 0;
    for (int k = out.begin(r); k <= out.end(r); ++k) r2 = std::max(r2, (points[static_cast<size_t>(k)] - c).squaredNorm());
    const double rad = std::sqrt(r2);
    out.centre[static_cast<size_t>(r)] = c;
    out.radius[static_cast<size_t>(r)] = rad + kSlack * (c.cwiseAbs().maxCoeff() + rad);
  }
  return out;
}

double polyline_distance_squared(const Vec3& p, const Polyline3& line, const BallRuns& runs, int& hint) {
  const int segments = static_cast<int>(line.size()) - 1;
  if (segments < 1) return std::numeric_limits<double>::infinity();
  hint = std::clamp(hint, 0, segments - 1);
  const double p_slack = kSlack * p.cwiseAbs().maxCoeff();
  int arg = hint;
  double best = segment_distance_squared(p, line[static_cast<size_t>(hint)], line[static_cast<size_t>(hint) + 1]);
  if (!(best < std::numeric_limits<double>::infinity())) best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < runs.size(); ++r) {
    // Every point of the run's segments is farther from p than the best when p lies
    // outside the run's ball grown by the best distance.
    const double within = runs.radius[static_cast<size_t>(r)] + std::sqrt(best) + p_slack;
    if ((p - runs.centre[static_cast<size_t>(r)]).squaredNorm() > within * within) continue;
    for (int k = runs.begin(r); k < runs.end(r); ++k) {
      const double d2 = segment_distance_squared(p, line[static_cast<size_t>(k)], line[static_cast<size_t>(k) + 1]);
      if (d2 < best) {
        best = d2;
        arg = k;
      }
    }
  }
  hint = arg;
  return best;
}

double best_alignment(const Vec3& p, const Vec3& t, const Polyline3& points, const BallRuns& runs,
                      double eps, int& hint) {
  const int n = static_cast<int>(points.size());
  if (n == 0) return -2;
  hint = std::clamp(hint, 0, n - 1);
  const double tn = t.norm();
  const double p_slack = kSlack * p.cwiseAbs().maxCoeff();
  double best = -2;
  int arg = hint;
  auto search = [&](int from, int to) {
    for (int k = from; k <= to; ++k) {
      const Vec3 d = points[static_cast<size_t>(k)] - p;
      const double nd = d.norm();
      if (nd <= eps) continue;
      const double v = t.dot(d) / nd;
      if (best < v) {
        best = v;
        arg = k;
      }
    }
  };
  search(hint, hint);
  double bound_for = -3, cos_best = 0, sin_best = 1;
  for (int r = 0; r < runs.size(); ++r) {
    // The run's ball seen from p is a cone of half-angle alpha about c - p; with the best
    // angle beta < 90 deg and alpha < 82 deg, no direction in it beats the best when the
    // angle from t to c - p exceeds alpha + beta, i.e. when
    //   t.(c - p) / |t| < cos(beta) sqrt(|c - p|^2 - R^2) - sin(beta) R.
    if (best > 0 && tn > 0) {
      if (best != bound_for) {
        bound_for = best;
        cos_best = std::min(1.0, best / tn);
        // sin(beta) rounded up: the bound only gets weaker.
        sin_best = std::min(1.0, std::sqrt(std::max(0.0, 1 - cos_best * cos_best)) + 1e-7);
      }
      const Vec3 cp = runs.centre[static_cast<size_t>(r)] - p;
      const double dc2 = cp.squaredNorm();
      const double rad = runs.radius[static_cast<size_t>(r)] + p_slack;
      if (rad * rad < 0.98 * dc2) {
        const double margin = 1e-9 * (std::sqrt(dc2) + rad);
        if (t.dot(cp) / tn < cos_best * std::sqrt(dc2 - rad * rad) - sin_best * rad - margin) continue;
      }
    }
    search(runs.begin(r), runs.end(r));
  }
  hint = arg;
  return best;
}

}  // namespace sketchlift::geometry
