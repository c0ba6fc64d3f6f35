// core/geometry/polyline_search.cpp — pruned closest-segment and vectorised best-direction
// searches.
#include "core/geometry/polyline_search.h"

#include <cmath>
#include <limits>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SKETCHLIFT_AVX_SEARCH 1
#endif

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

PointColumns point_columns(const Polyline3& points) {
  PointColumns out;
  out.points = static_cast<int>(points.size());
  const size_t padded = (points.size() + 3) / 4 * 4;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.x.assign(padded, nan);
  out.y.assign(padded, nan);
  out.z.assign(padded, nan);
  for (size_t k = 0; k < points.size(); ++k) {
    out.x[k] = points[k].x();
    out.y[k] = points[k].y();
    out.z[k] = points[k].z();
  }
  return out;
}

namespace {

/// The scalar loop: Eigen's dot and squared norm of a 3-vector add (x + y) + z.
double best_alignment_scalar(const Vec3& p, const Vec3& t, const PointColumns& c, double eps) {
  double best = -2;
  for (int k = 0; k < c.points; ++k) {
    const Vec3 d = Vec3(c.x[static_cast<size_t>(k)], c.y[static_cast<size_t>(k)], c.z[static_cast<size_t>(k)]) - p;
    const double nd = d.norm();
    if (nd <= eps) continue;
    best = std::max(best, t.dot(d) / nd);
  }
  return best;
}

#ifdef SKETCHLIFT_AVX_SEARCH
/// mask ? a : b per lane, for the all-ones or all-zeros lanes of a compare. (GCC lowers
/// _mm256_blendv_pd under target("avx") lane by lane, through integer registers and
/// branches.)
__attribute__((target("avx"))) inline __m256d select(__m256d mask, __m256d a, __m256d b) {
  return _mm256_or_pd(_mm256_and_pd(mask, a), _mm256_andnot_pd(mask, b));
}

/// Four lanes of the scalar loop. Padding lanes are NaN, fail `nd > eps` and count as -2,
/// as a skipped point does; max_pd(v, best) keeps best unless v > best, as std::max(best, v).
__attribute__((target("avx"))) double best_alignment_avx(const Vec3& p, const Vec3& t, const PointColumns& c,
                                                         double eps) {
  const __m256d px = _mm256_set1_pd(p.x()), py = _mm256_set1_pd(p.y()), pz = _mm256_set1_pd(p.z());
  const __m256d tx = _mm256_set1_pd(t.x()), ty = _mm256_set1_pd(t.y()), tz = _mm256_set1_pd(t.z());
  const __m256d e = _mm256_set1_pd(eps), none = _mm256_set1_pd(-2);
  __m256d best = none;
  for (size_t k = 0; k < c.x.size(); k += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(&c.x[k]), px);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(&c.y[k]), py);
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(&c.z[k]), pz);
    const __m256d sq = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    const __m256d nd = _mm256_sqrt_pd(sq);
    const __m256d dot = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(tx, dx), _mm256_mul_pd(ty, dy)), _mm256_mul_pd(tz, dz));
    const __m256d v = select(_mm256_cmp_pd(nd, e, _CMP_GT_OQ), _mm256_div_pd(dot, nd), none);
    best = _mm256_max_pd(v, best);
  }
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, best);
  return std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
}

/// Read once, on first use: __builtin_cpu_init makes the check safe even when the first
/// caller runs during static initialisation.
bool has_avx() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return yes;
}
#endif

#ifdef SKETCHLIFT_AVX_SEARCH
/// segment_distance_squared(p, line[k + j], line[k + j + 1]) for j = 0..3, into out[j].
__attribute__((target("avx"))) void four_segment_distances(const Vec3& p, const PointColumns& c, size_t k,
                                                           double* out) {
  const __m256d px = _mm256_set1_pd(p.x()), py = _mm256_set1_pd(p.y()), pz = _mm256_set1_pd(p.z());
  const __m256d ax = _mm256_loadu_pd(&c.x[k]), ay = _mm256_loadu_pd(&c.y[k]), az = _mm256_loadu_pd(&c.z[k]);
  const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(&c.x[k + 1]), ax);
  const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(&c.y[k + 1]), ay);
  const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(&c.z[k + 1]), az);
  const __m256d len2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  const __m256d qx = _mm256_sub_pd(px, ax), qy = _mm256_sub_pd(py, ay), qz = _mm256_sub_pd(pz, az);
  const __m256d q = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(qx, dx), _mm256_mul_pd(qy, dy)), _mm256_mul_pd(qz, dz));
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d r = _mm256_div_pd(q, len2);
  // std::clamp(r, 0, 1): r < 0 ? 0 : (1 < r ? 1 : r); 0 where len2 is not > 0.
  const __m256d clamped = select(_mm256_cmp_pd(r, zero, _CMP_LT_OQ), zero, select(_mm256_cmp_pd(one, r, _CMP_LT_OQ), one, r));
  const __m256d t = select(_mm256_cmp_pd(len2, zero, _CMP_GT_OQ), clamped, zero);
  const __m256d ex = _mm256_sub_pd(_mm256_add_pd(ax, _mm256_mul_pd(t, dx)), px);
  const __m256d ey = _mm256_sub_pd(_mm256_add_pd(ay, _mm256_mul_pd(t, dy)), py);
  const __m256d ez = _mm256_sub_pd(_mm256_add_pd(az, _mm256_mul_pd(t, dz)), pz);
  _mm256_storeu_pd(out, _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey)), _mm256_mul_pd(ez, ez)));
}
#endif

}  // namespace

double polyline_distance_squared(const Vec3& p, const Polyline3& line, const PointColumns& columns,
                                 const BallRuns& runs, int& hint) {
#ifdef SKETCHLIFT_AVX_SEARCH
  const int segments = static_cast<int>(line.size()) - 1;
  if (!has_avx() || segments < 1 || columns.points != static_cast<int>(line.size()))
    return polyline_distance_squared(p, line, runs, hint);
  hint = std::clamp(hint, 0, segments - 1);
  const double p_slack = kSlack * p.cwiseAbs().maxCoeff();
  int arg = hint;
  double best = segment_distance_squared(p, line[static_cast<size_t>(hint)], line[static_cast<size_t>(hint) + 1]);
  if (!(best < std::numeric_limits<double>::infinity())) best = std::numeric_limits<double>::infinity();
  double d2[4];
  for (int r = 0; r < runs.size(); ++r) {
    const double within = runs.radius[static_cast<size_t>(r)] + std::sqrt(best) + p_slack;
    if ((p - runs.centre[static_cast<size_t>(r)]).squaredNorm() > within * within) continue;
    int k = runs.begin(r);
    for (; k + 4 <= runs.end(r); k += 4) {  // segments k..k+3 end at point k+4 <= end(r)
      four_segment_distances(p, columns, static_cast<size_t>(k), d2);
      for (int j = 0; j < 4; ++j)
        if (d2[j] < best) {
          best = d2[j];
          arg = k + j;
        }
    }
    for (; k < runs.end(r); ++k) {
      const double d = segment_distance_squared(p, line[static_cast<size_t>(k)], line[static_cast<size_t>(k) + 1]);
      if (d < best) {
        best = d;
        arg = k;
      }
    }
  }
  hint = arg;
  return best;
#else
  (void)columns;
  return polyline_distance_squared(p, line, runs, hint);
#endif
}

double best_alignment(const Vec3& p, const Vec3& t, const PointColumns& points, double eps) {
#ifdef SKETCHLIFT_AVX_SEARCH
  if (has_avx()) return best_alignment_avx(p, t, points, eps);
#endif
  return best_alignment_scalar(p, t, points, eps);
}

}  // namespace sketchlift::geometry
