#include "core/geometry/polyline_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace sketchlift::geometry {
namespace {

double brute_distance_squared(const Vec3& p, const Polyline3& line) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, segment_distance_squared(p, line[k], line[k + 1]));
  return best;
}

double brute_alignment(const Vec3& p, const Vec3& t, const Polyline3& points, double eps) {
  double best = -2;
  for (const Vec3& x : points) {
    const Vec3 d = x - p;
    const double nd = d.norm();
    if (nd <= eps) continue;
    best = std::max(best, t.dot(d) / nd);
  }
  return best;
}

/// A wandering polyline of n points: a random walk with steps of length about `step`,
/// sometimes straight for a while, sometimes with repeated points.
Polyline3 random_polyline(std::mt19937& rng, int n, double step) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  Polyline3 out;
  Vec3 p(g(rng), g(rng), g(rng)), dir(g(rng), g(rng), g(rng));
  for (int k = 0; k < n; ++k) {
    out.push_back(p);
    if (u(rng) < 0.3) dir = Vec3(g(rng), g(rng), g(rng));
    if (u(rng) < 0.05) continue;  // a doubled point
    p += step * dir.normalized();
  }
  return out;
}

TEST(PolylineSearch, EveryPointLiesInItsRunsBall) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 3, 9, 50, 51, 200}) {
    const Polyline3 line = random_polyline(rng, n, 0.1);
    for (int run : {1, 4, 8}) {
      const BallRuns runs = ball_runs(line, run);
      ASSERT_GE(runs.size(), 1);
      EXPECT_EQ(runs.end(runs.size() - 1), n - 1);  // the last point is in the last run
      for (int r = 0; r < runs.size(); ++r) {
        EXPECT_EQ(runs.begin(r), r * run);
        for (int k = runs.begin(r); k <= runs.end(r); ++k)
          EXPECT_LE((line[static_cast<size_t>(k)] - runs.centre[static_cast<size_t>(r)]).norm(),
                    runs.radius[static_cast<size_t>(r)]);
      }
    }
  }
}

TEST(PolylineSearch, ClosestSegmentEqualsBruteForceExactly) {
  std::mt19937 rng(11);
  int queries_checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 70;
    const Polyline3 line = random_polyline(rng, n, trial % 3 == 0 ? 1e-3 : 0.2);
    const BallRuns runs = ball_runs(line);
    // Points walked along a second polyline (the hint carries over), on the line itself,
    // and far away.
    Polyline3 queries = random_polyline(rng, 60, 0.05);
    for (int k = 0; k < n; k += 3) queries.push_back(line[static_cast<size_t>(k)]);
    queries.push_back(Vec3(1e3, -2e3, 5e2));
    const PointColumns columns = point_columns(line);
    int hint = trial % 5 == 0 ? 1000 : 0;  // an out-of-range hint is clamped
    int hint4 = hint;
    for (const Vec3& q : queries) {
      const double fast = polyline_distance_squared(q, line, runs, hint);
      ASSERT_EQ(fast, brute_distance_squared(q, line)) << "trial " << trial;
      // Four segments at a time: the same number and the same closest segment.
      ASSERT_EQ(polyline_distance_squared(q, line, columns, runs, hint4), fast) << "trial " << trial;
      ASSERT_EQ(hint4, hint);
      ASSERT_GE(hint, 0);
      ASSERT_LT(hint, n - 1);
      ASSERT_EQ(segment_distance_squared(q, line[static_cast<size_t>(hint)], line[static_cast<size_t>(hint) + 1]), fast);
      ++queries_checked;
    }
  }
  EXPECT_GT(queries_checked, 20000);
}

TEST(PolylineSearch, ClosestSegmentOfTooShortLinesIsInfinite) {
  int hint = 0;
  const Polyline3 one{Vec3(1, 2, 3)};
  EXPECT_EQ(polyline_distance_squared(Vec3::Zero(), one, ball_runs(one), hint), std::numeric_limits<double>::infinity());
  const Polyline3 none;
  EXPECT_EQ(polyline_distance_squared(Vec3::Zero(), none, ball_runs(none), hint), std::numeric_limits<double>::infinity());
}

TEST(PolylineSearch, BestAlignmentEqualsBruteForceExactly) {
  std::mt19937 rng(13);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 60;
    Polyline3 to = random_polyline(rng, n, trial % 4 == 0 ? 1e-3 : 0.1);
    const Vec3 offset = trial % 5 == 0 ? Vec3(1e4, -3e3, 7e2) : Vec3::Zero();  // rounding far from 0
    for (Vec3& x : to) x += offset;
    const PointColumns columns = point_columns(to);
    // Queries: a polyline near `to` (as the opposite side of a cycle), points of `to`
    // itself (skipped by eps), and far points.
    Polyline3 from = random_polyline(rng, 50, 0.05);
    for (Vec3& x : from) x += offset;
    for (int k = 0; k < n; k += 4) from.push_back(to[static_cast<size_t>(k)]);
    from.push_back(Vec3(40, 0, 0));
    const double eps = trial % 2 ? 1e-9 : 0.05;
    Vec3 t(g(rng), g(rng), g(rng));
    if (trial % 3) t.normalize();  // directions are unit in use; others must work too
    if (trial % 17 == 0) t = Vec3::Zero();
    for (const Vec3& p : from) {
      // Some queries look straight at a point of `to`, where the best is exactly 1.
      const Vec3 tq = u(rng) < 0.1 ? Vec3((to[static_cast<size_t>(trial % n)] - p).normalized()) : t;
      if (!tq.allFinite()) continue;
      ASSERT_EQ(best_alignment(p, tq, columns, eps), brute_alignment(p, tq, to, eps)) << "trial " << trial;
    }
  }
}

TEST(PolylineSearch, BestAlignmentWithEveryPointTooCloseIsMinusTwo) {
  const Polyline3 to{Vec3(0, 0, 0), Vec3(1e-12, 0, 0)};
  EXPECT_EQ(best_alignment(Vec3::Zero(), Vec3::UnitX(), point_columns(to), 1e-9), -2);
  EXPECT_EQ(best_alignment(Vec3(-1, 0, 0), Vec3::UnitX(), point_columns(to), 1e-9), 1);
  EXPECT_EQ(best_alignment(Vec3::Zero(), Vec3::UnitX(), point_columns({}), 1e-9), -2);
}

}  // namespace
}  // namespace sketchlift::geometry
